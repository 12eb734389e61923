"""The TOML search file of tools/optimize: what to search, what every walk shares, the conditions
each candidate is walked under, the objective, and candidates to try first.

    [parameters]              # walk flags searched: bounds, start and CMA-ES's first step (scale)
    sx = { lower = 0.02, upper = 0.07, initial = 0.035, scale = 0.01 }
    ts = { lower = 0.6, upper = 1.5 }       # initial: the middle; scale: a fifth of the range

    [walk]                    # settings of every walk (and of best.toml), as naowalk walk --config takes them
    steps = 8

    [evaluation]              # each candidate walks once per combination of these values
    seed = [1, 2, 3, 4, 5]
    fsr-noise = [0.5]

    [objective]               # objectives.Objective
    kind = "speed"            # speed, margin or expression
    fall_penalty = 1.0
    aggregate = "mean"        # mean or min over a candidate's walks
    failure = -1.0            # the value of a walk that was refused, crashed, hung or lost

    [[candidate]]             # walked in the first generation beside CMA-ES's own
    sx = 0.045                # searched parameters not given take their initial value
    walk = { ts = 1.2 }       # optional: settings of this candidate's walks only

Names are naowalk walk's long flags without the dashes; y_off is read as y-off. Every mistake is
a ToolError naming the file, the key and what was expected."""
import math
import re
import subprocess
import tomllib

from . import objectives, runner
from .errors import ToolError

SECTIONS = ("parameters", "walk", "evaluation", "objective", "candidate")
PARAMETER_KEYS = ("lower", "upper", "initial", "scale")
OBJECTIVE_KEYS = ("kind", "fall_penalty", "margin", "expression", "aggregate", "failure")
# Flags no search file may set: the runner's own, and --config (the tool writes each walk's).
RESERVED = tuple(flag.lstrip("-") for flag in runner.RUNNER_FLAGS) + ("config", "help")


def walk_flag_names(naowalk):
    """The long flags of `naowalk walk --help`, without dashes (--measure,--no-measure gives both)."""
    help_text = subprocess.run([naowalk, "walk", "--help"], capture_output=True, text=True, timeout=60).stdout
    names = set()
    for line in help_text.splitlines():
        options = re.match(r"\s+((?:-\w,)?--[a-z][\w-]*(?:,--[a-z][\w-]*)*)", line)
        if options:
            names.update(part.lstrip("-") for part in options.group(1).split(",") if part.startswith("--"))
    return names


class Parameter:
    """One searched walk flag: bounds, initial value, scale (CMA-ES works on value / scale, with a
    first step of 1, so scale is the first step in the flag's unit)."""

    def __init__(self, name, lower, upper, initial, scale):
        self.name, self.lower, self.upper, self.initial, self.scale = name, lower, upper, initial, scale


class Search:
    """A checked search file: parameters [Parameter], walk {name: value}, conditions [{name:
    value}] (every combination of the evaluation lists, in file order), objective
    (objectives.Objective), candidates [(values {name: value}, their own walk settings {name:
    value})], text (the
    file's bytes, for the checkpoint's fingerprint)."""

    def __init__(self, parameters, walk, conditions, objective, candidates, text):
        self.parameters, self.walk, self.conditions = parameters, walk, conditions
        self.objective, self.candidates, self.text = objective, candidates, text

    @property
    def names(self):
        return [p.name for p in self.parameters]

    @property
    def condition_names(self):
        return list(self.conditions[0]) if self.conditions else []


def _number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _scalar(value):
    return isinstance(value, (bool, int, float, str)) and (not isinstance(value, float) or math.isfinite(value))


class _Reader:
    def __init__(self, path, flags):
        self.path, self.flags = path, flags

    def fail(self, where, text):
        raise ToolError("%s: %s %s" % (self.path, where, text))

    def flag(self, section, key):
        """key as a walk flag name (y_off -> y-off), checked."""
        name = key.replace("_", "-")
        if name in RESERVED:
            self.fail("[%s] %s:" % (section, key), "is set by tools/optimize itself; leave it out")
        if name not in self.flags:
            self.fail("[%s] %s:" % (section, key), "is not a naowalk walk flag (expected a long flag without "
                      "dashes, e.g. sx, ts, td, y-off, zm, fsr-noise)")
        return name

    def table(self, document, section):
        value = document.get(section, {})
        if not isinstance(value, dict):
            self.fail("[%s]" % section, "must be a table")
        return value

    def parameters(self, document):
        table = self.table(document, "parameters")
        if len(table) < 2:
            self.fail("[parameters]", "has %d parameter%s; CMA-ES (the cma package) searches 2 or more, e.g. "
                      "sx = { lower = 0.02, upper = 0.07 } and ts = { lower = 0.6, upper = 1.5 }"
                      % (len(table), "" if len(table) == 1 else "s"))
        parameters = []
        for key, spec in table.items():
            name = self.flag("parameters", key)
            where = "[parameters] %s:" % key
            if not isinstance(spec, dict):
                self.fail(where, "expected a table { lower = ..., upper = ..., initial = ..., scale = ... }")
            unknown = [k for k in spec if k not in PARAMETER_KEYS]
            if unknown:
                self.fail(where, "unknown key '%s'; expected %s" % (unknown[0], ", ".join(PARAMETER_KEYS)))
            for k in spec:
                if not _number(spec[k]):
                    self.fail(where, "%s must be a finite number, got %r" % (k, spec[k]))
            if "lower" not in spec or "upper" not in spec:
                self.fail(where, "needs lower and upper bounds")
            lower, upper = float(spec["lower"]), float(spec["upper"])
            if not lower < upper:
                self.fail(where, "lower (%g) must be below upper (%g)" % (lower, upper))
            initial = float(spec.get("initial", (lower + upper) / 2))
            if not lower <= initial <= upper:
                self.fail(where, "initial %g is outside [%g, %g]" % (initial, lower, upper))
            scale = float(spec.get("scale", (upper - lower) / 5))
            if not scale > 0:
                self.fail(where, "scale must be > 0, got %g" % scale)
            parameters.append(Parameter(name, lower, upper, initial, scale))
        return parameters

    def settings(self, table, section, searched):
        settings = {}
        for key, value in table.items():
            name = self.flag(section, key)
            if name in searched:
                self.fail("[%s] %s:" % (section, key), "is also a searched parameter; set it in one place")
            if not _scalar(value):
                self.fail("[%s] %s:" % (section, key), "expected a boolean, a number or a string, got %r" % (value,))
            settings[name] = value
        return settings

    def conditions(self, document, searched, walk):
        table = self.table(document, "evaluation")
        combinations = [{}]
        for key, values in table.items():
            name = self.flag("evaluation", key)
            where = "[evaluation] %s:" % key
            if name in searched or name in walk:
                self.fail(where, "is also set in [parameters] or [walk]; set it in one place")
            values = values if isinstance(values, list) else [values]
            if not values or not all(_scalar(v) for v in values):
                self.fail(where, "expected a non-empty list of booleans, numbers or strings, got %r" % (values,))
            if len(set(map(repr, values))) != len(values):
                self.fail(where, "repeats a value: %r" % (values,))
            combinations = [dict(c, **{name: v}) for c in combinations for v in values]
        return combinations

    def objective(self, document):
        table = self.table(document, "objective")
        unknown = [k for k in table if k not in OBJECTIVE_KEYS]
        if unknown:
            self.fail("[objective] %s:" % unknown[0], "unknown key; expected %s" % ", ".join(OBJECTIVE_KEYS))
        kind = table.get("kind", "speed")
        if kind not in objectives.KINDS:
            self.fail("[objective] kind:", "expected one of %s, got %r" % (", ".join(objectives.KINDS), kind))
        aggregate = table.get("aggregate", "mean")
        if aggregate not in objectives.AGGREGATES:
            self.fail("[objective] aggregate:", "expected %s, got %r" % (" or ".join(objectives.AGGREGATES), aggregate))
        margin = table.get("margin", "margin_mean_m")
        if margin not in objectives.MARGINS:
            self.fail("[objective] margin:", "expected one of %s, got %r" % (", ".join(objectives.MARGINS), margin))
        for key in ("fall_penalty", "failure"):
            if key in table and not _number(table[key]):
                self.fail("[objective] %s:" % key, "must be a finite number, got %r" % (table[key],))
        if table.get("fall_penalty", 0) < 0:
            self.fail("[objective] fall_penalty:", "must be >= 0, got %g" % table["fall_penalty"])
        expression = table.get("expression")
        if (kind == "expression") != (expression is not None):
            self.fail("[objective] expression:", "is needed with kind = \"expression\" and only then")
        if expression is not None:
            if not isinstance(expression, str):
                self.fail("[objective] expression:", "must be a string")
            try:
                objectives.compile_expression(expression)
            except ValueError as error:
                self.fail("[objective] expression %r" % expression, str(error))
        return objectives.Objective(kind, float(table.get("fall_penalty", 1.0)), margin, expression, aggregate,
                                    float(table.get("failure", -1.0)))

    def candidates(self, document, parameters, conditioned):
        listed = document.get("candidate", [])
        if not isinstance(listed, list) or not all(isinstance(c, dict) for c in listed):
            self.fail("[[candidate]]", "must be an array of tables")
        by_name = {p.name: p for p in parameters}
        candidates = []
        for index, table in enumerate(listed, 1):
            values = {p.name: p.initial for p in parameters}
            extra = {}
            for key, value in table.items():
                where = "[[candidate]] %d, %s:" % (index, key)
                if key == "walk":
                    if not isinstance(value, dict):
                        self.fail(where, "expected a table of walk settings")
                    extra = self.settings(value, "candidate %d walk" % index, by_name)
                    both = [name for name in extra if name in conditioned]
                    if both:
                        self.fail(where, "sets %s, which [evaluation] varies; set it in one place" % both[0])
                    continue
                name = key.replace("_", "-")
                if name not in by_name:
                    self.fail(where, "is not a searched parameter (expected one of %s, or walk)"
                              % ", ".join(by_name))
                p = by_name[name]
                if not _number(value) or not p.lower <= value <= p.upper:
                    self.fail(where, "expected a number in [%g, %g], got %r" % (p.lower, p.upper, value))
                values[name] = float(value)
            candidates.append((values, extra))
        return candidates


def read(path, flags):
    """The checked Search of the file at path; flags: the walk's flag names (walk_flag_names)."""
    try:
        with open(path, "rb") as stream:
            text = stream.read()
    except OSError as error:
        raise ToolError("cannot read the search file %s: %s" % (path, error.strerror))
    try:
        document = tomllib.loads(text.decode("utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as error:
        raise ToolError("%s: not a TOML file: %s" % (path, error))
    reader = _Reader(path, flags)
    unknown = [key for key in document if key not in SECTIONS]
    if unknown:
        reader.fail("[%s]" % unknown[0], "is not a section of a search file; expected %s" % ", ".join(SECTIONS))
    parameters = reader.parameters(document)
    searched = {p.name for p in parameters}
    walk = reader.settings(reader.table(document, "walk"), "walk", searched)
    conditions = reader.conditions(document, searched, walk)
    objective = reader.objective(document)
    candidates = reader.candidates(document, parameters, set(conditions[0]))
    return Search(parameters, walk, conditions, objective, candidates, text)
