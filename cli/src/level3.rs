//! `dpcap level3`: the DNV-ST-0111 Level 3 capability of a vessel on all cores, printed as the
//! Level3Report JSON (the fields of `dpcap level1`'s plus `statistics`), a CSV per direction or
//! a text table; the DP-number and limiting-wind polars beside Level 1's as SVG files.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, anyhow};
use clap::Args;
use dpcap_shared::capability::level3::{Level3Options, Level3Report, MIN_SEEDS};
use dpcap_shared::work::ranges::parse_list;
use indicatif::{ProgressBar, ProgressStyle};

use crate::level1::write;
use crate::output::Format;
use crate::vessels::load_vessel;

/// The flags of `dpcap level3`.
#[derive(Args, Debug)]
pub struct Level3Args {
    /// Built-in vessel name or vessel file (TOML, or JSON by extension).
    #[arg(long)]
    vessel: String,
    /// Directions the environment comes from, deg (clockwise from the bow).
    #[arg(long, default_value = "0:350:10")]
    directions: String,
    /// Also lose each redundancy group during the run (failure transients, worst case, C and D).
    #[arg(long)]
    failures: bool,
    #[command(flatten)]
    run: Level3RunArgs,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Directory for level3_dp_number.svg and level3_limit_wind.svg.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write a self-contained HTML report to this file.
    #[arg(long)]
    report: Option<PathBuf>,
}

/// How each Level 3 run is simulated: `dpcap level3`'s flags and `dpcap study --objective
/// level3`'s (the directions and --failures are each command's own).
#[derive(Args, Debug)]
pub struct Level3RunArgs {
    /// Realisations per wind speed (DNV-ST-0111: at least 3; the worst decides).
    #[arg(long, default_value_t = MIN_SEEDS)]
    seeds: u64,
    /// Simulated time per case, s (default 3 h, Froude-scaled at model scale).
    #[arg(long)]
    duration: Option<f64>,
    /// Integration step, s (default 0.2 s at full scale, Froude-scaled).
    #[arg(long)]
    dt: Option<f64>,
    /// When a redundancy group is lost in a failure run, s (default 600 s at full scale).
    #[arg(long)]
    failure_at: Option<f64>,
    /// Constant wind and mean wave drift only (no gust or slow-drift spectra): the quasi-static
    /// comparison with Level 1.
    #[arg(long)]
    no_spectra: bool,
    /// Position measurement noise, standard deviation on x and y, m (seeded per case).
    #[arg(long, default_value_t = 0.0)]
    position_noise: f64,
    /// Heading measurement noise, standard deviation, deg.
    #[arg(long, default_value_t = 0.0)]
    heading_noise: f64,
    /// Delay of the position and heading measurements, s.
    #[arg(long, default_value_t = 0.0)]
    sensor_delay: f64,
}

impl Level3Args {
    fn options(&self, vessel: &dpcap_shared::Vessel) -> Result<Level3Options> {
        self.run.options(vessel, &self.directions, self.failures)
    }
}

impl Level3RunArgs {
    /// The study the flags describe in `directions` (FROM:TO:STEP or a list) with or without
    /// `failures`, checked by `Level3Options::validate` at the vessel's scale (each error under
    /// its flag).
    pub fn options(
        &self,
        vessel: &dpcap_shared::Vessel,
        directions: &str,
        failures: bool,
    ) -> Result<Level3Options> {
        let directions_deg = parse_list(directions).map_err(|e| anyhow!("--directions: {e}"))?;
        let sensors = [self.position_noise, self.heading_noise, self.sensor_delay]
            .iter()
            .any(|&v| v != 0.0)
            .then_some(dpcap_shared::control::sensors::SensorSpec {
                position_noise_m: self.position_noise,
                heading_noise_deg: self.heading_noise,
                delay_s: self.sensor_delay,
            });
        let options = Level3Options {
            directions_deg,
            seeds: self.seeds,
            duration_s: self.duration,
            dt_s: self.dt,
            failures,
            failure_at_s: self.failure_at,
            gusts: !self.no_spectra,
            slow_drift: !self.no_spectra,
            sensors,
            ..Level3Options::default()
        };
        options.validate(vessel).map_err(|errors| {
            let lines: Vec<String> = errors
                .0
                .iter()
                .map(|e| format!("{}: {}", flag_of(&e.field), e.reason))
                .collect();
            anyhow!("{}", lines.join("\n"))
        })?;
        Ok(options)
    }
}

/// The flag that sets a `Level3Options` field (the field's own name where no flag does).
fn flag_of(field: &str) -> &str {
    match field {
        "directions_deg" => "--directions",
        "seeds" => "--seeds",
        "duration_s" => "--duration",
        "dt_s" => "--dt",
        "failure_at_s" => "--failure-at",
        "sensors.position_noise_m" => "--position-noise",
        "sensors.heading_noise_deg" => "--heading-noise",
        "sensors.delay_s" => "--sensor-delay",
        other => other,
    }
}

/// `dpcap level3`: checks the flags, runs the study on all cores, prints and plots.
pub fn command(args: Level3Args, out: &mut String) -> Result<ExitCode> {
    let vessel = load_vessel(&args.vessel)?;
    vessel
        .time_domain()
        .map_err(|e| anyhow!("vessel '{}' cannot be simulated: {e}", vessel.name))?;
    let options = args.options(&vessel)?;
    let bar = ProgressBar::new_spinner();
    if let Ok(style) = ProgressStyle::with_template("{elapsed_precise} {spinner} {pos} runs {msg}")
    {
        bar.set_style(style);
    }
    let report = dpcap_shared::work::parallel::level3(&vessel, &options, &|_| bar.inc(1))?;
    bar.finish_and_clear();
    match args.format {
        Format::Json => writeln!(out, "{}", serde_json::to_string_pretty(&report)?)?,
        Format::Csv => out.push_str(&report.to_csv()),
        Format::Table => out.push_str(&table(&report)),
    }
    let level1 = (args.plot.is_some() || args.report.is_some())
        .then(|| level1_beside(&vessel, &options.directions_deg))
        .flatten();
    if let Some(dir) = &args.plot {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        write(
            &dir.join("level3_dp_number.svg"),
            &polar_svg(&report, level1.as_ref(), true),
        )?;
        write(
            &dir.join("level3_limit_wind.svg"),
            &polar_svg(&report, level1.as_ref(), false),
        )?;
    }
    if let Some(path) = &args.report {
        write(path, &html(&report, level1.as_ref()))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Level 1 at the same directions, to draw beside Level 3 (none without Level 1 data).
fn level1_beside(
    vessel: &dpcap_shared::Vessel,
    directions_deg: &[f64],
) -> Option<dpcap_shared::capability::level1::capability::Level1Report> {
    let options = dpcap_shared::capability::level1::capability::Level1Options {
        directions_deg: directions_deg.to_vec(),
        ..Default::default()
    };
    dpcap_shared::work::parallel::level1(vessel, &options).ok()
}

/// The notation, then per direction the numbers and limiting winds.
pub fn table(r: &Level3Report) -> String {
    let mut s = format!(
        "{}: {}  ({} runs, {:.0} h simulated)\n",
        r.vessel,
        r.notation,
        r.runs,
        r.simulated_s / 3600.0
    );
    let failures = r.failures.as_deref().unwrap_or(&[]);
    let _ = write!(s, "{:>8} {:>14}", "dir deg", "intact");
    for f in failures {
        let _ = write!(s, " {:>14}", f.group);
    }
    if r.worst_case.is_some() {
        let _ = write!(s, " {:>14}", "worst");
    }
    s.push('\n');
    let cell = |n: u8, w: f64| format!("{n:>2} {w:>7.2} m/s");
    for (k, d) in r.directions_deg.iter().enumerate() {
        let _ = write!(
            s,
            "{d:>8} {:>14}",
            cell(r.intact.dp_number[k], r.intact.limit_wind_mps[k])
        );
        for f in failures {
            let _ = write!(s, " {:>14}", cell(f.dp_number[k], f.limit_wind_mps[k]));
        }
        if let Some(w) = &r.worst_case {
            let _ = write!(s, " {:>14}", cell(w.dp_number[k], w.limit_wind_mps[k]));
        }
        s.push('\n');
    }
    s
}

/// A polar of Level 3 (solid) beside Level 1 (dashed): DP numbers or limiting winds.
pub fn polar_svg(
    r: &Level3Report,
    level1: Option<&dpcap_shared::capability::level1::capability::Level1Report>,
    numbers: bool,
) -> String {
    // (label, numbers, winds, dashed): Level 3 solid, Level 1 dashed; intact, then worst case
    let worst = r.worst_case.as_ref();
    let level1_worst = level1.and_then(|l| l.worst_case.as_ref());
    let cases = [
        Some((
            "Level 3 intact",
            &r.intact.dp_number,
            &r.intact.limit_wind_mps,
            false,
        )),
        worst.map(|w| ("Level 3 worst case", &w.dp_number, &w.limit_wind_mps, false)),
        level1.map(|l| {
            (
                "Level 1 intact",
                &l.intact.dp_number,
                &l.intact.limit_wind_mps,
                true,
            )
        }),
        level1_worst.map(|w| ("Level 1 worst case", &w.dp_number, &w.limit_wind_mps, true)),
    ];
    let curves: Vec<(String, Vec<f64>, bool)> = cases
        .into_iter()
        .flatten()
        .map(|(label, dp, wind, dashed)| {
            let values = if numbers {
                dp.iter().map(|&n| f64::from(n)).collect()
            } else {
                wind.clone()
            };
            (label.to_string(), values, dashed)
        })
        .collect();
    let title = if numbers {
        "DP number"
    } else {
        "limiting wind (m/s)"
    };
    dpcap_shared::capability::level1::report::polar_curves_svg(
        &format!("{}: {} {title}", r.vessel, r.notation),
        &r.directions_deg,
        &curves,
        numbers,
    )
}

/// One self-contained HTML page: the notation, both polars and the per-direction table with
/// the statistics at the limit.
pub fn html(
    r: &Level3Report,
    level1: Option<&dpcap_shared::capability::level1::capability::Level1Report>,
) -> String {
    let esc = |t: &str| {
        t.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
    };
    let mut rows = String::new();
    let stats = r.statistics.get("intact");
    for (k, d) in r.directions_deg.iter().enumerate() {
        let st = stats.and_then(|s| s[k]);
        let f = |v: Option<f64>| v.map_or("&ndash;".to_string(), |v| format!("{v:.2}"));
        let _ = write!(
            rows,
            "<tr><td>{d}</td><td>{}</td><td>{:.2}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            r.intact.dp_number[k],
            r.intact.limit_wind_mps[k],
            f(st.map(|s| s.position_m.mean)),
            f(st.map(|s| s.position_m.std)),
            f(st.map(|s| s.position_m.max)),
            f(st.map(|s| s.heading_deg.mean)),
            f(st.map(|s| s.heading_deg.std)),
        );
    }
    format!(
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>{name} DNV-ST-0111 Level 3</title>\
<style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:2px 6px;text-align:right}}</style></head><body>\
<h1>{name}: {notation}</h1><p>DNV-ST-0111 Level 3: {runs} runs of {hours:.1} h simulated each at most; position within {pos} m and heading within 3 deg of the set-point, the worst of {seeds} realisations per wind.</p>\
{p1}{p2}<h2>Per direction, intact, at the limiting wind (worst realisation)</h2>\
<table><tr><th>from (deg)</th><th>DP number</th><th>limit wind (m/s)</th><th>position mean (m)</th><th>position std (m)</th><th>position max (m)</th><th>heading mean (deg)</th><th>heading std (deg)</th></tr>{rows}</table></body></html>\n",
        name = esc(&r.vessel),
        notation = esc(&r.notation),
        runs = r.runs,
        hours = r
            .options
            .duration_s
            .unwrap_or(dpcap_shared::capability::level3::DURATION_S / r.froude_scale.sqrt())
            / 3600.0,
        pos = dpcap_shared::capability::level3::POSITION_LIMIT_M / r.froude_scale,
        seeds = r.options.seeds,
        p1 = polar_svg(r, level1, true),
        p2 = polar_svg(r, level1, false),
    )
}
