//! dpcap model library: the dynamic model of a DP vessel after Martelli, Faggioni & Donnarumma
//! ("A novel model based-design approach for a dynamic positioning system"), its thrust
//! allocation and its capability analysis. Plain structs and pure functions; no I/O.
//!
//! One file per physical sub-model, each citing the paper's equation numbers. SI units inside
//! (m, s, kg, N, N m, rad, V, A); conversions to knots and degrees happen at the edges.
//!
//! Features: `parallel` runs cases on all cores (rayon); `openapi` derives the OpenAPI schemas
//! (utoipa) of the types the service's API carries.

pub mod allocation;
pub mod azimuth;
pub mod bow_thruster;
pub mod builtin_scenarios;
pub mod capability;
pub mod clarke;
pub mod controller;
pub mod current;
pub mod data;
pub mod dc_motor;
pub mod dynamic_capability;
pub mod electric_drive;
pub mod environment;
pub mod gust;
pub mod hull;
pub mod hull_estimates;
pub mod integrator;
pub mod joystick;
pub mod level1;
pub mod level3;
#[cfg(feature = "parallel")]
pub mod parallel;
pub mod plant;
pub mod power;
pub mod propeller;
pub mod ranges;
pub mod rigid_body;
pub mod scenario;
pub mod sector_allocation;
pub mod sensors;
pub mod shaft_line;
pub mod simulation;
pub mod slow_drift;
pub mod sweep;
pub mod thrust_control;
pub mod thruster_estimates;
pub mod tracking_allocation;
pub mod units;
pub mod validation;
pub mod vessel;
pub mod wave_spectrum;
pub mod waves;
pub mod wind;
pub mod work;

pub use allocation::{Allocation, Allocator};
pub use capability::{StaticOptions, StaticPolar, static_polar};
pub use environment::EnvironmentAt;
pub use integrator::Integrator;
pub use plant::{ActuatorInputs, Plant, PlantState};
pub use vessel::Vessel;
