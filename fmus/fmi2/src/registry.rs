//! The addresses of a shared library's live instances, checked on every call
//! before a component pointer is dereferenced. The first [`SLOTS`] live in
//! atomic slots, so that the check is a load or a few, with no lock (a
//! process usually holds one or two instances of an FMU); more go to a
//! locked set behind them.

use std::collections::BTreeSet;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Addresses kept in lock-free slots.
pub const SLOTS: usize = 32;

/// A set of non-zero addresses.
pub struct Registry {
    slots: [AtomicUsize; SLOTS],
    /// How many addresses are in `overflow`.
    overflowed: AtomicUsize,
    overflow: Mutex<BTreeSet<usize>>,
}

impl Default for Registry {
    fn default() -> Registry {
        Registry::new()
    }
}

impl Registry {
    /// An empty registry.
    pub const fn new() -> Registry {
        Registry {
            slots: [const { AtomicUsize::new(0) }; SLOTS],
            overflowed: AtomicUsize::new(0),
            overflow: Mutex::new(BTreeSet::new()),
        }
    }

    fn overflow(&self) -> std::sync::MutexGuard<'_, BTreeSet<usize>> {
        // The set stays consistent even if a holder panicked: insert/remove are atomic.
        self.overflow.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Adds `addr` (non-zero, not yet in the set).
    pub fn insert(&self, addr: usize) {
        debug_assert_ne!(addr, 0);
        for s in &self.slots {
            if s.compare_exchange(0, addr, Ordering::AcqRel, Ordering::Relaxed)
                .is_ok()
            {
                return;
            }
        }
        let mut o = self.overflow();
        o.insert(addr);
        self.overflowed.store(o.len(), Ordering::Release);
    }

    /// Whether `addr` is in the set.
    pub fn contains(&self, addr: usize) -> bool {
        addr != 0
            && (self.slots.iter().any(|s| s.load(Ordering::Acquire) == addr)
                || (self.overflowed.load(Ordering::Acquire) > 0 && self.overflow().contains(&addr)))
    }

    /// Removes `addr`; false if it was not in the set (so of two removals
    /// of one address exactly one succeeds).
    pub fn remove(&self, addr: usize) -> bool {
        if addr == 0 {
            return false;
        }
        for s in &self.slots {
            if s.compare_exchange(addr, 0, Ordering::AcqRel, Ordering::Relaxed)
                .is_ok()
            {
                return true;
            }
        }
        let mut o = self.overflow();
        let removed = o.remove(&addr);
        if o.is_empty() {
            // An emptied BTreeSet keeps its root node; a new one holds no
            // memory, so nothing is left behind when the library is unloaded.
            *o = BTreeSet::new();
        }
        self.overflowed.store(o.len(), Ordering::Release);
        removed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slots_and_overflow_hold_what_was_inserted_and_nothing_else() {
        let r = Registry::new();
        let addrs: Vec<usize> = (1..=(SLOTS + 10)).map(|i| i * 16).collect();
        for a in &addrs {
            r.insert(*a);
        }
        assert!(addrs.iter().all(|a| r.contains(*a)));
        assert!(!r.contains(8) && !r.contains(0));
        // Remove every other one, from the slots and from the overflow.
        for a in addrs.iter().step_by(2) {
            assert!(r.remove(*a));
            assert!(!r.remove(*a), "a second removal of {a} fails");
        }
        for (i, a) in addrs.iter().enumerate() {
            assert_eq!(r.contains(*a), i % 2 == 1, "{a}");
        }
        // Freed slots are reused.
        r.insert(7);
        assert!(r.contains(7));
        assert!(r.slots.iter().any(|s| s.load(Ordering::Relaxed) == 7));
        for a in addrs.iter().skip(1).step_by(2).chain([&7]) {
            assert!(r.remove(*a));
        }
        assert!(r.slots.iter().all(|s| s.load(Ordering::Relaxed) == 0));
        assert_eq!(r.overflowed.load(Ordering::Relaxed), 0);
    }

    #[test]
    fn concurrent_inserts_and_removes_keep_the_set() {
        // Four threads, each inserting and removing its own 1,000 addresses
        // (more than the slots between them): none is lost or doubled.
        let r = std::sync::Arc::new(Registry::new());
        let handles: Vec<_> = (0..4usize)
            .map(|t| {
                let r = r.clone();
                std::thread::spawn(move || {
                    for i in 0..1000usize {
                        let a = (t * 1_000_000 + i + 1) * 8;
                        r.insert(a);
                        assert!(r.contains(a));
                        if i % 3 == 0 {
                            assert!(r.remove(a));
                            assert!(!r.contains(a));
                        }
                    }
                })
            })
            .collect();
        for h in handles {
            h.join().unwrap();
        }
        for t in 0..4usize {
            for i in 0..1000usize {
                let a = (t * 1_000_000 + i + 1) * 8;
                assert_eq!(r.contains(a), i % 3 != 0);
            }
        }
    }
}
