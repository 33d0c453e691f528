//! Capability at a site: weather with wind, waves and current from their own directions and an
//! operation's external forces ([`weather`]); per heading the thrust utilisation of each
//! condition, the best heading and the safe sectors ([`utilisation`]); operability over a
//! hindcast ([`operability`]) read from its file's text ([`hindcast`]), or over a scatter diagram
//! ([`scatter`]).

pub mod hindcast;
pub mod operability;
pub mod scatter;
pub mod utilisation;
pub mod weather;
