"""Walk settings (flag name -> value) as the text of a TOML file that `naowalk walk --config`
reads: one `key = value` line per flag, booleans for on/off flags, floats written in full
(repr), so the walk read back is the walk that was run."""
import json
import math


def value_text(value):
    """One TOML value: true/false, an integer, a float (full precision) or a basic string."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError("a walk setting must be finite, got %r" % value)
        text = repr(value)
        return text if any(c in text for c in ".en") else text + ".0"
    return json.dumps(str(value))


def config_text(settings, comments=()):
    """The TOML text of settings (flag name without dashes -> value), after comment lines."""
    lines = ["# " + line for line in comments]
    lines += ["%s = %s" % (name, value_text(value)) for name, value in settings.items()]
    return "\n".join(lines) + "\n"
