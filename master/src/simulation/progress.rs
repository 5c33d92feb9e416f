//! The progress bar of a run longer than a second, on a terminal.

use std::time::{Duration, Instant};

/// A progress bar, shown once a run has lasted a second (on a terminal).
pub(super) struct Progress {
    bar: Option<indicatif::ProgressBar>,
    enabled: bool,
    started: Instant,
    total: u64,
}

impl Progress {
    /// For a run of `total` steps; `enabled`: [`super::RunOptions::progress`].
    pub(super) fn new(enabled: bool, total: u64) -> Progress {
        Progress {
            bar: None,
            enabled,
            started: Instant::now(),
            total,
        }
    }

    /// At step `n` (checks the clock every 256 steps).
    pub(super) fn tick(&mut self, n: u64) {
        if !self.enabled || !n.is_multiple_of(256) {
            return;
        }
        if self.bar.is_none() && self.started.elapsed() > Duration::from_secs(1) {
            use std::io::IsTerminal;
            if std::io::stderr().is_terminal() {
                let bar = indicatif::ProgressBar::new(self.total);
                bar.set_style(
                    indicatif::ProgressStyle::with_template(
                        "{bar:40} {pos}/{len} steps, {elapsed} elapsed, {eta} left",
                    )
                    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
                );
                self.bar = Some(bar);
            } else {
                self.enabled = false;
            }
        }
        if let Some(b) = &self.bar {
            b.set_position(n);
        }
    }

    /// Clears the bar at the end of the run.
    pub(super) fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
