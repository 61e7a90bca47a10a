"""dist/FlexibleJointLoop.ssp, the closed loop as an SSP 1.0 package, loaded and simulated by
fmpy's SSP support and by libcosimpy, against the python-tests master.

Master ordering: fmpy's `simulate_ssp` steps every component, then copies outputs to inputs
(Jacobi), so the plant gets each sample's u one communication step late. libcosim also steps
every component first, but then transfers the connections one by one (get, set), so the
controller may see this step's y before its u is read. The python-tests master sets y, reads
u, then steps (Gauss-Seidel), without delay. The tolerance, 0.01 rad over 10 s, is what one
sample of delay (1 ms) costs the link angles (measured: 4e-3 and 7e-3 rad for fmpy's SSP)."""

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


def test_the_ssd_is_valid_and_complete():
    ssd, ps = ssp_parameter_set()  # read_ssd validates against the SSP 1.0 schema
    assert ssd.version == "1.0"
    assert [c.name for c in ssd.system.elements] == ["plant", "controller"]
    assert len(ssd.system.connections) == 4
    assert [(p.name, float(p.value)) for p in ps.parameters] == [("plant.disturbance.atan_gain", 0.01)]


def test_fmpy_simulates_the_ssp_and_agrees_with_the_master(fmpy_ssp_run, master_run):
    r = fmpy_ssp_run
    t = r["time"] + 0.001  # simulate_ssp records each row after the step from `time`
    for j in (1, 2):
        e = r[f"plant.theta{j}"] - r[f"controller.theta_d{j}"]
        assert np.abs(e[t >= 2.0]).max() < 0.05, j
        master = np.interp(t, master_run["time"], master_run[f"theta{j}"])
        diff = np.abs(r[f"plant.theta{j}"] - master).max()
        print(f"joint {j}: max |theta_ssp - theta_master| = {diff:.2e} rad")
        assert diff < 0.01, (j, diff)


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
        diff = np.abs(theta[:, j - 1] - master).max()
        print(f"joint {j}: max |theta_libcosim - theta_master| = {diff:.2e} rad")
        assert diff < 0.01, (j, diff)
    err = capfd.readouterr().err.lower()
    assert "[error]" not in err and "[warning]" not in err
