//! The plant: the vessel's dynamics as the paper models them. The rigid body (eq. 1-2), the hull's
//! hydrodynamics, propellers on DC motors or electric drives through shaft lines (eq. 3-11),
//! azimuth slewing, tunnel thrusters, the local thrust control, and the power pools, put
//! together in [`assembly`] as [`Plant`]. Uses everything below: vessel, environment, thrust
//! model, estimates.

pub mod assembly;
pub mod azimuth;
pub mod bow_thruster;
pub mod dc_motor;
pub mod electric_drive;
pub mod hull;
pub mod rigid_body;
pub mod shaft_line;
pub mod speed_loop;
pub mod thrust_control;

pub use assembly::*;
