//! Logging through the importer's variadic `fmi2CallbackLogger`, filtered by the
//! log categories of the model description and `fmi2SetDebugLogging`.

use std::ffi::CString;

use crate::ffi::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Status};

/// The standard categories this layer logs in; each must be declared in the
/// model description's `<LogCategories>` (`armc-fmi2-xml` checks it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// `logEvents`: life cycle, initialisation, parameter changes.
    Events,
    /// `logStatusWarning`
    StatusWarning,
    /// `logStatusDiscard`
    StatusDiscard,
    /// `logStatusError`
    StatusError,
    /// `logStatusFatal`
    StatusFatal,
}

/// The names of the categories every model description declares.
pub const REQUIRED_CATEGORIES: [&str; 6] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logAll",
];

impl Category {
    /// The category's name in the model description.
    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::StatusWarning => "logStatusWarning",
            Category::StatusDiscard => "logStatusDiscard",
            Category::StatusError => "logStatusError",
            Category::StatusFatal => "logStatusFatal",
        }
    }

    /// The category a message of `status` belongs to.
    pub fn for_status(status: Status) -> Category {
        match status {
            Status::Warning => Category::StatusWarning,
            Status::Discard => Category::StatusDiscard,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
            Status::Ok | Status::Pending => Category::Events,
        }
    }
}

/// The importer's logger and the instance's logging settings.
#[derive(Debug)]
pub struct Logger {
    callback: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    categories: &'static [&'static str],
    logging_on: bool,
    enabled: Vec<bool>,
}

impl Logger {
    /// A logger for `instance_name`, with every category on when `logging_on`.
    pub fn new(
        callback: Fmi2CallbackLogger,
        environment: Fmi2ComponentEnvironment,
        instance_name: &str,
        categories: &'static [&'static str],
        logging_on: bool,
    ) -> Logger {
        Logger {
            callback,
            environment,
            instance_name: to_c_string(instance_name),
            categories,
            logging_on,
            enabled: vec![true; categories.len()],
        }
    }

    /// Whether debug logging is on at all.
    pub fn logging_on(&self) -> bool {
        self.logging_on
    }

    /// Whether a message of `category` would reach the importer. Errors and fatal
    /// errors always do: they explain a failed call. Other categories need logging
    /// on and the category, or `logAll`, enabled.
    pub fn is_enabled(&self, category: Category) -> bool {
        if matches!(category, Category::StatusError | Category::StatusFatal) {
            return true;
        }
        self.logging_on
            && (self.category_enabled(category.name()) || self.category_enabled("logAll"))
    }

    fn category_enabled(&self, name: &str) -> bool {
        self.categories
            .iter()
            .position(|c| *c == name)
            .is_some_and(|i| self.enabled[i])
    }

    /// `fmi2SetDebugLogging`: with no categories, `logging_on` applies to all of
    /// them; otherwise to the named ones, each of which must be declared.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), String> {
        let mut indices = Vec::with_capacity(categories.len());
        for name in categories {
            match self.categories.iter().position(|c| c == name) {
                Some(i) => indices.push(i),
                None => {
                    return Err(format!(
                        "unknown log category '{name}' (declared: {})",
                        self.categories.join(", ")
                    ));
                }
            }
        }
        self.logging_on = logging_on;
        if indices.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = logging_on);
        } else {
            for i in indices {
                self.enabled[i] = logging_on;
            }
        }
        Ok(())
    }

    /// Sends `message` to the importer as `logger(env, name, status, category, "%s",
    /// message)` when its category is enabled.
    pub fn log(&self, status: Status, message: &str) {
        let category = Category::for_status(status);
        if !self.is_enabled(category) {
            return;
        }
        let Some(callback) = self.callback else {
            return;
        };
        let category = to_c_string(category.name());
        let message = to_c_string(message);
        // SAFETY: the importer promised a logger with the fmi2CallbackLogger
        // signature; the message goes in as the argument of a "%s" format, so no
        // text of ours is ever read as a format.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status.raw(),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// A C string of `text`, with any NUL byte written as `\0`.
pub fn to_c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\\0")).expect("NUL bytes were replaced")
}

#[cfg(test)]
mod tests {
    use super::*;

    const CATEGORIES: &[&str] = &REQUIRED_CATEGORIES;

    #[test]
    fn errors_always_enabled_events_follow_logging_on() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "i", CATEGORIES, false);
        assert!(l.is_enabled(Category::StatusError));
        assert!(!l.is_enabled(Category::Events));
        l.set_debug_logging(true, &[]).unwrap();
        assert!(l.is_enabled(Category::Events));
        l.set_debug_logging(false, &["logEvents", "logAll"])
            .unwrap();
        l.logging_on = true;
        assert!(!l.is_enabled(Category::Events));
        assert!(l.is_enabled(Category::StatusWarning));
    }

    #[test]
    fn unknown_category_is_rejected_and_changes_nothing() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "i", CATEGORIES, true);
        let e = l
            .set_debug_logging(false, &["logEvents", "nope"])
            .unwrap_err();
        assert!(e.contains("'nope'"), "{e}");
        assert!(l.logging_on());
        assert!(l.is_enabled(Category::Events));
    }

    #[test]
    fn nul_bytes_survive_as_text() {
        assert_eq!(to_c_string("a\0b").to_str().unwrap(), "a\\0b");
    }
}
