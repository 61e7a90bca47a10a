<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="FlexibleJointController"
  guid="@GUID@"
  description="Output-feedback backstepping HODNN controller of the flexible-joint manipulator from the link angles only (Chatlatanagulchai and Meckl, Section III): identifier (4)-(5), observer (7), backstepping (8), adaptation (9), saturation, the Section IV reference"
  author="flexible-joint-fmu developers"
  version="0.2.0"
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
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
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
    <Category name="logStatusDiscard" description="Steps that could not be completed (fmi2Discard), with the matrix or state that failed and the time"/>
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
    <ScalarVariable name="xhat11" valueReference="10" description="Observer state x^11 of eq. (7): estimated link angle of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="xhat12" valueReference="11" description="Observer state x^12 of eq. (7): estimated link angle of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="xhat21" valueReference="12" description="Observer state x^21 of eq. (7): estimated link rate of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="xhat22" valueReference="13" description="Observer state x^22 of eq. (7): estimated link rate of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="xhat31" valueReference="14" description="Observer state x^31 of eq. (7): estimated motor angle of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="xhat32" valueReference="15" description="Observer state x^32 of eq. (7): estimated motor angle of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="xhat41" valueReference="16" description="Observer state x^41 of eq. (7): estimated motor rate of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="xhat42" valueReference="17" description="Observer state x^42 of eq. (7): estimated motor rate of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="zeta1" valueReference="18" description="Output zeta1 = xi11 of the HODNN identifier (4)-(5), integrated open loop with the applied u" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="zeta2" valueReference="19" description="Output zeta2 = xi12 of the HODNN identifier (4)-(5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="f21_hat" valueReference="20" description="f^21 of the identifier at the observer state (Fig. 3e; compare with the plant's f21)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="f22_hat" valueReference="21" description="f^22 of the identifier at the observer state (Fig. 3f)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="e11" valueReference="22" description="Backstepping error e11 = x^11 - x11d of eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="e12" valueReference="23" description="Backstepping error e12 = x^12 - x12d of eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="e21" valueReference="24" description="Backstepping error e21 = x^21 - x21d of eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="e22" valueReference="25" description="Backstepping error e22 = x^22 - x22d of eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="e31" valueReference="26" description="Backstepping error e31 = x^31 - x31d of eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="e32" valueReference="27" description="Backstepping error e32 = x^32 - x32d of eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="e41" valueReference="28" description="Backstepping error e41 = x^41 - x41d of eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="e42" valueReference="29" description="Backstepping error e42 = x^42 - x42d of eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="det_g2_hat" valueReference="30" description="det g^2 at the observer state (health: the inverse in x3d needs it away from 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="det_g4_hat" valueReference="31" description="det g^4 at the observer state (health: the inverse in u needs it away from 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="theta_h_norm" valueReference="32" description="Euclidean norm of all theta_h weights (health)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="theta_g_norm" valueReference="33" description="Euclidean norm of all theta_g weights (health)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vsc_gain_max" valueReference="34" description="Largest adaptive VSC gain K of eq. (9) (health)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="saturation_fraction" valueReference="35" description="Fraction of the samples so far with abs(u) at u_max (health)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="saturated" valueReference="36" description="True when abs(u1) or abs(u2) is at u_max in the present sample (health)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="tracking_alarm" valueReference="37" description="True once abs(y - theta_d) has passed error_threshold on a joint (health; logged as a warning with the time)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="control_law" valueReference="38" description="0 = the paper's backstepping HODNN output feedback (default), 1 = link-angle PD baseline (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="sample_period" valueReference="39" description="Controller sample period (Section IV: 1 ms); fmi2DoStep runs every sample instant inside the step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" start="0.001"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="u_max" valueReference="40" description="Input saturation limit +-u_max (Section IV: 15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="15"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="reference_source" valueReference="41" description="0 = square wave of Section IV through the prefilter, 1 = external command r1, r2 through the unit-gain prefilter" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="reference_amplitude" valueReference="42" description="Amplitude of the zero-mean square wave (Section IV: 10; theta_d = amplitude/pole^3 = 1.25 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s3" start="10"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="reference_period" valueReference="43" description="Period of the square wave (Section IV: 20 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="reference_pole" valueReference="44" description="Pole p of the prefilter 1/(s+p)^3 (Section IV: 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="error_threshold" valueReference="45" description="Tracking error abs(y - theta_d) that raises tracking_alarm and a warning" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0" start="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="a11" valueReference="46" description="a_11 of eq. (5) (Section IV: 15; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="a12" valueReference="47" description="a_12 of eq. (5) (Section IV: 15; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="a21" valueReference="48" description="a_21 of eq. (5) (Section IV: 15; deviation D2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.2093469148119581"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="a22" valueReference="49" description="a_22 of eq. (5) (Section IV: 15; deviation D2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.4348993723301808"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="a31" valueReference="50" description="a_31 of eq. (5) (Section IV: 15; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="a32" valueReference="51" description="a_32 of eq. (5) (Section IV: 15; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="a41" valueReference="52" description="a_41 of eq. (5) (Section IV: 15; deviation D2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="3.452623238694103"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="a42" valueReference="53" description="a_42 of eq. (5) (Section IV: 15; deviation D2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="4.286702584535317"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="kappa1" valueReference="54" description="Input scale of the logistic regressors of x1: z = s(xi/kappa) (Section IV: 1, i.e. none; deviation D4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-9" start="2"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="kappa2" valueReference="55" description="Input scale of the logistic regressors of x2: z = s(xi/kappa) (Section IV: 1, i.e. none; deviation D4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-9" start="2"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="kappa3" valueReference="56" description="Input scale of the logistic regressors of x3: z = s(xi/kappa) (Section IV: 1, i.e. none; deviation D4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-9" start="4"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="kappa4" valueReference="57" description="Input scale of the logistic regressors of x4: z = s(xi/kappa) (Section IV: 1, i.e. none; deviation D4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-9" start="4"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="theta_h11" valueReference="58" description="Initial weight theta_h11 of f^11 (regressor 1) (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="theta_h12" valueReference="59" description="Initial weight theta_h12 of f^12 (regressor 1) (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="theta_h31" valueReference="60" description="Initial weight theta_h31 of f^31 (regressor 1) (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="theta_h32" valueReference="61" description="Initial weight theta_h32 of f^32 (regressor 1) (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="theta_h21_1" valueReference="62" description="Initial weight of z1 in f^21 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="theta_h21_2" valueReference="63" description="Initial weight of z2 in f^21 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="theta_h21_3" valueReference="64" description="Initial weight of z3 in f^21 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="theta_h21_4" valueReference="65" description="Initial weight of z4 in f^21 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="theta_h21_5" valueReference="66" description="Initial weight of z3z4 in f^21 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="theta_h21_6" valueReference="67" description="Initial weight of z3^2 in f^21 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="theta_h21_7" valueReference="68" description="Initial weight of z4^2 in f^21 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="theta_h21_8" valueReference="69" description="Initial weight of z7 in f^21 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="theta_h21_9" valueReference="70" description="Initial weight of z8 in f^21 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="theta_h22_1" valueReference="71" description="Initial weight of z1 in f^22 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="theta_h22_2" valueReference="72" description="Initial weight of z2 in f^22 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="theta_h22_3" valueReference="73" description="Initial weight of z3 in f^22 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="theta_h22_4" valueReference="74" description="Initial weight of z4 in f^22 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="theta_h22_5" valueReference="75" description="Initial weight of z3z4 in f^22 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="theta_h22_6" valueReference="76" description="Initial weight of z3^2 in f^22 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="theta_h22_7" valueReference="77" description="Initial weight of z4^2 in f^22 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="theta_h22_8" valueReference="78" description="Initial weight of z7 in f^22 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="theta_h22_9" valueReference="79" description="Initial weight of z8 in f^22 (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="theta_h41_1" valueReference="80" description="Initial weight of z1 in f^41 (Section IV: theta_f41(0) = 0.5, read as every entry; deviation D3: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="theta_h41_2" valueReference="81" description="Initial weight of z3 in f^41 (Section IV: theta_f41(0) = 0.5, read as every entry; deviation D3: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="theta_h41_3" valueReference="82" description="Initial weight of z5 in f^41 (Section IV: theta_f41(0) = 0.5, read as every entry; deviation D3: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="theta_h41_4" valueReference="83" description="Initial weight of z7 in f^41 (Section IV: theta_f41(0) = 0.5, read as every entry; deviation D3: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="theta_h42_1" valueReference="84" description="Initial weight of z2 in f^42 (Section IV: theta_f42(0) = 0.5, read as every entry; deviation D3: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="theta_h42_2" valueReference="85" description="Initial weight of z4 in f^42 (Section IV: theta_f42(0) = 0.5, read as every entry; deviation D3: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="theta_h42_3" valueReference="86" description="Initial weight of z6 in f^42 (Section IV: theta_f42(0) = 0.5, read as every entry; deviation D3: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="theta_h42_4" valueReference="87" description="Initial weight of z8 in f^42 (Section IV: theta_f42(0) = 0.5, read as every entry; deviation D3: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="theta_g111" valueReference="88" description="Initial weight of g^111 = theta * 1 (Section IV: 0; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="theta_g112" valueReference="89" description="Initial weight of g^112 = theta * 1 (Section IV: 0; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="theta_g121" valueReference="90" description="Initial weight of g^121 = theta * 1 (Section IV: 0; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="theta_g122" valueReference="91" description="Initial weight of g^122 = theta * 1 (Section IV: 0; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="theta_g211" valueReference="92" description="Initial weight of g^211 = theta * z2 (Section IV: 6; deviation D3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3.1920168970337897"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="theta_g212" valueReference="93" description="Initial weight of g^212 = theta * z2 (Section IV: -5; deviation D3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-5.3750290658283335"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="theta_g221" valueReference="94" description="Initial weight of g^221 = theta * z2 (Section IV: 2; deviation D3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-5.482289863578892"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="theta_g222" valueReference="95" description="Initial weight of g^222 = theta * z2 (Section IV: 20; deviation D3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="28.095748300213284"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="theta_g311" valueReference="96" description="Initial weight of g^311 = theta * 1 (Section IV: 0; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="theta_g312" valueReference="97" description="Initial weight of g^312 = theta * 1 (Section IV: 0; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="theta_g321" valueReference="98" description="Initial weight of g^321 = theta * 1 (Section IV: 0; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="theta_g322" valueReference="99" description="Initial weight of g^322 = theta * 1 (Section IV: 0; deviation D1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="theta_g411" valueReference="100" description="Initial weight of g^411 = theta * 1 (Section IV: 60; deviation D3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="58.8235294117647"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="theta_g412" valueReference="101" description="Initial weight of g^412 = theta * 1 (Section IV: 0; deviation D3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="theta_g421" valueReference="102" description="Initial weight of g^421 = theta * 1 (Section IV: 0; deviation D3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="theta_g422" valueReference="103" description="Initial weight of g^422 = theta * 1 (Section IV: 70; deviation D3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="71.42857142857143"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="f2_motor_rate_terms" valueReference="104" description="Keep z7, z8 (motor rates) in the regressors of f^2 (Section IV: yes)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="adapt_kinematic_rows" valueReference="105" description="Adapt theta_h1, theta_h3, theta_g1, theta_g3 (Section IV: all weights adapt; deviation D1: fixed, the plant has x1' = x2, x3' = x4)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="observer_mode" valueReference="106" description="0 = eq. (7) as printed (continuous, gains l/eta^k, integrated over the sample), 1 = sampled: model prediction, then correction through the inverse Jacobian of H^ with discrete pole placement (deviation D5)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="l1" valueReference="107" description="Observer gain l1 of eq. (7) (Section IV: 113; used when observer_mode = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="113"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="l2" valueReference="108" description="Observer gain l2 of eq. (7) (Section IV: 3332; used when observer_mode = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3332"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="l3" valueReference="109" description="Observer gain l3 of eq. (7) (Section IV: 9220; used when observer_mode = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="9220"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="l4" valueReference="110" description="Observer gain l4 of eq. (7) (Section IV: 6000; used when observer_mode = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="6000"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="eta" valueReference="111" description="Observer high-gain parameter eta of eq. (7) (Section IV: 0.1; used when observer_mode = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-9" max="1" start="0.1"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="observer_pole1" valueReference="112" description="Pole 1 of the sampled observer's output-derivative chain, -observer_pole (used when observer_mode = 1; deviation D5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-9" start="150"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="observer_pole2" valueReference="113" description="Pole 2 of the sampled observer's output-derivative chain, -observer_pole (used when observer_mode = 1; deviation D5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-9" start="180"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="observer_pole3" valueReference="114" description="Pole 3 of the sampled observer's output-derivative chain, -observer_pole (used when observer_mode = 1; deviation D5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-9" start="210"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="observer_pole4" valueReference="115" description="Pole 4 of the sampled observer's output-derivative chain, -observer_pole (used when observer_mode = 1; deviation D5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-9" start="240"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="c1" valueReference="116" description="Backstepping gain c1 of eq. (8) (Section IV: 50; deviation D6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="12"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="c2" valueReference="117" description="Backstepping gain c2 of eq. (8) (Section IV: 50; deviation D6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="6"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="c3" valueReference="118" description="Backstepping gain c3 of eq. (8) (Section IV: 50; deviation D6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="12"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="c4" valueReference="119" description="Backstepping gain c4 of eq. (8) (Section IV: 50; deviation D6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="4"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="mu1" valueReference="120" description="Width mu1 of the smooth VSC of eq. (8) (Section IV: 0.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" start="0.1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="mu2" valueReference="121" description="Width mu2 of the smooth VSC of eq. (8) (Section IV: 0.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" start="0.1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="mu3" valueReference="122" description="Width mu3 of the smooth VSC of eq. (8) (Section IV: 0.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" start="0.1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="mu4" valueReference="123" description="Width mu4 of the smooth VSC of eq. (8) (Section IV: 0.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" start="0.1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="g111U" valueReference="124" description="Bound g_111U of abs(g_111) in the cross term of eq. (8) (Section IV: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="g112U" valueReference="125" description="Bound g_112U of abs(g_112) in the cross term of eq. (8) (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="g121U" valueReference="126" description="Bound g_121U of abs(g_121) in the cross term of eq. (8) (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="g122U" valueReference="127" description="Bound g_122U of abs(g_122) in the cross term of eq. (8) (Section IV: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="g211U" valueReference="128" description="Bound g_211U of abs(g_211) in the cross term of eq. (8) (Section IV: 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="4"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="g212U" valueReference="129" description="Bound g_212U of abs(g_212) in the cross term of eq. (8) (Section IV: 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="8"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="g221U" valueReference="130" description="Bound g_221U of abs(g_221) in the cross term of eq. (8) (Section IV: 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="8"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="g222U" valueReference="131" description="Bound g_222U of abs(g_222) in the cross term of eq. (8) (Section IV: 30)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="30"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="g311U" valueReference="132" description="Bound g_311U of abs(g_311) in the cross term of eq. (8) (Section IV: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="g312U" valueReference="133" description="Bound g_312U of abs(g_312) in the cross term of eq. (8) (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="g321U" valueReference="134" description="Bound g_321U of abs(g_321) in the cross term of eq. (8) (Section IV: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="g322U" valueReference="135" description="Bound g_322U of abs(g_322) in the cross term of eq. (8) (Section IV: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="cross_term" valueReference="136" description="Cross term of eq. (8): 0 = g_(i-1)U e_(i-1) as printed, 1 = g^_(i-1)^T e_(i-1), 2 = none" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="derivative_mode" valueReference="137" description="How the derivatives of the virtual controls in eq. (8) are formed (the paper does not say): 0 = exact along the model flow with the previous u, 1 = the same with one Newton step on the algebraic loop in u" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="jacobian_step" valueReference="138" description="Jacobian of H^ in the observer (7): 0 = analytic (exact); a positive value = central differences of H^ with this step (a cross-check, 16 evaluations of H^ per sample)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="jacobian_period" valueReference="139" description="Recompute the observer's Jacobian of H^ every this many samples (eq. (7): every sample, 1; larger values trade accuracy of the correction for speed, see docs/performance.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="vsc_enabled" valueReference="140" description="Smooth variable structure terms K^T phi of eq. (8) and their adaptation (9) (Section IV: on; deviation D7: off)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="vsc_k_max" valueReference="141" description="Upper bound on every adaptive VSC gain K; 0 = unbounded (Section IV: unbounded)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="gamma_k" valueReference="142" description="Adaptation gain Gamma_k of eq. (9) (Section IV: 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="sigma_k" valueReference="143" description="Leakage sigma_k of eq. (9) (Section IV: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="gamma_h" valueReference="144" description="Adaptation gain Gamma_h of eq. (9) (Section IV: 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="sigma_h" valueReference="145" description="Leakage sigma_h of eq. (9) (Section IV: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="gamma_g" valueReference="146" description="Adaptation gain Gamma_g of eq. (9) (Section IV: 0.01)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.01"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="sigma_g" valueReference="147" description="Leakage sigma_g of eq. (9) (Section IV: 0; deviation D9: 800, the paper's own rule sigma >= min(2 c_i)/Gamma_g)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="800"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="leak_to_initial" valueReference="148" description="Leakage toward the initial weights, sigma (theta - theta(0)), instead of sigma theta (Section IV: sigma theta; deviation D9)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="g_projection" valueReference="149" description="Projection of the g^2, g^4 weights (not in the paper): each within +-g_projection_fraction of its initial value, det kept above g_projection_det_ratio of its initial value" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="g_projection_fraction" valueReference="150" description="Projection box of the g^2, g^4 weights, relative to their initial values" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.5"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="g_projection_det_ratio" valueReference="151" description="Smallest det g^ / det g^(0) the projection allows" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.25"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="adapt_deadband" valueReference="152" description="Adaptation paused while max abs(e1) is below this (not in the paper: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="reference_jerk_tau" valueReference="153" description="Time constant of the critically damped filter on the reference jerk used in the feed-forward of x4d and u (deviation D8; Section IV: none, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.02"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="observer_init_from_y" valueReference="154" description="Start the observer and the identifier at x^1(0) = xi1(0) = y(0), the first measurement (Section IV: all initial values zero; identical when the arm starts at theta = 0)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="u_filter_tau" valueReference="155" description="Time constant of a first-order low-pass on the saturated u (not in the paper: 0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="pd_kp1" valueReference="156" description="PD baseline (control_law = 1): proportional gain of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.1"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="pd_kp2" valueReference="157" description="PD baseline: proportional gain of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="pd_kd1" valueReference="158" description="PD baseline: derivative gain of joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.3"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="pd_kd2" valueReference="159" description="PD baseline: derivative gain of joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.06"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="pd_derivative_time_constant" valueReference="160" description="PD baseline: time constant of the filter on the differenced link angle" causality="parameter" variability="fixed" initial="exact">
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
      <Unknown index="13" dependencies="1 2 3 4"/>
      <Unknown index="14" dependencies="1 2 3 4"/>
      <Unknown index="15" dependencies="1 2 3 4"/>
      <Unknown index="16" dependencies="1 2 3 4"/>
      <Unknown index="17" dependencies="1 2 3 4"/>
      <Unknown index="18" dependencies="1 2 3 4"/>
      <Unknown index="19" dependencies="1 2 3 4"/>
      <Unknown index="20" dependencies="1 2 3 4"/>
      <Unknown index="21" dependencies="1 2 3 4"/>
      <Unknown index="22" dependencies="1 2 3 4"/>
      <Unknown index="23" dependencies="1 2 3 4"/>
      <Unknown index="24" dependencies="1 2 3 4"/>
      <Unknown index="25" dependencies="1 2 3 4"/>
      <Unknown index="26" dependencies="1 2 3 4"/>
      <Unknown index="27" dependencies="1 2 3 4"/>
      <Unknown index="28" dependencies="1 2 3 4"/>
      <Unknown index="29" dependencies="1 2 3 4"/>
      <Unknown index="30" dependencies="1 2 3 4"/>
      <Unknown index="31" dependencies="1 2 3 4"/>
      <Unknown index="32" dependencies="1 2 3 4"/>
      <Unknown index="33" dependencies="1 2 3 4"/>
      <Unknown index="34" dependencies="1 2 3 4"/>
      <Unknown index="35" dependencies="1 2 3 4"/>
      <Unknown index="36" dependencies="1 2 3 4"/>
      <Unknown index="37" dependencies="1 2 3 4"/>
      <Unknown index="38" dependencies="1 2"/>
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
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
