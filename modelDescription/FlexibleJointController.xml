<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="FlexibleJointController"
  guid="@GUID@"
  description="Controller of the flexible-joint manipulator from the link angles only (Chatlatanagulchai and Meckl, Section III): sampled, with the Section IV reference and input saturation"
  author="flexible-joint-fmu developers"
  version="0.1.0"
  generationTool="flexible-joint-fmu build.rs"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="FlexibleJointController"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="rad/s3"><BaseUnit s="-3" rad="1"/></Unit>
    <Unit name="1"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization and other events"/>
    <Category name="logStatusWarning" description="Warnings: the tracking alarm"/>
    <Category name="logStatusDiscard" description="Steps that could not be completed (fmi2Discard)"/>
    <Category name="logStatusError" description="Errors: refused calls and bad arguments (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="40" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="y1" valueReference="0" description="Measured link angle theta1 (y1 = x11): connect to the plant's theta1" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="y2" valueReference="1" description="Measured link angle theta2 (y2 = x12): connect to the plant's theta2" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="r1" valueReference="2" description="External command for joint 1, shaped by the prefilter (used when reference_source = 1)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="r2" valueReference="3" description="External command for joint 2, shaped by the prefilter (used when reference_source = 1)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="u1" valueReference="4" description="Torque command u1 of the present sample, saturated at +-u_max (computed from the present y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="u2" valueReference="5" description="Torque command u2 of the present sample, saturated at +-u_max (computed from the present y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="theta_d1" valueReference="6" description="Reference theta_d1 of the present sample (Section IV: square wave through 1/(s+2)^3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="theta_d2" valueReference="7" description="Reference theta_d2 of the present sample" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="tracking_error1" valueReference="8" description="Tracking error y1 - theta_d1 of the present sample" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tracking_error2" valueReference="9" description="Tracking error y2 - theta_d2 of the present sample" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="saturation_fraction" valueReference="10" description="Fraction of the samples so far with |u| at u_max (health)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="saturated" valueReference="11" description="True when |u1| or |u2| is at u_max in the present sample (health)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="tracking_alarm" valueReference="12" description="True once |y - theta_d| has passed error_threshold on a joint (health; logged as a warning with the time)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="control_law" valueReference="13" description="1 = link-angle PD baseline (the paper's backstepping HODNN law, 0, arrives with issue 3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="sample_period" valueReference="14" description="Controller sample period (Section IV: 1 ms); fmi2DoStep runs every sample instant inside the step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" start="0.001"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="u_max" valueReference="15" description="Input saturation limit +-u_max (Section IV: 15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="15"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="reference_source" valueReference="16" description="0 = square wave of Section IV through the prefilter, 1 = external command r1, r2 through the unit-gain prefilter" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="reference_amplitude" valueReference="17" description="Amplitude of the zero-mean square wave (Section IV: 10; theta_d = amplitude/pole^3 = 1.25 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s3" start="10"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="reference_period" valueReference="18" description="Period of the square wave (Section IV: 20 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="reference_pole" valueReference="19" description="Pole p of the prefilter 1/(s+p)^3 (Section IV: 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="error_threshold" valueReference="20" description="Tracking error |y - theta_d| that raises tracking_alarm and a warning" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0" start="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="pd_kp1" valueReference="21" description="PD baseline: proportional gain of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="pd_kp2" valueReference="22" description="PD baseline: proportional gain of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="pd_kd1" valueReference="23" description="PD baseline: derivative gain of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.3"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="pd_kd2" valueReference="24" description="PD baseline: derivative gain of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.06"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="pd_derivative_time_constant" valueReference="25" description="PD baseline: time constant of the filter on the differenced link angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.01"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="1 2 3 4"/>
      <Unknown index="6" dependencies="1 2 3 4"/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies="1"/>
      <Unknown index="10" dependencies="2"/>
      <Unknown index="11" dependencies="1 2 3 4"/>
      <Unknown index="12" dependencies="1 2 3 4"/>
      <Unknown index="13" dependencies="1 2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
