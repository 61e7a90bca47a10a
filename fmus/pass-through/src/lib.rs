//! PassThrough: out = in, the cheapest model the FMI layer can serve. It exists to measure the
//! floor of a master's per-step cost with FMUs built from the same layer (tools/bench_fmpy.py);
//! `fmu-pack` puts it in `dist/bench/`, apart from the project's FMUs.

use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md::pass_through::DESCRIPTION;
use flexible_joint_fmu::{FmuModel, ModelFailure};

flexible_joint_fmu::export_fmi2!(PassThroughFmu);

flexible_joint_common::codec_struct! {
    #[derive(Clone)]
    pub struct PassThroughFmu {
        inputs: [f64; 2],
    }
}

impl FmuModel for PassThroughFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }
    fn new() -> Self {
        PassThroughFmu { inputs: [0.0; 2] }
    }
    flexible_joint_fmu::pass_through_binding!();
    fn exit_initialization(&mut self, _start_time: f64) -> Result<(), ModelFailure> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), ModelFailure> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variable_is_bound_to_the_model_description() {
        flexible_joint_fmu::bindings_check::check_bindings::<PassThroughFmu>();
    }
}
