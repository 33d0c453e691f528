//! What the vessel can hold: the static polar from the allocator ([`static_capability`]), the
//! dynamic one from time-domain cases ([`dynamic_capability`]), DNV-ST-0111 Level 1
//! ([`level1`]), Level 2 with the vessel's own load coefficients ([`level2`]) and Level 3
//! ([`level3`]); at a site, thrust utilisation and operability
//! ([`site`]); design studies over a vessel's parameters ([`study`]). Uses the simulation and
//! everything below.

pub mod dynamic_capability;
pub mod level1;
pub mod level2;
pub mod level3;
pub mod site;
pub mod static_capability;
pub mod study;
