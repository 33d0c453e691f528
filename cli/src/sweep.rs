//! `dpcap sweep`: the static polar beside the dynamic one from a grid (or an adaptive search) of
//! station-keeping runs on all cores.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use anyhow::{Result, anyhow};
use clap::{Args, ValueEnum};
use dpcap_shared::base::validation::ValidationErrors;
use dpcap_shared::capability::dynamic_capability::{CapabilityPolar, CaseResult, CaseSettings};
use dpcap_shared::simulation::scenario::{Criteria, ThrusterStart};
use dpcap_shared::vessel::Vessel;
use dpcap_shared::work::parallel::{adaptive_limits, run_cases};
use dpcap_shared::work::ranges::parse_list;
use dpcap_shared::work::sweep::{SweepSpec, adaptive_starts};
use dpcap_shared::{StaticOptions, StaticPolar, static_polar};
use indicatif::{ProgressBar, ProgressStyle};
use plotters::style::RGBColor;
use serde::Serialize;

use crate::output::Format;
use crate::plot::{PolarTrace, polar_svg};
use crate::vessels::load_vessel;

/// The flags of a sweep that `dpcap sweep` runs and `dpcap submit` sends.
#[derive(Args, Debug)]
pub struct SweepFlags {
    /// Mean wind speeds, kn: FROM:TO:STEP or a comma list.
    #[arg(long, default_value = "6:15:1")]
    speeds: String,
    /// Directions the wind comes from, deg.
    #[arg(long, default_value = "0:180:10")]
    directions: String,
    /// Length of each run, s.
    #[arg(long, default_value_t = 600.0)]
    pub duration: f64,
    /// Instead of the grid: adaptive search per direction to this resolution, kn (0.1 when
    /// given without a value).
    #[arg(long, num_args = 0..=1, default_missing_value = "0.1")]
    pub adaptive: Option<f64>,
    /// Gust seeds per case (the worst is taken).
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
}

impl SweepFlags {
    /// The wind speeds (none when adaptive: the search chooses them) and the directions.
    pub fn lists(&self) -> Result<(Vec<f64>, Vec<f64>)> {
        let speeds_kn = match self.adaptive {
            Some(_) => vec![],
            None => parse_list(&self.speeds).map_err(|e| anyhow!("--speeds: {e}"))?,
        };
        let directions_deg =
            parse_list(&self.directions).map_err(|e| anyhow!("--directions: {e}"))?;
        Ok((speeds_kn, directions_deg))
    }
}

/// The flags of `dpcap sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[arg(long, default_value = "tug-model")]
    vessel: String,
    #[command(flatten)]
    sweep: SweepFlags,
    /// Integration step, s.
    #[arg(long, default_value_t = dpcap_shared::simulation::scenario::DEFAULT_DT_S)]
    dt: f64,
    /// Thrusters at rest when the wind sets in (the paper), or already balancing it.
    #[arg(long, value_enum, default_value_t = Start::Idle)]
    start: Start,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Also write the static and dynamic polars as an SVG plot.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Failure criterion: largest midship distance from the setpoint, in Loa.
    #[arg(long, default_value_t = 0.7)]
    max_position_error_loa: f64,
    /// Failure criterion: largest |heading error|, deg.
    #[arg(long, default_value_t = 15.0)]
    max_heading_error_deg: f64,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum Start {
    Idle,
    Balanced,
}

/// `dpcap sweep`: validates the flags, runs the sweep, prints (and plots) it.
pub fn command(args: SweepArgs, out: &mut String) -> Result<ExitCode> {
    let spec = sweep_spec(&args)?;
    spec.validate().map_err(with_sweep_flags)?;
    let vessel = load_vessel(&args.vessel)?;
    if let Some(n) = args.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build_global()
            .map_err(|e| anyhow!("--threads: {e}"))?;
    }
    let output = run(&vessel, &spec)?;
    print_sweep(out, &output, args.format)?;
    if let Some(path) = &args.plot {
        plot(&output, path)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The sweep the flags ask for, not yet validated.
fn sweep_spec(args: &SweepArgs) -> Result<SweepSpec> {
    let (speeds_kn, directions_deg) = args.sweep.lists()?;
    let settings = CaseSettings {
        duration_s: args.sweep.duration,
        dt_s: args.dt,
        criteria: Criteria {
            max_position_error_loa: args.max_position_error_loa,
            max_heading_error_deg: args.max_heading_error_deg,
            stop_on_failure: true,
        },
        start: match args.start {
            Start::Idle => ThrusterStart::Idle,
            Start::Balanced => ThrusterStart::Balanced,
        },
        failure: None,
    };
    Ok(SweepSpec {
        speeds_kn,
        directions_deg,
        settings,
        adaptive_kn: args.sweep.adaptive,
        seeds: args.sweep.seeds,
    })
}

/// The `dpcap sweep` flag of each field `SweepSpec::validate` names.
const SWEEP_FLAGS: [(&str, &str); 8] = [
    ("speeds_kn", "--speeds"),
    ("directions_deg", "--directions"),
    ("duration_s", "--duration"),
    ("dt_s", "--dt"),
    ("seeds", "--seeds"),
    ("adaptive", "--adaptive"),
    (
        "criteria.max_position_error_loa",
        "--max-position-error-loa",
    ),
    ("criteria.max_heading_error_deg", "--max-heading-error-deg"),
];

/// The validation errors of a sweep, each naming the flag to change.
fn with_sweep_flags(errors: ValidationErrors) -> anyhow::Error {
    let lines: Vec<String> = errors
        .0
        .iter()
        .map(|e| {
            let flag = SWEEP_FLAGS
                .iter()
                .find(|(field, _)| *field == e.field)
                .map_or(e.field.as_str(), |(_, flag)| flag);
            format!("{flag}: {}", e.reason)
        })
        .collect();
    anyhow!(lines.join("\n"))
}

/// What `dpcap sweep --format json` prints: the polar, every case, and what it cost.
#[derive(Debug, Serialize)]
pub struct SweepOutput {
    pub vessel: String,
    #[serde(flatten)]
    pub polar: CapabilityPolar,
    pub cases: Vec<CaseResult>,
    /// Ship time simulated over all cases, s.
    pub simulated_s: f64,
    /// Wall-clock time of the sweep, s.
    pub wall_s: f64,
}

fn progress(total: Option<u64>) -> ProgressBar {
    let bar = match total {
        Some(n) => ProgressBar::new(n),
        None => ProgressBar::new_spinner(),
    };
    let template = if total.is_some() {
        "{elapsed_precise} [{bar:40}] {pos}/{len} cases {msg}"
    } else {
        "{elapsed_precise} {spinner} {pos} cases {msg}"
    };
    if let Ok(style) = ProgressStyle::with_template(template) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// Runs a validated sweep on all cores, beside the static polar of its directions.
pub fn run(vessel: &Vessel, spec: &SweepSpec) -> Result<SweepOutput> {
    let started = Instant::now();
    let statics = static_polar(
        vessel,
        &StaticOptions {
            directions_deg: spec.directions_deg.clone(),
            ..StaticOptions::default()
        },
    )?;
    let (polar, cases) = match spec.adaptive_kn {
        None => run_grid(vessel, spec, &statics)?,
        Some(resolution_kn) => run_adaptive(vessel, spec, &statics, resolution_kn)?,
    };
    Ok(SweepOutput {
        vessel: vessel.name.clone(),
        polar,
        simulated_s: cases.iter().map(|r| r.simulated_s).sum(),
        cases,
        wall_s: started.elapsed().as_secs_f64(),
    })
}

fn run_grid(
    vessel: &Vessel,
    spec: &SweepSpec,
    statics: &StaticPolar,
) -> Result<(CapabilityPolar, Vec<CaseResult>)> {
    let cases = spec.cases();
    let bar = progress(Some(cases.len() as u64));
    let failures = AtomicUsize::new(0);
    let done = |r: &CaseResult| {
        if !r.passed {
            let failed = failures.fetch_add(1, Ordering::Relaxed) + 1;
            bar.set_message(format!("{failed} failed"));
        }
        bar.inc(1);
    };
    let results = run_cases(vessel, &spec.settings, &cases, &done)?;
    bar.finish();
    let polar = CapabilityPolar::grid(statics, &spec.speeds_kn, &results);
    Ok((polar, results))
}

fn run_adaptive(
    vessel: &Vessel,
    spec: &SweepSpec,
    statics: &StaticPolar,
    resolution_kn: f64,
) -> Result<(CapabilityPolar, Vec<CaseResult>)> {
    // the probes are not known in advance: a spinner counting cases
    let bar = progress(None);
    let done = |_: &CaseResult| bar.inc(1);
    let found = adaptive_limits(
        vessel,
        &spec.settings,
        &spec.directions_deg,
        &adaptive_starts(&statics.limit_wind_kn),
        resolution_kn,
        spec.seeds,
        &done,
    )?;
    bar.finish();
    let results = found.iter().flat_map(|a| a.cases.clone()).collect();
    Ok((CapabilityPolar::adaptive(statics, &found), results))
}

/// Mirrors a 0-180 deg polar of a port-starboard symmetric vessel to the full circle.
fn mirrored(directions: &[f64], values: &[Option<f64>]) -> Vec<(f64, f64)> {
    let mut points: Vec<(f64, f64)> = directions
        .iter()
        .zip(values)
        .map(|(&d, v)| (d, v.unwrap_or(0.0)))
        .collect();
    let covers_half = directions.iter().all(|d| (0.0..=180.0).contains(d))
        && directions.last().is_some_and(|&d| d >= 170.0);
    if covers_half {
        let back: Vec<(f64, f64)> = points
            .iter()
            .rev()
            .filter(|p| p.0 > 0.0 && p.0 < 180.0)
            .map(|&(d, v)| (360.0 - d, v))
            .collect();
        points.extend(back);
    }
    points
}

/// The paper's Figure 8: static and dynamic polars overlaid.
pub fn plot(output: &SweepOutput, path: &Path) -> Result<()> {
    let polar = &output.polar;
    let d = &polar.directions_deg;
    let half = d.iter().all(|x| (0.0..=180.0).contains(x));
    let note = if half { ", 0-180 deg mirrored" } else { "" };
    let traces = [
        PolarTrace {
            label: "static",
            color: RGBColor(31, 119, 180),
            points: mirrored(d, &polar.static_limit_kn),
        },
        PolarTrace {
            label: "dynamic",
            color: RGBColor(255, 127, 14),
            points: mirrored(d, &polar.dynamic_limit_kn),
        },
    ];
    let title = format!(
        "Static and dynamic DP capability, {} (wind from, kn{note})",
        output.vessel
    );
    polar_svg(path, &title, "kn", &traces)
}

/// What `dpcap sweep` prints: the JSON document, the polar as CSV, or a table.
pub fn print_sweep(out: &mut String, s: &SweepOutput, format: Format) -> Result<()> {
    let cell = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.2}"));
    let polar = &s.polar;
    match format {
        Format::Json => writeln!(out, "{}", serde_json::to_string_pretty(s)?)?,
        Format::Csv => {
            writeln!(out, "direction_deg,static_limit_kn,dynamic_limit_kn")?;
            for i in 0..polar.directions_deg.len() {
                writeln!(
                    out,
                    "{},{},{}",
                    polar.directions_deg[i],
                    cell(polar.static_limit_kn[i]),
                    cell(polar.dynamic_limit_kn[i])
                )?;
            }
        }
        Format::Table => {
            writeln!(
                out,
                "DP capability of {}: {} cases, {:.0} s simulated in {:.1} s",
                s.vessel,
                s.cases.len(),
                s.simulated_s,
                s.wall_s
            )?;
            writeln!(
                out,
                "{:>10} {:>12} {:>13}",
                "from deg", "static kn", "dynamic kn"
            )?;
            for i in 0..polar.directions_deg.len() {
                writeln!(
                    out,
                    "{:>10} {:>12} {:>13}",
                    polar.directions_deg[i],
                    cell(polar.static_limit_kn[i]),
                    cell(polar.dynamic_limit_kn[i])
                )?;
            }
        }
    }
    Ok(())
}
