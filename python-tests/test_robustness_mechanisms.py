"""The robustness study's judgement on a handful of its runs (tools/robustness_study.py, seed
2026, 500 runs: the plant's constants ±30 %, Jacobi half the time, random steps), run again
through the FMUs with the native master and judged here by the yardstick: the figures and the
verdicts are those the committed CSV (docs/figures/robustness.csv) and so the README say. The
runs: the first of each communication step kind, and the first three the study puts outside
twice the bars. Then the README's paragraphs against the committed CSVs of the 500-run and the
10 000-run study, and the runs of the 10 000 in which the supervisor acted."""

import argparse
import json
import math
import subprocess
import sys

import pytest

from fmusim import REPO
from yardstick import within

sys.path.insert(0, str(REPO / "tools"))
import robustness_study as study  # noqa: E402

DIST = REPO / "dist"
CASES = study.draw_cases(500, 2026, study.nominal_plant())
ROWS = study.read_rows(REPO / "docs" / "figures" / "robustness.csv")


def run(index, *changes, cases=CASES):
    assert study.COSIM.is_file(), "built by tools/test.sh (cargo build --release -p fmu-cosim)"
    words = study.case_options(cases[index])
    for change in changes:
        words += ["--set", change]
    r = subprocess.run([str(study.COSIM), "--dist", str(DIST), "--stop", "40", "--metrics", *words],
                       capture_output=True, text=True, timeout=120)
    lines = [line for line in r.stdout.splitlines() if line.startswith("{")]
    assert lines, r.stderr[-2000:]
    return json.loads(lines[-1])


def chosen():
    first_of_step = {}
    for row in ROWS:
        first_of_step.setdefault(row["step"], int(row["run"]))
    outside = [int(r["run"]) for r in ROWS if not r["within_2x_bars"]][:3]
    return sorted(set(first_of_step.values()) | set(outside))


def test_the_csv_is_the_study_of_the_draws():
    assert len(ROWS) == 500
    for row, case in zip(ROWS, CASES):
        assert int(row["run"]) == case["run"] and row["order"] == case["order"] and row["step"] == case["step"]
    # The study judges some runs each way: its verdict is not a constant.
    verdicts = {r["within_2x_bars"] for r in ROWS}
    assert verdicts == {True, False}, verdicts


@pytest.mark.parametrize("index", chosen())
def test_a_run_of_the_study_gives_the_figures_and_the_verdict_the_csv_says(index):
    row = ROWS[index]
    m = run(index)
    assert m["status"] == row["status"] == "finished"
    for key in ("rms1", "rms2", "max_after_settle1", "max_after_settle2", "saturated1", "saturated2",
                "du_per_ms1", "du_per_ms2", "reference_stray1", "reference_stray2", "worst_error"):
        assert math.isclose(m[key], row[key], rel_tol=1e-12, abs_tol=1e-15), (key, m[key], row[key])
    assert m["supervisor_actions"] == row["supervisor_actions"]
    assert within(m, 1.0) == row["within_bars"] and within(m, 2.0) == row["within_2x_bars"]


def block(name):
    text = (REPO / "README.md").read_text()
    return text.split(f"<!-- {name}: begin -->\n", 1)[1].split(f"<!-- {name}: end -->", 1)[0]


ARGS = argparse.Namespace(stop=40.0, master="native", set=[])


def test_the_readme_says_what_the_committed_500_run_csv_says():
    assert block("robustness") == study.readme_summary(ROWS, ARGS).rstrip("\n") + "\n"


LARGE = study.read_rows(REPO / "docs" / "figures" / "robustness-10000.csv.gz")


def test_the_10000_run_csv_is_the_study_of_its_draws_and_the_readme_and_listing_say_what_it_says():
    cases = study.draw_cases(10000, 2026, study.nominal_plant())
    assert len(LARGE) == len(cases) == 10000
    for row, case in zip(LARGE, cases):
        assert int(row["run"]) == case["run"] and row["order"] == case["order"] and row["step"] == case["step"]
    # Its first 500 draws are the 500-run study's, and so are their figures.
    for small, large in zip(ROWS, LARGE):
        assert small == large, int(small["run"])
    paragraph, listing = study.large_summary(LARGE, ARGS)
    assert block("robustness-large") == paragraph.rstrip("\n") + "\n"
    assert (REPO / "docs" / "robustness-10000.md").read_text() == listing
    outside = [int(r["run"]) for r in LARGE if not r["within_2x_bars"]]
    assert outside and all(f"| {k} |" in listing for k in outside)


# The runs in which the supervisor acted, as the committed CSV says (a run re-run through the FMUs
# that gives other figures or no action fails below; none at all fails too, not a skip).
ACTED = [int(r["run"]) for r in LARGE if r["supervisor_actions"] >= 1]


@pytest.mark.parametrize("index", ACTED or [None])
def test_a_run_of_the_10000_where_the_supervisor_acted_gives_the_figures_the_csv_says(index):
    assert index is not None, "the committed 10 000-run CSV has no run in which the supervisor acted"
    row = LARGE[index]
    m = run(index, cases=study.draw_cases(10000, 2026, study.nominal_plant()))
    assert m["supervisor_actions"] == row["supervisor_actions"] >= 1
    for key in ("rms1", "rms2", "max_after_settle1", "max_after_settle2", "worst_error"):
        assert math.isclose(m[key], row[key], rel_tol=1e-12, abs_tol=1e-15), (key, m[key], row[key])
    assert within(m, 2.0) == row["within_2x_bars"] is False
