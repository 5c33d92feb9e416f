//! What a paced end of the exchange asks of the system: its memory locked
//! (`mlockall`) and the `SCHED_FIFO` policy (the master's `--real-time`,
//! `phantom-device`); refusals are reported, never fatal.

/// The `SCHED_FIFO` priority asked for: above every normal thread, below
/// the kernel's own real-time threads (which run at 50 and 99).
pub const FIFO_PRIORITY: i32 = 40;

/// What the process got from the system before pacing.
#[derive(Clone, Debug)]
pub struct ProcessSetup {
    /// Whether `mlockall` locked the process's memory, or why not.
    pub memory_locked: Result<(), String>,
    /// The scheduling policy the process runs under, and why not `SCHED_FIFO`
    /// if it was refused.
    pub scheduling: String,
}

impl ProcessSetup {
    #[cfg(target_os = "linux")]
    /// Asks for `mlockall` and `SCHED_FIFO` at [`FIFO_PRIORITY`] (Linux;
    /// elsewhere says that it did not ask).
    pub fn ask() -> ProcessSetup {
        let errno = || std::io::Error::last_os_error().to_string();
        // SAFETY: plain system calls on this process, no pointers kept.
        let memory_locked = if unsafe { libc::mlockall(libc::MCL_CURRENT | libc::MCL_FUTURE) } == 0
        {
            Ok(())
        } else {
            Err(format!("mlockall refused: {}", errno()))
        };
        let param = libc::sched_param {
            sched_priority: FIFO_PRIORITY,
        };
        // SAFETY: `param` lives across the call.
        let scheduling = if unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) } == 0 {
            format!("SCHED_FIFO, priority {FIFO_PRIORITY}")
        } else {
            format!("SCHED_OTHER (SCHED_FIFO refused: {})", errno())
        };
        ProcessSetup {
            memory_locked,
            scheduling,
        }
    }

    #[cfg(not(target_os = "linux"))]
    /// Asks for `mlockall` and `SCHED_FIFO` at [`FIFO_PRIORITY`] (Linux;
    /// elsewhere says that it did not ask).
    pub fn ask() -> ProcessSetup {
        ProcessSetup {
            memory_locked: Err("not asked: mlockall is Linux's here".into()),
            scheduling: "the system's default (SCHED_FIFO is asked for on Linux only)".into(),
        }
    }
}
