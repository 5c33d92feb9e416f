//! The adaptive mode's choice between its beat template and the past cycle,
//! by what each has realised: after every sample both predict output
//! m = ⌈T/2⌉, the position m + 1 samples ahead; when that sample arrives their squared
//! errors (summed over the axes) enter exponential averages over
//! `SELECTOR_WINDOW_S`, and the estimate comes from the one whose average
//! is lower. The template wins on regular beats; where it does not fit
//! (runs of premature ventricular beats, whose contraction differs and whose
//! pauses break the expected R-R interval) the past cycle takes over until
//! the template is better again.

use armc_fmi2::{StateError, StateReader, StateWriter};

use crate::history::History;

/// The averaging window of the realised errors (s).
pub const SELECTOR_WINDOW_S: f64 = 0.25;

/// The two predictors' pending predictions and realised errors.
#[derive(Clone, Debug, PartialEq)]
pub struct Selector {
    /// Samples ahead the predictions are scored at, minus one (the m of the
    /// output).
    m: usize,
    /// Per axis, the predictions [template, past cycle] made after each
    /// sample (NaN where the template did not exist).
    pending: Vec<[History; 2]>,
    /// Averaged squared errors [template, past cycle] (mm²).
    err: [f64; 2],
    weight: f64,
}

impl Selector {
    /// Scores the predictions of output `m` (m + 1 samples ahead) over a
    /// window at rate `fs`.
    pub fn new(m: usize, fs: f64) -> Selector {
        let h = History::new(m + 2);
        Selector {
            m,
            pending: vec![[h.clone(), h]; 3],
            err: [0.0; 2],
            weight: 1.0 / (SELECTOR_WINDOW_S * fs).max(1.0),
        }
    }

    /// The output index scored.
    pub fn m(&self) -> usize {
        self.m
    }

    /// Scores the predictions of sample `k` (the sample about to be taken,
    /// `position`), made m + 1 samples ago.
    pub fn score(&mut self, k: i64, position: [f64; 3]) {
        let made = k - 1 - self.m as i64;
        let mut e = [0.0; 2];
        for (p, x) in self.pending.iter().zip(position) {
            for (i, h) in p.iter().enumerate() {
                match h.at(made) {
                    Some(v) if v.is_finite() => e[i] += (v - x) * (v - x),
                    // Nothing to compare yet: no score this sample.
                    _ => return,
                }
            }
        }
        for (acc, e) in self.err.iter_mut().zip(e) {
            *acc += self.weight * (e - *acc);
        }
    }

    /// Records the predictions made after the sample just taken, per axis
    /// `[template (NaN if none), past cycle]`.
    pub fn record(&mut self, predictions: [[f64; 2]; 3]) {
        for (p, v) in self.pending.iter_mut().zip(predictions) {
            p[0].push(v[0]);
            p[1].push(v[1]);
        }
    }

    /// Whether the template's realised error is the lower.
    pub fn template_wins(&self) -> bool {
        self.err[0] <= self.err[1]
    }

    /// The averaged errors (RMS, mm) of [template, past cycle].
    pub fn errors(&self) -> [f64; 2] {
        self.err.map(f64::sqrt)
    }

    /// Writes the state.
    pub fn save(&self, w: &mut StateWriter) {
        for p in &self.pending {
            p.iter().for_each(|h| h.save(w));
        }
        self.err.iter().for_each(|e| w.put_f64(*e));
    }

    /// Reads what [`Selector::save`] wrote into a selector of the same size.
    pub fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        for p in self.pending.iter_mut() {
            for h in p.iter_mut() {
                h.load(r, "selector predictions")?;
            }
        }
        for e in self.err.iter_mut() {
            *e = r.f64("selector error")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_predictor_with_the_smaller_realised_error_wins() {
        // Template predictions off by 1, past-cycle ones by 0.1: after a
        // window the past cycle is chosen; reversed, the template.
        for (off, wins) in [([1.0, 0.1], false), ([0.1, 1.0], true)] {
            let mut s = Selector::new(3, 2000.0);
            // 20000 samples: 40 windows, the average has converged to 1e-17.
            for k in 0..20000i64 {
                let x = (k as f64 * 0.01).sin();
                s.score(k, [x; 3]);
                let next = ((k + 4) as f64 * 0.01).sin();
                s.record([[next + off[0], next + off[1]]; 3]);
            }
            assert_eq!(s.template_wins(), wins);
            let e = s.errors();
            let want = [off[0] * 3f64.sqrt(), off[1] * 3f64.sqrt()];
            assert!(
                (e[0] - want[0]).abs() < 1e-6 && (e[1] - want[1]).abs() < 1e-6,
                "{e:?}"
            );
        }
    }

    #[test]
    fn no_template_no_score() {
        let mut s = Selector::new(0, 2000.0);
        for k in 0..100 {
            s.score(k, [0.0; 3]);
            s.record([[f64::NAN, 5.0]; 3]);
        }
        assert_eq!(s.errors(), [0.0, 0.0]);
    }
}
