//! Pacing a run to the wall clock (`armc run --real-time [FACTOR]`).
//!
//! Communication point n is due at `t_start + n·h/FACTOR` on the monotonic
//! clock: absolute deadlines, computed from n each time, never accumulated,
//! so that no rounding drifts. The master waits until point n is due before
//! it exchanges the values of t_n (it never runs early: it sleeps to a
//! little before the deadline and spins the rest), then steps to n + 1. The
//! step's lateness is its finish minus point n's deadline; it misses when it
//! finishes after point n + 1 was due. What a miss does is
//! [`Overrun`]'s: go on (the next steps run at once until the run has caught
//! up), skip the deadlines already passed (the schedule moves on to the next
//! period boundary, so the run falls behind the clock rather than catching up
//! in a burst), or stop the run.
//!
//! Before pacing starts the process asks for what a real-time loop wants:
//! its memory locked (`mlockall`) and the `SCHED_FIFO` policy; refusals (an
//! unprivileged user, a container) are reported, not fatal.

use std::time::{Duration, Instant};

use armc_device_protocol::process::ProcessSetup;
use serde::Serialize;

use crate::error::MasterError;

/// The file beside `summary.json` that holds each paced step's lateness.
pub const LATENESS: &str = "lateness.csv";

/// What a step that finishes after the next point was due does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Overrun {
    /// Go on: the following steps start at once until the run has caught up.
    Continue,
    /// Drop the deadlines already passed: the next point is due at the next
    /// period boundary after the late step's finish.
    Skip,
    /// Stop the run with an error naming the step and its time.
    Stop,
}

impl std::str::FromStr for Overrun {
    type Err = String;
    fn from_str(s: &str) -> Result<Overrun, String> {
        match s {
            "continue" => Ok(Overrun::Continue),
            "skip" => Ok(Overrun::Skip),
            "stop" => Ok(Overrun::Stop),
            _ => Err(format!("--overrun '{s}': continue, skip or stop")),
        }
    }
}

/// How a run is paced: simulated seconds per wall-clock second, and what a
/// missed deadline does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RealTime {
    /// Simulated seconds per wall-clock second (1: real time).
    pub factor: f64,
    /// What a miss does.
    pub overrun: Overrun,
}

/// The spin before a deadline: sleeping wakes up to about this late on a
/// loaded Linux machine, so the last stretch is spent polling the clock.
const SPIN: Duration = Duration::from_micros(200);

/// A missed deadline under [`Overrun::Stop`]: the step from point `n`
/// finished `late` after point n + 1 was due.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Miss {
    /// The point the late step started from.
    pub n: u64,
    /// How long after point n + 1's deadline it finished.
    pub late: Duration,
}

impl Miss {
    /// The run's error: the step's start time `t0 + n·h`, and by how much
    /// it missed.
    pub fn error(&self, t0: f64, h: f64) -> MasterError {
        let t = t0 + self.n as f64 * h;
        MasterError {
            component: None,
            call: None,
            time: Some(t),
            message: format!(
                "real time: the step from t = {t} s finished {:.1} µs after t = {} s was due \
                 (--overrun stop); the results up to t = {t} s are kept",
                self.late.as_secs_f64() * 1e6,
                t + h
            ),
        }
    }
}

/// The schedule of a paced run and what it measured.
#[derive(Debug)]
pub struct Pacer {
    start: Instant,
    /// Wall-clock seconds per base step: h / factor.
    period: f64,
    /// Deadlines dropped by [`Overrun::Skip`].
    skipped: u64,
    overrun: Overrun,
    /// Each step's lateness (s).
    lateness: Vec<f64>,
    misses: u64,
    run: u64,
    longest_run: u64,
    process: ProcessSetup,
}

impl Pacer {
    /// A schedule of base step `h` (s) paced by `rt`, starting now, after the
    /// process has asked for locked memory and `SCHED_FIFO`.
    pub fn new(h: f64, rt: RealTime, n_steps: u64) -> Result<Pacer, String> {
        if !(rt.factor.is_finite() && rt.factor > 0.0) {
            return Err(format!(
                "--real-time {}: the factor must be a positive number",
                rt.factor
            ));
        }
        let process = ProcessSetup::ask();
        Ok(Pacer {
            start: Instant::now(),
            period: h / rt.factor,
            skipped: 0,
            overrun: rt.overrun,
            lateness: Vec::with_capacity(usize::try_from(n_steps.min(1 << 24)).unwrap_or(0)),
            misses: 0,
            run: 0,
            longest_run: 0,
            process,
        })
    }

    /// Starts the schedule now: point 0 is due at once.
    pub fn restart(&mut self) {
        self.start = Instant::now();
        self.skipped = 0;
        self.lateness.clear();
        (self.misses, self.run, self.longest_run) = (0, 0, 0);
    }

    /// Writes each step's lateness to `path`: `step,lateness_us`, a row per
    /// step (`armc plot PATH --vars lateness_us --histogram` draws them).
    pub fn write_lateness(&self, path: &std::path::Path) -> Result<(), MasterError> {
        let mut text = String::with_capacity(16 * self.lateness.len() + 20);
        text.push_str("step,lateness_us\n");
        for (n, l) in self.lateness.iter().enumerate() {
            text.push_str(&format!("{n},{}\n", l * 1e6));
        }
        std::fs::write(path, text)
            .map_err(|e| MasterError::system(format!("{}: {e}", path.display())))
    }

    /// When point `n` is due.
    fn due(&self, n: u64) -> Instant {
        self.start + Duration::from_secs_f64((n + self.skipped) as f64 * self.period)
    }

    /// Returns once point `n` is due, never before.
    pub fn wait(&self, n: u64) {
        let due = self.due(n);
        let now = Instant::now();
        if due > now + SPIN {
            std::thread::sleep(due - now - SPIN);
        }
        while Instant::now() < due {
            std::hint::spin_loop();
        }
    }

    /// Records the step from point `n`, finished now; under
    /// [`Overrun::Stop`] a miss is an error.
    pub fn finished(&mut self, n: u64) -> Result<(), Miss> {
        let now = Instant::now();
        let lateness = now.saturating_duration_since(self.due(n));
        self.lateness.push(lateness.as_secs_f64());
        let next = self.due(n + 1);
        if now <= next {
            self.run = 0;
            return Ok(());
        }
        self.misses += 1;
        self.run += 1;
        self.longest_run = self.longest_run.max(self.run);
        match self.overrun {
            Overrun::Continue => Ok(()),
            Overrun::Skip => {
                // The next period boundary after now, for point n + 1.
                let elapsed = now.duration_since(self.start).as_secs_f64();
                let boundary = (elapsed / self.period).ceil() as u64;
                self.skipped = boundary.saturating_sub(n + 1).max(self.skipped);
                Ok(())
            }
            Overrun::Stop => Err(Miss {
                n,
                late: now - next,
            }),
        }
    }

    /// What the run measured.
    pub fn report(&self, rt: RealTime) -> RealTimeReport {
        let mut l = self.lateness.clone();
        l.sort_by(f64::total_cmp);
        let us = |q: f64| {
            if l.is_empty() {
                0.0
            } else {
                // The nearest-rank percentile: the smallest value with at
                // least q of the steps at or below it.
                let k = ((q * l.len() as f64).ceil() as usize).clamp(1, l.len());
                l[k - 1] * 1e6
            }
        };
        RealTimeReport {
            factor: rt.factor,
            overrun: rt.overrun,
            period_us: self.period * 1e6,
            steps: l.len() as u64,
            lateness_us: Percentiles {
                p50: us(0.5),
                p99: us(0.99),
                p99_9: us(0.999),
                max: us(1.0),
            },
            misses: self.misses,
            longest_miss_run: self.longest_run,
            deadlines_skipped: self.skipped,
            memory_locked: self.process.memory_locked.is_ok(),
            memory_lock_error: self.process.memory_locked.clone().err(),
            scheduling: self.process.scheduling.clone(),
        }
    }

    /// Each step's lateness (s), in step order.
    pub fn lateness(&self) -> &[f64] {
        &self.lateness
    }
}

/// Lateness percentiles (µs).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Percentiles {
    /// The median.
    pub p50: f64,
    /// The 99th percentile.
    pub p99: f64,
    /// The 99.9th percentile.
    pub p99_9: f64,
    /// The largest.
    pub max: f64,
}

/// What a paced run kept: summary.json's `real_time`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RealTimeReport {
    /// Simulated seconds per wall-clock second asked for.
    pub factor: f64,
    /// What a miss did.
    pub overrun: Overrun,
    /// Wall-clock time per base step (µs).
    pub period_us: f64,
    /// Steps paced.
    pub steps: u64,
    /// Each step's finish minus its deadline, in percentiles (µs).
    pub lateness_us: Percentiles,
    /// Steps that finished after the next point was due.
    pub misses: u64,
    /// The longest run of consecutive misses.
    pub longest_miss_run: u64,
    /// Deadlines dropped by `--overrun skip`.
    pub deadlines_skipped: u64,
    /// Whether `mlockall` locked the process's memory.
    pub memory_locked: bool,
    /// Why not, if it did not.
    pub memory_lock_error: Option<String>,
    /// The scheduling policy the process runs under, and why not
    /// `SCHED_FIFO` if it was refused.
    pub scheduling: String,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rt(overrun: Overrun) -> RealTime {
        RealTime {
            factor: 1.0,
            overrun,
        }
    }

    #[test]
    fn pacing_never_runs_early() {
        // 1 ms periods: each wait returns at or after its point's deadline,
        // which is start + n·h exactly (absolute, not accumulated).
        let p = Pacer::new(0.001, rt(Overrun::Continue), 30).unwrap();
        for n in 0..30 {
            p.wait(n);
            let now = Instant::now();
            assert!(
                now >= p.start + Duration::from_secs_f64(n as f64 * 0.001),
                "{n}"
            );
        }
        assert!(p.start.elapsed() >= Duration::from_millis(29));
        // A factor of 10 makes the period a tenth.
        let fast = Pacer::new(
            0.001,
            RealTime {
                factor: 10.0,
                ..rt(Overrun::Continue)
            },
            1,
        )
        .unwrap();
        assert_eq!(fast.due(10) - fast.start, Duration::from_secs_f64(0.001));
    }

    #[test]
    fn misses_are_counted_and_each_overrun_does_what_it_says() {
        // A 1 ms schedule whose steps 3 and 4 take 3.5 ms: each finishes
        // after the next point was due (a run of two misses).
        for overrun in [Overrun::Continue, Overrun::Skip, Overrun::Stop] {
            let mut p = Pacer::new(0.001, rt(overrun), 10).unwrap();
            let mut stopped = None;
            for n in 0..10 {
                p.wait(n);
                if n == 3 || n == 4 {
                    std::thread::sleep(Duration::from_micros(3500));
                }
                if let Err(m) = p.finished(n) {
                    stopped = Some(m);
                    break;
                }
            }
            let r = p.report(rt(overrun));
            match overrun {
                Overrun::Stop => {
                    let m = stopped.expect("a miss stops the run");
                    assert_eq!(m.n, 3);
                    assert!(m.late >= Duration::from_micros(2500), "{m:?}");
                    assert_eq!((r.misses, r.steps), (1, 4));
                }
                Overrun::Continue => {
                    assert!(stopped.is_none());
                    assert!(r.misses >= 2 && r.longest_miss_run >= 2, "{r:?}");
                    assert_eq!(r.deadlines_skipped, 0);
                }
                Overrun::Skip => {
                    // Dropped deadlines: step 3's finish (3 + 3.5 ms) is past
                    // point 4's and 5's deadlines; the schedule moved on.
                    assert!(r.misses >= 2, "{r:?}");
                    assert!(r.deadlines_skipped >= 3, "{r:?}");
                }
            }
            assert!(r.lateness_us.max >= 3500.0, "{r:?}");
            assert!(
                r.lateness_us.p50 <= r.lateness_us.p99 && r.lateness_us.p99 <= r.lateness_us.max
            );
        }
    }

    #[test]
    fn percentiles_are_nearest_rank() {
        let mut p = Pacer::new(1.0, rt(Overrun::Continue), 0).unwrap();
        p.lateness = (1..=1000).map(|k| k as f64 * 1e-6).collect();
        let r = p.report(rt(Overrun::Continue));
        let got = [
            r.lateness_us.p50,
            r.lateness_us.p99,
            r.lateness_us.p99_9,
            r.lateness_us.max,
        ];
        for (g, want) in got.iter().zip([500.0, 990.0, 999.0, 1000.0]) {
            assert!((g - want).abs() < 1e-9, "{got:?}");
        }
        assert!(
            Pacer::new(
                0.001,
                RealTime {
                    factor: 0.0,
                    ..rt(Overrun::Stop)
                },
                1
            )
            .is_err()
        );
        assert_eq!("skip".parse::<Overrun>(), Ok(Overrun::Skip));
        assert!("later".parse::<Overrun>().is_err());
    }
}
