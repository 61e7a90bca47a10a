//! One Co-Simulation FMU, FMI 2.0 or 3.0, unpacked, its binary for this platform loaded
//! (`libloading`: dlopen on Linux, LoadLibrary on Windows) and instantiated, with the few calls
//! the master makes: set a start value by name, check a status, free it all on drop. An FMI 3.0
//! FMU is driven through the same FMI 2.0 function table (src/fmi3.rs).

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
pub struct LoggerEnv {
    pub sink: extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    pub user: *mut c_void,
}

pub type Messages = RefCell<Vec<(i32, String)>>;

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

/// One loaded and instantiated FMU. The fields drop in order after [`Drop::drop`] freed the
/// instance: the FMI 3.0 adapter, the logger's environment, the unpacked files, and the library
/// last.
pub struct Fmu {
    pub name: String,
    pub functions: Functions,
    pub component: Fmi2Component,
    variables: Variables,
    pub messages: Box<Messages>,
    _fmi3: Option<Box<crate::fmi3::Adapter>>,
    _env: Box<LoggerEnv>,
    _dir: TempDir,
    _library: libloading::Library,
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

/// Variable name → (value reference, type name, start value as written). The type is FMI 2.0's
/// name (`Real`, `Integer`, `Boolean`, `String`) in both versions: FMI 3.0's `Float64`, `Int32`
/// are read as `Real`, `Integer`.
type Variables = HashMap<String, (u32, String, Option<String>)>;

/// What the master reads from modelDescription.xml.
struct Description {
    /// 2 or 3.
    version: u8,
    /// The GUID (2.0) or the instantiation token (3.0).
    token: String,
    identifier: String,
    variables: Variables,
}

fn read_description(xml: &str) -> Result<Description, String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut d = Description {
        version: 2,
        token: String::new(),
        identifier: String::new(),
        variables: HashMap::new(),
    };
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
                let vr = || {
                    attr("valueReference")
                        .and_then(|v| v.parse::<u32>().ok())
                        .ok_or("valueReference")
                };
                match (d.version, e.name().as_ref()) {
                    (_, b"fmiModelDescription") => {
                        let version = attr("fmiVersion").unwrap_or_default();
                        if version.starts_with("3.") {
                            d.version = 3;
                            d.token = attr("instantiationToken").unwrap_or_default();
                        } else {
                            d.token = attr("guid").unwrap_or_default();
                        }
                    }
                    (_, b"CoSimulation") => {
                        d.identifier = attr("modelIdentifier").unwrap_or_default()
                    }
                    (2, b"ScalarVariable") => {
                        current = Some((attr("name").unwrap_or_default(), vr()?));
                    }
                    (2, t @ (b"Real" | b"Integer" | b"Boolean" | b"String")) => {
                        if let Some((name, vr)) = current.take() {
                            let ty = String::from_utf8_lossy(t).into_owned();
                            d.variables.insert(name, (vr, ty, attr("start")));
                        }
                    }
                    (3, t @ (b"Float64" | b"Int32" | b"Boolean" | b"String")) => {
                        let ty = match t {
                            b"Float64" => "Real",
                            b"Int32" => "Integer",
                            b"Boolean" => "Boolean",
                            _ => "String",
                        };
                        let name = attr("name").unwrap_or_default();
                        d.variables.insert(name, (vr()?, ty.into(), attr("start")));
                    }
                    _ => {}
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(d)
}

/// The folder of this platform's binary under `binaries/` in an FMU of FMI `version`, and the
/// binary's extension.
fn platform(version: u8) -> Result<(&'static str, &'static str), String> {
    let (fmi2, fmi3) = if cfg!(all(target_arch = "x86_64", target_os = "linux")) {
        (Some("linux64"), "x86_64-linux")
    } else if cfg!(all(target_arch = "x86_64", target_os = "windows")) {
        (Some("win64"), "x86_64-windows")
    } else if cfg!(all(target_arch = "aarch64", target_os = "linux")) {
        (None, "aarch64-linux")
    } else {
        return fail("fmu-cosim: no FMI platform name for this machine".into());
    };
    let extension = if cfg!(windows) { "dll" } else { "so" };
    match version {
        3 => Ok((fmi3, extension)),
        _ => fmi2
            .map(|f| (f, extension))
            .ok_or_else(|| format!("FMI 2.0 names no platform for {fmi3}: load an FMI 3.0 FMU")),
    }
}

/// Loads a library with the symbols resolved at once (RTLD_NOW on Linux, as LoadLibrary does).
fn open_library(file: &Path) -> Result<libloading::Library, String> {
    #[cfg(unix)]
    let library = unsafe {
        libloading::os::unix::Library::open(
            Some(file),
            libloading::os::unix::RTLD_NOW | libloading::os::unix::RTLD_LOCAL,
        )
        .map(libloading::Library::from)
    };
    #[cfg(not(unix))]
    let library = unsafe { libloading::Library::new(file) };
    library.map_err(|e| format!("loading {}: {e}", file.display()))
}

/// `path` as a `file:` URI (FMI 2.0's fmuResourceLocation): `file:///tmp/x`, `file:///C:/x`.
fn file_uri(path: &Path) -> String {
    let text = path.to_string_lossy().replace('\\', "/");
    if text.starts_with('/') {
        format!("file://{text}")
    } else {
        format!("file:///{text}")
    }
}

impl Fmu {
    pub fn load(path: &Path, instance_name: &str) -> Result<Fmu, String> {
        let dir = unpack(path)?;
        let xml = std::fs::read_to_string(dir.0.join("modelDescription.xml"))
            .map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?;
        let d = read_description(&xml)?;
        let (folder, extension) =
            platform(d.version).map_err(|e| format!("{}: {e}", path.display()))?;
        let file = dir
            .0
            .join("binaries")
            .join(folder)
            .join(format!("{}.{extension}", d.identifier));
        if !file.is_file() {
            return fail(format!(
                "{}: no binary for this platform (binaries/{folder}/{}.{extension})",
                path.display(),
                d.identifier
            ));
        }
        let library = open_library(&file)?;
        let messages: Box<Messages> = Box::new(RefCell::new(Vec::new()));
        let mut env = Box::new(LoggerEnv {
            sink,
            user: &*messages as *const Messages as *mut c_void,
        });
        let name = CString::new(instance_name).map_err(|e| e.to_string())?;
        let resources = dir.0.join("resources");
        let (functions, component, fmi3) = if d.version == 3 {
            // FMI 3.0's resourcePath: the folder as a native path, with its separator.
            let mut resource_path = resources.to_string_lossy().into_owned();
            resource_path.push(std::path::MAIN_SEPARATOR);
            // SAFETY: an FMI 3.0 FMU's binary; `env` lives in the Fmu, after the instance.
            let (functions, adapter) = unsafe {
                crate::fmi3::bind(&library, &file, &name, &d.token, &resource_path, &mut *env)?
            };
            let component = crate::fmi3::component(&adapter);
            (functions, component, Some(adapter))
        } else {
            let (functions, component) = fmi2_instantiate(
                &library,
                &file,
                &name,
                &d.token,
                &file_uri(&resources),
                &env,
            )?;
            (functions, component, None)
        };
        Ok(Fmu {
            name: instance_name.into(),
            functions,
            component,
            variables: d.variables,
            messages,
            _fmi3: fmi3,
            _env: env,
            _dir: dir,
            _library: library,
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
        // The library is unloaded after this, when its field drops.
        unsafe { (self.functions.free_instance)(self.component) };
    }
}

/// The function `name` of `library`, or an error naming the file and the symbol.
///
/// # Safety
/// `T` is the C signature the FMI standard fixes for `name`.
pub(crate) unsafe fn lookup<T: Copy>(
    library: &libloading::Library,
    file: &Path,
    name: &str,
) -> Result<T, String> {
    library
        .get::<T>(name.as_bytes())
        .map(|symbol| *symbol)
        .map_err(|e| format!("{}: missing symbol {name}: {e}", file.display()))
}

/// Looks up the FMI 2.0 functions in `library` and instantiates the FMU for co-simulation.
fn fmi2_instantiate(
    library: &libloading::Library,
    file: &Path,
    name: &CStr,
    guid: &str,
    resource_uri: &str,
    env: &LoggerEnv,
) -> Result<(Functions, Fmi2Component), String> {
    macro_rules! symbol {
        ($name:literal, $type:ty) => {
            // SAFETY: the FMI 2.0 standard fixes the symbol's C signature.
            unsafe { lookup::<$type>(library, file, $name)? }
        };
    }
    let instantiate = symbol!("fmi2Instantiate", Fmi2InstantiateFn);
    let functions = Functions {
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
    let callbacks = Fmi2CallbackFunctions {
        logger: Some(fmu_cosim_logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: env as *const LoggerEnv as *mut c_void,
    };
    let guid = CString::new(guid).map_err(|e| e.to_string())?;
    let uri = CString::new(resource_uri).map_err(|e| e.to_string())?;
    // SAFETY: the callbacks and env outlive the instance (both live in the Fmu).
    let component = unsafe {
        instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        )
    };
    if component.is_null() {
        // SAFETY: `user` is the Messages box of the Fmu being made.
        let messages = unsafe { &*(env.user as *const Messages) };
        return fail(format!(
            "{}: fmi2Instantiate failed: {:?}",
            file.display(),
            messages.borrow()
        ));
    }
    Ok((functions, component))
}

/// The name of an FMI 2.0 status code, as the logger hands it over.
pub fn status_name(status: i32) -> &'static str {
    flexible_joint_fmu::Status::from_c(status).map_or(
        "fmi2 (unknown status)",
        flexible_joint_fmu::Fmi2::status_name,
    )
}
