//! The classical fourth-order Runge–Kutta step, written once for every model: the plant's
//! eq. (1), the identifier (5) and the observer's prediction (7).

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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn one_step_is_exact_for_a_cubic_in_time_and_fourth_order_for_the_exponential() {
        // ẋ = 3t² as the autonomous system (t, x): RK4 integrates a cubic exactly.
        let f = |s: &Vector2<f64>, _: usize| Vector2::new(1.0, 3.0 * s[0] * s[0]);
        let s = rk4_step(&Vector2::new(0.5, 0.0), 0.25, f);
        assert!((s[1] - (0.75f64.powi(3) - 0.5f64.powi(3))).abs() < 1e-15);
        // ẋ = −x: the one-step error is h⁵/120 to leading order.
        for h in [0.1, 0.05] {
            let x = rk4_step(&Vector2::new(1.0, 0.0), h, |x, _| -*x)[0];
            let err = (x - crate::math::exp(-h)).abs();
            assert!(
                (err / (h.powi(5) / 120.0) - 1.0).abs() < 0.1,
                "h = {h}: {err:e}"
            );
        }
    }

    #[test]
    fn the_stages_are_numbered_in_order() {
        let mut seen = Vec::new();
        rk4_step(&1.0f64, 0.1, |x, stage| {
            seen.push(stage);
            -*x
        });
        assert_eq!(seen, [0, 1, 2, 3]);
    }
}
