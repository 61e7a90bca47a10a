//! The FlexibleJointPlant FMU: the [`Plant`] behind the variables of
//! `modelDescription/FlexibleJointPlant.xml`, and the FMI functions of its library.

use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md::flexible_joint_plant::{vr, DESCRIPTION};
use flexible_joint_fmu::{FmuModel, ModelFailure};
use flexible_joint_plant::{Plant, PlantParams};

flexible_joint_fmu::export_fmi2!(PlantFmu);

#[derive(Clone)]
pub struct PlantFmu {
    plant: Plant,
    /// Set by fmi2ExitInitializationMode; before it, changing a parameter re-applies the
    /// initial state so that the initial outputs are those of the new parameters.
    initialized: bool,
}

flexible_joint_common::impl_codec!(PlantFmu { plant, initialized });

/// The Real parameters, by value reference.
fn real_parameter(p: &mut PlantParams, vr: u32) -> Option<&mut f64> {
    Some(match vr {
        vr::M11_CONST => &mut p.m11_const,
        vr::M11_COS => &mut p.m11_cos,
        vr::M12_CONST => &mut p.m12_const,
        vr::M12_COS => &mut p.m12_cos,
        vr::M22 => &mut p.m22,
        vr::V_COEFF => &mut p.v_coeff,
        vr::K1_1 => &mut p.k1[0],
        vr::K1_2 => &mut p.k1[1],
        vr::K2_1 => &mut p.k2[0],
        vr::K2_2 => &mut p.k2[1],
        vr::J_1 => &mut p.j[0],
        vr::J_2 => &mut p.j[1],
        vr::B1_1 => &mut p.b1[0],
        vr::B1_2 => &mut p.b1[1],
        vr::B2_1 => &mut p.b2[0],
        vr::B2_2 => &mut p.b2[1],
        vr::F1_1 => &mut p.f1[0],
        vr::F1_2 => &mut p.f1[1],
        vr::F2_1 => &mut p.f2[0],
        vr::F2_2 => &mut p.f2[1],
        vr::DEADZONE_D_MINUS => &mut p.deadzone.d_minus,
        vr::DEADZONE_D_PLUS => &mut p.deadzone.d_plus,
        vr::DEADZONE_M_MINUS => &mut p.deadzone.m_minus,
        vr::DEADZONE_M_PLUS => &mut p.deadzone.m_plus,
        vr::BACKLASH_D_MINUS => &mut p.backlash.d_minus,
        vr::BACKLASH_D_PLUS => &mut p.backlash.d_plus,
        vr::BACKLASH_M => &mut p.backlash.m,
        vr::DISTURBANCE_SIN_GAIN => &mut p.disturbance_sin_gain,
        vr::DISTURBANCE_ATAN_GAIN => &mut p.disturbance_atan_gain,
        vr::NOISE_STD => &mut p.noise_std,
        vr::NOISE_SAMPLE_PERIOD => &mut p.noise_sample_period,
        vr::PAYLOAD_FACTOR => &mut p.payload.factor,
        vr::PAYLOAD_FIRST_ON => &mut p.payload.first_on,
        vr::PAYLOAD_DURATION => &mut p.payload.duration,
        vr::PAYLOAD_PERIOD => &mut p.payload.period,
        vr::THETA1_START => &mut p.initial_state[0],
        vr::THETA2_START => &mut p.initial_state[1],
        vr::DTHETA1_START => &mut p.initial_state[2],
        vr::DTHETA2_START => &mut p.initial_state[3],
        vr::THETA5_START => &mut p.initial_state[4],
        vr::THETA6_START => &mut p.initial_state[5],
        vr::DTHETA5_START => &mut p.initial_state[6],
        vr::DTHETA6_START => &mut p.initial_state[7],
        vr::T1_START => &mut p.initial_backlash_output[0],
        vr::T2_START => &mut p.initial_backlash_output[1],
        vr::MAX_SUBSTEP => &mut p.max_substep,
        _ => return None,
    })
}

fn boolean_parameter(p: &mut PlantParams, vr: u32) -> Option<&mut bool> {
    Some(match vr {
        vr::DEADZONE_ENABLED => &mut p.deadzone_enabled,
        vr::BACKLASH_ENABLED => &mut p.backlash_enabled,
        vr::DISTURBANCE_ENABLED => &mut p.disturbance_enabled,
        vr::PAYLOAD_ENABLED => &mut p.payload.enabled,
        _ => return None,
    })
}

impl PlantFmu {
    fn parameters_changed(&mut self) {
        if !self.initialized {
            let t = self.plant.time();
            self.plant.initialize(t);
        }
    }
}

impl FmuModel for PlantFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        PlantFmu {
            plant: Plant::new(PlantParams::paper()),
            initialized: false,
        }
    }

    fn get_real(&mut self, vr: u32) -> Option<f64> {
        let x = self.plant.state();
        Some(match vr {
            vr::U1 => self.plant.input()[0],
            vr::U2 => self.plant.input()[1],
            vr::THETA1 => x[0],
            vr::THETA2 => x[1],
            vr::DTHETA1 => x[2],
            vr::DTHETA2 => x[3],
            vr::THETA5 => x[4],
            vr::THETA6 => x[5],
            vr::DTHETA5 => x[6],
            vr::DTHETA6 => x[7],
            vr::TAU1 => self.plant.deadzone_output()[0],
            vr::TAU2 => self.plant.deadzone_output()[1],
            vr::T1 => self.plant.backlash_output()[0],
            vr::T2 => self.plant.backlash_output()[1],
            vr::F21 => self.plant.f2()[0],
            vr::F22 => self.plant.f2()[1],
            vr::PAYLOAD_SCALE => self.plant.payload_scale(),
            _ => return real_parameter(&mut self.plant.params, vr).map(|v| *v),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> bool {
        match vr {
            vr::U1 => {
                let u = self.plant.input();
                self.plant.set_input([value, u[1]]);
                true
            }
            vr::U2 => {
                let u = self.plant.input();
                self.plant.set_input([u[0], value]);
                true
            }
            _ => match real_parameter(&mut self.plant.params, vr) {
                Some(slot) => {
                    *slot = value;
                    self.parameters_changed();
                    true
                }
                None => false,
            },
        }
    }

    fn get_integer(&mut self, vr: u32) -> Option<i32> {
        let p = &self.plant.params;
        match vr {
            vr::PAYLOAD_COUNT => Some(p.payload.count),
            vr::NOISE_SEED => i32::try_from(p.noise_seed).ok(),
            _ => None,
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> bool {
        let p = &mut self.plant.params;
        match vr {
            vr::PAYLOAD_COUNT => p.payload.count = value,
            vr::NOISE_SEED => p.noise_seed = value as i64,
            _ => return false,
        }
        self.parameters_changed();
        true
    }

    fn get_boolean(&mut self, vr: u32) -> Option<bool> {
        boolean_parameter(&mut self.plant.params, vr).map(|b| *b)
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> bool {
        match boolean_parameter(&mut self.plant.params, vr) {
            Some(slot) => {
                *slot = value;
                self.parameters_changed();
                true
            }
            None => false,
        }
    }

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), ModelFailure> {
        if let Err(e) = self.plant.params.validate() {
            return Err(ModelFailure::error(format!(
                "parameter '{}' = {}: {}",
                e.parameter, e.value, e.reason
            )));
        }
        self.plant.initialize(start_time);
        self.initialized = true;
        Ok(())
    }

    fn check_step(&self, h: f64) -> Result<(), String> {
        match self.plant.substeps(h) {
            Some(_) => Ok(()),
            None => Err(format!(
                "it would take more than {} RK4 substeps of max_substep = {} s",
                Plant::MAX_SUBSTEPS,
                self.plant.params.max_substep
            )),
        }
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelFailure> {
        self.plant.set_time(t);
        self.plant.step(h).map_err(|f| {
            ModelFailure::discard(format!(
                "state '{}' became non-finite at t = {} (inputs u1 = {}, u2 = {}); the step to t = {} was not taken",
                f.state_name(),
                f.time,
                self.plant.input()[0],
                self.plant.input()[1],
                t + h
            ))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variable_is_bound_to_the_model_description() {
        flexible_joint_fmu::bindings_check::check_bindings::<PlantFmu>();
    }

    #[test]
    fn start_parameters_set_the_initial_outputs() {
        let mut m = PlantFmu::new();
        assert!(m.set_real(vr::THETA2_START, 0.5));
        assert_eq!(m.get_real(vr::THETA2), Some(0.5));
        m.exit_initialization(0.0).unwrap();
        assert_eq!(m.get_real(vr::THETA2), Some(0.5));
    }

    #[test]
    fn bad_parameters_are_refused_at_initialization_with_their_name() {
        let mut m = PlantFmu::new();
        assert!(m.set_real(vr::J_1, 0.0));
        let failure = m.exit_initialization(0.0).unwrap_err();
        assert!(failure.message.contains("'J_1'"), "{}", failure.message);
    }
}
