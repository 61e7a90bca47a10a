//! One FMI 2.0 Co-Simulation FMU, unpacked, `dlopen`ed and instantiated, with the few calls the
//! master makes: set a start value by name, check a status, free it all on drop.

use flexible_joint_fmu::fmi2::abi::*;
use flexible_joint_fmu::fmi2::*;
use flexible_joint_fmu::Standard as _;
use libc::{c_char, c_int, c_void};
use quick_xml::events::Event;
use std::cell::RefCell;
use std::collections::HashMap;
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};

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
pub struct Functions {
    pub instantiate: Fmi2InstantiateFn,
    pub setup_experiment: Fmi2SetupExperimentFn,
    pub enter_initialization_mode: Fmi2EnterInitializationModeFn,
    pub exit_initialization_mode: Fmi2ExitInitializationModeFn,
    pub terminate: Fmi2TerminateFn,
    pub free_instance: Fmi2FreeInstanceFn,
    pub get_real: Fmi2GetRealFn,
    pub get_integer: Fmi2GetIntegerFn,
    pub reset: Fmi2ResetFn,
    pub set_real: Fmi2SetRealFn,
    pub set_integer: Fmi2SetIntegerFn,
    pub set_boolean: Fmi2SetBooleanFn,
    pub do_step: Fmi2DoStepFn,
}

/// One loaded and instantiated FMU.
pub struct Fmu {
    pub name: String,
    library: *mut c_void,
    pub functions: Functions,
    pub component: Fmi2Component,
    variables: Variables,
    pub messages: Box<Messages>,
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

pub fn fail<T>(msg: String) -> Result<T, String> {
    Err(msg)
}

/// Unpacks an .fmu into a fresh temporary directory (one per load: two versions of the same
/// model can be loaded side by side, each its own library).
fn unpack(fmu: &Path) -> Result<TempDir, String> {
    static LOADS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let load = LOADS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let stem = fmu.file_stem().unwrap_or_default().to_string_lossy();
    let dir = std::env::temp_dir().join(format!("fmu-cosim-{}-{load}-{stem}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    zip.extract(&dir)
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    Ok(TempDir(dir))
}

/// Variable name → (value reference, type name, start value as written).
type Variables = HashMap<String, (u32, String, Option<String>)>;

/// (guid, modelIdentifier, the variables) from modelDescription.xml.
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
                            variables.insert(name, (vr, ty, attr("start")));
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
    pub fn load(path: &Path, instance_name: &str) -> Result<Fmu, String> {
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
            get_integer: symbol!("fmi2GetInteger", Fmi2GetIntegerFn),
            reset: symbol!("fmi2Reset", Fmi2ResetFn),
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

    pub fn check(&self, what: &str, status: Fmi2Status) -> Result<(), String> {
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
                flexible_joint_fmu::Fmi2::status_name(status)
            ))
        }
    }

    /// Whether the FMU declares `name`.
    pub fn has(&self, name: &str) -> bool {
        self.variables.contains_key(name)
    }

    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.variables
            .get(name)
            .map(|v| v.0)
            .ok_or_else(|| format!("{}: no variable {name}", self.name))
    }

    /// The start value of `name` in the model description, as written there.
    pub fn start(&self, name: &str) -> Option<&str> {
        self.variables.get(name)?.2.as_deref()
    }

    pub fn set(&self, name: &str, value: &str) -> Result<(), String> {
        let (vr, ty, _) = self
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

/// The name of an FMI 2.0 status code, as the logger hands it over.
pub fn status_name(status: i32) -> &'static str {
    flexible_joint_fmu::Status::from_c(status).map_or(
        "fmi2 (unknown status)",
        flexible_joint_fmu::Fmi2::status_name,
    )
}
