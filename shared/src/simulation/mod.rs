//! The time domain: the integrator, the closed-loop runner (controller, allocator, plant and
//! weather stepped together, failures on the way) and the scenarios it runs, the built-in ones
//! among them. Uses the plant, allocation, control and everything below.

pub mod builtin_scenarios;
pub mod integrator;
pub mod outcome;
pub mod recorder;
pub mod runner;
pub mod scenario;
