//! Running the analyses as work: sweep specifications and their limits, value ranges as the
//! command line and the API write them, work items with their content hash and model version,
//! (feature `parallel`) running cases on all cores with rayon, and (feature `parquet`) tables as
//! Parquet files. The top layer.

pub mod items;
#[cfg(feature = "parallel")]
pub mod parallel;
#[cfg(feature = "parquet")]
pub mod parquet;
pub mod ranges;
pub mod sweep;
