//! Workspace acceptance tests live in `tests/tests/`; this library holds their shared helpers.

use dpcap_shared::{ActuatorInputs, EnvironmentAt, Integrator, Plant, PlantState, Vessel};

/// The built-in tug.
pub fn tug() -> Vessel {
    Vessel::builtin("tug-model").expect("the built-in tug loads")
}

/// Runs the plant open loop for `duration` s with held inputs and a constant environment.
pub fn run_open_loop(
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

pub mod service;
