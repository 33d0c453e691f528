//! Thrust allocation: turning a demanded (X, Y, N) into thruster forces. [`least_norm`] is the
//! weighted least-norm closed form that the paper's and the sector allocator try first;
//! [`paper`] is the seed paper's allocator (eq. 19-22, a cone program where bounds bind);
//! [`sector`] the exact branch and bound over forbidden sectors, losses and power cones (Level 1
//! and capability), whose capability nodes `ray_cast` answers without a cone program;
//! [`tracking`] the time domain's allocator that follows the previous solution within those
//! sets (its constraints and its Newton solver in files of their own). Uses the vessel, the
//! thrust model's sets and the estimates.

mod layout;
pub mod least_norm;
pub mod paper;
pub(crate) mod ray_cast;
pub mod sector;
pub mod tracking;
