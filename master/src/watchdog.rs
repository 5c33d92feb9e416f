//! A per-call time limit (`--call-time-limit`). The stepping thread marks each
//! FMI call it makes; a run with a limit steps on its own thread while the
//! calling thread watches, and when one call outlasts the limit the watcher
//! stops the run: it closes the results at the last finished row, writes the
//! summary with the error and returns. A call that never returns cannot be
//! interrupted, so its thread and its instances are abandoned: never called
//! again, never freed (a process that exits takes them with it).

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard};
use std::time::{Duration, Instant};

use crate::error::MasterError;
use crate::results::{Recorder, SignalStats};

/// The FMI call in progress.
#[derive(Clone, Copy, Debug)]
pub struct ActiveCall {
    /// Index of the component in the system.
    pub component: usize,
    /// The FMI function.
    pub call: &'static str,
    /// Simulation time of the call.
    pub time: f64,
    /// When it was entered.
    pub since: Instant,
}

/// Marks FMI calls for the watcher.
#[derive(Debug, Default)]
pub struct Watch {
    active: Mutex<Option<ActiveCall>>,
}

impl Watch {
    /// A call of `component` begins.
    pub fn enter(&self, component: usize, call: &'static str, time: f64) {
        *lock(&self.active) = Some(ActiveCall {
            component,
            call,
            time,
            since: Instant::now(),
        });
    }

    /// The call returned.
    pub fn leave(&self) {
        *lock(&self.active) = None;
    }

    /// The call in progress if it has lasted longer than `limit`.
    pub fn overdue(&self, limit: Duration) -> Option<ActiveCall> {
        lock(&self.active).filter(|a| a.since.elapsed() > limit)
    }
}

/// What the stepping thread shares with the watcher: the results and how far
/// the run got.
#[derive(Default)]
pub struct Shared {
    recorder: Mutex<Option<Recorder>>,
    abandoned: AtomicBool,
    steps: AtomicU64,
    /// The watch, when the run has a time limit.
    pub watch: Option<std::sync::Arc<Watch>>,
}

/// The stepping loop's way to the results file. Unwatched, it holds the file
/// for the whole loop: nobody else takes it then, and a row costs no lock.
/// Watched, each row takes the lock, so that the watcher can close the file
/// while the stepping thread is stuck in a call.
pub struct Rows<'a> {
    shared: &'a Shared,
    held: Option<MutexGuard<'a, Option<Recorder>>>,
}

impl Rows<'_> {
    /// Appends the row of `signals[i]` for each `i` of `which` (see
    /// [`Shared::row`] and [`Recorder::row_of`]).
    #[inline(always)]
    pub fn row(&mut self, t: f64, signals: &[f64], which: &[usize]) -> Result<(), MasterError> {
        match &mut self.held {
            Some(held) => match held.as_mut() {
                Some(r) => r.row_of(t, signals, which),
                None => Ok(()),
            },
            None => self.shared.row(t, which.iter().map(|i| signals[*i])),
        }
    }
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

fn flush(r: &mut Option<Recorder>) -> BTreeMap<String, SignalStats> {
    match r.as_mut() {
        Some(r) => {
            // Keep what was computed, whatever happened.
            let _ = r.flush();
            r.stats()
        }
        None => BTreeMap::new(),
    }
}

impl Shared {
    /// Shared state of a run, watched or not.
    pub fn new(watched: bool) -> Shared {
        Shared {
            watch: watched.then(Default::default),
            ..Shared::default()
        }
    }

    /// Installs the results file.
    pub fn set_recorder(&self, r: Recorder) {
        *lock(&self.recorder) = Some(r);
    }

    /// Appends a row, unless the watcher has closed the results.
    pub fn row(&self, t: f64, values: impl Iterator<Item = f64>) -> Result<(), MasterError> {
        let mut r = lock(&self.recorder);
        if self.abandoned.load(Ordering::Relaxed) {
            return Err(MasterError::system(
                "the run was stopped by the call time limit",
            ));
        }
        match r.as_mut() {
            Some(r) => r.row(t, values),
            None => Ok(()),
        }
    }

    /// Where the stepping loop writes its rows (see [`Rows`]).
    pub fn rows(&self) -> Rows<'_> {
        Rows {
            shared: self,
            held: self.watch.is_none().then(|| lock(&self.recorder)),
        }
    }

    /// Flushes the results and returns their statistics (empty without a file).
    pub fn close(&self) -> BTreeMap<String, SignalStats> {
        flush(&mut lock(&self.recorder))
    }

    /// The watcher's stop: no row is written after this returns, and the
    /// stepping thread, should it ever come back, writes no summary.
    pub fn abandon(&self) -> BTreeMap<String, SignalStats> {
        let mut r = lock(&self.recorder);
        self.abandoned.store(true, Ordering::Relaxed);
        flush(&mut r)
    }

    /// Whether the watcher stopped the run.
    pub fn is_abandoned(&self) -> bool {
        self.abandoned.load(Ordering::Relaxed)
    }

    /// Base steps completed.
    pub fn steps(&self) -> u64 {
        self.steps.load(Ordering::Relaxed)
    }

    /// Records that `n` base steps are complete.
    pub fn set_steps(&self, n: u64) {
        self.steps.store(n, Ordering::Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_call_is_overdue_only_while_it_lasts_past_the_limit() {
        let w = Watch::default();
        assert!(w.overdue(Duration::ZERO).is_none());
        w.enter(2, "fmi2DoStep", 0.5);
        std::thread::sleep(Duration::from_millis(5));
        let a = w.overdue(Duration::from_millis(1)).expect("overdue");
        assert_eq!((a.component, a.call, a.time), (2, "fmi2DoStep", 0.5));
        assert!(w.overdue(Duration::from_secs(60)).is_none());
        w.leave();
        assert!(w.overdue(Duration::ZERO).is_none());
    }

    #[test]
    fn no_row_after_abandonment() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.csv");
        let s = Shared::new(true);
        s.set_recorder(Recorder::create(&p, vec!["a.y".into()]).unwrap());
        s.row(0.0, [1.0].into_iter()).unwrap();
        let stats = s.abandon();
        assert_eq!(stats["a.y"].final_value, 1.0);
        assert!(s.row(0.5, [2.0].into_iter()).is_err());
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "time,a.y\n0,1\n");
    }
}
