//! The FMU side of the FMI logger callback: FMI 2.0's variadic `logger` with the instance name,
//! or FMI 3.0's `logMessage` without it, and the rule each standard sets for when to call it.

use crate::fmi2::{Fmi2CallbackLogger, Fmi2ComponentEnvironment};
use crate::fmi3::Fmi3LogMessageCallback;
use crate::status::Status;
use std::ffi::{c_void, CString};

/// A log category: the five every model description declares (checked by a test of each
/// model), or one a model declares for itself (its `<LogCategories>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events,
    Warning,
    Discard,
    Error,
    Fatal,
    /// A category of the model's own, by its declared name.
    Model(&'static str),
}

/// The names of the five categories every model declares.
pub const GENERIC_CATEGORIES: [&str; 5] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
];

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
            Category::Events => GENERIC_CATEGORIES[0],
            Category::Warning => GENERIC_CATEGORIES[1],
            Category::Discard => GENERIC_CATEGORIES[2],
            Category::Error => GENERIC_CATEGORIES[3],
            Category::Fatal => GENERIC_CATEGORIES[4],
            Category::Model(name) => name,
        }
    }

    pub fn for_status(status: Status) -> Category {
        match status {
            Status::Warning => Category::Warning,
            Status::Discard => Category::Discard,
            Status::Error => Category::Error,
            Status::Fatal => Category::Fatal,
            _ => Category::Events,
        }
    }

    /// Whether the category is one of a status other than OK (always delivered in FMI 2.0).
    fn is_status(self) -> bool {
        matches!(
            self,
            Category::Warning | Category::Discard | Category::Error | Category::Fatal
        )
    }
}

/// Where the messages go: the importer's callback and the environment pointer it wants back,
/// copied at instantiation (FMI 2.0's callback struct is only valid during that call).
enum Sink {
    Fmi2 {
        callback: Fmi2CallbackLogger,
        environment: Fmi2ComponentEnvironment,
    },
    /// FMI 3.0 allows a NULL `logMessage`: then nothing is logged.
    Fmi3 {
        callback: Option<Fmi3LogMessageCallback>,
        environment: *mut c_void,
    },
}

/// The logger of one instance, with the categories its model declares.
pub struct Logger {
    sink: Sink,
    instance_name: CString,
    declared: &'static [&'static str],
    category_names: Vec<CString>,
    enabled: Vec<bool>,
}

// SAFETY: the environment pointer is the importer's; the FMU only passes it back to the
// importer's logger. The standards let an instance move between threads between calls.
unsafe impl Send for Logger {}

impl Logger {
    /// An FMI 2.0 logger with the categories `declared` (the model's `<LogCategories>`).
    pub fn new(
        callback: Fmi2CallbackLogger,
        environment: Fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
        declared: &'static [&'static str],
    ) -> Self {
        Self::with_sink(
            Sink::Fmi2 {
                callback,
                environment,
            },
            instance_name,
            logging_on,
            declared,
        )
    }

    /// An FMI 3.0 logger with the categories `declared`.
    pub fn fmi3(
        callback: Option<Fmi3LogMessageCallback>,
        environment: *mut c_void,
        instance_name: &str,
        logging_on: bool,
        declared: &'static [&'static str],
    ) -> Self {
        Self::with_sink(
            Sink::Fmi3 {
                callback,
                environment,
            },
            instance_name,
            logging_on,
            declared,
        )
    }

    fn with_sink(
        sink: Sink,
        instance_name: &str,
        logging_on: bool,
        declared: &'static [&'static str],
    ) -> Self {
        Logger {
            sink,
            instance_name: to_c_string(instance_name),
            declared,
            category_names: declared.iter().map(|c| to_c_string(c)).collect(),
            enabled: vec![logging_on; declared.len()],
        }
    }

    /// The categories this logger knows (the model's declared ones).
    pub fn categories(&self) -> &'static [&'static str] {
        self.declared
    }

    fn index(&self, category: Category) -> Option<usize> {
        let name = category.name();
        self.declared.iter().position(|c| *c == name)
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
        for name in categories {
            if !self.declared.contains(name) {
                return Err(name);
            }
        }
        for (declared, enabled) in self.declared.iter().zip(self.enabled.iter_mut()) {
            if categories.is_empty() || categories.contains(declared) {
                *enabled = on;
            }
        }
        Ok(())
    }

    /// Whether a message of this category would reach the importer.
    ///
    /// FMI 2.0: every message that comes with a status other than fmi2OK always does (2.1.3:
    /// `loggingOn` switches debug logging only), so that a refused call or a failed step always
    /// says why; the events and the model's own categories (fmi2OK) follow `loggingOn` and
    /// `fmi2SetDebugLogging`. For fmi2Discard the standard
    /// suggests showing the message only in debug mode; a discarded step names its cause here
    /// regardless, since the master gets no other explanation.
    ///
    /// FMI 3.0 (2.3, fmi3InstantiateCoSimulation): "If loggingOn == fmi3False, then any logging
    /// is disabled and the logMessage callback function is not called by the FMU"; every
    /// category follows `loggingOn` and `fmi3SetDebugLogging`.
    pub fn is_enabled(&self, category: Category) -> bool {
        let on = self.index(category).is_some_and(|i| self.enabled[i]);
        match self.sink {
            Sink::Fmi2 { .. } => category.is_status() || on,
            Sink::Fmi3 { callback, .. } => callback.is_some() && on,
        }
    }

    /// Sends `message` whatever the switches say, if there is a callback: the reason an
    /// instantiation failed, which the standards want logged (FMI 3.0, 2.3: "If a null pointer
    /// is returned, then instantiation failed. In that case, logMessage is called with
    /// detailed information about the reason").
    pub fn log_always(&self, status: Status, category: Category, message: &str) {
        self.send(status, category, message);
    }

    /// Sends `message`, with `#` doubled (the standards' escape character): FMI 2.0 as
    /// `logger(env, instanceName, status, category, "%s", message)`, so that the text is never
    /// read as a format; FMI 3.0 as `logMessage(env, status, category, message)`.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if self.is_enabled(category) {
            self.send(status, category, message);
        }
    }

    fn send(&self, status: Status, category: Category, message: &str) {
        let escaped = message.replace('#', "##");
        let text = to_c_string(&escaped);
        let fallback;
        let category = match self.index(category) {
            Some(i) => self.category_names[i].as_ptr(),
            None => {
                fallback = to_c_string(category.name());
                fallback.as_ptr()
            }
        };
        // SAFETY: the importer's callback, called with valid C strings that outlive the call.
        unsafe {
            match self.sink {
                Sink::Fmi2 {
                    callback,
                    environment,
                } => callback(
                    environment,
                    self.instance_name.as_ptr(),
                    status as libc::c_int,
                    category,
                    c"%s".as_ptr(),
                    text.as_ptr(),
                ),
                Sink::Fmi3 {
                    callback: Some(callback),
                    environment,
                } => callback(environment, status, category, text.as_ptr()),
                Sink::Fmi3 { callback: None, .. } => {}
            }
        }
    }
}

/// A C string of `s`, with any interior NUL shown as U+FFFD.
pub fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).expect("NULs were replaced")
}
