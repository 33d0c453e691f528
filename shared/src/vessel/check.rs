//! The vessel's validation: every value finite and in its physical range, every reference
//! resolved, the thrusters able to produce any (X, Y, N); each error names its field as the
//! vessel file spells it.

use crate::base::validation::{Checker, ValidationErrors};
use crate::vessel::{
    CrossFlow, Hull, MAX_THRUSTERS, PropellerTable, Thruster, ThrusterKind, Vessel,
};

impl Vessel {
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
        self.check_power(&mut c);
        if let Some(level2) = &self.level2 {
            c.at("level2", |c| level2.check(c));
        }
        c.finish()
    }

    fn check_power(&self, c: &mut Checker) {
        let names: Vec<&str> = self.thrusters.iter().map(|t| t.name.as_str()).collect();
        let power = self.power.as_ref();
        if let Some(p) = power {
            c.at("power", |c| p.check(c, &names));
        }
        for (i, t) in self.thrusters.iter().enumerate() {
            for (k, s) in t.switchboards.iter().enumerate() {
                if power.and_then(|p| p.switchboard_index(s)).is_none() {
                    c.fail(
                        &format!("thrusters[{i}].switchboards[{k}]"),
                        format!("no switchboard named '{s}' in power.switchboards"),
                    );
                }
            }
        }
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
        if !crate::vessel::is_fully_actuated(self) {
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
        ] {
            c.positive(name, v);
        }
        if self.lpp > self.loa {
            c.fail(
                "lpp",
                format!("must not exceed loa ({}), got {}", self.loa, self.lpp),
            );
        }
        self.check_dynamics(c);
        self.check_level1(c);
    }

    fn check_dynamics(&self, c: &mut Checker) {
        for (name, v) in [("mass", self.mass), ("izz", self.izz)] {
            if let Some(v) = v {
                c.positive(name, v);
            }
        }
        if let Some(x_g) = self.x_g {
            c.within("x_g", x_g, -self.lpp / 2.0, self.lpp / 2.0);
        }
        if let Some(a) = &self.added_mass {
            c.at("added_mass", |c| {
                c.non_negative("surge", a.surge);
                c.non_negative("sway", a.sway);
                c.non_negative("yaw", a.yaw);
                c.finite("sway_yaw", a.sway_yaw);
            });
        }
        if let Some(l) = &self.lift {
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
        }
        if let Some(cf) = &self.crossflow {
            c.at("crossflow", |c| cf.check(c));
        }
        if let Some(r) = &self.resistance {
            c.at("resistance", |c| {
                c.non_negative("linear", r.linear);
                c.non_negative("quadratic", r.quadratic);
            });
        }
        if let Some(cb) = self.block_coefficient {
            c.within("block_coefficient", cb, 0.3, 1.0);
        }
        // time-domain data without anything to take the mass from is a half-given model (a NaN
        // mass arrives as null through JSON): refused, where Level 1 data alone are accepted
        let dynamic = self.izz.is_some()
            || self.x_g.is_some()
            || self.added_mass.is_some()
            || self.lift.is_some()
            || self.crossflow.is_some()
            || self.resistance.is_some();
        if dynamic
            && self.mass.is_none()
            && self.displacement.is_none()
            && self.block_coefficient.is_none()
        {
            c.fail(
                "mass",
                "is required with the other time-domain data (or give displacement or block_coefficient)",
            );
        }
        if let Some(v) = self.displacement {
            c.positive_at_most("displacement", v, self.lpp * self.beam * self.draft);
        }
    }

    fn check_level1(&self, c: &mut Checker) {
        if let Some(los) = self.los {
            c.positive_at_most("los", los, 1.5 * self.loa);
        }
        if let Some(x) = self.x_los {
            c.within("x_los", x, -self.loa, self.loa);
        }
        if let Some(a) = self.bow_angle {
            c.within("bow_angle", a, 1e-3, std::f64::consts::FRAC_PI_2);
        }
        for (i, p) in self.waterline.iter().enumerate() {
            c.at("waterline", |c| {
                c.at(&format!("[{i}]"), |c| {
                    c.finite("x", p[0]);
                    c.non_negative("half_breadth", p[1]);
                });
            });
        }
        if let Some(a) = self.waterplane_area_aft {
            c.positive_at_most("waterplane_area_aft", a, self.lpp * self.beam);
        }
        if let Some(cw) = self.c_wl_aft {
            c.within("c_wl_aft", cw, 0.1, 2.0);
        }
        if self.waterplane_area_aft.is_some() && self.c_wl_aft.is_some() {
            c.fail("c_wl_aft", "give waterplane_area_aft or c_wl_aft, not both");
        }
        for (i, s) in self.skegs.iter().enumerate() {
            c.at("skegs", |c| {
                c.at(&format!("[{i}]"), |c| {
                    c.within("x", s.x, -self.loa, self.loa);
                    c.within("y", s.y, -self.beam, self.beam);
                });
            });
        }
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
        if let Some(t) = self.max_thrust {
            c.positive("max_thrust", t);
        }
        c.positive("allocation_weight", self.allocation_weight);
        self.check_level1(c, loa);
        self.check_dynamics(c);
    }

    fn check_level1(&self, c: &mut Checker, loa: f64) {
        use crate::vessel::ActuatorType;
        let kind_fits = matches!(
            (self.actuator_type(), self.kind),
            (
                ActuatorType::Azimuth | ActuatorType::Pod | ActuatorType::Cycloidal,
                ThrusterKind::Azimuth
            ) | (ActuatorType::Tunnel, ThrusterKind::Tunnel)
                | (ActuatorType::ShaftLine, ThrusterKind::ShaftLine)
        );
        if !kind_fits {
            c.fail(
                "type",
                format!(
                    "a {:?} thruster cannot have kind {:?} (azimuth, pod and cycloidal turn: kind azimuth; tunnel: tunnel; shaft_line: shaft_line)",
                    self.actuator_type(),
                    self.kind
                ),
            );
        }
        if let Some(p) = self.power_kw {
            c.positive("power_kw", p);
        }
        if self.max_thrust.is_none() && self.power_kw.is_none() {
            c.fail(
                "power_kw",
                "is required when max_thrust (the maker's thrust) is absent",
            );
        }
        if let Some(z) = self.z {
            c.within("z", z, -loa, loa);
        }
        if self.inlet.is_some() && self.kind != ThrusterKind::Tunnel {
            c.fail("inlet", "applies to tunnel thrusters only");
        }
        if let Some(r) = &self.rudder {
            if self.kind != ThrusterKind::ShaftLine {
                c.fail("rudder", "applies to shaft_line thrusters only");
            }
            c.at("rudder", |c| {
                c.positive("area", r.area);
                c.positive_at_most("max_angle_deg", r.max_angle_deg, 90.0);
            });
        }
        for (i, s) in self.switchboards.iter().enumerate() {
            if s.trim().is_empty() {
                c.fail(&format!("switchboards[{i}]"), "must not be empty");
            }
        }
    }

    fn check_dynamics(&self, c: &mut Checker) {
        if let Some(p) = &self.propeller {
            c.at("propeller", |c| c.positive("kt_scale", p.kt_scale));
            c.at("propeller", |c| match p.table {
                PropellerTable::Ka4_70Nozzle19A => match p.pitch_ratio {
                    Some(pd) => c.within("pitch_ratio", pd, 0.6, 1.4),
                    None => c.fail("pitch_ratio", "is required for table ka4-70-19a"),
                },
                PropellerTable::B4_70 => {
                    if p.pitch_ratio.is_some() {
                        c.fail(
                            "pitch_ratio",
                            "the b4-70 table is for P/D about 1.0 only; remove it",
                        );
                    }
                }
            });
        }
        if let Some(w) = self.wake_fraction
            && c.finite("wake_fraction", w)
            && !(0.0..1.0).contains(&w)
        {
            c.fail("wake_fraction", format!("must be in [0, 1), got {w}"));
        }
        if let Some(eta) = self.relative_rotative_efficiency {
            c.within("relative_rotative_efficiency", eta, 0.5, 1.5);
        }
        if let Some(g) = self.gear_ratio {
            c.positive("gear_ratio", g);
        }
        match (self.kind, self.slew_rate_deg_s) {
            (ThrusterKind::Azimuth, Some(rate)) => c.positive("slew_rate_deg_s", rate),
            (ThrusterKind::ShaftLine, Some(rate)) if self.rudder.is_some() => {
                c.positive("slew_rate_deg_s", rate)
            }
            (ThrusterKind::Tunnel | ThrusterKind::ShaftLine, Some(_)) => c.fail(
                "slew_rate_deg_s",
                "applies to azimuths and to the rudders of shaft lines only",
            ),
            _ => {}
        }
        if let Some(loss) = &self.tunnel_loss {
            if self.kind != ThrusterKind::Tunnel {
                c.fail("tunnel_loss", "applies to tunnel thrusters only");
            }
            c.at("tunnel_loss", |c| {
                c.within("min_ratio", loss.min_ratio, 0.0, 1.0);
                c.positive("at_speed_ratio", loss.at_speed_ratio);
            });
        }
        if let Some(m) = &self.motor {
            c.at("motor", |c| {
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
        }
        if let Some(t) = &self.transmission {
            c.at("transmission", |c| {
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
        if let Some(d) = &self.drive {
            if self.motor.is_some() {
                c.fail(
                    "drive",
                    "give a DC motor (motor) or an electric drive (drive), not both",
                );
            }
            c.at("drive", |c| {
                for (name, v) in [
                    ("rated_speed", d.rated_speed),
                    ("torque_limit", d.torque_limit),
                    ("power_limit_kw", d.power_limit_kw),
                    ("ramp_time_s", d.ramp_time_s),
                    ("speed_time_constant_s", d.speed_time_constant_s),
                    ("torque_time_constant_s", d.torque_time_constant_s),
                    ("inertia", d.inertia),
                ] {
                    c.positive(name, v);
                }
            });
        }
    }
}
