<?xml version="1.0" encoding="UTF-8"?>
<!-- The one declaration of every variable of the FlexibleJointPlant FMU. build.rs writes from
     it the FMI 2.0 modelDescription.xml, the value references, the variable table and the
     get/set binding of fmus/plant; the plant crate's build.rs writes PlantParams::paper() from
     the start values. Vocabulary and an example: docs/architecture.md. The eight outputs marked
     state="true", their derivatives (<Derivatives>) and the event indicators (<EventIndicators>)
     make the FMUs Model Exchange as well as Co-Simulation. -->
<Model name="FlexibleJointPlant"
       description="Two-link flexible-joint manipulator of Chatlatanagulchai and Meckl, eq. (1) with the Section IV numbers, actuator deadzone (2), backlash (3), additive disturbances and payload changes"
       stopTime="40" stepSize="0.001">
  <LogCategory name="logEvents" description="Initialization, payload switches and other events"/>
  <LogCategory name="logStatusWarning" description="Warnings"/>
  <LogCategory name="logStatusDiscard" description="Steps that could not be completed (fmi2Discard)"/>
  <LogCategory name="logStatusError" description="Errors: refused calls and bad arguments (always logged)"/>
  <LogCategory name="logStatusFatal" description="Fatal errors (always logged)"/>

  <Inputs>
    <Real name="u{I}" size="2" unit="N.m" start="0" set="self.plant.input[{i}]"
          description="Commanded torque u{I} of motor {I}, before deadzone (2) and backlash (3)"/>
  </Inputs>

  <Outputs dependsOn="">
    <Real name="{label}" size="8" labels="theta1 theta2 dtheta1 dtheta2 theta5 theta6 dtheta5 dtheta6"
          unit="rad rad rad/s rad/s rad rad rad/s rad/s" get="self.plant.state()[{i}]"
          state="true" set="self.plant.state_mut()[{i}]"
          description="State {label} of eq. (1): x{K} of [theta1, theta2, dtheta1, dtheta2, theta5, theta6, dtheta5, dtheta6] (link angles, link rates, motor angles, motor rates; theta2 relative to link 1)"/>
    <Real name="tau{I}" size="2" unit="N.m" get="self.plant.deadzone_output()[{i}]" dependsOn="u{I}"
          description="Deadzone output tau{I} of eq. (2), from the present input u{I}"/>
    <Real name="T{I}" size="2" unit="N.m" get="self.torque_output()[{i}]" dependsOn="u{I}"
          description="Backlash output T{I} of eq. (3): the torque that drives motor {I}"/>
    <Real name="f2{I}" size="2" unit="rad/s2" get="self.f2_output()[{i}]"
          dependsOn="theta1 theta2 dtheta1 dtheta2 dtheta5 dtheta6"
          description="True f2{I} of eq. (1), row {I} of -M^-1[V x2 + F1 + B1(x2-x4) + K1 x1] (Fig. 3e, 3f)"/>
    <Real name="payload_scale" get="self.payload_output()"
          description="Present factor on M and V: 1, or payload.factor inside a payload window"/>
  </Outputs>

  <Parameters type="PlantParams" at="self.plant.params" changed="self.parameters_changed()">
    <!-- M(x1) = [[m11_const + m11_cos cos theta2, m12_const + m12_cos cos theta2], [same, m22]] -->
    <Real name="M.m11_const" field="m11_const" unit="kg.m2" start="0.201" min="0" description="Constant part of M11 (Section IV: 0.201)"/>
    <Real name="M.m11_cos" field="m11_cos" unit="kg.m2" start="0.06" description="Coefficient of cos(theta2) in M11 (Section IV: 0.06)"/>
    <Real name="M.m12_const" field="m12_const" unit="kg.m2" start="0.0266" description="Constant part of M12 = M21 (Section IV: 0.0266)"/>
    <Real name="M.m12_cos" field="m12_cos" unit="kg.m2" start="0.03" description="Coefficient of cos(theta2) in M12 = M21 (Section IV: 0.03)"/>
    <Real name="M.m22" field="m22" unit="kg.m2" start="0.0266" min="1e-9" description="M22 (Section IV: 0.0266)"/>
    <Real name="V.coefficient" field="v_coeff" unit="kg.m2" start="0.03"
          unitNote="V(x1, x2) x2 = v [-(2 dtheta1 + dtheta2) dtheta2, dtheta1^2] sin(theta2) is a torque (N.m) built from two rates (rad/s), so v is kg.m2 (the radian is dimensionless in a torque)"
          description="Coefficient v = l1(m2 a2 + mp l2) of the Coriolis/centrifugal matrix V (Section IV: 0.03)"/>
    <!-- The diagonal matrices of eq. (1), one entry per joint. -->
    <Real name="K1" size="2" field="k1" unit="N.m/rad" start="0.4" min="0" description="Joint {I} spring stiffness on the link side, diag(K1) entry {I} (k{label}; Section IV: 0.4)" labels="5 6"/>
    <Real name="K2" size="2" field="k2" unit="N.m/rad" start="0.075" min="0" description="Joint {I} spring stiffness on the motor side, diag(K2) entry {I} = K1/r (Section IV: 0.075)"/>
    <Real name="J" size="2" field="j" unit="kg.m2" start="0.017 0.014" min="1e-9" description="Motor/sprocket {I} inertia, diag(J) entry {I} (Section IV: {paper})"/>
    <Real name="B1" size="2" field="b1" unit="N.m.s/rad" start="0.016" min="0" description="Spring internal damping of joint {I}, link side, diag(B1) entry {I} (Section IV: 0.016)"/>
    <Real name="B2" size="2" field="b2" unit="N.m.s/rad" start="0.003" min="0" description="Spring internal damping of joint {I}, motor side, diag(B2) entry {I} = B1/r (Section IV: 0.003)"/>
    <Real name="F1" size="2" field="f1" unit="N.m.s/rad" start="0.02" min="0" description="Link {I} viscous friction, F1(x2) = diag(F1) x2, entry {I} (Section IV: 0.02)"/>
    <Real name="F2" size="2" field="f2" unit="N.m.s/rad" start="0.056" min="0" description="Motor {I} viscous friction, F2(x4) = diag(F2) x4, entry {I} (Section IV: 0.056; the dtheta3 of Section II read as dtheta5)"/>
    <Struct field="deadzone" type="Deadzone">
      <Boolean name="deadzone.enabled" start="true" description="Actuator deadzone (2) between u and tau; false: tau = u"/>
      <Real name="deadzone.d_minus" unit="N.m" start="-0.1" max="0" description="Deadzone (2) left break point d- (Section IV: -0.1)"/>
      <Real name="deadzone.d_plus" unit="N.m" start="0.1" min="0" description="Deadzone (2) right break point d+ (Section IV: 0.1)"/>
      <Real name="deadzone.m_minus" unit="1" start="1" min="0" description="Deadzone (2) left slope m- (Section IV: 1)"/>
      <Real name="deadzone.m_plus" unit="1" start="1" min="0" description="Deadzone (2) right slope m+ (Section IV: 1)"/>
    </Struct>
    <Struct field="backlash" type="Backlash">
      <Boolean name="backlash.enabled" start="true" description="Actuator backlash (3) between tau and T; false: T = tau"/>
      <Real name="backlash.d_minus" unit="N.m" start="-0.1" max="0" description="Backlash (3) left gap d- (Section IV: -0.1)"/>
      <Real name="backlash.d_plus" unit="N.m" start="0.1" min="0" description="Backlash (3) right gap d+ (Section IV: 0.1)"/>
      <Real name="backlash.m" unit="1" start="1" min="0" description="Backlash (3) slope m (Section IV: 1)"/>
    </Struct>
    <Struct field="disturbance" type="Disturbance">
      <Boolean name="disturbance.enabled" start="true" description="Additive disturbances d_a1..d_a4 of eq. (1) (Section IV), white noise included"/>
      <Real name="disturbance.sin_gain" unit="1" start="0.01"
            unitNote="the same number multiplies sin(theta1 dtheta1) in d_a1 (rad/s, on dx1) and in d_a4 (N.m, on T), as printed: no single unit fits both"
            description="Gain of sin(theta1 dtheta1) in d_a1 and d_a4 (Section IV: 0.01)"/>
      <Real name="disturbance.atan_gain" unit="1" start="1"
            unitNote="as disturbance.sin_gain: d_a1 in rad/s, d_a4 in N.m"
            description="Gain of arctan(theta1 dtheta2) in d_a1 and d_a4: 1 as printed, 0.01 for the other reading (docs/paper-notes.md, P3)"/>
    </Struct>
    <Struct field="noise" type="NoiseParams">
      <Real name="noise.std" unit="1" start="0.001" min="0"
            unitNote="the same number scales the white noise d_a2 (rad, added to x3 in g2(x3 + d_a2)) and d_a3 (rad/s, added to dx3), as printed"
            description="Standard deviation of the white noise d_a2 (rad) and d_a3 (rad/s) (Section IV: 0.001)"/>
      <Real name="noise.sample_period" unit="s" start="0.001" min="1e-9" description="The white noise is drawn once per this period and held (zero-order hold)"/>
      <Integer name="noise.seed" start="1" description="Seed of the white-noise generator: same seed, same noise"/>
    </Struct>
    <Struct field="payload" type="PayloadSchedule">
      <Boolean name="payload.enabled" start="true" description="Payload changes of Section IV: M and V times payload.factor in the payload windows"/>
      <Real name="payload.factor" unit="1" start="3" min="1e-9" description="Factor on M and V inside a payload window (Section IV: 3)"/>
      <Real name="payload.first_on" unit="s" start="5" description="Start of the first payload window (Section IV: 5 s)"/>
      <Real name="payload.duration" unit="s" start="4" min="0" description="Length of each payload window (Section IV: 4 s)"/>
      <Real name="payload.period" unit="s" start="10" min="0" description="Time between the starts of two payload windows (Section IV: 10 s)"/>
      <Integer name="payload.count" start="4" min="0" description="Number of payload windows (Section IV: 4, on 5-9, 15-19, 25-29, 35-39 s)"/>
    </Struct>
    <Real name="initial.{label}" size="8" field="initial_state"
          labels="theta1 theta2 dtheta1 dtheta2 theta5 theta6 dtheta5 dtheta6"
          unit="rad rad rad/s rad/s rad rad rad/s rad/s" start="0"
          description="Initial value of the state {label} (Section IV: all initial values zero)"/>
    <Real name="initial.T{I}" size="2" field="initial_backlash_output" unit="N.m" start="0"
          description="Initial backlash output T{I}, the memory of eq. (3)"/>
    <Real name="solver.max_substep" field="max_substep" unit="s" start="0.001" min="1e-9"
          description="Longest internal RK4 step; each communication step is cut into equal substeps no longer than this"/>
  </Parameters>

  <!-- Model Exchange: the derivatives of the eight states (eq. (1) with the discrete states of
       the last event held), each with the states and inputs it depends on. -->
  <Derivatives>
    <Real name="der({label})" size="8" labels="theta1 theta2 dtheta1 dtheta2 theta5 theta6 dtheta5 dtheta6"
          of="{label}" unit="rad/s rad/s rad/s2 rad/s2 rad/s rad/s rad/s2 rad/s2"
          get="self.derivative_output()[{i}]"
          dependsOn="theta1 dtheta1; theta1 dtheta2;
                     theta1 theta2 dtheta1 dtheta2 theta5 theta6 dtheta5 dtheta6;
                     theta1 theta2 dtheta1 dtheta2 theta5 theta6 dtheta5 dtheta6;
                     dtheta5; dtheta6; theta1 dtheta1 theta5 dtheta5 u1; theta1 theta2 dtheta2 theta6 dtheta6 u2"
          description="Time derivative of the state {label} by eq. (1), the payload factor, the noise sample and the backlash memory of the last event held"/>
  </Derivatives>

  <!-- Model Exchange: the switches of the right-hand side, where a solver must stop. -->
  <EventIndicators>
    <Real name="indicator.backlash_push{I}" size="2" unit="1" get="self.indicator_output()[{k}]"
          description="Backlash (3) of joint {I}: (T_m - m(tau{I} - d+))/(m(d+ - d-)) with T_m the memory; changes sign where tau{I} meets the edge it pushes T along and where it falls back into the gap from it"/>
    <Real name="indicator.backlash_pull{I}" size="2" unit="1" get="self.indicator_output()[2 + {k}]"
          description="Backlash (3) of joint {I}: (m(tau{I} - d-) - T_m)/(m(d+ - d-)); changes sign where tau{I} meets the edge it pulls T along and where it rises back into the gap from it"/>
    <Real name="indicator.deadzone_plus{I}" size="2" unit="1" get="self.indicator_output()[4 + {k}]"
          description="Deadzone (2) of joint {I}: (u{I} - d+)/(d+ - d-); changes sign where u{I} crosses the corner d+"/>
    <Real name="indicator.deadzone_minus{I}" size="2" unit="1" get="self.indicator_output()[6 + {k}]"
          description="Deadzone (2) of joint {I}: (u{I} - d-)/(d+ - d-); changes sign where u{I} crosses the corner d-"/>
  </EventIndicators>
</Model>
