"""tools/sweep --param NAME=v1,v2,... [--out DIR] [--jobs N | --ray ADDRESS] [--naowalk PATH]
[--normalized-time] [walk flags...]: one `naowalk walk` per value, in parallel (local processes,
or Ray tasks on the cluster at --ray HOST:PORT or auto), then
DIR/sweep.csv (one row per value: outcome, summary.json, margin statistics from the log) and
DIR/margin.png (the measured and ground-truth margins of every value overlaid, as in the paper's
Figures 13-19).

NAME is a walk flag without its dashes (sx, y-off, ik, fsr-noise, ...; y_off works too);
measure takes on/off. Every other argument is passed to each walk unchanged.
Exit code: 0 every run walked or fell, 1 some run was rejected or crashed, 2 bad arguments
(or every run rejected)."""
import argparse
import os
import re

from . import plots, ray_walks, runner, summaries
from .errors import ToolError, run_main

PROGRAM = "tools/sweep"
_BOOLEAN_FLAGS = {"measure": ("--measure", "--no-measure")}
_TRUE, _FALSE = ("on", "true", "yes", "1"), ("off", "false", "no", "0")


def parse_param(text):
    """"NAME=v1,v2" -> (flag name without dashes, [values]); raises ToolError if malformed."""
    if "=" not in text:
        raise ToolError("--param must be NAME=v1,v2,..., got '%s'" % text)
    name, values_text = text.split("=", 1)
    name = name.strip().lstrip("-").replace("_", "-")
    values = [v.strip() for v in values_text.split(",")]
    if not re.fullmatch(r"[a-z][a-z0-9-]*", name):
        raise ToolError("--param NAME must be a walk flag name like sx or y-off, got '%s'" % name)
    if not values or any(not v for v in values):
        raise ToolError("--param %s needs non-empty comma-separated values, got '%s'" % (name, values_text))
    if len(set(values)) != len(values):
        raise ToolError("--param %s has repeated values: %s" % (name, values_text))
    if name in runner.RUNNER_FLAGS or "--" + name in runner.RUNNER_FLAGS:
        raise ToolError("--param %s: the sweep sets --%s per run itself" % (name, name))
    return name, values


def value_flags(name, value):
    """The walk flags that set NAME to value."""
    if name in _BOOLEAN_FLAGS:
        on, off = _BOOLEAN_FLAGS[name]
        if value.lower() in _TRUE:
            return [on]
        if value.lower() in _FALSE:
            return [off]
        raise ToolError("--param %s takes on or off, got '%s'" % (name, value))
    return ["--" + name, value]


def run_name(name, value):
    """A folder name for the run of NAME=value."""
    return "%s=%s" % (name, re.sub(r"[^A-Za-z0-9.+-]", "_", value))


def parse_args(argv):
    parser = argparse.ArgumentParser(prog=PROGRAM, allow_abbrev=False,
                                     description="One naowalk walk per value of one parameter, in parallel; "
                                                 "a CSV of the summaries and an overlaid margin plot.",
                                     epilog="Other arguments go to every walk, e.g. --steps 4 --ik nr.")
    parser.add_argument("--param", required=True, metavar="NAME=v1,v2,...",
                        help="walk flag to vary (sx, sy, ts, td, zc, zm, y-off, ik, z-eps, ...) and its values")
    parser.add_argument("--out", default=None, help="output folder (default out/sweep-NAME)")
    parser.add_argument("--jobs", type=int, default=None,
                        help="walks run at the same time as local processes (default: the number of cores, %d)"
                             % (os.cpu_count() or 1))
    parser.add_argument("--ray", default=None, metavar="HOST:PORT|auto",
                        help="run each walk as a task on this Ray cluster instead of local processes")
    parser.add_argument("--naowalk", default=None,
                        help="naowalk executable (default $NAOWALK_BIN, else build/naowalk)")
    parser.add_argument("--normalized-time", action="store_true",
                        help="plot against time since the first step / (ts + td) (paper Figure 14)")
    args, walk_flags = parser.parse_known_args(argv)
    args.jobs = ray_walks.check_ray_flags(args.ray, args.jobs)
    return args, walk_flags


def main(argv):
    args, walk_flags = parse_args(argv)
    name, values = parse_param(args.param)
    runner.check_walk_flags(walk_flags)
    if any(flag.split("=", 1)[0] in ("--" + name, "--no-" + name) for flag in walk_flags):
        raise ToolError("--%s is swept by --param; leave it out of the walk flags" % name)
    walk_flags = [flag for flag in walk_flags if flag != "--quiet"]
    naowalk = args.naowalk or runner.default_naowalk()
    runner.require_walk(naowalk)
    out = args.out or os.path.join("out", "sweep-" + name)
    runs_dir = os.path.join(out, "runs")
    specs = [runner.RunSpec(run_name(name, value), value_flags(name, value) + walk_flags) for value in values]
    results = runner.run_walks(naowalk, specs, runs_dir, ray_walks.pool_for(args.ray, args.jobs), PROGRAM)

    if all(result.exit_code == 2 for result in results):
        raise ToolError("every walk was rejected, e.g. %s=%s: %s" % (name, values[0], results[0].error))
    rows, overlay = [], []
    for value, result in zip(values, results):
        log = summaries.read_run_log(result)
        rows.append(((name, value), result, log))
        if log is not None:
            overlay.append(("%s=%s (%s)" % (name, value, result.outcome), log))
    csv_path = os.path.join(out, "sweep.csv")
    summaries.write_results_csv(csv_path, ("param", "value"), rows)
    plot_path = os.path.join(out, "margin.png")
    if overlay:
        plots.plot_margin_overlay(overlay, plot_path, "Stability margin for %s = %s" % (name, ", ".join(values)),
                                  normalized_time=args.normalized_time)
    for (lead, result, log) in rows:
        stats = summaries.log_columns(log) if log is not None else {}
        margin = stats.get("margin_p5_m")
        shown = "%.1f mm" % (margin * 1e3) if margin is not None and margin == margin else "-"
        print("%s=%-10s %-18s margin p5 %s" % (name, lead[1], result.outcome, shown))
    print("%s: wrote %s%s" % (PROGRAM, csv_path, " and " + plot_path if overlay else ""))
    return 0 if all(result.exit_code in (0, 1) for result in results) else 1


if __name__ == "__main__":
    run_main(PROGRAM, main)
