//! The foundation every other layer may use: units and angle conventions, field-named validation
//! errors, and the public coefficient tables (`shared/data/`, each citing its source). Imports
//! nothing of the crate.

pub mod angle;
pub mod data;
pub mod units;
pub mod validation;
