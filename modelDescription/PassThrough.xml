<?xml version="1.0" encoding="UTF-8"?>
<!-- The one declaration of every variable of the PassThrough FMU (dist/bench/ only): build.rs
     writes the FMI 2.0 modelDescription.xml, the value references, the variable table and the
     get/set binding from it (docs/architecture.md). -->
<Model name="PassThrough"
       description="A trivial model built from the same FMI layer as the project's FMUs: out = in. For measuring the floor of a master's per-step cost (tools/bench_fmpy.py)"
       stopTime="40" stepSize="0.001">
  <LogCategory name="logEvents" description="Initialization and other events"/>
  <LogCategory name="logStatusWarning" description="Warnings"/>
  <LogCategory name="logStatusDiscard" description="Steps that could not be completed (fmi2Discard)"/>
  <LogCategory name="logStatusError" description="Errors: refused calls and bad arguments (always logged)"/>
  <LogCategory name="logStatusFatal" description="Fatal errors (always logged)"/>

  <Inputs>
    <Real name="in{I}" size="2" start="0" set="self.inputs[{i}]" description="Input {I}"/>
  </Inputs>
  <Outputs>
    <Real name="out{I}" size="2" get="self.inputs[{i}]" dependsOn="in{I}" description="Output {I} = input {I}"/>
  </Outputs>
</Model>
