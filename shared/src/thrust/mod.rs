//! The thrust model: what each thruster can deliver in each direction. The propeller's
//! open-water curves, nominal thrust (DNV-ST-0111 Table 3-1 to 3-4), forbidden sectors and
//! thrust losses (interaction, ventilation), rudders, and the attainable force sets built from
//! them per failure condition ([`sets`], [`thruster_sets`]): the sets both Level 1 and the time
//! domain's plant and tracking allocator use. Uses [`crate::base`], [`crate::vessel`] and
//! [`crate::environment`].

pub mod interaction;
pub mod nominal_thrust;
pub mod propeller;
pub mod rudder;
pub mod sets;
pub mod thruster_sets;
pub mod ventilation;

use serde::{Deserialize, Serialize};

/// Which text of DNV-ST-0111 a computation follows where the editions differ (cycloidal eta1,
/// permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub enum Edition {
    /// DNVGL-ST-0111, July 2016.
    #[serde(rename = "2016")]
    Dnv2016,
    /// DNV-ST-0111, December 2021 (the default).
    #[default]
    #[serde(rename = "2021")]
    Dnv2021,
}

impl Edition {
    pub fn as_str(self) -> &'static str {
        match self {
            Edition::Dnv2016 => "2016",
            Edition::Dnv2021 => "2021",
        }
    }
}

impl std::str::FromStr for Edition {
    type Err = String;
    fn from_str(s: &str) -> Result<Edition, String> {
        match s {
            "2016" => Ok(Edition::Dnv2016),
            "2021" => Ok(Edition::Dnv2021),
            other => Err(format!("must be 2016 or 2021, got '{other}'")),
        }
    }
}
