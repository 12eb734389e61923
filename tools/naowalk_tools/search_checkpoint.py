"""tools/optimize's checkpoint: the state of a search at the end of a generation (and the
finished walks of an interrupted one), pickled, so --resume continues where it stopped and asks
CMA-ES for the very candidates it would have had."""
import hashlib
import os
import pickle

from .errors import ToolError

FILE = "checkpoint.pickle"
VERSION = 1


class SearchState:
    """The CMA-ES search and what it has found, as the checkpoint keeps it: the strategy and numpy's
    random state at the start of the next generation, every evaluation row, the per-generation
    history, the best candidate, and the finished rows of an interrupted generation."""

    def __init__(self, spec, population, seed, fingerprint):
        import cma
        import numpy as np
        scaled = lambda attr: [getattr(p, attr) / p.scale for p in spec.parameters]  # noqa: E731
        strategy = cma.CMAEvolutionStrategy(scaled("initial"), 1.0, {
            "seed": seed, "popsize": population, "bounds": [scaled("lower"), scaled("upper")], "verbose": -9})
        self.fingerprint, self.generation = fingerprint, 0
        self.strategy, self.random_state = pickle.dumps(strategy), np.random.get_state()
        self.rows, self.history, self.best, self.partial = [], [], None, {}


def fingerprint(spec, population, seed):
    """What makes two searches the same: the search file's bytes, the population and the seed."""
    digest = hashlib.sha256(spec.text)
    digest.update(("population %d seed %d" % (population, seed)).encode())
    return digest.hexdigest()


def save(path, state):
    """Writes the checkpoint atomically (a file beside it, then a rename)."""
    with open(path + ".tmp", "wb") as stream:
        pickle.dump({"version": VERSION, "state": state}, stream)
    os.replace(path + ".tmp", path)


def load(path, expected_fingerprint):
    """The SearchState saved at path; ToolError if there is none or it is of another search."""
    if not os.path.isfile(path):
        raise ToolError("--resume: there is no %s to continue (run the search without --resume first)" % path)
    try:
        with open(path, "rb") as stream:
            saved = pickle.load(stream)
        state = saved["state"] if saved.get("version") == VERSION else None
    except (OSError, pickle.UnpicklingError, EOFError, KeyError, AttributeError, TypeError) as error:
        raise ToolError("--resume: %s is not a checkpoint of tools/optimize (%s)" % (path, error))
    if state is None:
        raise ToolError("--resume: %s is a checkpoint of another version of tools/optimize" % path)
    if state.fingerprint != expected_fingerprint:
        raise ToolError("--resume: %s is of another search: the search file, --population or --seed differ" % path)
    return state
