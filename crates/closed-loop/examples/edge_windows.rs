//! Writes the payload-edge windows of study runs (the plant linearised along the default
//! controller's run, `flexible_joint_loop::bound`) for `tools/torque_bound.py`'s linear programme.
//!
//! cargo run --release -p flexible-joint-loop --example edge_windows -- STUDY.csv OUT_DIR
//!     [--runs 3,17,...] [--h 0.001] [--pre 0.3] [--post 0.7]
//!
//! cargo run --release -p flexible-joint-loop --example edge_windows -- replay STUDY.csv RUN K0 H
//!     KEPT|- torque|command:M1,M2 lin|nolin IN.f64 OUT.f64
//!
//! replays the start state (8 values) and the inputs (n×2) of IN.f64 in eq. (1) from grid index
//! K0 (the payload kept at KEPT for a scenario B, or the run's own with -): torques T, or
//! commands u through the deadzone and the backlash from the memory M1, M2; writes the states
//! ((n+1)×8), the torques (n×2) and with lin the linearisation about them (A n×64, B n×16).
//!
//! Per run OUT_DIR/run-R.json (the run's largest error after 2 s on the grid), per window
//! OUT_DIR/run-R-edge-I.json (the edge, the grid, the shared steps, the payload factors, the
//! backlash memory, the deadzone's and the backlash's numbers) and OUT_DIR/run-R-edge-I.f64
//! (little-endian f64: for scenario A, then B, the reference (n+1)×2, the state (n+1)×8, the
//! torque n×2, A n×64, B n×16, each row-major).

use flexible_joint_controller::ControllerParams;
use flexible_joint_loop::bound::{replay, windows, Drive, Scenario};
use flexible_joint_loop::study::read_csv;
use std::io::Write;
use std::path::PathBuf;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("replay") {
        return replay_main(&args[1..]);
    }
    let option = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .map(|i| args[i + 1].clone())
    };
    let number =
        |name: &str, default: f64| option(name).map_or(default, |v| v.parse().expect("a number"));
    let (csv, out) = (&args[0], PathBuf::from(&args[1]));
    let (h, pre, post) = (
        number("--h", 1e-3),
        number("--pre", 0.3),
        number("--post", 0.7),
    );
    let mut cases = read_csv(&std::fs::read_to_string(csv).expect("the study CSV")).expect("CSV");
    if let Some(runs) = option("--runs") {
        let wanted: Vec<usize> = runs.split(',').map(|r| r.parse().expect("a run")).collect();
        cases.retain(|c| wanted.contains(&c.run));
    }
    std::fs::create_dir_all(&out).expect("the output directory");
    let params = ControllerParams::default_configuration();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    std::thread::scope(|scope| {
        for k in 0..threads {
            let (cases, params, out) = (&cases, &params, &out);
            scope.spawn(move || {
                for case in cases.iter().skip(k).step_by(threads) {
                    // The run itself on the windows' grid (1 ms, or `h`), for its largest error.
                    let mut grid = case.clone();
                    grid.steps = flexible_joint_loop::study::Steps::Fixed(h);
                    let judged = flexible_joint_loop::study::run_case(&grid, params);
                    let m = judged.max_after_settle;
                    std::fs::write(
                        out.join(format!("run-{}.json", case.run)),
                        format!("{{\"run\": {}, \"max_after_2s\": [{}, {}]}}\n", case.run, m[0], m[1]),
                    )
                    .expect("write");
                    for (i, w) in windows(case, params, h, pre, post, 2.0, 40.0)
                        .iter()
                        .enumerate()
                    {
                        let name = format!("run-{}-edge-{i}", case.run);
                        let n = w.a.torque.len();
                        let (dz, bl) = (&case.plant.deadzone, &case.plant.backlash);
                        let meta = format!(
                            "{{\"run\": {}, \"edge\": {}, \"start\": {}, \"h\": {}, \"steps\": {n}, \
                             \"shared\": {}, \"scale_before\": {}, \"scale_after\": {}, \"memory\": [{}, {}], \"u_max\": {}, \
                             \"actuator\": {{\"deadzone\": {{\"enabled\": {}, \"d_minus\": {}, \"d_plus\": {}, \"m_minus\": {}, \"m_plus\": {}}}, \
                             \"backlash\": {{\"enabled\": {}, \"d_minus\": {}, \"d_plus\": {}, \"m\": {}}}}}}}\n",
                            case.run, w.edge, w.start, w.h, w.shared, w.scale_before,
                            w.scale_after, w.memory[0], w.memory[1], params.u_max,
                            dz.enabled, dz.d_minus, dz.d_plus, dz.m_minus, dz.m_plus,
                            bl.enabled, bl.d_minus, bl.d_plus, bl.m
                        );
                        std::fs::write(out.join(format!("{name}.json")), meta).expect("write");
                        let mut bytes = Vec::new();
                        for s in [&w.a, &w.b] {
                            put(&mut bytes, s);
                        }
                        std::fs::File::create(out.join(format!("{name}.f64")))
                            .and_then(|mut f| f.write_all(&bytes))
                            .expect("write");
                    }
                }
            });
        }
    });
}

/// A scenario's reference, states, torques, A and B, each row-major, little-endian (an empty
/// field writes nothing).
fn put(bytes: &mut Vec<u8>, s: &Scenario) {
    let mut f = |v: &[f64]| {
        for x in v {
            bytes.extend_from_slice(&x.to_le_bytes());
        }
    };
    s.reference.iter().for_each(|r| f(r));
    s.state.iter().for_each(|r| f(r));
    s.torque.iter().for_each(|r| f(r));
    s.a.iter().for_each(|r| f(r));
    s.b.iter().for_each(|r| f(r));
}

fn replay_main(args: &[String]) {
    let cases = read_csv(&std::fs::read_to_string(&args[0]).expect("the study CSV")).expect("CSV");
    let run: usize = args[1].parse().expect("a run");
    let case = cases
        .iter()
        .find(|c| c.run == run)
        .expect("the run in the CSV");
    let k0: usize = args[2].parse().expect("K0");
    let h: f64 = args[3].parse().expect("H");
    let kept = (args[4] != "-").then(|| args[4].parse::<f64>().expect("KEPT"));
    let drive = match args[5].split_once(':') {
        Some(("command", memory)) => {
            let m: Vec<f64> = memory
                .split(',')
                .map(|v| v.parse().expect("memory"))
                .collect();
            Drive::Command([m[0], m[1]])
        }
        _ => Drive::Torque,
    };
    let linearised = args[6] == "lin";
    let bytes = std::fs::read(&args[7]).expect("IN");
    let v: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    let x0: [f64; 8] = v[..8].try_into().unwrap();
    let inputs: Vec<[f64; 2]> = v[8..].chunks_exact(2).map(|c| [c[0], c[1]]).collect();
    let s = replay(case, kept, (k0, h), x0, &inputs, drive, linearised);
    // A replay has no reference: put() writes its states, torques and (with lin) A, B.
    let mut out = Vec::new();
    put(&mut out, &s);
    std::fs::write(&args[8], out).expect("OUT");
}
