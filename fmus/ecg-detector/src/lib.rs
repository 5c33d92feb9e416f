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
//! `armc_wfdb::score`, the benchmark is `armc ecg-bench`.
//!
//! Measured through the FMU and the master (`armc ecg-bench`):
//!
//! - MIT-BIH DS1 (22 records, 51,021 beats, whole records): Se 99.76 %,
//!   +P 99.85 %, DER 0.39 %, median decision latency 147 ms. The issue's
//!   target DER of 0.33 % (Bahoura's errors on these records) is not reached:
//!   records 203 (multiform PVCs), 108 (tall P waves, noise), 208 and 116
//!   (two amplitude drop-outs) make most of the errors.
//! - LUDB 1-100, lead ii: QRS Se 100 % / +P 99.12 %; T Se 98.02 % / +P
//!   98.26 %, peak error −0.2 ± 16.9 ms; P Se 95.06 % / +P 85.46 %, peak
//!   error 3.1 ± 12.3 ms (the P false detections come from atrial
//!   fibrillation and flutter, where no P wave is annotated).

pub mod cycle;
pub mod detector;
pub mod fmu;
pub mod period;
pub mod qrs;
pub mod resample;
pub mod state;
pub mod test_signal;
pub mod wavelet;
pub mod waves;
