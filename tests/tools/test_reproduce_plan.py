"""tools/reproduce's plan without running walks: the figures, the flags of each run, and that
runs with the same parameters are planned once."""
import pytest

from naowalk_tools import experiments, reproduce
from naowalk_tools.errors import ToolError

BASE = {"sx": 0.035, "sy": 0.05, "ts": 1.5, "td": 0.75, "zc": 0.30, "zm": 0.05, "y-off": 0.016, "steps": 8,
        "ik": "lm", "speed-fraction": 0.5, "measure": True, "z-eps": 0.01, "angles": "reference",
        "fsr-filter": True, "fsr-noise": 0.0, "fsr-range": 0.0, "encoders": "exact", "dt": 0.001,
        "solver": "naowalk", "solver-iterations": 20, "friction": 0.9,
        "self-collision": True, "seed": 1}


def test_every_figure_of_the_sections_is_there():
    figures = experiments.figures(BASE)
    assert [f.number for f in figures] == [str(n) for n in range(10, 25)]
    assert sum(len(f.claims) for f in figures) >= 20
    for figure in figures:
        assert figure.runs, figure.number
        for claim in figure.claims:
            assert claim.text and claim.rule


def test_td_ts_ratios_keep_the_step_time_and_totals_keep_the_ratio():
    by_number = {f.number: f for f in experiments.figures(BASE)}
    for _, overrides in by_number["13"].runs:
        assert overrides["ts"] + overrides["td"] == pytest.approx(BASE["ts"] + BASE["td"])
    assert [o["td"] / o["ts"] for _, o in by_number["13"].runs] == pytest.approx([0, 0.25, 0.5, 1.0])
    paper_totals = by_number["14"].runs[:3]
    for _, overrides in paper_totals:
        assert overrides["td"] / overrides["ts"] == pytest.approx(0.5)
    assert [o["ts"] + o["td"] for _, o in paper_totals] == pytest.approx([9, 11.25, 15])
    assert by_number["14"].runs[3] == ("2.25 s (standard walk)", {})


def test_runs_equal_to_the_standard_walk_are_planned_once():
    figures = experiments.figures(BASE)
    plan = reproduce.Plan(BASE, figures)
    # sx 3.5 cm, sy 5 cm, y_off 16 mm, zc 30 cm, zm 5 cm, td/ts 0.5 and the tracking figures are the standard walk.
    for number, label in (("15", "3.5 cm"), ("16", "5 cm"), ("17", "16 mm"), ("18", "30 cm"), ("19", "5 cm"),
                          ("13", "td/ts 0.5"), ("22", "standard walk"), ("24", "speed fraction 0.5")):
        assert plan.labels[(number, label)] == "baseline", (number, label)
    assert plan.labels[("15", "2.5 cm")] == "sx=0.025"
    # Timing runs are separate walks even when their parameters are the standard walk's.
    assert plan.labels[("21", "LM, measuring")] == "standard_timing"
    assert plan.labels[("20", "LM")] == plan.labels[("21", "LM, not measuring")] == "measure=off_timing"
    names = [spec.name for spec in plan.specs(False) + plan.specs(True)]
    assert len(names) == len(set(names)) and "baseline" not in names
    assert len(set(plan.labels.values())) == len(names) + 1


def test_each_run_passes_every_parameter():
    plan = reproduce.Plan(BASE, experiments.figures(BASE))
    spec = {s.name: s for s in plan.specs(True)}["ik=nr_measure=off_timing"]
    flags = spec.flags
    assert flags[flags.index("--ik") + 1] == "nr" and "--no-measure" in flags and "--measure" not in flags
    assert flags[flags.index("--sx") + 1] == "0.035" and flags[flags.index("--fsr-filter") + 1] == "on"
    for flag, _ in reproduce.FLAG_FIELDS:
        if flag != "measure":
            assert "--" + flag in flags, flag


def test_figure_selection():
    figures = experiments.figures(BASE)
    assert [f.number for f in reproduce.select_figures(figures, "15, 10")] == ["10", "15"]
    with pytest.raises(ToolError, match="--figures"):
        reproduce.select_figures(figures, "9")


def test_walk_flags_go_to_every_run_before_its_own_settings():
    args, walk_flags = reproduce.parse_args(["--quick", "--solver", "bullet", "--g", "9.8"])
    assert args.quick and walk_flags == ["--solver", "bullet", "--g", "9.8"]
    plan = reproduce.Plan(dict(BASE, solver="bullet"), experiments.figures(BASE))
    for spec in plan.specs(False, walk_flags) + plan.specs(True, walk_flags):
        assert spec.flags[:4] == walk_flags, spec.name
        # The run's own settings come after and so win (CLI11 keeps a repeated flag's last value).
        assert spec.flags[spec.flags.index("--solver", 4) + 1] == "bullet", spec.name
    with pytest.raises(ToolError, match="--log is set per run"):
        reproduce.parse_args(["--log", "x.lcmlog"])
