"""What tools/optimize maximises, computed from a walk's summary.json, and how the walks of one
candidate combine into its value.

Built in: "speed", the torso's distance walked per second of walk (distance_m / duration_s, m/s),
and "margin", a margin of the summary (m; margin_mean_m unless another is named); either minus
fall_penalty when the walk fell or its physics diverged. "expression": a formula the user writes
over the summary's numbers (booleans as 0 or 1, plus speed_m_s), e.g.
"speed_m_s - 0.5 * fell + margin_gt_min_m". A walk that did not run to a walk or a fall
(refused, crashed, hung, lost) gets the failure value."""
import ast
import math

# The numbers of naowalk walk's summary.json an expression can name.
SUMMARY_NUMBERS = (
    "steps_planned", "steps_completed", "fell", "fall_time_s", "interrupted", "diverged", "duration_s",
    "distance_m", "distance_planned_m", "margin_min_m", "margin_mean_m", "margin_positive_fraction",
    "margin_gt_min_m", "margin_gt_mean_m", "cop_error_mean_m", "cop_error_single_support_mean_m",
    "cop_error_double_support_mean_m", "ik_failures", "ik_iterations_mean", "cycle_us_median", "cycle_us_p99",
    "torso_tracking_rms_m", "swing_tracking_rms_m", "swing_tracking_max_m", "real_time_factor", "cycles",
)
MARGINS = ("margin_mean_m", "margin_min_m", "margin_gt_mean_m", "margin_gt_min_m")
NAMES = SUMMARY_NUMBERS + ("speed_m_s",)
FUNCTIONS = {"min": min, "max": max, "abs": abs, "sqrt": math.sqrt, "exp": math.exp, "log": math.log}
KINDS = ("speed", "margin", "expression")
AGGREGATES = ("mean", "min")
_ALLOWED_NODES = (ast.Expression, ast.BinOp, ast.UnaryOp, ast.BoolOp, ast.Compare, ast.IfExp, ast.Call,
                  ast.Name, ast.Load, ast.Constant, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow, ast.Mod,
                  ast.USub, ast.UAdd, ast.Not, ast.And, ast.Or, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.Eq,
                  ast.NotEq)


def speed(summary):
    """distance_m / duration_s of a summary (m/s); 0 for a walk of no time."""
    duration = summary.get("duration_s") or 0.0
    return summary.get("distance_m", 0.0) / duration if duration > 0 else 0.0


def compile_expression(text):
    """The code of an objective expression; ValueError naming what is not allowed in it."""
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as error:
        raise ValueError("is not a formula (%s at column %s)" % (error.msg, error.offset))
    for node in ast.walk(tree):
        if not isinstance(node, _ALLOWED_NODES):
            raise ValueError("uses %s; allowed are numbers, + - * / ** %%, comparisons, and/or/not, "
                             "x if c else y and %s()" % (type(node).__name__, "(), ".join(FUNCTIONS)))
        if isinstance(node, ast.Call) and (not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS
                                           or node.keywords):
            raise ValueError("calls something other than %s()" % "(), ".join(FUNCTIONS))
        if isinstance(node, ast.Name) and node.id not in NAMES and node.id not in FUNCTIONS:
            raise ValueError("names '%s', which is not a number of summary.json; known: %s"
                             % (node.id, ", ".join(NAMES)))
        if isinstance(node, ast.Constant) and (isinstance(node.value, bool)
                                               or not isinstance(node.value, (int, float))):
            raise ValueError("holds the constant %r; only numbers are allowed" % (node.value,))
    return compile(tree, "<objective>", "eval")


class Objective:
    """kind (KINDS), fall_penalty, margin (a MARGINS key, for kind margin), expression (text, for
    kind expression), aggregate (AGGREGATES: a candidate's value is the mean or the smallest of
    its walks' values) and failure (the value of a failed walk)."""

    def __init__(self, kind="speed", fall_penalty=1.0, margin="margin_mean_m", expression=None, aggregate="mean",
                 failure=-1.0):
        self.kind, self.fall_penalty, self.margin = kind, fall_penalty, margin
        self.expression, self.aggregate, self.failure = expression, aggregate, failure
        self._code = compile_expression(expression) if kind == "expression" else None

    @property
    def unit(self):
        return {"speed": "m/s", "margin": "m"}.get(self.kind, "")

    def describe(self):
        if self.kind == "speed":
            text = "speed (distance_m / duration_s), minus %g for a fall" % self.fall_penalty
        elif self.kind == "margin":
            text = "%s, minus %g for a fall" % (self.margin, self.fall_penalty)
        else:
            text = "expression %s" % self.expression
        return "%s; the %s over a candidate's walks; a failed walk counts %g" % (text, self.aggregate, self.failure)

    def walk_value(self, summary):
        """The value of one walk's summary (None: the walk failed), never NaN: a value that is not
        finite is the failure value."""
        if summary is None:
            return self.failure
        fell = bool(summary.get("fell")) or bool(summary.get("diverged"))
        if self.kind == "speed":
            value = speed(summary) - (self.fall_penalty if fell else 0.0)
        elif self.kind == "margin":
            value = float(summary.get(self.margin, float("nan"))) - (self.fall_penalty if fell else 0.0)
        else:
            names = {name: float(summary.get(name, float("nan"))) for name in SUMMARY_NUMBERS}
            names["speed_m_s"] = speed(summary)
            try:
                value = float(eval(self._code, {"__builtins__": {}}, dict(FUNCTIONS, **names)))
            except (ArithmeticError, ValueError):
                value = float("nan")
        return value if math.isfinite(value) else self.failure

    def candidate_value(self, values):
        """One candidate's value from its walks' values."""
        return min(values) if self.aggregate == "min" else sum(values) / len(values)
