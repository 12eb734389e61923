"""The fields of the LCM types as declared in lcmtypes/naowalk/*.lcm (parsed here, independently
of the generated code), and the CSV columns they must give."""
import itertools
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_FIELD = re.compile(r"^\s*(?!const\b|package\b)([A-Za-z_][\w.]*)\s+(\w+)((?:\s*\[\s*\w+\s*\])*)\s*;")


def declared_fields(type_name):
    """[(field, [dimension, ...])] of lcmtypes/naowalk/<type_name>.lcm; a dimension is an int
    or the name of the count field."""
    with open(os.path.join(ROOT, "lcmtypes", "naowalk", type_name + ".lcm")) as stream:
        text = re.sub(r"//[^\n]*", "", stream.read())
    fields = []
    for line in text.splitlines():
        match = _FIELD.match(line)
        if match:
            dims = [d.strip() for d in re.findall(r"\[\s*(\w+)\s*\]", match.group(3))]
            fields.append((match.group(2), [int(d) if d.isdigit() else d for d in dims]))
    return fields


def expected_columns(type_name, counts):
    """The CSV header of a channel of type_name; counts: count field -> largest value in the log."""
    columns = []
    for name, dims in declared_fields(type_name):
        sizes = [d if isinstance(d, int) else counts[d] for d in dims]
        if not sizes:
            columns.append(name)
            continue
        for index in itertools.product(*(range(n) for n in sizes)):
            columns.append(name + "".join("_%d" % i for i in index))
    return columns
