//! Capability at a site: weather with wind, waves and current from their own directions and an
//! operation's external forces ([`weather`]); per heading the thrust utilisation of each
//! condition, the best heading and the safe sectors ([`utilisation`]); operability over a
//! hindcast ([`operability`]) read from its file's text ([`hindcast`]), or over a scatter diagram
//! ([`scatter`]), a built-in site's among them ([`builtin_sites`]); the limiting wind per direction for a site's relation of wind, sea and current
//! ([`site_limits`]: Level 2-Site with Level 1's loads); the operability report as HTML
//! ([`report`]).

pub mod builtin_sites;
pub mod hindcast;
#[cfg(feature = "parquet")]
pub mod hindcast_parquet;
pub mod operability;
pub mod report;
pub mod scatter;
pub mod site_limits;
pub mod utilisation;
pub mod weather;
