//! The reference the user asked for, computed on the master's side.
//!
//! Section IV: a square wave of amplitude A (10) and period P (20 s) through 1/(s + p)³ (p = 2),
//! so that θd settles at ±A/p³; or an external command r through p³/(s + p)³ (unit DC gain),
//! the command held over each communication step as a master holds it. Either starts at rest at
//! y(0) when the controller's `reference.init_from_y` is set, else at 0.
//!
//! Both are sums of steps through the triple pole: a step of height Δ at t_k adds
//! Δ·(1 − e^(−x)(1 + x + x²/2)), x = p·(t − t_k). The filter is kept in that form, level
//! minus the three decaying modes w_m = Σ Δ_k e^(−x_k) x_k^m / m!, which advance over a time dt
//! exactly (x_k grows by p·dt: a binomial shift, then e^(−p·dt)). This is a different
//! computation from the controller's companion form, and it is exact for any step sequence and
//! for square-wave edges that fall inside a communication step.

/// Where the reference comes from (the controller's `reference.source`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Source {
    /// The square wave ±amplitude of the given period, through 1/(s + p)³.
    SquareWave { amplitude: f64, period: f64 },
    /// The external command r1, r2 (rad) through p³/(s + p)³.
    External,
}

/// What the controller was given about its reference: its parameters `reference.source`,
/// `reference.amplitude`, `reference.period`, `reference.pole`, `reference.init_from_y`.
/// (`reference.limit` is not part of what the user asked for: a clamp moves the reference.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceSpec {
    pub source: Source,
    /// p of the prefilter (1/s).
    pub pole: f64,
    /// The prefilter starts at rest at y(0) (else at 0).
    pub init_from_y: bool,
}

impl ReferenceSpec {
    /// The spec from the controller's parameter values by name (its start values with what the
    /// master set on top), as text: `"1"`, `"0.5"`, `"true"`.
    pub fn from_parameters<'a>(value: impl Fn(&str) -> Option<&'a str>) -> Result<Self, String> {
        let text = |name: &str| value(name).ok_or(format!("the controller has no {name}"));
        let number = |name: &str| -> Result<f64, String> {
            let t = text(name)?;
            t.trim()
                .parse::<f64>()
                .map_err(|e| format!("{name} = {t}: {e}"))
        };
        let flag = |name: &str| -> Result<bool, String> {
            match text(name)?.trim() {
                "true" | "1" => Ok(true),
                "false" | "0" => Ok(false),
                other => Err(format!("{name} = {other}: not a Boolean")),
            }
        };
        let source = match text("reference.source")?.trim() {
            "0" => Source::SquareWave {
                amplitude: number("reference.amplitude")?,
                period: number("reference.period")?,
            },
            "1" => Source::External,
            s => return Err(format!("reference.source = {s}: 0 or 1")),
        };
        let spec = ReferenceSpec {
            source,
            pole: number("reference.pole")?,
            init_from_y: flag("reference.init_from_y")?,
        };
        if !(spec.pole > 0.0 && spec.pole.is_finite()) {
            return Err(format!("reference.pole = {}: not positive", spec.pole));
        }
        if let Source::SquareWave { period, .. } = spec.source {
            if !(period > 0.0 && period.is_finite()) {
                return Err(format!("reference.period = {period}: not positive"));
            }
        }
        Ok(spec)
    }
}

/// One joint's filter: the level it goes to and the three modes that decay toward it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Steps {
    level: f64,
    w: [f64; 3],
}

impl Steps {
    fn output(&self) -> f64 {
        self.level - (self.w[0] + self.w[1] + self.w[2])
    }

    /// The modes `dt` later (x = p·dt): w_m ← e^(−x) Σ_(j ≤ m) w_j x^(m−j)/(m−j)!.
    fn advance(&mut self, x: f64) {
        let e = libm::exp(-x);
        let [w0, w1, w2] = self.w;
        self.w = [
            e * w0,
            e * (w1 + x * w0),
            e * (w2 + x * w1 + 0.5 * x * x * w0),
        ];
    }

    /// A step of the input to `level` at the present time.
    fn jump_to(&mut self, level: f64) {
        self.w[0] += level - self.level;
        self.level = level;
    }
}

/// The user's reference of both joints, advanced by the master from point to point.
#[derive(Debug, Clone, PartialEq)]
pub struct UserReference {
    spec: ReferenceSpec,
    joints: [Steps; 2],
    start: f64,
    t: f64,
    /// The index of the next square-wave edge (edge k at start + k·period/2).
    next_edge: u64,
}

impl UserReference {
    /// The reference at the start time `t0` with the first measurement `y0`.
    pub fn new(spec: ReferenceSpec, t0: f64, y0: [f64; 2]) -> Self {
        let rest = if spec.init_from_y { y0 } else { [0.0; 2] };
        let mut r = UserReference {
            spec,
            joints: rest.map(|y| Steps {
                level: y,
                w: [0.0; 3],
            }),
            start: t0,
            t: t0,
            next_edge: 0,
        };
        r.take_edges(t0);
        r
    }

    /// The square wave's level after edge k: +A/p³ after the even edges, −A/p³ after the odd.
    fn square_level(&self, k: u64) -> f64 {
        match self.spec.source {
            Source::SquareWave { amplitude, .. } => {
                let level = amplitude / self.spec.pole.powi(3);
                if k.is_multiple_of(2) {
                    level
                } else {
                    -level
                }
            }
            Source::External => 0.0,
        }
    }

    /// Advances to `t`, taking every square-wave edge at or before it on the way.
    fn take_edges(&mut self, t: f64) {
        let Source::SquareWave { period, .. } = self.spec.source else {
            self.advance_modes(t);
            return;
        };
        loop {
            let edge = self.start + self.next_edge as f64 * 0.5 * period;
            if edge > t {
                break;
            }
            self.advance_modes(edge);
            let level = self.square_level(self.next_edge);
            for j in &mut self.joints {
                j.jump_to(level);
            }
            self.next_edge += 1;
        }
        self.advance_modes(t);
    }

    fn advance_modes(&mut self, t: f64) {
        if t > self.t {
            let x = self.spec.pole * (t - self.t);
            for j in &mut self.joints {
                j.advance(x);
            }
            self.t = t;
        }
    }

    /// The reference at the communication point `t` (not before the last one).
    pub fn at(&mut self, t: f64) -> [f64; 2] {
        self.take_edges(t);
        [self.joints[0].output(), self.joints[1].output()]
    }

    /// The external command the master set at the present point, held until the next one
    /// (nothing for the square wave).
    pub fn hold(&mut self, command: [f64; 2]) {
        if self.spec.source == Source::External {
            for (j, r) in self.joints.iter_mut().zip(command) {
                j.jump_to(r);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SECTION_IV: ReferenceSpec = ReferenceSpec {
        source: Source::SquareWave {
            amplitude: 10.0,
            period: 20.0,
        },
        pole: 2.0,
        init_from_y: true,
    };

    fn step_response(x: f64) -> f64 {
        1.0 - libm::exp(-x) * (1.0 + x + 0.5 * x * x)
    }

    #[test]
    fn the_square_wave_is_the_sum_of_its_steps_through_the_triple_pole() {
        let mut r = UserReference::new(SECTION_IV, 0.0, [0.0; 2]);
        for k in 0..=40_000 {
            let t = k as f64 * 1e-3;
            let got = r.at(t)[0];
            // The closed form, edge by edge: +1.25 at 0, −2.5 at 10, +2.5 at 20, ...
            let mut want = 1.25 * step_response(2.0 * t);
            for (i, edge) in [10.0, 20.0, 30.0, 40.0].iter().enumerate() {
                if t >= *edge {
                    let sign = if i % 2 == 0 { -1.0 } else { 1.0 };
                    want += sign * 2.5 * step_response(2.0 * (t - edge));
                }
            }
            assert!((got - want).abs() < 1e-12, "t = {t}: {got} vs {want}");
        }
    }

    #[test]
    fn an_edge_inside_a_step_is_taken_at_its_time() {
        // Points at 9.9993 and 10.0007 s: the edge at 10 s lies between them.
        let mut r = UserReference::new(SECTION_IV, 0.0, [0.0; 2]);
        r.at(9.9993);
        let got = r.at(10.0007)[0];
        let want = 1.25 * step_response(20.0014) - 2.5 * step_response(0.0014);
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    }

    #[test]
    fn it_starts_at_rest_at_the_first_measurement() {
        let mut r = UserReference::new(SECTION_IV, 0.0, [0.3, -0.2]);
        let at0 = r.at(0.0);
        assert!((at0[0] - 0.3).abs() < 1e-15 && (at0[1] + 0.2).abs() < 1e-15);
        let t = 3.0;
        let got = r.at(t);
        let free = libm::exp(-2.0 * t) * (1.0 + 2.0 * t + 2.0 * t * t);
        let want = 0.3 * free + 1.25 * step_response(2.0 * t);
        assert!((got[0] - want).abs() < 1e-12);
        let mut from_zero = UserReference::new(
            ReferenceSpec {
                init_from_y: false,
                ..SECTION_IV
            },
            0.0,
            [0.3, -0.2],
        );
        assert_eq!(from_zero.at(0.0), [0.0, 0.0]);
    }

    #[test]
    fn an_external_command_held_over_uneven_steps_is_followed_exactly() {
        let spec = ReferenceSpec {
            source: Source::External,
            pole: 2.0,
            init_from_y: false,
        };
        let mut r = UserReference::new(spec, 0.0, [0.0; 2]);
        // 3 rad from 0 on, then −1 rad from the first point at or after 1.7 s, in steps of
        // 0.7 ms and 1.3 ms.
        let (mut t, mut k, mut switch) = (0.0, 0, None);
        while t < 5.0 {
            let got = r.at(t)[0];
            let mut want = 3.0 * step_response(2.0 * t);
            if let Some(ts) = switch {
                want -= 4.0 * step_response(2.0 * (t - ts));
            }
            assert!((got - want).abs() < 1e-12, "t = {t}: {got} vs {want}");
            if t >= 1.7 && switch.is_none() {
                switch = Some(t);
            }
            r.hold([if switch.is_some() { -1.0 } else { 3.0 }, 0.0]);
            t += if k % 2 == 0 { 0.0007 } else { 0.0013 };
            k += 1;
        }
        // The DC gain is one.
        assert!((r.at(40.0)[0] + 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_spec_is_read_from_the_controllers_parameters() {
        let values = [
            ("reference.source", "0"),
            ("reference.amplitude", "10"),
            ("reference.period", "20"),
            ("reference.pole", "2"),
            ("reference.init_from_y", "true"),
        ];
        let find = |name: &str| values.iter().find(|(n, _)| *n == name).map(|(_, v)| *v);
        assert_eq!(ReferenceSpec::from_parameters(find), Ok(SECTION_IV));
        let broken = |name: &str| {
            if name == "reference.pole" {
                Some("0")
            } else {
                find(name)
            }
        };
        assert!(ReferenceSpec::from_parameters(broken)
            .unwrap_err()
            .contains("reference.pole"));
        let missing = |name: &str| {
            if name == "reference.period" {
                None
            } else {
                find(name)
            }
        };
        assert!(ReferenceSpec::from_parameters(missing)
            .unwrap_err()
            .contains("reference.period"));
    }
}
