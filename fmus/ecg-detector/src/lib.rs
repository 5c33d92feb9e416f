//! # EcgDetector (in progress, issue 5)
//!
//! Real-time detection of the ECG's QRS complexes, T and P waves after Bahoura
//! et al. (1997), as adapted in Bebek (2008) section 4.3: the dyadic wavelet
//! transform at scales 2^1…2^5, QRS as modulus-maxima pairs at 2^3/2^4, T at
//! 2^4/2^5, P at 2^4. Every decision uses past samples only.
//!
//! Done so far, all plain Rust: [`wavelet`], the causal à trous transform;
//! [`qrs`], causal QRS detection; [`waves`], T and P waves after each QRS;
//! [`score`], the beat-by-beat comparison of ANSI/AAMI EC57 (WFDB `bxb`,
//! ventricular flutter excluded). Measured with `qrs-eval` and `wave-eval`:
//!
//! - MIT-BIH DS1 (22 records, 51,021 beats, whole records): DER 1.00 %,
//!   Se 99.46 %, +P 99.54 %, median decision latency 128 ms (95th percentile
//!   144 ms). The issue asks for DER ≤ 0.33 %: record 108's tall P waves make
//!   most of the false detections, 201/203's aberrant and ventricular beats
//!   most of the misses.
//! - LUDB 1-100, lead ii: QRS Se 99.67 % / +P 98.79 %; T Se 97.65 % / +P
//!   98.62 %, peak error 0.3 ± 16.4 ms; P Se 95.06 % / +P 85.1 %, peak error
//!   2.6 ± 11.7 ms (the issue asks T Se ≥ 98 %, P +P ≥ 90 %).
//!
//! Still to come (issue 5): the cardiac-cycle model of Fig 4.7 with its
//! irregularity flag and confidence, period estimates, the FMU, `armc
//! ecg-bench` through the master, and the comparison with peer detectors.

pub mod cycle;
pub mod detector;
pub mod fmu;
pub mod period;
pub mod qrs;
pub mod resample;
pub mod wavelet;
pub mod waves;
