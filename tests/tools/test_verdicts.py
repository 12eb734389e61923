"""The verdict rules of tools/reproduce on hand-made scores (each rule both ways)."""
import math

from naowalk_tools import verdicts


def test_a_fall_ranks_below_any_walk():
    assert verdicts.score(True, 0.05) < verdicts.score(False, -0.01)
    assert verdicts.score(False, 0.02) < verdicts.score(False, 0.03)
    assert verdicts.score(False, math.nan) is None and verdicts.score(False, None) is None


def test_least_and_most_stable():
    scores = {"a": verdicts.score(False, 0.02), "b": verdicts.score(False, 0.03), "c": verdicts.score(True, 0.04)}
    assert verdicts.is_least_stable(scores, "c") is True
    assert verdicts.is_least_stable(scores, "a") is False
    assert verdicts.is_most_stable(scores, "b") is True
    assert verdicts.is_most_stable(scores, "c") is False
    scores["d"] = None
    assert verdicts.is_least_stable(scores, "c") is None


def test_ties_do_not_count_as_an_order():
    scores = {"a": verdicts.score(False, 0.02), "b": verdicts.score(False, 0.02)}
    assert verdicts.is_least_stable(scores, "a") is False
    assert verdicts.is_ordered(scores, ["a", "b"]) is False
    close = {"a": verdicts.score(False, 0.0200), "b": verdicts.score(False, 0.0204)}
    assert verdicts.is_least_stable(close, "a") is True
    assert verdicts.is_least_stable(close, "a", tolerance=5e-4) is False
    assert verdicts.is_most_stable(close, "b", tolerance=3e-4) is True
    # A fall ranks lowest whatever the tolerance.
    fell = {"a": verdicts.score(True, 0.03), "b": verdicts.score(False, 0.0301)}
    assert verdicts.is_least_stable(fell, "a", tolerance=0.01) is True


def test_order():
    scores = {"5": verdicts.score(False, 0.03), "5.5": verdicts.score(False, 0.02), "6": verdicts.score(True, 0.05)}
    assert verdicts.is_ordered(scores, ["5", "5.5", "6"]) is True
    assert verdicts.is_ordered(scores, ["5.5", "5", "6"]) is False
    assert verdicts.is_ordered(dict(scores, **{"6": None}), ["5", "5.5", "6"]) is None


def test_similar():
    assert verdicts.are_similar([0.020, 0.022, 0.024]) is True    # spread 4 mm <= 25 % of 22 mm
    assert verdicts.are_similar([0.010, 0.020]) is False          # spread 10 mm > 25 % of 15 mm
    assert verdicts.are_similar([0.02, math.nan]) is None


def test_combinations():
    assert verdicts.all_true(True, True) is True
    assert verdicts.all_true(True, False) is False
    assert verdicts.all_true(False, None) is None
    assert verdicts.less(1.0, 2.0) is True and verdicts.less(2.0, 1.0) is False
    assert verdicts.less(math.nan, 1.0) is None
    assert [verdicts.word(v) for v in (True, False, None)] == ["yes", "no", "n/a"]
