"""The rules that turn run statistics into agree / disagree verdicts (tools/reproduce).

A verdict is True (the simulation agrees with the paper's finding), False (it does not) or None
(not decidable: a run is missing or has no margin). Stability is ranked by a score: a run that
fell is less stable than any run that did not; between runs with the same outcome, the one whose
statistic is larger by more than a tolerance is the more stable, and closer values are a tie
(no order)."""
import math

# Two settings "differ little" when the spread of their margin statistic is at most this
# fraction of its mean.
SIMILAR_FRACTION = 0.25


def score(fell, value):
    """Stability score of a run: (1 if it did not fall else 0, value), or None if value is
    missing or NaN. Larger value = more stable."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return None
    return (0 if fell else 1, value)


def more_stable(a, b, tolerance):
    """True if score a ranks above score b: a did not fall and b did, or both did the same and
    a's value exceeds b's by more than tolerance (closer values are a tie)."""
    if a[0] != b[0]:
        return a[0] > b[0]
    return a[1] - b[1] > tolerance


def _defined(scores, labels):
    return all(scores.get(label) is not None for label in labels)


def is_least_stable(scores, label, tolerance=0.0):
    """True if scores[label] ranks below every other score."""
    if not _defined(scores, scores):
        return None
    return all(more_stable(other, scores[label], tolerance) for name, other in scores.items() if name != label)


def is_most_stable(scores, label, tolerance=0.0):
    """True if scores[label] ranks above every other score."""
    if not _defined(scores, scores):
        return None
    return all(more_stable(scores[label], other, tolerance) for name, other in scores.items() if name != label)


def is_ordered(scores, labels, tolerance=0.0):
    """True if each score along labels ranks above the next (most stable first)."""
    if not _defined(scores, labels):
        return None
    return all(more_stable(scores[a], scores[b], tolerance) for a, b in zip(labels, labels[1:]))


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
