//! Grid search of the link-angle PD baseline's gains on the Fig. 3 scenario (40 s, deadzone,
//! backlash, noise, payload x3 windows), for both readings of the arctan disturbance.
//!
//! cargo run --release --example pd_sweep [-- ATAN_GAIN]

use flexible_joint_controller::{ControlLaw, ControllerParams, SampledController};
use flexible_joint_loop::closed_loop::simulate;
use flexible_joint_plant::{Plant, PlantParams};

fn main() {
    let atan: f64 = std::env::args()
        .nth(1)
        .map(|s| s.parse().expect("ATAN_GAIN"))
        .unwrap_or(0.01);
    let mut best: Option<(f64, [f64; 5], _)> = None;
    for kp1 in [0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0] {
        for kp2 in [0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0] {
            for zeta1 in [0.1, 0.3, 1.0, 3.0] {
                for zeta2 in [0.1, 0.3, 1.0, 3.0] {
                    for tau in [0.002, 0.01] {
                        let mut pp = PlantParams::paper();
                        pp.disturbance.atan_gain = atan;
                        let mut plant = Plant::new(pp);
                        let mut cp = ControllerParams::default_configuration();
                        cp.law = ControlLaw::Pd;
                        cp.pd.kp = [kp1, kp2];
                        cp.pd.kd = [kp1 * zeta1, kp2 * zeta2];
                        cp.pd.derivative_time_constant = tau;
                        let mut c = SampledController::new(cp);
                        let m = simulate(&mut plant, &mut c, 40.0, 0.0);
                        if !m.finished {
                            continue;
                        }
                        let score = m.rms[0].max(m.rms[1]);
                        if best.as_ref().is_none_or(|b| score < b.0) {
                            best = Some((score, [kp1, kp2, kp1 * zeta1, kp2 * zeta2, tau], m));
                        }
                    }
                }
            }
        }
    }
    match best {
        Some((score, g, m)) => {
            println!("atan gain {atan}: best max-joint RMS {score:.4} rad");
            println!(
                "  kp = [{}, {}], kd = [{}, {}], derivative filter {} s",
                g[0], g[1], g[2], g[3], g[4]
            );
            println!("  {m:?}");
        }
        None => println!("atan gain {atan}: no gain set finished"),
    }
}
