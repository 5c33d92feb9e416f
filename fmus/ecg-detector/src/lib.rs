//! # EcgDetector
//!
//! Real-time detection of the ECG's QRS complexes, T and P waves after Bahoura
//! et al. (1997), as adapted in Bebek (2008) section 4.3: the dyadic wavelet
//! transform at scales 2^1…2^5, QRS from the energy at the fine scales, T and
//! P as modulus-maxima pairs at 2^4. Every decision uses past samples only and
//! comes within a declared latency of its wave ([`waves::Kind::max_latency`]).
//!
//! Plain Rust: [`wavelet`], the causal à trous transform; [`resample`], causal
//! resampling to the 250 Hz working rate; [`qrs`], QRS detection; [`waves`],
//! T and P waves after each QRS; [`cycle`], the cardiac-cycle model of Fig 4.7
//! / Fig 3.2 with its irregularity flag and confidence; [`period`], the heart
//! period from each wave type (section 4.4); [`detector`], all of them
//! together. [`fmu`] declares the FMU. Scoring (EC57 / bxb) is in
//! `armc_wfdb::score`, the benchmark is `armc-experiments ecg-bench`.
//!
//! Measured through the FMU and the master (`armc-experiments ecg-bench`):
//!
//! - MIT-BIH DS1 (22 records, 51,021 beats, whole records): Se 99.81 %,
//!   +P 99.87 %, DER 0.31 % (Bahoura's errors on these records: about
//!   0.33 %), median decision latency 147 ms. Records 203 (multiform PVCs),
//!   108 (tall P waves, noise), 208 and 116 (noisy, clipped stretches) make
//!   most of the errors.
//! - LUDB 1-100, lead ii: QRS Se 100 % / +P 99.12 %; T Se 98.14 % / +P
//!   98.39 %, peak error −0.3 ± 17.1 ms; P Se 97.16 % / +P 92.98 %, peak
//!   error 1.3 ± 12.0 ms (most P false detections come from atrial flutter,
//!   atrial fibrillation with a regular-looking rhythm and paced records,
//!   where no P wave is annotated).

pub mod cycle;
pub mod detector;
pub mod fmu;
pub mod period;
pub mod qrs;
pub mod resample;
pub mod second_lead;
pub mod state;
pub mod test_signal;
pub mod wavelet;
pub mod waves;
