//! Beat-by-beat comparison of detections with reference annotations, as
//! ANSI/AAMI EC57 and the WFDB program `bxb` do (NOTES section 4): a detection
//! matches a reference beat within a window (150 ms), one to one, each
//! reference taking its nearest detection; then Se = TP / (TP + FN),
//! +P = TP / (TP + FP), DER = (FP + FN) / beats. Decision latency is the time
//! from the reference R peak to the moment the matching detection was made.

/// One detection: where the R peak was placed and when that was decided
/// (sample indices at the record's rate).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Detection {
    /// Estimated R-peak sample.
    pub peak: u64,
    /// The sample at which the detector decided.
    pub decided: u64,
}

/// The outcome for one record.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Score {
    /// Reference beats scored.
    pub beats: u64,
    /// Matched.
    pub tp: u64,
    /// Detections without a reference beat.
    pub fp: u64,
    /// Reference beats without a detection.
    pub fn_: u64,
    /// Decision latency of each match (s), from the reference R peak.
    pub latencies: Vec<f64>,
    /// Peak-time error of each match (s): detected − reference.
    pub errors: Vec<f64>,
}

impl Score {
    /// Sensitivity TP / (TP + FN).
    pub fn se(&self) -> f64 {
        self.tp as f64 / (self.tp + self.fn_) as f64
    }

    /// Positive predictivity TP / (TP + FP).
    pub fn ppv(&self) -> f64 {
        self.tp as f64 / (self.tp + self.fp) as f64
    }

    /// Detection error rate (FP + FN) / beats.
    pub fn der(&self) -> f64 {
        (self.fp + self.fn_) as f64 / self.beats as f64
    }

    /// The q-quantile (0…1) of the latencies (s), nearest rank.
    pub fn latency_quantile(&self, q: f64) -> f64 {
        quantile(&self.latencies, q)
    }

    /// The q-quantile (0…1) of the peak-time errors (s), nearest rank.
    pub fn error_quantile(&self, q: f64) -> f64 {
        quantile(&self.errors, q)
    }

    /// Adds another record's counts.
    pub fn add(&mut self, other: &Score) {
        self.beats += other.beats;
        self.tp += other.tp;
        self.fp += other.fp;
        self.fn_ += other.fn_;
        self.latencies.extend_from_slice(&other.latencies);
        self.errors.extend_from_slice(&other.errors);
    }

    /// Mean and standard deviation of the peak-time errors (s).
    pub fn error_mean_sd(&self) -> (f64, f64) {
        let n = self.errors.len() as f64;
        let mean = self.errors.iter().sum::<f64>() / n;
        let var = self.errors.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
        (mean, var.sqrt())
    }
}

/// The q-quantile (0…1) of `values`, nearest rank (NaN when empty).
fn quantile(values: &[f64], q: f64) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let rank = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len());
    v[rank - 1]
}

/// The reference beats of an annotation file: the samples of its beat
/// annotations ([`crate::is_beat`]).
pub fn reference_beats(annotations: &[crate::Annotation]) -> Vec<u64> {
    annotations
        .iter()
        .filter(|a| crate::is_beat(a.symbol()))
        .map(|a| a.sample)
        .collect()
}

/// The samples of the annotations whose symbol is `symbol` (LUDB's wave
/// peaks: `N` QRS, `t` T, `p` P).
pub fn annotated(annotations: &[crate::Annotation], symbol: &str) -> Vec<u64> {
    annotations
        .iter()
        .filter(|a| a.symbol() == symbol)
        .map(|a| a.sample)
        .collect()
}

/// The stretch an annotation file covers, its first to its last annotation
/// (samples): LUDB annotates only part of each record, from the onset of a
/// wave to the offset of another; see [`score_in_span`].
pub fn annotated_span(annotations: &[crate::Annotation]) -> (u64, u64) {
    (
        annotations.first().map_or(0, |a| a.sample),
        annotations.last().map_or(0, |a| a.sample),
    )
}

/// The header of the beat table that [`beat_row`] fills.
pub fn beat_header() -> String {
    format!(
        "{:>8} {:>6} {:>6} {:>5} {:>5} {:>7} {:>7} {:>6} {:>8} {:>8}",
        "record", "beats", "TP", "FP", "FN", "Se %", "+P %", "DER %", "lat50 ms", "lat95 ms"
    )
}

/// The columns every table starts with: name (width `w`), references, TP,
/// FP, FN, Se %, +P %.
fn counts(name: &str, w: usize, s: &Score) -> String {
    format!(
        "{name:>w$} {:>6} {:>6} {:>5} {:>5} {:>7.2} {:>7.2}",
        s.beats,
        s.tp,
        s.fp,
        s.fn_,
        100.0 * s.se(),
        100.0 * s.ppv()
    )
}

/// One line of the beat table: beats, TP, FP, FN, Se, +P, DER, median and
/// 95th-percentile decision latency.
pub fn beat_row(name: &str, s: &Score) -> String {
    format!(
        "{} {:>6.2} {:>8.0} {:>8.0}",
        counts(name, 8, s),
        100.0 * s.der(),
        1000.0 * s.latency_quantile(0.5),
        1000.0 * s.latency_quantile(0.95)
    )
}

/// The header of the wave table that [`wave_row`] fills.
pub fn wave_header() -> String {
    format!(
        "{:>5} {:>6} {:>6} {:>5} {:>5} {:>7} {:>7} {:>9} {:>6} {:>8}",
        "wave", "refs", "TP", "FP", "FN", "Se %", "+P %", "error ms", "SD ms", "lat50 ms"
    )
}

/// One line of the wave table: Se, +P, the mean and SD of the peak-time
/// error, the median decision latency.
pub fn wave_row(name: &str, s: &Score) -> String {
    let (mean, sd) = s.error_mean_sd();
    format!(
        "{} {:>9.1} {:>6.1} {:>8.0}",
        counts(name, 5, s),
        1000.0 * mean,
        1000.0 * sd,
        1000.0 * s.latency_quantile(0.5)
    )
}

/// The ventricular flutter/fibrillation episodes of an annotation file:
/// sample intervals from each `[` to the following `]` (to the end if open).
/// EC57, like `bxb`, does not score beats inside them.
pub fn flutter_episodes(annotations: &[(u64, &str)]) -> Vec<(u64, u64)> {
    let mut out = Vec::new();
    let mut open = None;
    for (sample, symbol) in annotations {
        match *symbol {
            "[" => open = open.or(Some(*sample)),
            "]" => {
                if let Some(start) = open.take() {
                    out.push((start, *sample));
                }
            }
            _ => {}
        }
    }
    if let Some(start) = open {
        out.push((start, u64::MAX));
    }
    out
}

/// Scores `detections` against `reference` beat samples (both ascending) at
/// `fs`, with matching window `window` (s), counting only reference beats and
/// detections at or after sample `from` (EC57 starts 5 minutes in) and outside
/// the `excluded` sample intervals (ventricular flutter, [`flutter_episodes`]).
pub fn score(
    reference: &[u64],
    detections: &[Detection],
    fs: f64,
    window: f64,
    from: u64,
    excluded: &[(u64, u64)],
) -> Score {
    let inside = |x: u64| excluded.iter().any(|(a, b)| (*a..=*b).contains(&x));
    let refs: Vec<u64> = reference
        .iter()
        .filter(|r| **r >= from && !inside(**r))
        .copied()
        .collect();
    let dets: Vec<Detection> = detections
        .iter()
        .filter(|d| d.peak >= from && !inside(d.peak))
        .copied()
        .collect();
    matching(&refs, &dets, fs, window, |_| true)
}

/// Scores `detections` against `reference` samples (both ascending) that
/// were annotated only over `span` ([`annotated_span`]): a detection outside
/// it still matches a reference beat near the edge, but one without a match
/// there is no false positive, because nobody annotated what lies there (the
/// P wave before LUDB's first annotated QRS onset, the T wave after its last
/// QRS offset).
pub fn score_in_span(
    reference: &[u64],
    detections: &[Detection],
    fs: f64,
    window: f64,
    span: (u64, u64),
) -> Score {
    matching(reference, detections, fs, window, |peak| {
        (span.0..=span.1).contains(&peak)
    })
}

/// The one-to-one matching of [`score`]; an unmatched detection is a false
/// positive when `counts(peak)`.
fn matching(
    refs: &[u64],
    dets: &[Detection],
    fs: f64,
    window: f64,
    counts: impl Fn(u64) -> bool,
) -> Score {
    let w = (window * fs).round() as i64;
    let refs: Vec<i64> = refs.iter().map(|r| *r as i64).collect();
    let mut s = Score {
        beats: refs.len() as u64,
        ..Score::default()
    };
    let (mut i, mut j) = (0, 0);
    while i < refs.len() && j < dets.len() {
        let d = dets[j].peak as i64;
        let diff = d - refs[i];
        if diff < -w {
            s.fp += u64::from(counts(dets[j].peak));
            j += 1;
        } else if diff > w {
            s.fn_ += 1;
            i += 1;
        } else {
            // Both within the window: the next detection may fit this
            // reference better, or this detection the next reference.
            let next_det_better = dets.get(j + 1).is_some_and(|n| {
                (n.peak as i64 - refs[i]).abs() < diff.abs()
                    && refs.get(i + 1).is_none_or(|r1| {
                        (n.peak as i64 - refs[i]).abs() <= (n.peak as i64 - r1).abs()
                    })
            });
            let next_ref_better = refs
                .get(i + 1)
                .is_some_and(|r1| (d - r1).abs() < diff.abs());
            if next_det_better {
                s.fp += u64::from(counts(dets[j].peak));
                j += 1;
            } else if next_ref_better {
                s.fn_ += 1;
                i += 1;
            } else {
                s.tp += 1;
                s.latencies
                    .push((dets[j].decided as i64 - refs[i]) as f64 / fs);
                s.errors.push((dets[j].peak as i64 - refs[i]) as f64 / fs);
                i += 1;
                j += 1;
            }
        }
    }
    s.fn_ += (refs.len() - i) as u64;
    s.fp += dets[j..].iter().filter(|d| counts(d.peak)).count() as u64;
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn det(peaks: &[u64], delay: u64) -> Vec<Detection> {
        peaks
            .iter()
            .map(|p| Detection {
                peak: *p,
                decided: p + delay,
            })
            .collect()
    }

    #[test]
    fn perfect_and_shifted_detections() {
        let r = [100, 460, 820, 1180];
        let s = score(&r, &det(&[102, 455, 830, 1180], 36), 360.0, 0.15, 0, &[]);
        assert_eq!((s.tp, s.fp, s.fn_, s.beats), (4, 0, 0, 4));
        assert_eq!(s.der(), 0.0);
        // 150 ms at 360 Hz is 54 samples: 55 off is a miss and a false detection.
        let s = score(&r, &det(&[155, 460, 820, 1180], 36), 360.0, 0.15, 0, &[]);
        assert_eq!((s.tp, s.fp, s.fn_), (3, 1, 1));
        assert!((s.der() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn one_to_one_with_the_nearest() {
        // Two detections near one beat: one matches, one is false.
        let s = score(
            &[1000, 2000],
            &det(&[990, 1010, 2000], 10),
            360.0,
            0.15,
            0,
            &[],
        );
        assert_eq!((s.tp, s.fp, s.fn_), (2, 1, 0));
        // A detection between two close beats goes to the nearer one.
        let s = score(&[1000, 1060], &det(&[1045], 10), 360.0, 0.15, 0, &[]);
        assert_eq!((s.tp, s.fp, s.fn_), (1, 0, 1));
        assert!(
            (s.latencies[0] - (1055.0 - 1060.0) / 360.0).abs() < 1e-12,
            "matched to 1060"
        );
    }

    #[test]
    fn outside_the_annotated_span_only_a_match_counts() {
        // Annotated 1000..=3000: a detection at 960 matches the reference at
        // 1000; the ones at 500 and 3100 have nobody to match and are not
        // counted; the one at 2500 inside is a false positive.
        let refs = [1000, 2000, 3000];
        let d = det(&[500, 960, 2000, 2500, 3100], 10);
        let s = score_in_span(&refs, &d, 360.0, 0.15, (1000, 3000));
        assert_eq!((s.beats, s.tp, s.fp, s.fn_), (3, 2, 1, 1));
        // Without the span every unmatched detection is false.
        let s = score(&refs, &d, 360.0, 0.15, 0, &[]);
        assert_eq!((s.tp, s.fp, s.fn_), (2, 3, 1));
    }

    #[test]
    fn scoring_start_and_rates() {
        let s = score(&[10, 500, 900], &det(&[12, 900], 72), 360.0, 0.15, 400, &[]);
        assert_eq!((s.beats, s.tp, s.fp, s.fn_), (2, 1, 0, 1));
        assert_eq!((s.se(), s.ppv()), (0.5, 1.0));
        assert!((s.latency_quantile(0.5) - 0.2).abs() < 1e-12);
        assert_eq!(s.errors.len(), 1);
        assert!(
            (s.error_mean_sd().0 - 0.0).abs() < 1e-12,
            "900 detected at 900"
        );
        // Nothing inside a flutter episode counts, beats nor detections.
        let ep = flutter_episodes(&[(450, "["), (600, "!"), (650, "]"), (2000, "[")]);
        assert_eq!(ep, vec![(450, 650), (2000, u64::MAX)]);
        let f = score(
            &[10, 500, 900, 2100],
            &det(&[12, 510, 700, 900, 2100], 72),
            360.0,
            0.15,
            0,
            &ep,
        );
        assert_eq!((f.beats, f.tp, f.fp, f.fn_), (2, 2, 1, 0));
        let mut total = s.clone();
        total.add(&s);
        assert_eq!((total.beats, total.tp), (4, 2));
    }
}
