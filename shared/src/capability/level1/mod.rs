//! DNV-ST-0111 Level 1: the standard's quasi-static DP capability for a vessel described by the
//! data a design office has (main dimensions, projected areas, thruster types, diameters and
//! powers, switchboards and redundancy groups).
//!
//! Frames: everything here takes and returns the crate's body frame (x forward, y to starboard,
//! angles clockwise seen from above, thrust angle 0 = pushing forward, +90 deg = pushing to
//! starboard). The standard's frame has y to port and angles counter-clockwise; the formulas that
//! are printed in it mirror y and negate angles at their entry and exit, and say so.
//! Environmental directions are where the weather comes from, clockwise from the bow (the same in
//! both frames: 0 = head, 90 deg = from starboard).

pub mod capability;
pub mod report;
pub mod results;

pub use crate::thrust::Edition;
