//! Value-reference lists a master sends again and again, remembered with what
//! checking them found.
//!
//! A co-simulation master sets and gets the same lists at every step: a
//! controller's 157 reference inputs, an estimator's 160 outputs. Checking a
//! list value by value (its references known, its variables settable in this
//! state, without a declared range) costs tens of instructions per value, far
//! more than moving the value. A list found before is recognised by comparing
//! it with the remembered one (a `memcmp`), and its values then move as the
//! runs of consecutive references it is made of (usually a few arrays), one
//! copy each. Only what does not depend on the values is remembered: every
//! value set is still checked (finite).

/// A run of consecutive value references in a list: where it starts in the
/// list, its first reference, its length.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Run {
    /// Index of the run's first reference in the list.
    pub start: usize,
    /// That reference.
    pub first: usize,
    /// Number of references.
    pub len: usize,
}

/// One remembered list.
#[derive(Clone, Debug, Default)]
struct Entry {
    /// What the list was checked for (the caller's key: direction, state).
    key: u8,
    vrs: Vec<u32>,
    runs: Vec<Run>,
    /// The set rules' flags of its variables, or-ed.
    flags: u8,
}

/// A few remembered lists, replaced in turn.
#[derive(Clone, Debug, Default)]
pub struct RunCache {
    entries: Vec<Entry>,
    next: usize,
}

impl RunCache {
    /// Lists shorter than this are checked value by value (as fast).
    pub const MIN_LEN: usize = 16;
    /// Lists remembered per instance.
    const CAPACITY: usize = 8;

    /// Which entry holds `vrs` remembered under `key`, if one does.
    #[inline]
    pub fn find(&self, key: u8, vrs: &[u32]) -> Option<usize> {
        if vrs.len() < Self::MIN_LEN {
            return None;
        }
        self.entries
            .iter()
            .position(|e| e.key == key && e.vrs == vrs)
    }

    /// The runs of entry `i` (from [`RunCache::find`]).
    pub fn runs(&self, i: usize) -> &[Run] {
        &self.entries[i].runs
    }

    /// The or-ed set-rule flags of entry `i`'s variables.
    pub fn flags(&self, i: usize) -> u8 {
        self.entries[i].flags
    }

    /// Remembers `vrs`, checked under `key`, with its variables' `flags`
    /// (reusing the oldest entry's memory once full).
    #[inline]
    pub fn insert(&mut self, key: u8, vrs: &[u32], flags: u8) {
        if vrs.len() >= Self::MIN_LEN {
            self.remember(key, vrs, flags);
        }
    }

    #[inline(never)]
    fn remember(&mut self, key: u8, vrs: &[u32], flags: u8) {
        if self.entries.len() < Self::CAPACITY {
            self.entries.push(Entry::default());
            self.next = self.entries.len() - 1;
        }
        let e = &mut self.entries[self.next];
        self.next = (self.next + 1) % Self::CAPACITY;
        e.key = key;
        e.flags = flags;
        e.vrs.clear();
        e.vrs.extend_from_slice(vrs);
        e.runs.clear();
        e.runs.extend(runs(vrs));
    }
}

/// The maximal runs of consecutive references in `vrs`, in order.
pub fn runs(vrs: &[u32]) -> impl Iterator<Item = Run> + '_ {
    let mut i = 0;
    std::iter::from_fn(move || {
        let first = *vrs.get(i)?;
        let start = i;
        i += 1;
        while i < vrs.len() && u64::from(vrs[i]) == u64::from(first) + (i - start) as u64 {
            i += 1;
        }
        Some(Run {
            start,
            first: first as usize,
            len: i - start,
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_list_is_its_runs_of_consecutive_references() {
        let r: Vec<Run> = runs(&[3, 4, 5, 9, 7, 8, u32::MAX, 0]).collect();
        let expect = [
            (0, 3, 3),
            (3, 9, 1),
            (4, 7, 2),
            (6, u32::MAX as usize, 1),
            (7, 0, 1),
        ];
        assert_eq!(r.len(), expect.len());
        for (run, (start, first, len)) in r.iter().zip(expect) {
            assert_eq!((run.start, run.first, run.len), (start, first, len));
        }
        assert_eq!(runs(&[]).count(), 0);
    }

    #[test]
    fn a_list_is_found_under_its_key_only_and_old_ones_give_way() {
        let list: Vec<u32> = (10..40).collect();
        let mut c = RunCache::default();
        assert!(c.find(1, &list).is_none());
        c.insert(1, &list, 4);
        let i = c.find(1, &list).expect("remembered");
        let runs = c.runs(i);
        assert_eq!(
            (runs.len(), runs[0].first, runs[0].len, c.flags(i)),
            (1, 10, 30, 4)
        );
        assert!(c.find(2, &list).is_none(), "another key");
        assert!(c.find(1, &list[1..]).is_none(), "another list");
        // Short lists are never remembered.
        c.insert(1, &list[..3], 0);
        assert!(c.find(1, &list[..3]).is_none());
        // CAPACITY more lists push the first out.
        for k in 0..RunCache::CAPACITY as u32 {
            let other: Vec<u32> = (100 * (k + 1)..100 * (k + 1) + 20).collect();
            c.insert(1, &other, 0);
            assert!(c.find(1, &other).is_some());
        }
        assert!(c.find(1, &list).is_none());
    }
}
