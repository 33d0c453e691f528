//! Criterion benches of the model's hot paths. `cargo bench -p dpcap-shared`.

use std::f64::consts::FRAC_PI_2;
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dpcap_shared::allocation::paper::{Method, actuators};
use dpcap_shared::capability::static_capability::max_load_scale;
use dpcap_shared::{
    ActuatorInputs, Allocator, EnvironmentAt, Integrator, Plant, PlantState, StaticOptions, Vessel,
    static_polar,
};

fn moving_state() -> (PlantState, ActuatorInputs) {
    let mut s = PlantState::default();
    s.set_velocity([0.05, -0.02, 0.01]);
    s.set_pose([0.1, -0.2, 0.3]);
    for k in 0..3 {
        s.set_motor(k, 0.05, 200.0);
    }
    s.set_azimuth(0, 0.4);
    s.set_azimuth(1, -0.3);
    s.set_azimuth(2, FRAC_PI_2);
    let mut inputs = ActuatorInputs::default();
    inputs.drive[..3].copy_from_slice(&[4.0, 3.5, -2.0]);
    inputs.azimuth_command[..2].copy_from_slice(&[0.6, -0.5]);
    (s, inputs)
}

fn plant(c: &mut Criterion) {
    let vessel = Vessel::builtin("tug-model").unwrap();
    let plant = Plant::new(&vessel).unwrap();
    let (state, inputs) = moving_state();
    let env = EnvironmentAt::wind(4.0, 160f64.to_radians());
    c.bench_function("derivative", |b| {
        b.iter(|| plant.derivative(black_box(&state), &inputs, &env))
    });
    let integrator = Integrator::new(&plant, 0.02);
    c.bench_function("integrator step", |b| {
        b.iter(|| integrator.step(&plant, black_box(&state), &inputs, |_| env, 0.0))
    });
    c.bench_function("plant 600 s at dt 0.02 s", |b| {
        b.iter(|| {
            let mut s = state;
            for n in 0..30_000 {
                s = integrator.step(&plant, &s, &inputs, |_| env, n as f64 * 0.02);
            }
            s
        })
    });
}

fn allocation(c: &mut Criterion) {
    let vessel = Vessel::builtin("tug-model").unwrap();
    let mut allocator = Allocator::new(&vessel).unwrap();
    let easy = [0.3, -0.2, 0.05];
    assert_eq!(allocator.allocate(easy).unwrap().method, Method::ClosedForm);
    c.bench_function("allocation closed form", |b| {
        b.iter(|| allocator.allocate(black_box(easy)).unwrap())
    });
    // 97 % of the capability toward starboard bow: the bow thruster at its bound
    let direction = [0.3, 1.0, 0.05];
    let scale = max_load_scale(&actuators(&vessel), direction)
        .unwrap()
        .unwrap()
        * 0.97;
    let hard = direction.map(|c| c * scale);
    assert_eq!(allocator.allocate_cone(hard).unwrap().method, Method::Cone);
    c.bench_function("allocation clarabel", |b| {
        b.iter(|| allocator.allocate_cone(black_box(hard)).unwrap())
    });
    // the active set guessed (the previous demand's, or the bow thruster the least-norm answer
    // overdrives) and refined: what a controller step near the limit costs
    assert_eq!(allocator.allocate(hard).unwrap().method, Method::ActiveSet);
    c.bench_function("allocation active set (warm)", |b| {
        b.iter(|| allocator.allocate(black_box(hard)).unwrap())
    });
    let beyond = [1.5, 0.3, 0.1];
    assert_eq!(
        allocator.allocate(beyond).unwrap().method,
        Method::ConeWithSlack
    );
    // repeated: the relaxed problem warm-started from the last answer, with its certificate
    c.bench_function("allocation saturated (warm)", |b| {
        b.iter(|| allocator.allocate(black_box(beyond)).unwrap())
    });
}

fn capability(c: &mut Criterion) {
    let vessel = Vessel::builtin("tug-model").unwrap();
    let options = StaticOptions::default();
    c.bench_function("static polar 36 directions", |b| {
        b.iter(|| static_polar(&vessel, black_box(&options)).unwrap())
    });
}

fn closed_loop(c: &mut Criterion) {
    let vessel = Vessel::builtin("tug-model").unwrap();
    let scenario =
        dpcap_shared::simulation::builtin_scenarios::builtin_scenario("paper-sk-160-8kn").unwrap();
    let mut group = c.benchmark_group("closed loop");
    group.sample_size(20);
    group.bench_function("station keeping 600 s (paper-sk-160-8kn)", |b| {
        b.iter(|| {
            dpcap_shared::simulation::runner::simulate(&vessel, black_box(&scenario)).unwrap()
        })
    });
    let mut sweep_case = scenario.clone();
    sweep_case.record_hz = 1.0;
    group.bench_function(
        "station keeping 600 s, recorded at 1 Hz (a sweep case)",
        |b| {
            b.iter(|| {
                dpcap_shared::simulation::runner::simulate(&vessel, black_box(&sweep_case)).unwrap()
            })
        },
    );
    group.finish();
}

/// DNV-ST-0111 Level 1 of psv-80: 36 directions, intact + 2 redundancy groups, every loss
/// (ventilation, skeg, forbidden sectors, dead flushing), power per switchboard, both editions;
/// and one allocation with sectors and power (the time domain's question).
fn level1(c: &mut Criterion) {
    use dpcap_shared::capability::level1::capability::{Level1Options, level1};
    use dpcap_shared::thrust::Edition;
    let vessel = Vessel::builtin("psv-80").unwrap();
    let mut group = c.benchmark_group("level1");
    group.sample_size(10);
    for edition in [Edition::Dnv2021, Edition::Dnv2016] {
        let options = Level1Options {
            edition,
            ..Level1Options::default()
        };
        group.bench_function(format!("psv-80 {}", edition.as_str()), |b| {
            b.iter(|| level1(&vessel, black_box(&options)).unwrap())
        });
    }
    let tug = Vessel::builtin("tug-model").unwrap();
    group.bench_function("tug-model 2021", |b| {
        b.iter(|| level1(&tug, black_box(&Level1Options::default())).unwrap())
    });
    group.finish();
}

/// One DNV-ST-0111 Level 3 case of psv-80: 3 simulated hours at dt 0.1 s, NPD gusts and the
/// slowly varying drift, BF 7 from the beam, balanced start (the target: <= 0.5 s).
fn level3(c: &mut Criterion) {
    use dpcap_shared::capability::level3::{Level3Case, Level3Options, case_scenario};
    let vessel = Vessel::builtin("psv-80").unwrap();
    let options = Level3Options::default();
    let r = options.resolve(&vessel);
    let mut group = c.benchmark_group("level3");
    group.sample_size(10);
    // beam weather at the intact limit (what a study runs), and far beyond it held the whole
    // 3 h (a search stops such a run at its first exceedance): the allocator saturated throughout
    for (name, wind_mps) in [
        ("psv-80 one 3 h case at the beam limit", 10.5),
        ("psv-80 one 3 h case beyond the beam limit", 14.0),
    ] {
        let case = Level3Case {
            direction_deg: 90.0,
            wind_mps,
            seed: 1,
            group: None,
        };
        let mut scenario = case_scenario(&vessel, &options, &r, &case);
        // the whole 3 h, whatever the outcome
        scenario.criteria.as_mut().unwrap().stop_on_failure = false;
        group.bench_function(name, |b| {
            b.iter(|| {
                dpcap_shared::simulation::runner::simulate(&vessel, black_box(&scenario)).unwrap()
            })
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    plant,
    allocation,
    capability,
    closed_loop,
    level1,
    level3
);
criterion_main!(benches);
