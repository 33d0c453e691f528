//! The static DP capability polar.

use dpcap_shared::allocation::paper::Method;
use dpcap_shared::base::units::knots_to_mps;
use dpcap_shared::{Allocator, EnvironmentAt, Plant, StaticOptions, static_polar};
mod common;
use common::tug;

fn symmetric(limits: &[Option<f64>], directions: &[f64]) {
    for (i, d) in directions.iter().enumerate() {
        let mirror = (360.0 - d) % 360.0;
        let j = directions.iter().position(|&x| x == mirror).unwrap();
        let (a, b) = (limits[i].unwrap(), limits[j].unwrap());
        assert!(
            (a - b).abs() <= 1e-9 * a,
            "{d} deg: {a} vs {mirror} deg: {b}"
        );
    }
}

#[test]
fn the_symmetric_tug_has_a_symmetric_polar() {
    let vessel = tug();
    let options = StaticOptions::default();
    let polar = static_polar(&vessel, &options).unwrap();
    assert_eq!(polar.directions_deg.len(), 36);
    symmetric(&polar.limit_wind_mps, &polar.directions_deg);
    let level1 = static_polar(
        &vessel,
        &StaticOptions {
            current_and_waves: true,
            ..options
        },
    )
    .unwrap();
    symmetric(&level1.limit_wind_mps, &level1.directions_deg);
}

#[test]
fn tug_limits_fall_inside_the_papers_6_to_15_kn() {
    let polar = static_polar(&tug(), &StaticOptions::default()).unwrap();
    for (d, l) in polar.directions_deg.iter().zip(&polar.limit_wind_kn) {
        let l = l.unwrap();
        assert!((6.0..=15.0).contains(&l), "{d} deg: {l} kn");
    }
    // beam winds are the hardest, head and stern winds the easiest
    let kn = |deg: f64| polar.limit_wind_kn[(deg / 10.0) as usize].unwrap();
    assert!(kn(90.0) < kn(0.0) && kn(90.0) < kn(180.0));
}

#[test]
fn the_limit_agrees_with_the_allocator_balancing_the_load() {
    let vessel = tug();
    let plant = Plant::new(&vessel).unwrap();
    let mut allocator = Allocator::new(&vessel).unwrap();
    let polar = static_polar(&vessel, &StaticOptions::default()).unwrap();
    for (d, limit) in polar.directions_deg.iter().zip(&polar.limit_wind_mps) {
        let limit = limit.unwrap();
        let demand = |v: f64| {
            let load =
                plant.environment_load(&EnvironmentAt::wind(v, d.to_radians()), 0.0, [0.0; 3]);
            load.map(|f| -f)
        };
        let below = allocator.allocate(demand(limit * (1.0 - 1e-6))).unwrap();
        assert!(!below.saturated, "{d} deg just below the limit saturates");
        let above = allocator.allocate(demand(limit * (1.0 + 1e-4))).unwrap();
        assert!(
            above.saturated && above.method == Method::ConeWithSlack,
            "{d} deg just above the limit holds"
        );
    }
}

#[test]
fn dynamic_allowance_scales_a_wind_polar_by_its_inverse_square_root() {
    let vessel = tug();
    let plain = static_polar(&vessel, &StaticOptions::default()).unwrap();
    let dnv = static_polar(
        &vessel,
        &StaticOptions {
            dynamic_allowance: 1.25,
            ..StaticOptions::default()
        },
    )
    .unwrap();
    for (a, b) in plain.limit_wind_mps.iter().zip(&dnv.limit_wind_mps) {
        assert!((b.unwrap() / a.unwrap() - 1.0 / 1.25f64.sqrt()).abs() < 1e-8);
    }
}

#[test]
fn current_and_waves_lower_every_limit() {
    let vessel = tug();
    let wind = static_polar(&vessel, &StaticOptions::default()).unwrap();
    let all = static_polar(
        &vessel,
        &StaticOptions {
            current_and_waves: true,
            ..StaticOptions::default()
        },
    )
    .unwrap();
    for (a, b) in wind.limit_wind_mps.iter().zip(&all.limit_wind_mps) {
        assert!(b.unwrap() < a.unwrap());
    }
}

#[test]
fn any_direction_list_is_accepted_and_bad_ones_are_named() {
    let vessel = tug();
    let polar = static_polar(
        &vessel,
        &StaticOptions {
            directions_deg: vec![45.0, 7.5, 315.0],
            ..StaticOptions::default()
        },
    )
    .unwrap();
    assert!((polar.limit_wind_mps[0].unwrap() - polar.limit_wind_mps[2].unwrap()).abs() < 1e-9);
    assert!(
        (polar.limit_wind_kn[1].unwrap() * knots_to_mps(1.0) - polar.limit_wind_mps[1].unwrap())
            .abs()
            < 1e-12
    );
    let e = static_polar(
        &vessel,
        &StaticOptions {
            directions_deg: vec![f64::NAN],
            ..StaticOptions::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("directions_deg:"), "{e}");
    let e = static_polar(
        &vessel,
        &StaticOptions {
            dynamic_allowance: 0.5,
            ..StaticOptions::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("dynamic_allowance:"), "{e}");
}
