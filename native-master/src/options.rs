//! The command line of fmu-cosim.

use crate::fmu::fail;
use std::path::{Path, PathBuf};

/// Who sees whose outputs within one communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    /// Read y from the plant, set it on the controller, read u, set it on the plant, step both:
    /// the controller's input is set before its outputs are read.
    GaussSeidel,
    /// Read every output (y and u) at the communication point, then set every input, then step
    /// both: what a parallel master such as libcosim does.
    Jacobi,
}

/// The communication steps of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Steps {
    /// Every step the same: t_k = k·h.
    Fixed(f64),
    /// Each step drawn uniformly from [low, high] with SplitMix64 from `seed` (the draw of
    /// python-tests/closed_loop.py's `random_steps`), the last one cut to end at the stop time.
    Random { low: f64, high: f64, seed: u64 },
}

#[derive(Clone)]
pub struct Options {
    pub dist: PathBuf,
    pub stop: f64,
    pub steps: Steps,
    pub order: Order,
    pub sets: Vec<(String, String, String)>,
    pub csv: Option<PathBuf>,
    pub metrics: bool,
    /// A constant external command r1, r2 (rad) set on the controller at every point (with
    /// `--set controller.reference.source=1` it is the reference's input).
    pub command: Option<[f64; 2]>,
    /// The figures are judged over the points from this time on.
    pub since: f64,
    pub repeat: usize,
    pub profile: bool,
    /// A file of runs, one per line (options as on the command line, applied after these):
    /// the FMUs are loaded once, and each run prints its figures of merit as a JSON line.
    pub cases: Option<PathBuf>,
    /// Another build's dist/ whose controller step cost is compared with this one's.
    pub compare_cost: Option<PathBuf>,
}

pub const USAGE: &str = "\
fmu-cosim: co-simulate FlexibleJointPlant.fmu and FlexibleJointController.fmu natively

Usage: fmu-cosim [--dist DIR] [--stop SECONDS] [--step SECONDS | --step LOW:HIGH [--step-seed N]]
                 [--order gauss-seidel|jacobi] [--parameters FILE.ssv]...
                 [--set plant.NAME=VALUE]... [--set controller.NAME=VALUE]... [--csv FILE]
                 [--metrics] [--command R1,R2] [--since SECONDS] [--cases FILE]
                 [--compare-cost OTHER_DIST] [--repeat N] [--profile]

  --dist DIR     where the .fmu files are (default: dist)
  --stop         simulated time (default 40)
  --step         communication step (default 0.001), or LOW:HIGH for a step drawn anew for every
                 communication step, uniformly in [LOW, HIGH], from --step-seed (default 1); a
                 step that does not divide the stop time ends with one shorter step at it
  --order        gauss-seidel (default): y is set on the controller before u is read;
                 jacobi: every output is read at the communication point before any input is set
  --parameters   an SSP parameter set of one FMU, parameters/plant/*.ssv or parameters/controller/*.ssv
  --set          a start value of the plant or the controller, e.g. plant.disturbance.atan_gain=0.01
                 (start values are set in the order given: later ones win)
  --csv FILE     write time, theta1, theta2, u1, u2, theta_d1, theta_d2, theta_ref1, theta_ref2 at
                 every communication point (theta_d: the controller's output; theta_ref: the
                 user's reference, computed by this master from what the controller was given)
  --metrics      print the figures of merit as one JSON object (the keys of closed_loop.metrics in
                 python-tests), also for a run that fails: the errors of the link angles against
                 the user's reference, how far the controller's theta_d strayed from it, and
                 whether the run is within the bars (and twice the bars) of the README
  --command R1,R2  set the controller's external command r1, r2 (rad) at every point
  --since        judge the figures over the points from this time on (divergence and the
                 reference's stray: over the whole run)
  --cases FILE   one run per line of FILE (options as above, applied after the command line's:
                 --order, --step, --step-seed, --set, --parameters); the FMUs are loaded once and
                 reset between runs; each run prints its figures of merit as one JSON line
  --compare-cost OTHER_DIST
                 the controller's and the plant's fmi2DoStep of this dist and of OTHER_DIST
                 (another build), each in its own closed loop, timed in alternating batches in one
                 run; prints both medians and their ratio, the controller's first
  --repeat N     run N times and report the fastest (for timing)
  --profile      print the cost per step and the resident set size at every tenth of the run";

fn positive(what: &str, text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
        Ok(x) => fail(format!("{what}: {x} is not a positive number")),
        Err(e) => fail(format!("{what} {text}: {e}")),
    }
}

/// The options, or None for --help.
pub fn parse(args: impl IntoIterator<Item = String>) -> Result<Option<Options>, String> {
    let o = Options {
        dist: PathBuf::from("dist"),
        stop: 40.0,
        steps: Steps::Fixed(0.001),
        order: Order::GaussSeidel,
        sets: Vec::new(),
        csv: None,
        metrics: false,
        command: None,
        since: f64::NEG_INFINITY,
        repeat: 1,
        profile: false,
        cases: None,
        compare_cost: None,
    };
    parse_onto(o, args)
}

/// The options `args` change in `o` (a case of `--cases` starts from the command line's).
pub fn parse_onto(
    mut o: Options,
    args: impl IntoIterator<Item = String>,
) -> Result<Option<Options>, String> {
    let mut step_seed = match o.steps {
        Steps::Random { seed, .. } => seed,
        Steps::Fixed(_) => 1,
    };
    let mut args = args.into_iter();
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "-h" | "--help" => return Ok(None),
            "--dist" => o.dist = PathBuf::from(value()?),
            "--stop" => o.stop = positive("--stop", &value()?)?,
            "--step" => {
                let v = value()?;
                o.steps = match v.split_once(':') {
                    None => Steps::Fixed(positive("--step", &v)?),
                    Some((low, high)) => {
                        let (low, high) = (positive("--step", low)?, positive("--step", high)?);
                        if low > high {
                            return fail(format!("--step {v}: LOW is above HIGH"));
                        }
                        Steps::Random { low, high, seed: 0 }
                    }
                }
            }
            "--step-seed" => {
                step_seed = value()?.parse().map_err(|e| format!("--step-seed: {e}"))?
            }
            "--order" => {
                o.order = match value()?.as_str() {
                    "gauss-seidel" => Order::GaussSeidel,
                    "jacobi" => Order::Jacobi,
                    other => return fail(format!("--order {other}: gauss-seidel or jacobi")),
                }
            }
            "--repeat" => o.repeat = value()?.parse().map_err(|e| format!("--repeat: {e}"))?,
            "--csv" => o.csv = Some(PathBuf::from(value()?)),
            "--metrics" => o.metrics = true,
            "--command" => {
                let v = value()?;
                let parse = |x: &str| -> Result<f64, String> {
                    match x.trim().parse::<f64>() {
                        Ok(r) if r.is_finite() => Ok(r),
                        _ => fail(format!("--command {v}: {x} is not a finite number")),
                    }
                };
                let (a, b) = v
                    .split_once(',')
                    .ok_or(format!("--command {v}: expected R1,R2"))?;
                o.command = Some([parse(a)?, parse(b)?]);
            }
            "--since" => {
                let v = value()?;
                o.since = v.parse().map_err(|e| format!("--since {v}: {e}"))?;
            }
            "--cases" => o.cases = Some(PathBuf::from(value()?)),
            "--compare-cost" => o.compare_cost = Some(PathBuf::from(value()?)),
            "--profile" => o.profile = true,
            "--parameters" => {
                let path = PathBuf::from(value()?);
                o.sets.extend(parameter_set(&path)?);
            }
            "--set" => {
                let v = value()?;
                let (target, assignment) = v
                    .split_once('.')
                    .ok_or(format!("--set {v}: expected FMU.NAME=VALUE"))?;
                let (name, val) = assignment
                    .split_once('=')
                    .ok_or(format!("--set {v}: expected FMU.NAME=VALUE"))?;
                if target != "plant" && target != "controller" {
                    return fail(format!("--set {v}: FMU must be plant or controller"));
                }
                o.sets.push((target.into(), name.into(), val.into()));
            }
            other => return fail(format!("unknown option {other} (see --help)")),
        }
    }
    if let Steps::Random { seed, .. } = &mut o.steps {
        *seed = step_seed;
    }
    Ok(Some(o))
}

/// The values of a parameter set of one FMU (parameters/plant/*.ssv or
/// parameters/controller/*.ssv: the folder names the FMU), as `--set` would give them.
fn parameter_set(path: &Path) -> Result<Vec<(String, String, String)>, String> {
    let component = path
        .parent()
        .and_then(|p| p.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .filter(|c| c == "plant" || c == "controller")
        .ok_or(format!(
            "--parameters {}: a parameter set lives in a folder named plant or controller",
            path.display()
        ))?;
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("--parameters {}: {e}", path.display()))?;
    let values = fmu_declaration::ssv::read(&text)
        .map_err(|e| format!("--parameters {}: {e}", path.display()))?;
    Ok(values
        .into_iter()
        .map(|v| (component.clone(), v.name, v.value))
        .collect())
}
