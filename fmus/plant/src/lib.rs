//! The FlexibleJointPlant FMU: the [`Plant`] behind the variables declared in
//! `modelDescription/FlexibleJointPlant.xml` (the crates `plant-fmi2` and `plant-fmi3` export
//! it with the FMI 2.0 and FMI 3.0 functions, Co-Simulation and Model Exchange). The get/set
//! binding is written from the declaration (`flexible_joint_plant_binding!`); what is left here
//! is what happens around it: the initial state follows the parameters until the FMU is
//! initialized, a step is checked and taken (Co-Simulation), and the hybrid form of the plant
//! ([`Discrete`]) answers the calls of an importer's solver (Model Exchange).

use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md::flexible_joint_plant::{vr, DESCRIPTION};
use flexible_joint_fmu::{FmuModel, ModelFailure};
use flexible_joint_plant::{Discrete, Plant, PlantParams, State};

flexible_joint_common::codec_struct! {
    #[derive(Clone)]
    pub struct PlantFmu {
        plant: Plant,
        /// Set when initialization mode is left; before it, changing a parameter re-applies the
        /// initial state so that the initial outputs are those of the new parameters.
        initialized: bool,
        /// Model Exchange: the outputs are those of the hybrid form, its discrete states held.
        model_exchange: bool,
        /// Model Exchange: the discrete states since the last event.
        hybrid: Discrete,
    }
}

impl PlantFmu {
    fn parameters_changed(&mut self) {
        if !self.initialized {
            let t = self.plant.time();
            self.plant.initialize(t);
            self.hybrid = self.plant.discrete_now();
        }
    }

    /// The discrete states the hybrid outputs are computed with: those since the last event
    /// (Model Exchange), or those of the present time and input (Co-Simulation).
    fn discrete(&self) -> Discrete {
        if self.model_exchange {
            self.hybrid
        } else {
            self.plant.discrete_now()
        }
    }

    /// T1, T2: the backlash output for the present input.
    fn torque_output(&self) -> [f64; 2] {
        if self.model_exchange {
            self.plant.hybrid_torque(&self.hybrid)
        } else {
            self.plant.backlash_output()
        }
    }

    /// f21, f22: f2 of eq. (1) with the present payload factor.
    fn f2_output(&self) -> [f64; 2] {
        if self.model_exchange {
            self.plant.hybrid_f2(&self.hybrid)
        } else {
            self.plant.f2()
        }
    }

    /// payload_scale.
    fn payload_output(&self) -> f64 {
        if self.model_exchange {
            self.hybrid.scale
        } else {
            self.plant.payload_scale()
        }
    }

    /// der(theta1) … der(dtheta6).
    fn derivative_output(&self) -> State {
        self.plant.hybrid_derivative(&self.discrete())
    }

    /// The event indicators.
    fn indicator_output(&self) -> [f64; flexible_joint_plant::EVENT_INDICATORS] {
        self.plant.event_indicators(&self.discrete())
    }

    /// ∂unknown/∂known of the Jacobian `j` (`unknown` an output or a state derivative, `known` a
    /// state or an input, both checked by the FMI layer).
    fn partial(j: &flexible_joint_plant::Jacobian, unknown: u32, known: u32) -> f64 {
        let state = |vr: u32| DESCRIPTION.state_index(vr);
        let input = |vr: u32| [vr::U1, vr::U2].iter().position(|&u| u == vr);
        if let Some(i) = DESCRIPTION.derivatives.iter().position(|&d| d == unknown) {
            return match (state(known), input(known)) {
                (Some(k), _) => j.dx_dx[(i, k)],
                (_, Some(k)) => j.dx_du[(i, k)],
                _ => 0.0,
            };
        }
        if let Some(i) = state(unknown) {
            return if state(known) == Some(i) { 1.0 } else { 0.0 };
        }
        let joint = |pair: [u32; 2]| pair.iter().position(|&v| v == unknown);
        if let Some(i) = joint([vr::TAU1, vr::TAU2]) {
            return if input(known) == Some(i) {
                j.dtau_du[i]
            } else {
                0.0
            };
        }
        if let Some(i) = joint([vr::T1, vr::T2]) {
            return if input(known) == Some(i) {
                j.dtorque_du[i]
            } else {
                0.0
            };
        }
        if let Some(i) = joint([vr::F21, vr::F22]) {
            return state(known).map_or(0.0, |k| j.df2_dx[(i, k)]);
        }
        // payload_scale depends on neither.
        0.0
    }
}

impl FmuModel for PlantFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        let plant = Plant::new(PlantParams::paper());
        PlantFmu {
            hybrid: plant.discrete_now(),
            plant,
            initialized: false,
            model_exchange: false,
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
        self.hybrid = self.plant.discrete_now();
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

    fn use_model_exchange(&mut self) {
        self.model_exchange = true;
        self.hybrid = self.plant.discrete_now();
    }

    fn set_time(&mut self, t: f64) {
        self.plant.set_time(t);
        if !self.initialized {
            self.plant.initialize(t);
            self.hybrid = self.plant.discrete_now();
        }
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.plant.state().as_slice());
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.plant.set_state(State::from_column_slice(x));
    }

    fn state_derivatives(&mut self, dx: &mut [f64]) {
        dx.copy_from_slice(self.plant.hybrid_derivative(&self.hybrid).as_slice());
    }

    fn event_indicators(&mut self, z: &mut [f64]) {
        z.copy_from_slice(&self.plant.event_indicators(&self.hybrid));
    }

    fn update_discrete_states(&mut self) -> Option<f64> {
        self.plant.event_update(&mut self.hybrid)
    }

    fn enter_continuous_time(&mut self) {
        self.plant.update_relations(&mut self.hybrid);
    }

    fn completed_integrator_step(&mut self) -> bool {
        self.plant.accept_step(&mut self.hybrid);
        false
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) {
        let j = self.plant.hybrid_jacobian(&self.hybrid);
        for (o, &unknown) in out.iter_mut().zip(unknowns) {
            *o = knowns
                .iter()
                .zip(seed)
                .map(|(&known, &s)| Self::partial(&j, unknown, known) * s)
                .sum();
        }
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
