//! The reference trajectory of Section IV: a square wave of amplitude 10, zero mean and 20 s
//! period, passed through the filter 1/(s + p)³ with p = 2, so that θd swings between about
//! ±10/p³ = ±1.25 rad. The filter state gives θd and its first three derivatives, which the
//! backstepping design of eq. (8) needs. The same prefilter can shape an external command.

use flexible_joint_common::math;
use nalgebra::{Matrix3, Vector3};

flexible_joint_common::int_enum! {
    /// Where θd comes from.
    pub enum ReferenceSource {
        /// The square wave of Section IV through 1/(s + p)³.
        SquareWave = 0,
        /// The external command r (rad) through p³/(s + p)³ (unit DC gain).
        External = 1,
    }
}

flexible_joint_common::codec_struct! {
    /// The reference of Section IV: the square wave's amplitude and period, the prefilter's pole,
    /// or an external command through the same prefilter.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct ReferenceParams {
        pub source: ReferenceSource,
        /// Square-wave amplitude (Section IV: 10, giving θd = ±1.25 rad after the filter).
        pub amplitude: f64,
        /// Square-wave period (Section IV: 20 s).
        pub period: f64,
        /// p of the prefilter 1/(s + p)³ (Section IV: 2).
        pub pole: f64,
        /// The prefilter's input is clamped so that abs(θd) ≤ this (rad; 0 = no limit, the
        /// paper): the envelope the identifier's model was fitted in.
        pub limit: f64,
        /// The prefilter starts at rest at the first measurement, θd(0) = y(0) (the paper: at 0).
        pub init_from_y: bool,
    }
}

impl ReferenceParams {
    /// The prefilter's input at `t` seconds after the start: the square wave, or p³ times the
    /// external `command` (rad), clamped to ±p³·`limit` when there is a limit.
    pub fn prefilter_input(&self, t: f64, command: f64) -> f64 {
        let cube = self.pole.powi(3);
        let input = match self.source {
            ReferenceSource::SquareWave => SquareWave {
                amplitude: self.amplitude,
                period: self.period,
            }
            .value(t),
            ReferenceSource::External => cube * command,
        };
        if self.limit > 0.0 {
            input.clamp(-cube * self.limit, cube * self.limit)
        } else {
            input
        }
    }

    /// The first time after `t` (seconds after the start) at which the prefilter's input changes
    /// by itself: the square wave's next edge (an external command changes only where the master
    /// sets it).
    pub fn next_change(&self, t: f64) -> Option<f64> {
        match self.source {
            ReferenceSource::SquareWave => Some(
                SquareWave {
                    amplitude: self.amplitude,
                    period: self.period,
                }
                .next_edge(t),
            ),
            ReferenceSource::External => None,
        }
    }

    /// Whether the reference asks for more than `limit` (the square wave's level, or the
    /// present `command`).
    pub fn passes_limit(&self, command: &[f64; 2]) -> bool {
        self.limit > 0.0
            && match self.source {
                ReferenceSource::SquareWave => {
                    self.amplitude.abs() > self.limit * self.pole.powi(3)
                }
                ReferenceSource::External => command.iter().any(|r| r.abs() > self.limit),
            }
    }
}

/// The square wave r(t): +amplitude on the first half of each period, −amplitude on the second.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SquareWave {
    pub amplitude: f64,
    pub period: f64,
}

impl SquareWave {
    /// r(t) for t ≥ 0, with edges at multiples of half a period (a time computed in floating
    /// point within 1e-9 s below an edge counts as the edge).
    pub fn value(&self, t: f64) -> f64 {
        let half = 0.5 * self.period;
        let k = ((t + 1e-9) / half).floor();
        if (k as i64).rem_euclid(2) == 0 {
            self.amplitude
        } else {
            -self.amplitude
        }
    }

    /// The first edge after `t` (beyond the 1e-9 s of [`SquareWave::value`]).
    pub fn next_edge(&self, t: f64) -> f64 {
        let half = 0.5 * self.period;
        (((t + 1e-9) / half).floor() + 1.0) * half
    }
}

flexible_joint_common::codec_struct! {
    /// The third-order prefilter 1/(s + p)³ (DC gain 1/p³) in companion form, z = [y, ẏ, ÿ],
    /// y⃛ = r − p³y − 3p²ẏ − 3pÿ, driven by a piecewise-constant input and discretized exactly: over
    /// a step h with input r held, z(t + h) = z_r + e^{Ah}(z(t) − z_r), z_r = [r/p³, 0, 0]. A has the triple eigenvalue −p, so
    /// e^{At} = e^{−pt}(I + Nt + N²t²/2) with the nilpotent N = A + pI.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Prefilter {
        pole: f64,
        state: Vector3<f64>,
        /// The input held over the present step (for the third derivative).
        input: f64,
    }
}

/// The last transition e^{Ah} of a prefilter, for the pole and the interval it was computed
/// for: a master's steps repeat, and the matrix with them (a pure function of the two: the
/// same bits whether taken from here or computed anew).
#[derive(Debug, Clone, Copy)]
pub struct TransitionCache {
    pole: f64,
    h: f64,
    transition: Matrix3<f64>,
}

impl Default for TransitionCache {
    fn default() -> Self {
        TransitionCache {
            pole: f64::NAN,
            h: f64::NAN,
            transition: Matrix3::zeros(),
        }
    }
}

impl TransitionCache {
    /// e^{Ah} of `filter` (computed when its pole or h differs from the last).
    pub fn transition(&mut self, filter: &Prefilter, h: f64) -> &Matrix3<f64> {
        if filter.pole.to_bits() != self.pole.to_bits() || h.to_bits() != self.h.to_bits() {
            self.transition = filter.transition(h);
            self.pole = filter.pole;
            self.h = h;
        }
        &self.transition
    }
}

impl Prefilter {
    pub fn new(pole: f64) -> Self {
        Prefilter {
            pole,
            state: Vector3::zeros(),
            input: 0.0,
        }
    }

    fn system_matrix(&self) -> Matrix3<f64> {
        let p = self.pole;
        Matrix3::new(
            0.0,
            1.0,
            0.0,
            0.0,
            0.0,
            1.0,
            -p * p * p,
            -3.0 * p * p,
            -3.0 * p,
        )
    }

    /// e^{Ah}, exactly.
    pub fn transition(&self, h: f64) -> Matrix3<f64> {
        let n = self.system_matrix() + Matrix3::identity() * self.pole;
        (Matrix3::identity() + n * h + n * n * (0.5 * h * h)) * math::exp(-self.pole * h)
    }

    /// θd, the filter's output.
    pub fn output(&self) -> f64 {
        self.state[0]
    }

    /// Puts the filter at rest at θd = y.
    pub fn reset_to(&mut self, y: f64) {
        self.reset_to_moving(y, 0.0);
    }

    /// Puts the filter at θd = y, θ̇d = v, θ̈d = 0 (a bumpless restart from a moving arm).
    pub fn reset_to_moving(&mut self, y: f64, v: f64) {
        self.state = Vector3::new(y, v, 0.0);
        self.input = y * self.pole.powi(3);
    }

    /// Sets the input held from now on.
    pub fn set_input(&mut self, r: f64) {
        self.input = r;
    }

    /// Advances by `h` with the present input held.
    pub fn advance(&mut self, h: f64) {
        self.advance_by(&self.transition(h));
    }

    /// [`Prefilter::advance`] with its transition e^{Ah} given (of this filter's pole).
    pub fn advance_by(&mut self, transition: &Matrix3<f64>) {
        let target = Vector3::new(self.input / self.pole.powi(3), 0.0, 0.0);
        self.state = target + transition * (self.state - target);
    }

    /// y⁽⁴⁾ with the present input held: the derivative of y⃛ = r − p³y − 3p²ẏ − 3pÿ.
    pub fn snap(&self) -> f64 {
        let p = self.pole;
        let [_, dy, ddy, dddy] = self.derivatives();
        -p * p * p * dy - 3.0 * p * p * ddy - 3.0 * p * dddy
    }

    /// [y, ẏ, ÿ, y⃛]: the output and its first three derivatives with the present input.
    pub fn derivatives(&self) -> [f64; 4] {
        let p = self.pole;
        let [y, dy, ddy] = [self.state[0], self.state[1], self.state[2]];
        let dddy = self.input - p * p * p * y - 3.0 * p * p * dy - 3.0 * p * ddy;
        [y, dy, ddy, dddy]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed form of the step response of 1/(s + p)³ to a step of height a at t = 0 and
    /// its derivatives: y = (a/p³)[1 − e^{−pt}(1 + pt + (pt)²/2)], ẏ = a t²e^{−pt}/2,
    /// ÿ = a e^{−pt}(t − pt²/2), y⃛ = a e^{−pt}(1 − 2pt + p²t²/2).
    fn closed_form(a: f64, p: f64, t: f64) -> [f64; 4] {
        let e = math::exp(-p * t);
        [
            a / p.powi(3) * (1.0 - e * (1.0 + p * t + 0.5 * p * p * t * t)),
            a * t * t * e / 2.0,
            a * e * (t - 0.5 * p * t * t),
            a * e * (1.0 - 2.0 * p * t + 0.5 * p * p * t * t),
        ]
    }

    #[test]
    fn step_response_matches_the_closed_form_with_its_derivatives() {
        let mut f = Prefilter::new(2.0);
        f.set_input(10.0);
        for k in 0..=5000 {
            let t = k as f64 * 0.001;
            let exact = closed_form(10.0, 2.0, t);
            let got = f.derivatives();
            for i in 0..4 {
                assert!(
                    (got[i] - exact[i]).abs() < 1e-11,
                    "t = {t}, derivative {i}: {} vs {}",
                    got[i],
                    exact[i]
                );
            }
            f.advance(0.001);
        }
    }

    #[test]
    fn exact_discretization_does_not_depend_on_the_step() {
        let mut a = Prefilter::new(2.0);
        let mut b = Prefilter::new(2.0);
        a.set_input(-3.0);
        b.set_input(-3.0);
        for _ in 0..1000 {
            a.advance(0.001);
        }
        b.advance(1.0);
        for i in 0..4 {
            assert!((a.derivatives()[i] - b.derivatives()[i]).abs() < 1e-12);
        }
    }

    #[test]
    fn square_wave_of_section_iv_and_its_filtered_amplitude() {
        let w = SquareWave {
            amplitude: 10.0,
            period: 20.0,
        };
        assert_eq!(w.value(0.0), 10.0);
        assert_eq!(w.value(9.999), 10.0);
        assert_eq!(w.value(10.0), -10.0);
        assert_eq!(w.value(10.0 - 1e-12), -10.0);
        assert_eq!(w.value(19.999), -10.0);
        assert_eq!(w.value(20.0), 10.0);
        // Through 1/(s+2)³ (DC gain 1/8) it settles at ±1.25 rad before each edge.
        let mut f = Prefilter::new(2.0);
        for k in 0..10_000 {
            f.set_input(w.value(k as f64 * 0.001));
            f.advance(0.001);
        }
        assert!((f.derivatives()[0] - 1.25).abs() < 1e-3);
        for k in 10_000..20_000 {
            f.set_input(w.value(k as f64 * 0.001));
            f.advance(0.001);
        }
        assert!((f.derivatives()[0] + 1.25).abs() < 2e-3);
    }
}
