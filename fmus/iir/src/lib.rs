//! # armc-iir
//!
//! The online filters of the dissertation's section 5.1: a 2nd-order
//! Chebyshev type II low-pass at 26 Hz against measurement noise and a
//! 10th-order Chebyshev type II low-pass at 1 Hz that separates breathing
//! from the heartbeat (the complementary pair of section 3.2).
//!
//! - [`design`]: the digital Chebyshev type II low-pass from its order,
//!   stop-band edge and stop-band attenuation, computed as
//!   `scipy.signal.cheby2(N, rs, Wn, fs=fs, output='sos')` does: the analog
//!   prototype, frequency scaling, the bilinear transform with pre-warping,
//!   and second-order sections paired nearest-first.
//! - [`sos`]: running a cascade of sections causally (transposed direct
//!   form II, as `sosfilt`) or forward-backward (zero phase, offline only),
//!   its frequency response (`sosfreqz`) and group delay.
//!
//! Plain Rust, no FFI. The `iir-design` binary prints a design as JSON for the
//! tests that compare it with scipy.

pub mod design;
pub mod sos;
pub mod zpk;

pub use design::{Cheby2, THESIS_ATTENUATION_DB, cheby2_lowpass};
pub use sos::{Section, SosCascade};
