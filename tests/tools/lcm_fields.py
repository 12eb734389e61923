"""The fields and constants of the LCM types as declared in lcmtypes/naowalk/*.lcm (parsed here,
independently of the generated code), and the CSV columns they must give."""
import glob
import itertools
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_FIELD = re.compile(r"^\s*(?!const\b|package\b)([A-Za-z_][\w.]*)\s+(\w+)((?:\s*\[\s*\w+\s*\])*)\s*;")
_CONST = re.compile(r"^\s*const\s+u?int(?:8|16|32|64)_t\s+(\w+)\s*=\s*(-?\d+)\s*;")
# A field documented as holding one of the constants: "int8_t status;  // STATUS_* of ...".
_ENUM_FIELD = re.compile(r"^\s*u?int(?:8|16|32|64)_t\s+(\w+)\s*;\s*//\s*([A-Z][A-Z0-9]*_)\*")


def type_names():
    """The LCM types of lcmtypes/naowalk, e.g. ["controller_timing_t", ..., "walk_state_t"]."""
    return sorted(os.path.basename(p)[:-len(".lcm")]
                  for p in glob.glob(os.path.join(ROOT, "lcmtypes", "naowalk", "*.lcm")))


def _source(type_name):
    with open(os.path.join(ROOT, "lcmtypes", "naowalk", type_name + ".lcm")) as stream:
        return stream.read()


def declared_constants(type_name):
    """{NAME: value} of the integer constants ("const int8_t NAME = V;") of the type."""
    return {m.group(1): int(m.group(2)) for m in map(_CONST.match, _source(type_name).splitlines()) if m}


def constant_fields(type_name):
    """{field: PREFIX_} of the integer fields whose comment says they hold PREFIX_* constants of
    the type (e.g. {"status": "STATUS_", "support_foot": "FOOT_"} for stability_t)."""
    constants = declared_constants(type_name)
    fields = {}
    for match in map(_ENUM_FIELD.match, _source(type_name).splitlines()):
        if match and any(name.startswith(match.group(2)) for name in constants):
            fields[match.group(1)] = match.group(2)
    return fields


def declared_fields(type_name):
    """[(field, [dimension, ...])] of lcmtypes/naowalk/<type_name>.lcm; a dimension is an int
    or the name of the count field."""
    text = re.sub(r"//[^\n]*", "", _source(type_name))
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
