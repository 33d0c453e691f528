//! The vessel definition: a plain serde document (TOML file, or JSON through the API) holding every
//! parameter of the plant model, validated on load. All values SI unless the field name says
//! otherwise (`_deg`, `_deg_s`).
//!
//! Body frame (SNAME): x forward, y to starboard, z down, origin at midship (Lpp/2) on the centre
//! line. Angles are positive clockwise seen from above.

use serde::{Deserialize, Serialize};

use crate::validation::{Checker, ValidationErrors};

/// The largest thruster count the plant's fixed-size state holds.
pub const MAX_THRUSTERS: usize = 8;

const TUG_MODEL_TOML: &str = include_str!("../vessels/tug-model.toml");

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Vessel {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// Froude scale factor lambda = L_full / L_model (1 for a full-scale vessel). Used only to bring
    /// full-scale environment tables (DNV-ST-0111 Level 1) to the vessel's scale.
    #[serde(default = "one")]
    pub froude_scale: f64,
    pub densities: Densities,
    pub hull: Hull,
    pub wind: WindAreas,
    #[serde(default)]
    pub current: CurrentAreas,
    pub thrusters: Vec<Thruster>,
}

fn one() -> f64 {
    1.0
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Densities {
    /// kg/m^3
    pub water: f64,
    /// kg/m^3
    pub air: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Hull {
    /// Length over all, m.
    pub loa: f64,
    /// Length between perpendiculars, m (the body frame origin is at Lpp/2).
    pub lpp: f64,
    /// Maximum beam, m.
    pub beam: f64,
    /// Mean draft, m.
    pub draft: f64,
    /// Displacement mass, kg.
    pub mass: f64,
    /// Yaw moment of inertia about the origin's vertical axis, kg m^2.
    pub izz: f64,
    /// Longitudinal position of the centre of gravity, m (positive forward).
    pub x_g: f64,
    pub added_mass: AddedMass,
    pub lift: LiftCoefficients,
    pub crossflow: CrossFlow,
    pub resistance: Resistance,
}

/// Added masses as positive numbers: surge = -X_udot (kg), sway = -Y_vdot (kg),
/// yaw = -N_rdot (kg m^2), sway_yaw = -Y_rdot = -N_vdot (kg m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct AddedMass {
    pub surge: f64,
    pub sway: f64,
    pub yaw: f64,
    #[serde(default)]
    pub sway_yaw: f64,
}

/// Oltmann & Sharma hull lift (and induced drag) coefficients, non-dimensional on
/// 1/2 rho Lpp T (forces) and 1/2 rho Lpp^2 T (moments); yaw rate enters as r Lpp:
/// X_HL = q' (x_vv v^2 + x_vr v r L), Y_HL = q' (y_uv |u| v + y_ur u r L),
/// N_HL = q' L (n_uv u v + n_ur |u| r L), q' = 1/2 rho L T.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct LiftCoefficients {
    pub x_vv: f64,
    pub x_vr: f64,
    pub y_uv: f64,
    pub y_ur: f64,
    pub n_uv: f64,
    pub n_ur: f64,
}

/// Cross-flow drag by strip integration over the Lpp.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct CrossFlow {
    /// Number of strips over the length.
    pub strips: usize,
    /// Sectional 2D drag coefficient for every strip; when absent, Hoerner's curve at each
    /// section's B/(2T).
    #[serde(default)]
    pub cd: Option<f64>,
    /// Section beam and draft along the hull (x increasing), linearly interpolated; when empty,
    /// the hull's beam and draft over the whole Lpp.
    #[serde(default)]
    pub sections: Vec<Section>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Section {
    /// m, body frame
    pub x: f64,
    /// m
    pub beam: f64,
    /// m
    pub draft: f64,
}

/// Calm-water resistance R_T(u) = linear |u| + quadratic u^2, acting against u, N.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Resistance {
    /// N s/m
    pub linear: f64,
    /// N s^2/m^2
    pub quadratic: f64,
}

/// Wind areas above the waterline (DNV-ST-0111 Level 1 wind model).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct WindAreas {
    /// Frontal projected area A_F, m^2.
    pub frontal_area: f64,
    /// Lateral projected area A_L, m^2.
    pub lateral_area: f64,
    /// Longitudinal position of the lateral area's centre x_L,air, m (body frame).
    pub x_lateral: f64,
}

/// Underwater areas for the current load; absent values are B T and Lpp T.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct CurrentAreas {
    #[serde(default)]
    pub frontal_area: Option<f64>,
    #[serde(default)]
    pub lateral_area: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum ThrusterKind {
    /// Azimuthing thruster: thrust along its azimuth angle, slewed at a finite rate.
    Azimuth,
    /// Transverse tunnel (bow) thruster: thrust along y, either sign.
    Tunnel,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Thruster {
    pub name: String,
    pub kind: ThrusterKind,
    /// Position in the body frame, m.
    pub x: f64,
    pub y: f64,
    /// Propeller diameter, m.
    pub diameter: f64,
    pub propeller: PropellerSpec,
    /// Wake fraction w: V_A = V (1 - w).
    pub wake_fraction: f64,
    /// Relative rotative efficiency eta_R (eq. 6).
    pub relative_rotative_efficiency: f64,
    /// Motor speed / propeller speed.
    pub gear_ratio: f64,
    /// Largest thrust the allocator may ask of this thruster, N.
    pub max_thrust: f64,
    /// Azimuth slewing rate, deg/s (azimuth thrusters only).
    #[serde(default)]
    pub slew_rate_deg_s: Option<f64>,
    /// Loss of tunnel thrust with forward speed (tunnel thrusters only; absent = no loss).
    #[serde(default)]
    pub tunnel_loss: Option<TunnelLoss>,
    /// Allocation weight on this thruster's squared thrust (eq. 20 uses 1 for all).
    #[serde(default = "one")]
    pub allocation_weight: f64,
    pub motor: DcMotorSpec,
    pub transmission: Transmission,
}

/// Which open-water characteristic the propeller follows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct PropellerSpec {
    pub table: PropellerTable,
    /// P/D, for the Ka-series polynomial (0.6 to 1.4).
    #[serde(default)]
    pub pitch_ratio: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub enum PropellerTable {
    /// Wageningen Ka 4-70 in nozzle 19A regression polynomial (first quadrant), `data/ka4-70-19a-polynomial.csv`.
    #[serde(rename = "ka4-70-19a")]
    Ka4_70Nozzle19A,
    /// Wageningen B4-70 four-quadrant Fourier series, `data/b4-70-four-quadrant-fourier.csv`.
    #[serde(rename = "b4-70")]
    B4_70,
}

/// Tunnel-thrust ratio versus u / V_jet: 1 - (1 - min_ratio) s e^(1 - s), s = (u/V_jet) / at_speed_ratio.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct TunnelLoss {
    /// Smallest thrust ratio T/T0.
    pub min_ratio: f64,
    /// u / V_jet at which it occurs.
    pub at_speed_ratio: f64,
}

/// DC motor (eq. 2-3) and the inertia of the whole shaft line referred to the motor (eq. 4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct DcMotorSpec {
    /// Armature resistance R, ohm.
    pub resistance: f64,
    /// Armature inductance L, H.
    pub inductance: f64,
    /// Back-EMF and torque constant Ke, V s/rad = N m/A.
    pub ke: f64,
    /// Total inertia I_T referred to the motor shaft, kg m^2.
    pub inertia: f64,
    /// Largest applied voltage magnitude, V.
    pub voltage_limit: f64,
}

/// Transmission efficiency eta_TR(n), logarithmic from eta_idle at rest to eta_max at max_speed (eq. 5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Transmission {
    pub eta_idle: f64,
    pub eta_max: f64,
    /// Motor speed at which eta_max is reached, rad/s.
    pub max_speed: f64,
}

/// Why a vessel document could not be used.
#[derive(Debug, thiserror::Error)]
pub enum VesselError {
    #[error("{0}")]
    Parse(String),
    #[error("{0}")]
    Invalid(#[from] ValidationErrors),
    #[error("unknown vessel '{0}' (built in: {names})", names = builtin_names().join(", "))]
    UnknownBuiltin(String),
}

/// Names of the vessels compiled into the crate.
pub fn builtin_names() -> Vec<&'static str> {
    vec!["tug-model"]
}

impl Vessel {
    /// A built-in vessel by name.
    pub fn builtin(name: &str) -> Result<Vessel, VesselError> {
        match name {
            "tug-model" => Vessel::from_toml_str(TUG_MODEL_TOML),
            other => Err(VesselError::UnknownBuiltin(other.to_string())),
        }
    }

    /// The built-in vessel's TOML source.
    pub fn builtin_source(name: &str) -> Option<&'static str> {
        (name == "tug-model").then_some(TUG_MODEL_TOML)
    }

    pub fn from_toml_str(text: &str) -> Result<Vessel, VesselError> {
        let vessel: Vessel = toml::from_str(text).map_err(|e| VesselError::Parse(e.to_string()))?;
        vessel.validate()?;
        Ok(vessel)
    }

    pub fn from_json_str(text: &str) -> Result<Vessel, VesselError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let vessel: Vessel = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            VesselError::Parse(if path == "." {
                e.inner().to_string()
            } else {
                format!("{path}: {}", e.inner())
            })
        })?;
        vessel.validate()?;
        Ok(vessel)
    }

    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// The paper's non-dimensional reference: the largest azimuth thruster's maximum thrust
    /// (the largest of any thruster when there is no azimuth), N.
    pub fn reference_thrust(&self) -> f64 {
        let largest = |azimuth_only: bool| {
            self.thrusters
                .iter()
                .filter(|t| !azimuth_only || t.kind == ThrusterKind::Azimuth)
                .map(|t| t.max_thrust)
                .fold(0.0, f64::max)
        };
        let azimuth = largest(true);
        if azimuth > 0.0 {
            azimuth
        } else {
            largest(false)
        }
    }

    /// Every value finite and in its physical range; errors name the field.
    pub fn validate(&self) -> Result<(), ValidationErrors> {
        let mut c = Checker::new();
        if self.name.trim().is_empty() {
            c.fail("name", "must not be empty");
        }
        c.positive("froude_scale", self.froude_scale);
        c.at("densities", |c| {
            c.positive("water", self.densities.water);
            c.positive("air", self.densities.air);
        });
        c.at("hull", |c| self.hull.check(c));
        c.at("wind", |c| {
            c.non_negative("frontal_area", self.wind.frontal_area);
            c.non_negative("lateral_area", self.wind.lateral_area);
            c.within(
                "x_lateral",
                self.wind.x_lateral,
                -self.hull.loa,
                self.hull.loa,
            );
        });
        c.at("current", |c| {
            if let Some(a) = self.current.frontal_area {
                c.non_negative("frontal_area", a);
            }
            if let Some(a) = self.current.lateral_area {
                c.non_negative("lateral_area", a);
            }
        });
        self.check_thrusters(&mut c);
        c.finish()
    }

    fn check_thrusters(&self, c: &mut Checker) {
        if self.thrusters.is_empty() {
            c.fail("thrusters", "must list at least one thruster");
            return;
        }
        if self.thrusters.len() > MAX_THRUSTERS {
            c.fail(
                "thrusters",
                format!(
                    "at most {MAX_THRUSTERS} thrusters, got {}",
                    self.thrusters.len()
                ),
            );
        }
        for (i, t) in self.thrusters.iter().enumerate() {
            c.at("thrusters", |c| {
                c.at(&format!("[{i}]"), |c| t.check(c, self.hull.loa));
            });
            if self.thrusters[..i].iter().any(|o| o.name == t.name) {
                c.fail(
                    &format!("thrusters[{i}].name"),
                    format!("'{}' is used twice", t.name),
                );
            }
        }
        if !crate::allocation::is_fully_actuated(self) {
            c.fail(
                "thrusters",
                "cannot produce every combination of surge, sway and yaw (the thrust configuration matrix has rank < 3)",
            );
        }
    }
}

impl Hull {
    fn check(&self, c: &mut Checker) {
        for (name, v) in [
            ("loa", self.loa),
            ("lpp", self.lpp),
            ("beam", self.beam),
            ("draft", self.draft),
            ("mass", self.mass),
            ("izz", self.izz),
        ] {
            c.positive(name, v);
        }
        if self.lpp > self.loa {
            c.fail(
                "lpp",
                format!("must not exceed loa ({}), got {}", self.loa, self.lpp),
            );
        }
        c.within("x_g", self.x_g, -self.lpp / 2.0, self.lpp / 2.0);
        c.at("added_mass", |c| {
            c.non_negative("surge", self.added_mass.surge);
            c.non_negative("sway", self.added_mass.sway);
            c.non_negative("yaw", self.added_mass.yaw);
            c.finite("sway_yaw", self.added_mass.sway_yaw);
        });
        let l = &self.lift;
        c.at("lift", |c| {
            for (name, v) in [
                ("x_vv", l.x_vv),
                ("x_vr", l.x_vr),
                ("y_uv", l.y_uv),
                ("y_ur", l.y_ur),
                ("n_uv", l.n_uv),
                ("n_ur", l.n_ur),
            ] {
                c.finite(name, v);
            }
        });
        c.at("crossflow", |c| self.crossflow.check(c));
        c.at("resistance", |c| {
            c.non_negative("linear", self.resistance.linear);
            c.non_negative("quadratic", self.resistance.quadratic);
        });
    }
}

impl CrossFlow {
    fn check(&self, c: &mut Checker) {
        if !(1..=1000).contains(&self.strips) {
            c.fail(
                "strips",
                format!("must be between 1 and 1000, got {}", self.strips),
            );
        }
        if let Some(cd) = self.cd {
            c.positive("cd", cd);
        }
        if self.sections.len() == 1 {
            c.fail("sections", "needs at least two sections (or none)");
        }
        for (i, s) in self.sections.iter().enumerate() {
            c.at("sections", |c| {
                c.at(&format!("[{i}]"), |c| {
                    c.finite("x", s.x);
                    c.non_negative("beam", s.beam);
                    c.positive("draft", s.draft);
                });
            });
            if i > 0 && s.x <= self.sections[i - 1].x {
                c.fail(
                    &format!("sections[{i}].x"),
                    "sections must be in increasing x",
                );
            }
        }
    }
}

impl Thruster {
    fn check(&self, c: &mut Checker, loa: f64) {
        if self.name.trim().is_empty() {
            c.fail("name", "must not be empty");
        }
        c.within("x", self.x, -loa, loa);
        c.within("y", self.y, -loa, loa);
        c.positive("diameter", self.diameter);
        c.at("propeller", |c| match self.propeller.table {
            PropellerTable::Ka4_70Nozzle19A => match self.propeller.pitch_ratio {
                Some(pd) => c.within("pitch_ratio", pd, 0.6, 1.4),
                None => c.fail("pitch_ratio", "is required for table ka4-70-19a"),
            },
            PropellerTable::B4_70 => {
                if self.propeller.pitch_ratio.is_some() {
                    c.fail(
                        "pitch_ratio",
                        "the b4-70 table is for P/D about 1.0 only; remove it",
                    );
                }
            }
        });
        if c.finite("wake_fraction", self.wake_fraction)
            && !(0.0..1.0).contains(&self.wake_fraction)
        {
            c.fail(
                "wake_fraction",
                format!("must be in [0, 1), got {}", self.wake_fraction),
            );
        }
        c.within(
            "relative_rotative_efficiency",
            self.relative_rotative_efficiency,
            0.5,
            1.5,
        );
        c.positive("gear_ratio", self.gear_ratio);
        c.positive("max_thrust", self.max_thrust);
        c.positive("allocation_weight", self.allocation_weight);
        match (self.kind, self.slew_rate_deg_s) {
            (ThrusterKind::Azimuth, Some(rate)) => c.positive("slew_rate_deg_s", rate),
            (ThrusterKind::Azimuth, None) => {
                c.fail("slew_rate_deg_s", "is required for an azimuth thruster")
            }
            (ThrusterKind::Tunnel, Some(_)) => {
                c.fail("slew_rate_deg_s", "applies to azimuth thrusters only")
            }
            (ThrusterKind::Tunnel, None) => {}
        }
        if let Some(loss) = &self.tunnel_loss {
            if self.kind == ThrusterKind::Azimuth {
                c.fail("tunnel_loss", "applies to tunnel thrusters only");
            }
            c.at("tunnel_loss", |c| {
                c.within("min_ratio", loss.min_ratio, 0.0, 1.0);
                c.positive("at_speed_ratio", loss.at_speed_ratio);
            });
        }
        c.at("motor", |c| {
            let m = &self.motor;
            for (name, v) in [
                ("resistance", m.resistance),
                ("inductance", m.inductance),
                ("ke", m.ke),
                ("inertia", m.inertia),
                ("voltage_limit", m.voltage_limit),
            ] {
                c.positive(name, v);
            }
        });
        c.at("transmission", |c| {
            let t = &self.transmission;
            c.within("eta_idle", t.eta_idle, 0.01, 1.0);
            c.within("eta_max", t.eta_max, 0.01, 1.0);
            if t.eta_idle > t.eta_max {
                c.fail(
                    "eta_idle",
                    format!(
                        "must not exceed eta_max ({}), got {}",
                        t.eta_max, t.eta_idle
                    ),
                );
            }
            c.positive("max_speed", t.max_speed);
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_tug_loads_and_validates() {
        let v = Vessel::builtin("tug-model").unwrap();
        assert_eq!(v.hull.loa, 0.97);
        assert_eq!(v.hull.beam, 0.30);
        let azimuths = v
            .thrusters
            .iter()
            .filter(|t| t.kind == ThrusterKind::Azimuth)
            .count();
        assert_eq!(azimuths, 2);
        assert_eq!(v.thrusters.len(), 3);
    }

    #[test]
    fn toml_round_trip_is_lossless() {
        let v = Vessel::builtin("tug-model").unwrap();
        let again = Vessel::from_toml_str(&v.to_toml_string()).unwrap();
        assert_eq!(v, again);
        let json = serde_json::to_string(&v).unwrap();
        assert_eq!(Vessel::from_json_str(&json).unwrap(), v);
    }
}
