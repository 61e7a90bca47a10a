//! The closed loop of plant and sampled controller in plain Rust, judged by the master's
//! yardstick (`flexible-joint-yardstick`): at t_k the plant gets the u_k the controller put out
//! at t_k, the controller steps with y_k, the plant steps with u_k held (the controller's outputs
//! depend on no input of the same instant, so the master's order does not matter). The errors
//! are the plant's link angles against the user's reference, computed from the controller's
//! reference parameters and y(0), not read from the controller.

use flexible_joint_controller::reference::{ReferenceParams, ReferenceSource};
use flexible_joint_controller::{Measurement, SampledController};
use flexible_joint_plant::Plant;
pub use flexible_joint_yardstick::{Figures, Judged, BARS};
use flexible_joint_yardstick::{ReferenceSpec, Source, UserReference};

/// What the controller was given about its reference, for the yardstick.
pub fn reference_spec(p: &ReferenceParams) -> ReferenceSpec {
    ReferenceSpec {
        source: match p.source {
            ReferenceSource::SquareWave => Source::SquareWave {
                amplitude: p.amplitude,
                period: p.period,
            },
            ReferenceSource::External => Source::External,
        },
        pole: p.pole,
        init_from_y: p.init_from_y,
    }
}

/// Runs `duration` seconds at the controller's sample period, its figures from `since` on.
pub fn simulate(
    plant: &mut Plant,
    controller: &mut SampledController,
    duration: f64,
    since: f64,
) -> Judged {
    let ts = controller.params.sample_period;
    let n = (duration / ts).round() as u64;
    let mut figures = Figures::new(controller.params.u_max).since(since);
    let spec = reference_spec(&controller.params.reference);
    let y0 = plant.state();
    let mut reference = UserReference::new(spec, 0.0, [y0[0], y0[1]]);
    for k in 0..=n {
        let t = k as f64 * ts;
        let x = plant.state();
        let y = [x[0], x[1]];
        // The outputs at t (the u put out at t, θd(t)) depend on no input of t.
        let u = controller.state.output;
        figures.add(t, y, u, controller.state.theta_d, reference.at(t));
        if k == n {
            break;
        }
        let meas = Measurement {
            y,
            command: [0.0; 2],
        };
        if controller.advance(t, ts, &meas).is_err() {
            return figures.judged(false);
        }
        plant.set_input(u);
        if plant.step(ts).is_err() {
            return figures.judged(false);
        }
    }
    figures.judged(true)
}
