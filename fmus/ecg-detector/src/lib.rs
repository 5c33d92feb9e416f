//! # EcgDetector (in progress, issue 5)
//!
//! Real-time detection of the ECG's QRS complexes, T and P waves after Bahoura
//! et al. (1997), as adapted in Bebek (2008) section 4.3: the dyadic wavelet
//! transform at scales 2^1…2^5, QRS as modulus-maxima pairs at 2^3/2^4, T at
//! 2^4/2^5, P at 2^4. Every decision uses past samples only.
//!
//! Done so far: [`wavelet`], the causal à trous transform; [`score`], the
//! beat-by-beat comparison of ANSI/AAMI EC57 (WFDB `bxb`, ventricular flutter
//! excluded); and a causal QRS detector, [`qrs`]: on the 22 DS1 records, whole
//! records, DER 1.01 % (Se 99.45 %, +P 99.54 %), median decision latency
//! 128 ms (`qrs-eval`), short of the 0.33 %: record 108's tall P waves
//! make most of the false detections. T and P detection, the cardiac-cycle
//! model and the FMU follow.

pub mod qrs;
pub mod score;
pub mod wavelet;
