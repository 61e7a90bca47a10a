//! Truncated Taylor series in time ("jets") and the 2-vector and 2×2-matrix helpers the
//! backstepping of eq. (8) runs on. With c_k = f⁽ᵏ⁾(t)/k!, the arithmetic of two jets is
//! that of their series truncated after N coefficients, so a quantity computed on jets carries
//! its exact time derivatives up to order N − 1 (Taylor-mode automatic differentiation): the
//! controller takes the derivatives ẋ_id of the virtual controls along the model flow this
//! way, with no finite differences. Coefficient k of every operation depends on the
//! coefficients 0..k of its operands only, computed in the same order whatever N is.

#![allow(clippy::needless_range_loop)] // the loops follow the series' indices k, i, j

use flexible_joint_common::math;

/// Number of Taylor coefficients carried by a [`Jet`].
pub const JN: usize = 5;

/// The reference jet θd … θd⁽⁴⁾ (orders 0..4), the longest the backstepping of (8) needs: the
/// virtual controls then work on 4, 3, 2 and 1 coefficients.
pub type Jet = JetN<JN>;

/// Truncated Taylor series in time, c_k = f^(k)(t)/k!, k = 0..N−1. Used to take the exact
/// derivatives ẋ_id of the virtual controls along the model flow (no finite differences).
#[derive(Clone, Copy, Debug)]
pub struct JetN<const N: usize> {
    pub c: [f64; N],
}

impl<const N: usize> JetN<N> {
    pub fn cst(v: f64) -> Self {
        let mut c = [0.0; N];
        c[0] = v;
        JetN { c }
    }
    /// The first M coefficients (M ≤ N; a longer jet is padded with zeros).
    #[inline]
    pub fn truncate<const M: usize>(self) -> JetN<M> {
        let mut c = [0.0; M];
        let n = M.min(N);
        c[..n].copy_from_slice(&self.c[..n]);
        JetN { c }
    }
    /// The time derivative, truncated to the M (< N) coefficients it holds exactly.
    #[inline]
    pub fn derivative<const M: usize>(self) -> JetN<M> {
        debug_assert!(
            M < N,
            "a derivative of {N} coefficients holds {} exactly",
            N - 1
        );
        let mut c = [0.0; M];
        for k in 0..M.min(N - 1) {
            c[k] = (k + 1) as f64 * self.c[k + 1];
        }
        JetN { c }
    }
    /// The logistic s(v) of this jet v, given its value s(`v.c[0]`) (no exponential): from
    /// s' = w v', w = s(1 − s), coefficient k ≥ 1 is (1/k) Σ_(j=1..k) j v_j w_(k−j), and
    /// w_k = s_k − Σ_(i=0..k) s_i s_(k−i).
    #[inline]
    pub fn logistic_from(self, value: f64) -> Self {
        let mut s = [0.0; N];
        let mut w = [0.0; N];
        s[0] = value;
        w[0] = value * (1.0 - value);
        for k in 1..N {
            let mut acc = 0.0;
            for j in 1..=k {
                acc += j as f64 * self.c[j] * w[k - j];
            }
            s[k] = acc / k as f64;
            let mut square = 0.0;
            for i in 0..=k {
                square += s[i] * s[k - i];
            }
            w[k] = s[k] - square;
        }
        JetN { c: s }
    }
    /// sin and cos of this jet v, given sin and cos of `v.c[0]` (no transcendental call): from
    /// sin' = cos·v', cos' = −sin·v', coefficient k ≥ 1 of each is (1/k) Σ_(j=1..k) j v_j times
    /// coefficient k − j of the other (with the sign for cos).
    #[inline]
    pub fn sin_cos_from(self, sin: f64, cos: f64) -> (Self, Self) {
        let mut s = [0.0; N];
        let mut c = [0.0; N];
        s[0] = sin;
        c[0] = cos;
        for k in 1..N {
            let (mut ds, mut dc) = (0.0, 0.0);
            for j in 1..=k {
                let jv = j as f64 * self.c[j];
                ds += jv * c[k - j];
                dc += jv * s[k - j];
            }
            s[k] = ds / k as f64;
            c[k] = -dc / k as f64;
        }
        (JetN { c: s }, JetN { c })
    }
    pub fn atan(self) -> Self {
        let w = Self::cst(1.0) / (Self::cst(1.0) + self * self);
        let mut d = [0.0; N];
        d[0] = math::atan(self.c[0]);
        for k in 1..N {
            let mut s = 0.0;
            for j in 1..=k {
                s += j as f64 * self.c[j] * w.c[k - j];
            }
            d[k] = s / k as f64;
        }
        JetN { c: d }
    }
}

impl<const N: usize> std::ops::Add for JetN<N> {
    type Output = JetN<N>;
    fn add(self, o: JetN<N>) -> JetN<N> {
        let mut c = self.c;
        for k in 0..N {
            c[k] += o.c[k];
        }
        JetN { c }
    }
}
impl<const N: usize> std::ops::Sub for JetN<N> {
    type Output = JetN<N>;
    fn sub(self, o: JetN<N>) -> JetN<N> {
        let mut c = self.c;
        for k in 0..N {
            c[k] -= o.c[k];
        }
        JetN { c }
    }
}
impl<const N: usize> std::ops::Neg for JetN<N> {
    type Output = JetN<N>;
    fn neg(self) -> JetN<N> {
        let mut c = self.c;
        for k in 0..N {
            c[k] = -c[k];
        }
        JetN { c }
    }
}
impl<const N: usize> std::ops::Mul<f64> for JetN<N> {
    type Output = JetN<N>;
    fn mul(self, s: f64) -> JetN<N> {
        let mut c = self.c;
        for k in 0..N {
            c[k] *= s;
        }
        JetN { c }
    }
}
impl<const N: usize> JetN<N> {
    /// Whether every coefficient after the value is zero (a constant in time).
    #[inline]
    pub fn is_constant(&self) -> bool {
        self.c[1..].iter().all(|&c| c == 0.0)
    }
    /// The product with a constant `v` as the Cauchy product with `JetN::cst(v)` gives it:
    /// coefficient k is 0 + self_k·v. With finite coefficients (and a finite result) these are
    /// the bits of that product, whose other terms are all ±0 (their sum from 0.0 is +0.0, and x + ±0 = x for
    /// x ≠ 0), in N multiplications instead of N(N + 1)/2.
    #[inline]
    pub fn times_constant(self, v: f64) -> JetN<N> {
        let mut c = self.c;
        for k in 0..N {
            c[k] = 0.0 + c[k] * v;
        }
        JetN { c }
    }
}

impl<const N: usize> std::ops::Mul for JetN<N> {
    type Output = JetN<N>;
    fn mul(self, o: JetN<N>) -> JetN<N> {
        let mut c = [0.0; N];
        for k in 0..N {
            for i in 0..=k {
                c[k] += self.c[i] * o.c[k - i];
            }
        }
        JetN { c }
    }
}
impl<const N: usize> std::ops::Div for JetN<N> {
    type Output = JetN<N>;
    fn div(self, b: JetN<N>) -> JetN<N> {
        let mut q = [0.0; N];
        for k in 0..N {
            let mut s = self.c[k];
            for i in 1..=k {
                s -= b.c[i] * q[k - i];
            }
            q[k] = s / b.c[0];
        }
        JetN { c: q }
    }
}

/// 2-vector of jets.
pub(crate) type J2<const N: usize> = [JetN<N>; 2];
/// 2×2 matrix of jets, row-major.
pub(crate) type JM<const N: usize> = [[JetN<N>; 2]; 2];

pub(crate) fn jm_vec<const N: usize>(m: &JM<N>, v: &J2<N>) -> J2<N> {
    [
        m[0][0] * v[0] + m[0][1] * v[1],
        m[1][0] * v[0] + m[1][1] * v[1],
    ]
}
pub(crate) fn jm_t_vec<const N: usize>(m: &JM<N>, v: &J2<N>) -> J2<N> {
    [
        m[0][0] * v[0] + m[1][0] * v[1],
        m[0][1] * v[0] + m[1][1] * v[1],
    ]
}
/// −m⁻¹ v (NaN if m is singular at order 0).
pub(crate) fn jm_neg_solve<const N: usize>(m: &JM<N>, v: &J2<N>) -> J2<N> {
    if m.iter().flatten().all(JetN::is_constant) {
        return jm_neg_solve_constant(m, v);
    }
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if det.c[0] == 0.0 || !det.c[0].is_finite() {
        return [JetN::cst(f64::NAN); 2];
    }
    let a = (m[1][1] * v[0] - m[0][1] * v[1]) / det;
    let b = (m[0][0] * v[1] - m[1][0] * v[0]) / det;
    [-a, -b]
}
/// [`jm_neg_solve`] for a constant m (ĝ1, ĝ3, ĝ4): the jet operations with every term that is
/// a product with an exact zero left out. With finite coefficients and results the same bits
/// (a quotient that overflows gives inf here where the general path's later terms are NaN;
/// either way the supervisor sees a non-finite u): each
/// product is 0 + m·v_k (see [`JetN::times_constant`]), their difference is never −0, and the
/// quotient's terms in the coefficients of det after the first are ±0.
fn jm_neg_solve_constant<const N: usize>(m: &JM<N>, v: &J2<N>) -> J2<N> {
    let [[m00, m01], [m10, m11]] = m.map(|row| row.map(|e| e.c[0]));
    let det = (0.0 + m00 * m11) - (0.0 + m01 * m10);
    if det == 0.0 || !det.is_finite() {
        return [JetN::cst(f64::NAN); 2];
    }
    let mut x = [JetN::cst(0.0); 2];
    for k in 0..N {
        let (v0, v1) = (v[0].c[k], v[1].c[k]);
        x[0].c[k] = -(((0.0 + m11 * v0) - (0.0 + m01 * v1)) / det);
        x[1].c[k] = -(((0.0 + m00 * v1) - (0.0 + m10 * v0)) / det);
    }
    x
}
pub(crate) fn j2_truncate<const N: usize, const M: usize>(v: &J2<N>) -> J2<M> {
    [v[0].truncate(), v[1].truncate()]
}
/// The values (order 0) of a 2-vector of jets.
pub(crate) fn j2_value<const N: usize>(v: &J2<N>) -> [f64; 2] {
    [v[0].c[0], v[1].c[0]]
}
pub(crate) fn jm_truncate<const N: usize, const M: usize>(m: &JM<N>) -> JM<M> {
    [j2_truncate(&m[0]), j2_truncate(&m[1])]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first N Taylor coefficients of e^(a t) at t = 0: a^k / k!.
    fn exp_series<const N: usize>(a: f64) -> JetN<N> {
        let mut c = [0.0; N];
        let mut term = 1.0;
        for k in 0..N {
            c[k] = term;
            term *= a / (k + 1) as f64;
        }
        JetN { c }
    }

    fn close<const N: usize>(x: JetN<N>, y: [f64; N]) -> bool {
        x.c.iter()
            .zip(y)
            .all(|(a, b)| (a - b).abs() <= 1e-14 * (1.0 + b.abs()))
    }

    #[test]
    fn products_and_quotients_are_those_of_the_series() {
        // e^(2t)·e^(3t) = e^(5t); e^(2t)/e^(3t) = e^(−t).
        let (a, b) = (exp_series::<5>(2.0), exp_series::<5>(3.0));
        assert!(close(a * b, exp_series::<5>(5.0).c));
        assert!(close(a / b, exp_series::<5>(-1.0).c));
        assert!(close(a + b - b, a.c));
        assert!(close(-(a * 2.0), (a * -2.0).c));
        // The constant 1 divided by (1 − t) is the geometric series.
        let one_minus_t = JetN::<4> {
            c: [1.0, -1.0, 0.0, 0.0],
        };
        assert!(close(JetN::cst(1.0) / one_minus_t, [1.0; 4]));
    }

    #[test]
    fn the_constant_paths_give_the_bits_of_the_jet_operations() {
        // times_constant against the Cauchy product with JetN::cst, and the solve with a
        // constant matrix against the general one (forced by a constant written with a
        // non-constant jet's operations), with signed zeros and extreme magnitudes.
        let values = [1.7, -0.3, 0.0, -0.0, 1e-300, -2.5e300, 3.0, -4.0];
        let bits = |j: &[JetN<4>; 2]| j.map(|j| j.c.map(f64::to_bits));
        let mut compared = 0;
        for (n, &a) in values.iter().enumerate() {
            let b = values[(n + 3) % values.len()];
            let x = JetN::<4> {
                c: [b, -0.0, a, values[(n + 5) % values.len()]],
            };
            let y = JetN::<4> {
                c: [a, 0.0, -b, 2.0],
            };
            assert_eq!(
                x.times_constant(a).c.map(f64::to_bits),
                (x * JetN::cst(a)).c.map(f64::to_bits)
            );
            assert_eq!(
                x.times_constant(a).c.map(f64::to_bits),
                (JetN::cst(a) * x).c.map(f64::to_bits)
            );
            let m: JM<4> = [
                [JetN::cst(a + 2.0), JetN::cst(b)],
                [JetN::cst(-0.0), JetN::cst(1.5 - a)],
            ];
            let v = [x, y];
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            let general = if det.c[0] == 0.0 || !det.c[0].is_finite() {
                [JetN::cst(f64::NAN); 2]
            } else {
                let p = (m[1][1] * v[0] - m[0][1] * v[1]) / det;
                let q = (m[0][0] * v[1] - m[1][0] * v[0]) / det;
                [-p, -q]
            };
            let solved = jm_neg_solve(&m, &v);
            if general[0].c[0].is_nan() {
                assert!(solved[0].c[0].is_nan());
            } else if v.iter().all(|j| j.c.iter().all(|c| c.is_finite()))
                && general.iter().all(|j| j.c.iter().all(|c| c.is_finite()))
            {
                assert_eq!(bits(&solved), bits(&general), "{m:?} {v:?}");
                compared += 1;
            }
        }
        assert!(compared >= 4, "{compared} finite solves compared");
    }

    #[test]
    fn derivative_and_truncation_shift_and_cut_the_coefficients() {
        // d/dt e^(2t) = 2 e^(2t), held exactly on one coefficient fewer.
        let d: JetN<4> = exp_series::<5>(2.0).derivative();
        assert!(close(d, (exp_series::<4>(2.0) * 2.0).c));
        let t: JetN<2> = exp_series::<5>(2.0).truncate();
        assert_eq!(t.c, [1.0, 2.0]);
        let padded: JetN<3> = JetN::<2> { c: [1.0, 2.0] }.truncate();
        assert_eq!(padded.c, [1.0, 2.0, 0.0]);
    }

    #[test]
    fn logistic_and_arctangent_match_their_closed_form_derivatives() {
        // v(t) = 0.3 + 1.5 t: s(v) has s' = 1.5 w, s'' = 1.5² w (1 − 2s), w = s(1 − s);
        // atan(v)' = 1.5 / (1 + v²), atan(v)'' = −2 v 1.5² / (1 + v²)².
        let v = JetN::<3> { c: [0.3, 1.5, 0.0] };
        let s = 1.0 / (1.0 + math::exp(-0.3));
        let w = s * (1.0 - s);
        let logistic = v.logistic_from(s);
        assert!(close(
            logistic,
            [s, 1.5 * w, 1.5 * 1.5 * w * (1.0 - 2.0 * s) / 2.0]
        ));
        let q = 1.0 + 0.3 * 0.3;
        assert!(close(
            v.atan(),
            [
                math::atan(0.3),
                1.5 / q,
                -2.0 * 0.3 * 1.5 * 1.5 / (q * q) / 2.0
            ]
        ));
    }

    #[test]
    fn sine_and_cosine_match_their_closed_form_derivatives() {
        // v(t) = 0.3 + 1.5 t + 0.4 t²: sin(v)' = cos(v) v', sin(v)'' = −sin(v) v'² + cos(v) v''.
        let v = JetN::<3> { c: [0.3, 1.5, 0.4] };
        let (s, c) = v.sin_cos_from(math::sin(0.3), math::cos(0.3));
        let (s0, c0) = (math::sin(0.3), math::cos(0.3));
        assert!(close(s, [s0, c0 * 1.5, (-s0 * 1.5 * 1.5 + c0 * 0.8) / 2.0]));
        assert!(close(
            c,
            [c0, -s0 * 1.5, (-c0 * 1.5 * 1.5 - s0 * 0.8) / 2.0]
        ));
    }

    #[test]
    fn a_coefficient_does_not_depend_on_the_jet_length() {
        // Coefficient k of a product is the same on 3 and on 5 coefficients.
        let (a, b) = (exp_series::<5>(0.7), exp_series::<5>(-1.3));
        let short = a.truncate::<3>() * b.truncate::<3>() / (a.truncate::<3>() + JetN::cst(2.0));
        let long = a * b / (a + JetN::cst(2.0));
        assert_eq!(short.c, long.truncate::<3>().c);
    }

    #[test]
    fn the_two_by_two_helpers_solve_and_multiply() {
        let m: JM<1> = [
            [JetN::cst(2.0), JetN::cst(1.0)],
            [JetN::cst(0.5), JetN::cst(3.0)],
        ];
        let v: J2<1> = [JetN::cst(1.0), JetN::cst(-1.0)];
        assert_eq!(j2_value(&jm_vec(&m, &v)), [1.0, -2.5]);
        assert_eq!(j2_value(&jm_t_vec(&m, &v)), [1.5, -2.0]);
        // −m⁻¹ (m v) = −v.
        let back = jm_neg_solve(&m, &jm_vec(&m, &v));
        assert!((back[0].c[0] + 1.0).abs() < 1e-15 && (back[1].c[0] - 1.0).abs() < 1e-15);
        let singular: JM<1> = [[JetN::cst(1.0); 2]; 2];
        assert!(jm_neg_solve(&singular, &v)[0].c[0].is_nan());
    }
}
