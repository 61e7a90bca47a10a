use super::*;
use crate::PlantParams;
use flexible_joint_common::math;
use flexible_joint_common::rk4::rk4_step;

/// A plant at a state away from every kink, with the disturbance on and inside a payload window.
fn plant_at(x: [f64; 8], u: [f64; 2], memory: [f64; 2], scale_window: bool) -> (Plant, Discrete) {
    let mut p = PlantParams::paper();
    p.disturbance.atan_gain = 0.7;
    p.noise.std = 0.01;
    if scale_window {
        p.payload.first_on = 0.0;
    }
    let mut plant = Plant::new(p);
    plant.set_state(State::from(x));
    plant.set_input(u);
    plant.backlash_memory = memory;
    let mut d = plant.discrete_now();
    // A trial point inside a step: the memory of the last accepted step, not yet taken through
    // the present τ (an edge overtaken by τ is then followed in both directions).
    d.memory = memory;
    d.memory_before = memory;
    (plant, d)
}

/// Central differences of `f` at `x` in the direction of unit vector `k`, Richardson-extrapolated.
fn difference(f: &dyn Fn(f64) -> f64) -> f64 {
    let d = |h: f64| (f(h) - f(-h)) / (2.0 * h);
    let h = 1e-4;
    (4.0 * d(h / 2.0) - d(h)) / 3.0
}

#[test]
fn the_jacobian_agrees_with_finite_differences_of_the_right_hand_side() {
    let cases = [
        // T on the edge it pushes (u beyond d⁺, memory below the edge), inside a payload window.
        (
            [0.3, -0.7, 1.1, -0.4, 0.25, -0.6, 0.9, 0.3],
            [0.8, -0.45],
            [0.2, -0.1],
            true,
        ),
        // T in the gap, u inside the deadzone for joint 1, below d⁻ for joint 2.
        (
            [-1.2, 0.4, -0.3, 2.0, -1.1, 0.5, -0.2, 1.7],
            [0.05, -0.6],
            [0.0, -0.55],
            false,
        ),
    ];
    for (x, u, memory, window) in cases {
        let (plant, d) = plant_at(x, u, memory, window);
        let j = plant.hybrid_jacobian(&d);
        let mut worst: f64 = 0.0;
        for k in 0..8 {
            for row in 0..8 {
                let f = |h: f64| {
                    let mut q = plant.clone();
                    let mut y = x;
                    y[k] += h;
                    q.set_state(State::from(y));
                    q.hybrid_derivative(&d)[row]
                };
                let fd = difference(&f);
                let err = (j.dx_dx[(row, k)] - fd).abs() / fd.abs().max(1.0);
                assert!(err < 1e-7, "∂ẋ{row}/∂x{k}: {} vs {fd}", j.dx_dx[(row, k)]);
                worst = worst.max(err);
            }
            for row in 0..2 {
                let f = |h: f64| {
                    let mut q = plant.clone();
                    let mut y = x;
                    y[k] += h;
                    q.set_state(State::from(y));
                    q.hybrid_f2(&d)[row]
                };
                let fd = difference(&f);
                assert!(
                    (j.df2_dx[(row, k)] - fd).abs() < 1e-7 * fd.abs().max(1.0),
                    "∂f2{row}/∂x{k}: {} vs {fd}",
                    j.df2_dx[(row, k)]
                );
            }
        }
        for k in 0..2 {
            for row in 0..8 {
                let f = |h: f64| {
                    let mut q = plant.clone();
                    let mut v = u;
                    v[k] += h;
                    q.set_input(v);
                    q.hybrid_derivative(&d)[row]
                };
                let fd = difference(&f);
                assert!(
                    (j.dx_du[(row, k)] - fd).abs() < 1e-7 * fd.abs().max(1.0),
                    "∂ẋ{row}/∂u{k}: {} vs {fd}",
                    j.dx_du[(row, k)]
                );
            }
            let torque = |h: f64| {
                let mut q = plant.clone();
                let mut v = u;
                v[k] += h;
                q.set_input(v);
                q.hybrid_torque(&d)[k]
            };
            assert!((j.dtorque_du[k] - difference(&torque)).abs() < 1e-9);
        }
        println!("largest relative difference of ∂ẋ/∂x: {worst:e}");
    }
}

#[test]
fn a_term_dropped_from_the_jacobian_shows_in_the_differences() {
    // Guards the test above: a Jacobian with one term dropped (∂M/∂θ2) differs from the
    // differences by far more than their tolerance.
    let (plant, d) = plant_at(
        [0.3, -0.7, 1.1, -0.4, 0.25, -0.6, 0.9, 0.3],
        [0.8, -0.45],
        [0.2, -0.1],
        true,
    );
    let j = plant.hybrid_jacobian(&d);
    let x = *plant.state();
    let f = |h: f64| {
        let mut q = plant.clone();
        let mut y: [f64; 8] = x.into();
        y[1] += h;
        q.set_state(State::from(y));
        q.hybrid_derivative(&d)[2]
    };
    let fd = difference(&f);
    let m = plant.inertia(x[1], d.scale);
    let z = plant.hybrid_derivative(&d);
    let dm = Matrix2::new(
        -plant.params.m11_cos * math::sin(x[1]),
        -plant.params.m12_cos * math::sin(x[1]),
        -plant.params.m12_cos * math::sin(x[1]),
        0.0,
    ) * d.scale;
    let missing = (m.try_inverse().unwrap() * (dm * Vector2::new(z[2], z[3])))[0];
    assert!(
        missing.abs() > 1e-3,
        "the term is not negligible: {missing}"
    );
    assert!((j.dx_dx[(2, 1)] + missing - fd).abs() > 1e-4);
}

#[test]
fn the_hybrid_right_hand_side_is_the_one_the_rk4_substeps_integrate() {
    // The same RK4 at the same 1 ms steps on the hybrid form, with an event at every step
    // (input change, noise sample, payload edges), gives Plant::step bit for bit.
    let mut p = PlantParams::paper();
    p.disturbance.atan_gain = 0.01;
    p.payload.first_on = 0.2;
    p.payload.duration = 0.1;
    p.payload.period = 0.2;
    let mut cs = Plant::new(p.clone());
    let mut me = Plant::new(p);
    let mut d = me.discrete_now();
    let h = 0.001;
    for k in 0..1000 {
        let t = k as f64 * h;
        let u = [0.6 * math::sin(7.0 * t), -0.4 * math::cos(5.0 * t)];
        cs.set_input(u);
        cs.step(h).unwrap();
        me.set_input(u);
        me.set_time(t);
        let next = me.event_update(&mut d).unwrap();
        assert!(next > t && next <= t + h + 1e-12, "{next}");
        let x = rk4_step(me.state(), h, |x, _| {
            let mut q = me.clone();
            q.set_state(*x);
            q.hybrid_derivative(&d)
        });
        me.set_state(x);
        me.set_time(t + h);
        me.accept_step(&mut d);
        assert_eq!(me.state(), cs.state(), "t = {t}");
        assert_eq!(me.hybrid_torque(&d), cs.backlash_output(), "t = {t}");
    }
}

#[test]
fn no_indicator_is_zero_after_an_event_and_each_says_its_side() {
    let p = PlantParams::paper();
    let mut plant = Plant::new(p);
    // Memories and inputs on and around every edge and corner.
    let values = [-0.5, -0.2, -0.1, -0.05, 0.0, 0.05, 0.1, 0.2, 0.5];
    for &u in &values {
        for &memory in &values {
            plant.set_input([u, -u]);
            plant.backlash_memory = [memory, memory];
            let mut d = plant.discrete_now();
            plant.event_update(&mut d);
            let z = plant.event_indicators(&d);
            assert!(z.iter().all(|&z| z != 0.0), "u {u}, memory {memory}: {z:?}");
            for i in 0..2 {
                // T on the pushed edge exactly when the push indicator is negative.
                assert_eq!(d.edge[i] == 1, z[i] < 0.0, "u {u} memory {memory}: {z:?}");
                assert_eq!(d.edge[i] == -1, z[2 + i] < 0.0);
                assert_eq!(d.above_plus[i], z[4 + i] > 0.0);
                assert_eq!(d.above_minus[i], z[6 + i] > 0.0);
            }
        }
    }
}

/// The play operator of eq. (3) on a densely sampled τ(t): the exact T for a continuous input.
fn play(b: &crate::actuator::Backlash, taus: &[f64]) -> Vec<f64> {
    let mut t = 0.0;
    taus.iter()
        .map(|&tau| {
            t = b.output(t, tau);
            t
        })
        .collect()
}

#[test]
fn under_a_continuous_input_the_indicators_announce_where_t_starts_and_stops_following_tau() {
    // u = 0.6 sin(2πt): τ meets the pushed edge on the way up, rests on it to the peak, falls
    // back into the gap, meets the pulled edge on the way down. With the memory taken at every
    // accepted step of 1 ms, T equals the play operator at every step, and each indicator
    // changes sign once per switch, at the switch.
    let mut p = PlantParams::paper();
    p.disturbance.enabled = false;
    let b = p.backlash;
    let dz = p.deadzone;
    let mut plant = Plant::new(p);
    let mut d = plant.discrete_now();
    let n = 2000;
    let h = 1.0 / n as f64;
    let u = |t: f64| 0.6 * math::sin(2.0 * std::f64::consts::PI * t);
    let taus: Vec<f64> = (0..=n).map(|k| dz.output(u(k as f64 * h))).collect();
    let exact = play(&b, &taus);
    let mut previous = plant.event_indicators(&d);
    let mut switches = Vec::new();
    for (k, exact_t) in exact.iter().enumerate().skip(1) {
        let t = k as f64 * h;
        plant.set_time(t);
        plant.set_input([u(t), 0.0]);
        let z = plant.event_indicators(&d);
        for i in 0..8 {
            if (previous[i] > 0.0) != (z[i] > 0.0) {
                switches.push((i, t));
                // The importer's event: the relations taken anew.
                plant.event_update(&mut d);
            }
        }
        plant.accept_step(&mut d);
        previous = plant.event_indicators(&d);
        assert!(
            (plant.hybrid_torque(&d)[0] - exact_t).abs() < 1e-12,
            "t = {t}"
        );
    }
    let kinds: Vec<usize> = switches.iter().map(|s| s.0).collect();
    // Joint 1 in time order: u rises past d⁺ (indicator 4); τ meets the pushed edge at τ = d⁺
    // − T(0), u = 0.2 (0); τ falls back from its peak at t = 0.25 (0); τ meets the pulled edge
    // at τ = 0.4 + d⁻, u = 0.4 (2); u falls below d⁺ (4) and d⁻ (6); τ rises from its trough
    // at t = 0.75 (2); τ meets the pushed edge at u = −0.4 (0); u rises past d⁻ (6).
    assert_eq!(kinds, [4, 0, 0, 2, 4, 6, 2, 0, 6], "{switches:?}");
    let du = 0.6 * 2.0 * std::f64::consts::PI * h;
    let at = |n: usize| switches[n].1;
    assert!((u(at(1)) - 0.2).abs() <= du, "{switches:?}");
    assert!((at(2) - 0.25).abs() <= 2.0 * h, "{switches:?}");
    assert!((u(at(3)) - 0.4).abs() <= du, "{switches:?}");
    assert!((at(6) - 0.75).abs() <= 2.0 * h, "{switches:?}");
    assert!((u(at(7)) + 0.4).abs() <= du, "{switches:?}");
    // T held the peak 0.4 between leaving the pushed edge and meeting the pulled one.
    assert!((exact[(0.3 * n as f64) as usize] - 0.4).abs() < 1e-12);
}

#[test]
fn time_events_are_the_noise_samples_and_the_payload_edges() {
    let mut p = PlantParams::paper();
    p.noise.sample_period = 0.004;
    let mut plant = Plant::new(p.clone());
    plant.set_time(0.0);
    assert_eq!(plant.next_time_event(), Some(0.004));
    plant.set_time(4.999);
    assert_eq!(plant.next_time_event(), Some(5.0));
    // A time a hair below a sample instant counts as the instant.
    plant.set_time(0.008 - 1e-15);
    assert_eq!(plant.next_time_event(), Some(0.012));
    // Without noise only the payload edges remain, and after the last one none.
    p.noise.std = 0.0;
    let mut quiet = Plant::new(p.clone());
    quiet.set_time(0.0);
    assert_eq!(quiet.next_time_event(), Some(5.0));
    quiet.set_time(39.5);
    assert_eq!(quiet.next_time_event(), None);
    p.payload.enabled = false;
    let still = Plant::new(p);
    assert_eq!(still.next_time_event(), None);
}

#[test]
fn at_an_event_the_noise_and_the_payload_factor_are_those_of_its_instant() {
    let p = PlantParams::paper();
    let mut plant = Plant::new(p);
    let mut d = plant.discrete_now();
    plant.set_time(5.0 - 1e-14);
    plant.event_update(&mut d);
    assert_eq!(d.scale, 3.0);
    let (d2, d3) = plant.noise_at(5.0);
    assert_eq!(d.d2, [d2[0], d2[1]]);
    assert_eq!(d.d3, [d3[0], d3[1]]);
    assert_ne!(d.d2, [0.0, 0.0]);
}
