//! `dpcap level1`: the DNV-ST-0111 Level 1 capability of a vessel (DP capability-L1(A, B, C, D)),
//! printed as the Level1Report JSON, a CSV per direction or a text table; the two polars as SVG
//! files and the self-contained HTML report (both drawn by `dpcap_shared::capability::level1::report`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, anyhow};
use clap::Args;
use dpcap_shared::capability::level1::capability::{Level1Error, Level1Options, Level1Report};
use dpcap_shared::capability::level1::report;
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::ranges::parse_list;

use crate::output::Format;
use crate::vessels::load_vessel;

/// The flags of `dpcap level1`.
#[derive(Args, Debug)]
pub struct Level1Args {
    /// Built-in vessel name or vessel file (TOML, or JSON by extension).
    #[arg(long)]
    vessel: String,
    /// Edition of DNV-ST-0111 where the texts differ: 2021 or 2016.
    #[arg(long, default_value = "2021")]
    edition: String,
    /// Directions the environment comes from, deg (clockwise from the bow): FROM:TO:STEP or a
    /// comma list.
    #[arg(long, default_value = "0:350:10")]
    directions: String,
    /// The factor on the environmental loads: the standard's dynamic allowance 1.25; 1 compares
    /// with `dpcap level3 --no-spectra` (not a DP capability statement then).
    #[arg(long, default_value_t = dpcap_shared::environment::level1_loads::DYNAMIC_FACTOR)]
    dynamic_factor: f64,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Directory for level1_dp_number.svg and level1_limit_wind.svg.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write the self-contained HTML report (the standard's Appendix A) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
}

/// `dpcap level1`: checks the flags, computes, prints, plots and writes the report.
pub fn command(args: Level1Args, out: &mut String) -> Result<ExitCode> {
    let edition: Edition = args
        .edition
        .parse()
        .map_err(|e| anyhow!("--edition: {e}"))?;
    let directions_deg = parse_list(&args.directions).map_err(|e| anyhow!("--directions: {e}"))?;
    let vessel = load_vessel(&args.vessel)?;
    let options = Level1Options {
        edition,
        directions_deg,
        dynamic_factor: args.dynamic_factor,
    };
    // directions on all cores: the same report as in order (shared/tests/level1.rs)
    let r = dpcap_shared::work::parallel::level1(&vessel, &options)
        .map_err(|e| level1_error(&vessel.name, e))?;
    match args.format {
        Format::Json => writeln!(out, "{}", serde_json::to_string_pretty(&r)?)?,
        Format::Csv => out.push_str(&csv(&r)),
        Format::Table => out.push_str(&table(&r)),
    }
    if let Some(dir) = &args.plot {
        plots(&r, dir)?;
    }
    if let Some(path) = &args.report {
        write(path, &report::html(&r))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The model's error in the command line's words: each missing field on its own line, the
/// directions under their flag.
fn level1_error(vessel: &str, e: Level1Error) -> anyhow::Error {
    match e {
        Level1Error::Missing(errors) => {
            let lines: Vec<String> = errors.0.iter().map(|f| format!("  {f}")).collect();
            anyhow!(
                "vessel '{vessel}' lacks the Level 1 data:\n{}",
                lines.join("\n")
            )
        }
        Level1Error::Directions(reason) => anyhow!("--directions: {reason}"),
        Level1Error::DynamicFactor(reason) => anyhow!("--dynamic-factor: {reason}"),
        other => anyhow!(other),
    }
}

pub(crate) fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

fn plots(r: &Level1Report, dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    write(&dir.join("level1_dp_number.svg"), &report::dp_number_svg(r))?;
    write(
        &dir.join("level1_limit_wind.svg"),
        &report::limit_wind_svg(r),
    )
}

pub(crate) use dpcap_shared::capability::static_capability::csv_field as field;

/// One row per direction: intact, each group, the worst case and what binds intact.
pub fn csv(r: &Level1Report) -> String {
    let mut header = vec![
        "direction_deg".to_string(),
        "intact_dp_number".into(),
        "intact_limit_wind_mps".into(),
    ];
    for f in &r.failures {
        header.push(field(&format!("{}_dp_number", f.group)));
        header.push(field(&format!("{}_limit_wind_mps", f.group)));
    }
    header.extend(
        [
            "worst_dp_number",
            "worst_limit_wind_mps",
            "worst_group",
            "binding_intact",
        ]
        .map(String::from),
    );
    let mut s = header.join(",") + "\n";
    for (k, d) in r.directions_deg.iter().enumerate() {
        let mut row = vec![
            d.to_string(),
            number(&r.intact.dp_number, k),
            wind(&r.intact.limit_wind_mps, k),
        ];
        for f in &r.failures {
            row.push(number(&f.dp_number, k));
            row.push(wind(&f.limit_wind_mps, k));
        }
        match &r.worst_case {
            Some(w) => {
                row.push(number(&w.dp_number, k));
                row.push(wind(&w.limit_wind_mps, k));
                row.push(field(w.group.get(k).map_or("", String::as_str)));
            }
            None => row.extend([String::new(), String::new(), String::new()]),
        }
        row.push(field(&binding(r, k, None)));
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}

fn number(numbers: &[u8], k: usize) -> String {
    numbers.get(k).map_or(String::new(), u8::to_string)
}

fn wind(winds: &[f64], k: usize) -> String {
    winds.get(k).map_or(String::new(), |w| format!("{w:.4}"))
}

/// What binds in direction `k`: intact (`group` None) or with that group lost; "; "-separated.
fn binding(r: &Level1Report, k: usize, group: Option<&str>) -> String {
    let details = match group {
        None => Some(&r.intact.details),
        Some(g) => r.failures.iter().find(|f| f.group == g).map(|f| &f.details),
    };
    details
        .and_then(|d| d.get(k))
        .map_or(String::new(), |d| d.binding.join("; "))
}

/// The notation, the thrusters (T_nom, forbidden sectors) and the per-direction table.
pub fn table(r: &Level1Report) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "DNV-ST-0111 Level 1 capability of {} (edition {})",
        r.vessel,
        r.edition.as_str()
    );
    let _ = writeln!(s, "{}", r.notation);
    if !r.simulatable {
        let _ = writeln!(
            s,
            "(no time-domain data: Level 1 only, cannot be simulated)"
        );
    }
    s.push('\n');
    s.push_str(&table_body(r));
    s
}

/// The thrusters and the per-direction table.
pub fn table_body(r: &Level1Report) -> String {
    let mut s = String::new();
    thruster_table(&mut s, r);
    s.push('\n');
    direction_table(&mut s, r);
    s
}

fn thruster_table(s: &mut String, r: &Level1Report) {
    let (unit, factor) = if r.thrusters.iter().any(|t| t.nominal_thrust_n >= 1000.0) {
        ("kN", 1e-3)
    } else {
        ("N", 1.0)
    };
    let width = name_width(r.thrusters.iter().map(|t| t.name.as_str()), "thruster");
    let _ = writeln!(
        s,
        "{:<width$}  {:>12}  {:>12}  forbidden sectors deg",
        "thruster",
        format!("T_nom {unit}"),
        format!("T_eff {unit}"),
    );
    for t in &r.thrusters {
        let sectors = if t.forbidden_sectors_deg.is_empty() {
            "none".to_string()
        } else {
            t.forbidden_sectors_deg
                .iter()
                .map(|[a, b]| format!("[{a:.1}, {b:.1}]"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let _ = writeln!(
            s,
            "{:<width$}  {:>12.3}  {:>12.3}  {sectors}",
            t.name,
            t.nominal_thrust_n * factor,
            t.effective_thrust_n * factor,
        );
    }
}

fn name_width<'a>(names: impl Iterator<Item = &'a str>, header: &str) -> usize {
    names.map(str::len).chain([header.len()]).max().unwrap_or(8)
}

fn direction_table(s: &mut String, r: &Level1Report) {
    let groups: Vec<&str> = r.failures.iter().map(|f| f.group.as_str()).collect();
    let gw: Vec<usize> = groups.iter().map(|g| g.len().max(6)).collect();
    let worst_w = name_width(
        r.worst_case
            .iter()
            .flat_map(|w| w.group.iter().map(String::as_str)),
        "group",
    );
    let mut head = format!("{:>8}  {:>6}  {:>8}", "from deg", "intact", "wind m/s");
    for (g, w) in groups.iter().zip(&gw) {
        let _ = write!(head, "  {g:>w$}");
    }
    if r.worst_case.is_some() {
        let _ = write!(
            head,
            "  {:>5}  {:>8}  {:<worst_w$}",
            "worst", "wind m/s", "group"
        );
    }
    head.push_str("  binding intact");
    if r.worst_case.is_some() {
        head.push_str(" | worst case");
    }
    let _ = writeln!(s, "{}", head.trim_end());
    for (k, d) in r.directions_deg.iter().enumerate() {
        let mut line = format!(
            "{:>8}  {:>6}  {:>8.2}",
            d,
            number(&r.intact.dp_number, k),
            r.intact.limit_wind_mps.get(k).copied().unwrap_or(f64::NAN)
        );
        for (f, w) in r.failures.iter().zip(&gw) {
            let _ = write!(line, "  {:>w$}", number(&f.dp_number, k));
        }
        let mut binding_text = or_dash(binding(r, k, None));
        if let Some(wc) = &r.worst_case {
            let group = wc.group.get(k).map_or("", String::as_str);
            let _ = write!(
                line,
                "  {:>5}  {:>8.2}  {:<worst_w$}",
                number(&wc.dp_number, k),
                wc.limit_wind_mps.get(k).copied().unwrap_or(f64::NAN),
                group
            );
            binding_text = format!("{binding_text} | {}", or_dash(binding(r, k, Some(group))));
        }
        let _ = writeln!(s, "{line}  {binding_text}");
    }
}

fn or_dash(text: String) -> String {
    if text.is_empty() { "-".into() } else { text }
}
