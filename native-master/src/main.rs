//! fmu-cosim: a native FMI 2.0 Co-Simulation master for the flexible-joint closed loop.
//!
//! It unpacks `FlexibleJointPlant.fmu` and `FlexibleJointController.fmu`, loads their
//! libraries with `dlopen`, and co-simulates them in either master order: Gauss-Seidel (at each
//! communication point read y from the plant, set it on the controller, read u, set it on the
//! plant, step the controller, step the plant: the order of python-tests/closed_loop.py's
//! default) or Jacobi (read y and u, then set both, then step both), with a fixed or a random
//! communication step.
//!
//! ```text
//! cargo run --release -p fmu-cosim -- [--dist DIR] [--stop 40] [--step 0.001 | --step 0.0005:0.002]
//!     [--order gauss-seidel|jacobi] [--parameters parameters/plant/headline.ssv ...]
//!     [--set plant.NAME=VALUE ...] [--set controller.NAME=VALUE ...] [--csv FILE] [--metrics]
//! ```

mod cost;
mod fmi3;
mod fmu;
mod metrics;
mod options;

use flexible_joint_yardstick::{Figures, Judged, ReferenceSpec, UserReference};
use fmu::Fmu;
use metrics::Schedule;
use options::{Options, Order, USAGE};
use std::io::Write;
use std::time::Instant;

/// The resident set size of this process (KiB), from /proc/self/status.
fn rss_kib() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmRSS:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse().ok())
        })
        .unwrap_or(0)
}

/// What one run gives: its wall time, its figures of merit against the user's reference, the
/// controller's count of supervisor actions, and why it stopped if it did.
struct Outcome {
    wall: f64,
    judged: Judged,
    supervisor_actions: Option<i32>,
    /// The share of points with a governor factor above [`GOVERNOR_ACTIVE`].
    governor_share: Option<f64>,
    failure: Option<String>,
}

/// A governor factor λ above this counts as the governor acting.
const GOVERNOR_ACTIVE: f64 = 1.05;

impl Outcome {
    fn json(&self) -> String {
        metrics::json(
            &self.judged,
            self.failure.as_deref().unwrap_or("finished"),
            self.supervisor_actions,
            self.governor_share,
        )
    }
}

/// What the controller was given about its reference: its start values, with what the options
/// set on top (later settings win).
fn reference_spec(ctrl: &Fmu, o: &Options) -> Result<ReferenceSpec, String> {
    ReferenceSpec::from_parameters(|name| {
        o.sets
            .iter()
            .rev()
            .find(|(target, n, _)| target == "controller" && n == name)
            .map(|(_, _, v)| v.as_str())
            .or_else(|| ctrl.start(name))
    })
    .map_err(|e| format!("the user's reference: {e}"))
}

/// Loads and instantiates both FMUs.
pub(crate) fn load(o: &Options) -> Result<(Fmu, Fmu), String> {
    let plant = Fmu::load(&o.dist.join("FlexibleJointPlant.fmu"), "plant")?;
    let ctrl = Fmu::load(&o.dist.join("FlexibleJointController.fmu"), "controller")?;
    Ok((plant, ctrl))
}

/// Sets up and initializes both FMUs with the options' start values.
pub(crate) fn initialize(plant: &Fmu, ctrl: &Fmu, o: &Options) -> Result<(), String> {
    for fmu in [plant, ctrl] {
        unsafe {
            fmu.check(
                "fmi2SetupExperiment",
                (fmu.functions.setup_experiment)(fmu.component, 0, 0.0, 0.0, 1, o.stop),
            )?;
        }
    }
    for (target, name, value) in &o.sets {
        let fmu = if target == "plant" { plant } else { ctrl };
        fmu.set(name, value)?;
    }
    for fmu in [plant, ctrl] {
        unsafe {
            fmu.check(
                "fmi2EnterInitializationMode",
                (fmu.functions.enter_initialization_mode)(fmu.component),
            )?;
            fmu.check(
                "fmi2ExitInitializationMode",
                (fmu.functions.exit_initialization_mode)(fmu.component),
            )?;
        }
    }
    Ok(())
}

/// One closed-loop run on loaded FMUs, which it leaves reset for the next. `rows` receives
/// every communication point (with `--csv`) as the run goes, so a run that fails keeps the
/// points up to the failure; `quiet` keeps the FMUs' messages to itself.
fn run(
    plant: &Fmu,
    ctrl: &Fmu,
    o: &Options,
    rows: &mut Vec<[f64; 9]>,
    quiet: bool,
) -> Result<Outcome, String> {
    for fmu in [plant, ctrl] {
        fmu.messages.borrow_mut().clear();
    }
    initialize(plant, ctrl, o)?;
    let y_vr = [plant.vr("theta1")?, plant.vr("theta2")?];
    let u_in = [plant.vr("u1")?, plant.vr("u2")?];
    let y_in = [ctrl.vr("y1")?, ctrl.vr("y2")?];
    let c_out = [
        ctrl.vr("u1")?,
        ctrl.vr("u2")?,
        ctrl.vr("theta_d1")?,
        ctrl.vr("theta_d2")?,
    ];
    let get = |fmu: &Fmu, vr: &[u32], out: &mut [f64]| unsafe {
        fmu.check(
            "fmi2GetReal",
            (fmu.functions.get_real)(fmu.component, vr.as_ptr(), vr.len(), out.as_mut_ptr()),
        )
    };
    let set = |fmu: &Fmu, vr: &[u32], values: &[f64]| unsafe {
        fmu.check(
            "fmi2SetReal",
            (fmu.functions.set_real)(fmu.component, vr.as_ptr(), vr.len(), values.as_ptr()),
        )
    };
    let r_in = [ctrl.vr("r1")?, ctrl.vr("r2")?];
    // The governor's factors, where the controller has them: its activity, reported beside the
    // figures (the share of points with a factor above GOVERNOR_ACTIVE).
    let lambda_vr = match (
        ctrl.has("input_gain_factor1"),
        o.metrics || o.cases.is_some(),
    ) {
        (true, true) => Some([
            ctrl.vr("input_gain_factor1")?,
            ctrl.vr("input_gain_factor2")?,
        ]),
        _ => None,
    };
    let mut governor_points = 0u64;
    let mut points = 0u64;
    let mut u_max = [0.0];
    get(ctrl, &[ctrl.vr("u_max")?], &mut u_max)?;
    let spec = reference_spec(ctrl, o)?;
    let mut reference: Option<UserReference> = None;
    let mut figures = Figures::new(u_max[0]).since(o.since);
    let mut schedule = Schedule::new(o.steps, o.stop);
    let n = schedule.len_hint();
    rows.clear();
    rows.reserve(if o.csv.is_some() { n + 1 } else { 0 });
    let tenth = (n / 10).max(1);
    let mut segments: Vec<(f64, f64, u64)> = Vec::new();
    let start = Instant::now();
    let mut segment_start = start;
    let mut failure = None;
    for k in 0.. {
        let t = schedule.time();
        if o.profile && k > 0 && k % tenth == 0 {
            let now = Instant::now();
            let per_step = (now - segment_start).as_secs_f64() / tenth as f64;
            segments.push((t, per_step, rss_kib()));
            segment_start = now;
        }
        let mut y = [0.0; 2];
        let mut c = [0.0; 4];
        get(plant, &y_vr, &mut y)?;
        match o.order {
            Order::GaussSeidel => {
                set(ctrl, &y_in, &y)?;
                get(ctrl, &c_out, &mut c)?;
            }
            Order::Jacobi => {
                get(ctrl, &c_out, &mut c)?;
                set(ctrl, &y_in, &y)?;
            }
        }
        if let Some(r) = o.command {
            set(ctrl, &r_in, &r)?;
        }
        set(plant, &u_in, &c[..2])?;
        // The user's reference at t, from what the controller was given (y(0) and the spec
        // at the start, the commands since), never from its outputs.
        let theta_ref = reference
            .get_or_insert_with(|| UserReference::new(spec, t, y))
            .at(t);
        if let (Some(r), Some(reference)) = (o.command, reference.as_mut()) {
            reference.hold(r);
        }
        figures.add(t, y, [c[0], c[1]], [c[2], c[3]], theta_ref);
        points += 1;
        if let Some(vr) = &lambda_vr {
            let mut lambda = [1.0; 2];
            get(ctrl, vr, &mut lambda)?;
            governor_points += lambda.iter().any(|l| *l > GOVERNOR_ACTIVE) as u64;
        }
        if o.csv.is_some() {
            rows.push([
                t,
                y[0],
                y[1],
                c[0],
                c[1],
                c[2],
                c[3],
                theta_ref[0],
                theta_ref[1],
            ]);
        }
        let Some(h) = schedule.next_step() else {
            break;
        };
        // A failed step ends the run (as in python-tests/closed_loop.py); the figures so far
        // stand, with the reason as the status.
        let stepped = unsafe {
            ctrl.check(
                "fmi2DoStep",
                (ctrl.functions.do_step)(ctrl.component, t, h, 1),
            )
            .and_then(|()| {
                plant.check(
                    "fmi2DoStep",
                    (plant.functions.do_step)(plant.component, t, h, 1),
                )
            })
        };
        if let Err(e) = stepped {
            failure = Some(format!("stopped at t = {t:.3}: {e}"));
            break;
        }
    }
    let wall = start.elapsed().as_secs_f64();
    for (t, per_step, rss) in &segments {
        println!(
            "t = {t:>10.1} s: {:.3} us per communication step (both FMUs), RSS {rss} KiB",
            per_step * 1e6
        );
    }
    let mut actions = None;
    if ctrl.has("supervisor_actions") {
        let vr = [ctrl.vr("supervisor_actions")?];
        let mut n = [0];
        unsafe {
            ctrl.check(
                "fmi2GetInteger",
                (ctrl.functions.get_integer)(ctrl.component, vr.as_ptr(), 1, n.as_mut_ptr()),
            )?;
        }
        actions = Some(n[0]);
    }
    for fmu in [plant, ctrl] {
        if failure.is_none() {
            unsafe {
                fmu.check("fmi2Terminate", (fmu.functions.terminate)(fmu.component))?;
            }
        }
        if !quiet {
            for (status, text) in fmu.messages.borrow().iter() {
                eprintln!("{} [{}]: {text}", fmu.name, fmu::status_name(*status));
            }
        }
        unsafe {
            fmu.check("fmi2Reset", (fmu.functions.reset)(fmu.component))?;
        }
    }
    Ok(Outcome {
        wall,
        judged: figures.judged(failure.is_none()),
        supervisor_actions: actions,
        governor_share: lambda_vr.map(|_| governor_points as f64 / points.max(1) as f64),
        failure,
    })
}

/// `--cases FILE`: every line a run, the FMUs loaded once; one JSON line of figures per run.
fn run_cases(o: &Options, path: &std::path::Path) -> Result<(), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let (plant, ctrl) = load(o)?;
    let mut rows = Vec::new();
    let out = std::io::stdout();
    for (k, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let words = line.split_whitespace().map(String::from);
        let case = options::parse_onto(o.clone(), words)
            .map_err(|e| format!("{}:{}: {e}", path.display(), k + 1))?
            .ok_or(format!("{}:{}: --help in a case", path.display(), k + 1))?;
        let outcome = run(&plant, &ctrl, &case, &mut rows, true)?;
        let json = outcome.json();
        let mut lock = out.lock();
        writeln!(lock, "{{\"case\": {k}, {}", &json[1..]).map_err(|e| e.to_string())?;
    }
    Ok(())
}

fn write_csv(path: &std::path::Path, rows: &[[f64; 9]]) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(
        f,
        "time,theta1,theta2,u1,u2,theta_d1,theta_d2,theta_ref1,theta_ref2"
    )?;
    for r in rows {
        let line: Vec<String> = r.iter().map(|x| format!("{x:.17e}")).collect();
        writeln!(f, "{}", line.join(","))?;
    }
    Ok(())
}

fn main() -> std::process::ExitCode {
    let o = match options::parse(std::env::args().skip(1)) {
        Ok(Some(o)) => o,
        Ok(None) => {
            println!("{USAGE}");
            return std::process::ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("fmu-cosim: error: {e}");
            return std::process::ExitCode::from(2);
        }
    };
    if let Some(other) = &o.compare_cost {
        return match cost::compare(&o, other) {
            Ok(()) => std::process::ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("fmu-cosim: error: {e}");
                std::process::ExitCode::FAILURE
            }
        };
    }
    if let Some(path) = &o.cases {
        return match run_cases(&o, path) {
            Ok(()) => std::process::ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("fmu-cosim: error: {e}");
                std::process::ExitCode::FAILURE
            }
        };
    }
    let (plant, ctrl) = match load(&o) {
        Ok(fmus) => fmus,
        Err(e) => {
            eprintln!("fmu-cosim: error: {e}");
            return std::process::ExitCode::FAILURE;
        }
    };
    let mut best = f64::INFINITY;
    let mut rows = Vec::new();
    let mut last = None;
    for _ in 0..o.repeat.max(1) {
        match run(&plant, &ctrl, &o, &mut rows, false) {
            Ok(outcome) => {
                best = best.min(outcome.wall);
                let failed = outcome.failure.is_some();
                last = Some(outcome);
                if failed {
                    break;
                }
            }
            Err(e) => {
                eprintln!("fmu-cosim: error: {e}");
                return std::process::ExitCode::FAILURE;
            }
        }
    }
    let outcome = last.expect("at least one run");
    if let Some(path) = &o.csv {
        if let Err(e) = write_csv(path, &rows) {
            eprintln!("fmu-cosim: error: {}: {e}", path.display());
            return std::process::ExitCode::FAILURE;
        }
    }
    if o.metrics {
        println!("{}", outcome.json());
    }
    if let Some(e) = outcome.failure {
        let kept = match &o.csv {
            Some(path) if !rows.is_empty() => format!(
                " ({} communication points up to the failure are in {})",
                rows.len(),
                path.display()
            ),
            _ => String::new(),
        };
        eprintln!("fmu-cosim: error: {e}{kept}");
        return std::process::ExitCode::FAILURE;
    }
    if !o.metrics {
        println!(
            "simulated {} s in {:.4} s of wall time (fastest of {}): real-time factor {:.0}",
            o.stop,
            best,
            o.repeat.max(1),
            o.stop / best
        );
    }
    std::process::ExitCode::SUCCESS
}
