"""The FMI 3.0 FMUs are the FMI 2.0 FMUs in the other standard (issue 12): the Fig. 3 closed
loop through fmpy's FMU3Slave (1 ms, 40 s) equals the FMU2Slave run bit for bit, and so does the
plant alone under an input signal through fmpy's simulate_fmu (disturbances, noise, deadzone and
backlash on)."""

import numpy as np
from fmpy import simulate_fmu

from closed_loop import simulate
from fmusim import fmu_path

HEADLINE = {"disturbance.atan_gain": 0.01}


def test_the_fig3_closed_loop_is_bit_identical_in_both_versions():
    fmi2 = simulate(stop=40.0, plant_params=HEADLINE, version=2)
    fmi3 = simulate(stop=40.0, plant_params=HEADLINE, version=3)
    assert fmi2.status == fmi3.status == "finished"
    assert fmi2.columns == fmi3.columns
    assert fmi2.data.shape == fmi3.data.shape == (40_001, len(fmi2.columns))
    assert np.array_equal(fmi2.data, fmi3.data)
    # Not a loop that stands still: the arm follows the square wave.
    assert np.ptp(fmi2.data[:, fmi2.columns.index("theta1")]) > 2.0


def test_the_plant_under_an_input_signal_is_bit_identical_in_both_versions():
    t = np.arange(0.0, 10.0, 0.5)
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("u1", np.float64), ("u2", np.float64)])
    signal["time"], signal["u1"], signal["u2"] = t, 0.9 * np.sin(t), -0.7 * np.cos(0.6 * t)
    outputs = ["theta1", "theta2", "theta5", "theta6", "tau1", "T1", "T2"]
    runs = [simulate_fmu(str(fmu_path("FlexibleJointPlant", version)), stop_time=10.0, output_interval=0.001,
                         input=signal, output=outputs, start_values={"noise.seed": 3})
            for version in (2, 3)]
    assert len(runs[0]) == len(runs[1]) == 10_001
    for name in ["time"] + outputs:
        assert np.array_equal(runs[0][name], runs[1][name]), name
    assert np.ptp(runs[0]["theta1"]) > 0.1
