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
/// a4o are fitted. The default configuration came from `fit(&mut p, &paper plant, 4000, 7,
/// 1.3, false)` with the sample states of the fit's first generator (docs/paper-notes.md, D2).
pub fn fit(
    p: &mut HodnnParams,
    plant: &PlantParams,
    n: usize,
    seed: u64,
    payload: f64,
    fit_h: bool,
) -> FitReport {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closed_loop::{simulate, BARS};
    use flexible_joint_controller::{ControllerParams, SampledController};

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
