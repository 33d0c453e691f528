//! dpcap model library: the dynamic model of a DP vessel after Martelli, Faggioni & Donnarumma
//! ("A novel model based-design approach for a dynamic positioning system"), its thrust
//! allocation and its capability analysis, DNV-ST-0111 Level 1 and Level 3 among them. Plain
//! structs and pure functions; no I/O.
//!
//! One file per physical sub-model, each citing the paper's equation numbers. SI units inside
//! (m, s, kg, N, N m, rad, V, A); conversions to knots and degrees happen at the edges.
//!
//! # Layers
//!
//! Each folder is a layer and imports only the layers listed before it (a test,
//! `shared/tests/layers.rs`, reads every `use crate::` and fails on an upward edge):
//!
//! 1. [`base`]: units, field-named validation, the data tables;
//! 2. [`vessel`]: the vessel as a design office describes it, and its validation;
//! 3. [`environment`]: wind, gusts and spectra, current, waves, slowly varying drift, the
//!    standard's loads and Table 2-1;
//! 4. [`thrust`]: what each thruster can deliver (propeller curves, nominal thrust, forbidden
//!    sectors, losses, rudders): the sets Level 1 and the time domain both allocate over;
//! 5. [`estimates`]: the time-domain data a design office does not give, estimated;
//! 6. [`control`]: the DP controller, joystick, sensors;
//! 7. [`allocation`]: the paper's allocator, the sector branch and bound, tracking;
//! 8. [`plant`]: rigid body, hull, propellers on their motors and drives, azimuths, tunnels, power;
//! 9. [`simulation`]: the integrator, the closed-loop runner, scenarios;
//! 10. [`capability`]: static and dynamic polars, DNV-ST-0111 Level 1 and Level 3;
//! 11. [`work`]: sweep specifications, value ranges, work items, running them on all cores.
//!
//! # Examples
//!
//! DNV-ST-0111 Level 1 of the built-in supply vessel:
//!
//! ```
//! use dpcap_shared::Vessel;
//! use dpcap_shared::capability::level1::capability::{Level1Options, level1};
//!
//! let vessel = Vessel::builtin("psv-80").unwrap();
//! let report = level1(&vessel, &Level1Options::default()).unwrap();
//! assert!(report.notation.starts_with("DP capability-L1("));
//! ```
//!
//! A small dynamic capability sweep of the paper's tug (two speeds, two directions, 60 s each):
//!
//! ```
//! use dpcap_shared::Vessel;
//! use dpcap_shared::capability::dynamic_capability::{
//!     CaseSettings, grid_cases, grid_limits, run_case,
//! };
//!
//! let vessel = Vessel::builtin("tug-model").unwrap();
//! let settings = CaseSettings { duration_s: 60.0, ..CaseSettings::default() };
//! let (speeds_kn, directions_deg) = ([4.0, 6.0], [0.0, 90.0]);
//! let cases = grid_cases(&speeds_kn, &directions_deg, 1);
//! // one case at a time here; `work::parallel::run_cases` runs them on all cores
//! let results: Vec<_> = cases
//!     .iter()
//!     .map(|case| run_case(&vessel, &settings, case).unwrap())
//!     .collect();
//! let limits_kn = grid_limits(&speeds_kn, &directions_deg, &results);
//! assert_eq!(limits_kn.len(), 2);
//! ```
//!
//! Features: `parallel` runs cases on all cores (rayon); `openapi` derives the OpenAPI schemas
//! (utoipa) of the types the service's API carries.

#![deny(rustdoc::broken_intra_doc_links)]

pub mod allocation;
pub mod base;
pub mod capability;
pub mod control;
pub mod environment;
pub mod estimates;
pub mod plant;
pub mod simulation;
pub mod thrust;
pub mod vessel;
pub mod work;

pub use allocation::paper::{Allocation, Allocator};
pub use capability::static_capability::{StaticOptions, StaticPolar, static_polar};
pub use environment::EnvironmentAt;
pub use plant::{ActuatorInputs, Plant, PlantState};
pub use simulation::integrator::Integrator;
pub use vessel::Vessel;
