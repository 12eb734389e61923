"""tools/reproduce [--out DIR] [--quick] [--steps N] [--figures 10,15,...] [--jobs N]
[--naowalk PATH] [WALK FLAGS]: runs the experiments of the paper's §4.3-4.5 (Figures 10-24) in simulation and
writes DIR/REPORT.md with every figure, a table of the paper's findings against what the
simulation found, and the verdicts computed by the stated rules (experiments.py, verdicts.py).

First the standard walk (naowalk walk's defaults, seed 1) runs; its NAOWALK_PARAMS give the base
parameters every other run changes. Runs with the same parameters are run once. Runs that
measure controller time (Figures 20-21) run one at a time after the others. Other arguments are
walk flags for every walk (e.g. --solver bullet --friction 0.5): the paper's experiments on another
standard walk."""
import argparse
import math
import os
import re
import shlex
import sys

from . import analysis, experiments, logreader, plots, runner, summaries, verdicts
from .errors import ToolError, run_main

PROGRAM = "tools/reproduce"
QUICK_STEPS = 2
SEED = 1
# Walk flag -> walk_params_t field, in the order the flags are passed.
FLAG_FIELDS = [
    ("sx", "sx"), ("sy", "sy"), ("ts", "ts"), ("td", "td"), ("zc", "zc"), ("zm", "zm"), ("y-off", "y_off"),
    ("steps", "steps"), ("ik", "ik_method"), ("speed-fraction", "speed_fraction"), ("measure", "measure"),
    ("z-eps", "z_eps"), ("angles", "angles_source"), ("fsr-filter", "fsr_filter"), ("fsr-noise", "fsr_noise"),
    ("fsr-range", "fsr_range"), ("encoders", "encoders"),
    ("dt", "dt"), ("solver", "solver"), ("solver-iterations", "solver_iterations"), ("friction", "friction"),
    ("self-collision", "self_collision"),
    ("seed", "seed"),
]


def base_settings(params):
    """Flag name -> value of the walk described by a walk_params_t."""
    return {flag: getattr(params, field) for flag, field in FLAG_FIELDS}


def _normal(value):
    """Values of a setting compared and passed with 12 significant digits."""
    if isinstance(value, float):
        return float("%.12g" % value)
    return value


def settings_flags(settings):
    """The walk flags of a full setting dict (FLAG_FIELDS order)."""
    flags = []
    for flag, _ in FLAG_FIELDS:
        value = settings[flag]
        if flag == "measure":
            flags.append("--measure" if value else "--no-measure")
        elif flag == "fsr-filter":
            flags += ["--fsr-filter", "on" if value else "off"]
        else:
            flags += ["--" + flag, format_value(value)]
    return flags


def format_value(value):
    """A setting as the report and run names show it: on/off for booleans, 12 digits for floats."""
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, float):
        return "%.12g" % value
    return str(value)


def changes(base, settings):
    """[(flag, value)] of the settings that differ from base, in FLAG_FIELDS order."""
    return [(flag, settings[flag]) for flag, _ in FLAG_FIELDS if settings[flag] != base[flag]]


def run_name(base, settings, timing):
    """A run's folder name: its changes from the standard walk, e.g. "sx=0.025" or
    "ik=nr_measure=off_timing"."""
    parts = ["%s=%s" % (flag, format_value(value)) for flag, value in changes(base, settings)]
    name = "_".join(parts) or "standard"
    return re.sub(r"[^A-Za-z0-9.=+-]", "_", name + ("_timing" if timing else ""))


class Plan:
    """The distinct walks of the selected figures: key (timing, settings) -> run name, and
    (figure number, label) -> key."""

    def __init__(self, base, figures):
        self.base = {flag: _normal(value) for flag, value in base.items()}
        self.names, self.settings, self.labels = {}, {}, {}
        self.names[self._key(False, self.base)] = "baseline"
        self.settings["baseline"] = self.base
        for figure in figures:
            for label, overrides in figure.runs:
                settings = dict(self.base, **{k: _normal(v) for k, v in overrides.items()})
                key = self._key(figure.timing, settings)
                if key not in self.names:
                    name = run_name(self.base, settings, figure.timing)
                    self.names[key] = name
                    self.settings[name] = settings
                self.labels[(figure.number, label)] = self.names[key]

    @staticmethod
    def _key(timing, settings):
        return (timing, tuple(sorted(settings.items())))

    def specs(self, timing, walk_flags=()):
        """RunSpecs of the runs other than the baseline, with (timing) or without controller timing;
        walk_flags come first, so a run's own settings win over them."""
        return [runner.RunSpec(name, list(walk_flags) + settings_flags(self.settings[name]))
                for key, name in self.names.items() if key[0] == timing and name != "baseline"]


def parse_args(argv):
    parser = argparse.ArgumentParser(prog=PROGRAM, allow_abbrev=False,
                                     description="Runs the paper's §4.3-4.5 experiments and writes REPORT.md.",
                                     epilog="Other arguments are walk flags for every walk, e.g. --solver bullet "
                                            "--friction 0.5: they change the standard walk the experiments vary.")
    parser.add_argument("--out", default=os.path.join("out", "reproduce"), help="output folder (default %(default)s)")
    parser.add_argument("--quick", action="store_true",
                        help="a smoke run: %d steps per walk instead of the default walk's" % QUICK_STEPS)
    parser.add_argument("--steps", type=int, default=None, help="steps per walk (overrides --quick)")
    parser.add_argument("--figures", default=None, metavar="N,N,...",
                        help="only these figures, e.g. 10,15 (default: 10-24)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="walks run at the same time (default %(default)s); timing runs go one at a time")
    parser.add_argument("--naowalk", default=None, help="naowalk executable (default $NAOWALK_BIN, else build/naowalk)")
    args, walk_flags = parser.parse_known_args(argv)
    if args.jobs < 1:
        raise ToolError("--jobs must be >= 1, got %d" % args.jobs)
    if args.steps is not None and args.steps < 1:
        raise ToolError("--steps must be >= 1, got %d" % args.steps)
    runner.check_walk_flags(walk_flags)
    return args, walk_flags


def select_figures(all_figures, text):
    if text is None:
        return all_figures
    wanted = [part.strip() for part in text.split(",") if part.strip()]
    known = [figure.number for figure in all_figures]
    unknown = [number for number in wanted if number not in known]
    if unknown or not wanted:
        raise ToolError("--figures takes numbers from %s, got '%s'" % (", ".join(known), text))
    return [figure for figure in all_figures if figure.number in wanted]


def _plot_figure(figure, runs, path):
    """Draws the figure's plot from its runs (label -> RunData); returns False if no run has a log."""
    logged = [(label, runs[label].log) for label, _ in figure.runs if runs[label].log is not None]
    if not logged:
        return False
    title = "Figure %s: %s" % (figure.number, figure.title)
    labelled = [("%s (%s)" % (label, experiments.outcome(runs[label])), log) for label, log in logged]
    if figure.kind == "margin":
        plots.plot_margin_overlay(labelled, path, title)
    elif figure.kind == "margin_normalized":
        plots.plot_margin_overlay(labelled, path, title, normalized_time=True)
    elif figure.kind == "timing":
        plots.plot_timing_overlay(labelled, path, title)
    else:
        joint = figure.kind.split(":", 1)[1]
        plots.plot_tracking_single(logged[0][1], joint, title, path)
    return True


def _cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def _verdict_cell(verdict):
    return "—" if verdict == "-" else "**%s**" % verdicts.word(verdict)


def _runs_table(figure, runs, plan):
    lines = ["| run | walk | outcome | steps | margin p5 / min / mean | ground truth p5 / min | RMS error vs truth |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for label, _ in figure.runs:
        run = runs[label]
        name = plan.labels[(figure.number, label)]
        summary = run.result.summary or {}
        steps = "%s/%s" % (summary.get("steps_completed", "-"), summary.get("steps_planned", "-"))
        if run.log is None:
            lines.append("| %s | `%s` | %s | %s | | | |" % (_cell(label), name, _cell(experiments.outcome(run)), steps))
            continue
        mm = experiments.mm
        lines.append("| %s | `%s` | %s | %s | %s / %s / %s | %s / %s | %s |" % (
            _cell(label), name, _cell(experiments.outcome(run)), steps, mm(run.stat("measured", "p5")),
            mm(run.stat("measured", "min")), mm(run.stat("measured", "mean")), mm(run.stat("ground_truth", "p5")),
            mm(run.stat("ground_truth", "min")), mm(run.stats["error"]["rms"])))
    return lines


def _changed(plan, name):
    return ", ".join("%s %s" % (flag, format_value(value))
                     for flag, value in changes(plan.base, plan.settings[name])) or "standard walk"


def _is_quick(args):
    return args.quick and args.steps is None


def _tracking_line(run):
    """Every joint's RMS tracking error of a run, as one report line."""
    return "RMS tracking error (commanded - measured) of every joint over the walk: " + ", ".join(
        "%s %.2f deg" % (joint, math.degrees(value)) for joint, value in run.tracking.items()) + "."


def write_report(path, args, walk_flags, plan, figures, runs_by_figure, plotted, all_runs, base_log):
    params = base_log.params
    walk_flags_text = ", then `%s`" % " ".join(shlex.quote(f) for f in walk_flags) if walk_flags else ""
    lines = ["# naowalk: the paper's §4.3-4.5 in simulation", "",
             "Written by `%s` (%s). naowalk version `%s`, robot model `%s`."
             % (" ".join([PROGRAM] + [shlex.quote(a) for a in sys.argv[1:]]),
                "quick smoke run, %s steps per walk" % plan.base["steps"] if _is_quick(args)
                else "%s steps per walk" % plan.base["steps"], params.version, params.urdf), "",
             *(["**Quick smoke run**: %s steps per walk, so every walk is its special first and last steps "
                "(and a few normal ones at most); the verdicts show that the pipeline works, not what the full "
                "experiments find. Run `tools/reproduce` without `--quick` for those." % plan.base["steps"], ""]
               if _is_quick(args) else []),
             "Standard walk (naowalk walk's defaults, seed %d%s): %s." % (SEED, walk_flags_text, ", ".join(
                 "%s %s" % (flag, format_value(plan.base[flag])) for flag, _ in FLAG_FIELDS)), "",
             "## How the verdicts are computed", "",
             "Every finding below is checked by the rule in its row, evaluated by the program on the logs and "
             "summaries of the runs; no verdict is written by hand. Margins are taken over the walking cycles "
             "(from the first cycle of the first step to the last cycle of the last step). A setting is *more "
             "stable* than another when it did not fall and the other did, or when both did the same and the "
             "statistic the rule names is better: a larger mean margin for findings about overall stability; "
             "a larger 5th-percentile or smallest margin, or fewer cycles with a margin below 1 mm, for findings "
             "about unstable moments. Values closer than the tolerance in the rule tie, and a tie is no order. *Differ "
             "little*: no fall and a spread of the mean margins of at most %d %% of their average. Each rule is "
             "evaluated on the margin the paper could measure (FSR CoP in the sensor AoS) and, where it "
             "concerns a margin, again on the simulation's ground-truth margin (contact-force CoP in the true "
             "foot AoS), which the paper could not know. — : the rule does not use that margin; n/a: a run it "
             "needs is missing."
             % round(verdicts.SIMILAR_FRACTION * 100), "",
             "## Findings", "",
             "| Figure | Paper's finding | Rule | Simulation found | Agree (measured margin) | Agree (ground truth) |",
             "| --- | --- | --- | --- | --- | --- |"]
    tally = {True: 0, False: 0, None: 0}
    for figure in figures:
        runs = runs_by_figure[figure.number]
        for claim in figure.claims:
            result = claim.verdicts(runs)
            tally[result[experiments.MEASURED] if result[experiments.MEASURED] != "-" else
                  result[experiments.GROUND_TRUTH]] += 1
            lines.append("| %s | %s | %s | %s | %s | %s |" % (
                figure.number, _cell(claim.text), _cell(claim.rule), _cell(claim.found(runs)),
                _verdict_cell(result[experiments.MEASURED]), _verdict_cell(result[experiments.GROUND_TRUTH])))
    lines += ["", "Findings agreeing on the margin the paper measured (or on the only applicable margin): "
              "%d yes, %d no, %d n/a." % (tally[True], tally[False], tally[None]), ""]

    for figure in figures:
        runs = runs_by_figure[figure.number]
        lines += ["## Figure %s: %s" % (figure.number, figure.title), ""]
        if figure.note:
            lines += [figure.note, ""]
        if figure.number == "22" and runs[figure.runs[0][0]].log is not None:
            lines += [_tracking_line(runs[figure.runs[0][0]]), ""]
        if plotted.get(figure.number):
            lines += ["![Figure %s](%s)" % (figure.number, figure.file), ""]
        else:
            lines += ["(no plot: none of its runs left a log)", ""]
        lines += _runs_table(figure, runs, plan) + [""]

    lines += ["## Measured vs ground-truth margin (not in the paper)", "",
              "The paper had no ground truth for the CoP (§5). For every run: the error of the measured margin "
              "against the ground-truth margin over the walking cycles.", ""]
    if plotted.get("gt"):
        lines += ["![Measured and ground-truth margin of the standard walk](fig_ground_truth.png)", ""]
    lines += ["| run | changed from the standard walk | outcome | margin RMS error | margin mean error (bias) | "
              "largest overestimate | CoP RMS error |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for name, run in all_runs.items():
        if run.log is None:
            continue
        error = run.stats["error"]
        lines.append("| `%s` | %s | %s | %s | %s | %s | %s |" % (
            name, _cell(_changed(plan, name)), _cell(experiments.outcome(run)), experiments.mm(error["rms"]),
            experiments.mm(error["mean"]), experiments.mm(error["max_over"]),
            experiments.mm(analysis.cop_error_rms(run.log))))
    lines += ["", "Every run's log, summary and command line are in `runs/<run>/`; `runs.csv` has one row per run.", ""]
    with open(path, "w") as stream:
        stream.write("\n".join(lines))


def main(argv):
    args, walk_flags = parse_args(argv)
    naowalk = args.naowalk or runner.default_naowalk()
    selected_numbers = [figure.number for figure in select_figures(experiments.figures({"ts": 1.0, "td": 1.0}),
                                                                   args.figures)]
    runner.require_walk(naowalk)
    steps = args.steps or (QUICK_STEPS if args.quick else None)
    runs_dir = os.path.join(args.out, "runs")
    # The walk flags come last: they win over the tool's seed and steps for the standard walk.
    base_flags = ["--seed", str(SEED)] + (["--steps", str(steps)] if steps else []) + walk_flags
    baseline = runner.run_walks(naowalk, [runner.RunSpec("baseline", base_flags)], runs_dir, 1, PROGRAM)[0]
    if not baseline.has_log:
        raise ToolError("the standard walk did not run (%s): %s" % (baseline.outcome, baseline.error))
    base_log = logreader.read_log(baseline.log_path)
    if base_log.params is None:
        raise ToolError("%s has no NAOWALK_PARAMS message" % baseline.log_path)
    base = base_settings(base_log.params)
    figures = [f for f in experiments.figures(base) if f.number in selected_numbers]
    plan = Plan(base, figures)

    results = {"baseline": baseline}
    for result in runner.run_walks(naowalk, plan.specs(False, walk_flags), runs_dir, args.jobs, PROGRAM):
        results[result.spec.name] = result
    timing_specs = plan.specs(True, walk_flags)
    if timing_specs:
        for result in runner.run_walks(naowalk, timing_specs, runs_dir, 1, PROGRAM + " (timing, one at a time)"):
            results[result.spec.name] = result

    all_runs = {}
    for name, result in results.items():
        log = base_log if name == "baseline" else summaries.read_run_log(result)
        all_runs[name] = experiments.RunData(name, result, log)
    runs_by_figure = {figure.number: {label: all_runs[plan.labels[(figure.number, label)]] for label, _ in figure.runs}
                      for figure in figures}
    plotted = {figure.number: _plot_figure(figure, runs_by_figure[figure.number], os.path.join(args.out, figure.file))
               for figure in figures}
    plots.plot_margin(base_log, os.path.join(args.out, "fig_ground_truth.png"))
    plotted["gt"] = True

    summaries.write_results_csv(os.path.join(args.out, "runs.csv"), ("run",),
                                [((name,), all_runs[name].result, all_runs[name].log) for name in all_runs])
    report = os.path.join(args.out, "REPORT.md")
    write_report(report, args, walk_flags, plan, figures, runs_by_figure, plotted, all_runs, base_log)
    print("%s: %d walks, wrote %s" % (PROGRAM, len(results), report))
    return 0


if __name__ == "__main__":
    run_main(PROGRAM, main)
