"""The lower bound and the certificate of tools/torque_bound.py: the linear programme against
answers known without it, and on one payload edge of a study run against the plant itself."""

import json
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tools"))
import torque_bound as tb  # noqa: E402

STUDY = REPO / "docs/figures/robustness.csv"


def still(n, gap, b=0.0):
    """A scenario whose state never moves (A = I) and whose torque moves link 1 by b per step:
    the link errors are the fixed `gap` (n+1 × 2) plus what z does."""
    a = np.repeat(np.eye(8)[None], n, axis=0)
    bm = np.zeros((n, 8, 2))
    bm[:, 0, 0] = b
    return {"reference": np.asarray(gap, dtype=float), "state": np.zeros((n + 1, 8)),
            "torque": np.zeros((n, 2)), "a": a, "b": bm}


def test_the_programme_finds_what_is_known_without_it():
    n = 4
    gap = np.array([[0.1, 0.0], [0.3, 0.02], [0.2, -0.04], [0.0, 0.01], [0.1, 0.0]])
    meta = {"run": 0, "edge": 0.0, "steps": n, "shared": 2, "u_max": 1.0}
    # No torque acts and the start is the nominal's: the error is the gap itself.
    value, _ = tb.solve(meta, [still(n, gap)], free_start=False)
    assert value == pytest.approx(0.3, abs=1e-9)
    # A free start shifts each link's error by a constant: half the gap's range, the wider link's.
    value, (opt,) = tb.solve(meta, [still(n, gap)])
    assert value == pytest.approx(0.15, abs=1e-9)
    assert opt[0][0] == pytest.approx(0.15, abs=1e-9)
    # A torque that moves link 1 by 0.1 per unit and step, |T| <= 1, the start fixed: link 1's
    # error 0.1, 0.3 - z1, 0.2 - z2, ... with z_(k+1) = z_k + 0.1 T_k: the best is 0.1 + 0.1 = 0.2
    # at k = 1 (one step of +0.1 at most, so 0.3 - 0.1), i.e. 0.2.
    value, _ = tb.solve(meta, [still(n, gap, b=0.1)], free_start=False)
    assert value == pytest.approx(0.2, abs=1e-9)
    # Two scenarios with the torques shared throughout: the same as one scenario when they agree,
    # worse when they need opposite torques.
    other = still(n, -gap, b=0.1)
    meta_all = dict(meta, shared=n)
    together, _ = tb.solve(meta_all, [still(n, gap, b=0.1), other], free_start=False)
    apart, _ = tb.solve(dict(meta, shared=0), [still(n, gap, b=0.1), other], free_start=False)
    assert apart == pytest.approx(0.2, abs=1e-9)
    assert together == pytest.approx(0.3, abs=1e-9)
    # No variation of the torque allowed: a constant T = c, link 1's errors |0.1 c k - gap_k|,
    # the worst |0.1 c - 0.3| at k = 1 and |0.3 c| at k = 3, equal at c = 0.75: 0.225.
    value, (opt,) = tb.solve(meta, [still(n, gap, b=0.1)], free_start=False, variation=0.0)
    assert value == pytest.approx(0.225, abs=1e-9)
    assert np.allclose(opt[1][:, 0], 0.75, atol=1e-9)
    value, _ = tb.solve(meta, [still(n, gap, b=0.1)], free_start=False, limit=0.0)
    assert value == pytest.approx(0.3, abs=1e-9)


def through_the_actuator(u, memory, dz, bl):
    """Eq. (2), then the play operator of (3), written out here: the torques T the commands u
    put out."""
    out, last = [], np.asarray(memory, dtype=float)
    for c in u:
        tau = np.where(c >= dz["d_plus"], dz["m_plus"] * (c - dz["d_plus"]),
                       np.where(c <= dz["d_minus"], dz["m_minus"] * (c - dz["d_minus"]), 0.0))
        last = np.minimum(np.maximum(last, bl["m"] * (tau - bl["d_plus"])),
                          bl["m"] * (tau - bl["d_minus"]))
        out.append(last)
    return np.array(out)


def test_the_commands_put_out_the_torques_through_the_deadzone_and_the_backlash():
    torques = np.array([[1.0, -1.0], [1.5, -0.5], [1.5, -0.5], [0.2, 0.0], [-3.0, 0.0]])
    section_iv = tb.SECTION_IV_ACTUATOR
    u = tb.commands(torques, [0.0, 0.0])
    assert np.allclose(through_the_actuator(u, [0.0, 0.0], section_iv["deadzone"],
                                            section_iv["backlash"]), torques, atol=1e-12)
    # Other numbers than Section IV's: uneven break points and gaps, slopes other than 1.
    other = {"deadzone": {"enabled": True, "d_minus": -0.3, "d_plus": 0.05, "m_minus": 0.8,
                          "m_plus": 1.25},
             "backlash": {"enabled": True, "d_minus": -0.02, "d_plus": 0.2, "m": 0.9}}
    u = tb.commands(torques, [0.4, -0.2], other)
    assert np.allclose(through_the_actuator(u, [0.4, -0.2], other["deadzone"], other["backlash"]),
                       torques, atol=1e-12)
    assert not np.allclose(u, tb.commands(torques, [0.4, -0.2])), "the numbers are used"
    # Both off: the commands are the torques.
    off = {"deadzone": dict(other["deadzone"], enabled=False),
           "backlash": dict(other["backlash"], enabled=False)}
    assert np.array_equal(tb.commands(torques, [0.0, 0.0], off), torques)


@pytest.fixture(scope="module")
def window(tmp_path_factory):
    """The edge at which run 494 of the study leaves the heavy payload (5.52 s), a short window:
    one of the edges where the default still misses (docs/figures/torque-bound.csv)."""
    out = tmp_path_factory.mktemp("windows")
    tb.example(STUDY, out, "--runs", "494", "--pre", "0.05", "--post", "0.25")
    stems = sorted(out.glob("run-494-edge-*.json"))
    metas = [json.loads(s.read_text()) for s in stems]
    stem = next(s for s, m in zip(stems, metas) if abs(m["edge"] - 5.5227) < 0.01)
    meta, scenarios = tb.read_window(stem.with_suffix(""))
    return meta, scenarios, out


def test_the_bound_is_below_what_the_controller_did_and_holds_in_the_plant(window):
    meta, scenarios, work = window
    assert meta["scale_before"] > 2.5 and meta["scale_after"] == 1.0
    controller = tb.nominal_error(scenarios[0])
    assert controller > 0.04, "the default controller's error at this edge is what the bound is for"
    # The controller's own run is a candidate of every programme, so none is above it.
    told, _ = tb.solve(meta, scenarios[:1])
    causal, _ = tb.solve(meta, scenarios)
    late, _ = tb.solve(meta, scenarios, delay=20)
    fixed, _ = tb.solve(meta, scenarios, delay=20, free_start=False)
    # Each more constrained than the one before; the controller's own run (its two scenarios
    # share their torques up to the edge, not after it) is a candidate of the causal programme.
    assert told <= causal + 1e-9 <= late + 2e-9 <= fixed + 3e-9
    assert causal <= max(controller, tb.nominal_error(scenarios[1])) + 1e-9
    # The bound's optimum, linearised again about its replay, holds in eq. (1) itself.
    values, replayed, _ = tb.optimise(STUDY, meta, scenarios, work, 2)
    assert values[0] == pytest.approx(causal, abs=1e-9), "the first programme is about the nominal"
    assert abs(replayed - values[-1]) < 1e-3, (values, replayed)
    assert values[-1] < 0.04


def test_the_certificate_is_reached_by_commands_in_the_plant(window):
    meta, scenarios, work = window
    options = tb.certificate_options(meta)
    # As docs/paper-notes.md states it: told apart 20 ms after the edge, 0.02 N·m per ms.
    assert options["delay"] * meta["h"] == pytest.approx(0.020)
    assert options["variation"] == pytest.approx(0.02 * meta["steps"] * meta["h"] * 1e3)
    _, replayed, moved = tb.optimise(STUDY, meta, scenarios, work, 2, **options)
    for s_index, s in enumerate(moved):
        u = tb.commands(s["torque"], meta["memory"], meta["actuator"])
        assert np.max(np.abs(u)) <= meta["u_max"] - 0.1 + 1e-9
        r = tb.replay(STUDY, meta, s_index, scenarios[s_index]["state"][0], u, work,
                      drive="command:{},{}".format(*meta["memory"]), linearised=False)
        # The commands through the plant's own deadzone and backlash give the torques.
        assert np.allclose(r["torque"], s["torque"], atol=1e-9)
        assert tb.largest_error(r, s["reference"]) == pytest.approx(
            tb.largest_error(s, s["reference"]), abs=1e-9)
    # The certificate starts from the controller's own state and must beat its error here.
    assert replayed < tb.nominal_error(scenarios[0])
