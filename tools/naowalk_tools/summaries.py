"""Tables of run results: summary.json keys flattened into CSV columns, plus margin statistics
computed from each run's log (the measured, ground-truth and error columns of analysis)."""
import csv
import math

from . import analysis, logreader

# The keys of naowalk walk's summary.json, in the order of the CSV.
SUMMARY_KEYS = [
    "steps_planned", "steps_completed", "fell", "fall_time_s", "distance_m", "margin_min_m",
    "margin_mean_m", "margin_gt_min_m", "cop_error_mean_m", "cop_error_single_support_mean_m",
    "cop_error_double_support_mean_m", "ik_failures", "ik_iterations_mean", "cycle_us_median",
    "cycle_us_p99", "tracking_rms_rad", "torso_tracking_rms_m", "swing_tracking_rms_m", "real_time_factor",
]
# Columns computed from the log over the walking cycles (analysis.margin_stats).
LOG_KEYS = ["margin_p5_m", "margin_gt_p5_m", "margin_error_rms_m", "margin_error_max_over_m"]


def flatten(summary):
    """summary.json as a flat dict: nested objects become "key.sub" (tracking_rms_rad.LHipRoll)."""
    flat = {}
    for key, value in summary.items():
        if isinstance(value, dict):
            for sub, inner in value.items():
                flat["%s.%s" % (key, sub)] = inner
        else:
            flat[key] = value
    return flat


def log_columns(log):
    """The LOG_KEYS of one decoded log."""
    stats = analysis.margin_stats(log)
    return {"margin_p5_m": stats["measured"]["p5"], "margin_gt_p5_m": stats["ground_truth"]["p5"],
            "margin_error_rms_m": stats["error"]["rms"],
            "margin_error_max_over_m": stats["error"]["max_over"]}


def read_run_log(result):
    """The decoded log of a run that walked or fell, else None."""
    return logreader.read_log(result.log_path) if result.has_log else None


def _cell(value):
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, float) and math.isnan(value):
        return ""
    return "" if value is None else value


def write_results_csv(path, lead_columns, rows):
    """Writes one row per run: lead_columns (e.g. param, value) then outcome, exit_code, the
    summary keys (flattened, extra keys after them sorted), the log columns, error and run_dir.
    rows: [(lead values, RunResult, log or None)]."""
    flats = [flatten(result.summary or {}) for _, result, _ in rows]
    known = []
    for key in SUMMARY_KEYS:
        nested = list(dict.fromkeys(k for flat in flats for k in flat if k.startswith(key + ".")))
        known += nested if nested else [key]
    extra = sorted({k for flat in flats for k in flat} - set(known))
    header = list(lead_columns) + ["outcome", "exit_code"] + known + extra + LOG_KEYS + ["error", "run_dir"]
    with open(path, "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(header)
        for (lead, result, log), flat in zip(rows, flats):
            logged = log_columns(log) if log is not None else {}
            writer.writerow([_cell(v) for v in lead] + [result.outcome, result.exit_code]
                            + [_cell(flat.get(k)) for k in known + extra]
                            + [_cell(logged.get(k)) for k in LOG_KEYS] + [result.error, result.run_dir])
    return header
