"""dist/FlexibleJointLoop.ssp, the closed loop as an SSP 1.0 package, loaded and simulated by
fmpy's SSP support and by libcosimpy, against the python-tests master.

Master ordering does not matter: the controller's u at t_k was computed at the end of the step
before, so fmpy's `simulate_ssp` (every component stepped, then the outputs copied to the inputs:
Jacobi), libcosim and the python-tests master (Gauss-Seidel) run the same loop. fmpy's SSP
runner adds the step to its time (`time += step_size`): with the same time points the python
master gives the same bits. libcosim counts time in integer nanoseconds, so its communication
points differ from k·h in the last bits; the loop amplifies last bits (docs/performance.md,
"Last bits": 1e-12 rad grows to a few mrad within 5-8 s), so against it the first second agrees
to 1e-9 rad and the whole run meets the headline bars."""

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import ParameterSet, read_ssd

from closed_loop import simulate
from fmusim import DIST

SSP = DIST / "FlexibleJointLoop.ssp"
STOP = 10.0


def ssp_parameter_set():
    """The parameter bindings of the SSD as the parameter set fmpy's simulate_ssp applies."""
    ssd = read_ssd(str(SSP))
    ps = ParameterSet(name="from the SSD")
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    p.name = f"{component.name}.{p.name}"
                    ps.parameters.append(p)
    return ssd, ps


@pytest.fixture(scope="module")
def fmpy_ssp_run():
    _, ps = ssp_parameter_set()
    return simulate_ssp(str(SSP), stop_time=STOP, step_size=0.001, parameter_set=ps)


@pytest.fixture(scope="module")
def master_run():
    return simulate(stop=STOP, plant_params={"disturbance.atan_gain": 0.01})


@pytest.fixture(scope="module")
def accumulated_master_run():
    """The python master at fmpy's SSP time points: t_(k+1) = t_k + h."""
    return simulate(stop=STOP, plant_params={"disturbance.atan_gain": 0.01}, order="jacobi",
                    steps=(0.001, 0.001, 0))


def test_the_ssd_is_valid_and_complete():
    ssd, ps = ssp_parameter_set()  # read_ssd validates against the SSP 1.0 schema
    assert ssd.version == "1.0"
    assert [c.name for c in ssd.system.elements] == ["plant", "controller"]
    assert len(ssd.system.connections) == 4
    assert [(p.name, float(p.value)) for p in ps.parameters] == [("plant.disturbance.atan_gain", 0.01)]


def test_fmpy_simulates_the_ssp_and_agrees_with_the_master_bit_for_bit(fmpy_ssp_run, accumulated_master_run):
    r, m = fmpy_ssp_run, accumulated_master_run
    # simulate_ssp records each row after the step from `time`; the master records at the
    # start of a step: row k of the SSP is row k + 1 of the master.
    n = min(len(r), len(m.data) - 1)
    assert n >= int(STOP / 0.001) - 1
    for j in (1, 2):
        assert np.array_equal(r[f"plant.theta{j}"][:n], m[f"theta{j}"][1:n + 1]), j
        assert np.array_equal(r[f"controller.u{j}"][:n], m[f"u{j}"][1:n + 1]), j
        e = r[f"plant.theta{j}"][:n] - m[f"theta_ref{j}"][1:n + 1]  # the user's reference
        assert np.abs(e[m["time"][1:n + 1] >= 2.0]).max() < 0.02, j


def test_libcosim_loads_and_simulates_the_ssp(master_run, capfd):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    ex = CosimExecution.from_ssp_file(str(SSP), step_size=int(1e6))
    assert ex.num_slaves() == 2
    names = {s.name.decode(): s.index for s in ex.slave_infos()}
    plant, ctrl = names["plant"], names["controller"]
    pv = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=plant)}
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    theta = []
    for _ in range(int(STOP / 0.1)):
        assert ex.step(step_count=100)
        theta.append(obs.last_real_values(slave_index=plant, variable_references=[pv["theta1"], pv["theta2"]]))
    # The SSD's parameter set reached the plant.
    assert obs.last_real_values(slave_index=plant, variable_references=[pv["disturbance.atan_gain"]]) == [0.01]
    theta = np.array(theta)
    times = np.arange(1, len(theta) + 1) * 0.1
    for j in (1, 2):
        master = np.interp(times, master_run["time"], master_run[f"theta{j}"])
        diff = np.abs(theta[:, j - 1] - master)
        print(f"joint {j}: max |theta_libcosim - theta_master| = {diff[times <= 1.0].max():.2e} rad "
              f"up to 1 s, {diff.max():.2e} rad over {STOP} s")
        assert diff[times <= 1.0].max() < 1e-9, j
        # Later the difference is the loop's amplification of last bits: the size of its
        # hunting around the hold positions, within the headline bar on the error.
        assert diff.max() < 0.02, (j, diff.max())
    err = capfd.readouterr().err.lower()
    assert "[error]" not in err and "[warning]" not in err
