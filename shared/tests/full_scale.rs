//! The full-scale time domain (Level 3 issue): psv-80's dynamic model estimated from its Level 1
//! data, the DNV-ST-0111 [6.1.3.10] simulator tests as psv-80 scenarios, failure transients.

use dpcap_shared::control::controller::ControllerGains;
use dpcap_shared::estimates::DriveSpec;
use dpcap_shared::estimates::thruster::design_thrust;
use dpcap_shared::plant::Plant;
use dpcap_shared::simulation::builtin_scenarios::builtin_scenario;
use dpcap_shared::simulation::runner::{Run, scales, simulate};
use dpcap_shared::simulation::scenario::{FailureSpec, Mode, Scenario};
use dpcap_shared::thrust::propeller::open_water;
use dpcap_shared::vessel::Vessel;
mod common;
use common::{tug, twin_screw};

fn psv() -> Vessel {
    Vessel::builtin("psv-80").unwrap()
}

fn run(name: &str) -> Run {
    let s = builtin_scenario(name).unwrap_or_else(|| panic!("built-in {name}"));
    assert_eq!(s.vessel, "psv-80");
    simulate(&psv(), &s).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn col<'a>(r: &'a Run, name: &str) -> &'a [f64] {
    r.series
        .column(name)
        .unwrap_or_else(|| panic!("channel {name}"))
}

fn last(r: &Run, name: &str) -> f64 {
    *col(r, name).last().unwrap()
}

#[test]
fn psv80_is_simulatable_from_its_level1_data_and_c_b() {
    let v = psv();
    let td = v.time_domain().unwrap();
    for field in [
        "hull.mass",
        "hull.izz",
        "hull.added_mass",
        "hull.lift",
        "hull.crossflow",
        "hull.resistance",
    ] {
        assert!(td.estimated.iter().any(|f| f == field), "{field} estimated");
    }
    // rho C_B Lpp B T
    assert!((td.hull.mass - 1026.0 * 0.70 * 80.0 * 18.0 * 6.0).abs() < 1e-6);
    // radius of gyration a quarter of Lpp
    assert!((td.hull.izz / td.hull.mass - 400.0).abs() < 1e-9);
    let a = &td.hull.added_mass;
    assert!(
        a.sway > 0.5 * td.hull.mass && a.sway < 1.5 * td.hull.mass,
        "sway added mass {}",
        a.sway
    );
    // the cross-flow sections carry the file's underwater lateral area
    let cf = &td.hull.crossflow;
    assert!((cf.sections[0].draft * 80.0 - 490.0).abs() < 1e-9);
    // the tug gives every value itself: nothing is estimated, its results stay the paper's
    assert!(tug().time_domain().unwrap().estimated.is_empty());
}

#[test]
fn each_estimated_propeller_gives_the_level1_nominal_thrust_at_its_rated_power() {
    let v = psv();
    let td = v.time_domain().unwrap();
    let plant = Plant::new(&v).unwrap();
    for (k, t) in v.thrusters.iter().enumerate() {
        let d = &td.thrusters[k];
        let DriveSpec::Electric(drive) = &d.drive else {
            panic!("{}: an electric drive", t.name)
        };
        let n = drive.rated_speed / std::f64::consts::TAU / d.gear_ratio;
        let (thrust, torque) = open_water(
            &plant.thrusters[k].characteristic,
            1026.0,
            t.diameter,
            n,
            0.0,
        );
        let t_nom = design_thrust(t);
        assert!(
            (thrust / t_nom - 1.0).abs() < 1e-9,
            "{}: {thrust} vs T_nom {t_nom}",
            t.name
        );
        // the power at that point is P_B eta_M (Table 3-4: 0.93 for azimuths and tunnels)
        let power = torque * std::f64::consts::TAU * n;
        let p_b = t.power_kw.unwrap() * 1e3;
        assert!(
            (power / (0.93 * p_b) - 1.0).abs() < 1e-9,
            "{}: {power} W",
            t.name
        );
        assert!((drive.power_limit_kw * 1e3 - power).abs() < 1e-6);
        assert!((d.max_thrust / thrust - 1.0).abs() < 1e-12);
    }
}

#[test]
fn bandwidth_gains_reproduce_the_tugs_tuned_surge_and_sway_loop() {
    let v = tug();
    let plant = Plant::new(&v).unwrap();
    let m = &plant.body.mass_matrix;
    let g = ControllerGains::from_bandwidth(
        [m[(0, 0)], m[(1, 1)], m[(2, 2)]],
        scales(&v),
        v.froude_scale,
    );
    let tuned = v.controller.clone().unwrap();
    for axis in 0..2 {
        assert!(
            (g.kp[axis] / tuned.kp[axis] - 1.0).abs() < 0.06,
            "kp[{axis}] {} vs {}",
            g.kp[axis],
            tuned.kp[axis]
        );
        assert!(
            (g.kd[axis] / tuned.kd[axis] - 1.0).abs() < 0.06,
            "kd[{axis}] {} vs {}",
            g.kd[axis],
            tuned.kd[axis]
        );
    }
    assert!((g.rate_hz - 30f64.sqrt()).abs() < 1e-12);
}

#[test]
fn full_thrust_moves_the_vessel_along_its_axis_and_ahead_to_a_steady_speed() {
    for (name, axis, sign) in [
        ("psv-80-dnv-full-thrust-surge-pos", 0, 1.0),
        ("psv-80-dnv-full-thrust-surge-neg", 0, -1.0),
        ("psv-80-dnv-full-thrust-sway-pos", 1, 1.0),
        ("psv-80-dnv-full-thrust-sway-neg", 1, -1.0),
        ("psv-80-dnv-full-thrust-yaw-pos", 2, 1.0),
        ("psv-80-dnv-full-thrust-yaw-neg", 2, -1.0),
    ] {
        let r = run(name);
        let velocity = ["u_mps", "v_mps", "r_deg_s"];
        let t = col(&r, "t_s");
        // two minutes in (drives ramped, azimuths turned): moving the right way, and the other
        // motions small beside it (the joystick holds no heading: later the hull's yaw moment
        // turns a vessel pushed sideways)
        let at = t.iter().position(|&x| x >= 120.0).unwrap();
        let along = col(&r, velocity[axis])[at];
        assert!(along * sign > 0.0, "{name}: moves the right way ({along})");
        if axis < 2 {
            // over ground, along the axis it was pushed (the paper's allocator, saturated by the
            // 5x lever, trades a little yaw moment for sway: the vessel turns some degrees)
            let position = ["x_m", "y_m"];
            let (on, off) = (col(&r, position[axis])[at], col(&r, position[1 - axis])[at]);
            assert!(
                on * sign > 3.0 * off.abs(),
                "{name}: {on} m along, {off} m across"
            );
        }
        let force = ["tau_d_x_n", "tau_d_y_n", "tau_d_n_nm"][axis];
        assert!(
            col(&r, force)[at] * sign > 0.0,
            "{name}: thrust along the axis"
        );
    }
    // ahead, steady: the last minute changes the speed by less than 1 %, and there the thrust
    // balances the hull's resistance (the estimate's friction resistance)
    let r = run("psv-80-dnv-full-thrust-surge-pos");
    let (u, t) = (col(&r, "u_mps"), col(&r, "t_s"));
    let end = u[u.len() - 1];
    let minute = t.iter().position(|&x| x >= t[t.len() - 1] - 60.0).unwrap();
    assert!(
        (u[minute] / end - 1.0).abs() < 0.01,
        "{} then {end}",
        u[minute]
    );
    let plant = Plant::new(&psv()).unwrap();
    let resistance = plant.hull.resistance(end);
    let thrust = last(&r, "tau_d_x_n");
    assert!(
        (thrust / resistance - 1.0).abs() < 0.02,
        "thrust {thrust} N vs resistance {resistance} N at {end} m/s"
    );
    assert!(end > 3.0 && end < 12.0, "full ahead {end} m/s");
}

#[test]
fn setpoint_steps_settle_on_the_new_setpoint() {
    for (name, channel, step, tolerance) in [
        ("psv-80-dnv-step-surge-10m", "x_m", 10.0, 0.1),
        ("psv-80-dnv-step-sway-10m", "y_m", 10.0, 0.1),
        ("psv-80-dnv-step-yaw-20deg", "psi_deg", 20.0, 0.2),
    ] {
        let r = run(name);
        let y = col(&r, channel);
        let end = y[y.len() - 1];
        assert!((end - step).abs() < tolerance, "{name}: ends at {end}");
        let peak = y.iter().copied().fold(f64::MIN, f64::max);
        assert!(peak < 1.25 * step, "{name}: overshoots to {peak}");
    }
}

#[test]
fn free_floating_drifts_with_current_wind_and_waves() {
    // (load, from, channel of the drift, sign): from ahead it goes aft, from starboard to port
    for load in ["current", "wind", "waves"] {
        for (from, channel, sign) in [
            (0.0, "x_m", -1.0),
            (90.0, "y_m", -1.0),
            (180.0, "x_m", 1.0),
            (270.0, "y_m", 1.0),
        ] {
            let name = format!("psv-80-dnv-free-floating-{load}-{from}");
            let r = run(&name);
            let along = last(&r, channel) * sign;
            let across = last(&r, if channel == "x_m" { "y_m" } else { "x_m" });
            assert!(along > 1.0, "{name}: drifted {along} m downstream");
            assert!(
                across.abs() < along,
                "{name}: {across} m across, {along} m along"
            );
        }
    }
    // in a uniform current the hull's forces act on the relative velocity: in beam current the
    // free hull speeds up toward the current's speed, never past it, as quadratic cross-flow
    // drag allows (M dv_r/dt = -k v_r |v_r|: v_r = 1 / (1 + k t / M), about 0.1 m/s at 600 s)
    let r = run("psv-80-dnv-free-floating-current-90");
    let (u, v, psi) = (col(&r, "u_mps"), col(&r, "v_mps"), col(&r, "psi_deg"));
    // the water moves toward port (-y, earth frame) at 1 m/s; the hull's velocity through it
    // (body frame: water velocity (-sin psi, -cos psi)) only decays, the flow dissipating it
    let relative: Vec<f64> = (0..u.len())
        .map(|i| {
            let (s, c) = psi[i].to_radians().sin_cos();
            (u[i] + s).hypot(v[i] + c)
        })
        .collect();
    assert!(
        relative.windows(2).all(|w| w[1] <= w[0] + 1e-6),
        "the relative speed only decays"
    );
    let end = relative[relative.len() - 1];
    assert!(end < 0.2, "still {end} m/s through the water after 600 s");
    // over ground, the hull turning in the flow overshoots the current's speed by 3 % at most
    let drift = (0..u.len()).map(|i| {
        let (s, c) = psi[i].to_radians().sin_cos();
        -(u[i] * s + v[i] * c)
    });
    assert!(drift.fold(0.0, f64::max) < 1.03);
}

/// psv-80 with its bow tunnels made identical and at one x: mirror-symmetric about the centre
/// line, SWBD 1 (AZ1 at y = -5.5, BT1) the mirror of SWBD 2.
fn symmetric_psv() -> Vessel {
    let mut v = psv();
    v.thrusters[3].x = v.thrusters[2].x;
    v.thrusters[3].inlet = v.thrusters[2].inlet;
    v
}

fn head_sea_with_failure(vessel: &Vessel, group: &str) -> Run {
    let level3 = dpcap_shared::capability::level3::Level3Options {
        directions_deg: vec![0.0],
        seeds: 1,
        duration_s: Some(900.0),
        ..Default::default()
    };
    let r = level3.resolve(vessel);
    let case = dpcap_shared::capability::level3::Level3Case {
        direction_deg: 0.0,
        wind_mps: 15.0,
        seed: 4,
        group: Some(group.into()),
    };
    let mut s: Scenario =
        dpcap_shared::capability::level3::case_scenario(vessel, &level3, &r, &case);
    s.criteria.as_mut().unwrap().stop_on_failure = false;
    s.failure = Some(FailureSpec {
        group: group.into(),
        at_s: 300.0,
    });
    simulate(vessel, &s).unwrap()
}

#[test]
fn losing_one_side_of_a_symmetric_layout_mirrors_the_footprint() {
    let v = symmetric_psv();
    let one = head_sea_with_failure(&v, "SWBD 1");
    let two = head_sea_with_failure(&v, "SWBD 2");
    let f = one.summary.failure.as_ref().unwrap();
    assert_eq!(f.thrusters_lost, vec!["AZ1", "BT1"]);
    assert_eq!(
        two.summary.failure.as_ref().unwrap().thrusters_lost,
        vec!["AZ2", "BT2"]
    );
    let (x1, y1, p1) = (col(&one, "x_m"), col(&one, "y_m"), col(&one, "psi_deg"));
    let (x2, y2, p2) = (col(&two, "x_m"), col(&two, "y_m"), col(&two, "psi_deg"));
    for i in 0..x1.len() {
        assert!(
            (x1[i] - x2[i]).abs() < 1e-3,
            "x at sample {i}: {} vs {}",
            x1[i],
            x2[i]
        );
        assert!(
            (y1[i] + y2[i]).abs() < 1e-3,
            "y at sample {i}: {} vs {}",
            y1[i],
            y2[i]
        );
        assert!(
            (p1[i] + p2[i]).abs() < 1e-3,
            "psi at sample {i}: {} vs {}",
            p1[i],
            p2[i]
        );
    }
    // the lost drives spin down: AZ1's thrust is gone a minute after the failure
    let t = col(&one, "t_s");
    let later = t.iter().position(|&x| x >= 360.0).unwrap();
    assert!(
        col(&one, "thrusters[0].thrust_n")[later].abs() < 0.02 * design_thrust(&v.thrusters[0])
    );
    // and the survivors push harder: AZ2 takes the load
    let before = t.iter().position(|&x| x >= 290.0).unwrap();
    let az2 = col(&one, "thrusters[1].thrust_n");
    assert!(
        az2[later] > 1.5 * az2[before],
        "AZ2 {} -> {}",
        az2[before],
        az2[later]
    );
    assert!(f.max_position_error_m > 0.0 && f.at_s == 300.0);
}

#[test]
fn an_unknown_failure_group_is_named_in_the_error() {
    let mut s = builtin_scenario("psv-80-dnv-step-surge-10m").unwrap();
    s.failure = Some(FailureSpec {
        group: "SWBD 9".into(),
        at_s: 10.0,
    });
    let e = simulate(&psv(), &s).unwrap_err().to_string();
    assert!(
        e.contains("failure.group") && e.contains("SWBD 1, SWBD 2"),
        "{e}"
    );
    assert!(matches!(s.mode, Mode::StationKeeping { .. }));
}

#[test]
fn sensor_noise_and_delay_reach_the_controller_seeded() {
    use dpcap_shared::control::sensors::SensorSpec;
    let mut s = builtin_scenario("psv-80-dnv-step-surge-10m").unwrap();
    s.mode = Mode::StationKeeping { setpoints: vec![] };
    s.duration_s = 600.0;
    let clean = simulate(&psv(), &s).unwrap().summary;
    assert!(
        clean.max_position_error_m < 1e-9,
        "calm and exact: {}",
        clean.max_position_error_m
    );
    s.sensors = Some(SensorSpec {
        position_noise_m: 0.5,
        heading_noise_deg: 0.1,
        delay_s: 1.0,
    });
    let noisy = simulate(&psv(), &s).unwrap().summary;
    // the controller answers noise it cannot tell from motion: the vessel moves, a little
    assert!(
        noisy.max_position_error_m > 1e-3 && noisy.max_position_error_m < 1.0,
        "{}",
        noisy.max_position_error_m
    );
    assert_eq!(
        noisy,
        simulate(&psv(), &s).unwrap().summary,
        "the same seed, the same run"
    );
    s.seed += 1;
    assert_ne!(noisy, simulate(&psv(), &s).unwrap().summary);
    s.sensors.as_mut().unwrap().delay_s = -1.0;
    let e = simulate(&psv(), &s).unwrap_err().to_string();
    assert!(e.contains("sensors.delay_s"), "{e}");
}

/// On a hull held still, full thrust ahead drives each azimuth to its rated point: the thrust it
/// delivers is the Level 1 T_nom it was sized to, and the drive's shaft power (torque x speed)
/// is the rated P_B eta_M, two routes to the same point (the propeller's characteristic and the
/// drive's limits).
#[test]
fn full_thrust_on_a_held_hull_reaches_the_rated_thrust_and_power() {
    let mut rig = held_psv();
    let td = rig.time_domain().unwrap();
    // the drives' own limits: switchboards that give any power
    if let Some(power) = rig.power.as_mut() {
        power
            .switchboards
            .iter_mut()
            .for_each(|s| s.generated_kw = 1e6);
    }
    let r = simulate(
        &rig,
        &builtin_scenario("psv-80-dnv-full-thrust-surge-pos").unwrap(),
    )
    .unwrap();
    for k in 0..2 {
        let DriveSpec::Electric(drive) = &td.thrusters[k].drive else {
            panic!("an electric drive")
        };
        let thrust = last(&r, &format!("thrusters[{k}].thrust_n"));
        let t_nom = design_thrust(&rig.thrusters[k]);
        assert!(
            (thrust / t_nom - 1.0).abs() < 0.01,
            "AZ{}: {thrust} N vs T_nom {t_nom} N",
            k + 1
        );
        let power = last(&r, &format!("thrusters[{k}].torque_nm"))
            * last(&r, &format!("thrusters[{k}].shaft_speed_rad_s"));
        let rated = drive.power_limit_kw * 1e3;
        assert!(
            (power / rated - 1.0).abs() < 0.01,
            "AZ{}: {power} W vs rated {rated} W",
            k + 1
        );
    }
}

/// psv-80 with a hull a million times heavier: it stays where it is while the thrusters push.
fn held_psv() -> Vessel {
    let mut rig = psv();
    let td = rig.time_domain().unwrap();
    rig.hull.mass = Some(td.hull.mass * 1e6);
    rig.hull.izz = Some(td.hull.izz * 1e6);
    rig
}

/// Electrical power a drive draws per W of shaft power: P_B / (P_B eta_M).
fn draw_per_shaft_w(v: &Vessel, k: usize) -> f64 {
    let t = &v.thrusters[k];
    t.power_kw.unwrap() * 1e3 / dpcap_shared::estimates::thruster::shaft_power(t).unwrap()
}

/// The drives share their switchboard's power: full ahead, each azimuth (2,000 kW) draws only
/// what its switchboard gives its thrusters (1,800 kW less the 10 % reserve, DNV-ST-0111
/// [3.1.12.3], as Level 1), its electrical draw being the shaft power over eta_M. At bollard pull thrust goes with power to the 2/3 (T ~ n^2,
/// P ~ n^3), so it delivers (P / P_rated)^(2/3) of T_nom, P_rated being the drive's rated shaft
/// power P_B eta_M at which it gives T_nom.
#[test]
fn drives_on_one_switchboard_share_its_power() {
    let rig = held_psv();
    let td = rig.time_domain().unwrap();
    let r = simulate(
        &rig,
        &builtin_scenario("psv-80-dnv-full-thrust-surge-pos").unwrap(),
    )
    .unwrap();
    let available = 0.9 * 1800e3;
    for k in 0..2 {
        let power = last(&r, &format!("thrusters[{k}].torque_nm"))
            * last(&r, &format!("thrusters[{k}].shaft_speed_rad_s"));
        let tunnel = last(&r, &format!("thrusters[{}].torque_nm", k + 2))
            * last(&r, &format!("thrusters[{}].shaft_speed_rad_s", k + 2));
        let drawn =
            power * draw_per_shaft_w(&rig, k) + tunnel.max(0.0) * draw_per_shaft_w(&rig, k + 2);
        assert!(
            (drawn / available - 1.0).abs() < 0.01,
            "AZ{} {power} W + BT{} {tunnel} W vs {available} W",
            k + 1,
            k + 1
        );
        let DriveSpec::Electric(drive) = &td.thrusters[k].drive else {
            panic!("an electric drive")
        };
        let rated = drive.power_limit_kw * 1e3;
        assert!(power < 0.9 * rated, "AZ{}: the pool limits it", k + 1);
        let thrust = last(&r, &format!("thrusters[{k}].thrust_n"));
        let expected = design_thrust(&rig.thrusters[k]) * (power / rated).powf(2.0 / 3.0);
        assert!(
            (thrust / expected - 1.0).abs() < 0.02,
            "AZ{}: {thrust} N vs {expected} N",
            k + 1
        );
    }
}

/// No switchboard ever gives its drives more than it has: at every recorded sample of full
/// thrust ahead, before and after SWBD 1 is lost, the power drawn on each live switchboard
/// stays within its 1,620 kW (1 %: the cut acts on the torque commands, which the torque follows
/// through its 0.2 s lag while the shafts speed up); after the loss AZ1 and BT1 draw nothing.
#[test]
fn no_switchboard_gives_more_than_its_power_through_a_failure() {
    let rig = held_psv();
    let mut scenario = builtin_scenario("psv-80-dnv-full-thrust-surge-pos").unwrap();
    scenario.failure = Some(dpcap_shared::simulation::scenario::FailureSpec {
        group: "SWBD 1".into(),
        at_s: 0.5 * scenario.duration_s,
    });
    let r = simulate(&rig, &scenario).unwrap();
    let power = |k: usize| -> Vec<f64> {
        col(&r, &format!("thrusters[{k}].torque_nm"))
            .iter()
            .zip(col(&r, &format!("thrusters[{k}].shaft_speed_rad_s")))
            .map(|(q, w)| q * w)
            .collect()
    };
    // electrical: shaft power over eta_M
    let drawn = |k: usize| -> Vec<f64> {
        power(k)
            .iter()
            .map(|p| p * draw_per_shaft_w(&rig, k))
            .collect()
    };
    let (az1, az2, bt1, bt2) = (drawn(0), drawn(1), drawn(2), drawn(3));
    let t = col(&r, "t_s");
    let available = 0.9 * 1800e3;
    let mut drew_after = 0.0_f64;
    for i in 0..t.len() {
        for (board, (a, b)) in [("SWBD 1", (az1[i], bt1[i])), ("SWBD 2", (az2[i], bt2[i]))] {
            let drawn = a.max(0.0) + b.max(0.0);
            assert!(
                drawn <= available * 1.01,
                "{board} at {} s: {drawn} W",
                t[i]
            );
        }
        if t[i] > 0.5 * scenario.duration_s + 30.0 {
            drew_after = drew_after.max(az1[i].max(0.0) + bt1[i].max(0.0));
        }
    }
    assert!(
        drew_after < 1e3,
        "the lost drives still draw {drew_after} W"
    );
    // the board left still gives all it has to the azimuth pushing ahead
    let last = t.len() - 1;
    assert!(
        az2[last] + bt2[last].max(0.0) > 0.99 * available,
        "{}",
        az2[last]
    );
}

/// DNV-ST-0111 [6.1.3.7] compares the time domain's mean loads with Level 1's, the vessel
/// pinned. For psv-80 the wind ([3.5]) and the mean wave drift ([3.7]) are Level 1's formulas,
/// checked to the newton every 30 deg. The current is not: Level 1's [3.6] is
/// X = -0.07 q B T cos g, Y = -0.6 q A_L sin g, N = Y (x_L + clip(0.4 (1 - 2 g'/pi), -0.2, 0.25)
/// Lpp), while the time domain's is the hull of eq. (14) in the water's flow (u, v) = -V_c (cos g,
/// sin g): the cross-flow drag -rho/2 T C_D v|v| over Lpp (C_D taken from Level 1's 0.6 A_L / (Lpp T),
/// so the beam sway force is Level 1's), the lift q (y_uv |u| v, Lpp n_uv u v), the Munk moment
/// (a11 - a22) u v, the induced drag q x_vv v^2 and the resistance -R(u) (q = rho/2 Lpp T). They
/// agree by construction only in beam sway; elsewhere, every 5 deg, the measured differences
/// (0.75 m/s, Table 2-1's DP 6 row, where Level 1's beam sway force Y_b is 84.8 kN) are:
/// - sway: up to 0.191 Y_b (+22 % at 60 and 120 deg): the lift term ~ |cos g| sin g adds to a
///   cross-flow ~ sin g |sin g| where Level 1 is ~ sin g;
/// - yaw: up to 0.0239 Y_b Lpp (0.16 MN m at 135 deg, 15 % of Level 1's largest current moment):
///   the time domain's centre of pressure is fore-aft antisymmetric (Munk and lift ~ u v, the
///   uniform sections' cross-flow moment 0), Level 1's is not (x_L = -1.5 m, the clip at -0.2 and
///   +0.25 Lpp): no moment at beam against Level 1's +0.13 MN m;
/// - surge: up to 0.193 Y_b (16.3 kN at 90 deg), the induced drag q x_vv v^2 with x_vv = -(pi/2)
///   T/L (`estimates::hull::lift`): a low-aspect-ratio wing's drag applied at zero forward speed,
///   where Level 1 has none; in head current the resistance (1.2 kN) against Level 1's 2.2 kN.
///
/// The bounds below sit just above those figures: a change of the hull model or of Level 1's
/// current formulas that moves either load fails here. Port and starboard mirror exactly.
#[test]
fn the_time_domains_mean_loads_at_rest_are_level1s() {
    use dpcap_shared::capability::level1::capability::level1_hull;
    use dpcap_shared::environment::EnvironmentAt;
    use dpcap_shared::environment::level1_loads::level1_loads;
    use dpcap_shared::environment::table_2_1::{sea_at_wind, table_2_1};
    let v = psv();
    let hull = level1_hull(&v).unwrap();
    let plant = Plant::new(&v).unwrap();
    let sea = sea_at_wind(&table_2_1(1.0), 17.0);
    for deg in [
        0.0_f64, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0, 210.0, 240.0, 270.0, 300.0, 330.0,
    ] {
        let from = deg.to_radians();
        let l1 = level1_loads(&hull, &sea, from);
        let at = |wind: f64, current: f64, hs: f64| EnvironmentAt {
            wind_speed: wind,
            wind_from: from,
            current_speed: current,
            current_from: from,
            hs,
            tp: sea.tp_s,
            waves_from: from,
            slow_drift: 0.0,
        };
        let wind = plant.load_at_rest(&at(sea.wind_mps, 0.0, 0.0), 0.0);
        let waves = plant.load_at_rest(&at(0.0, 0.0, sea.hs_m), 0.0);
        for k in 0..3 {
            let scale = 1e3 * if k == 2 { v.hull.lpp } else { 1.0 };
            assert!(
                (wind[k] - l1.wind[k]).abs() < 1e-6 * scale,
                "{deg}: wind {wind:?} vs {:?}",
                l1.wind
            );
            assert!(
                (waves[k] - l1.waves[k]).abs() < 1e-6 * scale,
                "{deg}: waves {waves:?} vs {:?}",
                l1.waves
            );
        }
    }
    let current_at = |deg: f64| {
        plant.load_at_rest(
            &EnvironmentAt {
                current_speed: sea.current_mps,
                current_from: deg.to_radians(),
                ..EnvironmentAt::calm()
            },
            0.0,
        )
    };
    let level1_at = |deg: f64| level1_loads(&hull, &sea, deg.to_radians()).current;
    // beam: the sway force is Level 1's (the cross-flow C_D is chosen so), to rounding
    let (beam, l1_beam) = (current_at(90.0), level1_at(90.0));
    let y_b = l1_beam[1].abs();
    assert!((y_b - 84.8e3).abs() < 0.1e3, "{y_b} N");
    assert!(
        (beam[1] / l1_beam[1] - 1.0).abs() < 1e-9,
        "beam current sway {} N against Level 1's {} N",
        beam[1],
        l1_beam[1]
    );
    // ... with no moment (uniform sections, u = 0), where Level 1's x_L = -1.5 m gives
    // N = Y x_L = +0.127 MN m
    assert!(beam[2].abs() < 1e-6 * y_b * v.hull.lpp, "{beam:?}");
    assert!(
        (l1_beam[2] - l1_beam[1] * -1.5).abs() < 1e-6 * y_b,
        "{l1_beam:?}"
    );
    // ... and the induced drag q x_vv v^2 = (rho/2) Lpp T (-(pi/2) T/L) V^2 astern, Level 1 none
    let (t, speed) = (v.hull.draft, sea.current_mps);
    let rho = v.densities.water;
    let induced = -0.5 * rho * std::f64::consts::FRAC_PI_2 * t * t * speed * speed;
    assert!(
        (beam[0] - induced).abs() < 1e-6 * y_b,
        "beam surge {} N against q x_vv v^2 = {induced} N",
        beam[0]
    );
    assert!(l1_beam[0].abs() < 1e-6 * y_b);
    for i in 0..72 {
        let deg = 5.0 * f64::from(i);
        let (td, l1) = (current_at(deg), level1_at(deg));
        let sway = (td[1] - l1[1]).abs() / y_b;
        let yaw = (td[2] - l1[2]).abs() / (y_b * v.hull.lpp);
        let surge = (td[0] - l1[0]).abs() / y_b;
        assert!(
            sway <= 0.20 && yaw <= 0.025 && surge <= 0.20,
            "{deg} deg: the time domain's current {td:?} against Level 1's {l1:?} \
             (sway {sway:.4} Y_b, yaw {yaw:.4} Y_b Lpp, surge {surge:.4} Y_b)"
        );
        // both push to leeward, and turn the same way wherever Level 1's moment is larger than
        // the largest difference
        assert!(td[1] * l1[1] >= 0.0, "{deg} deg: {td:?} against {l1:?}");
        if l1[2].abs() > 0.025 * y_b * v.hull.lpp {
            assert!(td[2] * l1[2] > 0.0, "{deg} deg: {td:?} against {l1:?}");
        }
        // port and starboard mirror: (X, Y, N) from -g is (X, -Y, -N) from g
        let mirror = current_at(360.0 - deg);
        for (k, sign) in [(0, 1.0), (1, -1.0), (2, -1.0)] {
            let scale = y_b * if k == 2 { v.hull.lpp } else { 1.0 };
            assert!(
                (mirror[k] - sign * td[k]).abs() < 1e-9 * scale,
                "{deg} deg: {td:?} against {mirror:?} from {} deg",
                360.0 - deg
            );
        }
    }
}

/// Station keeping in weather from 60 deg off the bow: a rudder turns to make side force, within
/// its 30 deg, and the vessel is held closer than with the same shaft lines without rudders.
#[test]
fn shaft_lines_hold_station_with_their_rudders() {
    let run = |rudders: bool| {
        let vessel = twin_screw(rudders);
        let options = dpcap_shared::capability::level3::Level3Options {
            directions_deg: vec![60.0],
            seeds: 1,
            duration_s: Some(1200.0),
            ..Default::default()
        };
        let r = options.resolve(&vessel);
        let case = dpcap_shared::capability::level3::Level3Case {
            direction_deg: 60.0,
            wind_mps: 8.0,
            seed: 1,
            group: None,
        };
        let mut s = dpcap_shared::capability::level3::case_scenario(&vessel, &options, &r, &case);
        s.criteria.as_mut().unwrap().stop_on_failure = false;
        simulate(&vessel, &s).unwrap()
    };
    let with = run(true);
    let without = run(false);
    // the screw pushing ahead turns its rudder (the other may back, for yaw, rudder amidships)
    let largest = |r: &Run, k: usize| {
        col(r, &format!("thrusters[{k}].azimuth_deg"))
            .iter()
            .fold(0.0_f64, |m, a| m.max(a.abs()))
    };
    let turned = (0..2).map(|k| largest(&with, k)).fold(0.0, f64::max);
    assert!(
        turned > 1.0 && turned <= 30.0 + 1e-9,
        "rudders: {turned} deg"
    );
    assert!((0..2).all(|k| largest(&without, k) == 0.0));
    assert!(
        with.summary.max_position_error_m < without.summary.max_position_error_m,
        "{} m with rudders against {} m without",
        with.summary.max_position_error_m,
        without.summary.max_position_error_m
    );
}

/// Full ahead on the shaft lines: the vessel reaches the speed where their thrust equals the
/// estimated resistance, rudders amidships.
#[test]
fn shaft_lines_drive_the_vessel_ahead() {
    let vessel = twin_screw(true);
    let r = simulate(
        &vessel,
        &builtin_scenario("psv-80-dnv-full-thrust-surge-pos").unwrap(),
    )
    .unwrap();
    assert!(last(&r, "u_mps") > 3.0, "{} m/s", last(&r, "u_mps"));
    for k in 0..2 {
        assert!(last(&r, &format!("thrusters[{k}].azimuth_deg")).abs() < 1.0);
        assert!(last(&r, &format!("thrusters[{k}].thrust_n")) > 0.0);
    }
}
