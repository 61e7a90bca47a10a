//! Models for the tests of the export layers of both versions: one whose step panics, one whose
//! step fails with the Error status.

use crate::description::ModelDescription;
use crate::instance::{FmuModel, ModelFailure};

/// A model whose step breaks: it panics (`PANIC`), or fails with fmi2Error.
#[derive(Clone)]
pub(crate) struct Broken<const PANIC: bool>;

impl<const PANIC: bool> flexible_joint_common::codec::Codec for Broken<PANIC> {
    fn encode(&self, _out: &mut Vec<u8>) {}
    fn decode(
        _r: &mut flexible_joint_common::codec::Reader,
    ) -> Result<Self, flexible_joint_common::codec::DecodeError> {
        Ok(Broken)
    }
}

impl<const PANIC: bool> FmuModel for Broken<PANIC> {
    fn description() -> &'static ModelDescription {
        &crate::md::flexible_joint_plant::DESCRIPTION
    }
    fn new() -> Self {
        Broken
    }
    fn get_real(&mut self, _vr: u32) -> Option<f64> {
        Some(0.0)
    }
    fn set_real(&mut self, _vr: u32, _value: f64) -> bool {
        true
    }
    fn get_integer(&mut self, _vr: u32) -> Option<i32> {
        Some(0)
    }
    fn set_integer(&mut self, _vr: u32, _value: i32) -> bool {
        true
    }
    fn get_boolean(&mut self, _vr: u32) -> Option<bool> {
        Some(false)
    }
    fn set_boolean(&mut self, _vr: u32, _value: bool) -> bool {
        true
    }
    fn exit_initialization(&mut self, _start_time: f64) -> Result<(), ModelFailure> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), ModelFailure> {
        if PANIC {
            panic!("deliberate panic in do_step");
        }
        Err(ModelFailure::error("deliberate failure".into()))
    }
}

pub(crate) type Panicky = Broken<true>;
pub(crate) type Failing = Broken<false>;
