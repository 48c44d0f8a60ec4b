//! The `hefp` command line: running scenarios, checking them, the material library,
//! verification and benchmarks.

pub mod bench;
#[cfg(feature = "mpi")]
pub mod distributed;
pub mod frames;
pub mod materials;
pub mod ordnance;
pub mod pinch;
pub mod replot;
pub mod run;
pub mod verification;
pub mod verify;
