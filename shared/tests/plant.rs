//! The plant model: equilibrium, dissipation, motor steady state and integrator convergence.

use dpcap_shared::plant::dc_motor::DcMotor;
use dpcap_shared::vessel::DcMotorSpec;
use dpcap_shared::{ActuatorInputs, EnvironmentAt, Integrator, Plant, PlantState, Vessel};
mod common;
use common::tug;
use nalgebra::Vector3;
use std::f64::consts::FRAC_PI_2;

/// Runs the plant open loop for `duration` s with held inputs and a constant environment.
fn run_open_loop(
    plant: &Plant,
    start: PlantState,
    inputs: &ActuatorInputs,
    env: EnvironmentAt,
    dt: f64,
    duration: f64,
    mut each_step: impl FnMut(f64, &PlantState),
) -> PlantState {
    let integrator = Integrator::new(plant, dt);
    let steps = (duration / dt).round() as usize;
    let mut state = start;
    for n in 0..steps {
        let t = n as f64 * dt;
        state = integrator.step(plant, &state, inputs, |_| env, t);
        each_step(t + dt, &state);
    }
    state
}

fn kinetic_energy(plant: &Plant, s: &PlantState) -> f64 {
    let nu = Vector3::from(s.velocity());
    0.5 * nu.dot(&(plant.body.mass_matrix * nu))
}

#[test]
fn with_nothing_acting_the_vessel_stays_exactly_at_rest() {
    let plant = Plant::new(&tug()).unwrap();
    let start = PlantState::default();
    let end = run_open_loop(
        &plant,
        start,
        &ActuatorInputs::default(),
        EnvironmentAt::calm(),
        0.01,
        60.0,
        |_, s| {
            assert_eq!(*s, start);
        },
    );
    assert_eq!(end, start);
}

#[test]
fn coasting_without_thrust_loses_kinetic_energy_monotonically() {
    let plant = Plant::new(&tug()).unwrap();
    let mut start = PlantState::default();
    start.set_velocity([0.3, 0.1, 0.2]);
    let mut last = kinetic_energy(&plant, &start);
    let first = last;
    run_open_loop(
        &plant,
        start,
        &ActuatorInputs::default(),
        EnvironmentAt::calm(),
        0.01,
        60.0,
        |t, s| {
            let e = kinetic_energy(&plant, s);
            assert!(e < last, "energy rose at t = {t}: {e} >= {last}");
            last = e;
        },
    );
    assert!(last < 0.01 * first, "after 60 s {last} of {first} J remain");
}

#[test]
fn dc_motor_reaches_its_closed_form_steady_state() {
    let motor = DcMotor::new(&DcMotorSpec {
        resistance: 1.5,
        inductance: 6e-4,
        ke: 0.02,
        inertia: 2e-5,
        voltage_limit: 4.8,
    });
    let damping = 1e-5; // viscous load, N m s/rad
    let (i_ss, w_ss) = motor.steady_state_viscous(4.0, damping);
    // explicit integration with a step far below L/R
    let (mut i, mut w) = (0.0, 0.0);
    let dt = 1e-6;
    for _ in 0..(3.0 / dt) as usize {
        let di = motor.current_rate(i, w, 4.0);
        let dw = (motor.torque(i) - damping * w) / 2e-5;
        i += dt * di;
        w += dt * dw;
    }
    assert!((w / w_ss - 1.0).abs() < 1e-6, "{w} vs {w_ss}");
    assert!((i / i_ss - 1.0).abs() < 1e-5, "{i} vs {i_ss}");
}

#[test]
fn bollard_steady_state_satisfies_eq_2_to_6() {
    // a bollard-pull rig: the hull made immovably heavy
    let mut rig = tug();
    *rig.hull.mass.as_mut().unwrap() *= 1e12;
    *rig.hull.izz.as_mut().unwrap() *= 1e12;
    let plant = Plant::new(&rig).unwrap();
    let mut inputs = ActuatorInputs::default();
    inputs.drive[..3].copy_from_slice(&[3.0, 4.0, -2.5]);
    let mut start = PlantState::default();
    start.set_azimuth(2, FRAC_PI_2);
    let mut state = start;
    let integrator = Integrator::new(&plant, 0.01);
    for n in 0..500 {
        state = integrator.step(
            &plant,
            &state,
            &inputs,
            |_| EnvironmentAt::calm(),
            n as f64 * 0.01,
        );
    }
    assert!(state.velocity().iter().all(|v| v.abs() < 1e-9));
    let (_, outputs) = plant.thruster_forces(&state, &EnvironmentAt::calm());
    for (k, t) in plant.thrusters.iter().enumerate() {
        let (i, w) = (state.current(k), state.motor_speed(k));
        let v = inputs.drive[k];
        // eq. (2) at rest: V = R i + Ke n_e
        let motor = t.drive.dc().unwrap();
        let electrical = v - motor.resistance * i - motor.ke * w;
        assert!(
            electrical.abs() < 1e-9 * v.abs(),
            "{}: {electrical}",
            t.name
        );
        // eq. (4)-(6) at rest: Ke i eta(n) = Q_O / (eta_R gear)
        let delivered = motor.torque(i) * t.shaft.efficiency(w);
        let load = outputs[k].torque / t.shaft.eta_r / t.shaft.gear_ratio;
        assert!(
            (delivered - load).abs() < 1e-9 * load.abs(),
            "{}: {delivered} vs {load}",
            t.name
        );
        assert_eq!(outputs[k].thrust.signum(), v.signum());
    }
}

/// A 60 s open-loop manoeuvre: both azimuths slewing to 30 deg and pushing, bow thruster on.
fn open_loop_response(dt: f64) -> PlantState {
    let plant = Plant::new(&tug()).unwrap();
    let mut inputs = ActuatorInputs::default();
    inputs.drive[..3].copy_from_slice(&[3.5, 3.0, 2.0]);
    inputs.azimuth_command[0] = 30f64.to_radians();
    inputs.azimuth_command[1] = 30f64.to_radians();
    let mut start = PlantState::default();
    start.set_azimuth(2, FRAC_PI_2);
    let env = EnvironmentAt::wind(3.0, 120f64.to_radians());
    run_open_loop(&plant, start, &inputs, env, dt, 60.0, |_, _| {})
}

#[test]
fn halving_the_step_changes_a_60_s_open_loop_response_by_less_than_0_1_percent() {
    let coarse = open_loop_response(0.02);
    let fine = open_loop_response(0.01);
    let finer = open_loop_response(0.005);
    let [x, y, psi] = fine.pose();
    let travel = x.hypot(y);
    assert!(
        travel > 1.0 && psi.abs() > 0.5,
        "the manoeuvre moves the boat: {travel} m, {psi} rad"
    );
    for (a, b) in [(coarse, fine), (fine, finer)] {
        let position = (a.pose()[0] - b.pose()[0]).hypot(a.pose()[1] - b.pose()[1]);
        assert!(
            position / travel < 1e-3,
            "position differs by {position} m of {travel} m"
        );
        assert!((a.pose()[2] - b.pose()[2]).abs() / psi.abs() < 1e-3);
        for k in 0..3 {
            let (wa, wb) = (a.motor_speed(k), b.motor_speed(k));
            assert!((wa - wb).abs() / wb.abs() < 1e-3, "motor {k}: {wa} vs {wb}");
            let (ia, ib) = (a.current(k), b.current(k));
            assert!(
                (ia - ib).abs() / ib.abs() < 1e-3,
                "current {k}: {ia} vs {ib}"
            );
        }
    }
}

#[test]
fn same_inputs_give_bit_identical_results() {
    assert_eq!(open_loop_response(0.01), open_loop_response(0.01));
}

/// The port-starboard mirror of a state of the symmetric tug: y, psi, v, r change sign, the two
/// azimuths swap (angles negated), the tunnel runs the other way.
fn mirror(s: &PlantState) -> PlantState {
    let mut m = *s;
    let [x, y, psi] = s.pose();
    let [u, v, r] = s.velocity();
    m.set_pose([x, -y, -psi]);
    m.set_velocity([u, -v, -r]);
    m.set_motor(0, s.current(1), s.motor_speed(1));
    m.set_motor(1, s.current(0), s.motor_speed(0));
    m.set_azimuth(0, -s.azimuth(1));
    m.set_azimuth(1, -s.azimuth(0));
    m.set_motor(2, -s.current(2), -s.motor_speed(2));
    m.set_speed_integral(0, s.speed_integral(1));
    m.set_speed_integral(1, s.speed_integral(0));
    m.set_speed_integral(2, -s.speed_integral(2));
    m
}

/// The derivative at the mirror of `s` under the mirrored inputs is the mirror of the
/// derivative at `s`, to 1e-12, in a quartering wind, current and sea.
fn assert_mirror_symmetric(
    plant: &Plant,
    s: &PlantState,
    inputs: &ActuatorInputs,
    mirrored_inputs: &ActuatorInputs,
) -> PlantState {
    let env = EnvironmentAt {
        wind_speed: 4.0,
        wind_from: 0.7,
        current_speed: 0.1,
        current_from: 1.9,
        hs: 0.03,
        tp: 1.2,
        waves_from: 2.5,
        slow_drift: 0.0,
    };
    let mirrored_env = EnvironmentAt {
        wind_from: -0.7,
        current_from: -1.9,
        waves_from: -2.5,
        ..env
    };
    let d = plant.derivative(s, inputs, &env);
    let dm = plant.derivative(&mirror(s), mirrored_inputs, &mirrored_env);
    let expected = mirror(&d);
    for j in 0..d.0.len() {
        let scale = d.0[j].abs().max(1e-12);
        assert!(
            (dm.0[j] - expected.0[j]).abs() <= 1e-12 * scale.max(1.0),
            "component {j}: {} vs {}",
            dm.0[j],
            expected.0[j]
        );
    }
    d
}

/// A state of the tug under way with its motors running and its azimuths off their commands.
fn manoeuvring_state() -> PlantState {
    let mut s = PlantState::default();
    s.set_pose([0.3, 0.2, 0.4]);
    s.set_velocity([0.12, -0.05, 0.07]);
    s.set_motor(0, 0.06, 180.0);
    s.set_motor(1, 0.04, 150.0);
    s.set_motor(2, -0.03, -120.0);
    s.set_azimuth(0, 0.5);
    s.set_azimuth(1, -1.1);
    s.set_azimuth(2, FRAC_PI_2);
    s
}

#[test]
fn the_derivative_of_a_mirrored_state_is_the_mirrored_derivative() {
    let plant = Plant::new(&tug()).unwrap();
    let mut inputs = ActuatorInputs::default();
    inputs.drive[..3].copy_from_slice(&[3.5, 2.5, -2.0]);
    let mut mirrored_inputs = inputs;
    mirrored_inputs.drive[..3].copy_from_slice(&[2.5, 3.5, 2.0]);
    let d = assert_mirror_symmetric(&plant, &manoeuvring_state(), &inputs, &mirrored_inputs);
    // and the motion is not trivial
    assert!(d.velocity().iter().all(|a| a.abs() > 1e-6));
}

/// The same with the drives under their shaft-speed loops, inside the plant: the loops'
/// voltages, integrals and interlocks (both azimuths 0.3 rad off their commands) mirror too.
#[test]
fn under_the_speed_loops_the_derivative_of_a_mirrored_state_is_the_mirrored_derivative() {
    use dpcap_shared::plant::thrust_control::ShaftSpeedLoops;
    let plant = Plant::new(&tug()).unwrap();
    let mut loops = ShaftSpeedLoops::new(&plant);
    let mut s = manoeuvring_state();
    for (k, z) in [1.5, -0.7, 0.4].into_iter().enumerate() {
        s.set_speed_integral(k, z);
    }
    let (mut inputs, mut mirrored_inputs) = (ActuatorInputs::default(), ActuatorInputs::default());
    let (references, commands) = ([190.0, 146.0, -118.0], [0.8, -1.4, FRAC_PI_2]);
    for k in 0..3 {
        inputs.azimuth_command[k] = commands[k];
        inputs.speed_command[k] = loops.speed_command(&plant, k, references[k]);
    }
    for (k, from) in [(0, 1), (1, 0)] {
        mirrored_inputs.azimuth_command[k] = -commands[from];
        mirrored_inputs.speed_command[k] = loops.speed_command(&plant, k, references[from]);
    }
    mirrored_inputs.azimuth_command[2] = FRAC_PI_2;
    mirrored_inputs.speed_command[2] = loops.speed_command(&plant, 2, -references[2]);
    let d = assert_mirror_symmetric(&plant, &s, &inputs, &mirrored_inputs);
    // the loops act: every motor accelerates, and each integral moves (all inside the band)
    for k in 0..3 {
        assert!(d.motor_speed(k).abs() > 1.0, "thruster {k}");
        assert!(d.speed_integral(k).abs() > 1.0, "thruster {k}");
    }
    let interlocked = plant.interlock(0, &s, &inputs);
    assert!(interlocked < 1.0 && interlocked > 0.9, "{interlocked}");
}

#[test]
fn the_drive_speed_reference_inverts_the_thruster_model_at_the_present_inflow() {
    use dpcap_shared::plant::thrust_control::ShaftSpeedLoops;
    let plant = Plant::new(&tug()).unwrap();
    let loops = ShaftSpeedLoops::new(&plant);
    let nu = [0.12, -0.06, 0.05];
    for (k, thrust, delta) in [
        (0, 0.3, 0.4),
        (1, 0.5, -2.0),
        (2, -0.2, FRAC_PI_2),
        (2, 0.25, FRAC_PI_2),
    ] {
        let omega = loops.speed_for_thrust(&plant, k, thrust, nu, delta, None);
        let delivered = plant.thruster_output(k, nu, omega, delta).thrust;
        assert!(
            (delivered - thrust).abs() < 1e-6 * thrust.abs(),
            "thruster {k}: {delivered} N for {thrust} N"
        );
        // the same speed from a guess near it, far from it, and one of the wrong sign (the
        // far and wrong ones ignored)
        for guess in [
            1.001 * omega,
            0.97 * omega,
            0.7 * omega,
            2.5 * omega,
            -omega,
        ] {
            let from_guess = loops.speed_for_thrust(&plant, k, thrust, nu, delta, Some(guess));
            let delivered = plant.thruster_output(k, nu, from_guess, delta).thrust;
            assert!(
                (delivered - thrust).abs() < 1e-6 * thrust.abs()
                    && (from_guess - omega).abs() < 1e-6 * omega.abs(),
                "thruster {k} from {guess}: {from_guess} against {omega} rad/s"
            );
        }
        // and at rest it is the bollard speed of the characteristic
        let bollard = loops.speed_for_thrust(&plant, k, thrust, [0.0; 3], delta, None);
        assert!((bollard - loops.speed_reference(&plant, k, thrust)).abs() < 1e-9 * bollard.abs());
    }
}

/// A shaft line's rudder setting and Level 1's rudder force are inverses: the angle and thrust
/// that `RudderModel::setting` gives for a force reproduce it through `rudder_forces`, up to
/// the largest angle; astern the rudder stays amidships.
#[test]
fn rudder_setting_inverts_the_rudder_force() {
    use dpcap_shared::plant::RudderModel;
    use dpcap_shared::thrust::rudder::rudder_forces;
    use dpcap_shared::vessel::RudderSpec;
    let spec: RudderSpec = serde_json::from_str(
        r#"{"profile": "naca_goettingen", "area": 8.0, "max_angle_deg": 35.0}"#,
    )
    .unwrap();
    let rudder = RudderModel::new(&spec, 3.2);
    for (thrust, angle_deg) in [(2e5, 0.0), (2e5, 12.0), (1e5, -25.0), (5e4, 29.9)] {
        let (fx, fy) = rudder_forces(thrust, angle_deg, rudder.cx, rudder.cy);
        let (a, t) = rudder.setting(fx, fy);
        assert!(
            (a.to_degrees() - angle_deg).abs() < 1e-9,
            "{angle_deg} deg: {}",
            a.to_degrees()
        );
        assert!((t / thrust - 1.0).abs() < 1e-12, "{thrust} N: {t} N");
    }
    assert_eq!(rudder.setting(-1e5, 2e4), (0.0, -1e5));
    // beyond the largest angle the setting stops at it (30 deg, Level 1's cap)
    assert!((rudder.setting(1e5, 9e4).0.to_degrees() - 30.0).abs() < 1e-9);
}

/// AZ1's 2021 skeg loss factor at body-frame thrust angle `theta` (rad), written out from
/// DNV-ST-0111 (2021) [3.11.5], Table 3-7 (thruster on the port side of the skeg), for psv-80's
/// data (AZ1 at x = -40, y = -5.5 m, ducted, D = 3 m; skeg end at x = -36, y = 0). In the DNV
/// frame (y to port, angles counter-clockwise): s = sqrt((x_skeg - x)^2 + (y_skeg - y)^2) as the
/// skeg end is forward of the thruster, a_jet = atan(0.6 D / s),
/// a_flush = pi/2 - atan((x_skeg - x) / (y_skeg - y)), a_max = clamp(a_flush + a_jet, pi/2, pi);
/// the factor is 1 up to max(a_flush - a_jet, 0), 2 a_max / pi - 1 at a_max and 1 from
/// min(a_max + 4 a_jet, pi), linear in angle between; theta = -alpha back in the body frame.
fn az1_skeg_factor(theta: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI, TAU};
    let (x, y_dnv, d) = (-40.0_f64, 5.5_f64, 3.0);
    let (x_skeg, y_skeg_dnv) = (-36.0_f64, 0.0);
    let s = (x_skeg - x).hypot(y_skeg_dnv - y_dnv);
    let jet = (0.6 * d / s).atan();
    let flush = FRAC_PI_2 - ((x_skeg - x) / (y_skeg_dnv - y_dnv)).atan();
    let a_max = (flush + jet).clamp(FRAC_PI_2, PI);
    let (lo, hi) = ((flush - jet).max(0.0), (a_max + 4.0 * jet).min(PI));
    let f_max = 2.0 * a_max / PI - 1.0;
    let alpha = (-theta).rem_euclid(TAU);
    if alpha <= lo || alpha >= hi {
        1.0
    } else if alpha <= a_max {
        1.0 + (alpha - lo) / (a_max - lo) * (f_max - 1.0)
    } else {
        f_max + (alpha - a_max) / (hi - a_max) * (1.0 - f_max)
    }
}

/// The Level 1 losses the time domain applies (DNV-ST-0111 (2021) [3.11.5] via [6.1.10.3]): the
/// force of a thruster is its lossless force times beta_vent beta_skeg at its thrust angle
/// ([3.11.6]: beta_T is the product of the factors that apply), Level 1's own factor; one
/// pointing away from every interaction keeps it all (psv-80, 2021 edition, intact). The angles
/// sampled include five inside AZ1's skeg loss sector (180 to 249 deg in the body frame, the
/// largest loss 0.565 at 219.1 deg), where the factor is checked against Table 3-7 written out.
#[test]
fn the_plants_thrust_loss_is_level1s_factor_at_the_thrust_angle() {
    use dpcap_shared::plant::ThrustLoss;
    use dpcap_shared::thrust::Edition;
    use dpcap_shared::thrust::thruster_sets::profiles;
    let v = dpcap_shared::Vessel::builtin("psv-80").unwrap();
    let mut plant = Plant::new(&v).unwrap();
    let profile = profiles(&v, Edition::Dnv2021, &[true; 4])[0].clone();
    let omega = 20.0;
    // the sector by hand: it opens straight aft (alpha = pi, the 4 a_jet side clamped there),
    // is deepest at 360 deg - a_max, 219.14 deg (a_max = 2.4584 rad), and closes at
    // 360 deg - (a_flush - a_jet) = 248.81 deg
    let deepest = 219.14_f64.to_radians();
    assert!(
        (az1_skeg_factor(deepest) - 0.5651).abs() < 1e-3,
        "{}",
        az1_skeg_factor(deepest)
    );
    let inside: Vec<f64> = [185.0_f64, 200.0, 219.14, 235.0, 248.0]
        .iter()
        .map(|d| d.to_radians())
        .collect();
    for &theta in &inside {
        let by_hand = az1_skeg_factor(theta);
        let level1 = profile.loss_factor(theta);
        assert!(by_hand < 0.99, "{} deg: {by_hand}", theta.to_degrees());
        assert!(
            (level1 - by_hand).abs() < 1e-9,
            "{} deg: Level 1's profile {level1} against Table 3-7 {by_hand}",
            theta.to_degrees()
        );
    }
    // outside the sector (ahead, abeam, just before straight aft, just past its end) no loss
    for deg in [0.0_f64, 90.0, 179.0, 250.0, 300.0] {
        let theta = deg.to_radians();
        assert_eq!(az1_skeg_factor(theta), 1.0, "{deg} deg");
        assert_eq!(profile.loss_factor(theta), 1.0, "{deg} deg");
    }
    let outside = [0.0_f64, 0.3, 2.9, std::f64::consts::PI];
    for delta in outside.into_iter().chain(inside.iter().copied()) {
        let lossless = plant.thruster_output(0, [0.0; 3], omega, delta);
        plant.thrusters[0].loss = Some(ThrustLoss {
            profile: profile.clone(),
            ventilation: 0.9,
        });
        let lossy = plant.thruster_output(0, [0.0; 3], omega, delta);
        plant.thrusters[0].loss = None;
        let factor = 0.9 * profile.loss_factor(delta);
        assert!(
            (factor - 0.9 * az1_skeg_factor(delta)).abs() < 1e-9,
            "{delta} rad"
        );
        for i in 0..3 {
            assert!(
                (lossy.force[i] - factor * lossless.force[i]).abs() <= 1e-9 * lossless.thrust.abs(),
                "{} deg, component {i}: {} N against {factor} x {} N",
                delta.to_degrees(),
                lossy.force[i],
                lossless.force[i]
            );
        }
        // the force is the lossless one scaled, not turned: |F| / |F_0| is the factor
        let norm = |f: [f64; 3]| f[0].hypot(f[1]);
        assert!(
            (norm(lossy.force) / norm(lossless.force) - factor).abs() < 1e-9,
            "{} deg",
            delta.to_degrees()
        );
        // the propeller's own thrust and torque are not the vessel's force: unchanged
        assert_eq!(
            (lossy.thrust, lossy.torque),
            (lossless.thrust, lossless.torque)
        );
    }
    // AZ1 (x = -40, y = -5.5) pushing ahead blows aft, clear of the skeg (x = -36, y = 0): no
    // loss; the largest loss is where its jet blows at the skeg
    assert_eq!(profile.loss_factor(0.0), 1.0);
    let (worst, factor) = (0..360)
        .map(|d| f64::from(d).to_radians())
        .map(|a| (a, profile.loss_factor(a)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    let jet = worst + std::f64::consts::PI;
    let at_skeg = (5.5_f64).atan2(4.0);
    let off = (jet - at_skeg + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
        - std::f64::consts::PI;
    assert!(factor < 0.95, "{factor}");
    assert!(
        off.abs() < 30f64.to_radians(),
        "the jet at {} deg",
        jet.to_degrees()
    );
}

/// A plant holding one run's environment (`Plant::hold`: its directions' sines and cosines,
/// psv-80's Level 1 wave drift factors) gives the same derivative as a fresh plant, for that
/// environment (rotation instead of a sine and cosine per direction: to rounding) and for
/// another one of other directions and another sea (the held values must not be used there).
#[test]
fn a_plant_holding_a_runs_environment_gives_every_environment_its_own_derivative() {
    let vessel = Vessel::builtin("psv-80").unwrap();
    let fresh = Plant::new(&vessel).unwrap();
    let mut holding = Plant::new(&vessel).unwrap();
    let held = EnvironmentAt {
        wind_speed: 14.0,
        wind_from: 0.7,
        current_speed: 0.8,
        current_from: 1.9,
        hs: 3.5,
        tp: 8.0,
        waves_from: 2.5,
        slow_drift: 0.2,
    };
    holding.hold(&held);
    let other = EnvironmentAt {
        wind_from: -2.2,
        current_from: 0.3,
        hs: 5.0,
        tp: 10.0,
        waves_from: -1.0,
        ..held
    };
    let mut s = PlantState::default();
    s.set_velocity([0.4, -0.3, 0.01]);
    s.set_pose([1.0, -2.0, 0.35]);
    for k in 0..vessel.thrusters.len() {
        s.set_azimuth(k, 0.3 * k as f64);
        s.set_motor(k, 1e4, 30.0);
    }
    let inputs = ActuatorInputs::default();
    for env in [held, other] {
        let (a, b) = (
            fresh.derivative(&s, &inputs, &env),
            holding.derivative(&s, &inputs, &env),
        );
        for j in 0..a.0.len() {
            let scale = a.0[j].abs().max(1e-9);
            assert!(
                (a.0[j] - b.0[j]).abs() <= 1e-12 * scale,
                "entry {j}: {} fresh against {} holding ({env:?})",
                a.0[j],
                b.0[j]
            );
        }
        // and the waves and the current count: without them the velocity rates differ
        let calm = holding.derivative(
            &s,
            &inputs,
            &EnvironmentAt {
                hs: 0.0,
                current_speed: 0.0,
                ..env
            },
        );
        assert!((calm.velocity()[1] - b.velocity()[1]).abs() > 1e-6 * b.velocity()[1].abs());
    }
}

/// A bollard-pull rig whose DC drives run their shaft-speed loops (inside the plant): each
/// motor settles on its reference, eq. (2)-(6) balance there, and the loop's integral holds what
/// the feedforward misses (the propeller's torque at the reference, which the loops' bollard
/// map gives only where the characteristic is the bollard one: here exactly, so z -> 0).
#[test]
fn under_its_speed_loop_a_dc_motor_settles_on_its_reference() {
    use dpcap_shared::plant::thrust_control::ShaftSpeedLoops;
    let mut rig = tug();
    *rig.hull.mass.as_mut().unwrap() *= 1e12;
    *rig.hull.izz.as_mut().unwrap() *= 1e12;
    let plant = Plant::new(&rig).unwrap();
    let mut loops = ShaftSpeedLoops::new(&plant);
    let mut inputs = ActuatorInputs::default();
    let mut start = PlantState::default();
    start.set_azimuth(2, FRAC_PI_2);
    let references = [150.0, 120.0, -90.0];
    for (k, &reference) in references.iter().enumerate() {
        inputs.azimuth_command[k] = start.azimuth(k);
        inputs.speed_command[k] = loops.speed_command(&plant, k, reference);
    }
    let dt = 0.1;
    let integrator = Integrator::with_speed_loops(&plant, dt);
    let mut state = start;
    for n in 0..100 {
        let t = n as f64 * dt;
        state = integrator.step(&plant, &state, &inputs, |_| EnvironmentAt::calm(), t);
    }
    let (_, outputs) = plant.thruster_forces(&state, &EnvironmentAt::calm());
    for (k, t) in plant.thrusters.iter().enumerate() {
        let (i, w) = (state.current(k), state.motor_speed(k));
        assert!(
            (w - references[k]).abs() < 1e-6 * references[k].abs(),
            "{}: {w} rad/s for {}",
            t.name,
            references[k]
        );
        let motor = t.drive.dc().unwrap();
        let v = plant.drive_command(k, &state, &inputs);
        assert!((v - motor.resistance * i - motor.ke * w).abs() < 1e-9 * v.abs());
        let delivered = motor.torque(i) * t.shaft.efficiency(w);
        let load = outputs[k].torque / t.shaft.eta_r / t.shaft.gear_ratio;
        assert!((delivered - load).abs() < 1e-6 * load.abs(), "{}", t.name);
        assert!(state.speed_integral(k).abs() < 1e-6, "{}", t.name);
    }
}
