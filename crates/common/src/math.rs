//! The models' transcendental functions, from one platform-independent implementation: the
//! `libm` crate (a pure-Rust port of musl's libm), so that the FMUs compute the same bits on
//! every platform they ship for.
//!
//! std's `f64::sin`, `exp`, `ln`, `atan`, ... call the platform's C library: glibc on Linux
//! (x86_64 and aarch64 alike), but msvcrt or mingw's runtime on Windows, whose results differ from
//! glibc's by up to several ulp; the closed loop, which switches on thresholds, then separates
//! after its first supervisor decision. `crates/clippy.toml` forbids std's versions in the model
//! crates (`clippy::disallowed_methods`), so every call goes through here.
//!
//! What stays with std, because it is exact or does not reach the C library:
//! - `sqrt`: correctly rounded by IEEE 754, one instruction on x86_64 (`sqrtsd`) and aarch64
//!   (`fsqrt`);
//! - `abs`, `min`, `max`, `clamp`, `floor`, `ceil`, `round`, `trunc`: exact results, whoever
//!   computes them;
//! - `powi`: LLVM's `llvm.powi`, expanded into multiplications for a constant exponent, else
//!   compiler-builtins' `__powidf2` (the same repeated squaring as libgcc's), on every target.
//!
//! `mul_add` (a fused multiply-add) calls the C library's `fma` where the CPU has no FMA
//! instruction enabled (x86_64's baseline): it is forbidden too, and [`mul_add`] is libm's.

/// sin(x), x in radians.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos(x), x in radians.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// (sin(x), cos(x)), x in radians: one argument reduction for both, the same bits as [`sin`]
/// and [`cos`].
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// tan(x), x in radians.
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

/// The arc tangent of x, in (-π/2, π/2).
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// The four-quadrant arc tangent of y/x, in [-π, π].
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// tanh(x).
#[inline]
pub fn tanh(x: f64) -> f64 {
    libm::tanh(x)
}

/// e^x.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// e^x - 1, accurate near 0.
#[inline]
pub fn exp_m1(x: f64) -> f64 {
    libm::expm1(x)
}

/// The natural logarithm of x.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// ln(1 + x), accurate near 0.
#[inline]
pub fn ln_1p(x: f64) -> f64 {
    libm::log1p(x)
}

/// The base-2 logarithm of x.
#[inline]
pub fn log2(x: f64) -> f64 {
    libm::log2(x)
}

/// x^y.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// a·b + c with one rounding.
#[inline]
pub fn mul_add(a: f64, b: f64, c: f64) -> f64 {
    libm::fma(a, b, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The functions are the ones their names say (libm agrees with the C library to an ulp or
    /// two here; what matters is that every platform computes the same, which the closed loop
    /// under wine and qemu checks bit for bit).
    #[test]
    fn each_function_is_what_its_name_says() {
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1.0);
        let pi = std::f64::consts::PI;
        assert!(
            close(sin(pi / 6.0), 0.5) && close(cos(pi / 3.0), 0.5) && close(tan(pi / 4.0), 1.0)
        );
        assert!(close(atan(1.0), pi / 4.0) && close(atan2(-1.0, -1.0), -3.0 * pi / 4.0));
        assert!(close(tanh(0.5), (exp(1.0) - 1.0) / (exp(1.0) + 1.0)));
        assert!(close(exp(1.0), std::f64::consts::E) && close(ln(std::f64::consts::E), 1.0));
        assert_eq!(exp_m1(1e-300), 1e-300);
        assert_eq!(ln_1p(1e-300), 1e-300);
        assert_eq!(
            (log2(1024.0), powf(2.0, 10.0), powf(9.0, 0.5)),
            (10.0, 1024.0, 3.0)
        );
        // One rounding: (1 + 2^-52)(1 - 2^-52) - 1 = -2^-104 exactly, which a separate
        // multiplication rounds away.
        let e = f64::EPSILON;
        assert_eq!(mul_add(1.0 + e, 1.0 - e, -1.0), -e * e);
    }

    #[test]
    fn sin_cos_gives_the_bits_of_sin_and_cos() {
        // Tiny, small, reduced (medium and large) arguments, both signs, and the non-finite.
        let mut x = 1e-12;
        while x < 1e9 {
            for v in [x, -x, x * 1.37, -x * 2.91] {
                let (s, c) = sin_cos(v);
                assert_eq!(
                    (s.to_bits(), c.to_bits()),
                    (sin(v).to_bits(), cos(v).to_bits()),
                    "{v}"
                );
            }
            x *= 1.618;
        }
        for v in [0.0, -0.0, 2.0f64.powi(-27) * 1.5, f64::INFINITY, f64::NAN] {
            let (s, c) = sin_cos(v);
            assert!(
                s.to_bits() == sin(v).to_bits() || s.is_nan() && sin(v).is_nan(),
                "{v}"
            );
            assert!(
                c.to_bits() == cos(v).to_bits() || c.is_nan() && cos(v).is_nan(),
                "{v}"
            );
        }
    }
}
