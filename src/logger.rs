//! The FMU side of the FMI logger callback.

use crate::fmi2::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};
use std::ffi::CString;

/// The log categories every model description declares (checked by a test of each model).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Category {
    pub const ALL: [Category; 5] = [
        Category::Events,
        Category::Warning,
        Category::Discard,
        Category::Error,
        Category::Fatal,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::Warning => "logStatusWarning",
            Category::Discard => "logStatusDiscard",
            Category::Error => "logStatusError",
            Category::Fatal => "logStatusFatal",
        }
    }

    pub fn for_status(status: Fmi2Status) -> Category {
        match status {
            Fmi2Status::Warning => Category::Warning,
            Fmi2Status::Discard => Category::Discard,
            Fmi2Status::Error => Category::Error,
            Fmi2Status::Fatal => Category::Fatal,
            _ => Category::Events,
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// The logger and `componentEnvironment`, copied out of `fmi2CallbackFunctions` at
/// instantiation (the caller's struct is only valid during that call).
pub struct Logger {
    callback: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    category_names: [CString; 5],
    enabled: [bool; 5],
}

// SAFETY: the environment pointer is the importer's; the FMU only passes it back to the
// importer's logger. The standard lets an instance move between threads between calls.
unsafe impl Send for Logger {}

impl Logger {
    pub fn new(
        callback: Fmi2CallbackLogger,
        environment: Fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            environment,
            instance_name: to_c_string(instance_name),
            category_names: Category::ALL.map(|c| to_c_string(c.name())),
            enabled: [logging_on; 5],
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// Switches categories on or off: all of them when `categories` is empty. Returns the
    /// first unknown name, changing nothing in that case.
    pub fn set_debug_logging<'a>(
        &mut self,
        on: bool,
        categories: &[&'a str],
    ) -> Result<(), &'a str> {
        let mut picked = [false; 5];
        for name in categories {
            match Category::ALL.iter().find(|c| c.name() == *name) {
                Some(c) => picked[c.index()] = true,
                None => return Err(name),
            }
        }
        for (i, enabled) in self.enabled.iter_mut().enumerate() {
            if categories.is_empty() || picked[i] {
                *enabled = on;
            }
        }
        Ok(())
    }

    /// Whether a message of this category would reach the importer. Every message that comes
    /// with a status other than fmi2OK always does (FMI 2.0, 2.1.3: `loggingOn` switches debug
    /// logging only), so that a refused call or a failed step always says why; the events
    /// (fmi2OK) follow `fmi2SetDebugLogging`. For fmi2Discard the standard suggests showing the
    /// message only in debug mode; a discarded step names its cause here regardless, since the
    /// master gets no other explanation.
    pub fn is_enabled(&self, category: Category) -> bool {
        category != Category::Events || self.enabled[category.index()]
    }

    /// Sends `message` as `logger(env, instanceName, status, category, "%s", message)`: the
    /// text is never read as a format, and `#` is doubled (the standard's escape character).
    pub fn log(&self, status: Fmi2Status, category: Category, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        let escaped = message.replace('#', "##");
        let text = to_c_string(&escaped);
        // SAFETY: the importer's logger, called with valid C strings that outlive the call.
        unsafe {
            (self.callback)(
                self.environment,
                self.instance_name.as_ptr(),
                status as libc::c_int,
                self.category_names[category.index()].as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            );
        }
    }
}

/// A C string of `s`, with any interior NUL shown as U+FFFD.
pub fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).expect("NULs were replaced")
}
