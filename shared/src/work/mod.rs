//! Running the analyses as work: sweep specifications and their limits, value ranges as the
//! command line and the API write them, work items with their content hash and model version,
//! and (feature `parallel`) running cases on all cores with rayon. The top layer.

pub mod items;
#[cfg(feature = "parallel")]
pub mod parallel;
pub mod ranges;
pub mod sweep;
