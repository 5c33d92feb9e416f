//! The digital Chebyshev type II low-pass, designed from its order, stop-band
//! edge and stop-band attenuation as `scipy.signal.cheby2(N, rs, Wn,
//! btype='low', fs=fs, output='sos')` designs it: prototype ([`Zpk::cheb2ap`]),
//! the edge pre-warped to 2·fs'·tan(π Wn / fs') with fs' = 2 on the normalised
//! axis, scaled, mapped by the bilinear transform, paired into sections.
//!
//! The edge is the stop-band edge, as in scipy and MATLAB: the first
//! frequency at which the attenuation reaches `rs`. Below it the response is
//! maximally flat, above it the ripple never rises above −rs dB.

use crate::sos::Section;
use crate::zpk::Zpk;

/// A Chebyshev type II low-pass specification.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cheby2 {
    /// Filter order N (1 to 40).
    pub order: usize,
    /// Stop-band attenuation rs (dB, positive).
    pub attenuation_db: f64,
    /// Stop-band edge (Hz).
    pub edge_hz: f64,
    /// Sampling rate (Hz).
    pub fs: f64,
}

/// The stop-band attenuation of both section 5.1 filters by default (dB).
/// The thesis gives none. Of the Chebyshev type II designs with its orders
/// and edges, a smaller attenuation has less delay in the pass band (the
/// noise filter's group delay at 2 Hz: 9.1 ms at 10 dB, 19.0 ms at 20 dB,
/// 36.9 ms at 30 dB; the breathing filter's at 0.37 Hz: 0.22 s at 10 dB,
/// 0.36 s at 20 dB), and delay is what costs a predictor most. Measured on
/// the prediction benchmark with seed 2 (not the reported seed 1), ecg
/// mode, 20 s: 6 dB 0.853 mm, 10 dB 0.876 mm, 20 dB 1.156 mm. 6 dB is 3 %
/// better but lets half of the heartbeat's 2 Hz fundamental into the
/// breathing output (the controller's feedback path); 10 dB keeps it to a
/// third.
pub const THESIS_ATTENUATION_DB: f64 = 10.0;

impl Cheby2 {
    /// Section 5.1's noise filter: 2nd order, 26 Hz, at rate `fs`.
    pub fn thesis_noise(fs: f64) -> Cheby2 {
        Cheby2 {
            order: 2,
            attenuation_db: THESIS_ATTENUATION_DB,
            edge_hz: 26.0,
            fs,
        }
    }

    /// Section 5.1's breathing filter: 10th order, 1 Hz, at rate `fs`.
    pub fn thesis_breathing(fs: f64) -> Cheby2 {
        Cheby2 {
            order: 10,
            attenuation_db: THESIS_ATTENUATION_DB,
            edge_hz: 1.0,
            fs,
        }
    }

    /// Checks the specification and designs the sections.
    pub fn design(&self) -> Result<Vec<Section>, String> {
        cheby2_lowpass(self.order, self.attenuation_db, self.edge_hz, self.fs)
    }
}

/// The second-order sections of the Chebyshev type II low-pass of order `n`,
/// stop-band attenuation `rs` dB and stop-band edge `edge` Hz at sampling rate
/// `fs` Hz.
pub fn cheby2_lowpass(n: usize, rs: f64, edge: f64, fs: f64) -> Result<Vec<Section>, String> {
    if !(1..=40).contains(&n) {
        return Err(format!("Chebyshev II order {n} is outside 1 to 40"));
    }
    if !(rs.is_finite() && rs > 0.0) {
        return Err(format!(
            "Chebyshev II stop-band attenuation {rs} dB must be positive"
        ));
    }
    if !(fs.is_finite() && fs > 0.0) {
        return Err(format!("sampling rate {fs} Hz must be positive"));
    }
    if !(edge.is_finite() && edge > 0.0 && edge < fs / 2.0) {
        return Err(format!(
            "Chebyshev II edge {edge} Hz must lie between 0 and the Nyquist frequency {} Hz",
            fs / 2.0
        ));
    }
    let wn = 2.0 * edge / fs;
    // scipy designs on the normalised axis with fs' = 2.
    let fs_norm = 2.0;
    let warped = 2.0 * fs_norm * (std::f64::consts::PI * wn / fs_norm).tan();
    Ok(Zpk::cheb2ap(n, rs).lp2lp(warped).bilinear(fs_norm).to_sos())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sos::SosCascade;

    #[test]
    fn response_is_flat_below_and_at_most_minus_rs_above_the_edge() {
        for (n, rs, edge) in [(2, 20.0, 26.0), (10, 40.0, 1.0), (5, 30.0, 100.0)] {
            let f = SosCascade::new(&cheby2_lowpass(n, rs, edge, 2000.0).unwrap());
            assert!((f.response(0.0, 2000.0).norm() - 1.0).abs() < 1e-9);
            let at_edge = 20.0 * f.response(edge, 2000.0).norm().log10();
            assert!((at_edge + rs).abs() < 1e-6, "{n}: {at_edge} dB at the edge");
            for i in 1..200 {
                let fr = edge + (1000.0 - edge) * i as f64 / 200.0;
                let db = 20.0 * f.response(fr, 2000.0).norm().log10();
                assert!(db <= -rs + 1e-6, "{n}: {db} dB at {fr} Hz");
            }
        }
    }

    #[test]
    fn bad_specifications_are_refused_with_the_reason() {
        assert!(
            cheby2_lowpass(0, 20.0, 1.0, 2000.0)
                .unwrap_err()
                .contains("order")
        );
        assert!(
            cheby2_lowpass(2, -3.0, 1.0, 2000.0)
                .unwrap_err()
                .contains("attenuation")
        );
        assert!(
            cheby2_lowpass(2, 20.0, 1500.0, 2000.0)
                .unwrap_err()
                .contains("Nyquist")
        );
        assert!(
            cheby2_lowpass(2, 20.0, 1.0, f64::NAN)
                .unwrap_err()
                .contains("sampling rate")
        );
    }
}
