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
//! With the spring deflection (D21) and the regressors periodic in θ2 (D22), the default
//! since issue 19: row 2 fits a2o, ĝ2's weights θg2, θg2c, θg2cc on the deflection with the
//! spring's damping (β = B1/K1, γ = (B1 + F1)/K1 set from eq. (1)) and the Coriolis weights θv;
//! row 4 fits a4o, k4o, b4o; the states cover a whole turn of θ2 (θ1 does not enter), link rates
//! ±3 rad/s, deflections ±4 rad, motor rates within ±6 rad/s of the link rates.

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

/// Fits `p` to the plant `plant` at payload factor `payload` from `n` sample states drawn with
/// `seed`; with `fit_h` false, θh2 = θh4 = 0 (the paper's initial values) and only a2o, θg2,
/// a4o are fitted. With the spring deflection (D21) or the regressors periodic in θ2 (D22) of
/// `p.identifier` it fits that structure (`fit_structured`): the default configuration's
/// weights are `fit(&mut default, &PlantParams::paper(), 4000, 7, 1.49, false)`, bit for bit
/// (test `the_default_weights_are_the_fit_of_the_default_structure_bit_for_bit`). With the
/// Section IV regressors, the weights before issue 19 came from `fit(.., 4000, 7, 1.3, false)`
/// with the sample states of the fit's first generator (docs/paper-notes.md, D2).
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
    // As in the study that chose these numbers: the deterministic sin term of d_a1, d_a4 is in
    // the fitted plant, the arctan term and the white noise are not.
    let mut nominal = plant.clone();
    nominal.disturbance.atan_gain = 0.0;
    let model = Plant::new(nominal);
    let mut rng = SplitMix64::new(seed);
    let mut xs = Vec::with_capacity(n);
    for _ in 0..n {
        let mut x = [0.0; 8];
        for o in 0..2 {
            x[o] = 3.2 * (rng.uniform() - 0.5);
            x[2 + o] = 5.0 * (rng.uniform() - 0.5);
            x[4 + o] = x[o] + 8.0 * (rng.uniform() - 0.5);
            x[6 + o] = 12.0 * (rng.uniform() - 0.5);
        }
        xs.push(x);
    }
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
        let w2 = solve_ridge(&a2, &b2, 1e-10);
        let w4 = solve_ridge(&a4, &b4, 1e-10);
        rel[o] = (&a2 * &w2 - &b2).norm() / b2.norm();
        rel[2 + o] = (&a4 * &w4 - &b4).norm() / b4.norm();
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
            let c = x[1].cos();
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
                let v = Identifier::coriolis(x[1].sin(), x[2], x[3]);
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
        let w2 = solve_ridge(&a2, &b2, 1e-10);
        let w4 = solve_ridge(&a4, &b4, 1e-10);
        rel[o] = (&a2 * &w2 - &b2).norm() / b2.norm();
        rel[2 + o] = (&a4 * &w4 - &b4).norm() / b4.norm();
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
    fn the_default_weights_are_the_fit_of_the_default_structure_bit_for_bit() {
        // The committed start values of the identifier (modelDescription/
        // FlexibleJointController.xml) are what this fit gives for the default's structure (the
        // spring deflection, D21, and the regressors periodic in θ2, D22) with the Section IV
        // plant, 4000 states of seed 7 and M, V ×1.49.
        let d = ControllerParams::default_configuration();
        assert!(d.hodnn.identifier.spring_deflection && d.hodnn.identifier.periodic_regressors);
        let mut p = d.hodnn.clone();
        // Start the fit from other weights: it must write every weight it owns.
        p.identifier.theta_g[1] = [[1.0; 2]; 2];
        p.identifier.theta_g2c = [[1.0; 2]; 2];
        p.identifier.theta_v = [[1.0; 3]; 2];
        p.identifier.k4 = [1.0; 2];
        fit(&mut p, &PlantParams::paper(), 4000, 7, 1.49, false);
        assert_eq!(p.identifier, d.hodnn.identifier);
        // Another payload gives other weights: the comparison can fail.
        let mut q = d.hodnn.clone();
        fit(&mut q, &PlantParams::paper(), 4000, 7, 1.3, false);
        assert_ne!(q.identifier, d.hodnn.identifier);
    }

    #[test]
    fn refits_from_other_sample_sets_control_as_well_as_the_default_weights() {
        // The default weights came from this fit with the sample states of its first version
        // (xorshift64*, seed 7); the fit now draws them with the project's generator. The
        // weights move with the sample set (a21 by up to a third), but every fit is a working
        // controller: the Fig. 3 headline within the bars of docs/paper-notes.md.
        let mut headline = PlantParams::paper();
        headline.disturbance.atan_gain = 0.01;
        for seed in [7, 1, 2] {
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
                2.0,
            );
            assert!(m.within(&BARS, 1.0), "seed {seed}: {m:?}");
        }
    }
}
