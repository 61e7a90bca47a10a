//! The one-step integrators, written once for every model: the classical fourth-order
//! Runge–Kutta step (the plant's eq. (1)) and Heun's second-order step, and [`Stepper`], the
//! choice between them that the controller's identifier (4)–(5) and observer prediction (7) are
//! given.

use std::ops::{Add, Mul};

/// One RK4 step of ẋ = f(x) from `x` over `h`, the input held:
/// x + (k1 + 2k2 + 2k3 + k4)·h/6 with k1 = f(x), k2 = f(x + k1·h/2), k3 = f(x + k2·h/2),
/// k4 = f(x + k3·h). `f` also gets the stage number (0 for k1 … 3 for k4), so that a caller
/// can reuse what it already knows about the first stage's state.
#[inline]
pub fn rk4_step<S>(x: &S, h: f64, mut f: impl FnMut(&S, usize) -> S) -> S
where
    S: Copy + Add<Output = S> + Mul<f64, Output = S>,
{
    let k1 = f(x, 0);
    let k2 = f(&(*x + k1 * (h / 2.0)), 1);
    let k3 = f(&(*x + k2 * (h / 2.0)), 2);
    let k4 = f(&(*x + k3 * h), 3);
    *x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
}

/// One step of Heun's method (the explicit trapezoid rule, second order) of ẋ = f(x) from `x`
/// over `h`, the input held: x + (k1 + k2)·h/2 with k1 = f(x), k2 = f(x + k1·h). `f` gets the
/// stage number (0 for k1, 1 for k2), as in [`rk4_step`].
#[inline]
pub fn heun_step<S>(x: &S, h: f64, mut f: impl FnMut(&S, usize) -> S) -> S
where
    S: Copy + Add<Output = S> + Mul<f64, Output = S>,
{
    let k1 = f(x, 0);
    let k2 = f(&(*x + k1 * h), 1);
    *x + (k1 + k2) * (h / 2.0)
}

crate::int_enum! {
    /// Which one-step method integrates a model over a substep.
    pub enum Stepper {
        /// The classical Runge–Kutta step, four evaluations of the flow ([`rk4_step`]).
        Rk4 = 0,
        /// Heun's step, two evaluations ([`heun_step`]).
        Heun = 1,
    }
}

impl Stepper {
    /// One step of this method (`f` gets the stage number, 0 first).
    #[inline]
    pub fn step<S>(self, x: &S, h: f64, f: impl FnMut(&S, usize) -> S) -> S
    where
        S: Copy + Add<Output = S> + Mul<f64, Output = S>,
    {
        match self {
            Stepper::Rk4 => rk4_step(x, h, f),
            Stepper::Heun => heun_step(x, h, f),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn each_step_is_exact_for_a_polynomial_rate_of_its_degree_and_of_its_order_for_the_exponential()
    {
        // (method, the degree of a rate in t it integrates exactly, the leading one-step error
        // for ẋ = −x as c·h^p): RK4 cubic, h⁵/120; Heun's trapezoid linear, h³/6.
        for (method, degree, c, p) in [
            (Stepper::Rk4, 3, 1.0 / 120.0, 5),
            (Stepper::Heun, 1, 1.0 / 6.0, 3),
        ] {
            // ẋ = (d + 1) t^d as the autonomous system (t, x).
            let rate = |s: &Vector2<f64>, _: usize| {
                Vector2::new(1.0, (degree + 1) as f64 * s[0].powi(degree))
            };
            let s = method.step(&Vector2::new(0.5, 0.0), 0.25, rate);
            let exact = 0.75f64.powi(degree + 1) - 0.5f64.powi(degree + 1);
            assert!((s[1] - exact).abs() < 1e-15, "{method:?}");
            for h in [0.1, 0.05] {
                let x = method.step(&Vector2::new(1.0, 0.0), h, |x, _| -*x)[0];
                let err = (x - crate::math::exp(-h)).abs();
                assert!(
                    (err / (c * h.powi(p)) - 1.0).abs() < 0.1,
                    "{method:?}, h = {h}: {err:e}"
                );
            }
        }
    }

    #[test]
    fn the_stepper_takes_the_method_it_names() {
        let f = |x: &f64, _: usize| -*x;
        assert_eq!(Stepper::Rk4.step(&1.0, 0.1, f), rk4_step(&1.0, 0.1, f));
        assert_eq!(Stepper::Heun.step(&1.0, 0.1, f), heun_step(&1.0, 0.1, f));
        assert_ne!(
            Stepper::Rk4.step(&1.0, 0.1, f),
            Stepper::Heun.step(&1.0, 0.1, f)
        );
        assert_eq!(Stepper::try_from(1), Ok(Stepper::Heun));
        assert_eq!(Stepper::try_from(2), Err(2));
    }

    #[test]
    fn the_stages_are_numbered_in_order() {
        let mut seen = Vec::new();
        rk4_step(&1.0f64, 0.1, |x, stage| {
            seen.push(stage);
            -*x
        });
        assert_eq!(seen, [0, 1, 2, 3]);
        seen.clear();
        heun_step(&1.0f64, 0.1, |x, stage| {
            seen.push(stage);
            -*x
        });
        assert_eq!(seen, [0, 1]);
    }
}
