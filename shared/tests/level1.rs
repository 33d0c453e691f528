//! DNV-ST-0111 Level 1 capability (`capability/level1/capability.rs`, `thrust/thruster_sets.rs`) as a DP
//! engineer checks it. Edition 2021 unless a test says otherwise.
//! - symmetry: a port-starboard symmetric vessel gives mirror-symmetric numbers, and the loss of
//!   a group mirrors the loss of its twin;
//! - failures only remove: a failure case keeps a subset of the intact thrusters and power, and
//!   never holds a higher number or a stronger wind than the intact vessel;
//! - monotonicity: more DP power on any thruster, or more generated power, never lowers a number;
//! - two methods: the DP numbers by feasibility (the analysis) equal those by the largest load
//!   scale (the allocator's capability program) at every row;
//! - the chords of the 2021 skeg loss (polar-linear, [3.11.5]) lie inside the curve, within the
//!   stated bound; dead-thruster flushing ([3.1.11.4]) replaces the forbidden sector toward a
//!   thruster once that thruster is dead;
//! - psv-80: its numbers pinned as docs/validation.md reports them (both editions).

mod common;

use std::f64::consts::PI;

use dpcap_shared::Vessel;
use dpcap_shared::allocation::sector::Piece;
use dpcap_shared::capability::level1::capability::{
    Level1Options, Level1Report, level1, level1_hull,
};
use dpcap_shared::environment::level1_loads::level1_loads;
use dpcap_shared::environment::table_2_1::table_2_1;
use dpcap_shared::thrust::Edition;
use dpcap_shared::thrust::thruster_sets::{CHORD_ANGLE, ConditionBase, azimuth_pieces, profiles};
use dpcap_shared::vessel::power::Condition;

fn psv() -> Vessel {
    Vessel::builtin("psv-80").expect("psv-80 loads")
}

fn run(vessel: &Vessel, edition: Edition, step_deg: usize) -> Level1Report {
    let options = Level1Options {
        edition,
        directions_deg: (0..360).step_by(step_deg).map(|d| d as f64).collect(),
        ..Level1Options::default()
    };
    level1(vessel, &options).expect("Level 1 runs")
}

use common::symmetric_psv;

/// Index of the direction mirrored about the bow (d -> 360 - d) in a 0..360 step list.
fn mirror(k: usize, n: usize) -> usize {
    (n - k) % n
}

#[test]
fn a_symmetric_vessel_gives_mirror_symmetric_numbers() {
    let r = run(&symmetric_psv(), Edition::Dnv2021, 30);
    let n = r.directions_deg.len();
    let tolerance = 0.02; // two bisection steps, m/s
    for k in 0..n {
        let m = mirror(k, n);
        assert_eq!(
            r.intact.dp_number[k], r.intact.dp_number[m],
            "intact at {} vs {} deg",
            r.directions_deg[k], r.directions_deg[m]
        );
        assert!((r.intact.limit_wind_mps[k] - r.intact.limit_wind_mps[m]).abs() <= tolerance);
        // losing SWBD 1 (port azimuth + a tunnel) mirrors losing SWBD 2
        let (one, two) = (&r.failures[0], &r.failures[1]);
        assert_eq!(
            one.dp_number[k], two.dp_number[m],
            "at {} deg",
            r.directions_deg[k]
        );
        assert!((one.limit_wind_mps[k] - two.limit_wind_mps[m]).abs() <= tolerance);
    }
}

#[test]
fn a_failure_keeps_a_subset_of_the_vessel_and_never_holds_more() {
    let v = psv();
    let names: Vec<&str> = v.thrusters.iter().map(|t| t.name.as_str()).collect();
    let power = v.power.as_ref().expect("psv-80 has a power system");
    let conditions = power.conditions(&names, &v.feeds());
    let intact = &conditions[0];
    for c in &conditions[1..] {
        assert!(
            c.thruster_alive
                .iter()
                .zip(&intact.thruster_alive)
                .all(|(f, i)| !f || *i)
        );
        assert!(c.thruster_alive.iter().filter(|a| **a).count() < names.len());
        let (lost, have) = (
            power.pools(&c.switchboard_alive),
            power.pools(&intact.switchboard_alive),
        );
        let kw =
            |p: &[dpcap_shared::vessel::power::Pool]| p.iter().map(|p| p.available_kw).sum::<f64>();
        assert!(kw(&lost) < kw(&have));
    }
    for edition in [Edition::Dnv2021, Edition::Dnv2016] {
        let r = run(&v, edition, 30);
        for f in &r.failures {
            for k in 0..r.directions_deg.len() {
                assert!(
                    f.dp_number[k] <= r.intact.dp_number[k],
                    "{} at {}",
                    f.group,
                    r.directions_deg[k]
                );
                assert!(f.limit_wind_mps[k] <= r.intact.limit_wind_mps[k] + 0.01);
            }
        }
        let worst = r.worst_case.as_ref().expect("psv-80 has redundancy groups");
        for k in 0..r.directions_deg.len() {
            let lowest = r.failures.iter().map(|f| f.dp_number[k]).min().unwrap();
            assert_eq!(worst.dp_number[k], lowest);
        }
    }
}

/// Edition 2016: there P = P_B (T / T_nom)^1.5 makes the power a thrust costs independent of P_B
/// (T_nom grows as P_B^(2/3)), so more P_B only adds thrust. Edition 2021 is different, see the
/// next test.
#[test]
fn more_power_never_lowers_a_number_in_2016() {
    let base = run(&psv(), Edition::Dnv2016, 30);
    let check = |more: &Level1Report, what: &str| {
        let cases = |r: &Level1Report| {
            let mut all = vec![r.intact.dp_number.clone()];
            all.extend(r.failures.iter().map(|f| f.dp_number.clone()));
            all
        };
        for (a, b) in cases(more).iter().zip(cases(&base)) {
            for k in 0..a.len() {
                assert!(
                    a[k] >= b[k],
                    "{what}: {} below {} at {} deg",
                    a[k],
                    b[k],
                    base.directions_deg[k]
                );
            }
        }
    };
    for k in 0..4 {
        let mut v = psv();
        let p = v.thrusters[k].power_kw.as_mut().unwrap();
        *p *= 1.25;
        check(
            &run(&v, Edition::Dnv2016, 30),
            &format!("thruster {k} power x 1.25"),
        );
    }
    let mut v = psv();
    for s in &mut v.power.as_mut().unwrap().switchboards {
        s.generated_kw *= 1.25;
    }
    let more = run(&v, Edition::Dnv2016, 30);
    check(&more, "generated power x 1.25");
    assert!(
        more.intact.dp_number.iter().sum::<u8>() > base.intact.dp_number.iter().sum::<u8>(),
        "psv-80 is power limited: more generated power must show somewhere"
    );
}

/// Edition 2021's ventilation ([3.11] as WB and VV transcribe it) has a propeller-load term
/// PLF = sqrt(T_nom / D^3) / 15.2 taken at the nominal thrust: a larger P_B raises T_nom, hence
/// PLF, hence the ventilation loss at every thrust. Where the switchboard limits (psv-80 in
/// most directions), the thrust a fixed power P buys is T_nom beta (P / P_B)^(2/3) =
/// c beta P^(2/3): it falls with beta, so more P_B buys less thrust from the same 1620 kW. So in
/// 2021 more thruster power *can* lower a number (docs/model.md, "2021 ventilation"); more
/// generated power still never does.
#[test]
fn in_2021_more_thruster_power_can_cost_thrust_in_high_seas() {
    use dpcap_shared::thrust::nominal_thrust::nominal_thrust;
    use dpcap_shared::thrust::thruster_sets::actuator_spec;
    use dpcap_shared::thrust::ventilation::{VentilationInput, ventilation_factor};
    let v = psv();
    let az1 = &v.thrusters[0];
    let bf10 = table_2_1(1.0)[10].sea;
    let thrust_from_pool = |power_kw: f64| {
        let mut spec = actuator_spec(az1);
        spec.power_kw = power_kw;
        let t_nom = nominal_thrust(&spec, Edition::Dnv2021, false);
        let input = VentilationInput {
            submergence: v.hull.draft - az1.z.unwrap(),
            diameter: az1.diameter,
            x: az1.x,
            lpp: v.hull.lpp,
            hs: bf10.hs_m,
            tp: bf10.tp_s,
            wave_from: 0.0,
            nominal_thrust_n: t_nom,
        };
        let beta = ventilation_factor(Edition::Dnv2021, &input);
        // the pool's 1620 kW at P = P_B (T / (T_nom beta))^1.5
        t_nom * beta * (1620.0 / power_kw).powf(2.0 / 3.0)
    };
    assert!(thrust_from_pool(2500.0) < thrust_from_pool(2000.0));
    // more generated power never lowers a number in 2021 either
    let base = run(&v, Edition::Dnv2021, 30);
    let mut more = v.clone();
    for s in &mut more.power.as_mut().unwrap().switchboards {
        s.generated_kw *= 1.25;
    }
    let more = run(&more, Edition::Dnv2021, 30);
    for k in 0..base.directions_deg.len() {
        assert!(more.intact.dp_number[k] >= base.intact.dp_number[k]);
        for (a, b) in more.failures.iter().zip(&base.failures) {
            assert!(a.dp_number[k] >= b.dp_number[k]);
        }
    }
}

#[test]
fn feasibility_and_the_largest_load_scale_agree_on_every_row() {
    let v = psv();
    let hull = level1_hull(&v).unwrap();
    let rows = table_2_1(1.0);
    let names: Vec<&str> = v.thrusters.iter().map(|t| t.name.as_str()).collect();
    let conditions = v.power.as_ref().unwrap().conditions(&names, &v.feeds());
    let mut disagreements = vec![];
    for condition in &conditions {
        let base = ConditionBase::new(&v, Edition::Dnv2021, condition);
        for d in (0..360).step_by(45) {
            let from = (d as f64).to_radians();
            for row in &rows[1..] {
                let sets = base.at(&v, Edition::Dnv2021, &row.sea, from);
                let load = level1_loads(&hull, &row.sea, from).design();
                let feasible = sets.config.balances(load).unwrap().is_some();
                let scale = sets
                    .config
                    .max_load_scale(load)
                    .unwrap()
                    .map_or(f64::INFINITY, |s| s.value);
                // away from the boundary itself the two must agree exactly
                if (scale - 1.0).abs() > 1e-6 && feasible != (scale >= 1.0) {
                    disagreements.push((condition.group.clone(), d, row.dp_number, scale));
                }
            }
        }
    }
    assert!(disagreements.is_empty(), "{disagreements:?}");
}

#[test]
fn skeg_loss_chords_lie_inside_the_curve_within_the_stated_bound() {
    let v = psv();
    let profile = &profiles(&v, Edition::Dnv2021, &[true; 4])[0];
    assert!(!profile.polar_losses.is_empty(), "AZ1 sees the skeg");
    let pieces = azimuth_pieces(profile, 1.0);
    assert!(pieces.iter().any(|p| matches!(p, Piece::Polygon { .. })));
    let mut worst: f64 = 0.0;
    let mut theta = 0.0;
    while theta < 2.0 * PI {
        let truth = profile.factor(theta);
        let unit = (theta.cos(), theta.sin());
        let gauge = pieces
            .iter()
            .filter_map(|p| p.gauge(unit))
            .fold(f64::INFINITY, f64::min);
        let reach = if gauge.is_finite() { 1.0 / gauge } else { 0.0 };
        assert!(
            reach <= truth * (1.0 + 1e-9) + 1e-12,
            "promises more than the curve at {theta}"
        );
        if truth > 0.0
            && !profile
                .forbidden
                .iter()
                .any(|s| s.offset(theta).abs() < 0.2f64.to_radians())
        {
            worst = worst.max(1.0 - reach / truth);
        }
        theta += 0.01f64.to_radians();
    }
    // chords of CHORD_ANGLE: the error of a chord of a polar-linear curve is about
    // (d^2 / 8)(1 + 2 (r'/r)^2); for the steepest psv-80 stretch that is below 1e-3
    assert!(CHORD_ANGLE <= 1.0f64.to_radians());
    assert!(worst < 1e-3, "largest chord error {worst}");
    assert!(worst > 0.0, "the skeg curve is not straight");
}

#[test]
fn a_dead_thruster_is_flushed_with_a_loss_instead_of_a_forbidden_sector() {
    let v = psv();
    let intact = &profiles(&v, Edition::Dnv2021, &[true; 4])[0];
    let az2_dead = &profiles(&v, Edition::Dnv2021, &[true, false, true, false])[0];
    let toward_az2 = 1.5 * PI; // AZ1 pushing to port sends its race onto AZ2
    assert_eq!(
        intact.factor(toward_az2),
        0.0,
        "intact: forbidden (15 D rule)"
    );
    // [3.1.11.4]: s/D = 11/3 ducted < 4 D: 1 - 1/(0.02 (s/D)^2 + 0.25 s/D + 1.2) at the centre
    let r = 11.0 / 3.0;
    let centre = 1.0 - 1.0 / (0.02 * r * r + 0.25 * r + 1.2);
    assert!((az2_dead.factor(toward_az2) - centre).abs() < 1e-12);
    // outside the dead sector (half width atan(0.35 D / s) = 5.45 deg) no loss at all
    assert_eq!(az2_dead.factor(toward_az2 + 6f64.to_radians()), 1.0);
    assert_eq!(intact.factor(toward_az2 + 6f64.to_radians()), 0.0);
}

#[test]
fn a_model_scale_vessel_gets_the_table_froude_scaled() {
    let tug = Vessel::builtin("tug-model").unwrap();
    let r = run(&tug, Edition::Dnv2021, 30);
    let lambda = tug.froude_scale;
    let full = table_2_1(1.0);
    for (row, full) in r.environment.iter().zip(&full) {
        assert!((row.wind_mps - full.sea.wind_mps / lambda.sqrt()).abs() < 1e-12);
        assert!((row.hs_m - full.sea.hs_m / lambda).abs() < 1e-12);
        assert!((row.tp_s - full.sea.tp_s / lambda.sqrt()).abs() < 1e-12);
    }
    assert!(
        r.intact
            .limit_wind_mps
            .iter()
            .all(|&w| w <= 32.6 / lambda.sqrt() + 1e-9)
    );
    // no redundancy groups: C and D are NA
    assert_eq!(r.numbers.c, None);
    assert!(r.notation.ends_with(", NA, NA)"), "{}", r.notation);
}

#[test]
fn intact_conditions_lose_nothing() {
    let v = psv();
    let names: Vec<&str> = v.thrusters.iter().map(|t| t.name.as_str()).collect();
    let intact: Condition = v
        .power
        .as_ref()
        .unwrap()
        .conditions(&names, &v.feeds())
        .remove(0);
    assert!(intact.group.is_none() && intact.thruster_alive.iter().all(|a| *a));
}

/// docs/validation.md, "psv-80 (DNV-ST-0111 Level 1)": the numbers `dpcap level1 --vessel psv-80`
/// prints. A change here is a change of the model: update the page with it.
#[test]
fn psv80_numbers_are_as_docs_validation_reports() {
    let v = psv();
    let r2021 = run(&v, Edition::Dnv2021, 10);
    assert_eq!(r2021.notation, "DP capability-L1(8, 6, 5, 3)");
    assert_eq!(
        r2021.intact.dp_number,
        vec![
            11, 10, 9, 8, 7, 6, 6, 6, 6, 6, 6, 6, 7, 7, 8, 9, 10, 10, 11, 10, 10, 9, 8, 7, 7, 6, 6,
            6, 6, 6, 6, 6, 7, 8, 9, 10
        ]
    );
    let worst = r2021.worst_case.as_ref().unwrap();
    assert_eq!(
        worst.dp_number,
        vec![
            10, 8, 6, 5, 4, 4, 3, 3, 3, 4, 4, 4, 5, 5, 6, 6, 7, 8, 9, 8, 7, 6, 6, 5, 4, 4, 4, 4, 3,
            3, 3, 4, 4, 5, 6, 8
        ]
    );
    let r2016 = run(&v, Edition::Dnv2016, 10);
    assert_eq!(r2016.notation, "DP capability-L1(7, 6, 5, 0)");
}

#[test]
fn all_cores_give_the_same_report_as_one() {
    let v = psv();
    let options = Level1Options {
        edition: Edition::Dnv2021,
        directions_deg: (0..360).step_by(60).map(|d| d as f64).collect(),
        ..Level1Options::default()
    };
    let one = level1(&v, &options).unwrap();
    let all = dpcap_shared::work::parallel::level1(&v, &options).unwrap();
    assert_eq!(one, all);
}

/// A twin-screw vessel: two shaft lines aft (CPP, open) with NACA rudders behind them
/// ([3.1.10]) and a bow tunnel; the same hull as psv-80.
fn twin_screw(rudders: bool) -> Vessel {
    let mut text = Vessel::builtin_source("psv-80").unwrap().to_string();
    let start = text.find("[[thrusters]]").unwrap();
    text.truncate(start);
    for (name, y) in [("PS", -4.0), ("SB", 4.0)] {
        text.push_str(&format!(
            "[[thrusters]]\nname = \"{name}\"\nkind = \"shaft_line\"\npitch = \"cpp\"\nx = -38.0\ny = {y}\nz = 2.0\ndiameter = 3.2\npower_kw = 2500.0\n"
        ));
        if rudders {
            text.push_str(
                "rudder = { profile = \"naca_goettingen\", area = 8.0, max_angle_deg = 35.0 }\n",
            );
        }
    }
    text.push_str("[[thrusters]]\nname = \"BT\"\nkind = \"tunnel\"\npitch = \"cpp\"\ninlet = \"rounded\"\nx = 31.0\ny = 0.0\nz = 2.5\ndiameter = 2.0\npower_kw = 900.0\n");
    Vessel::from_toml_str(&text).expect("the twin-screw vessel validates")
}

#[test]
fn rudders_behind_shaft_lines_add_side_force() {
    let with = run(&twin_screw(true), Edition::Dnv2021, 30);
    let without = run(&twin_screw(false), Edition::Dnv2021, 30);
    for k in 0..with.directions_deg.len() {
        assert!(
            with.intact.dp_number[k] >= without.intact.dp_number[k],
            "{:?} vs {:?}",
            with.intact.dp_number,
            without.intact.dp_number
        );
    }
    // with rudders the stern makes side force: beam weather is held higher somewhere
    let sum = |r: &Level1Report| r.intact.limit_wind_mps.iter().sum::<f64>();
    assert!(
        sum(&with) > sum(&without) + 1.0,
        "{} vs {}",
        sum(&with),
        sum(&without)
    );
    // no power system: no failure cases, C and D NA
    assert!(with.failures.is_empty() && with.numbers.c.is_none());
    // and the time domain estimates its shaft lines and rudders (shared/tests/full_scale.rs)
    assert!(twin_screw(true).time_domain().is_ok());
}

#[test]
fn a_direction_that_holds_nothing_says_why() {
    // 2016, SWBD 1 lost: AZ2 may not push aft-to-starboard (its skeg zone), the one direction
    // that with BT2 balances weather from 170 deg (docs/validation.md)
    let options = Level1Options {
        edition: Edition::Dnv2016,
        directions_deg: vec![170.0],
        ..Level1Options::default()
    };
    let r = level1(&psv(), &options).unwrap();
    let lost = &r.failures[0];
    assert_eq!((lost.group.as_str(), lost.dp_number[0]), ("SWBD 1", 0));
    assert_eq!(lost.limit_wind_mps[0], 0.0);
    assert_eq!(
        lost.details[0].binding,
        vec![dpcap_shared::capability::level1::capability::NO_DIRECTION]
    );
    // in the intact vessel AZ1 is there to do it
    assert!(r.intact.dp_number[0] >= 10);
}

/// [2.1.4.4]: at the limit the effective thrust balances the design load in surge, sway and yaw
/// at once. The per-direction state the report prints (Tables) must add up to it.
#[test]
fn the_state_at_each_limit_balances_the_design_load() {
    let v = psv();
    let r = run(&v, Edition::Dnv2021, 30);
    let scale = 377.52e3;
    let cases = std::iter::once(&r.intact.details).chain(r.failures.iter().map(|f| &f.details));
    for details in cases {
        for d in details {
            let total: [f64; 3] = std::array::from_fn(|k| {
                1.25 * (d.wind_load[k] + d.current_load[k] + d.wave_load[k])
            });
            for (t, design) in total.iter().zip(d.design_load) {
                assert!((t - design).abs() <= 1e-9 * scale);
            }
            if d.design_load.iter().all(|&f| f == 0.0) {
                continue;
            }
            let mut sum = [0.0; 3];
            for (t, at) in v.thrusters.iter().zip(&d.thrusters) {
                let (s, c) = at.angle_deg.to_radians().sin_cos();
                let (fx, fy) = (at.thrust_n * c, at.thrust_n * s);
                sum = [sum[0] + fx, sum[1] + fy, sum[2] + t.x * fy - t.y * fx];
                assert!(at.utilisation <= 1.0 + 1e-6 && at.loss_factor <= 0.9 + 1e-12);
                assert!(at.alive || at.thrust_n == 0.0);
            }
            for k in 0..3 {
                let arm = if k == 2 { 40.0 } else { 1.0 };
                assert!(
                    (sum[k] + d.design_load[k]).abs() <= 1e-5 * scale * arm,
                    "at {} deg: thrust {sum:?} against load {:?}",
                    d.direction_deg,
                    d.design_load
                );
            }
        }
    }
}

/// A closed bus-tie joins the two switchboards into one pool of the same power: every thruster
/// may then draw from all of it, so the intact vessel never holds less.
#[test]
fn closing_the_bus_tie_never_lowers_an_intact_number() {
    let open = psv();
    let mut closed = psv();
    closed.power.as_mut().unwrap().bus_ties[0].closed = true;
    let pools = closed.power.as_ref().unwrap().pools(&[true, true]);
    assert_eq!(pools.len(), 1);
    assert!((pools[0].available_kw - 2.0 * 0.9 * 1800.0).abs() < 1e-9);
    let (a, b) = (
        run(&open, Edition::Dnv2021, 30),
        run(&closed, Edition::Dnv2021, 30),
    );
    for k in 0..a.directions_deg.len() {
        assert!(
            b.intact.dp_number[k] >= a.intact.dp_number[k],
            "at {}",
            a.directions_deg[k]
        );
        assert!(b.intact.limit_wind_mps[k] >= a.intact.limit_wind_mps[k] - 0.01);
    }
    assert!(
        b.intact.limit_wind_mps.iter().sum::<f64>() > a.intact.limit_wind_mps.iter().sum::<f64>()
    );
}

/// The dynamic factor scales the loads: without the standard's 1.25 no direction holds less, and
/// where the limit is between rows it rises; the report says which factor it used. A factor that
/// is not a positive number is refused by name.
#[test]
fn a_smaller_dynamic_factor_holds_at_least_as_much_and_is_reported() {
    let vessel = Vessel::builtin("psv-80").unwrap();
    let directions_deg = vec![0.0, 30.0, 90.0, 150.0];
    let with = |dynamic_factor: f64| {
        level1(
            &vessel,
            &Level1Options {
                directions_deg: directions_deg.clone(),
                dynamic_factor,
                ..Level1Options::default()
            },
        )
    };
    let standard = with(1.25).unwrap();
    let plain = with(1.0).unwrap();
    assert_eq!(standard.dynamic_factor, 1.25);
    assert_eq!(plain.dynamic_factor, 1.0);
    for (k, d) in directions_deg.iter().enumerate() {
        let (a, b) = (
            standard.intact.limit_wind_mps[k],
            plain.intact.limit_wind_mps[k],
        );
        assert!(b >= a, "{d} deg: {b} < {a}");
        assert!(plain.intact.dp_number[k] >= standard.intact.dp_number[k]);
    }
    // the load at the limit is 1.25 times smaller: the wind load grows with the wind squared and
    // Table 2-1's current and waves grow with the wind too, so the load grows faster than the
    // wind itself and the limit rises by less than 1.25 (and by more than a few per cent)
    let (a, b) = (
        standard.intact.limit_wind_mps[2],
        plain.intact.limit_wind_mps[2],
    );
    assert!(b > 1.05 * a && b < 1.25 * a, "{a} -> {b}");
    for bad in [0.0, -1.0, f64::NAN] {
        let error = with(bad).map(|_| ()).unwrap_err().to_string();
        assert!(error.starts_with("dynamic_factor:"), "{error}");
    }
}
