//! fmu-cosim: a native FMI 2.0 Co-Simulation master for the flexible-joint closed loop.
//!
//! It unpacks `FlexibleJointPlant.fmu` and `FlexibleJointController.fmu`, loads their
//! libraries with `dlopen`, and co-simulates them with the master order of the fmpy master
//! (python-tests/closed_loop.py): at each communication point read y from the plant, set it on
//! the controller, read u, set it on the plant, step the controller, step the plant.
//!
//! ```text
//! cargo run --release -p fmu-cosim -- [--dist DIR] [--stop 40] [--step 0.001]
//!     [--parameters parameters/plant/headline.ssv ...] [--set plant.NAME=VALUE ...]
//!     [--set controller.NAME=VALUE ...] [--csv FILE] [--repeat N]
//! ```

use flexible_joint_fmu::fmi2::abi::*;
use flexible_joint_fmu::fmi2::*;
use libc::{c_char, c_int, c_void};
use quick_xml::events::Event;
use std::cell::RefCell;
use std::collections::HashMap;
use std::ffi::{CStr, CString};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

extern "C" {
    /// The variadic logger of src/logger.c.
    fn fmu_cosim_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// Matches `struct LoggerEnv` of src/logger.c.
#[repr(C)]
struct LoggerEnv {
    sink: extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    user: *mut c_void,
}

type Messages = RefCell<Vec<(i32, String)>>;

extern "C" fn sink(
    user: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    _category: *const c_char,
    text: *const c_char,
) {
    // SAFETY: `user` is the Messages box of the Fmu that owns this environment.
    let messages = unsafe { &*(user as *const Messages) };
    let text = unsafe { CStr::from_ptr(text) }
        .to_string_lossy()
        .into_owned();
    messages.borrow_mut().push((status, text));
}

/// The FMI functions the master calls, with the standard's signatures.
struct Functions {
    instantiate: Fmi2InstantiateFn,
    setup_experiment: Fmi2SetupExperimentFn,
    enter_initialization_mode: Fmi2EnterInitializationModeFn,
    exit_initialization_mode: Fmi2ExitInitializationModeFn,
    terminate: Fmi2TerminateFn,
    free_instance: Fmi2FreeInstanceFn,
    get_real: Fmi2GetRealFn,
    set_real: Fmi2SetRealFn,
    set_integer: Fmi2SetIntegerFn,
    set_boolean: Fmi2SetBooleanFn,
    do_step: Fmi2DoStepFn,
}

/// One loaded and instantiated FMU.
struct Fmu {
    name: String,
    library: *mut c_void,
    functions: Functions,
    component: Fmi2Component,
    variables: Variables,
    messages: Box<Messages>,
    _env: Box<LoggerEnv>,
    _dir: TempDir,
}

/// A directory removed when dropped.
struct TempDir(PathBuf);

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn fail<T>(msg: String) -> Result<T, String> {
    Err(msg)
}

/// Unpacks an .fmu into a fresh temporary directory.
fn unpack(fmu: &Path) -> Result<TempDir, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let stem = fmu.file_stem().unwrap_or_default().to_string_lossy();
    let dir = std::env::temp_dir().join(format!("fmu-cosim-{}-{stem}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    zip.extract(&dir)
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    Ok(TempDir(dir))
}

/// (guid, modelIdentifier, name → (value reference, type)) from modelDescription.xml.
/// Variable name → (value reference, type name).
type Variables = HashMap<String, (u32, String)>;

fn read_description(xml: &str) -> Result<(String, String, Variables), String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut guid, mut identifier) = (String::new(), String::new());
    let mut variables = HashMap::new();
    let mut current: Option<(String, u32)> = None;
    loop {
        match reader.read_event().map_err(|e| e.to_string())? {
            Event::Start(e) | Event::Empty(e) => {
                let attr = |key: &str| -> Option<String> {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == key.as_bytes())
                        .map(|a| {
                            a.unescape_value()
                                .map(|v| v.into_owned())
                                .unwrap_or_default()
                        })
                };
                match e.name().as_ref() {
                    b"fmiModelDescription" => guid = attr("guid").unwrap_or_default(),
                    b"CoSimulation" => identifier = attr("modelIdentifier").unwrap_or_default(),
                    b"ScalarVariable" => {
                        let name = attr("name").unwrap_or_default();
                        let vr = attr("valueReference")
                            .and_then(|v| v.parse().ok())
                            .ok_or("valueReference")?;
                        current = Some((name, vr));
                    }
                    t @ (b"Real" | b"Integer" | b"Boolean" | b"String") => {
                        if let Some((name, vr)) = current.take() {
                            let ty = String::from_utf8_lossy(t).into_owned();
                            variables.insert(name, (vr, ty));
                        }
                    }
                    _ => {}
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok((guid, identifier, variables))
}

impl Fmu {
    fn load(path: &Path, instance_name: &str) -> Result<Fmu, String> {
        let dir = unpack(path)?;
        let xml = std::fs::read_to_string(dir.0.join("modelDescription.xml"))
            .map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?;
        let (guid, identifier, variables) = read_description(&xml)?;
        let so = dir.0.join(format!("binaries/linux64/{identifier}.so"));
        let so_c = CString::new(so.to_string_lossy().as_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: dlopen of the FMU's library; symbols are checked before use.
        let library = unsafe { libc::dlopen(so_c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if library.is_null() {
            let why = unsafe { CStr::from_ptr(libc::dlerror()) }.to_string_lossy();
            return fail(format!("dlopen {}: {why}", so.display()));
        }
        macro_rules! symbol {
            ($name:literal, $type:ty) => {{
                let p =
                    unsafe { libc::dlsym(library, concat!($name, "\0").as_ptr() as *const c_char) };
                if p.is_null() {
                    return fail(format!("{}: missing symbol {}", so.display(), $name));
                }
                // SAFETY: the FMI 2.0 standard fixes the symbol's C signature.
                unsafe { std::mem::transmute::<*mut c_void, $type>(p) }
            }};
        }
        let functions = Functions {
            instantiate: symbol!("fmi2Instantiate", Fmi2InstantiateFn),
            setup_experiment: symbol!("fmi2SetupExperiment", Fmi2SetupExperimentFn),
            enter_initialization_mode: symbol!(
                "fmi2EnterInitializationMode",
                Fmi2EnterInitializationModeFn
            ),
            exit_initialization_mode: symbol!(
                "fmi2ExitInitializationMode",
                Fmi2ExitInitializationModeFn
            ),
            terminate: symbol!("fmi2Terminate", Fmi2TerminateFn),
            free_instance: symbol!("fmi2FreeInstance", Fmi2FreeInstanceFn),
            get_real: symbol!("fmi2GetReal", Fmi2GetRealFn),
            set_real: symbol!("fmi2SetReal", Fmi2SetRealFn),
            set_integer: symbol!("fmi2SetInteger", Fmi2SetIntegerFn),
            set_boolean: symbol!("fmi2SetBoolean", Fmi2SetBooleanFn),
            do_step: symbol!("fmi2DoStep", Fmi2DoStepFn),
        };
        let messages: Box<Messages> = Box::new(RefCell::new(Vec::new()));
        let env = Box::new(LoggerEnv {
            sink,
            user: &*messages as *const Messages as *mut c_void,
        });
        let callbacks = Fmi2CallbackFunctions {
            logger: Some(fmu_cosim_logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*env as *const LoggerEnv as *mut c_void,
        };
        let name = CString::new(instance_name).unwrap();
        let guid_c = CString::new(guid).unwrap();
        let uri = CString::new(format!("file://{}/resources", dir.0.display())).unwrap();
        let component = unsafe {
            (functions.instantiate)(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid_c.as_ptr(),
                uri.as_ptr(),
                &callbacks,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        if component.is_null() {
            return fail(format!(
                "{}: fmi2Instantiate failed: {:?}",
                path.display(),
                messages.borrow()
            ));
        }
        Ok(Fmu {
            name: instance_name.into(),
            library,
            functions,
            component,
            variables,
            messages,
            _env: env,
            _dir: dir,
        })
    }

    fn check(&self, what: &str, status: Fmi2Status) -> Result<(), String> {
        if status <= Fmi2Status::Warning {
            Ok(())
        } else {
            let last = self
                .messages
                .borrow()
                .last()
                .map(|m| m.1.clone())
                .unwrap_or_default();
            fail(format!(
                "{}: {what} returned {}: {last}",
                self.name,
                status.name()
            ))
        }
    }

    fn vr(&self, name: &str) -> Result<u32, String> {
        self.variables
            .get(name)
            .map(|v| v.0)
            .ok_or_else(|| format!("{}: no variable {name}", self.name))
    }

    fn set(&self, name: &str, value: &str) -> Result<(), String> {
        let (vr, ty) = self
            .variables
            .get(name)
            .ok_or_else(|| format!("{}: no variable {name}", self.name))?;
        let bad = |e: String| format!("{}: {name} = {value}: {e}", self.name);
        let status = unsafe {
            match ty.as_str() {
                "Real" => {
                    let x: f64 = value
                        .parse()
                        .map_err(|e: std::num::ParseFloatError| bad(e.to_string()))?;
                    (self.functions.set_real)(self.component, vr, 1, &x)
                }
                "Integer" => {
                    let x: c_int = value
                        .parse()
                        .map_err(|e: std::num::ParseIntError| bad(e.to_string()))?;
                    (self.functions.set_integer)(self.component, vr, 1, &x)
                }
                "Boolean" => {
                    let x: c_int = matches!(value, "true" | "1") as c_int;
                    (self.functions.set_boolean)(self.component, vr, 1, &x)
                }
                other => return fail(bad(format!("type {other} not supported"))),
            }
        };
        self.check(&format!("setting {name}"), status)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe {
            (self.functions.free_instance)(self.component);
            libc::dlclose(self.library);
        }
    }
}

struct Options {
    dist: PathBuf,
    stop: f64,
    step: f64,
    sets: Vec<(String, String, String)>,
    csv: Option<PathBuf>,
    repeat: usize,
    profile: bool,
}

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

const USAGE: &str = "\
fmu-cosim: co-simulate FlexibleJointPlant.fmu and FlexibleJointController.fmu natively

Usage: fmu-cosim [--dist DIR] [--stop SECONDS] [--step SECONDS] [--parameters FILE.ssv]...
                 [--set plant.NAME=VALUE]... [--set controller.NAME=VALUE]... [--csv FILE]
                 [--repeat N] [--profile]

  --dist DIR     where the .fmu files are (default: dist)
  --stop         simulated time (default 40)
  --step         communication step (default 0.001)
  --parameters   an SSP parameter set of one FMU, parameters/plant/*.ssv or parameters/controller/*.ssv
  --set          a start value of the plant or the controller, e.g. plant.disturbance.atan_gain=0.01
                 (start values are set in the order given: later ones win)
  --csv FILE     write time, theta1, theta2, u1, u2, theta_d1, theta_d2 at every communication point
  --repeat N     run N times and report the fastest (for timing)
  --profile      print the cost per step and the resident set size at every tenth of the run";

fn parse() -> Result<Option<Options>, String> {
    let mut o = Options {
        dist: PathBuf::from("dist"),
        stop: 40.0,
        step: 0.001,
        sets: Vec::new(),
        csv: None,
        repeat: 1,
        profile: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "-h" | "--help" => return Ok(None),
            "--dist" => o.dist = PathBuf::from(value()?),
            "--stop" => o.stop = value()?.parse().map_err(|e| format!("--stop: {e}"))?,
            "--step" => o.step = value()?.parse().map_err(|e| format!("--step: {e}"))?,
            "--repeat" => o.repeat = value()?.parse().map_err(|e| format!("--repeat: {e}"))?,
            "--csv" => o.csv = Some(PathBuf::from(value()?)),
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

/// One closed-loop run; returns its wall time. `rows` receives every communication point
/// (with `--csv`) as the run goes, so a run that fails keeps the points up to the failure.
fn run(o: &Options, rows: &mut Vec<[f64; 7]>) -> Result<f64, String> {
    let plant = Fmu::load(&o.dist.join("FlexibleJointPlant.fmu"), "plant")?;
    let ctrl = Fmu::load(&o.dist.join("FlexibleJointController.fmu"), "controller")?;
    for fmu in [&plant, &ctrl] {
        unsafe {
            fmu.check(
                "fmi2SetupExperiment",
                (fmu.functions.setup_experiment)(fmu.component, 0, 0.0, 0.0, 1, o.stop),
            )?;
        }
    }
    for (target, name, value) in &o.sets {
        let fmu = if target == "plant" { &plant } else { &ctrl };
        fmu.set(name, value)?;
    }
    for fmu in [&plant, &ctrl] {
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
    let y_vr = [plant.vr("theta1")?, plant.vr("theta2")?];
    let u_in = [plant.vr("u1")?, plant.vr("u2")?];
    let y_in = [ctrl.vr("y1")?, ctrl.vr("y2")?];
    let c_out = [
        ctrl.vr("u1")?,
        ctrl.vr("u2")?,
        ctrl.vr("theta_d1")?,
        ctrl.vr("theta_d2")?,
    ];
    let n = (o.stop / o.step).round() as usize;
    rows.clear();
    rows.reserve(if o.csv.is_some() { n + 1 } else { 0 });
    let tenth = (n / 10).max(1);
    let mut segments: Vec<(f64, f64, u64)> = Vec::new();
    let start = Instant::now();
    let mut segment_start = start;
    for k in 0..=n {
        let t = k as f64 * o.step;
        if o.profile && k > 0 && k % tenth == 0 {
            let now = Instant::now();
            let per_step = (now - segment_start).as_secs_f64() / tenth as f64;
            segments.push((t, per_step, rss_kib()));
            segment_start = now;
        }
        let mut y = [0.0; 2];
        let mut c = [0.0; 4];
        unsafe {
            plant.check(
                "fmi2GetReal",
                (plant.functions.get_real)(plant.component, y_vr.as_ptr(), 2, y.as_mut_ptr()),
            )?;
            ctrl.check(
                "fmi2SetReal",
                (ctrl.functions.set_real)(ctrl.component, y_in.as_ptr(), 2, y.as_ptr()),
            )?;
            ctrl.check(
                "fmi2GetReal",
                (ctrl.functions.get_real)(ctrl.component, c_out.as_ptr(), 4, c.as_mut_ptr()),
            )?;
            plant.check(
                "fmi2SetReal",
                (plant.functions.set_real)(plant.component, u_in.as_ptr(), 2, c.as_ptr()),
            )?;
        }
        if o.csv.is_some() {
            rows.push([t, y[0], y[1], c[0], c[1], c[2], c[3]]);
        }
        if k == n {
            break;
        }
        unsafe {
            ctrl.check(
                "fmi2DoStep",
                (ctrl.functions.do_step)(ctrl.component, t, o.step, 1),
            )?;
            plant.check(
                "fmi2DoStep",
                (plant.functions.do_step)(plant.component, t, o.step, 1),
            )?;
        }
    }
    let wall = start.elapsed().as_secs_f64();
    for (t, per_step, rss) in &segments {
        println!(
            "t = {t:>10.1} s: {:.3} us per communication step (both FMUs), RSS {rss} KiB",
            per_step * 1e6
        );
    }
    for fmu in [&plant, &ctrl] {
        unsafe {
            fmu.check("fmi2Terminate", (fmu.functions.terminate)(fmu.component))?;
        }
        for (status, text) in fmu.messages.borrow().iter() {
            eprintln!(
                "{} [{}]: {text}",
                fmu.name,
                Fmi2Status::name(match status {
                    0 => Fmi2Status::Ok,
                    1 => Fmi2Status::Warning,
                    2 => Fmi2Status::Discard,
                    3 => Fmi2Status::Error,
                    _ => Fmi2Status::Fatal,
                })
            );
        }
    }
    Ok(wall)
}

fn main() -> std::process::ExitCode {
    let o = match parse() {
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
    let mut best = f64::INFINITY;
    let mut rows = Vec::new();
    let mut failure = None;
    for _ in 0..o.repeat.max(1) {
        match run(&o, &mut rows) {
            Ok(wall) => best = best.min(wall),
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
    }
    if let Some(path) = &o.csv {
        let write = || -> std::io::Result<()> {
            let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
            writeln!(f, "time,theta1,theta2,u1,u2,theta_d1,theta_d2")?;
            for r in &rows {
                let line: Vec<String> = r.iter().map(|x| format!("{x:.17e}")).collect();
                writeln!(f, "{}", line.join(","))?;
            }
            Ok(())
        };
        if let Err(e) = write() {
            eprintln!("fmu-cosim: error: {}: {e}", path.display());
            return std::process::ExitCode::FAILURE;
        }
    }
    if let Some(e) = failure {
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
    println!(
        "simulated {} s in {:.4} s of wall time (fastest of {}): real-time factor {:.0}",
        o.stop,
        best,
        o.repeat.max(1),
        o.stop / best
    );
    std::process::ExitCode::SUCCESS
}
