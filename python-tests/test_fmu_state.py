"""FMU state of both FMUs through fmpy, in FMI 2.0 and FMI 3.0: the Fig. 3 closed loop restored
at t = 10 s continues bit-identically (plant noise, controller weights, filters and sample clock
included), also from bytes written by another process; bad bytes are refused."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from fmusim import slave

H = 0.001
HERE = Path(__file__).resolve().parent


VERSIONS = pytest.mark.parametrize("version", [2, 3], ids=["fmi2", "fmi3"])


class Loop:
    """Plant + controller of FMI `version`, the master order of closed_loop.py."""

    def __init__(self, version=2):
        self.plant = slave("FlexibleJointPlant", version, instance_name="plant")
        self.ctrl = slave("FlexibleJointController", version, instance_name="controller")
        self.plant.initialize(**{"disturbance.atan_gain": 0.01})
        self.ctrl.initialize()
        self.t = 0.0

    def run(self, n):
        out = []
        for _ in range(n):
            y = self.plant.get("theta1", "theta2")
            self.ctrl.set(y1=y[0], y2=y[1])
            u = self.ctrl.get("u1", "u2")
            self.plant.set(u1=u[0], u2=u[1])
            for s in (self.ctrl, self.plant):
                s.do_step(self.t, H)
            self.t += H
            out.append(y + u)
        return np.array(out)

    def save(self):
        return [s.save_state() for s in (self.plant, self.ctrl)], self.t

    def restore(self, saved):
        blobs, t = saved
        for s, blob in zip((self.plant, self.ctrl), blobs):
            s.restore_state(blob)
        self.t = t

    def free(self):
        self.plant.free()
        self.ctrl.free()


@VERSIONS
def test_restore_at_10_s_is_bit_identical_in_process(version):
    loop = Loop(version)
    try:
        loop.run(10000)
        saved = loop.save()
        reference = loop.run(1000)  # across the square wave's edge at t = 10 s
        loop.restore(saved)
        again = loop.run(1000)
        assert np.array_equal(reference, again)
        assert np.abs(reference).max() > 0.5  # the arm moves
    finally:
        loop.free()


WRITER = r"""
import sys
sys.path.insert(0, sys.argv[1])
from test_fmu_state import Loop
loop = Loop(int(sys.argv[3]))
loop.run(10000)
(blobs, t) = loop.save()
for name, blob in zip(("plant", "controller"), blobs):
    open(sys.argv[2] + "." + name, "wb").write(blob)
loop.free()
"""


@VERSIONS
def test_restore_from_bytes_written_by_another_process(tmp_path, version):
    subprocess.run([sys.executable, "-c", WRITER, str(HERE), str(tmp_path / "state"), str(version)],
                   check=True)
    blobs = [(tmp_path / f"state.{n}").read_bytes() for n in ("plant", "controller")]
    loop = Loop(version)
    try:
        loop.run(10000)
        saved_t = loop.t
        reference = loop.run(500)
        fresh = Loop(version)
        try:
            fresh.restore((blobs, saved_t))
            assert np.array_equal(fresh.run(500), reference)
        finally:
            fresh.free()
    finally:
        loop.free()


@VERSIONS
def test_a_state_of_the_other_fmu_or_version_is_refused(version):
    loop, other = Loop(version), Loop(5 - version)
    try:
        loop.run(10)
        (plant_blob, _), _ = loop.save()
        (other_version_blob, _), _ = other.save()
        with pytest.raises(FMICallException):
            loop.ctrl.restore_state(plant_blob)
        assert "belongs to the FMU" in loop.ctrl.errors()[-1][2]
        with pytest.raises(FMICallException):
            loop.plant.restore_state(other_version_blob)  # the same model, the other standard
        assert "belongs to the FMU" in loop.plant.errors()[-1][2]
        if version == 2:
            loop.run(10)  # still usable (FMI 3.0: the errors terminated the instances)
    finally:
        loop.free()
        other.free()
