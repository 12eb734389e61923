"""The report's causes of disagreement (causes.py): each mechanism belongs to a finding that
exists, every decisive no is listed with its cause and every yes is not, and the diagnosis reads
the verdicts and the ranked values."""
import types

from test_reproduce_plan import BASE
from naowalk_tools import causes, experiments, reproduce

MEASURED, TRUTH = experiments.MEASURED, experiments.GROUND_TRUTH


def test_every_mechanism_belongs_to_a_finding():
    texts = {claim.text for figure in experiments.figures(BASE) for claim in figure.claims}
    assert set(causes.MECHANISMS) <= texts, set(causes.MECHANISMS) - texts
    assert all(text.strip() for text in causes.MECHANISMS.values())


def _run(p5, near_edge=0.1, minimum=0.0):
    stats = {MEASURED: {"p5": p5, "mean": 0.01, "min": minimum, "near_edge": near_edge},
             TRUTH: {"p5": p5, "mean": 0.03, "min": minimum, "near_edge": near_edge}}
    summary = {"cop_error_double_support_mean_m": 0.1, "cop_error_single_support_mean_m": 0.015}
    return types.SimpleNamespace(log=object(), fell=False, diverged=False, result=types.SimpleNamespace(summary=summary),
                                 stat=lambda source, name: stats[source][name])


def test_diagnosis_names_a_floored_statistic_a_tie_and_the_true_margin_agreeing():
    claim = experiments.least_claim("a finding", "a", ["a", "b"], "p5")
    floored = {"a": _run(0.0), "b": _run(0.0)}
    text = causes.diagnosis(claim, floored, {MEASURED: False, TRUTH: False})
    assert "5th-percentile margin is 0 in every run" in text and "true margin agrees" not in text
    tied = {"a": _run(0.0102), "b": _run(0.0100)}
    assert "measured 5th-percentile margin lie within the tie tolerance" in causes.diagnosis(claim, tied, {MEASURED: False, TRUTH: True})
    assert "true margin agrees" in causes.diagnosis(claim, tied, {MEASURED: False, TRUTH: True})
    apart = {"a": _run(0.002), "b": _run(0.010)}
    assert causes.diagnosis(claim, apart, {MEASURED: False, TRUTH: False}) == ""


def test_explain_gives_the_nao_mechanism_and_each_runs_numbers():
    claim = experiments.least_claim("Where the margin dips, zm 7.5 cm becomes unstable", "a", ["a", "b"], "min")
    runs = {"a": _run(0.0, near_edge=0.25), "b": _run(0.0)}
    nao = causes.explain(claim, runs, {MEASURED: False, TRUTH: False}, "nao")
    assert causes.FLOOR in nao
    assert "a: walked, FSR CoP error 100.0 mm in double and 15.0 mm in single support, true CoP on the edge " \
           "in 25.0 % of the cycles" in nao
    assert causes.FLOOR not in causes.explain(claim, runs, {MEASURED: False, TRUTH: False}, "ideal")


def test_the_report_lists_every_decisive_no_with_its_cause():
    def robot(name, verdicts):
        claims = [experiments.Claim("finding %d" % n, "rule", lambda runs, source, v=v: v[source],
                                    lambda runs: "", sources=tuple(v)) for n, v in enumerate(verdicts)]
        figure = experiments.Figure("13", "a figure", "margin", [("a", {})], claims)
        return types.SimpleNamespace(robot=name, figures=[figure], runs_by_figure={"13": {}})
    robots = [robot("nao", [{MEASURED: False, TRUTH: True}, {MEASURED: True, TRUTH: False}, {TRUTH: False}]),
              robot("ideal", [{MEASURED: True, TRUTH: True}])]
    lines = reproduce._cause_lines(robots)
    listed = [line for line in lines if line.startswith("- **Figure 13**")]
    assert [line.split(":")[0] for line in listed] == ["- **Figure 13**, *finding 0*", "- **Figure 13**, *finding 2*"]
    assert "The simulation's true margin agrees with the finding" in listed[0]
    assert lines[lines.index("### ideal") + 2] == "(none)"
