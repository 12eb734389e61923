"""The rules that turn run statistics into agree / disagree verdicts (tools/reproduce).

A verdict is True (the simulation agrees with the paper's finding), False (it does not) or None
(not decidable: a run is missing or has no margin). Stability is ranked by a score: a run that
fell is less stable than any run that did not; between runs with the same outcome, the larger
margin statistic (the 5th percentile of the margin over the walking cycles, unless a rule says
otherwise) is the more stable."""
import math

# Two settings "differ little" when the spread of their margin statistic is at most this
# fraction of its mean.
SIMILAR_FRACTION = 0.25


def score(fell, value):
    """Stability score (comparable tuple) of a run, or None if value is missing or NaN."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return None
    return (0 if fell else 1, value)


def _defined(scores, labels):
    return all(scores.get(label) is not None for label in labels)


def is_least_stable(scores, label):
    """True if scores[label] is below every other score."""
    if not _defined(scores, scores):
        return None
    return all(scores[label] < other for name, other in scores.items() if name != label)


def is_most_stable(scores, label):
    """True if scores[label] is above every other score."""
    if not _defined(scores, scores):
        return None
    return all(scores[label] > other for name, other in scores.items() if name != label)


def is_ordered(scores, labels):
    """True if the scores strictly decrease along labels (most stable first)."""
    if not _defined(scores, labels):
        return None
    return all(scores[a] > scores[b] for a, b in zip(labels, labels[1:]))


def are_similar(values, fraction=SIMILAR_FRACTION):
    """True if max - min of values is at most fraction x their mean absolute value."""
    values = list(values)
    if not values or any(v is None or math.isnan(v) for v in values):
        return None
    mean = sum(abs(v) for v in values) / len(values)
    return (max(values) - min(values)) <= fraction * mean


def all_true(*verdicts):
    """True if every verdict is True, None if any is None, else False."""
    if any(v is None for v in verdicts):
        return None
    return all(verdicts)


def less(a, b):
    """a < b as a verdict (None if either is missing or NaN)."""
    if a is None or b is None or math.isnan(a) or math.isnan(b):
        return None
    return a < b


def word(verdict):
    """The report's word for a verdict."""
    return {True: "yes", False: "no", None: "n/a"}[verdict]
