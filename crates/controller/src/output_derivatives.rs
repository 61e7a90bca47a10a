//! The output-derivative map Ĥ of eq. (6) and its Jacobian ∂Ĥ/∂x̂, through which the
//! observer (7) corrects its state: per joint, ζ = [y, ẏ, ÿ, y⃛] of the identifier model's
//! trajectory through x̂ with u held, computed exactly from the trajectory jets; the Jacobian
//! analytic (or by central differences, the cross-check), solved by its blocks.

#![allow(clippy::needless_range_loop)] // the index loops mirror the paper's subscripts

use crate::hodnn::{Mat8, Vec8};
use crate::identifier::Identifier;
use nalgebra::{Matrix2, Matrix4, Vector2, Vector4};

impl Identifier {
    /// Output-derivative map Ĥ of (6): per joint [ζ, ζ̇, ζ̈, ζ⃛] for fixed u, ordered
    /// [ζ1, ζ̇1, ζ̈1, ζ⃛1, ζ2, ζ̇2, ζ̈2, ζ⃛2] (exact, from the trajectory jets).
    pub fn output_derivative_map(&self, x: &Vec8, u: &Vector2<f64>) -> Vec8 {
        // Orders 0..3 are all Ĥ needs: jets of 4 coefficients (cheaper than the 5 of the
        // virtual controls).
        let xj = self.trajectory_jets(x, &self.logistic_inputs(x), u);
        let mut z = Vec8::zeros();
        for o in 0..2 {
            z[4 * o] = xj[o].c[0];
            z[4 * o + 1] = xj[o].c[1];
            z[4 * o + 2] = 2.0 * xj[o].c[2];
            z[4 * o + 3] = 6.0 * xj[o].c[3];
        }
        z
    }
    /// Jacobian ∂Ĥ/∂x̂ of the observer (7): analytic ([`Identifier::output_derivative_jacobian`])
    /// when `step` is 0, central differences of the exact map with that step otherwise.
    pub fn observer_jacobian(&self, x: &Vec8, u: &Vector2<f64>, step: f64) -> Mat8 {
        if step > 0.0 {
            self.output_derivative_jacobian_fd(x, u, step)
        } else {
            self.output_derivative_jacobian(x, u)
        }
    }
    /// Jacobian ∂Ĥ/∂x̂ of the output-derivative map (6), analytic, for any weights.
    ///
    /// With F the model flow (5) (u held), per joint o: ζ = x1o, ζ̇ = F1o,
    /// ζ̈ = −a1o ζ̇ + Σp θg1op F2p and ζ⃛ = −a1o ζ̈ + Σp θg1op Ḟ2p, Ḟ2p = ∇F2p·F (ĝ1 and ĝ3
    /// are constant, f̂1 and f̂3 linear, so the kinematic rows are exact). The rows then need
    /// the flow's Jacobian A = ∂F/∂x and ∂Ḟ2p/∂x = (∇²F2p) F + Aᵀ ∇F2p, whose Hessian has the
    /// few entries of the Section IV regressor z_h2 and of ĝ2 = θg2·z2, with z_j = s(x_j/κ):
    /// z' = s(1 − s)/κ, z'' = s(1 − s)(1 − 2s)/κ².
    pub fn output_derivative_jacobian(&self, x: &Vec8, u: &Vector2<f64>) -> Mat8 {
        self.output_derivative_jacobian_at(x, self.logistic_inputs(x), u)
    }
    /// [`Identifier::output_derivative_jacobian`] with the logistic inputs z = s(x/κ) already
    /// computed.
    pub(crate) fn output_derivative_jacobian_at(
        &self,
        x: &Vec8,
        z: [f64; 8],
        u: &Vector2<f64>,
    ) -> Mat8 {
        if self.spring_deflection || self.periodic_regressors {
            return self.structured_jacobian(x, z, u);
        }
        let mut dz = [0.0; 8];
        let mut ddz = [0.0; 8];
        for j in 0..8 {
            let inv = 1.0 / self.kappa[j / 2];
            let slope = z[j] * (1.0 - z[j]);
            dz[j] = slope * inv;
            ddz[j] = slope * (1.0 - 2.0 * z[j]) * inv * inv;
        }
        let flow = self.flow_at(x, z, u);
        // A = ∂F/∂x.
        let mut a = self.linear_rows();
        for o in 0..2 {
            // F4o = −a4o x4o + θh4oᵀ [z_o, z_(2+o), z_(4+o), z_(6+o)] + θg4 u
            a[(6 + o, 6 + o)] = -self.a[3][o];
            for k in 0..4 {
                let j = 2 * k + o;
                a[(6 + o, j)] += self.theta_h4[o][k] * dz[j];
            }
            // F2o = −a2o x2o + θh2oᵀ [z1, z2, z3, z4, z3z4, z3², z4², z7, z8] + z2 θg2o x3
            let w = &self.theta_h2[o];
            let tg = self.theta_g[1][o];
            let g_x3 = tg[0] * x[4] + tg[1] * x[5];
            a[(2 + o, 0)] = w[0] * dz[0];
            a[(2 + o, 1)] = (w[1] + g_x3) * dz[1];
            a[(2 + o, 2)] = (w[2] + w[4] * z[3] + 2.0 * w[5] * z[2]) * dz[2];
            a[(2 + o, 3)] = (w[3] + w[4] * z[2] + 2.0 * w[6] * z[3]) * dz[3];
            a[(2 + o, 2 + o)] -= self.a[1][o];
            a[(2 + o, 4)] = z[1] * tg[0];
            a[(2 + o, 5)] = z[1] * tg[1];
            a[(2 + o, 6)] = w[7] * dz[6];
            a[(2 + o, 7)] = w[8] * dz[7];
        }
        // ∂Ḟ2p/∂x = (∇²F2p) F + Aᵀ ∇F2p.
        let mut d_f2_dot = [Vec8::zeros(); 2];
        for p in 0..2 {
            let w = &self.theta_h2[p];
            let tg = self.theta_g[1][p];
            let g_x3 = tg[0] * x[4] + tg[1] * x[5];
            let mut hess = Mat8::zeros();
            hess[(0, 0)] = w[0] * ddz[0];
            hess[(1, 1)] = (w[1] + g_x3) * ddz[1];
            hess[(1, 4)] = dz[1] * tg[0];
            hess[(1, 5)] = dz[1] * tg[1];
            hess[(4, 1)] = hess[(1, 4)];
            hess[(5, 1)] = hess[(1, 5)];
            hess[(2, 2)] =
                (w[2] + w[4] * z[3] + 2.0 * w[5] * z[2]) * ddz[2] + 2.0 * w[5] * dz[2] * dz[2];
            hess[(3, 3)] =
                (w[3] + w[4] * z[2] + 2.0 * w[6] * z[3]) * ddz[3] + 2.0 * w[6] * dz[3] * dz[3];
            hess[(2, 3)] = w[4] * dz[2] * dz[3];
            hess[(3, 2)] = hess[(2, 3)];
            hess[(6, 6)] = w[7] * ddz[6];
            hess[(7, 7)] = w[8] * ddz[7];
            d_f2_dot[p] = hess * flow + a.tr_mul(&a.row(2 + p).transpose());
        }
        self.jacobian_rows(&a, &d_f2_dot)
    }
    /// A = ∂F/∂x with the rows of the linear links of the chain filled in (F1o = −a1o x1o +
    /// θh1o + ĝ1 x2, F3o = −a3o x3o + θh3o + ĝ3 x4), rows 2, 3, 6, 7 zero.
    fn linear_rows(&self) -> Mat8 {
        let mut a = Mat8::zeros();
        for o in 0..2 {
            a[(o, o)] = -self.a[0][o];
            a[(4 + o, 4 + o)] = -self.a[2][o];
            for p in 0..2 {
                a[(o, 2 + p)] = self.theta_g[0][o][p];
                a[(4 + o, 6 + p)] = self.theta_g[2][o][p];
            }
        }
        a
    }
    /// The rows of ∂Ĥ/∂x̂ for each output o (ζ, F1, −a1 ζ̇ + ĝ1 F2, −a1 ζ̈ + ĝ1 Ḟ2) from
    /// A = ∂F/∂x and ∂Ḟ2p/∂x, whichever model F is.
    fn jacobian_rows(&self, a: &Mat8, d_f2_dot: &[Vec8; 2]) -> Mat8 {
        let mut j = Mat8::zeros();
        for o in 0..2 {
            let a1 = self.a[0][o];
            let g1 = self.theta_g[0][o];
            let r1 = a.row(o).transpose();
            let r2 = r1 * -a1 + a.row(2).transpose() * g1[0] + a.row(3).transpose() * g1[1];
            let r3 = r2 * -a1 + d_f2_dot[0] * g1[0] + d_f2_dot[1] * g1[1];
            j[(4 * o, o)] = 1.0;
            j.set_row(4 * o + 1, &r1.transpose());
            j.set_row(4 * o + 2, &r2.transpose());
            j.set_row(4 * o + 3, &r3.transpose());
        }
        j
    }
    /// [`Identifier::output_derivative_jacobian`] for the spring deflection (D21) and the
    /// regressors periodic in θ2 (D22): the same rows (ζ, F1, −a1 ζ̇ + ĝ1 F2, −a1 ζ̈ + ĝ1 Ḟ2), with
    /// ∇F2 and the Hessian of F2 of that model: F2o = −a2o x2o + θh2oᵀ z_h2 + θv_oᵀ cor +
    /// Σp ĝ2op(θ2) v_p, v = (x3 − x1) + β∘x4 − γ∘x2 (or v = x3 without the deflection).
    fn structured_jacobian(&self, x: &Vec8, z: [f64; 8], u: &Vector2<f64>) -> Mat8 {
        let periodic = self.periodic_regressors;
        let spring = self.spring_deflection;
        // First and second derivatives of each input z_j with respect to the state it depends
        // on, `dep[j]` (and, for the deflection inputs z5, z6, minus that of x1o).
        let mut dz = [0.0; 8];
        let mut ddz = [0.0; 8];
        let mut dep = [0, 1, 2, 3, 4, 5, 6, 7];
        for j in 0..8 {
            let inv = 1.0 / self.kappa[j / 2];
            let slope = z[j] * (1.0 - z[j]);
            dz[j] = slope * inv;
            ddz[j] = slope * (1.0 - 2.0 * z[j]) * inv * inv;
        }
        let (c, s) = if periodic {
            (2.0 * z[0] - 1.0, 2.0 * z[1] - 1.0)
        } else {
            (0.0, 0.0)
        };
        if periodic {
            // z1 = (1 + cos θ2)/2, z2 = (1 + sin θ2)/2, both of x12.
            dep[0] = 1;
            dz[0] = -0.5 * s;
            ddz[0] = -0.5 * c;
            dz[1] = 0.5 * c;
            ddz[1] = -0.5 * s;
        }
        let flow = self.flow_at(x, z, u);
        // ∂v_p/∂x.
        let mut dv = [[0.0; 8]; 2];
        for p in 0..2 {
            dv[p][4 + p] = 1.0;
            if spring {
                dv[p][p] = -1.0;
                dv[p][6 + p] = self.beta2[p];
                dv[p][2 + p] = -self.gamma2[p];
            }
        }
        let v = |p: usize| -> f64 { (0..8).map(|k| dv[p][k] * x[k]).sum::<f64>() };
        let vv = [v(0), v(1)];
        // ĝ2 and its first two derivatives in θ2.
        let t = &self.theta_g[1];
        let (g, dg, ddg) = if periodic {
            let (tc, tcc) = (&self.theta_g2c, &self.theta_g2cc);
            (
                Matrix2::from_fn(|o, p| t[o][p] + c * (tc[o][p] + c * tcc[o][p])),
                Matrix2::from_fn(|o, p| -s * (tc[o][p] + 2.0 * tcc[o][p] * c)),
                Matrix2::from_fn(|o, p| -c * tc[o][p] - 2.0 * tcc[o][p] * (c * c - s * s)),
            )
        } else {
            (
                Matrix2::from_fn(|o, p| t[o][p] * z[1]),
                Matrix2::from_fn(|o, p| t[o][p] * dz[1]),
                Matrix2::from_fn(|o, p| t[o][p] * ddz[1]),
            )
        };
        let (w1, w2) = (x[2], x[3]);
        let cor = [w1 * w1, w1 * w2, w2 * w2];
        let mut a = self.linear_rows();
        let mut hess = [Mat8::zeros(), Mat8::zeros()];
        for o in 0..2 {
            // F4o = −a4o x4o + θh4oᵀ [z_o, z_(2+o), z_(4+o), z_(6+o)] + k4o (x1o − x3o)
            //       + b4o x2o + (ĝ4 u)_o
            let w4 = &self.theta_h4[o];
            a[(6 + o, 6 + o)] -= self.a[3][o];
            a[(6 + o, dep[o])] += w4[0] * dz[o];
            a[(6 + o, 2 + o)] += w4[1] * dz[2 + o];
            a[(6 + o, 4 + o)] += w4[2] * dz[4 + o];
            if spring {
                a[(6 + o, o)] -= w4[2] * dz[4 + o];
                a[(6 + o, o)] += self.k4[o];
                a[(6 + o, 4 + o)] -= self.k4[o];
                a[(6 + o, 2 + o)] += self.b4[o];
            }
            a[(6 + o, 6 + o)] += w4[3] * dz[6 + o];
            // F2o: its gradient (row 2 + o of A) and its Hessian.
            let w = &self.theta_h2[o];
            let h = &mut hess[o];
            let r = 2 + o;
            a[(r, r)] -= self.a[1][o];
            a[(r, dep[0])] += w[0] * dz[0];
            h[(dep[0], dep[0])] += w[0] * ddz[0];
            a[(r, dep[1])] += w[1] * dz[1];
            h[(dep[1], dep[1])] += w[1] * ddz[1];
            let s3 = w[2] + w[4] * z[3] + 2.0 * w[5] * z[2];
            let s4 = w[3] + w[4] * z[2] + 2.0 * w[6] * z[3];
            a[(r, 2)] += s3 * dz[2];
            a[(r, 3)] += s4 * dz[3];
            h[(2, 2)] += s3 * ddz[2] + 2.0 * w[5] * dz[2] * dz[2];
            h[(3, 3)] += s4 * ddz[3] + 2.0 * w[6] * dz[3] * dz[3];
            h[(2, 3)] += w[4] * dz[2] * dz[3];
            h[(3, 2)] += w[4] * dz[2] * dz[3];
            a[(r, 6)] += w[7] * dz[6];
            a[(r, 7)] += w[8] * dz[7];
            h[(6, 6)] += w[7] * ddz[6];
            h[(7, 7)] += w[8] * ddz[7];
            if periodic {
                let tv = &self.theta_v[o];
                let q = tv[0] * cor[0] + tv[1] * cor[1] + tv[2] * cor[2];
                let d2 = 2.0 * tv[0] * w1 + tv[1] * w2;
                let d3 = tv[1] * w1 + 2.0 * tv[2] * w2;
                a[(r, 1)] += c * q;
                a[(r, 2)] += s * d2;
                a[(r, 3)] += s * d3;
                h[(1, 1)] -= s * q;
                h[(1, 2)] += c * d2;
                h[(2, 1)] += c * d2;
                h[(1, 3)] += c * d3;
                h[(3, 1)] += c * d3;
                h[(2, 2)] += 2.0 * s * tv[0];
                h[(3, 3)] += 2.0 * s * tv[2];
                h[(2, 3)] += s * tv[1];
                h[(3, 2)] += s * tv[1];
            }
            // Σp ĝ2op(θ2) v_p; ĝ2 depends on x12 only.
            for p in 0..2 {
                a[(r, 1)] += dg[(o, p)] * vv[p];
                h[(1, 1)] += ddg[(o, p)] * vv[p];
                for k in 0..8 {
                    a[(r, k)] += g[(o, p)] * dv[p][k];
                    let cross = dg[(o, p)] * dv[p][k];
                    h[(1, k)] += cross;
                    h[(k, 1)] += cross;
                }
            }
        }
        let mut d_f2_dot = [Vec8::zeros(); 2];
        for p in 0..2 {
            d_f2_dot[p] = hess[p] * flow + a.tr_mul(&a.row(2 + p).transpose());
        }
        self.jacobian_rows(&a, &d_f2_dot)
    }
    /// Jacobian ∂Ĥ/∂x̂ by central differences of the exact map, step hj (the cross-check of
    /// the analytic [`Identifier::output_derivative_jacobian`]).
    pub fn output_derivative_jacobian_fd(&self, x: &Vec8, u: &Vector2<f64>, hj: f64) -> Mat8 {
        let mut j = Mat8::zeros();
        for c in 0..8 {
            let mut xp = *x;
            let mut xm = *x;
            xp[c] += hj;
            xm[c] -= hj;
            let col = (self.output_derivative_map(&xp, u) - self.output_derivative_map(&xm, u))
                / (2.0 * hj);
            j.set_column(c, &col);
        }
        j
    }
}

/// Whether the rows of ζ are exactly unit rows and those of ζ̇ exactly free of x3, x4.
pub(crate) fn is_block_triangular(j: &Mat8) -> bool {
    (0..2).all(|o| {
        (0..8).all(|c| j[(4 * o, c)] == if c == o { 1.0 } else { 0.0 })
            && (4..8).all(|c| j[(4 * o + 1, c)] == 0.0)
    })
}

/// Solves [∂Ĥ/∂x̂] Δx = Δζ. The analytic Jacobian is block triangular: the rows of ζ are unit
/// rows (Δx1 = Δζ), the rows of ζ̇ involve x1, x2 only, leaving a 2×2 system for Δx2 and a
/// 4×4 one for Δx3, Δx4 (det J = det of the two blocks). Any other matrix (central
/// differences) goes through a full LU. None if singular.
pub(crate) fn solve_output_derivative_system(j: &Mat8, dz: &Vec8) -> Option<Vec8> {
    if !is_block_triangular(j) {
        return j.lu().solve(dz);
    }
    let mut dx = Vec8::zeros();
    dx[0] = dz[0];
    dx[1] = dz[4];
    let rate_rows = [1, 5];
    let m2 = Matrix2::from_fn(|r, c| j[(rate_rows[r], 2 + c)]);
    let rhs2 = Vector2::from_fn(|r, _| {
        let row = rate_rows[r];
        dz[row] - j[(row, 0)] * dx[0] - j[(row, 1)] * dx[1]
    });
    let dx2 = m2.try_inverse()? * rhs2;
    dx[2] = dx2[0];
    dx[3] = dx2[1];
    let upper_rows = [2, 3, 6, 7];
    let m4 = Matrix4::from_fn(|r, c| j[(upper_rows[r], 4 + c)]);
    let rhs4 = Vector4::from_fn(|r, _| {
        let row = upper_rows[r];
        dz[row] - (0..4).map(|c| j[(row, c)] * dx[c]).sum::<f64>()
    });
    let dx34 = m4.lu().solve(&rhs4)?;
    for k in 0..4 {
        dx[4 + k] = dx34[k];
    }
    Some(dx)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hodnn::test_support::{busy_identifier, linear_params, structured_identifier};
    use crate::hodnn::HodnnParams;

    #[test]
    fn output_derivative_map_of_a_linear_chain() {
        // y = x1, ẏ = x2, ÿ = ĝ2 x3, y⃛ = ĝ2 x4 for the linear model.
        let id = linear_params().identifier;
        let x = Vec8::from_column_slice(&[0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0.7, -0.8]);
        let h = id.output_derivative_map(&x, &Vector2::new(0.3, -0.1));
        let expected = [
            0.1,
            0.3,
            2.0 * -0.5,
            2.0 * 0.7,
            -0.2,
            0.4,
            3.0 * 0.6,
            3.0 * -0.8,
        ];
        for k in 0..8 {
            assert!(
                (h[k] - expected[k]).abs() < 1e-9,
                "entry {k}: {} vs {}",
                h[k],
                expected[k]
            );
        }
    }

    #[test]
    fn the_finite_difference_jacobian_of_h_is_accurate() {
        // Central differences of the exact (jet) map with step 1e-6, against a Richardson
        // extrapolation of steps 1e-3 and 5e-4 (error O(h^4) ~ 1e-12).
        let p = HodnnParams::recommended();
        let id = p.identifier.clone();
        let x = Vec8::from_column_slice(&[0.8, -0.4, 1.1, -0.7, 0.9, -0.2, 2.0, -1.5]);
        let u = Vector2::new(1.2, -0.6);
        let jac = id.output_derivative_jacobian_fd(&x, &u, 1e-6);
        let j1 = id.output_derivative_jacobian_fd(&x, &u, 1e-3);
        let j2 = id.output_derivative_jacobian_fd(&x, &u, 5e-4);
        let reference = (j2 * 4.0 - j1) / 3.0;
        let scale = reference.abs().max();
        let err = (jac - reference).abs().max() / scale;
        println!("relative error of the Jacobian of H^: {err:e}");
        assert!(err < 1e-8, "{err:e}");
        assert!(jac.determinant().abs() > 0.0);
    }

    #[test]
    fn the_block_solve_of_the_observer_correction_matches_a_full_lu() {
        let x = Vec8::from_column_slice(&[0.8, -0.4, 1.1, -0.7, 0.9, -0.2, 2.0, -1.5]);
        let u = Vector2::new(1.2, -0.6);
        let dz = Vec8::from_column_slice(&[1.0, -2.0, 3.0, 0.5, -0.25, 4.0, -1.0, 2.0]);
        for id in [busy_identifier(), HodnnParams::recommended().identifier] {
            let analytic = id.output_derivative_jacobian(&x, &u);
            let differences = id.output_derivative_jacobian_fd(&x, &u, 1e-5);
            assert!(is_block_triangular(&analytic));
            assert!(!is_block_triangular(&differences));
            for jac in [analytic, differences] {
                let ours = solve_output_derivative_system(&jac, &dz).expect("regular");
                let lu = jac.lu().solve(&dz).expect("regular");
                let err = (ours - lu).amax() / lu.amax();
                assert!(err < 1e-12, "{err:e}");
            }
        }
        // A singular block is refused, as the full matrix is singular.
        let mut singular = HodnnParams::paper().identifier;
        singular.theta_g[0] = [[1.0, 2.0], [0.5, 1.0]];
        let jac = singular.output_derivative_jacobian(&x, &u);
        assert!(solve_output_derivative_system(&jac, &dz).is_none());
    }

    #[test]
    fn the_analytic_jacobian_of_h_agrees_with_differences_of_the_jet_map() {
        // Richardson-extrapolated central differences of the exact jet map (error ~1e-12)
        // against the analytic Jacobian, at states on both sides of the logistic centres.
        let cases = [
            (HodnnParams::recommended().identifier, 1.0),
            (busy_identifier(), 1.0),
            (busy_identifier(), -1.7),
            (structured_identifier(true, true), 1.0),
            (structured_identifier(true, true), -1.7),
            (structured_identifier(true, false), 1.3),
            (structured_identifier(false, true), -0.6),
        ];
        for (id, sign) in cases {
            let x = Vec8::from_column_slice(&[0.8, -0.4, 1.1, -0.7, 0.9, -0.2, 2.0, -1.5]) * sign;
            let u = Vector2::new(1.2, -0.6);
            let analytic = id.output_derivative_jacobian(&x, &u);
            let j1 = id.output_derivative_jacobian_fd(&x, &u, 1e-3);
            let j2 = id.output_derivative_jacobian_fd(&x, &u, 5e-4);
            let reference = (j2 * 4.0 - j1) / 3.0;
            let err = (analytic - reference).abs().max() / reference.abs().max();
            println!("analytic vs differences, relative: {err:e}");
            assert!(err < 1e-9, "{err:e}\n{analytic}\n{reference}");
            // The step switch selects the method.
            assert_eq!(id.observer_jacobian(&x, &u, 0.0), analytic);
            assert_eq!(
                id.observer_jacobian(&x, &u, 1e-3),
                id.output_derivative_jacobian_fd(&x, &u, 1e-3)
            );
        }
    }
}
