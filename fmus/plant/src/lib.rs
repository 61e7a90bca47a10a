//! The FlexibleJointPlant FMU: the [`Plant`] behind the variables declared in
//! `modelDescription/FlexibleJointPlant.xml` (the crates `plant-fmi2` and `plant-fmi3` export
//! it with the FMI 2.0 and FMI 3.0 functions). The get/set
//! binding is written from the declaration (`flexible_joint_plant_binding!`); what is left here
//! is what happens around it: the initial state follows the parameters until the FMU is
//! initialized, and a step is checked and taken.

use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md::flexible_joint_plant::DESCRIPTION;
use flexible_joint_fmu::{FmuModel, ModelFailure};
use flexible_joint_plant::{Plant, PlantParams};

flexible_joint_common::codec_struct! {
    #[derive(Clone)]
    pub struct PlantFmu {
        plant: Plant,
        /// Set when initialization mode is left; before it, changing a parameter re-applies the
        /// initial state so that the initial outputs are those of the new parameters.
        initialized: bool,
    }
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

    flexible_joint_fmu::flexible_joint_plant_binding!();

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), ModelFailure> {
        if let Err(e) = self.plant.params.validate() {
            return Err(ModelFailure::error(format!(
                "parameter '{}' = {}: {}",
                DESCRIPTION.parameter_name(e.parameter),
                e.value,
                e.reason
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
                "it would take more than {} RK4 substeps of solver.max_substep = {} s",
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
                self.plant.input[0],
                self.plant.input[1],
                t + h
            ))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexible_joint_fmu::md::flexible_joint_plant::vr;

    #[test]
    fn every_variable_is_bound_to_the_model_description() {
        flexible_joint_fmu::bindings_check::check_bindings::<PlantFmu>();
    }

    #[test]
    fn start_parameters_set_the_initial_outputs() {
        let mut m = PlantFmu::new();
        assert!(m.set_real(vr::INITIAL_THETA2, 0.5));
        assert_eq!(m.get_real(vr::THETA2), Some(0.5));
        m.exit_initialization(0.0).unwrap();
        assert_eq!(m.get_real(vr::THETA2), Some(0.5));
    }

    #[test]
    fn bad_parameters_are_refused_at_initialization_with_their_name() {
        let mut m = PlantFmu::new();
        assert!(m.set_real(vr::J_1, 0.0));
        let failure = m.exit_initialization(0.0).unwrap_err();
        assert!(failure.message.contains("'J[1]'"), "{}", failure.message);
    }

    #[test]
    fn every_field_the_validation_can_name_is_a_parameter() {
        // The fields PlantParams::validate refuses, each made invalid alone.
        type Spoil = fn(&mut PlantParams);
        let cases: [(&str, Spoil); 7] = [
            ("M.m22", |p| p.m22 = 0.0),
            ("M.m11_const", |p| p.m12_cos = 0.5),
            ("J[2]", |p| p.j[1] = 0.0),
            ("solver.max_substep", |p| p.max_substep = 0.0),
            ("noise.sample_period", |p| p.noise.sample_period = 0.0),
            ("payload.period", |p| p.payload.period = 0.0),
            ("payload.factor", |p| p.payload.factor = 0.0),
        ];
        for (name, spoil) in cases {
            let mut m = PlantFmu::new();
            spoil(&mut m.plant.params);
            let failure = m.exit_initialization(0.0).unwrap_err();
            assert!(
                failure.message.starts_with(&format!("parameter '{name}'")),
                "{name}: {}",
                failure.message
            );
        }
    }
}
