<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="FlexibleJointPlant"
  guid="@GUID@"
  description="Two-link flexible-joint manipulator of Chatlatanagulchai and Meckl, eq. (1) with the Section IV numbers, actuator deadzone (2), backlash (3), additive disturbances and payload changes"
  author="flexible-joint-fmu developers"
  version="0.1.0"
  generationTool="flexible-joint-fmu build.rs"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="FlexibleJointPlant"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, payload switches and other events"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Steps that could not be completed (fmi2Discard)"/>
    <Category name="logStatusError" description="Errors: refused calls and bad arguments (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="40" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u1" valueReference="0" description="Commanded torque u1 of motor 1, before deadzone (2) and backlash (3)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="u2" valueReference="1" description="Commanded torque u2 of motor 2, before deadzone (2) and backlash (3)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="theta1" valueReference="2" description="Link 1 angle theta1 (y1 = x11 of eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="theta2" valueReference="3" description="Link 2 angle theta2, relative to link 1 (y2 = x12 of eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="dtheta1" valueReference="4" description="Link 1 angular velocity (x21 of eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="dtheta2" valueReference="5" description="Link 2 angular velocity (x22 of eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="theta5" valueReference="6" description="Motor/sprocket 1 angle theta5 (x31 of eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="theta6" valueReference="7" description="Motor/sprocket 2 angle theta6 (x32 of eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="dtheta5" valueReference="8" description="Motor/sprocket 1 angular velocity (x41 of eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="dtheta6" valueReference="9" description="Motor/sprocket 2 angular velocity (x42 of eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="tau1" valueReference="10" description="Deadzone output tau1 of eq. (2), from the present input u1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="tau2" valueReference="11" description="Deadzone output tau2 of eq. (2), from the present input u2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="T1" valueReference="12" description="Backlash output T1 of eq. (3): the torque that drives motor 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="T2" valueReference="13" description="Backlash output T2 of eq. (3): the torque that drives motor 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="f21" valueReference="14" description="True f21 of eq. (1), -M^-1[V x2 + F1 + B1(x2-x4) + K1 x1], row 1 (Fig. 3e)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="f22" valueReference="15" description="True f22 of eq. (1), row 2 (Fig. 3f)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="payload_scale" valueReference="16" description="Present factor on M and V: 1, or payload_factor inside a payload window" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="deadzone_enabled" valueReference="17" description="Actuator deadzone (2) between u and tau; false: tau = u" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="backlash_enabled" valueReference="18" description="Actuator backlash (3) between tau and T; false: T = tau" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="disturbance_enabled" valueReference="19" description="Additive disturbances d_a1..d_a4 of eq. (1) (Section IV), white noise included" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="payload_enabled" valueReference="20" description="Payload changes of Section IV: M and V times payload_factor in the payload windows" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="M11_const" valueReference="21" description="Constant part of M11 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.201"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="M11_cos" valueReference="22" description="Coefficient of cos(theta2) in M11 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.06"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="M12_const" valueReference="23" description="Constant part of M12 = M21 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0266"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="M12_cos" valueReference="24" description="Coefficient of cos(theta2) in M12 = M21 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.03"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="M22" valueReference="25" description="M22 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0266"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="V_coeff" valueReference="26" description="Coefficient l1(m2 a2 + mp l2) of the Coriolis/centrifugal matrix V (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.03"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="K1_1" valueReference="27" description="Joint 1 spring stiffness k5, link side K1 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0.4"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="K1_2" valueReference="28" description="Joint 2 spring stiffness k6, link side K1 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0.4"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="K2_1" valueReference="29" description="Joint 1 spring stiffness on the motor side, K2 = K1/r (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0.075"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="K2_2" valueReference="30" description="Joint 2 spring stiffness on the motor side, K2 = K1/r (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0.075"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="J_1" valueReference="31" description="Motor/sprocket 1 inertia J11 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.017"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="J_2" valueReference="32" description="Motor/sprocket 2 inertia J22 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.014"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="B1_1" valueReference="33" description="Spring internal damping c5, link side B1 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.016"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="B1_2" valueReference="34" description="Spring internal damping c6, link side B1 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.016"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="B2_1" valueReference="35" description="Spring internal damping c5/r, motor side B2 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.003"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="B2_2" valueReference="36" description="Spring internal damping c6/r, motor side B2 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.003"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="F1_1" valueReference="37" description="Link 1 viscous friction c1 of F1 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.02"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="F1_2" valueReference="38" description="Link 2 viscous friction c2 of F1 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.02"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="F2_1" valueReference="39" description="Motor 1 viscous friction r c3 of F2 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.056"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="F2_2" valueReference="40" description="Motor 2 viscous friction r c4 of F2 (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.056"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="deadzone_d_minus" valueReference="41" description="Deadzone (2) left break point d- (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" max="0" start="-0.1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="deadzone_d_plus" valueReference="42" description="Deadzone (2) right break point d+ (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="deadzone_m_minus" valueReference="43" description="Deadzone (2) left slope m- (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="deadzone_m_plus" valueReference="44" description="Deadzone (2) right slope m+ (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="backlash_d_minus" valueReference="45" description="Backlash (3) left gap d- (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" max="0" start="-0.1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="backlash_d_plus" valueReference="46" description="Backlash (3) right gap d+ (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="backlash_m" valueReference="47" description="Backlash (3) slope m (Section IV)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="disturbance_sin_gain" valueReference="48" description="Gain of sin(theta1 dtheta1) in d_a1 and d_a4 (Section IV: 0.01)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="disturbance_atan_gain" valueReference="49" description="Gain of arctan(theta1 dtheta2) in d_a1 and d_a4: 1 as printed, 0.01 for the other reading" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="noise_std" valueReference="50" description="Standard deviation of the white noise d_a2 (rad) and d_a3 (rad/s) (Section IV: 0.001)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.001"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="noise_sample_period" valueReference="51" description="The white noise is drawn once per this period and held (zero-order hold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" start="0.001"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="payload_factor" valueReference="52" description="Factor on M and V inside a payload window (Section IV: 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="3"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="payload_first_on" valueReference="53" description="Start of the first payload window (Section IV: 5 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="5"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="payload_duration" valueReference="54" description="Length of each payload window (Section IV: 4 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="4"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="payload_period" valueReference="55" description="Time between the starts of two payload windows (Section IV: 10 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="payload_count" valueReference="56" description="Number of payload windows (Section IV: 4, on 5-9, 15-19, 25-29, 35-39 s)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="4"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="noise_seed" valueReference="57" description="Seed of the white-noise generator: same seed, same noise" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="theta1_start" valueReference="58" description="Initial link 1 angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="theta2_start" valueReference="59" description="Initial link 2 angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="dtheta1_start" valueReference="60" description="Initial link 1 angular velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="dtheta2_start" valueReference="61" description="Initial link 2 angular velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="theta5_start" valueReference="62" description="Initial motor 1 angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="theta6_start" valueReference="63" description="Initial motor 2 angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="dtheta5_start" valueReference="64" description="Initial motor 1 angular velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="dtheta6_start" valueReference="65" description="Initial motor 2 angular velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="T1_start" valueReference="66" description="Initial backlash output T1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="T2_start" valueReference="67" description="Initial backlash output T2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="max_substep" valueReference="68" description="Longest internal RK4 step; each communication step is cut into equal substeps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" start="0.001"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies="1"/>
      <Unknown index="12" dependencies="2"/>
      <Unknown index="13" dependencies="1"/>
      <Unknown index="14" dependencies="2"/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
