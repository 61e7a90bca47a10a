//! Every number of eq. (1), the deadzone (2), the backlash (3) and Section IV.

use crate::actuator::{Backlash, Deadzone};
use crate::noise::NoiseParams;
use crate::payload::PayloadSchedule;

flexible_joint_common::codec_struct! {
    /// The disturbances d_a1..d_a4 of Section IV: d_a1 = d_a4 = [sin_gain·sin(θ1θ̇1),
    /// atan_gain·arctan(θ1θ̇2)] and the white noise d_a2, d_a3 of [`NoiseParams`].
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Disturbance {
        /// Gates all of d_a1..d_a4.
        pub enabled: bool,
        /// Section IV: 0.01 and 1.
        pub sin_gain: f64,
        pub atan_gain: f64,
    }
}

flexible_joint_common::codec_struct! {
    /// Every number of eq. (1), (2), (3) and Section IV; [`PlantParams::paper`] (written from the
    /// declaration's start values) gives the paper's values.
    #[derive(Debug, Clone, PartialEq)]
    pub struct PlantParams {
        /// M11 = m11_const + m11_cos·cos θ2 (Section IV: 0.201 + 0.06 cos θ2), kg·m².
        pub m11_const: f64,
        pub m11_cos: f64,
        /// M12 = M21 = m12_const + m12_cos·cos θ2 (Section IV: 0.0266 + 0.03 cos θ2).
        pub m12_const: f64,
        pub m12_cos: f64,
        /// M22 (Section IV: 0.0266).
        pub m22: f64,
        /// V = v·[[0, −(2θ̇1 + θ̇2) sin θ2], [θ̇1 sin θ2, 0]] (Section IV: v = 0.03).
        pub v_coeff: f64,
        /// diag(K1) = [k5, k6] (Section IV: 0.4 I).
        pub k1: [f64; 2],
        /// diag(K2) = [k5/r, k6/r] (Section IV: 0.075 I).
        pub k2: [f64; 2],
        /// diag(J) (Section IV: diag(0.017, 0.014)).
        pub j: [f64; 2],
        /// diag(B1) = [c5, c6] (Section IV: 0.016 I).
        pub b1: [f64; 2],
        /// diag(B2) = [c5/r, c6/r] (Section IV: 0.003 I).
        pub b2: [f64; 2],
        /// F1(x2) = diag(f1)·x2 (Section IV: 0.02).
        pub f1: [f64; 2],
        /// F2(x4) = diag(f2)·x4 (Section IV: 0.056; the θ̇3 of Section II is read as θ̇5).
        pub f2: [f64; 2],
        pub deadzone: Deadzone,
        pub backlash: Backlash,
        pub disturbance: Disturbance,
        pub noise: NoiseParams,
        pub payload: PayloadSchedule,
        /// x̄4(0): [θ1, θ2, θ̇1, θ̇2, θ5, θ6, θ̇5, θ̇6].
        pub initial_state: [f64; 8],
        /// T(0), the backlash output at the start.
        pub initial_backlash_output: [f64; 2],
        /// The longest internal RK4 step.
        pub max_substep: f64,
    }
}

impl PlantParams {
    /// Section IV exactly: the start values of modelDescription/FlexibleJointPlant.xml.
    #[allow(clippy::unnecessary_fallible_conversions, clippy::useless_conversion)]
    pub fn paper() -> Self {
        include!(concat!(env!("OUT_DIR"), "/paper.rs"))
    }

    /// The conservative plant: no friction, no damping, no disturbances, no payload changes.
    pub fn conservative() -> Self {
        let mut p = Self::paper();
        p.b1 = [0.0; 2];
        p.b2 = [0.0; 2];
        p.f1 = [0.0; 2];
        p.f2 = [0.0; 2];
        p.disturbance.enabled = false;
        p.payload.enabled = false;
        p
    }

    /// Checks what eq. (1) needs to be well posed: M(θ2) positive definite for every θ2, J > 0,
    /// positive step and noise periods, a payload period when there are several windows.
    pub fn validate(&self) -> Result<(), ParamError> {
        let err = |parameter: &'static str, value: f64, reason: &'static str| {
            Err(ParamError {
                parameter,
                value,
                reason,
            })
        };
        if self.m22 <= 0.0 {
            return err(
                "m22",
                self.m22,
                "M22 must be positive (M must be positive definite)",
            );
        }
        // det M(c) with c = cos θ2 is concave in c, so it is smallest at c = ±1.
        for c in [-1.0, 1.0] {
            let m11 = self.m11_const + self.m11_cos * c;
            let m12 = self.m12_const + self.m12_cos * c;
            if m11 <= 0.0 || m11 * self.m22 - m12 * m12 <= 0.0 {
                return err(
                    "m11_const",
                    self.m11_const,
                    "M(theta2) is not positive definite for every theta2",
                );
            }
        }
        for (name, v) in [("j[0]", self.j[0]), ("j[1]", self.j[1])] {
            if v <= 0.0 {
                return err(name, v, "motor inertia must be positive");
            }
        }
        if self.max_substep <= 0.0 {
            return err("max_substep", self.max_substep, "must be positive");
        }
        if self.noise.sample_period <= 0.0 {
            return err(
                "noise.sample_period",
                self.noise.sample_period,
                "must be positive",
            );
        }
        if self.payload.count > 1 && self.payload.period <= 0.0 {
            return err(
                "payload.period",
                self.payload.period,
                "must be positive when there is more than one payload window",
            );
        }
        if self.payload.factor <= 0.0 {
            return err("payload.factor", self.payload.factor, "must be positive");
        }
        Ok(())
    }
}

/// A parameter set that eq. (1) cannot run with.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    /// The offending field of [`PlantParams`] (`j[0]`, `noise.sample_period`).
    pub parameter: &'static str,
    pub value: f64,
    pub reason: &'static str,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validate_rejects_an_indefinite_inertia() {
        let mut p = PlantParams::paper();
        assert!(p.validate().is_ok());
        p.m12_cos = 0.2;
        assert_eq!(p.validate().unwrap_err().parameter, "m11_const");
        let mut p = PlantParams::paper();
        p.j[1] = 0.0;
        assert_eq!(p.validate().unwrap_err().parameter, "j[1]");
    }
}
