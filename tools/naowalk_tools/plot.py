"""tools/plot LOG [--out DIR] [--csv] [--joint NAME ...]: plots of one walk log (margin, CoP
path, tracking errors, planned / estimated / true poses, controller time) and optionally a CSV of
every channel."""
import argparse
import os

from . import analysis, csv_export, logreader, plots
from .errors import ToolError, run_main

PROGRAM = "tools/plot"


def parse_args(argv):
    parser = argparse.ArgumentParser(prog=PROGRAM, description="Plots of one walk log (margin, CoP path, "
                                     "tracking errors, controller time), optionally a CSV of every channel.")
    parser.add_argument("log", help="naowalk LCM log, e.g. out/walk.lcmlog")
    parser.add_argument("--out", default=None,
                        help="output folder (default: <log name without .lcmlog>_plots beside the log)")
    parser.add_argument("--csv", action="store_true",
                        help="also write <CHANNEL>.csv of every channel (arrays flattened: field_0, field_1, ...)")
    parser.add_argument("--joint", action="append", default=None, metavar="NAME",
                        help="joint for the tracking plot, NAOqi name or swing:NAME for the moving "
                             "leg's joint (repeatable; default: swing:AnklePitch LHipYawPitch LHipRoll)")
    return parser.parse_args(argv)


def main(argv):
    args = parse_args(argv)
    log = logreader.read_log(args.log)
    for channel in ("NAOWALK_STATE", "NAOWALK_STABILITY", "NAOWALK_TIMING"):
        if not len(log.channels[channel]):
            raise ToolError("%s has no %s messages: nothing to plot" % (args.log, channel))
    out = args.out or os.path.splitext(args.log)[0] + "_plots"
    joints = plots.TRACKED_JOINTS
    if args.joint:
        for name in args.joint:
            try:
                if name.startswith("swing:"):
                    for side in "LR":
                        analysis.joint_index(log, side + name[len("swing:"):])
                else:
                    analysis.joint_index(log, name)
            except KeyError as error:
                raise ToolError("--joint %s: %s" % (name, error.args[0])) from None
        joints = [(name, name) for name in args.joint]
    written = list(plots.plot_log(log, out, joints).values())
    if args.csv:
        written += csv_export.write_log_csv(log, out)
    counts = ", ".join("%s %d" % (name, n) for name, n in log.counts().items())
    print("%s: %s (%s) -> %d files in %s" % (PROGRAM, args.log, counts, len(written), out))
    return 0


if __name__ == "__main__":
    run_main(PROGRAM, main)
