//! # EcgDetector (in progress, issue 5)
//!
//! Real-time detection of the ECG's QRS complexes, T and P waves after Bahoura
//! et al. (1997), as adapted in Bebek (2008) section 4.3: the dyadic wavelet
//! transform at scales 2^1…2^5, QRS as modulus-maxima pairs at 2^3/2^4, T at
//! 2^4/2^5, P at 2^4. Every decision uses past samples only.
//!
//! Done so far: [`wavelet`], the causal à trous transform; [`score`], the
//! beat-by-beat comparison of ANSI/AAMI EC57 (WFDB `bxb`); and a first causal
//! QRS detector, [`qrs`], far from the target yet (whole-record DER
//! 12 % on DS1, `qrs-eval`): the T/P waves of records 108 and 114 capture it.
//! T and P detection, the cardiac-cycle model and the FMU follow.

pub mod qrs;
pub mod score;
pub mod wavelet;
