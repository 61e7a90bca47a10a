//! The two-link flexible-joint manipulator of eq. (1) with the Section IV numbers.
//!
//! State x̄4 = (x1, x2, x3, x4) with x1 = [θ1, θ2]ᵀ (link angles), x2 = [θ̇1, θ̇2]ᵀ,
//! x3 = [θ5, θ6]ᵀ (motor/sprocket angles), x4 = [θ̇5, θ̇6]ᵀ:
//!
//! ```text
//! ẋ1 = x2 + d_a1
//! ẋ2 = f2 + g2 (x3 + d_a2),   f2 = −M⁻¹[V x2 + F1 + B1(x2 − x4) + K1 x1],  g2 = M⁻¹ K1
//! ẋ3 = x4 + d_a3
//! ẋ4 = f4 + g4 (T + d_a4),    f4 = −J⁻¹[F2 − B2(x2 − x4) − K2(x1 − x3)],   g4 = J⁻¹
//! y  = x1
//! ```
//!
//! The commanded torque u reaches the motors through the deadzone (2) and the backlash (3):
//! u → τ → T. Integration is classical RK4 with the input held over each step.

use crate::noise::WhiteNoise;
use crate::params::PlantParams;
use crate::State;
use flexible_joint_common::math;
use flexible_joint_common::rk4::rk4_step;
use nalgebra::{Matrix2, Vector2};

mod hybrid;
pub use hybrid::{Discrete, Jacobian, EVENT_INDICATORS, OFFSET};

/// A step that produced a non-finite state; the plant keeps the state it had before the step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepFailure {
    /// Index into [θ1, θ2, θ̇1, θ̇2, θ5, θ6, θ̇5, θ̇6] of the first non-finite state.
    pub state_index: usize,
    /// The time of the substep at which it appeared.
    pub time: f64,
}

impl StepFailure {
    pub fn state_name(&self) -> &'static str {
        STATE_NAMES[self.state_index]
    }
}

/// Names of the state vector's entries, as the FMU outputs call them.
pub const STATE_NAMES: [&str; 8] = [
    "theta1", "theta2", "dtheta1", "dtheta2", "theta5", "theta6", "dtheta5", "dtheta6",
];

/// The signals held over one RK4 substep.
#[derive(Debug, Clone, Copy)]
struct Held {
    /// Payload factor on M and V.
    scale: f64,
    /// d_a2 (on x3 inside g2(x3 + d_a2)).
    d2: Vector2<f64>,
    /// d_a3 (on ẋ3).
    d3: Vector2<f64>,
    /// The driving torque T.
    torque: Vector2<f64>,
}

flexible_joint_common::codec_struct! {
    /// The manipulator with its actuators: the state, the held input and the backlash memory.
    #[derive(Debug, Clone)]
    pub struct Plant {
        pub params: PlantParams,
        state: State,
        /// The backlash output T at the end of the last step (the memory of eq. 3).
        backlash_memory: [f64; 2],
        /// The commanded torque u, held until changed.
        pub input: [f64; 2],
        time: f64,
        start_time: f64,
        noise: WhiteNoise,
    }
}

impl Plant {
    pub fn new(params: PlantParams) -> Self {
        let mut plant = Plant {
            state: State::from(params.initial_state),
            backlash_memory: params.initial_backlash_output,
            input: [0.0; 2],
            time: 0.0,
            start_time: 0.0,
            noise: WhiteNoise::new(params.noise.seed),
            params,
        };
        plant.initialize(0.0);
        plant
    }

    /// Sets the state to the initial values of the parameters, at `start_time`.
    pub fn initialize(&mut self, start_time: f64) {
        self.state = State::from(self.params.initial_state);
        self.backlash_memory = self.params.initial_backlash_output;
        self.noise = WhiteNoise::new(self.params.noise.seed);
        self.time = start_time;
        self.start_time = start_time;
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    pub fn input(&self) -> [f64; 2] {
        self.input
    }

    /// Sets the commanded torque u, held over the following steps.
    pub fn set_input(&mut self, u: [f64; 2]) {
        self.input = u;
    }

    /// τ of eq. (2) for the present input.
    pub fn deadzone_output(&self) -> [f64; 2] {
        let p = &self.params;
        self.input.map(|u| p.deadzone.output(u))
    }

    /// T of eq. (3) for the present input: the play operator applied to the memory.
    pub fn backlash_output(&self) -> [f64; 2] {
        let tau = self.deadzone_output();
        [0, 1].map(|i| self.params.backlash.output(self.backlash_memory[i], tau[i]))
    }

    /// The payload factor on M and V at the present time.
    pub fn payload_scale(&self) -> f64 {
        self.params.payload.scale(self.time)
    }

    /// The inertia matrix M(θ2), times the payload factor.
    fn inertia(&self, theta2: f64, scale: f64) -> Matrix2<f64> {
        let p = &self.params;
        let c = math::cos(theta2);
        let m11 = p.m11_const + p.m11_cos * c;
        let m12 = p.m12_const + p.m12_cos * c;
        Matrix2::new(m11, m12, m12, p.m22) * scale
    }

    /// V(x1, x2) x2, the Coriolis and centrifugal torques, times the payload factor.
    fn coriolis(&self, theta2: f64, velocity: &Vector2<f64>, scale: f64) -> Vector2<f64> {
        let v = self.params.v_coeff * math::sin(theta2) * scale;
        let (w1, w2) = (velocity[0], velocity[1]);
        Vector2::new(-v * (2.0 * w1 + w2) * w2, v * w1 * w1)
    }

    /// The deterministic part of d_a1 = d_a4 = [sin_gain·sin(θ1θ̇1), atan_gain·arctan(θ1θ̇2)].
    fn smooth_disturbance(&self, x: &State) -> Vector2<f64> {
        let p = &self.params;
        if !p.disturbance.enabled {
            return Vector2::zeros();
        }
        Vector2::new(
            p.disturbance.sin_gain * math::sin(x[0] * x[2]),
            p.disturbance.atan_gain * math::atan(x[0] * x[3]),
        )
    }

    /// f2 of eq. (1): −M⁻¹[V x2 + F1 + B1(x2 − x4) + K1 x1], at state `x` and payload `scale`.
    fn f2_at(&self, x: &State, scale: f64) -> Vector2<f64> {
        let p = &self.params;
        let (x1, x2, x4) = (
            Vector2::new(x[0], x[1]),
            Vector2::new(x[2], x[3]),
            Vector2::new(x[6], x[7]),
        );
        let m = self.inertia(x[1], scale);
        let rhs = self.coriolis(x[1], &x2, scale)
            + x2.component_mul(&Vector2::from(p.f1))
            + (x2 - x4).component_mul(&Vector2::from(p.b1))
            + x1.component_mul(&Vector2::from(p.k1));
        -solve2(&m, &rhs)
    }

    /// f2 of eq. (1) at the present state and time (Fig. 3e–f).
    pub fn f2(&self) -> [f64; 2] {
        let f = self.f2_at(&self.state, self.payload_scale());
        [f[0], f[1]]
    }

    /// The right-hand side of eq. (1).
    fn derivative(&self, x: &State, held: &Held) -> State {
        let p = &self.params;
        let x1 = Vector2::new(x[0], x[1]);
        let x2 = Vector2::new(x[2], x[3]);
        let x3 = Vector2::new(x[4], x[5]);
        let x4 = Vector2::new(x[6], x[7]);
        let k1 = Vector2::from(p.k1);
        let d14 = self.smooth_disturbance(x);
        let dx1 = x2 + d14;
        // ẋ2 = f2 + g2(x3 + d_a2), g2 = M⁻¹K1: one solve of M·ẋ2 = −(…) + K1(x3 + d_a2).
        let m = self.inertia(x[1], held.scale);
        let force = -(self.coriolis(x[1], &x2, held.scale)
            + x2.component_mul(&Vector2::from(p.f1))
            + (x2 - x4).component_mul(&Vector2::from(p.b1))
            + x1.component_mul(&k1))
            + (x3 + held.d2).component_mul(&k1);
        let dx2 = solve2(&m, &force);
        let dx3 = x4 + held.d3;
        // ẋ4 = J⁻¹[−F2 + B2(x2 − x4) + K2(x1 − x3)] + J⁻¹(T + d_a4).
        let torque = -x4.component_mul(&Vector2::from(p.f2))
            + (x2 - x4).component_mul(&Vector2::from(p.b2))
            + (x1 - x3).component_mul(&Vector2::from(p.k2))
            + held.torque
            + d14;
        let dx4 = torque.component_div(&Vector2::from(p.j));
        State::from_column_slice(&[
            dx1[0], dx1[1], dx2[0], dx2[1], dx3[0], dx3[1], dx4[0], dx4[1],
        ])
    }

    /// ẋ of eq. (1) at state `x` for the driving torque `torque`, payload factor `scale`, with
    /// no white noise (the deterministic disturbances follow `disturbance.enabled`). For
    /// offline fits of models to the plant.
    pub fn derivative_at(&self, x: &State, torque: [f64; 2], scale: f64) -> State {
        let held = Held {
            scale,
            d2: Vector2::zeros(),
            d3: Vector2::zeros(),
            torque: Vector2::from(torque),
        };
        self.derivative(x, &held)
    }

    /// The white noise (d_a2, d_a3) held over the noise sample that contains `t`.
    fn noise_at(&self, t: f64) -> (Vector2<f64>, Vector2<f64>) {
        let p = &self.params;
        if !p.disturbance.enabled || p.noise.std == 0.0 {
            return (Vector2::zeros(), Vector2::zeros());
        }
        // The sample index, robust to t = k·period − 1e-15.
        let k = ((t - self.start_time) / p.noise.sample_period + 1e-6).floor();
        let k = if k > 0.0 { k as u64 } else { 0 };
        let n = self.noise.sample(k);
        let s = p.noise.std;
        (
            Vector2::new(s * n[0], s * n[1]),
            Vector2::new(s * n[2], s * n[3]),
        )
    }

    /// The most RK4 substeps one call of [`Plant::step`] takes (about a second of CPU time).
    pub const MAX_SUBSTEPS: f64 = 1e7;

    /// The number of substeps a step of `h` takes, if it is at most [`Plant::MAX_SUBSTEPS`].
    pub fn substeps(&self, h: f64) -> Option<u64> {
        let n = self.substep_count(h);
        (n <= Self::MAX_SUBSTEPS).then_some(n as u64)
    }

    /// ⌈h / max_substep⌉ (at least 1), as a float; a step a hair longer than a multiple of
    /// `max_substep` (rounding) takes no extra substep.
    fn substep_count(&self, h: f64) -> f64 {
        ((h / self.params.max_substep) * (1.0 - 1e-12))
            .ceil()
            .max(1.0)
    }

    /// Advances from the present time by `h` with the present input held: RK4 in equal
    /// substeps no longer than `max_substep`, the substep times start + i·h/n. The payload factor
    /// and the noise are taken at each substep's start and held over it. On a non-finite state
    /// nothing changes and the failure is returned.
    pub fn step(&mut self, h: f64) -> Result<(), StepFailure> {
        let torque = self.backlash_output();
        let substeps = self.substep_count(h);
        let hs = h / substeps;
        let t0 = self.time;
        let mut x = self.state;
        for i in 0..substeps as u64 {
            let t = t0 + i as f64 * hs;
            let (d2, d3) = self.noise_at(t);
            let held = Held {
                scale: self.params.payload.scale(t),
                d2,
                d3,
                torque: Vector2::from(torque),
            };
            x = rk4_step(&x, hs, |x, _| self.derivative(x, &held));
            if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
                return Err(StepFailure {
                    state_index: bad,
                    time: t,
                });
            }
        }
        self.state = x;
        self.backlash_memory = torque;
        self.time = t0 + h;
        Ok(())
    }

    /// Sets the time without integrating (the FMI layer aligns it with the master's clock).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    /// The mechanical energy of the conservative plant (no friction, damping, disturbance):
    /// E = ½ẋ1ᵀ M ẋ1 + ½(x1 − x3)ᵀ K1 (x1 − x3) + ½ Σᵢ rᵢ Jᵢ ẋ4ᵢ², with rᵢ = K1ᵢ/K2ᵢ.
    ///
    /// Derivation: with K2 = K1/r, multiplying the motor equation J ẍ3 = K2(x1 − x3) + T by r
    /// gives rJ ẍ3 = K1(x1 − x3) + rT, so the motor side's kinetic energy carries the factor r;
    /// and ẋ1ᵀ(½Ṁ − V)ẋ1 = 0 for the Section IV M and V (the cos coefficients 0.06 = 2·0.03 and
    /// V's 0.03 come from the same l1(m2a2 + mp l2)), so dE/dt = rᵀ(ẋ3 ∘ T).
    pub fn energy(&self) -> f64 {
        let p = &self.params;
        let x = &self.state;
        let scale = self.payload_scale();
        let w = Vector2::new(x[2], x[3]);
        let kinetic_links = 0.5 * w.dot(&(self.inertia(x[1], scale) * w));
        let mut spring = 0.0;
        let mut kinetic_motors = 0.0;
        for i in 0..2 {
            let deflection = x[i] - x[4 + i];
            spring += 0.5 * p.k1[i] * deflection * deflection;
            let r = p.k1[i] / p.k2[i];
            kinetic_motors += 0.5 * r * p.j[i] * x[6 + i] * x[6 + i];
        }
        kinetic_links + spring + kinetic_motors
    }
}

/// Solves the 2×2 system A z = b by Cramer's rule (A is M, positive definite).
fn solve2(a: &Matrix2<f64>, b: &Vector2<f64>) -> Vector2<f64> {
    let det = a[(0, 0)] * a[(1, 1)] - a[(0, 1)] * a[(1, 0)];
    Vector2::new(
        (a[(1, 1)] * b[0] - a[(0, 1)] * b[1]) / det,
        (a[(0, 0)] * b[1] - a[(1, 0)] * b[0]) / det,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(plant: &mut Plant, seconds: f64, h: f64) {
        let n = (seconds / h).round() as usize;
        for _ in 0..n {
            plant.step(h).unwrap();
        }
    }

    #[test]
    fn energy_is_conserved_without_friction_damping_and_disturbances() {
        let mut p = PlantParams::conservative();
        p.deadzone.enabled = false;
        p.backlash.enabled = false;
        p.initial_state = [0.3, -0.5, 0.8, -1.2, 0.1, 0.2, 0.5, 0.7];
        let mut plant = Plant::new(p);
        let e0 = plant.energy();
        assert!(e0 > 0.05);
        let mut worst: f64 = 0.0;
        for _ in 0..10_000 {
            plant.step(0.001).unwrap();
            worst = worst.max((plant.energy() - e0).abs() / e0);
        }
        println!("relative energy drift over 10 s: {worst:e}");
        assert!(worst <= 1e-6, "relative energy drift {worst:e}");
        // The motion is not trivial: the state travelled.
        assert!((plant.state()[0] - 0.3).abs() > 0.01);
    }

    #[test]
    fn energy_is_not_conserved_with_the_wrong_motor_factor() {
        // Guards the derivation: dropping r from the motor kinetic energy breaks conservation,
        // so the test above measures something.
        let mut p = PlantParams::conservative();
        p.deadzone.enabled = false;
        p.backlash.enabled = false;
        p.initial_state = [0.3, -0.5, 0.8, -1.2, 0.1, 0.2, 0.5, 0.7];
        let mut plant = Plant::new(p.clone());
        let wrong = |pl: &Plant| {
            let r = p.k1[0] / p.k2[0];
            let x = pl.state();
            pl.energy() - 0.5 * (r - 1.0) * (p.j[0] * x[6] * x[6] + p.j[1] * x[7] * x[7])
        };
        let e0 = wrong(&plant);
        run(&mut plant, 2.0, 0.001);
        assert!((wrong(&plant) - e0).abs() / e0 > 1e-3);
    }

    #[test]
    fn constant_torque_gives_the_steady_rotation_friction_balances() {
        // u1 = 0.5: τ1 = 0.4 after the deadzone, T1 = 0.3 after the backlash. In steady rotation
        // all accelerations vanish: link 1: F1ω + K1(θ1 − θ5) = 0; motor 1:
        // −F2ω + K2(θ1 − θ5) + T = 0, so ω = T/(F2 + F1·K2/K1) and θ5 − θ1 = F1ω/K1.
        let mut p = PlantParams::paper();
        p.disturbance.enabled = false;
        p.payload.enabled = false;
        let mut plant = Plant::new(p.clone());
        plant.set_input([0.5, 0.0]);
        assert_eq!(plant.deadzone_output(), [0.4, 0.0]);
        assert!((plant.backlash_output()[0] - 0.3).abs() < 1e-15);
        run(&mut plant, 60.0, 0.001);
        let omega = 0.3 / (p.f2[0] + p.f1[0] * p.k2[0] / p.k1[0]);
        let x = plant.state();
        assert!((x[2] - omega).abs() < 1e-5, "θ̇1 {} vs {omega}", x[2]);
        assert!((x[6] - omega).abs() < 1e-5, "θ̇5 {} vs {omega}", x[6]);
        let deflection = x[4] - x[0];
        let expected = p.f1[0] * omega / p.k1[0];
        assert!(
            (deflection - expected).abs() < 1e-5,
            "{deflection} vs {expected}"
        );
        // Joint 2 carries no torque: it settles with link 2 straight out, θ2 = θ6 = 0.
        assert!(
            x[1].abs() < 1e-4 && x[3].abs() < 1e-4,
            "θ2 {} θ̇2 {}",
            x[1],
            x[3]
        );
    }

    #[test]
    fn inside_the_deadzone_nothing_moves() {
        let mut p = PlantParams::paper();
        p.disturbance.enabled = false;
        let mut plant = Plant::new(p);
        plant.set_input([0.09, -0.2]);
        run(&mut plant, 1.0, 0.001);
        assert_eq!(plant.state().norm(), 0.0);
        assert_eq!(plant.backlash_output(), [0.0, 0.0]);
    }

    #[test]
    fn payload_makes_the_links_heavier() {
        let mut p = PlantParams::paper();
        p.disturbance.enabled = false;
        p.deadzone.enabled = false;
        p.backlash.enabled = false;
        p.payload.first_on = 0.0;
        let mut heavy = Plant::new(p.clone());
        p.payload.enabled = false;
        let mut light = Plant::new(p);
        for plant in [&mut heavy, &mut light] {
            plant.set_input([1.0, 0.0]);
            run(plant, 1.0, 0.001);
        }
        assert_eq!(heavy.payload_scale(), 3.0);
        assert!(heavy.state()[0] < 0.7 * light.state()[0]);
    }

    #[test]
    fn noise_repeats_by_seed_and_changes_with_it() {
        let mut p = PlantParams::paper();
        p.noise.std = 0.01;
        let run_with = |seed: i64| {
            let mut q = p.clone();
            q.noise.seed = seed;
            let mut plant = Plant::new(q);
            run(&mut plant, 0.5, 0.001);
            *plant.state()
        };
        assert_eq!(run_with(3), run_with(3));
        assert_ne!(run_with(3), run_with(4));
    }

    #[test]
    fn noise_does_not_depend_on_the_communication_step() {
        let mut p = PlantParams::paper();
        p.noise.std = 0.01;
        p.deadzone.enabled = false;
        let mut a = Plant::new(p.clone());
        let mut b = Plant::new(p);
        a.set_input([0.3, -0.2]);
        b.set_input([0.3, -0.2]);
        run(&mut a, 0.5, 0.001);
        run(&mut b, 0.5, 0.005);
        let diff = (a.state() - b.state()).abs().max();
        assert!(diff < 1e-12, "{diff}");
    }

    #[test]
    fn rk4_converges_at_fourth_order() {
        let mut p = PlantParams::paper();
        p.disturbance.enabled = false;
        p.deadzone.enabled = false;
        p.backlash.enabled = false;
        p.payload.enabled = false;
        p.initial_state = [0.2, 0.4, 1.0, -1.0, 0.0, 0.0, 0.0, 0.0];
        let final_state = |h: f64| {
            let mut q = p.clone();
            q.max_substep = h;
            let mut plant = Plant::new(q);
            plant.set_input([0.7, -0.4]);
            run(&mut plant, 2.0, 0.02);
            *plant.state()
        };
        let reference = final_state(0.000_25);
        let e1 = (final_state(0.02) - reference).norm();
        let e2 = (final_state(0.01) - reference).norm();
        let order = math::log2(e1 / e2);
        println!("RK4 observed order {order:.3}");
        assert!(order > 3.7 && order < 4.5, "observed order {order}");
    }

    #[test]
    fn a_non_finite_step_keeps_the_state() {
        let mut p = PlantParams::paper();
        p.disturbance.enabled = false;
        let mut plant = Plant::new(p);
        plant.set_input([f64::MAX, 0.0]);
        let before = *plant.state();
        let failure = plant.step(0.001).unwrap_err();
        assert_eq!(*plant.state(), before);
        assert_eq!(plant.time(), 0.0);
        assert!(STATE_NAMES.contains(&failure.state_name()));
    }

    #[test]
    fn f2_matches_eq_1_at_a_hand_computed_point() {
        // θ2 = 0, θ̇ = 0, x4 = 0, x1 = [0.1, 0]: f2 = −M⁻¹ K1 x1 with M = [[0.261, 0.0566],
        // [0.0566, 0.0266]].
        let mut p = PlantParams::paper();
        p.initial_state = [0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        p.payload.enabled = false;
        let plant = Plant::new(p);
        let det = 0.261 * 0.0266 - 0.0566 * 0.0566;
        let f21 = -(0.0266 * 0.04) / det;
        let f22 = -(-0.0566 * 0.04) / det;
        let f = plant.f2();
        assert!(
            (f[0] - f21).abs() < 1e-12 && (f[1] - f22).abs() < 1e-12,
            "{f:?}"
        );
    }
}
