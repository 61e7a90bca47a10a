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
//! The default configuration's start values are [`default_fit`] of the default configuration,
//! bit for bit: `cargo run --release --example fit_weights -- --write` writes them into
//! modelDescription/FlexibleJointController.xml, and a test checks that they are what it gives.
//! So the default controller knows the nominal plant at t = 0 (Section IV's constants, payload
//! ×1.3): θg4 = J⁻¹ exactly, a2o, a4o and θg2 by least squares.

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
/// ×1.3 from 4000 sample states of seed 7, θh2 = θh4 = 0 (docs/paper-notes.md, D2, D3).
pub fn default_fit(p: &mut HodnnParams) -> FitReport {
    fit(p, &PlantParams::paper(), 4000, 7, 1.3, false)
}

/// Fits `p` to the plant `plant` at payload factor `payload` from `n` sample states drawn with
/// `seed`; with `fit_h` false, θh2 = θh4 = 0 (the paper's initial values) and only a2o, θg2,
/// a4o are fitted (θg4 = J⁻¹).
pub fn fit(
    p: &mut HodnnParams,
    plant: &PlantParams,
    n: usize,
    seed: u64,
    payload: f64,
    fit_h: bool,
) -> FitReport {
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
    fn the_default_weights_are_the_fit_bit_for_bit() {
        let committed = ControllerParams::default_configuration();
        let mut fitted = committed.clone();
        let report = default_fit(&mut fitted.hodnn);
        assert_eq!(
            fitted.hodnn.identifier, committed.hodnn.identifier,
            "modelDescription/FlexibleJointController.xml is not the fit: \
             cargo run --release --example fit_weights -- --write"
        );
        assert!(report.relative_residual.iter().all(|r| *r < 1.0));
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
