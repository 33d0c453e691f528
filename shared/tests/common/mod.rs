//! Helpers of the model's integration tests (`shared/tests/*.rs`).

use dpcap_shared::{StaticOptions, Vessel, static_polar};

/// The built-in tug.
#[allow(dead_code)] // not every test file needs it
pub fn tug() -> Vessel {
    Vessel::builtin("tug-model").expect("the built-in tug loads")
}

/// The static limits of `vessel` in `directions_deg`, kn (each direction has one).
#[allow(dead_code)] // not every test file needs it
pub fn static_limits_kn(vessel: &Vessel, directions_deg: &[f64]) -> Vec<f64> {
    let options = StaticOptions {
        directions_deg: directions_deg.to_vec(),
        ..StaticOptions::default()
    };
    let polar = static_polar(vessel, &options).expect("the static polar");
    polar
        .limit_wind_kn
        .iter()
        .map(|l| l.expect("a limit"))
        .collect()
}

/// The adaptive dynamic limits (kn) of `vessel` in `directions_deg`, searched from `starts_kn`
/// (the static limits) with one seed and 600 s cases at step `dt_s`, to 0.01 kn.
#[allow(dead_code)] // not every test file needs it
pub fn adaptive_limits_at_step(
    vessel: &Vessel,
    directions_deg: &[f64],
    starts_kn: &[f64],
    dt_s: f64,
) -> Vec<dpcap_shared::capability::dynamic_capability::AdaptiveLimit> {
    let settings = dpcap_shared::capability::dynamic_capability::CaseSettings {
        dt_s,
        ..Default::default()
    };
    dpcap_shared::work::parallel::adaptive_limits(
        vessel,
        &settings,
        directions_deg,
        starts_kn,
        0.01,
        1,
        &|_| {},
    )
    .expect("the adaptive limits")
}

/// A twin-screw vessel: psv-80's hull and switchboards with two open shaft lines aft (NACA
/// rudders behind them, or none) in place of the azimuths, and its two bow tunnels.
#[allow(dead_code)] // not every test file needs it
pub fn twin_screw(rudders: bool) -> Vessel {
    let text = Vessel::builtin_source("psv-80").unwrap();
    let start = text.find("[[thrusters]]").unwrap();
    let power = text.find("[power]").unwrap();
    let mut out = text[..start].to_string();
    for (name, y, board) in [("PS", -4.0, "SWBD 1"), ("SB", 4.0, "SWBD 2")] {
        out.push_str(&format!(
            "[[thrusters]]\nname = \"{name}\"\nkind = \"shaft_line\"\ntype = \"shaft_line\"\npitch = \"fpp\"\nx = -38.0\ny = {y}\nz = 2.0\ndiameter = 3.2\npower_kw = 2000.0\nswitchboards = [\"{board}\"]\n"
        ));
        if rudders {
            out.push_str(
                "rudder = { profile = \"naca_goettingen\", area = 8.0, max_angle_deg = 35.0 }\n",
            );
        }
    }
    // the two tunnels as psv-80 has them
    let tunnels = text[start..power]
        .split("[[thrusters]]")
        .filter(|t| t.contains("kind = \"tunnel\""))
        .map(|t| format!("[[thrusters]]{t}"))
        .collect::<String>();
    out.push_str(&tunnels);
    out.push_str(&text[power..]);
    Vessel::from_toml_str(&out).expect("the twin-screw vessel validates")
}

/// psv-80 with its second tunnel made the twin of the first: symmetric about the centre line
/// (its tunnels differ in position and inlet otherwise).
#[allow(dead_code)] // not every test file needs it
pub fn symmetric_psv() -> Vessel {
    let mut v = Vessel::builtin("psv-80").expect("psv-80 loads");
    let bt1 = v.thrusters[2].clone();
    let bt2 = &mut v.thrusters[3];
    bt2.x = bt1.x;
    bt2.inlet = bt1.inlet;
    v
}

/// MET Norway's NORA3 year beside the repository (`../shared/data/metocean/`, or
/// `$DPCAP_METOCEAN_DIR`); `None` (with a notice) where it is absent, a failure where
/// `DPCAP_METOCEAN=required` says it must be there.
#[allow(dead_code)] // not every test file needs it
pub fn nora3_year() -> Option<Vec<u8>> {
    let dir = std::env::var_os("DPCAP_METOCEAN_DIR").map_or_else(
        || std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data/metocean"),
        std::path::PathBuf::from,
    );
    let path = dir.join("nora3-southern-north-sea-2000-hourly.csv");
    match std::fs::read(&path) {
        Ok(bytes) => Some(bytes),
        Err(e) if std::env::var("DPCAP_METOCEAN").as_deref() == Ok("required") => {
            panic!("{}: {e}", path.display())
        }
        Err(e) => {
            eprintln!("NOT RUN: no NORA3 year at {} ({e})", path.display());
            None
        }
    }
}
