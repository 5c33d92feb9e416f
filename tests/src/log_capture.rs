//! A process-wide `log` logger that records every message. The fmi crate's
//! logger callback forwards FMU log lines to the `log` crate with the instance
//! name as target (NOTES section 3), so tests give each instance a unique name
//! and read back what the FMU said.

use std::sync::{Mutex, OnceLock};

/// One recorded log line.
#[derive(Clone, Debug)]
pub struct Line {
    /// The `log` target: the FMU instance name for FMU messages.
    pub target: String,
    /// The level the fmi crate mapped the FMU status to.
    pub level: log::Level,
    /// The message text.
    pub message: String,
}

struct Capture {
    lines: Mutex<Vec<Line>>,
}

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata<'_>) -> bool {
        true
    }

    fn log(&self, record: &log::Record<'_>) {
        let line = Line {
            target: record.target().to_owned(),
            level: record.level(),
            message: record.args().to_string(),
        };
        self.lines
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .push(line);
    }

    fn flush(&self) {}
}

static CAPTURE: OnceLock<&'static Capture> = OnceLock::new();

fn capture() -> &'static Capture {
    CAPTURE.get_or_init(|| {
        let c: &'static Capture = Box::leak(Box::new(Capture {
            lines: Mutex::new(Vec::new()),
        }));
        // Only the first call in a process installs it.
        let _ = log::set_logger(c);
        log::set_max_level(log::LevelFilter::Trace);
        c
    })
}

/// Installs the capturing logger (idempotent).
pub fn install() {
    capture();
}

/// Every line logged with target `instance` so far.
pub fn lines_of(instance: &str) -> Vec<Line> {
    capture()
        .lines
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .iter()
        .filter(|l| l.target == instance)
        .cloned()
        .collect()
}

/// Whether some line of `instance` contains every one of `parts`.
pub fn logged(instance: &str, parts: &[&str]) -> bool {
    lines_of(instance)
        .iter()
        .any(|l| parts.iter().all(|p| l.message.contains(p)))
}

/// Keeps only the lines whose target `keep` accepts (a long run's memory).
pub fn retain(keep: impl Fn(&str) -> bool) {
    capture()
        .lines
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .retain(|l| keep(&l.target));
}
