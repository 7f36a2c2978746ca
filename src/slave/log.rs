//! The logging sink: the importer's callback (wrapped by the ABI layer) behind the categories
//! the model descriptions declare, with a version-neutral [`Severity`].
//!
//! Warnings, errors and fatal errors are always passed on: the status returned with them says
//! the logger was called (FMI 2.0 §2.1.3; FMI 3.0 the same, as the Reference FMUs do), also
//! with loggingOn = false. Events and discard messages are shown only as loggingOn and
//! fmi2/fmi3SetDebugLogging say ("otherwise, logger should not show a message").

use super::Fault;

/// How serious a message is. The numbers are the fmi2Status and fmi3Status of the same name
/// (Info is their OK), so both ABI layers pass it on as it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Severity {
    Info = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

/// Log categories (declared in both model descriptions by build.rs under these names).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events,
    StatusWarning,
    StatusDiscard,
    StatusError,
    StatusFatal,
}

impl Category {
    pub const ALL: [Category; 5] = [
        Category::Events,
        Category::StatusWarning,
        Category::StatusDiscard,
        Category::StatusError,
        Category::StatusFatal,
    ];

    pub const fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::StatusWarning => "logStatusWarning",
            Category::StatusDiscard => "logStatusDiscard",
            Category::StatusError => "logStatusError",
            Category::StatusFatal => "logStatusFatal",
        }
    }

    pub const fn of(severity: Severity) -> Category {
        match severity {
            Severity::Info => Category::Events,
            Severity::Warning => Category::StatusWarning,
            Severity::Discard => Category::StatusDiscard,
            Severity::Error => Category::StatusError,
            Severity::Fatal => Category::StatusFatal,
        }
    }
}

/// The meta category that switches every category.
pub const LOG_ALL: &str = "logAll";

/// Where messages go: (severity, category, message). The ABI layer wraps the importer's
/// callback in one.
pub type LogSink = Box<dyn Fn(Severity, &str, &str)>;

/// The importer's logger, filtered by the debug-logging settings.
pub struct Logger {
    sink: LogSink,
    enabled: [bool; Category::ALL.len()],
}

impl Logger {
    pub fn new(sink: LogSink, logging_on: bool) -> Self {
        Logger {
            sink,
            enabled: [logging_on; Category::ALL.len()],
        }
    }

    pub fn enabled(&self, category: Category) -> bool {
        matches!(
            category,
            Category::StatusWarning | Category::StatusError | Category::StatusFatal
        ) || self.enabled[category as usize]
    }

    pub fn log(&self, severity: Severity, message: &str) {
        let category = Category::of(severity);
        if self.enabled(category) {
            (self.sink)(severity, category.name(), message);
        }
    }

    /// A debug message, formatted only when `logEvents` is on.
    pub fn event(&self, message: impl FnOnce() -> String) {
        if self.enabled(Category::Events) {
            (self.sink)(Severity::Info, Category::Events.name(), &message());
        }
    }

    /// fmi2/fmi3SetDebugLogging: without categories every category is switched; with
    /// categories, `on` enables exactly those (the others are switched off) and `!on` disables
    /// those. An unknown name changes nothing and is an error naming it and the valid ones.
    pub fn configure(&mut self, on: bool, names: &[&str]) -> Result<(), Fault> {
        let mut listed = [names.is_empty(); Category::ALL.len()];
        for &name in names {
            if name == LOG_ALL {
                listed = [true; Category::ALL.len()];
            } else if let Some(cat) = Category::ALL.iter().find(|k| k.name() == name) {
                listed[*cat as usize] = true;
            } else {
                let known: Vec<&str> = Category::ALL.iter().map(|k| k.name()).collect();
                return Err(Fault::error(format!(
                    "unknown log category \"{name}\"; the categories are {}, {LOG_ALL}",
                    known.join(", ")
                )));
            }
        }
        for (enabled, listed) in self.enabled.iter_mut().zip(listed) {
            if on {
                *enabled = listed;
            } else if listed {
                *enabled = false;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    #[test]
    fn warnings_and_errors_always_pass_the_categories_filter_the_rest() {
        let log = Rc::new(RefCell::new(Vec::<String>::new()));
        let sink = log.clone();
        // loggingOn = false
        let mut logger = Logger::new(
            Box::new(move |_, _, m| sink.borrow_mut().push(m.to_string())),
            false,
        );
        let all = |logger: &Logger| {
            logger.event(|| "event".into());
            for (severity, text) in [
                (Severity::Warning, "warning"),
                (Severity::Discard, "discard"),
                (Severity::Error, "error"),
            ] {
                logger.log(severity, text);
            }
        };
        let logged = || -> Vec<String> { log.borrow_mut().drain(..).collect() };
        // FMI 2.0 §2.1.3: a returned fmi2Warning or fmi2Error has called the logger.
        all(&logger);
        assert_eq!(logged(), ["warning", "error"]);
        logger.configure(true, &[]).unwrap();
        all(&logger);
        assert_eq!(logged(), ["event", "warning", "discard", "error"]);
        // On with categories: only those from then on.
        logger.configure(true, &["logStatusDiscard"]).unwrap();
        all(&logger);
        assert_eq!(logged(), ["warning", "discard", "error"]);
        logger.configure(true, &["logEvents"]).unwrap();
        all(&logger);
        assert_eq!(logged(), ["event", "warning", "error"]);
        // Off with categories: those off, the others as they were.
        logger.configure(true, &[LOG_ALL]).unwrap();
        logger.configure(false, &["logEvents"]).unwrap();
        all(&logger);
        assert_eq!(logged(), ["warning", "discard", "error"]);
        // An unknown category changes nothing and names itself and the valid ones.
        let err = logger.configure(false, &["logStatusDiscard", "nonsense"]);
        assert!(
            matches!(&err, Err(f) if f.message.contains("\"nonsense\"")
                && f.message.contains("logEvents, logStatusWarning, logStatusDiscard, logStatusError, logStatusFatal, logAll")),
            "{err:?}"
        );
        all(&logger);
        assert_eq!(logged(), ["warning", "discard", "error"]);
    }
}
