//! The success paths of the controller FMU's step, get and set functions allocate nothing, in
//! FMI 2.0 and FMI 3.0: a counting global allocator sees zero allocations over 3000 closed-loop
//! steps through its exported C API (FMI 3.0: communication steps of 0.25 to 4 ms), the plant
//! in plain Rust, the square wave's edge at 2 s and a payload picked up at 2.15 s (so the
//! edge's read, re-run and programme run inside the count).

mod alloc_counter;
include!("apis/controller.rs");
mod common;
mod common3;

use alloc_counter::{allocations_of, SERIAL};
use api::md::vr;
use api::*;
use flexible_joint_fmu::fmi2::*;
use flexible_joint_plant::{Plant, PlantParams};

/// Section IV's plant with one payload window of ×3 from 2.15 s.
fn with_payload_edge() -> PlantParams {
    let mut p = PlantParams::paper();
    p.payload.enabled = true;
    p.payload.factor = 3.0;
    p.payload.first_on = 2.15;
    p.payload.duration = 5.0;
    p.payload.count = 1;
    p
}

#[test]
fn do_step_get_real_and_set_real_do_not_allocate() {
    let _serial = SERIAL.lock().unwrap();
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c = common::instantiate(log);
    unsafe {
        assert_eq!(
            fmi2SetBoolean(c, [vr::EDGE_READ].as_ptr(), 1, [1].as_ptr()),
            Fmi2Status::Ok
        );
    }
    // A threshold the loop never reaches: the alarm's warning is (rightly) formatted.
    common::initialize(
        c,
        &[(vr::ERROR_THRESHOLD, 100.0), (vr::REFERENCE_PERIOD, 4.0)],
    );
    let mut plant = Plant::new(with_payload_edge());
    let health = [
        vr::XHAT41,
        vr::F21_HAT,
        vr::E42,
        vr::DET_G4_HAT,
        vr::THETA_H_NORM,
        vr::SATURATION_FRACTION,
    ];
    let mut t = 0.0;
    let (steps, allocations) = allocations_of(|| unsafe {
        let mut steps = 0;
        for _ in 0..3000 {
            let x = plant.state();
            let y = [x[0], x[1]];
            let mut u = [0.0; 2];
            let mut other = [0.0; 6];
            assert_eq!(
                fmi2SetReal(c, [vr::Y1, vr::Y2].as_ptr(), 2, y.as_ptr()),
                Fmi2Status::Ok
            );
            assert_eq!(
                fmi2GetReal(c, [vr::U1, vr::U2].as_ptr(), 2, u.as_mut_ptr()),
                Fmi2Status::Ok
            );
            fmi2GetReal(c, health.as_ptr(), 6, other.as_mut_ptr());
            assert_eq!(fmi2DoStep(c, t, 0.001, 1), Fmi2Status::Ok);
            plant.set_input(u);
            plant.step(0.001).unwrap();
            t += 0.001;
            steps += 1;
        }
        steps
    });
    let mut counts = [0; 2];
    unsafe {
        fmi2GetInteger(
            c,
            [vr::EDGE_READS, vr::EDGE_PROGRAMME_SOLVES].as_ptr(),
            2,
            counts.as_mut_ptr(),
        );
        fmi2FreeInstance(c)
    };
    assert_eq!(steps, 3000);
    assert!(
        counts[0] >= 1 && counts[1] > 0,
        "the edge read and answered: {counts:?}"
    );
    assert_eq!(allocations, 0, "allocations on the success path");
}

#[test]
fn fmi3_do_step_get_and_set_do_not_allocate_at_any_step() {
    use api3::*;
    use flexible_joint_fmu::fmi3::*;
    let _serial = SERIAL.lock().unwrap();
    let log: &'static common3::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c = common3::instantiate(log);
    unsafe {
        assert_eq!(
            fmi3SetBoolean(c, [vr::EDGE_READ].as_ptr(), 1, [true].as_ptr(), 1),
            Fmi3Status::Ok
        );
    }
    common3::initialize(
        c,
        &[(vr::ERROR_THRESHOLD, 100.0), (vr::REFERENCE_PERIOD, 4.0)],
    );
    let mut plant = Plant::new(with_payload_edge());
    let steps_cycle = [0.001, 0.002, 0.0005, 0.004, 0.00025];
    let mut t = 0.0;
    let (steps, allocations) = allocations_of(|| unsafe {
        let mut steps = 0;
        for k in 0..3000 {
            let h = steps_cycle[k % steps_cycle.len()];
            let x = plant.state();
            let y = [x[0], x[1]];
            let mut u = [0.0; 2];
            let mut alarm = [false];
            assert_eq!(
                fmi3GetFloat64(c, [vr::U1, vr::U2].as_ptr(), 2, u.as_mut_ptr(), 2),
                Fmi3Status::Ok
            );
            assert_eq!(
                fmi3SetFloat64(c, [vr::Y1, vr::Y2].as_ptr(), 2, y.as_ptr(), 2),
                Fmi3Status::Ok
            );
            fmi3GetBoolean(c, [vr::TRACKING_ALARM].as_ptr(), 1, alarm.as_mut_ptr(), 1);
            let (status, _) = common3::do_step(c, t, h);
            assert_eq!(status, Fmi3Status::Ok);
            plant.set_input(u);
            plant.step(h).unwrap();
            t += h;
            steps += 1;
        }
        steps
    });
    let mut reads = [0i32];
    unsafe {
        fmi3GetInt32(c, [vr::EDGE_READS].as_ptr(), 1, reads.as_mut_ptr(), 1);
        fmi3FreeInstance(c)
    };
    assert_eq!(steps, 3000);
    assert!(reads[0] >= 1, "the edge read");
    assert!(
        log.lock().unwrap().iter().all(|m| m.0 == 0),
        "no warning in the run"
    );
    assert_eq!(allocations, 0, "allocations on the success path");
}
