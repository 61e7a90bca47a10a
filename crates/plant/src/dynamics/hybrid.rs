//! The plant as a hybrid system whose continuous part a solver of the importer's integrates (the
//! form FMI Model Exchange asks for): the right-hand side of eq. (1) with its discrete inputs
//! frozen between events, the event indicators of every switch of the right-hand side, the
//! discrete update at an event and the time of the next time event.
//!
//! What is continuous: the eight states of eq. (1). What is discrete, [`Discrete`], and changes
//! only at events (or, for the backlash memory, at an accepted integrator step):
//! - the payload factor and the white-noise sample (d_a2, d_a3), piecewise constant in time:
//!   they change at time events, the window edges of the payload and the noise sample instants
//!   t0 + k·`noise.sample_period` ([`Plant::next_time_event`]); between two events the solver
//!   integrates with the values taken at the last one, as the RK4 substeps of
//!   [`Plant::step`] hold them;
//! - the memory of the backlash (3): T = clamp(T_m, m(τ − d⁺), m(τ − d⁻)) with the memory T_m
//!   (the play operator of docs/paper-notes.md, P7 and P10). T_m is taken anew at every event and
//!   at every accepted integrator step (a buffer in the sense of FMI 3.0, 3.2: "update previous
//!   values of buffers"); the value before the last accepted step is kept for times an importer
//!   goes back to inside that step;
//! - the relations: on which edge of the gap T rests (`edge`) and on which side of each corner
//!   of the deadzone (2) u is (`above_plus`, `above_minus`), taken at events.
//!
//! The event indicators, two per joint for the backlash and two for the deadzone, change sign
//! where τ meets an edge of the gap (T starts to follow τ), where τ falls back into the gap
//! after resting on an edge (T stops following it), and where u crosses a corner of the
//! deadzone: the points where the right-hand side has a kink. Each is scaled by the width of its
//! gap or zone and shifted by [`OFFSET`] into the side its relation says, so that no indicator
//! is zero when the solver restarts after an event (FMI 2.0, 3.2.2: "The FMU must guarantee that
//! at an event restart z_j ≠ 0").

use super::{Held, Plant};
use crate::State;
use flexible_joint_common::codec_struct;
use flexible_joint_common::math;
use nalgebra::{Matrix2, SMatrix, Vector2};

/// The shift of an event indicator into the side its relation was taken on, relative to the
/// indicator's scale: the switch is located this far past its point (1e-9 of the gap width,
/// 2e-10 N·m for the Section IV numbers), which no solver's tolerance resolves.
pub const OFFSET: f64 = 1e-9;

/// The number of event indicators: per joint, backlash (τ meets the edge it pushes, τ meets the
/// edge it pulls) and deadzone (u crosses d⁺, u crosses d⁻).
pub const EVENT_INDICATORS: usize = 8;

codec_struct! {
    /// The discrete states of the hybrid plant, constant between events (see the module's text).
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Discrete {
        /// The payload factor on M and V.
        pub scale: f64,
        /// d_a2 and d_a3 of the present noise sample.
        pub d2: [f64; 2],
        pub d3: [f64; 2],
        /// The backlash memory T_m, valid from `accepted` on.
        pub memory: [f64; 2],
        /// The memory before the step that ended at `accepted` (for times inside that step).
        pub memory_before: [f64; 2],
        /// The time of the last event or accepted integrator step.
        pub accepted: f64,
        /// Where T rests: +1 on the edge m(τ − d⁺) (τ pushes it up), −1 on m(τ − d⁻), 0 in the gap.
        pub edge: [i32; 2],
        /// Whether u is at or above d⁺, and at or above d⁻, of the deadzone.
        pub above_plus: [bool; 2],
        pub above_minus: [bool; 2],
    }
}

/// The partial derivatives of the hybrid plant at one point, the discrete states held: of ẋ
/// with respect to x and u, of f2 with respect to x, and of τ and T with respect to u (each
/// joint's depends on its own u only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jacobian {
    pub dx_dx: SMatrix<f64, 8, 8>,
    pub dx_du: SMatrix<f64, 8, 2>,
    pub df2_dx: SMatrix<f64, 2, 8>,
    pub dtau_du: [f64; 2],
    pub dtorque_du: [f64; 2],
}

impl Plant {
    /// Sets the state vector x̄4 (a solver's trial point).
    pub fn set_state(&mut self, x: State) {
        self.state = x;
    }

    /// The state vector x̄4, to set entries of.
    pub fn state_mut(&mut self) -> &mut State {
        &mut self.state
    }

    /// The discrete states an event at the present time leaves: the payload factor and the
    /// noise sample of the present time, the backlash memory of the last step (or T(0)) taken
    /// through the present input, and the relations.
    pub fn discrete_now(&self) -> Discrete {
        let mut d = Discrete {
            scale: 1.0,
            d2: [0.0; 2],
            d3: [0.0; 2],
            memory: self.backlash_memory,
            memory_before: self.backlash_memory,
            accepted: self.time,
            edge: [0; 2],
            above_plus: [false; 2],
            above_minus: [false; 2],
        };
        self.take_time_events(&mut d);
        self.take_relations(&mut d);
        d
    }

    /// An event at the present time: the payload factor and the noise sample taken, the backlash
    /// memory and the relations taken anew. Returns the time of the next time event.
    pub fn event_update(&mut self, d: &mut Discrete) -> Option<f64> {
        self.take_time_events(d);
        self.take_relations(d);
        self.backlash_memory = d.memory;
        self.next_time_event()
    }

    /// The relations taken anew at the present time and input (entering continuous time: the
    /// importer may have set the input after the event's update).
    pub fn update_relations(&mut self, d: &mut Discrete) {
        self.take_relations(d);
        self.backlash_memory = d.memory;
    }

    /// An integrator step accepted at the present time: the backlash memory taken through the
    /// input there (the play operator's buffer), the one before it kept for times inside the step.
    pub fn accept_step(&mut self, d: &mut Discrete) {
        if self.time < d.accepted {
            return;
        }
        d.memory_before = d.memory;
        d.memory = self.backlash_through(d.memory);
        d.accepted = self.time;
        self.backlash_memory = d.memory;
    }

    fn take_time_events(&self, d: &mut Discrete) {
        d.scale = self.params.payload.scale(self.time);
        let (d2, d3) = self.noise_at(self.time);
        d.d2 = [d2[0], d2[1]];
        d.d3 = [d3[0], d3[1]];
    }

    /// The memory taken through the present τ, both memories set to it, and the relations.
    fn take_relations(&self, d: &mut Discrete) {
        let memory = self.backlash_through(self.memory_at(d));
        d.memory = memory;
        d.memory_before = memory;
        d.accepted = self.time;
        let tau = self.deadzone_output();
        let z = &self.params.deadzone;
        for i in 0..2 {
            d.edge[i] = match self.gap(tau[i]) {
                Some((lower, _, width)) if memory[i] - lower < OFFSET * width => 1,
                Some((_, upper, width)) if upper - memory[i] < OFFSET * width => -1,
                _ => 0,
            };
            d.above_plus[i] = self.input[i] >= z.d_plus;
            d.above_minus[i] = self.input[i] >= z.d_minus;
        }
    }

    /// The edges m(τ − d⁺), m(τ − d⁻) of the backlash gap and its width m(d⁺ − d⁻), if the
    /// backlash acts and has a gap.
    fn gap(&self, tau: f64) -> Option<(f64, f64, f64)> {
        let b = &self.params.backlash;
        let width = b.m * (b.d_plus - b.d_minus);
        (b.enabled && width > 0.0).then_some((
            b.m * (tau - b.d_plus),
            b.m * (tau - b.d_minus),
            width,
        ))
    }

    /// The memory that holds at the present time: the one before the last accepted step for a
    /// time inside that step.
    fn memory_at(&self, d: &Discrete) -> [f64; 2] {
        if self.time < d.accepted {
            d.memory_before
        } else {
            d.memory
        }
    }

    /// The play operator of eq. (3) applied to `memory` with the present τ: T.
    fn backlash_through(&self, memory: [f64; 2]) -> [f64; 2] {
        let tau = self.deadzone_output();
        [0, 1].map(|i| self.params.backlash.output(memory[i], tau[i]))
    }

    /// T of eq. (3) at the present time and input, the discrete states `d` held.
    pub fn hybrid_torque(&self, d: &Discrete) -> [f64; 2] {
        self.backlash_through(self.memory_at(d))
    }

    fn held(&self, d: &Discrete) -> Held {
        Held {
            scale: d.scale,
            d2: Vector2::from(d.d2),
            d3: Vector2::from(d.d3),
            torque: Vector2::from(self.hybrid_torque(d)),
        }
    }

    /// ẋ of eq. (1) at the present state and input, the discrete states `d` held: the
    /// right-hand side the RK4 substeps of [`Plant::step`] integrate.
    pub fn hybrid_derivative(&self, d: &Discrete) -> State {
        self.derivative(&self.state, &self.held(d))
    }

    /// f2 of eq. (1) at the present state with the payload factor of `d`.
    pub fn hybrid_f2(&self, d: &Discrete) -> [f64; 2] {
        let f = self.f2_at(&self.state, d.scale);
        [f[0], f[1]]
    }

    /// The event indicators at the present state and input: [push₁, push₂, pull₁, pull₂, plus₁,
    /// plus₂, minus₁, minus₂] with push = (T_m − m(τ − d⁺))/w and pull = (m(τ − d⁻) − T_m)/w
    /// (w = m(d⁺ − d⁻), the gap's width), plus = (u − d⁺)/(d⁺ − d⁻) and minus = (u − d⁻)/(d⁺ −
    /// d⁻) of the deadzone, each shifted by [`OFFSET`] into the side of its relation; 1 for a
    /// switch that is off.
    pub fn event_indicators(&self, d: &Discrete) -> [f64; EVENT_INDICATORS] {
        let mut z = [1.0; EVENT_INDICATORS];
        let memory = self.memory_at(d);
        let tau = self.deadzone_output();
        let shift = |on: bool| if on { 2.0 * OFFSET } else { 0.0 };
        for i in 0..2 {
            if let Some((lower, upper, width)) = self.gap(tau[i]) {
                z[i] = (memory[i] - lower) / width - shift(d.edge[i] == 1);
                z[2 + i] = (upper - memory[i]) / width - shift(d.edge[i] == -1);
            }
            let dz = &self.params.deadzone;
            if dz.enabled {
                let width = if dz.d_plus > dz.d_minus {
                    dz.d_plus - dz.d_minus
                } else {
                    1.0
                };
                let side = |above: bool| if above { OFFSET } else { -OFFSET };
                z[4 + i] = (self.input[i] - dz.d_plus) / width + side(d.above_plus[i]);
                z[6 + i] = (self.input[i] - dz.d_minus) / width + side(d.above_minus[i]);
            }
        }
        z
    }

    /// The time of the next time event after the present time: the next noise sample instant
    /// (when the noise is on) or the next edge of a payload window, whichever comes first.
    pub fn next_time_event(&self) -> Option<f64> {
        let p = &self.params;
        let noise = (p.disturbance.enabled && p.noise.std != 0.0).then(|| {
            let k = ((self.time - self.start_time) / p.noise.sample_period + 1e-6).floor();
            self.start_time + (k.max(0.0) + 1.0) * p.noise.sample_period
        });
        let payload = p.payload.next_edge(self.time);
        match (noise, payload) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// The partial derivatives at the present point with the discrete states `d` held (the
    /// derivatives of eq. (1) written out; a test checks them against finite differences). At
    /// a kink the side of the relations in `d` is taken: T follows τ (∂T/∂τ = m) where it rests
    /// on an edge, τ follows u with the slope of the side u is on.
    pub fn hybrid_jacobian(&self, d: &Discrete) -> Jacobian {
        let p = &self.params;
        let x = &self.state;
        let held = self.held(d);
        let scale = held.scale;
        let (theta1, theta2) = (x[0], x[1]);
        let (w1, w2) = (x[2], x[3]);
        let mut a = SMatrix::<f64, 8, 8>::zeros();
        // d_a1 = d_a4 = [sin_gain·sin(θ1θ̇1), atan_gain·arctan(θ1θ̇2)] and its partials.
        let mut dd = [[0.0; 8]; 2];
        if p.disturbance.enabled {
            let c = p.disturbance.sin_gain * math::cos(theta1 * w1);
            dd[0][0] = c * w1;
            dd[0][2] = c * theta1;
            let q = p.disturbance.atan_gain / (1.0 + (theta1 * w2) * (theta1 * w2));
            dd[1][0] = q * w2;
            dd[1][3] = q * theta1;
        }
        // ẋ1 = x2 + d_a1.
        for k in 0..8 {
            a[(0, k)] = dd[0][k];
            a[(1, k)] = dd[1][k];
        }
        a[(0, 2)] += 1.0;
        a[(1, 3)] += 1.0;
        // ẋ2 = z with M z = force: ∂z/∂x_k = M⁻¹(∂force/∂x_k − ∂M/∂x_k z).
        let m = self.inertia(theta2, scale);
        let z = self.derivative(x, &held);
        let z = Vector2::new(z[2], z[3]);
        let mut dforce = SMatrix::<f64, 2, 8>::zeros();
        let v = p.v_coeff * scale;
        let (s2, c2) = (math::sin(theta2), math::cos(theta2));
        // −V(x1, x2)x2 = −v sin θ2 [−(2θ̇1 + θ̇2)θ̇2, θ̇1²].
        dforce[(0, 1)] = v * c2 * (2.0 * w1 + w2) * w2;
        dforce[(1, 1)] = -v * c2 * w1 * w1;
        dforce[(0, 2)] = v * s2 * 2.0 * w2;
        dforce[(1, 2)] = -v * s2 * 2.0 * w1;
        dforce[(0, 3)] = v * s2 * (2.0 * w1 + 2.0 * w2);
        for i in 0..2 {
            dforce[(i, i)] -= p.k1[i];
            dforce[(i, 2 + i)] -= p.f1[i] + p.b1[i];
            dforce[(i, 4 + i)] += p.k1[i];
            dforce[(i, 6 + i)] += p.b1[i];
        }
        let dm = Matrix2::new(-p.m11_cos * s2, -p.m12_cos * s2, -p.m12_cos * s2, 0.0) * scale;
        let m_inv = m.try_inverse().unwrap_or_else(Matrix2::zeros);
        for k in 0..8 {
            let mut column = Vector2::new(dforce[(0, k)], dforce[(1, k)]);
            if k == 1 {
                column -= dm * z;
            }
            let dz = m_inv * column;
            a[(2, k)] = dz[0];
            a[(3, k)] = dz[1];
        }
        // ẋ3 = x4 + d_a3.
        a[(4, 6)] = 1.0;
        a[(5, 7)] = 1.0;
        // ẋ4 = J⁻¹[−F2 x4 + B2(x2 − x4) + K2(x1 − x3) + T + d_a4].
        for i in 0..2 {
            let j = p.j[i];
            for k in 0..8 {
                a[(6 + i, k)] = dd[i][k] / j;
            }
            a[(6 + i, i)] += p.k2[i] / j;
            a[(6 + i, 2 + i)] += p.b2[i] / j;
            a[(6 + i, 4 + i)] -= p.k2[i] / j;
            a[(6 + i, 6 + i)] -= (p.f2[i] + p.b2[i]) / j;
        }
        // τ and T with respect to u, on the side of the relations.
        let tau = self.deadzone_output();
        let memory = self.memory_at(d);
        let mut dtau_du = [1.0; 2];
        let mut dtorque_du = [0.0; 2];
        let mut b = SMatrix::<f64, 8, 2>::zeros();
        for i in 0..2 {
            let dz = &p.deadzone;
            if dz.enabled {
                let u = self.input[i];
                let above_plus = u > dz.d_plus || (u == dz.d_plus && d.above_plus[i]);
                let below_minus = u < dz.d_minus || (u == dz.d_minus && !d.above_minus[i]);
                dtau_du[i] = if above_plus {
                    dz.m_plus
                } else if below_minus {
                    dz.m_minus
                } else {
                    0.0
                };
            }
            let dt_dtau = match self.gap(tau[i]) {
                None if p.backlash.enabled => p.backlash.m,
                None => 1.0,
                Some((lower, upper, _)) => {
                    let on_edge = lower > memory[i]
                        || upper < memory[i]
                        || (d.edge[i] == 1 && lower >= memory[i])
                        || (d.edge[i] == -1 && upper <= memory[i]);
                    if on_edge {
                        p.backlash.m
                    } else {
                        0.0
                    }
                }
            };
            dtorque_du[i] = dt_dtau * dtau_du[i];
            b[(6 + i, i)] = dtorque_du[i] / p.j[i];
        }
        // f2 = M⁻¹(−r), r = V x2 + F1 x2 + B1(x2 − x4) + K1 x1: the part of ∂ẋ2/∂x without
        // g2(x3 + d_a2), with ∂M/∂θ2 acting on f2.
        let f2 = self.f2_at(x, scale);
        let mut df2 = SMatrix::<f64, 2, 8>::zeros();
        for k in 0..8 {
            let mut column = Vector2::new(dforce[(0, k)], dforce[(1, k)]);
            if k == 4 || k == 5 {
                column = Vector2::zeros();
            }
            if k == 1 {
                column -= dm * f2;
            }
            let df = m_inv * column;
            df2[(0, k)] = df[0];
            df2[(1, k)] = df[1];
        }
        Jacobian {
            dx_dx: a,
            dx_du: b,
            df2_dx: df2,
            dtau_du,
            dtorque_du,
        }
    }
}

#[cfg(test)]
mod tests;
