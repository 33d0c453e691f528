//! The vessel as a design office describes it: hull, thrusters, power system and redundancy
//! groups, controller settings, its own load coefficients (Level 2); the built-in vessels; loading from TOML or JSON and validation
//! with every error naming its field. Plain data: what a model derives from it (estimates,
//! thrust sets, the plant) lives in the layers above. Uses only [`crate::base`].

pub mod check;
pub mod configuration;
pub mod definition;
pub mod load_coefficients;
pub mod power;
pub mod thruster_types;

pub use configuration::{ConfigurationMatrix, is_fully_actuated};
pub use definition::*;
pub use thruster_types::{ActuatorType, Pitch, RudderProfile, RudderSpec, Skeg, TunnelInlet};
