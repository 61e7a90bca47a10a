//! PassThrough: out = in, the cheapest model the FMI layer can serve. It exists to measure the
//! floor of a master's per-step cost with FMUs built from the same layer (tools/bench_fmpy.py);
//! `fmu-pack` puts it in `dist/bench/`, apart from the project's FMUs.

use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md::pass_through::{vr, DESCRIPTION};
use flexible_joint_fmu::{FmuModel, ModelFailure};

flexible_joint_fmu::export_fmi2!(PassThroughFmu);

#[derive(Clone)]
pub struct PassThroughFmu {
    inputs: [f64; 2],
}

flexible_joint_common::impl_codec!(PassThroughFmu { inputs });

impl FmuModel for PassThroughFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }
    fn new() -> Self {
        PassThroughFmu { inputs: [0.0; 2] }
    }
    fn get_real(&mut self, vr: u32) -> Option<f64> {
        match vr {
            vr::IN1 | vr::OUT1 => Some(self.inputs[0]),
            vr::IN2 | vr::OUT2 => Some(self.inputs[1]),
            _ => None,
        }
    }
    fn set_real(&mut self, vr: u32, value: f64) -> bool {
        match vr {
            vr::IN1 => self.inputs[0] = value,
            vr::IN2 => self.inputs[1] = value,
            _ => return false,
        }
        true
    }
    fn get_integer(&mut self, _vr: u32) -> Option<i32> {
        None
    }
    fn set_integer(&mut self, _vr: u32, _value: i32) -> bool {
        false
    }
    fn get_boolean(&mut self, _vr: u32) -> Option<bool> {
        None
    }
    fn set_boolean(&mut self, _vr: u32, _value: bool) -> bool {
        false
    }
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
