//! The offline least-squares fit that produced the initial HODNN weights of the default
//! configuration (deviations D2 and D3 of docs/paper-notes.md): rows 2 and 4 of the identifier
//! (5) fitted to the plant of eq. (1).
//!
//! What it knows of the plant: the equations (1) with the constants of Section IV, M and V
//! multiplied by a payload factor (1.3 for the default), the sin term of d_a1, d_a4 but not the
//! arctan term nor the noise; θg4 = J⁻¹ is set from the plant's J, not fitted.
//!
//! Kinematic rows: a1 = a3 = 0, θh1 = θh3 = 0, ĝ1 = ĝ3 = I. Row 2: a2o, θh2o (optional) and
//! θg2 (ĝ2 = θg2·z2). Row 4: a4o, θh4o (optional), θg4 = J⁻¹ fixed. The states are drawn
//! uniformly from |θ| ≤ 1.6, |θ̇| ≤ 2.5, |θm − θ| ≤ 4, |θ̇m| ≤ 6.
//!
//! With the spring deflection (D21) and the regressors periodic in θ2 (D22), the default:
//! row 2 fits a2o, ĝ2's weights θg2, θg2c, θg2cc on the deflection with the spring's damping
//! (β = B1/K1, γ = (B1 + F1)/K1 set from eq. (1)) and the Coriolis weights θv; row 4 fits a4o,
//! k4o, b4o; the states cover a whole turn of θ2 (θ1 does not enter), link rates ±3 rad/s,
//! deflections ±4 rad, motor rates within ±6 rad/s of the link rates.
//!
//! The default configuration's start values are [`default_fit`] of the default configuration,
//! bit for bit: `cargo run --release --example fit_weights -- --write` writes them into
//! modelDescription/FlexibleJointController.xml, and a test checks that they are what it gives.
//! So the default controller knows the nominal plant at t = 0 (Section IV's constants, payload
//! ×1.49): θg4 = J⁻¹ exactly, the spring's damping from eq. (1), the rest by least squares.

use flexible_joint_common::math;
use flexible_joint_common::rng::SplitMix64;
use flexible_joint_controller::hodnn::{HodnnParams, Vec8};
use flexible_joint_controller::identifier::Identifier;
use flexible_joint_plant::{Plant, PlantParams, State};
use nalgebra::{DMatrix, DVector};

/// How well the fitted rows reproduce the plant.
#[derive(Debug, Clone, Copy)]
pub struct FitReport {
    /// Relative RMS residual of rows 2 (o = 1, 2) and 4 (o = 1, 2).
    pub relative_residual: [f64; 4],
}

/// Ridge-regularised least squares (λ relative to the mean diagonal of AᵀA).
fn solve_ridge(a: &DMatrix<f64>, b: &DVector<f64>, lambda: f64) -> DVector<f64> {
    let ata = a.transpose() * a;
    let n = ata.nrows();
    let tr = ata.trace() / n as f64;
    let m = ata + DMatrix::identity(n, n) * (lambda * tr);
    m.lu()
        .solve(&(a.transpose() * b))
        .unwrap_or_else(|| DVector::zeros(n))
}

/// The least-squares weights of rows 2 and 4 of joint `o`, their relative residuals put into
/// `rel[o]` and `rel[2 + o]`.
fn solve_rows(
    a2: &DMatrix<f64>,
    b2: &DVector<f64>,
    a4: &DMatrix<f64>,
    b4: &DVector<f64>,
    o: usize,
    rel: &mut [f64; 4],
) -> (DVector<f64>, DVector<f64>) {
    let w2 = solve_ridge(a2, b2, 1e-10);
    let w4 = solve_ridge(a4, b4, 1e-10);
    rel[o] = (a2 * &w2 - b2).norm() / b2.norm();
    rel[2 + o] = (a4 * &w4 - b4).norm() / b4.norm();
    (w2, w4)
}

/// The xorshift64* generator the fit draws its sample states with (its own, not the project's
/// SplitMix64: the committed weights were drawn with it, and it keeps drawing them).
struct Xorshift(u64);

impl Xorshift {
    fn new(seed: u64) -> Self {
        Xorshift(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in (0, 1).
    fn uniform(&mut self) -> f64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        ((x.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
}

/// The fit behind the default configuration: [`fit`] to the plant of Section IV at payload
/// ×1.49 from 4000 sample states of seed 7, θh2 = θh4 = 0 (docs/paper-notes.md, D2, D3, D21,
/// D22).
pub fn default_fit(p: &mut HodnnParams) -> FitReport {
    fit(p, &PlantParams::paper(), 4000, 7, 1.49, false)
}

/// Fits `p` to the plant `plant` at payload factor `payload` from `n` sample states drawn with
/// `seed`; with `fit_h` false, θh2 = θh4 = 0 (the paper's initial values) and only a2o, θg2,
/// a4o are fitted (θg4 = J⁻¹). With the spring deflection (D21) or the regressors periodic in
/// θ2 (D22) of `p.identifier` it fits that structure (`fit_structured`, sample states of the
/// project's SplitMix64); with the Section IV regressors, from the xorshift64* states of
/// [`sample_states`].
pub fn fit(
    p: &mut HodnnParams,
    plant: &PlantParams,
    n: usize,
    seed: u64,
    payload: f64,
    fit_h: bool,
) -> FitReport {
    if p.identifier.spring_deflection || p.identifier.periodic_regressors {
        return fit_structured(p, plant, n, seed, payload, fit_h);
    }
    let mut rng = Xorshift::new(seed);
    let xs = sample_states(n, || rng.uniform());
    fit_to_states(p, plant, &xs, payload, fit_h)
}

/// `n` sample states drawn with `uniform` (a generator of (0, 1)) from |θ| ≤ 1.6, |θ̇| ≤ 2.5,
/// |θm − θ| ≤ 4, |θ̇m| ≤ 6.
pub fn sample_states(n: usize, mut uniform: impl FnMut() -> f64) -> Vec<[f64; 8]> {
    let mut xs = Vec::with_capacity(n);
    for _ in 0..n {
        let mut x = [0.0; 8];
        for o in 0..2 {
            x[o] = 3.2 * (uniform() - 0.5);
            x[2 + o] = 5.0 * (uniform() - 0.5);
            x[4 + o] = x[o] + 8.0 * (uniform() - 0.5);
            x[6 + o] = 12.0 * (uniform() - 0.5);
        }
        xs.push(x);
    }
    xs
}

/// The fit of [`fit`] on given sample states.
pub fn fit_to_states(
    p: &mut HodnnParams,
    plant: &PlantParams,
    xs: &[[f64; 8]],
    payload: f64,
    fit_h: bool,
) -> FitReport {
    let n = xs.len();
    // As in the study that chose these numbers: the deterministic sin term of d_a1, d_a4 is in
    // the fitted plant, the arctan term and the white noise are not.
    let mut nominal = plant.clone();
    nominal.disturbance.atan_gain = 0.0;
    let model = Plant::new(nominal);
    let id = &mut p.identifier;
    id.a[0] = [0.0; 2];
    id.a[2] = [0.0; 2];
    id.theta_h1 = [0.0; 2];
    id.theta_h3 = [0.0; 2];
    id.theta_g[0] = [[1.0, 0.0], [0.0, 1.0]];
    id.theta_g[2] = [[1.0, 0.0], [0.0, 1.0]];
    id.theta_g[3] = [[1.0 / plant.j[0], 0.0], [0.0, 1.0 / plant.j[1]]];
    let id: Identifier = id.clone();
    let mut rel = [0.0; 4];
    for o in 0..2 {
        let mut a2 = DMatrix::zeros(n, 12);
        let mut b2 = DVector::zeros(n);
        let mut a4 = DMatrix::zeros(n, 5);
        let mut b4 = DVector::zeros(n);
        for (r, x) in xs.iter().enumerate() {
            let d = model.derivative_at(&State::from_column_slice(x), [0.0, 0.0], payload);
            let z = id.logistic_inputs(&Vec8::from_column_slice(x));
            let zh2 = Identifier::regressor_h2(&z);
            a2[(r, 0)] = -x[2 + o];
            for k in 0..9 {
                let used = fit_h && (k < 7 || id.f2_motor_rate_terms);
                a2[(r, 1 + k)] = if used { zh2[k] } else { 0.0 };
            }
            a2[(r, 10)] = z[1] * x[4];
            a2[(r, 11)] = z[1] * x[5];
            b2[r] = d[2 + o];
            let zh4 = Identifier::regressor_h4(&z, o);
            a4[(r, 0)] = -x[6 + o];
            for k in 0..4 {
                a4[(r, 1 + k)] = if fit_h { zh4[k] } else { 0.0 };
            }
            b4[r] = d[6 + o];
        }
        let (w2, w4) = solve_rows(&a2, &b2, &a4, &b4, o, &mut rel);
        let fitted = &mut p.identifier;
        fitted.a[1][o] = w2[0];
        for k in 0..9 {
            fitted.theta_h2[o][k] = w2[1 + k];
        }
        fitted.theta_g[1][o] = [w2[10], w2[11]];
        fitted.a[3][o] = w4[0];
        for k in 0..4 {
            fitted.theta_h4[o][k] = w4[1 + k];
        }
    }
    FitReport {
        relative_residual: rel,
    }
}

/// The fit of the identifier with the spring deflection (D21) and the regressors periodic in
/// θ2 (D22): rows 2 and 4 of (5) against eq. (1) on `n` states drawn with `seed`, θ2 over a
/// whole turn (θ1 does not enter), link rates within ±3 rad/s, deflections within ±4 rad,
/// motor rates within ±6 rad/s of the link rates. Row 2: a2o and the weights of ĝ2 (θg2, and
/// θg2c, θg2cc with `periodic_regressors`) on the deflection (or on ξ3 without
/// `spring_deflection`); θh2 with `fit_h` (z7, z8 left at 0). Row 4: a4o and k4o (with
/// `spring_deflection`); θh4 with `fit_h`; θg4 = J⁻¹ set.
fn fit_structured(
    p: &mut HodnnParams,
    plant: &PlantParams,
    n: usize,
    seed: u64,
    payload: f64,
    fit_h: bool,
) -> FitReport {
    let mut nominal = plant.clone();
    nominal.disturbance.atan_gain = 0.0;
    let model = Plant::new(nominal);
    let mut rng = SplitMix64::new(seed);
    let pi = std::f64::consts::PI;
    let xs: Vec<[f64; 8]> = (0..n)
        .map(|_| {
            let mut x = [0.0; 8];
            for o in 0..2 {
                x[o] = 2.0 * pi * (rng.uniform() - 0.5);
                x[2 + o] = 6.0 * (rng.uniform() - 0.5);
                x[4 + o] = x[o] + 8.0 * (rng.uniform() - 0.5);
                x[6 + o] = x[2 + o] + 12.0 * (rng.uniform() - 0.5);
            }
            x
        })
        .collect();
    let id = &mut p.identifier;
    id.a[0] = [0.0; 2];
    id.a[2] = [0.0; 2];
    id.theta_h1 = [0.0; 2];
    id.theta_h3 = [0.0; 2];
    id.theta_h2 = [[0.0; 9]; 2];
    id.theta_h4 = [[0.0; 4]; 2];
    id.theta_g[0] = [[1.0, 0.0], [0.0, 1.0]];
    id.theta_g[2] = [[1.0, 0.0], [0.0, 1.0]];
    id.theta_g[3] = [[1.0 / plant.j[0], 0.0], [0.0, 1.0 / plant.j[1]]];
    id.theta_g2c = [[0.0; 2]; 2];
    id.theta_g2cc = [[0.0; 2]; 2];
    id.k4 = [0.0; 2];
    id.b4 = [0.0; 2];
    id.theta_v = [[0.0; 3]; 2];
    // The spring's damping and the link's friction through ĝ2, set from eq. (1) as θg4 = J⁻¹.
    for q in 0..2 {
        let damping = if id.spring_deflection {
            plant.b1[q] / plant.k1[q]
        } else {
            0.0
        };
        id.beta2[q] = damping;
        id.gamma2[q] = damping
            + if id.spring_deflection {
                plant.f1[q] / plant.k1[q]
            } else {
                0.0
            };
    }
    let id: Identifier = id.clone();
    let periodic = id.periodic_regressors;
    let spring = id.spring_deflection;
    // ĝ2's bases: 1, cos θ2, cos² θ2 (D22) or z2 (Section IV).
    let bases = if periodic { 3 } else { 1 };
    // The Coriolis products (D22).
    let cor = if periodic { 3 } else { 0 };
    let n2 = 1 + 2 * bases + 7 + cor;
    let n4 = 3 + 4;
    let mut rel = [0.0; 4];
    for o in 0..2 {
        let mut a2 = DMatrix::zeros(n, n2);
        let mut b2 = DVector::zeros(n);
        let mut a4 = DMatrix::zeros(n, n4);
        let mut b4 = DVector::zeros(n);
        for (r, x) in xs.iter().enumerate() {
            let d = model.derivative_at(&State::from_column_slice(x), [0.0, 0.0], payload);
            let z = id.logistic_inputs(&Vec8::from_column_slice(x));
            let zh2 = Identifier::regressor_h2(&z);
            let c = math::cos(x[1]);
            let basis = [if periodic { 1.0 } else { z[1] }, c, c * c];
            a2[(r, 0)] = -x[2 + o];
            for q in 0..2 {
                let next = if spring {
                    x[4 + q] - x[q] + id.beta2[q] * x[6 + q] - id.gamma2[q] * x[2 + q]
                } else {
                    x[4 + q]
                };
                for k in 0..bases {
                    a2[(r, 1 + 2 * k + q)] = basis[k] * next;
                }
            }
            for k in 0..7 {
                a2[(r, 1 + 2 * bases + k)] = if fit_h { zh2[k] } else { 0.0 };
            }
            if periodic {
                let v = Identifier::coriolis(math::sin(x[1]), x[2], x[3]);
                for k in 0..3 {
                    a2[(r, 8 + 2 * bases + k)] = v[k];
                }
            }
            b2[r] = d[2 + o];
            let zh4 = Identifier::regressor_h4(&z, o);
            a4[(r, 0)] = -x[6 + o];
            a4[(r, 1)] = if spring { x[o] - x[4 + o] } else { 0.0 };
            a4[(r, 2)] = if spring { x[2 + o] } else { 0.0 };
            for k in 0..4 {
                a4[(r, 3 + k)] = if fit_h { zh4[k] } else { 0.0 };
            }
            b4[r] = d[6 + o];
        }
        let (w2, w4) = solve_rows(&a2, &b2, &a4, &b4, o, &mut rel);
        let fitted = &mut p.identifier;
        fitted.a[1][o] = w2[0];
        for q in 0..2 {
            fitted.theta_g[1][o][q] = w2[1 + q];
            if periodic {
                fitted.theta_g2c[o][q] = w2[3 + q];
                fitted.theta_g2cc[o][q] = w2[5 + q];
            }
        }
        for k in 0..7 {
            fitted.theta_h2[o][k] = w2[1 + 2 * bases + k];
        }
        for k in 0..cor {
            fitted.theta_v[o][k] = w2[8 + 2 * bases + k];
        }
        fitted.a[3][o] = w4[0];
        fitted.k4[o] = w4[1];
        fitted.b4[o] = w4[2];
        for k in 0..4 {
            fitted.theta_h4[o][k] = w4[3 + k];
        }
    }
    FitReport {
        relative_residual: rel,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closed_loop::{simulate, BARS};
    use flexible_joint_controller::{ControllerParams, SampledController};

    #[test]
    fn the_default_weights_are_the_fit_bit_for_bit() {
        // The committed start values of the identifier (modelDescription/
        // FlexibleJointController.xml) are what this fit gives for the default's structure (the
        // spring deflection, D21, and the regressors periodic in θ2, D22) with the Section IV
        // plant, 4000 states of seed 7 and M, V ×1.49.
        let committed = ControllerParams::default_configuration();
        let d = &committed.hodnn.identifier;
        assert!(d.spring_deflection && d.periodic_regressors);
        let mut fitted = committed.clone();
        // Start the fit from other weights: it must write every weight it owns.
        let id = &mut fitted.hodnn.identifier;
        id.theta_g[1] = [[1.0; 2]; 2];
        id.theta_g2c = [[1.0; 2]; 2];
        id.theta_v = [[1.0; 3]; 2];
        id.k4 = [1.0; 2];
        let report = default_fit(&mut fitted.hodnn);
        assert_eq!(
            fitted.hodnn.identifier, committed.hodnn.identifier,
            "modelDescription/FlexibleJointController.xml is not the fit: \
             cargo run --release --example fit_weights -- --write"
        );
        assert!(report.relative_residual.iter().all(|r| *r < 1.0));
        // Another payload gives other weights: the comparison can fail.
        let mut q = committed.hodnn.clone();
        fit(&mut q, &PlantParams::paper(), 4000, 7, 1.3, false);
        assert_ne!(q.identifier, committed.hodnn.identifier);
    }

    #[test]
    fn refits_from_other_sample_sets_control_as_well_as_the_default_weights() {
        // The weights move with the sample set (a21 by up to half), but every fit is a working
        // controller: the Fig. 3 headline within the bars.
        let mut headline = PlantParams::paper();
        headline.disturbance.atan_gain = 0.01;
        for seed in [1, 2, 3] {
            let mut p = ControllerParams::default_configuration();
            let report = fit(&mut p.hodnn, &PlantParams::paper(), 4000, seed, 1.3, false);
            println!(
                "seed {seed}: a2 {:?}, a4 {:?}, residuals {:?}",
                p.hodnn.identifier.a[1], p.hodnn.identifier.a[3], report.relative_residual
            );
            assert!(report
                .relative_residual
                .iter()
                .all(|r| r.is_finite() && *r < 1.0));
            // θg4 = J⁻¹ is set, not fitted; a4 is close to the motor's own damping
            // (F2 + B2)/J = 3.47 /s.
            assert_eq!(p.hodnn.identifier.theta_g[3][0][0], 1.0 / 0.017);
            assert!((p.hodnn.identifier.a[3][0] - 0.059 / 0.017).abs() < 0.1);
            let m = simulate(
                &mut Plant::new(headline.clone()),
                &mut SampledController::new(p),
                40.0,
                0.0,
            );
            assert!(m.within(&BARS, 1.0), "seed {seed}: {m:?}");
        }
    }
}
