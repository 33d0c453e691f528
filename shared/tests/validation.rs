//! The headline numbers of `docs/validation.md`, recomputed with what the doc's commands run, and
//! compared with the doc as it prints them: each computed value, rounded to the digits the doc
//! shows, must read exactly as the doc reads (a tolerance of half a unit in the last printed digit).
//!
//! THE EXPECTED VALUES BELOW ARE THE DOC'S. A change of the model that moves any of them fails
//! here; if the change is meant, rerun the doc's commands, update `docs/validation.md` and these
//! constants in the same commit, and say why in its message.
//!
//! Cost: the static polar is milliseconds; the grid (190 runs of 600 s) and the two paper scenarios
//! are seconds; the adaptive 3-seed search runs in the directions of `ADAPTIVE_DIRECTIONS` only,
//! about a quarter of the doc's 390 runs (all 19 directions: `dpcap sweep --directions 0:180:10
//! --duration 600 --adaptive 0.1 --seeds 3`, 3 s in a release build on 2 cores).

mod common;

use common::tug;
use dpcap_shared::capability::dynamic_capability::{
    CaseResult, CaseSettings, grid_cases, grid_limits, run_case,
};
use dpcap_shared::simulation::builtin_scenarios::builtin_scenario;
use dpcap_shared::simulation::runner::{Run, simulate};
use dpcap_shared::simulation::scenario::Criteria;
use dpcap_shared::work::parallel::{adaptive_limits, run_cases};
use dpcap_shared::{StaticOptions, static_polar};

/// What ended the first failing run above the grid limit.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Failed {
    Heading,
    Position,
}

/// One row of the table of section 3 of `docs/validation.md`, as printed there.
struct Row {
    from_deg: f64,
    static_kn: &'static str,
    grid_kn: f64,
    adaptive_kn: &'static str,
    spread_m: &'static str,
    /// first failure above the grid limit (grid limit + 1 kn, seed 1)
    failure: (Failed, &'static str),
}

const fn row(
    from_deg: f64,
    static_kn: &'static str,
    grid_kn: f64,
    adaptive_kn: &'static str,
    spread_m: &'static str,
    failure: (Failed, &'static str),
) -> Row {
    Row {
        from_deg,
        static_kn,
        grid_kn,
        adaptive_kn,
        spread_m,
        failure,
    }
}

use Failed::{Heading, Position};

/// `docs/validation.md`, section 3: from (deg), static (kn), dynamic grid (kn), dynamic adaptive
/// 3 seeds (kn), spread of the largest excursion over the seeds (m), first failure above the
/// grid limit.
const TABLE: [Row; 19] = [
    row(0.0, "14.68", 13.0, "13.68", "0.008", (Heading, "477")),
    row(10.0, "12.27", 10.0, "10.34", "0.097", (Heading, "5.5")),
    row(20.0, "9.39", 8.0, "8.79", "0.058", (Position, "17")),
    row(30.0, "8.10", 7.0, "7.70", "0.102", (Position, "18")),
    row(40.0, "7.41", 7.0, "7.21", "0.144", (Position, "12")),
    row(50.0, "7.03", 6.0, "6.83", "0.106", (Position, "23")),
    row(60.0, "6.84", 6.0, "6.64", "0.098", (Position, "18")),
    row(70.0, "6.80", 6.0, "6.60", "0.074", (Position, "18")),
    row(80.0, "6.88", 6.0, "6.68", "0.075", (Position, "19")),
    row(90.0, "7.06", 6.0, "6.86", "0.083", (Position, "30")),
    row(100.0, "7.36", 7.0, "7.16", "0.090", (Position, "12")),
    row(110.0, "7.80", 7.0, "7.60", "0.105", (Position, "15")),
    row(120.0, "8.43", 8.0, "8.13", "0.085", (Position, "11")),
    row(130.0, "9.28", 8.0, "8.78", "0.067", (Position, "18")),
    row(140.0, "10.47", 9.0, "9.67", "0.057", (Position, "14")),
    row(150.0, "12.13", 11.0, "10.87", "0.051", (Position, "9")),
    row(160.0, "13.52", 12.0, "12.26", "0.042", (Heading, "2.5")),
    row(170.0, "14.28", 13.0, "13.58", "0.012", (Heading, "4.2")),
    row(180.0, "14.68", 13.0, "13.82", "0.019", (Position, "18")),
];

/// The directions whose adaptive 3-seed limit is recomputed: the bow quarter (largest
/// difference to static, heading failures), the beam (bow thruster binding, -3 %), and the stern
/// quarter (where a second seed fails below the one-seed grid limit).
const ADAPTIVE_DIRECTIONS: [f64; 4] = [10.0, 60.0, 110.0, 150.0];

/// Section 2 (station keeping, 8 kn from 160 deg): largest midship excursion (m, and in Loa),
/// largest heading error (deg), thrust utilisation mean and peak, and the time of the largest
/// excursion ("the transient of the first 30 s").
const SK_EXCURSION_M: &str = "0.243";
const SK_EXCURSION_LOA: &str = "0.25";
const SK_HEADING_DEG: &str = "5.6";
const SK_UTILISATION_MEAN: &str = "0.36";
const SK_UTILISATION_PEAK: &str = "0.45";
const SK_TRANSIENT_S: f64 = 30.0;

/// Section 1 (joystick): the turn between 43 s and 65 s (deg) and the drift meanwhile (m), and
/// the heading after 15 s of crabbing (deg).
const JOYSTICK_TURN_DEG: &str = "-189";
const JOYSTICK_DRIFT_M: &str = "0.09";
const JOYSTICK_CRAB_YAW_DEG: &str = "-12";

/// `value` as the doc prints `printed` (same number of decimals) must read as `printed`.
fn assert_reads(value: f64, printed: &str, what: &str) {
    let decimals = printed.split_once('.').map_or(0, |(_, d)| d.len());
    let shown = format!("{value:.decimals$}");
    assert_eq!(
        shown, printed,
        "{what}: computed {value}, docs/validation.md says {printed}"
    );
}

fn parse(printed: &str) -> f64 {
    printed.parse().expect("a number")
}

fn directions() -> Vec<f64> {
    TABLE.iter().map(|r| r.from_deg).collect()
}

fn table_row(from_deg: f64) -> &'static Row {
    TABLE
        .iter()
        .find(|r| r.from_deg == from_deg)
        .expect("a row")
}

#[test]
fn the_static_limits_are_the_tables() {
    // `dpcap static`: the default options (0:350:10)
    let polar = static_polar(&tug(), &StaticOptions::default()).unwrap();
    for r in &TABLE {
        let i = polar
            .directions_deg
            .iter()
            .position(|&d| d == r.from_deg)
            .unwrap();
        let limit = polar.limit_wind_kn[i].unwrap();
        assert_reads(limit, r.static_kn, &format!("static, {} deg", r.from_deg));
    }
}

/// What ended a failing run: the first criterion it broke.
fn failed_by(r: &CaseResult, criteria: &Criteria, loa: f64) -> Failed {
    if r.max_heading_error_deg > criteria.max_heading_error_deg {
        Failed::Heading
    } else {
        assert!(r.max_position_error_m > criteria.max_position_error_loa * loa);
        Failed::Position
    }
}

#[test]
fn the_dynamic_grid_is_the_tables_and_below_static_in_every_direction() {
    // `dpcap sweep --speeds 6:15:1 --directions 0:180:10 --duration 600`
    let vessel = tug();
    let speeds: Vec<f64> = (6..=15).map(f64::from).collect();
    let directions = directions();
    let settings = CaseSettings {
        duration_s: 600.0,
        ..CaseSettings::default()
    };
    let cases = grid_cases(&speeds, &directions, 1);
    assert_eq!(cases.len(), 190, "the paper's grid");
    let results = run_cases(&vessel, &settings, &cases, &|_| {}).unwrap();
    let limits = grid_limits(&speeds, &directions, &results);
    for (r, limit) in TABLE.iter().zip(&limits) {
        let limit = limit.unwrap();
        assert_eq!(limit, r.grid_kn, "grid limit, {} deg", r.from_deg);
        assert!(
            limit < parse(r.static_kn),
            "{} deg: dynamic {limit} kn not below static {} kn",
            r.from_deg,
            r.static_kn
        );
        let above = results
            .iter()
            .find(|c| c.direction_deg == r.from_deg && c.speed_kn == limit + 1.0)
            .expect("the grid goes above every limit");
        assert!(!above.passed);
        let (kind, at) = r.failure;
        assert_eq!(
            failed_by(above, &settings.criteria, vessel.hull.loa),
            kind,
            "{} deg, {} kn: {above:?}",
            r.from_deg,
            above.speed_kn
        );
        assert_reads(
            above.failure_time_s.unwrap(),
            at,
            &format!("first failure above the grid limit, {} deg", r.from_deg),
        );
    }
    // "Almost every failure happens in the first 30 s": all but the head wind's
    let late: Vec<f64> = TABLE
        .iter()
        .filter(|r| parse(r.failure.1) > 30.5)
        .map(|r| r.from_deg)
        .collect();
    assert_eq!(late, vec![0.0]);
}

#[test]
fn the_adaptive_3_seed_limits_are_the_tables_in_a_subset_of_directions() {
    // `dpcap sweep --directions 0:180:10 --duration 600 --adaptive 0.1 --seeds 3`, in
    // ADAPTIVE_DIRECTIONS (each search is independent of the other directions)
    let vessel = tug();
    let settings = CaseSettings {
        duration_s: 600.0,
        ..CaseSettings::default()
    };
    let starts = common::static_limits_kn(&vessel, &ADAPTIVE_DIRECTIONS);
    let found = adaptive_limits(
        &vessel,
        &settings,
        &ADAPTIVE_DIRECTIONS,
        &starts,
        0.1,
        3,
        &|_| {},
    )
    .unwrap();
    for (a, static_kn) in found.iter().zip(&starts) {
        let r = table_row(a.direction_deg);
        let what = |w: &str| format!("{w}, {} deg", r.from_deg);
        assert_reads(a.limit_kn, r.adaptive_kn, &what("adaptive limit"));
        assert_reads(
            a.position_error_spread_m,
            r.spread_m,
            &what("seed spread of the largest excursion"),
        );
        assert!(a.limit_kn < *static_kn, "{}", what("dynamic below static"));
        assert!(
            a.failing_kn - a.limit_kn <= 0.1 + 1e-9,
            "{}",
            what("resolution")
        );
        // within the grid's 1 kn step of the one-seed grid, but at 150 deg
        if r.from_deg == 150.0 {
            assert!(a.limit_kn < r.grid_kn, "{}", what("below the grid"));
        } else {
            assert!(
                (r.grid_kn..r.grid_kn + 1.0).contains(&a.limit_kn),
                "{}",
                what("within the grid step")
            );
        }
    }
}

#[test]
fn at_150_deg_11_kn_seed_1_passes_and_seeds_2_and_3_fail() {
    // "except at 150 deg where seeds 2 and 3 fail at 11 kn, which seed 1 passes"
    let (vessel, settings) = (tug(), CaseSettings::default());
    let results: Vec<CaseResult> = grid_cases(&[11.0], &[150.0], 3)
        .iter()
        .map(|c| run_case(&vessel, &settings, c).unwrap())
        .collect();
    let passed: Vec<bool> = results.iter().map(|r| r.passed).collect();
    assert_eq!(passed, [true, false, false], "{results:?}");
}

/// The doc's table read as its prose reads it: "below the static one in every direction, by 3 %
/// at the beam (60-110 deg) and most at the bow quarter (10-20 deg: -16 % and -6 %) and from the
/// stern quarter (150-160 deg: -10 % and -9 %)". The values themselves are pinned by the tests above.
#[test]
fn the_docs_prose_agrees_with_its_table() {
    let change = |r: &Row| (parse(r.adaptive_kn) / parse(r.static_kn) - 1.0) * 100.0;
    for r in &TABLE {
        assert!(change(r) < 0.0, "{} deg", r.from_deg);
        assert!(r.grid_kn < parse(r.static_kn), "{} deg", r.from_deg);
    }
    for d in [60.0, 70.0, 80.0, 90.0, 100.0, 110.0] {
        assert_reads(change(table_row(d)), "-3", &format!("{d} deg"));
    }
    assert_reads(change(table_row(10.0)), "-16", "10 deg");
    assert_reads(change(table_row(20.0)), "-6", "20 deg");
    assert_reads(change(table_row(150.0)), "-10", "150 deg");
    assert_reads(change(table_row(160.0)), "-9", "160 deg");
    let smallest = TABLE.iter().map(change).fold(f64::INFINITY, f64::min);
    assert_eq!(smallest, change(table_row(10.0)), "the largest difference");
}

fn column<'a>(run: &'a Run, name: &str) -> &'a [f64] {
    run.series.column(name).unwrap()
}

#[test]
fn station_keeping_160_deg_8_kn_reads_as_the_doc() {
    // `dpcap simulate --scenario paper-sk-160-8kn`
    let vessel = tug();
    let run = simulate(&vessel, &builtin_scenario("paper-sk-160-8kn").unwrap()).unwrap();
    let s = &run.summary;
    assert!(s.passed);
    assert_reads(s.max_position_error_m, SK_EXCURSION_M, "largest excursion");
    assert_reads(
        s.max_position_error_m / vessel.hull.loa,
        SK_EXCURSION_LOA,
        "largest excursion in Loa",
    );
    assert_reads(
        s.max_heading_error_deg,
        SK_HEADING_DEG,
        "largest heading error",
    );
    assert_reads(
        s.mean_thrust_utilisation,
        SK_UTILISATION_MEAN,
        "mean utilisation",
    );
    assert_reads(
        s.max_thrust_utilisation,
        SK_UTILISATION_PEAK,
        "peak utilisation",
    );
    let (t, x, y) = (
        column(&run, "t_s"),
        column(&run, "x_m"),
        column(&run, "y_m"),
    );
    let largest = (0..t.len())
        .max_by(|&i, &j| x[i].hypot(y[i]).total_cmp(&x[j].hypot(y[j])))
        .unwrap();
    assert!(
        t[largest] < SK_TRANSIENT_S,
        "the largest excursion comes at {} s",
        t[largest]
    );
}

#[test]
fn the_joystick_run_reads_as_the_doc() {
    // `dpcap simulate --scenario paper-joystick`
    let run = simulate(&tug(), &builtin_scenario("paper-joystick").unwrap()).unwrap();
    let (t, psi, x, y) = (
        column(&run, "t_s"),
        column(&run, "psi_deg"),
        column(&run, "x_m"),
        column(&run, "y_m"),
    );
    let at = |s: f64| t.iter().position(|&v| v >= s).unwrap();
    let (i0, i1) = (at(43.0), at(65.0));
    assert_reads(psi[i1] - psi[i0], JOYSTICK_TURN_DEG, "turn 43-65 s");
    assert_reads(
        (x[i1] - x[i0]).hypot(y[i1] - y[i0]),
        JOYSTICK_DRIFT_M,
        "drift while turning",
    );
    assert_reads(psi[at(15.0)], JOYSTICK_CRAB_YAW_DEG, "heading after 15 s");
}
