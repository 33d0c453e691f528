//! The state Level 1 reports at a limit (`Configuration::allocation_at_limit`): the allocation
//! where the design load's ray leaves the attainable set, scaled back to the load. At an exact
//! limit it is the only allocation there is, so the least-effort allocation (by the cone
//! programs) of a load just inside the limit must approach it.

use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::{Level1Options, level1};
use dpcap_shared::environment::level1_loads::{level1_hull, level1_loads};
use dpcap_shared::environment::table_2_1::{sea_at_wind, table_2_1};
use dpcap_shared::thrust::Edition;
use dpcap_shared::thrust::thruster_sets::ConditionBase;

/// The largest difference in any thruster's utilisation between the reported state (brought to
/// the boundary) and the least-effort allocation of the load at (1 - inside) of the boundary,
/// over psv-80's limits, and how many limits were compared.
fn difference_just_inside(inside: f64) -> (f64, usize) {
    let v = Vessel::builtin("psv-80").unwrap();
    let options = Level1Options::default();
    let report = level1(&v, &options).unwrap();
    let hull = level1_hull(&v).unwrap();
    let rows = table_2_1(v.froude_scale);
    let names: Vec<&str> = v.thrusters.iter().map(|t| t.name.as_str()).collect();
    let conditions = v.power.as_ref().unwrap().conditions(&names, &v.feeds());
    let cases =
        std::iter::once(&report.intact.details).chain(report.failures.iter().map(|f| &f.details));
    let (mut worst, mut compared): (f64, usize) = (0.0, 0);
    for (condition, details) in conditions.iter().zip(cases) {
        let base = ConditionBase::new(&v, Edition::Dnv2021, condition);
        for d in details {
            if d.dp_number >= 11 || d.limit_wind_mps == 0.0 {
                continue;
            }
            let from = d.direction_deg.to_radians();
            let sea = sea_at_wind(&rows, d.limit_wind_mps);
            let sets = base.at(&v, Edition::Dnv2021, &sea, from);
            let load = level1_loads(&hull, &sea, from).design_with(options.dynamic_factor);
            let lambda = sets.config.max_load_scale(load).unwrap().unwrap().value;
            let near = load.map(|x| -x * lambda * (1.0 - inside));
            let least = sets.config.allocate(near).unwrap().unwrap();
            for (slot, share) in least.shares.iter().enumerate() {
                let reported = &d.thrusters[sets.index[slot]];
                worst = worst.max((share.utilisation - reported.utilisation * lambda).abs());
            }
            compared += 1;
        }
    }
    (worst, compared)
}

/// Measured on psv-80 (utilisation, worst over 106 limits): 0.163 at 1e-2 inside, 0.068 at
/// 1e-3, 0.023 at 1e-4, 0.011 at 1e-5, 0.0098 at 1e-6 and 1e-7, 0.0027 at 1e-8. The allocations
/// within a distance e of a curved boundary spread as sqrt(e). The pause between 1e-6 and 1e-7
/// comes from four beam-quartering limits (intact, 120-130 and 230-240 deg: an azimuth on the
/// pool with power to spare); it is not explained here (a flat face of the attainable set would
/// keep the difference at 1e-8, the cone program's tolerance on such a thin set may not).
#[test]
fn the_least_effort_allocation_just_inside_each_limit_approaches_the_reported_state() {
    let (far, compared) = difference_just_inside(1e-2);
    let (middle, _) = difference_just_inside(1e-4);
    let (near, _) = difference_just_inside(1e-8);
    assert!(compared > 50, "{compared} limits compared");
    assert!(
        near < middle && middle < far,
        "{far} > {middle} > {near} expected"
    );
    assert!(
        middle <= 0.3 * far,
        "{middle} at 1e-4 against {far} at 1e-2"
    );
    assert!(near <= 0.005, "{near} at 1e-8 inside (0.0027 measured)");
}
