//! DNV-ST-0111 Level 1's formula modules (`dpcap_shared::environment::{level1_loads, table_2_1}`
//! and `dpcap_shared::thrust`) against the standard's own example and values computed from the
//! printed formulas (/work/shared/DNV-ST-0111.md).
//!
//! * Loads, [3.1.5]-[3.1.7] (2016) = [3.5]-[3.7] (2021): the BF 6 load table of the reference's
//!   section 3.3 (WB's test hull, recomputed from the 2016 formulas), mirror symmetry, scaling.
//!   The table is in the DNV frame (y to port); our frame has Y and N of opposite sign.
//! * Table 2-1 and the notation, [2.1.2], [2.1.4.7], [2.1.5] (2016) / [2.2], [2.4.7], [2.5]
//!   (2021): the standard's example DP capability-L1(9, 7, 5, 2) (Table A-1 / Figure A-2).
//! * Nominal thrust, [3.1.9.2] (2016) / [3.9.2] (2021), Tables 3-1 to 3-4.
//! * Ventilation, [3.1.9.4] (2016) and [3.9.4] (2021): WB's aft azimuth at BF 6, beam seas.
//! * Rudders, [3.1.10] (2016) / [3.10] (2021).
//! * Interactions, [3.1.11.3]-[3.1.11.5] (2016) / [3.11.3]-[3.11.5] (2021).

use std::f64::consts::{FRAC_PI_2, PI};

use dpcap_shared::capability::level1::Edition;
use dpcap_shared::environment::level1_loads::{
    DYNAMIC_FACTOR, Level1Hull, SeaState, bow_angle_from_waterline, c_wl_aft, level1_loads,
};
use dpcap_shared::environment::table_2_1::{
    EnvironmentRow, Notation, in_bow_sector, notation, sea_at_wind, table_2_1, worst_case,
};
use dpcap_shared::thrust::interaction::{
    PlacedThruster, dead_flush_centre_factor, dead_flush_factor, dead_flushing, flushing_sectors,
    piecewise_factor, skeg_loss_2021, skeg_zone_2016,
};
use dpcap_shared::thrust::nominal_thrust::{ActuatorSpec, eta_m, eta1, eta2, nominal_thrust};
use dpcap_shared::thrust::rudder::{rudder_coefficients, rudder_forces};
use dpcap_shared::thrust::ventilation::{VentilationInput, normal_cdf, ventilation_factor};
use dpcap_shared::vessel::RudderSpec;
use dpcap_shared::vessel::Skeg;
use dpcap_shared::vessel::{ActuatorType, Pitch, RudderProfile, TunnelInlet};

fn deg(d: f64) -> f64 {
    d.to_radians()
}

// ---------------------------------------------------------------- loads

/// WB's test hull (reference section 3.3).
fn test_hull() -> Level1Hull {
    Level1Hull {
        lpp: 80.0,
        beam: 18.0,
        draft: 6.0,
        los: 86.0,
        x_los: -1.0,
        bow_angle: (4.5f64 / 10.0).atan(),
        c_wl_aft: c_wl_aft(648.0, 80.0, 18.0),
        wind_frontal_area: 280.0,
        wind_lateral_area: 700.0,
        wind_x_lateral: 12.0,
        current_lateral_area: 490.0,
        current_x_lateral: -1.5,
        rho_air: 1.226,
        rho_water: 1026.0,
    }
}

fn bf6() -> SeaState {
    SeaState {
        wind_mps: 13.8,
        current_mps: 0.75,
        hs_m: 3.1,
        tp_s: 8.5,
    }
}

/// `got` (N, N, N m, our frame) against a DNV-frame row in kN / kNm printed to 0.1.
fn assert_row(what: &str, got: [f64; 3], dnv_k: [f64; 3]) {
    let ours = [dnv_k[0], -dnv_k[1], -dnv_k[2]];
    for k in 0..3 {
        let g = got[k] / 1000.0;
        assert!(
            (g - ours[k]).abs() <= 0.05 + 1e-9,
            "{what} component {k}: {g:.4} vs table {:.1}",
            ours[k]
        );
    }
}

#[test]
fn bf6_load_table_of_the_test_hull() {
    let hull = test_hull();
    assert!((hull.c_wl_aft - 0.9).abs() < 1e-12);
    let rows: [(f64, [[f64; 3]; 4]); 3] = [
        (
            0.0,
            [
                [-22.9, 0.0, 0.0],
                [-2.2, 0.0, 0.0],
                [-24.6, 0.0, 0.0],
                [-62.1, 0.0, 0.0],
            ],
        ),
        (
            90.0,
            [
                [0.0, 73.5, 882.6],
                [0.0, 84.8, -127.3],
                [-4.4, 128.0, -348.1],
                [-5.5, 358.0, 509.0],
            ],
        ),
        (
            180.0,
            [
                [22.9, 0.0, 0.0],
                [2.2, 0.0, 0.0],
                [26.1, 0.0, 0.0],
                [64.0, 0.0, 0.0],
            ],
        ),
    ];
    for (from, [wind, current, waves, design]) in rows {
        let l = level1_loads(&hull, &bf6(), deg(from));
        assert_row(&format!("wind {from}"), l.wind, wind);
        assert_row(&format!("current {from}"), l.current, current);
        assert_row(&format!("waves {from}"), l.waves, waves);
        assert_row(&format!("design {from}"), l.design(), design);
    }
}

#[test]
fn weather_from_starboard_pushes_to_port() {
    let l = level1_loads(&test_hull(), &bf6(), FRAC_PI_2);
    assert!(l.wind[1] < 0.0 && l.current[1] < 0.0 && l.waves[1] < 0.0);
}

#[test]
fn port_and_starboard_weather_mirror() {
    let hull = test_hull();
    for from in [30.0, 60.0, 90.0, 120.0, 150.0] {
        let a = level1_loads(&hull, &bf6(), deg(from));
        let b = level1_loads(&hull, &bf6(), deg(360.0 - from));
        for (p, q) in [(a.wind, b.wind), (a.current, b.current), (a.waves, b.waves)] {
            let scale = p.iter().map(|v| v.abs()).fold(1.0, f64::max);
            assert!((p[0] - q[0]).abs() < 1e-9 * scale, "{from}: X {p:?} {q:?}");
            assert!((p[1] + q[1]).abs() < 1e-9 * scale, "{from}: Y {p:?} {q:?}");
            assert!((p[2] + q[2]).abs() < 1e-9 * scale, "{from}: N {p:?} {q:?}");
        }
    }
}

#[test]
fn loads_scale_with_speed_and_wave_height_squared() {
    let hull = test_hull();
    let from = deg(50.0);
    let a = level1_loads(&hull, &bf6(), from);
    let double = SeaState {
        wind_mps: 2.0 * 13.8,
        current_mps: 1.5,
        hs_m: 6.2,
        tp_s: 8.5,
    };
    let b = level1_loads(&hull, &double, from);
    for k in 0..3 {
        for (p, q) in [(a.wind, b.wind), (a.current, b.current), (a.waves, b.waves)] {
            assert!((q[k] - 4.0 * p[k]).abs() <= 1e-9 * p[k].abs().max(1.0));
        }
    }
    let total = a.total();
    let design = a.design();
    for k in 0..3 {
        assert!((design[k] - DYNAMIC_FACTOR * total[k]).abs() < 1e-6);
        let sum = a.wind[k] + a.current[k] + a.waves[k];
        assert!((total[k] - sum).abs() < 1e-9);
    }
}

#[test]
fn no_waves_without_height_or_period() {
    let hull = test_hull();
    for (hs, tp) in [(0.0, 8.5), (3.1, 0.0)] {
        let sea = SeaState {
            hs_m: hs,
            tp_s: tp,
            ..bf6()
        };
        assert_eq!(level1_loads(&hull, &sea, deg(40.0)).waves, [0.0; 3]);
    }
}

#[test]
fn bow_angle_from_a_waterline() {
    // stem at x = 45 on the centreline, B/4 = 4.5 reached at x = 35
    let pts = [(0.0, 9.0), (45.0, 0.0), (25.0, 9.0), (40.0, 2.25)];
    let a = bow_angle_from_waterline(&pts, 18.0);
    assert!(a.is_some_and(|a| (a - (4.5f64 / 10.0).atan()).abs() < 1e-12));
    assert_eq!(bow_angle_from_waterline(&[], 18.0), None);
    assert_eq!(
        bow_angle_from_waterline(&[(40.0, 0.0), (0.0, 3.0)], 18.0),
        None
    );
    let blunt = bow_angle_from_waterline(&[(40.0, 6.0), (0.0, 9.0)], 18.0);
    assert_eq!(blunt, Some(FRAC_PI_2));
}

// ---------------------------------------------------------------- Table 2-1 and notation

const TABLE_2_1: [(f64, f64, f64, f64); 12] = [
    (0.0, 0.0, 0.0, 0.0),
    (1.5, 0.1, 3.5, 0.25),
    (3.4, 0.4, 4.5, 0.50),
    (5.4, 0.8, 5.5, 0.75),
    (7.9, 1.3, 6.5, 0.75),
    (10.7, 2.1, 7.5, 0.75),
    (13.8, 3.1, 8.5, 0.75),
    (17.1, 4.2, 9.0, 0.75),
    (20.7, 5.7, 10.0, 0.75),
    (24.4, 7.4, 10.5, 0.75),
    (28.4, 9.5, 11.5, 0.75),
    (32.6, 12.1, 12.0, 0.75),
];

#[test]
fn table_2_1_full_scale_and_froude_scaled() {
    for lambda in [1.0, 30.0] {
        let rows = table_2_1(lambda);
        assert_eq!(rows.len(), 12);
        let r = lambda.sqrt();
        for (k, (row, &(w, hs, tp, c))) in rows.iter().zip(TABLE_2_1.iter()).enumerate() {
            assert_eq!(row.dp_number as usize, k);
            let s = row.sea;
            assert!((s.wind_mps - w / r).abs() < 1e-12);
            assert!((s.hs_m - hs / lambda).abs() < 1e-12);
            assert!((s.tp_s - tp / r).abs() < 1e-12);
            assert!((s.current_mps - c / r).abs() < 1e-12);
        }
    }
}

#[test]
fn sea_between_the_rows() {
    let rows = table_2_1(1.0);
    let at6 = sea_at_wind(&rows, 13.8);
    assert_eq!(at6, rows[6].sea);
    let mid = sea_at_wind(&rows, 0.5 * (10.7 + 13.8));
    assert!((mid.hs_m - 2.6).abs() < 1e-12 && (mid.tp_s - 8.0).abs() < 1e-12);
    assert!((mid.current_mps - 0.75).abs() < 1e-12);
    let over = sea_at_wind(&rows, 40.0);
    assert_eq!((over.wind_mps, over.hs_m, over.tp_s), (40.0, 12.1, 12.0));
    let low = sea_at_wind(&rows, 0.75);
    assert!((low.hs_m - 0.05).abs() < 1e-12 && (low.current_mps - 0.125).abs() < 1e-12);
    assert_eq!(low.tp_s, 3.5); // BF 0 has no period: Tp held at BF 1's
    assert_eq!(sea_at_wind(&rows, 0.0).hs_m, 0.0);
    let empty: [EnvironmentRow; 0] = [];
    assert_eq!(sea_at_wind(&empty, 5.0).hs_m, 0.0);
}

/// The standard's example (Table A-1, Figure A-2): 0/10/20/30 deg as printed, the other
/// directions filled by hand so that B = 7 and D = 2 (the standard prints only those four rows
/// and the notation, no vessel data).
fn example() -> (Vec<f64>, Vec<u8>, Vec<u8>, Vec<u8>) {
    let dirs: Vec<f64> = (0..36).map(|k| 10.0 * k as f64).collect();
    let mut intact = vec![11u8; 36];
    let mut swbd1 = vec![6u8; 36];
    let mut swbd2 = vec![8u8; 36];
    intact[..4].copy_from_slice(&[11, 11, 11, 9]);
    swbd1[..4].copy_from_slice(&[9, 8, 6, 5]);
    swbd2[..4].copy_from_slice(&[11, 11, 10, 8]);
    swbd1[33..].copy_from_slice(&[7, 8, 9]);
    swbd2[33..].copy_from_slice(&[9, 10, 11]);
    intact[9] = 7; // 90 deg
    intact[27] = 8;
    swbd1[9] = 2;
    swbd2[27] = 3; // 270 deg
    (dirs, intact, swbd1, swbd2)
}

/// The notation's logic on the standard's example (Figure A-2: "DP Capability L1 (9, 7, 5, 2)"):
/// the combined worst case curve ([2.4.7]), A and C as the lowest over 330..=30 deg, B and D
/// over all directions. A and C follow from Table A-1's printed 0-30 deg rows; B = 7 and D = 2
/// only from the numbers `example` puts at 90 and 270 deg by hand. Nothing here is computed from
/// a vessel: this checks the A/B/C/D bookkeeping, not a capability.
#[test]
fn the_notation_of_the_standards_example_from_given_numbers() {
    let (dirs, intact, swbd1, swbd2) = example();
    let (combined, by) = worst_case(&[swbd1, swbd2]);
    assert_eq!(&combined[..4], &[9, 8, 6, 5]);
    assert_eq!(&by[..4], &[0, 0, 0, 0]);
    assert_eq!((combined[27], by[27]), (3, 1));
    assert_eq!((combined[9], by[9]), (2, 0));
    let n = notation(&dirs, &intact, Some(&combined));
    assert_eq!(
        n,
        Notation {
            a: 9,
            b: 7,
            c: Some(5),
            d: Some(2)
        }
    );
    assert_eq!(n.to_string(), "DP capability-L1(9, 7, 5, 2)");
    let json = serde_json::to_string(&n).unwrap_or_default();
    assert_eq!(json, r#"{"a":9,"b":7,"c":5,"d":2}"#);
}

#[test]
fn non_redundant_notation_is_na() {
    let (dirs, intact, _, _) = example();
    let n = notation(&dirs, &intact, None);
    assert_eq!(n.to_string(), "DP capability-L1(9, 7, NA, NA)");
    let json = serde_json::to_string(&n).unwrap_or_default();
    assert_eq!(json, r#"{"a":9,"b":7,"c":null,"d":null}"#);
}

#[test]
fn bow_sector_edges_and_wrap() {
    for d in [
        0.0,
        30.0,
        30.0 + 1e-9,
        330.0,
        330.0 - 1e-9,
        -30.0,
        359.9,
        390.0,
    ] {
        assert!(in_bow_sector(d), "{d}");
    }
    for d in [31.0, 90.0, 180.0, 329.0, -31.0] {
        assert!(!in_bow_sector(d), "{d}");
    }
    // 30 deg computed with float noise still counts
    let dirs = [0.1 * 300.0 + 1e-13, 180.0];
    assert_eq!(notation(&dirs, &[4, 9], None).a, 4);
    // no direction in the sector: A falls back to B
    assert_eq!(notation(&[90.0, 180.0], &[6, 4], None).a, 4);
}

// ---------------------------------------------------------------- nominal thrust

fn actuator(kind: ActuatorType, ducted: bool, diameter: f64, power_kw: f64) -> ActuatorSpec {
    ActuatorSpec {
        kind,
        ducted,
        pitch: Pitch::Fpp,
        permanent_magnet: false,
        rim_driven: false,
        contra_rotating: false,
        inlet: TunnelInlet::Other,
        diameter,
        power_kw,
    }
}

#[test]
fn nominal_thrust_of_a_ducted_azimuth_and_tunnels() {
    let az = actuator(ActuatorType::Azimuth, true, 3.0, 2000.0);
    for ed in [Edition::Dnv2016, Edition::Dnv2021] {
        assert!((nominal_thrust(&az, ed, false) / 1000.0 - 377.52).abs() < 0.005);
    }
    let rounded = ActuatorSpec {
        inlet: TunnelInlet::Rounded,
        ..actuator(ActuatorType::Tunnel, false, 2.0, 900.0)
    };
    let t = nominal_thrust(&rounded, Edition::Dnv2021, false);
    assert!((t / 1000.0 - 135.77).abs() < 0.005);
    let broken = ActuatorSpec {
        inlet: TunnelInlet::Broken,
        ..rounded
    };
    let tb = nominal_thrust(&broken, Edition::Dnv2021, false);
    assert!((tb / t - 1.0 / 1.07).abs() < 1e-12);
    // tunnels: Table 3-2 both ways
    assert_eq!(nominal_thrust(&rounded, Edition::Dnv2016, true), t);
}

#[test]
fn cycloidal_eta1_by_edition() {
    let c = actuator(ActuatorType::Cycloidal, false, 2.5, 1500.0);
    assert_eq!(eta1(&c, Edition::Dnv2016), 850.0);
    assert_eq!(eta1(&c, Edition::Dnv2021), 900.0);
    let r =
        nominal_thrust(&c, Edition::Dnv2021, false) / nominal_thrust(&c, Edition::Dnv2016, false);
    assert!((r - 900.0 / 850.0).abs() < 1e-12);
    assert_eq!(eta2(&c, true), 1.0);
}

#[test]
fn reverse_thrust_factors() {
    let mut p = actuator(ActuatorType::ShaftLine, false, 3.0, 2000.0);
    for (pitch, ducted, f) in [
        (Pitch::Fpp, false, 0.9),
        (Pitch::Fpp, true, 0.7),
        (Pitch::Cpp, false, 0.65),
        (Pitch::Cpp, true, 0.5),
    ] {
        p.pitch = pitch;
        p.ducted = ducted;
        assert_eq!(eta2(&p, true), f);
        assert_eq!(eta2(&p, false), 1.0);
        let r = nominal_thrust(&p, Edition::Dnv2021, true)
            / nominal_thrust(&p, Edition::Dnv2021, false);
        assert!((r - f).abs() < 1e-12);
    }
}

#[test]
fn eta1_and_eta_m_tables() {
    let mut a = actuator(ActuatorType::Pod, false, 3.0, 2000.0);
    assert_eq!(eta1(&a, Edition::Dnv2021), 800.0);
    a.contra_rotating = true;
    assert_eq!(eta1(&a, Edition::Dnv2021), 950.0);
    assert_eq!(eta_m(&a, Edition::Dnv2021), 0.98);
    let shaft = actuator(ActuatorType::ShaftLine, false, 3.0, 2000.0);
    assert_eq!(eta_m(&shaft, Edition::Dnv2016), 0.97);
    let mut pm = actuator(ActuatorType::Tunnel, false, 2.0, 900.0);
    pm.permanent_magnet = true;
    assert_eq!(eta_m(&pm, Edition::Dnv2016), 1.0);
    assert_eq!(eta_m(&pm, Edition::Dnv2021), 0.93);
    pm.rim_driven = true;
    assert_eq!(eta_m(&pm, Edition::Dnv2021), 0.995);
    let mut pmc = actuator(ActuatorType::Cycloidal, false, 2.0, 900.0);
    assert_eq!(eta_m(&pmc, Edition::Dnv2021), 0.91);
    pmc.permanent_magnet = true;
    assert_eq!(eta_m(&pmc, Edition::Dnv2021), 0.97);
    assert_eq!(
        nominal_thrust(
            &actuator(ActuatorType::Azimuth, false, 0.0, 900.0),
            Edition::Dnv2021,
            false
        ),
        0.0
    );
}

// ---------------------------------------------------------------- ventilation

fn wb_aft_azimuth() -> VentilationInput {
    let az = actuator(ActuatorType::Azimuth, true, 3.0, 2000.0);
    VentilationInput {
        submergence: 4.2,
        diameter: 3.0,
        x: -40.0,
        lpp: 80.0,
        hs: 3.1,
        tp: 8.5,
        wave_from: FRAC_PI_2,
        nominal_thrust_n: nominal_thrust(&az, Edition::Dnv2021, false),
    }
}

#[test]
fn normal_cdf_known_values() {
    assert!((normal_cdf(0.0) - 0.5).abs() < 2e-7);
    assert!((normal_cdf(1.0) - 0.841_344_746).abs() < 2e-7);
    assert!((normal_cdf(-2.0) - 0.022_750_132).abs() < 2e-8);
    assert!((normal_cdf(3.0) - 0.998_650_102).abs() < 2e-7);
    assert!(normal_cdf(-40.0) >= 0.0 && normal_cdf(40.0) <= 1.0);
}

#[test]
fn ventilation_of_the_wb_aft_azimuth_at_bf6_beam_seas() {
    let v = wb_aft_azimuth();
    assert!((ventilation_factor(Edition::Dnv2021, &v) - 0.9849).abs() < 1e-4);
    assert!((ventilation_factor(Edition::Dnv2016, &v) - 0.9867).abs() < 1e-4);
    // from port the same: only |direction| counts
    let port = VentilationInput {
        wave_from: 1.5 * PI,
        ..v
    };
    for ed in [Edition::Dnv2016, Edition::Dnv2021] {
        let d = ventilation_factor(ed, &port) - ventilation_factor(ed, &v);
        assert!(d.abs() < 1e-12);
    }
}

#[test]
fn ventilation_bounds_and_trends() {
    for ed in [Edition::Dnv2016, Edition::Dnv2021] {
        let base = wb_aft_azimuth();
        let mut last = 1.0 + 1e-12;
        for k in 0..=12 {
            let v = VentilationInput {
                hs: k as f64,
                submergence: 2.5,
                ..base
            };
            let f = ventilation_factor(ed, &v);
            assert!((0.0..=1.0).contains(&f), "{ed:?} {f}");
            assert!(f <= last, "{ed:?}: not decreasing with Hs at {k}");
            last = f;
        }
        let mut last = -1e-12;
        for k in 0..=16 {
            let v = VentilationInput {
                submergence: 0.5 * k as f64,
                ..base
            };
            let f = ventilation_factor(ed, &v);
            assert!((0.0..=1.0).contains(&f));
            assert!(f >= last, "{ed:?}: not increasing with submergence at {k}");
            last = f;
        }
    }
    let calm = VentilationInput {
        hs: 0.0,
        ..wb_aft_azimuth()
    };
    assert_eq!(ventilation_factor(Edition::Dnv2016, &calm), 1.0);
    let light = VentilationInput {
        nominal_thrust_n: 1000.0,
        ..calm
    };
    assert!(ventilation_factor(Edition::Dnv2021, &light) > 1.0 - 1e-6);
}

// ---------------------------------------------------------------- rudders

#[test]
fn naca_rudder_at_30_degrees() {
    let spec = RudderSpec {
        profile: RudderProfile::NacaGoettingen,
        area: 9.0,
        max_angle_deg: 35.0,
        behind_fixed_nozzle: false,
    };
    let (cx, cy) = rudder_coefficients(&spec, 3.0);
    let (fs, fy) = rudder_forces(1.0, 30.0, cx, cy);
    assert!((fs - 0.7505).abs() < 1e-4 && (fy - 0.4158).abs() < 1e-4);
    // capped at 30 deg; ignored astern
    assert_eq!(rudder_forces(1.0, 40.0, cx, cy), (fs, fy));
    assert_eq!(rudder_forces(-1.0, 30.0, cx, cy), (-1.0, 0.0));
    let parsed: Result<RudderSpec, _> =
        serde_json::from_str(r#"{"profile":"naca_goettingen","area":9.0,"max_angle_deg":35.0}"#);
    assert_eq!(parsed.ok(), Some(spec));
    let unknown: Result<RudderSpec, _> =
        serde_json::from_str(r#"{"profile":"flap","area":9.0,"max_angle_deg":35.0,"k1":1.0}"#);
    assert!(unknown.is_err());
}

// ---------------------------------------------------------------- interactions

fn azimuth(x: f64, y: f64) -> PlacedThruster {
    PlacedThruster {
        x,
        y,
        z: 1.8,
        diameter: 3.0,
        ducted: true,
        tunnel: false,
    }
}

#[test]
fn flushing_sector_of_the_aft_azimuth_pair() {
    let t = [azimuth(-40.0, -5.5), azimuth(-40.0, 5.5)];
    let s = flushing_sectors(&t, &[true, true]);
    assert_eq!(s.len(), 2);
    let (j0, port) = s[0][0];
    let (j1, stbd) = s[1][0];
    assert_eq!((j0, j1), (1, 0));
    // the port azimuth must not push to port (Figure A-4: THR 4 80-100 deg in the DNV frame)
    assert!((port.centre - deg(270.0)).abs() < 1e-12);
    assert!((stbd.centre - deg(90.0)).abs() < 1e-12);
    assert!((port.half_width.to_degrees() - 20.44).abs() < 0.005);
    assert!(port.contains(deg(255.0)) && !port.contains(deg(90.0)));
    // a dead neighbour has no working-flushing sector; a tunnel is never flushed
    assert!(flushing_sectors(&t, &[true, false])[0].is_empty());
    let tun = PlacedThruster {
        tunnel: true,
        ..azimuth(-40.0, 5.5)
    };
    assert!(flushing_sectors(&[t[0], tun], &[true, true])[0].is_empty());
    // 15 D
    let far = [azimuth(0.0, 0.0), azimuth(45.0, 0.0)];
    assert!(flushing_sectors(&far, &[true, true])[0].is_empty());
}

#[test]
fn dead_flushing_centre_factors_and_interpolation() {
    for (r, f) in [(1.0, 0.320), (2.0, 0.438), (4.0, 0.603), (6.0, 0.708)] {
        assert!((dead_flush_centre_factor(r) - f).abs() < 5e-4, "{r}");
    }
    let t = [azimuth(-40.0, -5.5), azimuth(-40.0, 5.5)];
    let d = dead_flushing(&t, &[true, false]);
    assert!(d[1].is_empty());
    let z = d[0][0];
    assert_eq!(z.flushed, 1);
    assert!((z.sector.centre - deg(270.0)).abs() < 1e-12);
    assert!((z.sector.half_width - (0.35f64 * 3.0 / 11.0).atan()).abs() < 1e-12);
    let c = z.sector.centre;
    let w = z.sector.half_width;
    assert!((dead_flush_factor(&z, c) - z.centre_factor).abs() < 1e-12);
    for side in [-1.0, 1.0] {
        let edge = c + side * w;
        assert!((dead_flush_factor(&z, edge - side * 1e-9) - 1.0).abs() < 1e-6);
        assert_eq!(dead_flush_factor(&z, edge + side * 1e-6), 1.0);
        let mut last = z.centre_factor;
        for k in 1..=20 {
            let f = dead_flush_factor(&z, c + side * w * k as f64 / 20.0);
            assert!(f >= last - 1e-12 && f <= 1.0 + 1e-12);
            last = f;
        }
    }
    // ducted reach 4 D = 12 m: beyond it no loss
    let apart = [azimuth(-40.0, -6.5), azimuth(-40.0, 6.5)];
    assert!(dead_flushing(&apart, &[true, false])[0].is_empty());
}

fn psv_skeg() -> Skeg {
    Skeg { x: -36.0, y: 0.0 }
}

#[test]
fn skeg_forbidden_zone_2016() {
    let port = skeg_zone_2016(&azimuth(-40.0, -5.5), &psv_skeg());
    let stbd = skeg_zone_2016(&azimuth(-40.0, 5.5), &psv_skeg());
    let (Some(p), Some(s)) = (port, stbd) else {
        panic!("both azimuths have a zone: {port:?} {stbd:?}");
    };
    // DNV frame [111.20, 148.03] deg for the port azimuth -> ours [211.97, 248.80]
    let lo = (p.centre - p.half_width).to_degrees();
    let hi = (p.centre + p.half_width).to_degrees();
    assert!(
        (lo - 211.970).abs() < 1e-3 && (hi - 248.798).abs() < 1e-3,
        "{lo} {hi}"
    );
    assert!((s.centre - (2.0 * PI - p.centre)).abs() < 1e-12);
    assert!((s.half_width - p.half_width).abs() < 1e-12);
    // not applicable: tunnel, below the base line, far away
    let tun = PlacedThruster {
        tunnel: true,
        ..azimuth(-40.0, -5.5)
    };
    assert_eq!(skeg_zone_2016(&tun, &psv_skeg()), None);
    let low = PlacedThruster {
        z: -0.5,
        ..azimuth(-40.0, -5.5)
    };
    assert_eq!(skeg_zone_2016(&low, &psv_skeg()), None);
    assert_eq!(skeg_zone_2016(&azimuth(-70.0, -5.5), &psv_skeg()), None);
    // far forward of the skeg end: alpha_min > alpha_max
    assert_eq!(skeg_zone_2016(&azimuth(-50.0, -5.5), &psv_skeg()), None);
    // beside the skeg plane, forward of its end: the race to starboard hits it
    assert!(
        skeg_zone_2016(&azimuth(-20.0, -5.5), &psv_skeg()).is_some_and(|z| z.contains(deg(270.0)))
    );
}

#[test]
fn skeg_loss_factor_2021() {
    let port = skeg_loss_2021(&azimuth(-40.0, -5.5), &psv_skeg());
    let stbd = skeg_loss_2021(&azimuth(-40.0, 5.5), &psv_skeg());
    let (Some(p), Some(s)) = (port, stbd) else {
        panic!("both azimuths have a loss");
    };
    // DNV frame: 1 up to 111.2 deg, 0.565 at 140.86 deg, 1 from 180 deg -> ours mirrored
    let f = |a_dnv: f64| piecewise_factor(&p, deg(360.0 - a_dnv));
    assert!((f(111.2) - 1.0).abs() < 1e-3);
    assert_eq!(f(100.0), 1.0);
    assert!((f(140.86) - 0.565).abs() < 1e-3);
    assert_eq!(f(185.0), 1.0);
    assert!((f(180.0) - 1.0).abs() < 1e-9);
    assert!(f(125.0) < 1.0 && f(160.0) < 1.0);
    let bp: Vec<(f64, f64)> = p.iter().map(|b| (b.0.to_degrees(), b.1)).collect();
    assert!((p[0].0.to_degrees() - 180.0).abs() < 1e-9, "{bp:?}");
    assert!(
        (p[1].0.to_degrees() - (360.0 - 140.86)).abs() < 0.01,
        "{bp:?}"
    );
    assert!((p[2].0.to_degrees() - (360.0 - 111.20)).abs() < 0.01);
    // the starboard azimuth mirrors the port one
    for k in 0..=72 {
        let th = deg(5.0 * k as f64);
        let d = piecewise_factor(&s, th) - piecewise_factor(&p, 2.0 * PI - th);
        assert!(d.abs() < 1e-9, "{k}");
    }
    assert!((piecewise_factor(&s, deg(140.86)) - 0.565).abs() < 1e-3);
    // directly behind the skeg, tunnels: not applicable
    assert_eq!(skeg_loss_2021(&azimuth(-45.0, 0.0), &psv_skeg()), None);
    let tun = PlacedThruster {
        tunnel: true,
        ..azimuth(-40.0, -5.5)
    };
    assert_eq!(skeg_loss_2021(&tun, &psv_skeg()), None);
    assert_eq!(skeg_loss_2021(&azimuth(-70.0, -5.5), &psv_skeg()), None);
}

#[test]
fn piecewise_factor_wraps_past_two_pi() {
    let bp = [(deg(350.0), 1.0), (deg(360.0), 0.5), (deg(370.0), 1.0)];
    assert!((piecewise_factor(&bp, 0.0) - 0.5).abs() < 1e-12);
    assert!((piecewise_factor(&bp, deg(5.0)) - 0.75).abs() < 1e-12);
    assert!((piecewise_factor(&bp, deg(355.0)) - 0.75).abs() < 1e-12);
    assert_eq!(piecewise_factor(&bp, deg(20.0)), 1.0);
    assert_eq!(piecewise_factor(&[], 1.0), 1.0);
}
