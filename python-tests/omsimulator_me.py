"""The closed loop as an SSP that OMSimulator builds with its own API and then imports and runs: the
plant as Model Exchange in a strongly coupled system under OMSimulator's CVode, the controller as
Co-Simulation at 1 ms (OMSimulator's Python `SSP` API cannot build this: with one component that
has a solver it makes the root strongly coupled). The script runs in a Python process of its own
with OMSimulator's package on the path; it writes loop_me.ssp and loop_me.csv into its working
directory and prints "SSP DONE" at the end."""

import textwrap

SCRIPT = """
    import ctypes, json, sys, tempfile
    from OMSimulator import Capi
    from OMSimulator.capi import Status
    import OMSimulator
    library = ctypes.CDLL(str(__import__("pathlib").Path(OMSimulator.__file__).parent.parent / "libOMSimulator.so"))
    plant, controller, stop = {plant!r}, {controller!r}, {stop!r}
    Capi.setCommandLineOption("--suppressPath=true")
    Capi.setTempDirectory(tempfile.mkdtemp())
    def ok(status, what):
        if status not in (Status.ok, 0):
            sys.exit(f"{{what}} failed: {{status}}")
    # Built with OMSimulator's own API: a weakly coupled root (the controller, Co-Simulation)
    # and a strongly coupled system "mechanics" (the plant, Model Exchange, under CVode) with
    # connectors, then exported to an SSP ...
    ok(Capi.newModel("loop"), "newModel")
    ok(Capi.addSystem("loop.root", 1), "root")
    ok(Capi.addSystem("loop.root.mechanics", 2), "mechanics")
    ok(Capi.setSolver("loop.root.mechanics", 3), "cvode")
    ok(Capi.setTolerance("loop.root.mechanics", 1e-8), "tolerance")
    ok(Capi.addSubModel("loop.root.controller", controller), "controller")
    ok(Capi.addSubModel("loop.root.mechanics.plant", plant), "plant")
    for name, causality in (("theta1", 1), ("theta2", 1), ("u1", 0), ("u2", 0)):
        ok(Capi.addConnector(f"loop.root.mechanics.{{name}}", causality, 0), name)
    for a, b in (("mechanics.plant.theta1", "mechanics.theta1"), ("mechanics.plant.theta2", "mechanics.theta2"),
                 ("mechanics.u1", "mechanics.plant.u1"), ("mechanics.u2", "mechanics.plant.u2"),
                 ("mechanics.theta1", "controller.y1"), ("mechanics.theta2", "controller.y2"),
                 ("controller.u1", "mechanics.u1"), ("controller.u2", "mechanics.u2")):
        ok(Capi.addConnection("loop.root." + a, "loop.root." + b), a)
    ok(Capi.setFixedStepSize("loop.root", 1e-3), "step")
    ok(Capi.setStopTime("loop", stop), "stop")
    setters = {{"float": Capi.setReal, "int": Capi.setInteger, "bool": Capi.setBoolean}}
    for where, values in (("mechanics.plant", {plant_params!r}), ("controller", {controller_params!r})):
        for name, value in values.items():
            ok(setters[type(value).__name__](f"loop.root.{{where}}.{{name}}", value), name)
    ok(library.oms_export(b"loop", b"loop_me.ssp"), "export")
    Capi.delete("loop")
    # ... which OMSimulator imports and simulates.
    name = ctypes.c_char_p()
    ok(library.oms_importFile(b"loop_me.ssp", ctypes.byref(name)), "import")
    model = name.value.decode()
    ok(Capi.setResultFile(model, "loop_me.csv", 1), "result file")
    ok(Capi.instantiate(model), "instantiate")
    ok(Capi.initialize(model), "initialize")
    ok(Capi.simulate(model), "simulate")
    ok(Capi.terminate(model), "terminate")
    Capi.delete(model)
    print("SSP DONE")
"""


def ssp_script(plant, controller, stop, plant_params, controller_params):
    """The script for the plant FMU `plant`, the controller FMU `controller`, `stop` seconds, and
    the start values (typed: float, int, bool) of each."""
    return textwrap.dedent(SCRIPT.format(plant=str(plant), controller=str(controller), stop=stop,
                                         plant_params=dict(plant_params), controller_params=dict(controller_params)))
