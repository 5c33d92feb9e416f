//! The cardiac-cycle model of Bebek (2008) Fig 3.2 / Fig 4.7: the detected
//! waves move a finite-state model around the cycle
//! QRS → T → P → QRS. Out-of-sequence waves, a wave missed, an RR interval far
//! from the running mean or a QRS that does not come in time put the model
//! into the irregular state (F), from which a complete regular cycle brings it
//! back. A confidence value in [0, 1] follows the share of recent regular
//! cycles and falls while an expected QRS is overdue: the controller switches
//! its feedforward off below a level of its choosing (section 3.2).
//!
//! The states, named after Fig 3.2's phases:
//!
//! | state | after | Fig 3.2 |
//! |---|---|---|
//! | [`CycleState::Learning`] | nothing yet | |
//! | [`CycleState::Systole`] | a QRS | (A) isovolumic contraction, (B) ejection |
//! | [`CycleState::Diastole`] | its T wave | (C) isovolumic relaxation, (D) ventricular filling |
//! | [`CycleState::AtrialSystole`] | the next P wave | (E) atrial systole |
//! | [`CycleState::Irregular`] | an out-of-sequence or missed wave | (F) irregularity |

use crate::state::{Persist, get_opt, put_opt};
use crate::waves::Kind;
use armc_fmi2::{StateError, StateReader, StateWriter};

/// Where the cycle is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CycleState {
    /// No QRS seen yet.
    Learning = 0,
    /// After a QRS: ventricular contraction and ejection (Fig 3.2 A, B).
    Systole = 1,
    /// After the T wave: relaxation and ventricular filling (Fig 3.2 C, D).
    Diastole = 2,
    /// After the P wave: atrial systole, the QRS is next (Fig 3.2 E).
    AtrialSystole = 3,
    /// An irregular or missed sequence (Fig 3.2 F).
    Irregular = 4,
}

/// The model's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleSettings {
    /// An RR interval is regular within this fraction of the running mean.
    pub rr_tolerance: f64,
    /// A QRS is overdue this many mean RR intervals after the last one.
    pub overdue: f64,
    /// Weight of each new cycle in the confidence average.
    pub confidence_rate: f64,
}

impl Default for CycleSettings {
    fn default() -> CycleSettings {
        CycleSettings {
            rr_tolerance: 0.2,
            overdue: 1.5,
            confidence_rate: 0.25,
        }
    }
}

/// The cycle model.
#[derive(Clone, Debug, PartialEq)]
pub struct Cycle {
    s: CycleSettings,
    state: CycleState,
    /// The state the regular sequence has reached, also while irregular.
    phase: CycleState,
    /// Whether the cycle in progress has been regular so far.
    cycle_regular: bool,
    last_r: Option<f64>,
    rr_mean: Option<f64>,
    /// Average of the recent cycles' regularity (1 regular, 0 not).
    regularity: f64,
    /// Irregular events so far.
    irregular_events: u64,
    /// The time of the latest input sample seen.
    now: f64,
}

impl Cycle {
    /// A model in [`CycleState::Learning`] with confidence 0.
    pub fn new(s: CycleSettings) -> Cycle {
        Cycle {
            s,
            state: CycleState::Learning,
            phase: CycleState::Learning,
            cycle_regular: false,
            last_r: None,
            rr_mean: None,
            regularity: 0.0,
            irregular_events: 0,
            now: 0.0,
        }
    }

    /// The current state.
    pub fn state(&self) -> CycleState {
        self.state
    }

    /// Whether the model is in the irregular state.
    pub fn irregular(&self) -> bool {
        self.state == CycleState::Irregular
    }

    /// Irregular events (out-of-sequence, missed or overdue waves) so far.
    pub fn irregular_events(&self) -> u64 {
        self.irregular_events
    }

    /// The running mean RR interval (s), once two QRS were seen.
    pub fn rr_mean(&self) -> Option<f64> {
        self.rr_mean
    }

    /// The confidence in [0, 1]: the recent share of regular cycles, decaying
    /// exponentially (time constant one mean RR) once a QRS is overdue.
    pub fn confidence(&self) -> f64 {
        let (Some(r), Some(rr)) = (self.last_r, self.rr_mean) else {
            return 0.0;
        };
        let late = self.now - (r + self.s.overdue * rr);
        let decay = if late > 0.0 { (-late / rr).exp() } else { 1.0 };
        (self.regularity * decay).clamp(0.0, 1.0)
    }

    fn mark_irregular(&mut self) {
        if self.state != CycleState::Irregular {
            self.irregular_events += 1;
        }
        self.state = CycleState::Irregular;
        self.cycle_regular = false;
    }

    /// Advances the clock to `now` (s): an overdue QRS makes the sequence irregular.
    pub fn tick(&mut self, now: f64) {
        self.now = now;
        if let (Some(r), Some(rr)) = (self.last_r, self.rr_mean)
            && now > r + self.s.overdue * rr
            && self.state != CycleState::Irregular
        {
            self.mark_irregular();
        }
    }

    /// Takes a detected wave whose peak is at `peak` (s).
    pub fn wave(&mut self, kind: Kind, peak: f64) {
        match kind {
            Kind::Qrs => self.qrs(peak),
            Kind::T => self.advance(CycleState::Systole, CycleState::Diastole),
            Kind::P => self.advance(CycleState::Diastole, CycleState::AtrialSystole),
        }
    }

    /// A T or P wave: regular only directly after `from`.
    fn advance(&mut self, from: CycleState, to: CycleState) {
        if self.phase == from {
            self.phase = to;
            if self.state != CycleState::Irregular {
                self.state = to;
            }
        } else if self.phase != CycleState::Learning {
            // A second T, a P before its T, a P where one was already seen.
            self.mark_irregular();
        }
    }

    fn qrs(&mut self, r: f64) {
        if let Some(last) = self.last_r {
            // A cycle closes: regular if it went through T and P, in time, and
            // nothing out of sequence happened in it.
            let rr = r - last;
            let in_time = self
                .rr_mean
                .is_none_or(|m| (rr - m).abs() <= self.s.rr_tolerance * m);
            let complete = self.phase == CycleState::AtrialSystole;
            let regular = in_time && complete && self.cycle_regular;
            let a = self.s.confidence_rate;
            self.regularity = (1.0 - a) * self.regularity + a * f64::from(u8::from(regular));
            // The mean follows in-time intervals only, so that an ectopic beat
            // and its compensatory pause do not move it; a long irregular run
            // re-seeds it.
            self.rr_mean = Some(match self.rr_mean {
                None => rr,
                Some(m) if in_time => 0.875 * m + 0.125 * rr,
                Some(m) if self.regularity < 0.05 => rr.min(3.0 * m),
                Some(m) => m,
            });
            if !(in_time && complete) {
                self.mark_irregular();
            } else if regular {
                // A regular cycle ends the irregular state.
                self.state = CycleState::Systole;
            }
        } else {
            self.state = CycleState::Systole;
        }
        if self.state != CycleState::Irregular {
            self.state = CycleState::Systole;
        }
        self.phase = CycleState::Systole;
        self.cycle_regular = true;
        self.last_r = Some(r);
    }
}

impl CycleState {
    /// The state of a code of [`CycleState`]'s `as u8`.
    fn from_code(c: u8) -> Option<CycleState> {
        [
            CycleState::Learning,
            CycleState::Systole,
            CycleState::Diastole,
            CycleState::AtrialSystole,
            CycleState::Irregular,
        ]
        .into_iter()
        .find(|s| *s as u8 == c)
    }
}

impl Persist for Cycle {
    fn save(&self, w: &mut StateWriter) {
        w.put_u8(self.state as u8);
        w.put_u8(self.phase as u8);
        w.put_bool(self.cycle_regular);
        put_opt(w, self.last_r.map(|t| [t]));
        put_opt(w, self.rr_mean.map(|m| [m]));
        w.put_f64(self.regularity);
        w.put_u64(self.irregular_events);
        w.put_f64(self.now);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        let state = |c: u8| {
            CycleState::from_code(c)
                .ok_or_else(|| StateError(format!("cycle state {c} is not one of 0-4")))
        };
        self.state = state(r.u8("cycle state")?)?;
        self.phase = state(r.u8("cycle phase")?)?;
        self.cycle_regular = r.bool("cycle regular")?;
        self.last_r = get_opt::<1>(r, "cycle last R")?.map(|[t]| t);
        self.rr_mean = get_opt::<1>(r, "cycle mean RR")?.map(|[m]| m);
        self.regularity = r.f64("regularity")?;
        self.irregular_events = r.u64("irregular events")?;
        self.now = r.f64("cycle time")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn beat(c: &mut Cycle, r: f64) {
        c.tick(r + 0.2);
        c.wave(Kind::Qrs, r);
        c.tick(r + 0.5);
        c.wave(Kind::T, r + 0.3);
        c.tick(r + 0.75);
        c.wave(Kind::P, r + 0.65);
    }

    /// A regular rhythm at RR 0.8 s goes QRS → T → P, and after k closed
    /// cycles the confidence is 1 − 0.75^k (the running average of weight
    /// 0.25 from 0).
    #[test]
    fn regular_cycles_raise_the_confidence() {
        let mut c = Cycle::new(CycleSettings::default());
        assert_eq!(c.state(), CycleState::Learning);
        assert_eq!(c.confidence(), 0.0);
        for i in 0..12 {
            let r = 1.0 + 0.8 * i as f64;
            c.tick(r + 0.2);
            c.wave(Kind::Qrs, r);
            assert_eq!(c.state(), CycleState::Systole, "beat {i}");
            c.wave(Kind::T, r + 0.3);
            assert_eq!(c.state(), CycleState::Diastole);
            c.wave(Kind::P, r + 0.65);
            assert_eq!(c.state(), CycleState::AtrialSystole);
        }
        assert!((c.confidence() - (1.0 - 0.75f64.powi(11))).abs() < 1e-12);
        assert!(!c.irregular());
        assert_eq!(c.irregular_events(), 0);
        assert!((c.rr_mean().unwrap() - 0.8).abs() < 1e-12);
    }

    /// A missed P wave is irregular; a regular cycle afterwards clears it.
    #[test]
    fn a_missed_wave_is_irregular_until_a_regular_cycle() {
        let mut c = Cycle::new(CycleSettings::default());
        for i in 0..6 {
            beat(&mut c, 1.0 + 0.8 * i as f64);
        }
        let before = c.confidence();
        // Beat 6 without P.
        let r = 1.0 + 0.8 * 6.0;
        c.wave(Kind::Qrs, r);
        c.wave(Kind::T, r + 0.3);
        c.wave(Kind::Qrs, r + 0.8);
        assert!(c.irregular());
        assert_eq!(c.irregular_events(), 1);
        assert!(c.confidence() < before);
        // The cycle that started irregular is not yet regular; the next one is.
        c.wave(Kind::T, r + 1.1);
        c.wave(Kind::P, r + 1.45);
        c.wave(Kind::Qrs, r + 1.6);
        assert_eq!(c.state(), CycleState::Systole);
    }

    /// No QRS for more than 1.5 RR: irregular, and the confidence decays with
    /// time constant RR: exp(−1) one RR after the overdue time.
    #[test]
    fn an_overdue_qrs_is_irregular_and_lowers_the_confidence() {
        let mut c = Cycle::new(CycleSettings::default());
        for i in 0..10 {
            beat(&mut c, 1.0 + 0.8 * i as f64);
        }
        let last = 1.0 + 0.8 * 9.0;
        let full = c.confidence();
        c.tick(last + 1.5 * 0.8 + 0.8);
        assert!(c.irregular());
        assert!((c.confidence() - full * (-1.0f64).exp()).abs() < 1e-12);
    }

    /// A premature beat (after the T wave, before the P wave, RR 60 % of
    /// the mean) and its compensatory pause: irregular, the mean RR unmoved.
    #[test]
    fn a_premature_beat_leaves_the_mean_alone() {
        let mut c = Cycle::new(CycleSettings::default());
        for i in 0..10 {
            beat(&mut c, 1.0 + 0.8 * i as f64);
        }
        let r = 1.0 + 0.8 * 10.0;
        c.wave(Kind::Qrs, r);
        c.wave(Kind::T, r + 0.3);
        c.wave(Kind::Qrs, r + 0.48);
        assert!(c.irregular());
        c.wave(Kind::T, r + 0.78);
        c.wave(Kind::Qrs, r + 1.6);
        assert!((c.rr_mean().unwrap() - 0.8).abs() < 1e-12);
        assert_eq!(c.irregular_events(), 1);
    }
}
