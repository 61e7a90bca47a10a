<?xml version="1.0" encoding="UTF-8"?>
<!-- The one declaration of every variable of the FlexibleJointController FMU. build.rs writes
     from it the FMI 2.0 modelDescription.xml, the value references, the variable table and the
     get/set binding of fmus/controller; the controller crate's build.rs writes its two presets,
     ControllerParams::default_configuration() from the start values and
     ControllerParams::paper_literal() from the values of Section IV (`paper`, where it differs).
     A parameter whose value differs names its deviation of docs/paper-notes.md. Vocabulary and
     an example: docs/architecture.md. -->
<Model name="FlexibleJointController"
       description="Output-feedback backstepping HODNN controller of the flexible-joint manipulator from the link angles only (Chatlatanagulchai and Meckl, Section III): identifier (4)-(5), observer (7), backstepping (8), adaptation (9), saturation, the Section IV reference"
       stopTime="40" stepSize="0.001">
  <LogCategory name="logEvents" description="Initialization and other events"/>
  <LogCategory name="logStatusWarning" description="Warnings"/>
  <LogCategory name="logStatusDiscard" description="Steps that could not be completed (Discard; only with supervisor.enabled = false), with the matrix or state that failed and the time"/>
  <LogCategory name="logStatusError" description="Errors: refused calls and bad arguments (always logged)"/>
  <LogCategory name="logStatusFatal" description="Fatal errors (always logged)"/>
  <LogCategory name="logSupervisor" description="What a step that did its work reports (status OK): supervisor and governor actions with the time and the cause (the first 100; all are counted in supervisor_actions), the reference passing reference.limit, the tracking alarm"/>

  <Inputs>
    <Real name="y{I}" size="2" unit="rad" start="0" set="self.measurement.y[{i}]"
          description="Measured link angle theta{I} (y{I} = x1{I}): connect to the plant's theta{I}"/>
    <Real name="r{I}" size="2" unit="rad" start="0" set="self.measurement.command[{i}]"
          description="External command for joint {I}, shaped by the prefilter (used when reference.source = 1)"/>
  </Inputs>

  <!-- Every output is a sample, held until the next one, computed at the end of the step
       before: no output depends on an input of the same instant but the tracking errors. -->
  <Outputs variability="discrete" dependsOn="">
    <Real name="u{I}" size="2" unit="N.m" get="self.controller.state.output[{i}]"
          description="Torque command u{I}, saturated at +-u_max: computed at the end of the step before, for the present instant, from the observer state predicted to it (0 at the start)"/>
    <Real name="theta_d{I}" size="2" unit="rad"
          get="self.controller.state.reference[{i}].output()"
          description="Reference theta_d{I} at the present instant (Section IV: square wave through 1/(s+2)^3)"/>
    <Real name="tracking_error{I}" size="2" unit="rad" dependsOn="y{I}"
          get="self.measurement.y[{i}] - self.controller.state.reference[{i}].output()"
          description="Tracking error y{I} - theta_d{I} at the present instant"/>
    <Real name="xhat{I}{J}" size="4,2" unit="rad rad rad/s rad/s rad rad rad/s rad/s"
          labels="link angle; link angle; link rate; link rate; motor angle; motor angle; motor rate; motor rate"
          get="self.controller.state.hodnn.x_hat[{k}]"
          description="Observer state x^{I}{J} of eq. (7): estimated {label} of joint {J}"/>
    <Real name="zeta{I}" size="2" unit="rad" get="self.controller.state.hodnn.xi[{i}]"
          description="Output zeta{I} = xi1{I} of the HODNN identifier (4)-(5), integrated open loop with the applied u"/>
    <Real name="f2{I}_hat" size="2" unit="rad/s2" get="self.controller.state.hodnn.diag.f2_hat[{i}]"
          description="f^2{I} of the identifier at the observer state (Fig. 3e, 3f; compare with the plant's f2{I})"/>
    <Real name="e{I}{J}" size="4,2" unit="rad rad rad/s rad/s rad rad rad/s rad/s" get="self.controller.state.hodnn.diag.e[{i}][{j}]"
          description="Backstepping error e{I}{J} = x^{I}{J} - x{I}{J}d of eq. (8)"/>
    <Real name="det_g2_hat" unit="1/s4" get="self.controller.state.hodnn.diag.det_g2"
          unitNote="det of g^2, whose entries are 1/s2 (g^2 x3 in dx2: rad/s2 from rad)"
          description="det g^2 at the observer state (health: the inverse in x3d needs it away from 0)"/>
    <Real name="det_g4_hat" unit="rad2/(kg2.m4)" get="self.controller.state.hodnn.diag.det_g4"
          unitNote="det of g^4, whose entries are rad/(kg.m2) (g^4 u in dx4: rad/s2 from N.m)"
          description="det g^4 at the observer state (health: the inverse in u needs it away from 0)"/>
    <Real name="theta_h_norm" unit="1" get="self.controller.state.hodnn.weight_norms().0"
          unitNote="a norm over weights of rad/s (theta_h1, theta_h3) and rad/s2 (theta_h2, theta_h4): a health figure, in no single unit"
          description="Euclidean norm of all theta_h weights (health)"/>
    <Real name="theta_g_norm" unit="1" get="self.controller.state.hodnn.weight_norms().1"
          unitNote="a norm over the weights of g^1..g^4, of units 1, 1/s2, 1 and rad/(kg.m2)"
          description="Euclidean norm of all theta_g weights (health)"/>
    <Real name="vsc_gain_max" unit="1" get="self.controller.state.hodnn.vsc_gain_max()"
          unitNote="the entries of K_io multiply regressors of different units (eq. 8): no single unit"
          description="Largest adaptive VSC gain K of eq. (9) (health)"/>
    <Real name="saturation_fraction" unit="1" get="self.controller.state.saturation_fraction()"
          description="Fraction of the samples so far with abs(u) at u_max (health)"/>
    <Boolean name="saturated" get="self.controller.state.saturated"
          description="True when abs(u1) or abs(u2) is at u_max in the present sample (health)"/>
    <Boolean name="tracking_alarm" get="self.controller.state.alarm"
          description="True once abs(y - theta_d) has passed error_threshold on a joint at a sample instant (health; logged as a warning with the time)"/>
    <Integer name="supervisor_actions" get="saturating_i32(self.controller.state.supervisor_actions)"
          description="How many times the supervisor acted: observer re-initialisations from y, control-law fallbacks, restarts of the reference, loop-gain governor episodes (health; each logged as a warning with the time and the cause)"/>
    <Real name="supervisor_last_time" unit="s" get="self.controller.state.supervisor_last_time.unwrap_or(-1.0)"
          description="The time of the last supervisor action (-1 if none; health)"/>
    <Real name="input_gain_factor{I}" size="2" unit="1" get="self.controller.state.hodnn.governor.factor[{i}]"
          description="The loop-gain governor's factor lambda on the input gain of joint {I} in the control law: u{I} is the law's u over lambda; 1 unless u{I} chattered (health; see governor.enabled)"/>
    <Integer name="identifier_resyncs" get="saturating_i32(self.controller.state.hodnn.xi_resets)"
          description="How many times the open-loop identifier state xi was re-synchronised to x^ because its output drifted from y (health)"/>
    <Integer name="edge_reads" get="saturating_i32(self.controller.edge_counts()[0])"
          description="How many payload edges were read from the link angles (health; see edge.read)"/>
    <Integer name="edge_programme_solves" get="saturating_i32(self.controller.edge_counts()[2])"
          description="How many times the programme after a read was solved (health; see edge.programme)"/>
  </Outputs>

  <Parameters type="ControllerParams" at="self.controller.params" changed="self.parameters_changed()">
    <Integer name="control_law" field="law" start="0" min="0" max="1"
             description="0 = the paper's backstepping HODNN output feedback (default), 1 = link-angle PD baseline (not in the paper)"/>
    <Real name="sample_period" unit="s" start="0.001" paper="0.001" min="1e-6"
          description="Controller sample period: u changes at most once per sample period; a communication step longer than this is one control period, u held over it"/>
    <Real name="max_communication_step" unit="s" start="0.004" min="1e-6"
          description="The longest communication step served: a longer one is refused with the Error status, nothing computed (not in the paper)"/>
    <Integer name="output_timing" start="0" min="0" max="1"
             description="Which observer state u uses: 0 = the state predicted with the model to the instant u is put out (u for t+h computed at the end of the step from t), 1 = the state corrected at t (one step of computational delay; for comparison)"/>
    <Real name="u_max" unit="N.m" start="15" paper="15" min="1e-9" description="Input saturation limit +-u_max"/>
    <Real name="u_slew_rate" deviation="D24" unit="N.m/s" start="274" paper="0" min="0"
          description="The largest change of the torque put out per second (0 = none): an actuator slew limit, which the observer is told (the torque it predicts with is the one put out)"/>
    <Real name="error_threshold" unit="rad" start="1" min="0"
          description="Tracking error abs(y - theta_d) that raises tracking_alarm and a warning"/>

    <Struct field="reference" type="ReferenceParams">
      <Integer name="reference.source" start="0" min="0" max="1"
               description="0 = square wave of Section IV through the prefilter, 1 = external command r1, r2 through the unit-gain prefilter"/>
      <Real name="reference.amplitude" unit="rad/s3" start="10" paper="10"
            unitNote="the square wave passes 1/(s+p)^3 to become theta_d (rad), so it is rad/s3"
            description="Amplitude of the zero-mean square wave (theta_d = amplitude/pole^3 = 1.25 rad)"/>
      <Real name="reference.period" unit="s" start="20" paper="20" min="1e-6" description="Period of the square wave"/>
      <Real name="reference.pole" unit="1/s" start="2" paper="2" min="1e-9" description="Pole p of the prefilter 1/(s+p)^3"/>
      <Real name="reference.limit" unit="rad" start="0" paper="0" deviation="D17" min="0"
            description="The prefilter's input is clamped so that abs(theta_d) stays within this (0 = no limit): the envelope the identifier's model was fitted in; a warning the first time the reference passes it"/>
      <Boolean name="reference.init_from_y" start="true" paper="false" deviation="D18"
               description="The prefilter starts at rest at the first measurement, theta_d(0) = y(0) (Section IV: at 0; identical when the arm starts at 0)"/>
    </Struct>

    <Struct field="hodnn" type="HodnnParams">
      <!-- The identifier (4)-(5): xi'_i = f^_i + g^_i xi_(i+1), f^_io = -a_io xi_io + theta_hio^T z_hio, g^_iop = theta_giop^T z_giop. -->
      <Struct field="identifier" type="Identifier">
        <Real name="identifier.a" size="4,2" unit="1/s"
              start="0 0 0.0014900868266694684 0.0069269332703745376 0 0 3.4707274012945417 4.214285714161346"
              paper="15" deviation="D1 D1 D2 D2 D1 D1 D2 D2"
              description="a_{I}{J} of eq. (5)"/>
        <Real name="identifier.kappa" size="4" unit="rad rad/s rad rad/s" start="8 2 4 4" paper="1" deviation="D4" min="1e-9"
              unitNote="z = s(xi_i/kappa_i) needs a dimensionless argument: kappa_i has the unit of xi_i (x1, x3 rad; x2, x4 rad/s)"
              description="Input scale of the logistic regressors of x{I}: z = s(xi/kappa) (1: no scale)"/>
        <Real name="identifier.theta_h1" size="2" unit="rad/s" start="0" paper="0"
              unitNote="theta_h1o is f^1o (rad/s) with the regressor 1"
              description="Initial weight theta_h1{I} of f^1{I} (regressor 1)"/>
        <Real name="identifier.theta_h2" size="2,9" unit="rad/s2" start="0" paper="0"
              labels="z1 z2 z3 z4 z3*z4 z3^2 z4^2 z7 z8 z1 z2 z3 z4 z3*z4 z3^2 z4^2 z7 z8"
              unitNote="theta_h2o multiplies dimensionless regressors into f^2o, an acceleration: rad/s2"
              description="Initial weight of {label} in f^2{I}"/>
        <Real name="identifier.theta_h3" size="2" unit="rad/s" start="0" paper="0"
              description="Initial weight theta_h3{I} of f^3{I} (regressor 1)"/>
        <Real name="identifier.theta_h4" size="2,4" unit="rad/s2" start="0" paper="0.5" deviation="D3"
              labels="z1 z3 z5 z7 z2 z4 z6 z8"
              description="Initial weight of {label} in f^4{I} (Section IV prints theta_f4{I}(0) = 0.5, read as every entry)"/>
        <Real name="identifier.theta_g1" size="2,2" field="theta_g[0]" unit="1" start="1 0 0 1" paper="0" deviation="D1"
              unitNote="g^1 x2 is dx1: rad/s from rad/s, so g^1 is dimensionless"
              description="Initial weight of g^1{I}{J} = theta * 1"/>
        <Real name="identifier.theta_g2" size="2,2" field="theta_g[1]" unit="1/s2"
              start="1.5269359683976704 -1.5331793260294257 -1.5193509691221314 11.56213263938569"
              paper="6 -5 2 20" deviation="D3"
              unitNote="g^2 x3 is dx2: rad/s2 from a motor angle in rad, with g^2 = theta_g2 z2 and z2 dimensionless: 1/s2"
              description="Initial weight of g^2{I}{J} = theta * z2 (Section IV), or the constant term of g^2{I}{J} with identifier.periodic_regressors"/>
        <Real name="identifier.theta_g3" size="2,2" field="theta_g[2]" unit="1" start="1 0 0 1" paper="0" deviation="D1"
              description="Initial weight of g^3{I}{J} = theta * 1"/>
        <Real name="identifier.theta_g4" size="2,2" field="theta_g[3]" unit="rad/(kg.m2)"
              start="58.8235294117647 0 0 71.42857142857143" paper="60 0 0 70" deviation="D3"
              unitNote="g^4 u is dx4: rad/s2 from a torque in N.m = kg.m2/s2, so rad/(kg.m2), the unit of J^-1 (with the radian kept)"
              description="Initial weight of g^4{I}{J} = theta * 1"/>
        <Boolean name="identifier.f2_motor_rate_terms" start="true" paper="true"
                 description="Keep z7, z8 (motor rates) in the regressors of f^2"/>
        <Boolean name="identifier.spring_deflection" deviation="D21" start="true" paper="false"
                 description="The spring deflection (D21): g^2 acts on xi3 - xi1 (f^2 gains -g^2 xi1), f^4 gains the motor-side spring k4 (xi1 - xi3), and the logistic inputs of the motor angles become those of the deflections s((xi3 - xi1)/kappa3). Eq. (1) depends on theta1, theta5 only through theta1 - theta5"/>
        <Boolean name="identifier.periodic_regressors" deviation="D22" start="true" paper="false"
                 description="Regressors periodic in theta2 and free of theta1 (D22): z1 = (1 + cos xi12)/2, z2 = (1 + sin xi12)/2, and g^2 = theta_g2 + theta_g2c cos xi12 + theta_g2cc cos^2 xi12 (Section IV: g^2 = theta_g2 z2)"/>
        <Real name="identifier.theta_g2c" deviation="D22" size="2,2" unit="1/s2" start="0.008080826441760022 -2.029700335770299 -2.064165984384191 4.056329999060673" paper="0"
              description="Initial weight of cos(theta2) in g^2{I}{J} (identifier.periodic_regressors)"/>
        <Real name="identifier.theta_g2cc" deviation="D22" size="2,2" unit="1/s2" start="0.3774203939503454 -0.36102947971646326 -0.406312803019637 2.772238087103776" paper="0"
              description="Initial weight of cos(theta2)^2 in g^2{I}{J} (identifier.periodic_regressors)"/>
        <Real name="identifier.beta2" deviation="D21" size="2" unit="s" start="0.04 0.04" paper="0"
              description="Damping beta{I} of the spring of joint {I} in the row of the link rates: g^2 acts on (xi3 - xi1) + beta (xi4) - gamma (xi2) (identifier.spring_deflection; eq. (1): B1/K1)"/>
        <Real name="identifier.gamma2" deviation="D21" size="2" unit="s" start="0.09 0.09" paper="0"
              description="Damping gamma{I} of the link rate of joint {I} in what g^2 acts on (identifier.spring_deflection; eq. (1): (B1 + F1)/K1)"/>
        <Real name="identifier.b4" deviation="D21" size="2" unit="1/s" start="0.18422202714844607 0.2142857141352989" paper="0"
              description="Link-rate term b4{I} xi2{I} of f^4{I} (identifier.spring_deflection; eq. (1): B2/J)"/>
        <Real name="identifier.theta_v" deviation="D22" size="2,3" unit="1" start="0.18485699816209972 0.36800954469391567 0.17981737272328568 -1.384315185093338 -0.37678687407250216 -0.17505355510331208" paper="0"
              labels="sin(theta2)*dtheta1^2 sin(theta2)*dtheta1*dtheta2 sin(theta2)*dtheta2^2 sin(theta2)*dtheta1^2 sin(theta2)*dtheta1*dtheta2 sin(theta2)*dtheta2^2"
              unitNote="weights of products of two rates (rad2/s2) in f^2 (rad/s2): 1/rad"
              description="Weight of {label} in f^2{I}: the Coriolis and centrifugal terms of eq. (1) (identifier.periodic_regressors)"/>
        <Real name="identifier.k4" deviation="D21" size="2" unit="1/s2" start="4.413373639287327 5.357142856806956" paper="0"
              description="Motor-side spring k4{I} of f^4{I}: k4 (xi1{I} - xi3{I}) (identifier.spring_deflection)"/>
        <Integer name="identifier.integrator" start="1" paper="0" deviation="D29" min="0" max="1"
                 description="How the open-loop identifier state xi of (4)-(5) is integrated over a substep: 0 = classical RK4 (four flows), 1 = Heun's second-order step (two flows). xi reaches only the outputs zeta and identifier_resyncs: no u depends on it"/>
      </Struct>

      <!-- The observer (7). -->
      <Struct field="observer" type="ObserverParams">
        <Integer name="observer.mode" start="1" paper="0" deviation="D5" min="0" max="1"
                 description="0 = eq. (7) as printed (continuous, gains l/eta^k, integrated over the sample), 1 = sampled: model prediction, then correction through the inverse Jacobian of H^ with discrete pole placement"/>
        <Real name="observer.l" size="4" unit="1/s 1/s2 1/s3 1/s4" start="113 3332 9220 6000" paper="113 3332 9220 6000"
              unitNote="l_k/eta^k (eta dimensionless) multiplies y - x^1 (rad) into the k-th output derivative (rad/s^k)"
              description="Observer gain l{I} of eq. (7), used when observer.mode = 0"/>
        <Real name="observer.eta" unit="1" start="0.1" paper="0.1" min="1e-9" max="1"
              description="Observer high-gain parameter eta of eq. (7), used when observer.mode = 0"/>
        <Real name="observer.pole" size="4" field="poles" unit="1/s" start="191 229.2 267.4 305.6" min="1e-9" deviation="D5"
              description="Pole {I} of the sampled observer's output-derivative chain, -observer.pole[{I}] (used when observer.mode = 1; deviation D5)"/>
        <Real name="observer.jacobian_step" unit="1" start="0" min="0"
              unitNote="one step for every state, each in its own unit (rad or rad/s)"
              description="Jacobian of H^ in the observer (7): 0 = analytic (exact); a positive value = central differences of H^ with this step (a cross-check, 16 evaluations of H^ per sample)"/>
        <Integer name="observer.jacobian_period" start="2" paper="1" deviation="D31" min="1" max="1000"
                 description="Recompute the observer's Jacobian of H^ every this many samples and hold it in between (eq. (7): every sample, 1; larger values trade accuracy of the correction for speed, see docs/performance.md)"/>
        <Integer name="observer.predictor" start="1" paper="0" deviation="D30" min="0" max="1"
                 description="How the observer's prediction of x^ over a substep is integrated: 0 = classical RK4 (four flows, the first shared with the control law), 1 = Heun's second-order step (two flows, the first shared)"/>
        <Real name="observer.disturbance_pole" deviation="D23" unit="1/s" start="0" paper="0" min="0"
              description="The extended state (D23): the fifth pole of each joint's output-derivative chain, that of an estimate w^ of the torque the model misses (a disturbance, or the share of u an arm of another input gain answers with); the model gets u + w^, the control law puts out its u - w^ (0 = none)"/>
        <Boolean name="observer.init_from_y" start="true" paper="false" deviation="D10"
                 description="Start the observer and the identifier at x^1(0) = xi1(0) = y(0), the first measurement, and with identifier.spring_deflection the motor angles there too, x^3(0) = xi3(0) = y(0) (Section IV: all initial values zero; identical when the arm starts at theta = 0)"/>
      </Struct>

      <!-- Backstepping with the smooth VSC terms (8). -->
      <Struct field="backstepping" type="BacksteppingParams">
        <Real name="backstepping.c" size="4" unit="1/s" start="5.94 21.2 14.8 4.03" paper="50" deviation="D6" min="0"
              description="Backstepping gain c{I} of eq. (8)"/>
        <Real name="backstepping.mu" size="4" unit="rad rad/s rad rad/s" start="0.1" paper="0.1" min="1e-12"
              unitNote="atan(e_i/mu_i) in phi of eq. (8) needs a dimensionless argument: mu_i has the unit of e_i"
              description="Width mu{I} of the smooth VSC of eq. (8)"/>
        <Real name="backstepping.g1U" size="2,2" field="g_upper[0]" unit="1" start="1 0 0 1" paper="1 0 0 1"
              description="Bound g_1U{I}{J} of abs(g_1{I}{J}) in the cross term of eq. (8)"/>
        <Real name="backstepping.g2U" size="2,2" field="g_upper[1]" unit="1/s2" start="4 8 8 30" paper="4 8 8 30"
              unitNote="a bound of abs(g_2), which is 1/s2"
              description="Bound g_2U{I}{J} of abs(g_2{I}{J}) in the cross term of eq. (8)"/>
        <Real name="backstepping.g3U" size="2,2" field="g_upper[2]" unit="1" start="1 0 0 1" paper="1 0 0 1"
              description="Bound g_3U{I}{J} of abs(g_3{I}{J}) in the cross term of eq. (8)"/>
        <Integer name="backstepping.cross_term" start="0" paper="0" min="0" max="2"
                 description="Cross term of eq. (8): 0 = g_(i-1)U e_(i-1) as printed, 1 = g^_(i-1)^T e_(i-1), 2 = none"/>
        <Integer name="backstepping.derivative_mode" start="1" min="0" max="1"
                 description="How the derivatives of the virtual controls in eq. (8) are formed (the paper does not say): 0 = exact along the model flow with the previous u, 1 = the same with one Newton step on the algebraic loop in u"/>
        <Integer name="backstepping.newton_period" start="10" min="1" max="1000"
                 description="With backstepping.derivative_mode = 1: recompute the Jacobian of the Newton step (two more evaluations of the chain of eq. (8)) every this many samples and hold it in between, a chord method (1 = every sample; see docs/performance.md)"/>
        <Boolean name="backstepping.vsc_enabled" start="false" paper="true" deviation="D7"
                 description="Smooth variable structure terms K^T phi of eq. (8) and their adaptation (9)"/>
        <Real name="backstepping.bound" size="4" unit="rad/s rad/s2 rad/s rad/s2" start="0" paper="0" deviation="D25" min="0"
              unitNote="c_i e_i in step i of eq. (8) has the unit of the derivative of x_i: rad/s, rad/s2, rad/s, rad/s2"
              description="Bound b{I} of the feedback term of step {I} of eq. (8): c_i e_i becomes (2 b_i/pi) atan(pi c_i e_i/(2 b_i)), the same slope at zero and never beyond b_i (0 = linear, the paper)"/>
        <Real name="backstepping.reference_jerk_tau" unit="s" start="0.0116" paper="0" deviation="D8" min="0"
              description="Time constant of the critically damped filter on the reference jerk used in the feed-forward of x4d and u (0 = none)"/>
      </Struct>

      <!-- The adaptation laws (9). -->
      <Struct field="adaptation" type="AdaptationParams">
        <Real name="adaptation.gamma_k" unit="1" start="10" paper="10" min="0"
              unitNote="K_io mixes entries of different units (see vsc_gain_max); the paper uses one Gamma_k for all"
              description="Adaptation gain Gamma_k of eq. (9)"/>
        <Real name="adaptation.sigma_k" unit="1" start="1" paper="1" min="0" unitNote="as adaptation.gamma_k"
              description="Leakage sigma_k of eq. (9)"/>
        <Real name="adaptation.gamma_h" unit="1/s2" start="10" paper="10" min="0"
              unitNote="theta_h' = Gamma_h (z e - sigma_h theta_h): theta_h1 (rad/s) per second from e1 (rad), theta_h2 (rad/s2) per second from z e2 (rad/s), the same for rows 3 and 4: 1/s2"
              description="Adaptation gain Gamma_h of eq. (9)"/>
        <Real name="adaptation.sigma_h" unit="s" start="1" paper="1" min="0"
              unitNote="sigma_h theta_h has the unit of z e: rad from theta_h1 (rad/s), rad/s from theta_h2 (rad/s2): s"
              description="Leakage sigma_h of eq. (9)"/>
        <Real name="adaptation.gamma_g" unit="1" start="0.01" paper="0.01" min="0"
              unitNote="theta_g' = Gamma_g (z e_i x_(i+1)d - sigma_g theta_g) needs 1/(rad2.s2) in row 2 and s2/(kg2.m4) in row 4: the paper's one Gamma_g has no consistent unit"
              description="Adaptation gain Gamma_g of eq. (9)"/>
        <Real name="adaptation.sigma_g" unit="1" start="800" paper="0" deviation="D9" min="0"
              unitNote="as adaptation.gamma_g (rad2.s in row 2, kg2.m4/s3 in row 4)"
              description="Leakage sigma_g of eq. (9) (800: the paper's own rule sigma &gt;= min(2 c_i)/Gamma_g)"/>
        <Boolean name="adaptation.leak_to_initial" start="true" paper="false" deviation="D9"
                 description="Leakage toward the initial weights, sigma (theta - theta(0)), instead of sigma theta"/>
        <Boolean name="adaptation.kinematic_rows" start="false" paper="true" deviation="D1"
                 description="Adapt theta_h1, theta_h3, theta_g1, theta_g3 (false: fixed, the plant has x1' = x2, x3' = x4)"/>
        <Real name="adaptation.vsc_k_max" unit="1" start="0" min="0" unitNote="as vsc_gain_max"
              description="Upper bound on every adaptive VSC gain K; 0 = unbounded (Section IV: unbounded)"/>
        <Boolean name="adaptation.g_projection" start="false"
                 description="Projection of the g^2, g^4 weights (not in the paper): each within +-adaptation.g_projection_fraction of its initial value, det kept above adaptation.g_projection_det_ratio of its initial value"/>
        <Real name="adaptation.g_projection_fraction" unit="1" start="0.5" min="0"
              description="Projection box of the g^2, g^4 weights, relative to their initial values"/>
        <Real name="adaptation.g_projection_det_ratio" unit="1" start="0.25" min="0"
              description="Smallest det g^ / det g^(0) the projection allows"/>
        <Real name="adaptation.deadband" unit="rad" start="0" min="0"
              description="Adaptation paused while max abs(e1) is below this (not in the paper: 0)"/>
        <Real name="adaptation.theta_h_bound" unit="1" start="10" paper="0" deviation="D15" min="0"
              unitNote="one bound for weights of rad/s and rad/s2 (as theta_h_norm)"
              description="Projection of every theta_h weight into theta_h(0) +- this (0 = none)"/>
        <Boolean name="adaptation.pause_saturated" start="true" paper="false" deviation="D16"
                 description="Anti-windup: the adaptation (9) paused at the samples where the unsaturated u is beyond +-u_max"/>
      </Struct>

      <!-- The supervisor, not in the paper. -->
      <Struct field="supervisor" type="SupervisorParams">
        <Boolean name="supervisor.enabled" start="true" paper="false" deviation="D13"
                 description="The supervisor: x^ and xi re-initialised from y when x^ is not finite, the innovation or an estimated rate exceeds its limit, or dH^/dx^ is singular; when u has no finite value, x^ from y, then the initial weights, then u = 0; the tracking restart below. Each action logged with the time and counted in supervisor_actions"/>
        <Real name="supervisor.innovation_limit" unit="rad" start="0.5" min="0"
              description="Largest abs(y - x^1) before x^ is re-initialised from y (and abs(y - zeta) before xi is re-synchronised to x^)"/>
        <Real name="supervisor.rate_limit" unit="rad/s" start="1000" min="0"
              description="Largest estimated link or motor rate abs(x^2), abs(x^4) before x^ is re-initialised from y"/>
        <Real name="supervisor.error_limit" unit="rad" start="0" paper="0" deviation="D14" min="0"
              description="Tracking restart (0 = off): when abs(y - theta_d) exceeds this at a sample, the weights go back to their initial values and the reference restarts from the arm (theta_d = y, its rate = x^2)"/>
        <Real name="supervisor.holdoff" unit="s" start="0.2" min="0"
              description="The least time between two tracking restarts"/>
        <Boolean name="supervisor.reinit_rates" start="true" paper="false" deviation="D20"
                 description="A re-initialisation of x^ from y sets the link and motor rates to the backward difference of y over the last sample (false: to 0, which repeats the re-initialisation every sample while the arm moves)"/>
      </Struct>

      <!-- The loop-gain governor, not in the paper. -->
      <Struct field="governor" type="GovernorParams">
        <Boolean name="governor.enabled" start="false" paper="false" deviation="D19"
                 description="Loop-gain governor: while the chatter level of u1 or u2 (the mean of abs(du)/dt over governor.window) is above governor.threshold, the input gain of that joint that the control law (8) divides by (its row of g^4) is raised by a factor lambda (input_gain_factor1, input_gain_factor2): u/lambda is put out, the law saturating at +-lambda*u_max; the observer keeps g^4 and sees the torque put out. lambda returns to 1 otherwise. Each episode logged with the time and counted in supervisor_actions"/>
        <Real name="governor.threshold" unit="N.m/s" start="500" min="0"
              description="The chatter level mean abs(du)/dt above which lambda rises (500 N.m/s = 0.5 N.m per 1 ms sample)"/>
        <Real name="governor.window" unit="s" start="0.2" min="0"
              description="The averaging time of the chatter level (exponentially weighted)"/>
        <Real name="governor.rise" unit="1/s" start="2" min="0"
              description="The rate of rise of ln(lambda) while the chatter level is above the threshold"/>
        <Real name="governor.recovery" unit="s" start="20" min="0"
              description="The time constant with which ln(lambda) returns to 0 otherwise (0 = lambda kept)"/>
        <Real name="governor.max_factor" unit="1" start="4" min="1"
              description="The largest lambda"/>
        <Real name="governor.error_gate" unit="rad" start="0.06" min="0"
              description="While abs(y - theta_d) is above this on a joint, lambda does not rise: the loop needs its authority (0 = no gate)"/>
        <Real name="governor.gated_recovery" unit="s" start="1" min="0"
              description="The time constant with which ln(lambda) returns to 0 while abs(y - theta_d) is above governor.error_gate (0 = governor.recovery)"/>
      </Struct>

      <Real name="u_filter_tau" unit="s" start="0" min="0"
            description="Time constant of a first-order low-pass on the saturated u (not in the paper: 0 = off)"/>
    </Struct>

    <!-- The link-angle PD baseline (control_law = 1), not in the paper. -->
    <Struct field="pd" type="PdGains">
      <Real name="pd.kp" size="2" unit="N.m/rad" start="0.1 0.1"
            description="PD baseline (control_law = 1): proportional gain of joint {I}"/>
      <Real name="pd.kd" size="2" unit="N.m.s/rad" start="0.3 0.1"
            description="PD baseline: derivative gain of joint {I}"/>
      <Real name="pd.derivative_time_constant" unit="s" start="0.002" min="0"
            description="PD baseline: time constant of the filter on the differenced link angle"/>
    </Struct>
    <!-- The answer to a payload edge, not in the paper. -->
    <Struct field="edge" type="EdgeParams">
      <Boolean name="edge.read" start="true" paper="false" deviation="D28"
               description="Read a payload's edges from the link angles: the identifier's model run open loop from x^ over the last samples with the torques put out, an edge read where a change of the factor of g^2 from one instant on removes edge.threshold times the residual's running level, confirmed by 3 tests; the factor read holds for edge.hold s, then g^2 is the fit's again (while on, g^2 is the fit's times the factor read: it is not adapted). Not before 2 s. Reads are counted in edge_reads"/>
      <Boolean name="edge.rerun" start="true" paper="false" deviation="D27"
               description="On a read, put the controller back to its state before the edge and run it again over the steps since with the factor read (the torques put out kept), so the observer's misreading of the first milliseconds after the edge does not stay in x^"/>
      <Boolean name="edge.programme" start="true" paper="false" deviation="D26"
               description="For edge.hold s after a read, the first move of a programme on the identifier's model (0.3 s of 5 ms steps, u held over 10 ms blocks, cost of the squared angle and 0.05 s times rate errors, +-edge.programme_u_max) is put out in place of the u of (8)"/>
      <Real name="edge.fit_payload" unit="1" start="1.49" min="1e-9"
            description="The payload factor the identifier was fitted with: a read ratio of inertias r above 1 is a payload r picked up onto the bare arm (the factor of g^2 becomes edge.fit_payload / r), below 1 its release (the factor edge.fit_payload)"/>
      <Real name="edge.hold" unit="s" start="0.4" min="1e-6"
            description="How long a read holds (and the programme acts) before g^2 is the fit's again"/>
      <Real name="edge.threshold" unit="1" start="300" min="1e-9"
            description="How many times the residual's running level a read must remove"/>
      <Real name="edge.read_period" unit="s" start="0.002" min="0" max="0.003" deviation="D28"
            description="The read keeps the first sample instant at or after each instant of a grid of this period (the torque over the samples it passes over averaged into the last one kept) and runs the model in steps of that length between them: 0 = every sample instant, the model in steps of at most 1 ms"/>
      <Real name="edge.programme_u_max" unit="N.m" start="14.5" min="1e-9"
            description="The programme's bound on abs(u) (below u_max: no sample at the limit)"/>
      <Real name="edge.programme_period" unit="s" start="0.005" min="1e-6"
            description="The programme is solved at most once per this period; between solves its plan's u is put out"/>
      <Real name="edge.programme_abort" unit="rad" start="0.03" min="0"
            description="A tracking error abs(y - theta_d) above which the programme gives the arm back to (8) for the rest of edge.hold (0 = never)"/>
    </Struct>
  </Parameters>
</Model>
