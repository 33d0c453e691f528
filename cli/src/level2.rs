//! `dpcap level2`: DNV-ST-0111 Level 2 (DP capability-L2(A, B, C, D)) with the vessel's own load
//! coefficients, Level 1 beside it and the loads of both at Level 1's B and D numbers; or, with
//! `--tabulate-level1`, Level 1's formulas for the vessel written as a Level 2 coefficient table
//! (the `[level2]` section of a vessel file, to start from or to check against).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, anyhow};
use clap::Args;
use dpcap_shared::capability::level1::capability::{Level1Error, Level1Options, level1_hull};
use dpcap_shared::capability::level1::report as level1_report;
use dpcap_shared::capability::level2::{Level2Report, level2_with, report};
use dpcap_shared::environment::level2_loads::tabulate_level1;
use dpcap_shared::thrust::Edition;
use dpcap_shared::vessel::load_coefficients::Level2Loads;
use dpcap_shared::work::parallel::AllCores;
use dpcap_shared::work::ranges::parse_list;

use crate::level1::{table_body, write};
use crate::output::Format;
use crate::vessels::load_vessel;

/// The flags of `dpcap level2`.
#[derive(Args, Debug)]
pub struct Level2Args {
    /// Built-in vessel name or vessel file (TOML, or JSON by extension) with a `[level2]`
    /// section.
    #[arg(long)]
    vessel: String,
    /// The Level 2 data from this file instead of the vessel's: TOML (a `[level2]` table, as in
    /// a vessel file) or JSON by extension (the table alone).
    #[arg(long)]
    coefficients: Option<PathBuf>,
    /// Edition of DNV-ST-0111 where the texts differ: 2021 or 2016.
    #[arg(long, default_value = "2021")]
    edition: String,
    /// Directions the environment comes from, deg (clockwise from the bow): FROM:TO:STEP or a
    /// comma list.
    #[arg(long, default_value = "0:350:10")]
    directions: String,
    /// Print Level 1's formulas for the vessel as a `[level2]` section (TOML) and stop.
    #[arg(long)]
    tabulate_level1: bool,
    /// The tabulation's direction step, deg.
    #[arg(long, default_value_t = 10.0, requires = "tabulate_level1")]
    step: f64,
    /// The tabulation's peak periods (s, at the vessel's scale): FROM:TO:STEP or a list.
    #[arg(long, default_value = "3:16:0.5", requires = "tabulate_level1")]
    periods: String,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Directory for level2_dp_number.svg, level2_limit_wind.svg and level1_limit_wind.svg.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write the self-contained HTML report to this file.
    #[arg(long)]
    report: Option<PathBuf>,
}

/// `dpcap level2`.
pub fn command(args: Level2Args, out: &mut String) -> Result<ExitCode> {
    let mut vessel = load_vessel(&args.vessel)?;
    if args.tabulate_level1 {
        return tabulate(&args, &vessel, out);
    }
    if let Some(path) = &args.coefficients {
        vessel.level2 = Some(read_coefficients(path)?);
    }
    if let Some(level2) = &vessel.level2 {
        level2
            .validate()
            .map_err(|e| anyhow!("vessel '{}': {e}", vessel.name))?;
    }
    let options = Level1Options {
        edition: args
            .edition
            .parse::<Edition>()
            .map_err(|e| anyhow!("--edition: {e}"))?,
        directions_deg: parse_list(&args.directions).map_err(|e| anyhow!("--directions: {e}"))?,
        ..Level1Options::default()
    };
    let r = level2_with(&vessel, &options, &AllCores).map_err(|e| level2_error(&vessel.name, e))?;
    match args.format {
        Format::Json => writeln!(out, "{}", serde_json::to_string_pretty(&r)?)?,
        Format::Csv => out.push_str(&r.to_csv()),
        Format::Table => out.push_str(&table(&r)),
    }
    if let Some(dir) = &args.plot {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        write(
            &dir.join("level2_dp_number.svg"),
            &level1_report::dp_number_svg(&r.level2),
        )?;
        write(
            &dir.join("level2_limit_wind.svg"),
            &level1_report::limit_wind_svg(&r.level2),
        )?;
        write(
            &dir.join("level1_limit_wind.svg"),
            &level1_report::limit_wind_svg(&r.level1),
        )?;
    }
    if let Some(path) = &args.report {
        write(path, &report::html(&r))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// A `[level2]` table from a TOML file (as in a vessel file) or a JSON file (the table alone).
fn read_coefficients(path: &Path) -> Result<Level2Loads> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let is_json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    if is_json {
        return serde_json::from_str(&text).with_context(|| format!("{}", path.display()));
    }
    #[derive(serde::Deserialize)]
    struct Section {
        level2: Level2Loads,
    }
    let s: Section = toml::from_str(&text).with_context(|| format!("{}", path.display()))?;
    Ok(s.level2)
}

fn tabulate(
    args: &Level2Args,
    vessel: &dpcap_shared::Vessel,
    out: &mut String,
) -> Result<ExitCode> {
    if !(args.step.is_finite() && args.step > 0.0 && args.step <= 90.0) {
        return Err(anyhow!("--step: must be in (0, 90] deg, got {}", args.step));
    }
    let periods = parse_list(&args.periods).map_err(|e| anyhow!("--periods: {e}"))?;
    let hull =
        level1_hull(vessel).map_err(|e| level2_error(&vessel.name, Level1Error::Missing(e)))?;
    let tables = tabulate_level1(&hull, args.step, &periods);
    tables.validate().map_err(|e| anyhow!("--periods: {e}"))?;
    let mut doc = toml::Table::new();
    doc.insert("level2".into(), toml::Value::try_from(&tables)?);
    writeln!(
        out,
        "# DNV-ST-0111 Level 1's load formulas for {} as Level 2 coefficients (dpcap level2 \
         --tabulate-level1)\n{}",
        vessel.name,
        toml::to_string(&doc)?
    )?;
    Ok(ExitCode::SUCCESS)
}

fn level2_error(vessel: &str, e: Level1Error) -> anyhow::Error {
    match e {
        Level1Error::Missing(errors) => {
            let lines: Vec<String> = errors.0.iter().map(|f| format!("  {f}")).collect();
            anyhow!(
                "vessel '{vessel}' lacks the data:\n{}\n(give --coefficients FILE, or start one \
                 from --tabulate-level1)",
                lines.join("\n")
            )
        }
        Level1Error::Directions(reason) => anyhow!("--directions: {reason}"),
        other => anyhow!(other),
    }
}

fn table(r: &Level2Report) -> String {
    let f = r.dynamic_factors;
    let mut s = format!(
        "DNV-ST-0111 Level 2 capability of {}: {}\n  loads from the vessel's tables: {} \
         (source: {}); dynamic factors wind {}, current {}, waves {}\n  Level 1 beside it: {}\n\n",
        r.vessel,
        r.notation,
        if r.from_tables.is_empty() {
            "none".to_string()
        } else {
            r.from_tables.join(", ")
        },
        r.source,
        f.wind,
        f.current,
        f.waves,
        r.level1.notation
    );
    s.push_str(&table_body(&r.level2));
    s
}
