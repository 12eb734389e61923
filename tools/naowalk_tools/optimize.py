"""tools/optimize SEARCH.toml [--out DIR] [--generations N] [--population N] [--seed N]
[--address HOST:PORT|auto] [--workers N] [--timeout S] [--resume] [--naowalk PATH]: searches walk
parameters with CMA-ES (PyPI cma), each walk a Ray task running `naowalk walk`.

The search file (search_file.py) names the parameters with their bounds and scales, the settings
every walk shares, the conditions each candidate walks under (seeds, FSR noises, frictions, any
walk flag) and the objective (objectives.py). Each generation, CMA-ES proposes --population
candidates, every candidate walks once per condition, its value is the mean (or the smallest) of
its walks' values, and CMA-ES learns from them. Without --address a Ray with --workers CPUs is
started on this machine for the run.

Writes into DIR (default out/optimize-<search file name>):
  evaluations.csv   one row per walk: generation, candidate, condition, value, outcome, parameters
  convergence.png   best, median and best-so-far value per generation
  best.toml         the best candidate's walk, for `naowalk walk --config DIR/best.toml`
  checkpoint.pickle the search after each generation (and the finished walks of an interrupted
                    one): --resume continues from it, --generations is then the new total
  runs/gNNN/cNN-wNN one folder per walk: command, output, summary.json, where it ran

A walk that is refused, crashes, hangs past --timeout or loses its worker counts as failed with
the objective's failure value, and the search goes on. Ctrl-C writes the checkpoint and exits 130.
The same search file, --population and --seed give the same search.
Exit code: 0 searched, 2 bad arguments or search file (or every walk of the first generation
refused), 130 interrupted."""
import argparse
import csv
import os
import pickle
import statistics
import sys

from . import convergence_plot, ray_walks, runner, search_checkpoint, search_file, walk_toml
from .errors import ToolError, run_main

PROGRAM = "tools/optimize"
# Summary numbers each evaluation row keeps, after its value and parameters.
ROW_SUMMARY = ("fell", "diverged", "steps_completed", "distance_m", "duration_s", "margin_mean_m", "margin_min_m",
               "margin_gt_mean_m", "margin_gt_min_m")


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise ToolError(message)


def parse_args(argv):
    parser = _Parser(prog=PROGRAM, allow_abbrev=False,
                     description="CMA-ES over naowalk walks, each walk a Ray task.")
    parser.add_argument("search", metavar="SEARCH.toml", help="the search file (see tools/naowalk_tools/search_file.py)")
    parser.add_argument("--out", default=None, help="output folder (default out/optimize-<search file name>)")
    parser.add_argument("--generations", type=int, default=10, help="generations in all (default %(default)s)")
    parser.add_argument("--population", type=int, default=8, help="candidates per generation (default %(default)s)")
    parser.add_argument("--seed", type=int, default=1, help="CMA-ES's random seed, >= 1 (default %(default)s)")
    parser.add_argument("--address", default=None, metavar="HOST:PORT|auto",
                        help="join this Ray cluster (default: start a Ray on this machine)")
    parser.add_argument("--workers", type=int, default=None,
                        help="CPUs of the Ray started on this machine (default: its cores, %d)" % (os.cpu_count() or 1))
    parser.add_argument("--timeout", type=float, default=300.0,
                        help="seconds before a walk counts as hung and is killed (default %(default)g)")
    parser.add_argument("--resume", action="store_true", help="continue the search of DIR/%s" % search_checkpoint.FILE)
    parser.add_argument("--naowalk", default=None, help="naowalk executable (default $NAOWALK_BIN, else build/naowalk)")
    args = parser.parse_args(argv)
    for name, smallest in (("generations", 1), ("population", 2), ("seed", 1)):
        if getattr(args, name) < smallest:
            raise ToolError("--%s must be >= %d, got %d" % (name, smallest, getattr(args, name)))
    if not args.timeout > 0:
        raise ToolError("--timeout must be > 0 s, got %g" % args.timeout)
    if args.workers is not None and args.address is not None:
        raise ToolError("--workers sets the CPUs of a Ray started here; a cluster joined with --address has its own")
    if args.workers is not None and args.workers < 1:
        raise ToolError("--workers must be >= 1, got %d" % args.workers)
    args.out = args.out or os.path.join("out", "optimize-" + os.path.splitext(os.path.basename(args.search))[0])
    return args


class Candidate:
    """One point of a generation: index (from 1), values {parameter: value}, extra (its own walk
    settings, for a candidate of the search file), source ("cma" or "given")."""

    def __init__(self, index, values, extra, source):
        self.index, self.values, self.extra, self.source = index, values, extra, source


def run_name(generation, candidate, walk):
    return "g%03d/c%02d-w%02d" % (generation, candidate, walk)


def walk_settings(search, candidate, condition):
    """Every setting of one walk: the search's, the candidate's values and own settings, the condition."""
    return dict(search.walk, **candidate.values, **candidate.extra, **condition)


def _ask(state, spec):
    """The generation's candidates from the saved strategy (the same ones after a resume)."""
    import numpy as np
    strategy = pickle.loads(state.strategy)
    np.random.set_state(state.random_state)
    given = spec.candidates if state.generation == 0 else []
    for values, _ in given:
        strategy.inject([[values[p.name] / p.scale for p in spec.parameters]], force=True)
    points = strategy.ask()
    candidates = []
    for index, point in enumerate(points):
        values = {p.name: min(p.upper, max(p.lower, float(x) * p.scale)) for p, x in zip(spec.parameters, point)}
        if index < len(given):
            values, extra, source = dict(given[index][0]), given[index][1], "given"
        else:
            extra, source = {}, "cma"
        candidates.append(Candidate(index + 1, values, extra, source))
    return strategy, points, candidates


def _row(spec, generation, candidate, walk, condition, result, value):
    summary = result.summary or {}
    row = {"generation": generation, "candidate": candidate.index, "source": candidate.source, "walk": walk,
           "value": value, "outcome": result.outcome, "exit_code": result.exit_code, "failed": int(result.failed)}
    row.update(candidate.values)
    row.update(condition)
    row.update({key: summary.get(key) for key in ROW_SUMMARY})
    row.update({"wall_s": round(result.wall_s, 3), "error": result.error, "run_dir": result.run_dir})
    return row


def _columns(spec):
    return (["generation", "candidate", "source", "walk", "value", "outcome", "exit_code", "failed"] + spec.names
            + spec.condition_names + list(ROW_SUMMARY) + ["wall_s", "error", "run_dir"])


def write_evaluations(path, spec, rows):
    with open(path, "w", newline="") as stream:
        writer = csv.DictWriter(stream, _columns(spec), extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("" if v is None else int(v) if isinstance(v, bool) else v) for k, v in row.items()})


def write_best(path, spec, state, search_path):
    best = state.best
    walks = len(spec.conditions)
    conditions = ", ".join("%s %s" % (name, "/".join(dict.fromkeys(str(c[name]) for c in spec.conditions)))
                           for name in spec.condition_names) or "the walk's defaults"
    comments = ["tools/optimize: the best candidate of %s after %d generations" % (search_path, state.generation),
                "objective %.6g %s: %s" % (best["value"], spec.objective.unit, spec.objective.describe()),
                "over %d walk%s (%s); generation %d, candidate %d"
                % (walks, "" if walks == 1 else "s", conditions, best["generation"], best["candidate"]),
                "walk it: naowalk walk --config %s" % path]
    with open(path, "w") as stream:
        stream.write(walk_toml.config_text(dict(spec.walk, **best["values"], **best["extra"]), comments))


def _evaluate(executor, naowalk, spec, state, generation, candidates, runs_dir, label):
    """Every walk of the generation's candidates (reusing those an interrupted run finished);
    returns the rows in (candidate, walk) order. Ctrl-C keeps the finished rows in state.partial."""
    specs, plan = [], {}
    for candidate in candidates:
        for walk, condition in enumerate(spec.conditions, 1):
            name = run_name(generation, candidate.index, walk)
            plan[name] = (candidate, walk, condition)
            if name not in state.partial:
                specs.append(runner.RunSpec(name, [], walk_toml.config_text(walk_settings(spec, candidate, condition)),
                                            keep_log=False))
    progress = runner.Progress(label, len(specs))
    for result in executor.run(naowalk, specs, runs_dir):
        candidate, walk, condition = plan[result.spec.name]
        state.partial[result.spec.name] = _row(spec, generation, candidate, walk, condition, result,
                                               spec.objective.walk_value(result.summary))
        progress.finished(result)
    return [state.partial[name] for name in plan]


def _generation(executor, naowalk, spec, state, generations, runs_dir):
    """Runs the next generation and updates state; returns its history entry."""
    generation = state.generation + 1
    strategy, points, candidates = _ask(state, spec)
    rows = _evaluate(executor, naowalk, spec, state, generation, candidates, runs_dir,
                     "%s (generation %d/%d)" % (PROGRAM, generation, generations))
    if generation == 1 and all(row["exit_code"] == 2 for row in rows):
        raise ToolError("naowalk walk refused every walk of the first generation, e.g. %s" % rows[0]["error"])
    values = [spec.objective.candidate_value([row["value"] for row in rows if row["candidate"] == c.index])
              for c in candidates]
    strategy.tell(points, [-value for value in values])
    import numpy as np
    state.strategy, state.random_state = pickle.dumps(strategy), np.random.get_state()
    top = max(range(len(values)), key=lambda i: values[i])
    if state.best is None or values[top] > state.best["value"]:
        state.best = {"value": values[top], "generation": generation, "candidate": candidates[top].index,
                      "values": candidates[top].values, "extra": candidates[top].extra}
    entry = {"generation": generation, "best": values[top], "median": statistics.median(values),
             "best_so_far": state.best["value"], "failed": sum(row["failed"] for row in rows), "walks": len(rows)}
    state.rows += rows
    state.history.append(entry)
    state.generation, state.partial = generation, {}
    return entry


def main(argv):
    args = parse_args(argv)
    naowalk = args.naowalk or runner.default_naowalk()
    runner.require_walk(naowalk)
    spec = search_file.read(args.search, search_file.walk_flag_names(naowalk))
    if len(spec.candidates) > args.population:
        raise ToolError("%s lists %d [[candidate]] tables, more than the --population of %d they join"
                        % (args.search, len(spec.candidates), args.population))
    checkpoint = os.path.join(args.out, search_checkpoint.FILE)
    expected = search_checkpoint.fingerprint(spec, args.population, args.seed)
    if args.resume:
        state = search_checkpoint.load(checkpoint, expected)
    elif os.path.exists(checkpoint):
        raise ToolError("%s already holds a search (%s); continue it with --resume or choose another --out"
                        % (args.out, search_checkpoint.FILE))
    else:
        state = search_checkpoint.SearchState(spec, args.population, args.seed, expected)
    if state.generation >= args.generations:
        print("%s: %s has %d generations already; ask for more with --generations" % (PROGRAM, checkpoint,
                                                                                     state.generation))
        return 0
    os.makedirs(args.out, exist_ok=True)
    runs_dir = os.path.join(args.out, "runs")
    paths = {name: os.path.join(args.out, name) for name in ("evaluations.csv", "convergence.png", "best.toml")}
    executor = ray_walks.RayPool(args.address, args.workers or os.cpu_count() or 1, args.timeout)
    print("%s: %d parameters (%s), %d walk(s) per candidate, %d candidates per generation, %s; objective: %s"
          % (PROGRAM, len(spec.parameters), ", ".join(spec.names), len(spec.conditions), args.population,
             executor.describe(False), spec.objective.describe()), file=sys.stderr, flush=True)
    unit = spec.objective.unit
    try:
        while state.generation < args.generations:
            entry = _generation(executor, naowalk, spec, state, args.generations, runs_dir)
            write_evaluations(paths["evaluations.csv"], spec, state.rows)
            write_best(paths["best.toml"], spec, state, args.search)
            convergence_plot.plot_convergence(state.history, paths["convergence.png"],
                                              "tools/optimize: %s" % os.path.basename(args.search), unit)
            search_checkpoint.save(checkpoint, state)
            print("generation %d/%d: best %.6g %s, median %.6g, %d of %d walks failed; best so far %.6g "
                  "(generation %d, candidate %d)" % (entry["generation"], args.generations, entry["best"], unit,
                                                    entry["median"], entry["failed"], entry["walks"],
                                                    entry["best_so_far"], state.best["generation"],
                                                    state.best["candidate"]), flush=True)
    except KeyboardInterrupt:
        search_checkpoint.save(checkpoint, state)
        print("%s: interrupted; %s keeps %d generations and %d finished walks of the next; continue with --resume"
              % (PROGRAM, checkpoint, state.generation, len(state.partial)), file=sys.stderr)
        raise
    failed = sum(row["failed"] for row in state.rows)
    print("%s: best %.6g %s after %d generations (%d walks, %d failed); wrote %s, %s, %s"
          % (PROGRAM, state.best["value"], unit, state.generation, len(state.rows), failed,
             paths["evaluations.csv"], paths["convergence.png"], paths["best.toml"]))
    return 0


if __name__ == "__main__":
    run_main(PROGRAM, main)
