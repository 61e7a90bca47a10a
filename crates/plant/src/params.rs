//! Every number of eq. (1), the deadzone (2), the backlash (3) and Section IV.

use crate::actuator::{Backlash, Deadzone};
use crate::payload::PayloadSchedule;
use crate::State;

/// Every number of eq. (1), (2), (3) and Section IV; `paper()` gives the paper's values.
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
    pub deadzone_enabled: bool,
    pub deadzone: Deadzone,
    pub backlash_enabled: bool,
    pub backlash: Backlash,
    /// Gates all of d_a1..d_a4.
    pub disturbance_enabled: bool,
    /// d_a1 = d_a4 = [sin_gain·sin(θ1θ̇1), atan_gain·arctan(θ1θ̇2)] (Section IV: 0.01 and 1).
    pub disturbance_sin_gain: f64,
    pub disturbance_atan_gain: f64,
    /// d_a2 = d_a3 = noise_std·randn(2, 1) (Section IV: 0.001).
    pub noise_std: f64,
    /// The noise is drawn once per period and held (the paper's 1 ms sampling period).
    pub noise_sample_period: f64,
    pub noise_seed: i64,
    pub payload: PayloadSchedule,
    /// x̄4(0).
    pub initial_state: State,
    /// T(0), the backlash output at the start.
    pub initial_backlash_output: [f64; 2],
    /// The longest internal RK4 step.
    pub max_substep: f64,
}

impl PlantParams {
    /// Section IV exactly.
    pub fn paper() -> Self {
        PlantParams {
            m11_const: 0.201,
            m11_cos: 0.06,
            m12_const: 0.0266,
            m12_cos: 0.03,
            m22: 0.0266,
            v_coeff: 0.03,
            k1: [0.4, 0.4],
            k2: [0.075, 0.075],
            j: [0.017, 0.014],
            b1: [0.016, 0.016],
            b2: [0.003, 0.003],
            f1: [0.02, 0.02],
            f2: [0.056, 0.056],
            deadzone_enabled: true,
            deadzone: Deadzone::PAPER,
            backlash_enabled: true,
            backlash: Backlash::PAPER,
            disturbance_enabled: true,
            disturbance_sin_gain: 0.01,
            disturbance_atan_gain: 1.0,
            noise_std: 0.001,
            noise_sample_period: 0.001,
            noise_seed: 1,
            payload: PayloadSchedule::PAPER,
            initial_state: State::zeros(),
            initial_backlash_output: [0.0, 0.0],
            max_substep: 0.001,
        }
    }

    /// The conservative plant: no friction, no damping, no disturbances, no payload changes.
    pub fn conservative() -> Self {
        PlantParams {
            b1: [0.0; 2],
            b2: [0.0; 2],
            f1: [0.0; 2],
            f2: [0.0; 2],
            disturbance_enabled: false,
            payload: PayloadSchedule {
                enabled: false,
                ..PayloadSchedule::PAPER
            },
            ..Self::paper()
        }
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
                "M22",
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
                    "M11_const",
                    self.m11_const,
                    "M(theta2) is not positive definite for every theta2",
                );
            }
        }
        for (name, v) in [("J_1", self.j[0]), ("J_2", self.j[1])] {
            if v <= 0.0 {
                return err(name, v, "motor inertia must be positive");
            }
        }
        if self.max_substep <= 0.0 {
            return err("max_substep", self.max_substep, "must be positive");
        }
        if self.noise_sample_period <= 0.0 {
            return err(
                "noise_sample_period",
                self.noise_sample_period,
                "must be positive",
            );
        }
        if self.payload.count > 1 && self.payload.period <= 0.0 {
            return err(
                "payload_period",
                self.payload.period,
                "must be positive when payload_count > 1",
            );
        }
        if self.payload.factor <= 0.0 {
            return err("payload_factor", self.payload.factor, "must be positive");
        }
        Ok(())
    }
}

/// A parameter set that eq. (1) cannot run with.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    /// The FMU variable name of the offending parameter.
    pub parameter: &'static str,
    pub value: f64,
    pub reason: &'static str,
}

flexible_joint_common::impl_codec!(PlantParams {
    m11_const,
    m11_cos,
    m12_const,
    m12_cos,
    m22,
    v_coeff,
    k1,
    k2,
    j,
    b1,
    b2,
    f1,
    f2,
    deadzone_enabled,
    deadzone,
    backlash_enabled,
    backlash,
    disturbance_enabled,
    disturbance_sin_gain,
    disturbance_atan_gain,
    noise_std,
    noise_sample_period,
    noise_seed,
    payload,
    initial_state,
    initial_backlash_output,
    max_substep
});

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validate_rejects_an_indefinite_inertia() {
        let mut p = PlantParams::paper();
        assert!(p.validate().is_ok());
        p.m12_cos = 0.2;
        assert_eq!(p.validate().unwrap_err().parameter, "M11_const");
        let mut p = PlantParams::paper();
        p.j[1] = 0.0;
        assert_eq!(p.validate().unwrap_err().parameter, "J_2");
    }
}
