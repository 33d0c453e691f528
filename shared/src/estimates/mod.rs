//! The time-domain data a design office does not give, estimated from what it does (main
//! dimensions, C_B, thruster types, diameters and powers): added mass and damping after Clarke,
//! cross-flow strips, resistance, propeller curves and drives sized to the rated thrust; and
//! [`time_domain`], the completed model with each estimated field named. Above the thrust
//! model, whose nominal thrust and propeller curves the estimates use.

pub mod clarke;
pub mod hull;
pub mod thruster;
pub mod time_domain;

pub use time_domain::{DriveSpec, HullDynamics, ThrusterDynamics, TimeDomain};
