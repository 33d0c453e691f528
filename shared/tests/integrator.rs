//! `Integrator::step` (ETDRK4 with the motors' electrical decay -(R/L) i integrated exactly),
//! called as the simulation calls it, on the tug's plant: exact on the stiff linear part, fourth
//! order where nothing is stiff, convergent at the real motors' stiffness.

mod common;

use common::tug;
use dpcap_shared::{ActuatorInputs, EnvironmentAt, Integrator, Plant, PlantState, Vessel};
use std::f64::consts::{FRAC_PI_2, TAU};

/// `steps` steps of `dt` from `start` with held inputs and the environment as a function of time.
fn integrate(
    plant: &Plant,
    start: PlantState,
    inputs: &ActuatorInputs,
    environment: impl Fn(f64) -> EnvironmentAt + Copy,
    dt: f64,
    steps: usize,
) -> PlantState {
    let integrator = Integrator::new(plant, dt);
    let mut state = start;
    for n in 0..steps {
        state = integrator.step(plant, &state, inputs, environment, n as f64 * dt);
    }
    state
}

#[test]
fn a_motor_current_step_is_exact_for_any_step_even_far_beyond_explicit_stability() {
    // shafts that cannot turn: eq. (2) is then L di/dt = V - R i, i(t) = V/R (1 - e^(-R t / L))
    let mut rig = tug();
    for t in &mut rig.thrusters {
        t.motor.as_mut().unwrap().inertia *= 1e30;
    }
    let plant = Plant::new(&rig).unwrap();
    let mut inputs = ActuatorInputs::default();
    inputs.drive[..3].copy_from_slice(&[4.0, -2.5, 1.0]);
    let mut start = PlantState::default();
    start.set_azimuth(2, FRAC_PI_2);
    let motor = rig.thrusters[0].motor.as_ref().unwrap();
    let tau = motor.inductance / motor.resistance;
    // R h / L from 0.5 to 50: explicit RK4 is unstable beyond 2.8
    for h_over_tau in [0.5, 5.0, 50.0] {
        let dt = h_over_tau * tau;
        let mut state = start;
        let integrator = Integrator::new(&plant, dt);
        for n in 1..=6 {
            state = integrator.step(&plant, &state, &inputs, |_| EnvironmentAt::calm(), 0.0);
            let t = n as f64 * dt;
            for (k, thruster) in rig.thrusters.iter().enumerate() {
                let (v, m) = (inputs.drive[k], thruster.motor.as_ref().unwrap());
                let exact = v / m.resistance * (1.0 - (-t * m.resistance / m.inductance).exp());
                assert!(
                    (state.current(k) - exact).abs() <= 1e-12 * (v / m.resistance).abs(),
                    "thruster {k}, R h/L = {h_over_tau}, step {n}: {} vs {exact}",
                    state.current(k)
                );
                assert!(state.motor_speed(k).abs() < 1e-20, "the shaft is held");
            }
        }
    }
}

/// The tug manoeuvring from a moving start: motors spun up, hull under way, a gusting wind on
/// the beam (3 m/s +/- 1 m/s, period 3 s), azimuths held where they are (a slewing azimuth's
/// stop is a kink, which no step resolves).
fn manoeuvre(vessel: &Vessel) -> (Plant, PlantState, ActuatorInputs) {
    let plant = Plant::new(vessel).unwrap();
    let mut inputs = ActuatorInputs::default();
    inputs.drive[..3].copy_from_slice(&[3.5, 3.0, 2.0]);
    let mut start = PlantState::default();
    start.set_velocity([0.2, 0.05, 0.1]);
    for (k, angle) in [0.3, 0.3, FRAC_PI_2].into_iter().enumerate() {
        start.set_motor(k, 0.05, 150.0);
        start.set_azimuth(k, angle);
        inputs.azimuth_command[k] = angle;
    }
    (plant, start, inputs)
}

fn gusting(t: f64) -> EnvironmentAt {
    EnvironmentAt::wind(3.0 + (TAU * t / 3.0).sin(), 2.0)
}

/// The largest error of a state against a reference, relative to each component's size (at
/// least 1e-3).
fn largest_relative_error(s: &PlantState, reference: &PlantState) -> f64 {
    (0..s.0.len())
        .map(|j| (s.0[j] - reference.0[j]).abs() / reference.0[j].abs().max(1e-3))
        .fold(0.0, f64::max)
}

/// Largest error of the state after 2 s at each step in `steps`, against a step 64 times finer
/// than 0.02 s, relative to each component's size (at least 1e-3).
fn errors(vessel: &Vessel, steps: &[f64]) -> Vec<f64> {
    let (plant, start, inputs) = manoeuvre(vessel);
    let duration = 2.0;
    let reference_dt = 0.02 / 64.0;
    let steps_of = |dt: f64| (duration / dt).round() as usize;
    let reference = integrate(
        &plant,
        start,
        &inputs,
        gusting,
        reference_dt,
        steps_of(reference_dt),
    );
    steps
        .iter()
        .map(|&dt| {
            let s = integrate(&plant, start, &inputs, gusting, dt, steps_of(dt));
            largest_relative_error(&s, &reference)
        })
        .collect()
}

#[test]
fn halving_the_step_divides_the_error_by_about_16_where_nothing_is_stiff() {
    // inductances 1000 times larger: R h / L = 0.1 at 0.02 s, no stiff component; ETDRK4 is then
    // a fourth-order method, so each halving divides the error by 2^4 (2^3 would be third order)
    let mut slow = tug();
    for t in &mut slow.thrusters {
        t.motor.as_mut().unwrap().inductance *= 1000.0;
    }
    let e = errors(&slow, &[0.04, 0.02, 0.01]);
    for w in e.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            (3.7..4.6).contains(&order),
            "observed order {order} (errors {e:?})"
        );
    }
}

#[test]
fn at_the_real_motors_stiffness_the_error_still_falls_with_the_step_and_stays_small() {
    // R h / L = 25 to 100: the stiff regime, where exponential integrators lose order (the
    // slow variables' error falls about linearly with the step here) while its constant is tiny
    let e = errors(&tug(), &[0.04, 0.02, 0.01]);
    for w in e.windows(2) {
        assert!(w[1] < 0.6 * w[0], "errors {e:?}");
    }
    assert!(e[1] < 1e-3, "relative error at the 0.02 s step: {e:?}");
}

/// The tug manoeuvring as the simulation drives it: each DC drive under its shaft-speed loop
/// (references 156, 145, 153 rad/s against motors at 150: inside the integral's band and below
/// the voltage limit, where the loop is smooth; its switches are kinks no step resolves, as an
/// azimuth's stop is), a gusting wind. Largest relative error of the state after 4 s at each
/// step against a step of 0.1 / 256 s, from the integrator with the loops' blocks and from the
/// one with only -R/L exact.
fn speed_loop_errors(steps: &[f64], with_blocks: bool) -> Vec<f64> {
    use dpcap_shared::plant::thrust_control::ShaftSpeedLoops;
    let (plant, start, mut inputs) = manoeuvre(&tug());
    let mut loops = ShaftSpeedLoops::new(&plant);
    for (k, reference) in [156.0, 145.0, 153.0].into_iter().enumerate() {
        inputs.speed_command[k] = loops.speed_command(&plant, k, reference);
    }
    let run = |dt: f64, blocks: bool| {
        let integrator = match blocks {
            true => Integrator::with_speed_loops(&plant, dt),
            false => Integrator::new(&plant, dt),
        };
        let mut state = start;
        for n in 0..(4.0 / dt).round() as usize {
            state = integrator.step(&plant, &state, &inputs, gusting, n as f64 * dt);
        }
        state
    };
    let reference = run(0.1 / 256.0, true);
    steps
        .iter()
        .map(|&dt| {
            let s = run(dt, with_blocks);
            largest_relative_error(&s, &reference)
        })
        .collect()
}

#[test]
fn with_the_speed_loops_in_the_exact_part_a_tenth_of_a_second_is_accurate() {
    // the loops' proportional path makes the motors' electromechanical mode about 27/s: at
    // 0.1 s the explicit part alone is far off (or unstable), the blocks keep the error small
    // and falling with the step
    let e = speed_loop_errors(&[0.1, 0.05, 0.025], true);
    for w in e.windows(2) {
        assert!(w[1] < 0.6 * w[0], "errors {e:?}");
    }
    assert!(e[0] < 1e-3, "relative error at the 0.1 s step: {e:?}");
    let without = speed_loop_errors(&[0.1], false);
    assert!(
        without[0].is_nan() || without[0] >= 100.0 * e[0],
        "without the blocks {without:?}, with {e:?}"
    );
}

/// Carrying the step's end directions into the next step (what the runner does) gives the
/// same states to the bit as computing them afresh, while the azimuths slew and once they
/// have stopped on their commands.
#[test]
fn carried_directions_change_no_step() {
    let plant = Plant::new(&tug()).unwrap();
    let integrator = Integrator::new(&plant, 1.0 / 30.0);
    let mut start = PlantState::default();
    start.set_azimuth(2, FRAC_PI_2);
    start.set_velocity([0.05, -0.02, 0.01]);
    let mut inputs = ActuatorInputs::default();
    inputs.drive[..3].copy_from_slice(&[4.0, 3.5, -2.0]);
    // 60 deg/s: 2.5 rad takes about 2.4 s, the 150 steps 5 s
    inputs.azimuth_command[..3].copy_from_slice(&[2.5, -1.2, FRAC_PI_2]);
    let env = |_: f64| EnvironmentAt::wind(4.0, 2.8);
    let (mut fresh, mut carried) = (start, start);
    let mut known = None;
    for n in 0..150 {
        let t = n as f64 / 30.0;
        fresh = integrator.step(&plant, &fresh, &inputs, env, t);
        let (next, directions) =
            integrator.step_from(&plant, (&carried, known.as_ref()), &inputs, env, t);
        (carried, known) = (next, Some(directions));
        assert_eq!(fresh, carried, "step {n}");
    }
    assert!((fresh.azimuth(0) - 2.5).abs() < 1e-12, "the slew has ended");
}
