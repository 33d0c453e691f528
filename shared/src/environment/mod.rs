//! The weather and the loads it puts on a hull: wind (paper eq. 12-14) and its gusts and
//! spectra, current (eq. 15-16), waves and their spectrum, slowly varying wave drift, and
//! DNV-ST-0111's Level 1 load formulas and environment (Table 2-1), and Level 2's loads from a
//! vessel's own coefficients. Uses [`crate::base`] and
//! [`crate::vessel`].

pub mod conditions;
pub mod current;
pub mod gust;
pub mod level1_loads;
pub mod level2_loads;
pub mod slow_drift;
pub mod table_2_1;
pub mod wave_spectrum;
pub mod waves;
pub mod wind;

pub use conditions::{EnvironmentAt, Level1Conditions, level1_conditions, level1_max_wind};
