//! The packager's library part: the reproducible zip writer that the FMU
//! packager (`fmu-package`) and the master's SSP packer (`armc pack`) share.

pub mod archive;
