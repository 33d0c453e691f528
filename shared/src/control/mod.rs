//! The DP control loop's own parts: the PID controller with its reference model (paper
//! eq. 17-18), the joystick, and the position and heading sensors. Uses [`crate::base`] and the
//! vessel's controller settings.

pub mod controller;
pub mod joystick;
pub mod sensors;
