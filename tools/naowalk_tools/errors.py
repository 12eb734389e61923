"""The one error the tools report to the user: a clear line on stderr and exit code 2."""
import sys


class ToolError(Exception):
    """A caller mistake or an unusable input (bad flag, missing or broken log): the message names
    the thing and what is wrong with it."""


def run_main(program, main, argv=None):
    """Runs main(argv) and exits with its return code; a ToolError becomes one line
    "PROGRAM: message" on stderr and exit code 2, Ctrl-C exit code 130."""
    try:
        code = main(sys.argv[1:] if argv is None else argv)
    except ToolError as error:
        print("%s: %s" % (program, error), file=sys.stderr)
        code = 2
    except KeyboardInterrupt:
        print("%s: interrupted" % program, file=sys.stderr)
        code = 130
    sys.exit(code)
