//! `dpcap utilisation` (one weather state: the thrust utilisation per heading, intact and per
//! failure, the best heading and the safe sectors) and `dpcap operability` (a hindcast: the
//! share of hours workable per heading policy and condition, by month, and weather windows).
//! Directions are nautical, deg; the weather's come FROM unless a flag says otherwise.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, anyhow};
use clap::{Args, ValueEnum};
use dpcap_shared::capability::site::builtin_sites::{builtin_site, builtin_site_names};
use dpcap_shared::capability::site::hindcast::{
    ConventionChoice, CurrentSeries, FileConventions, HindcastError, ReadOptions, credit,
    with_stand_in_current,
};
use dpcap_shared::capability::site::hindcast_parquet::HindcastFile;
use dpcap_shared::capability::site::operability::{
    OperabilityOptions, OperabilityReport, OperabilityRequest, Series, report,
};
use dpcap_shared::capability::site::scatter::{
    Cell, ScatterReport, ScatterSource, read_scatter_csv, scatter_operability,
};
use dpcap_shared::capability::site::site_limits::{Offsets, SiteRelation, site_limits};
use dpcap_shared::capability::site::utilisation::{Envelope, SiteError, SiteModel, SiteOptions};
use dpcap_shared::capability::site::weather::{Axes, ExternalForce, WeatherInput};
use dpcap_shared::environment::level1_loads::DYNAMIC_FACTOR;
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::ranges::{parse_list, parse_triple};

use crate::level1::field;
use crate::output::Format;
use crate::plot::{Line, Panel, PolarTrace, palette, polar_svg, stacked_chart};
use crate::vessels::load_vessel;
use dpcap_shared::capability::site::report::{CasesPage, Values, cases_csv, cases_html};

/// What the site commands share: the vessel, the criterion and the output.
#[derive(Args, Debug)]
pub struct CriterionArgs {
    /// Built-in vessel name or vessel file (TOML, or JSON by extension).
    #[arg(long)]
    vessel: String,
    #[command(flatten)]
    load: LoadArgs,
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Directory for the plots (SVG).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write the self-contained HTML report (the criterion, the polar, the table, the data's
    /// credit) to this file.
    #[arg(long)]
    report: Option<PathBuf>,
}

/// The criterion: the headings, the conditions, the design load and the edition (`dpcap
/// study` takes them too, for its site objectives).
#[derive(Args, Debug)]
pub struct LoadArgs {
    /// The vessel's headings, deg clockwise from north: FROM:TO:STEP or a comma list.
    #[arg(long, default_value = "0:350:10")]
    pub(crate) headings: String,
    /// Every redundancy group's loss and the worst case, beside intact.
    #[arg(long)]
    pub(crate) failures: bool,
    /// Workable where the utilisation is at most this (an operator's guideline is often 0.8).
    #[arg(long, default_value_t = 1.0)]
    pub(crate) utilisation_limit: f64,
    /// The factor on the environmental loads (Level 1's 1.25; not on the external force).
    #[arg(long, default_value_t = DYNAMIC_FACTOR)]
    pub(crate) dynamic_factor: f64,
    /// DNV-ST-0111 edition where the texts differ: 2021 or 2016.
    #[arg(long, default_value = "2021")]
    pub(crate) edition: String,
    /// A constant external force FX,FY,MZ (N, N, N m): a tow, a pipelay tension, a hawser.
    #[arg(long)]
    pub(crate) external: Option<String>,
    /// The axes of --external: vessel (x forward, y starboard) or earth (x north, y east).
    #[arg(long, value_enum, default_value_t = ExternalAxes::Vessel)]
    external_axes: ExternalAxes,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum ExternalAxes {
    Vessel,
    Earth,
}

/// The flags of `dpcap utilisation`.
#[derive(Args, Debug)]
pub struct UtilisationArgs {
    #[command(flatten)]
    criterion: CriterionArgs,
    /// Mean wind speed at 10 m, m/s (full scale).
    #[arg(long, default_value_t = 0.0)]
    wind: f64,
    /// Where the wind comes from, deg clockwise from north.
    #[arg(long, default_value_t = 0.0)]
    wind_from: f64,
    /// Significant wave height, m.
    #[arg(long, default_value_t = 0.0)]
    hs: f64,
    /// Peak period, s.
    #[arg(long, default_value_t = 0.0)]
    tp: f64,
    /// Where the waves come from, deg; the wind's direction if not given.
    #[arg(long)]
    waves_from: Option<f64>,
    /// Current speed, m/s.
    #[arg(long, default_value_t = 0.0)]
    current: f64,
    /// Where the current comes from, deg; the wind's direction if not given.
    #[arg(long)]
    current_from: Option<f64>,
}

/// The flags of `dpcap site`.
#[derive(Args, Debug)]
pub struct SiteArgs {
    #[command(flatten)]
    criterion: CriterionArgs,
    #[command(flatten)]
    relation: RelationArgs,
}

/// The site's relation of wind to sea and current, and the directions (`dpcap site`'s, and
/// `dpcap study --objective level2-site`'s).
#[derive(Args, Debug)]
pub struct RelationArgs {
    /// Directions the wind comes from, deg clockwise from the bow: FROM:TO:STEP or a list.
    #[arg(long, default_value = "0:350:10")]
    directions: String,
    /// The site's relation of wind to sea and current: CSV with wind_mps, hs_m, tp_s,
    /// current_mps per row, the wind rising (full scale); Table 2-1 without it.
    #[arg(long)]
    relation: Option<PathBuf>,
    /// Where the waves come from relative to the wind, deg clockwise.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    waves_offset: f64,
    /// Where the current comes from relative to the wind, deg clockwise.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    current_offset: f64,
}

impl RelationArgs {
    /// The directions as written (FROM:TO:STEP or a list).
    pub fn directions(&self) -> &str {
        &self.directions
    }

    /// `--relation`, where it is given.
    pub fn given(&self) -> Option<&'static str> {
        self.relation.is_some().then_some("--relation")
    }

    /// Where the relation comes from, in words: its file, or Table 2-1.
    fn source(&self) -> String {
        self.relation
            .as_ref()
            .map_or("Table 2-1 (full scale)".to_string(), |p| {
                p.display().to_string()
            })
    }
}

impl WeatherArgs {
    /// The weather source's flag, where one is given.
    pub fn given(&self) -> Option<&'static str> {
        [
            (self.hindcast.is_some(), "--hindcast"),
            (self.scatter.is_some(), "--scatter"),
            (self.site.is_some(), "--site"),
        ]
        .into_iter()
        .find_map(|(given, flag)| given.then_some(flag))
    }
}

/// The flags of `dpcap operability`: one weather source is required.
#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("weather_source").args(["hindcast", "scatter", "site"]).required(true)))]
pub struct OperabilityArgs {
    #[command(flatten)]
    criterion: CriterionArgs,
    #[command(flatten)]
    weather: WeatherArgs,
    /// The weather window asked for, h.
    #[arg(long)]
    window_hours: Option<f64>,
    /// Also the best heading within FROM:TO (deg, clockwise).
    #[arg(long)]
    sector: Option<String>,
}

/// Where the weather comes from and how its file reads (`dpcap operability`'s, and `dpcap
/// study --objective operability`'s).
#[derive(Args, Debug)]
pub struct WeatherArgs {
    /// Hindcast CSV or Parquet (by its magic number): time (UTC), wind speed (10 m, 1 h mean)
    /// and direction, Hs, Tp, mean wave direction, optionally current speed and direction;
    /// metocean-api's NORA3 names by default.
    #[arg(long, conflicts_with_all = ["scatter", "site"])]
    hindcast: Option<PathBuf>,
    /// A scatter diagram instead: CSV with hs, tp or tz, probability (or occurrences), and
    /// optionally wind_speed, current_speed, direction (FROM, deg) and month per cell; a cell
    /// without wind takes Table 2-1's wind for its Hs. No weather windows (no persistence).
    #[arg(long, conflicts_with = "site")]
    scatter: Option<PathBuf>,
    /// A built-in site's scatter instead: north-atlantic or north-pacific (Bales 1983's
    /// open-ocean annual sea states; no directions, so the headings are relative to the
    /// weather).
    #[arg(long)]
    site: Option<String>,
    /// A column's name in the file, KEY=NAME, repeatable; keys: time, wind_speed,
    /// wind_direction, hs, tp, wave_direction, current_speed, current_direction.
    #[arg(long = "column")]
    columns: Vec<String>,
    /// A constant current for every hour: SPEED,FROM (m/s, deg), where the file has none.
    #[arg(long)]
    current: Option<String>,
    /// How the file's wind directions are written, auto, from or towards; auto: FROM unless the
    /// file's comments name a metocean-api product whose directions go towards.
    #[arg(long, default_value = "auto")]
    wind_convention: ConventionChoice,
    /// Waves: auto reads metocean-api's NORA3 wave products (thq) as TOWARDS, as it writes them.
    #[arg(long, default_value = "auto")]
    wave_convention: ConventionChoice,
    /// Currents are often written going TOWARDS (the oceanographic convention).
    #[arg(long, default_value = "auto")]
    current_convention: ConventionChoice,
    /// A current series from another file (another place or years: a stand-in where the site
    /// has none of its own): each hour takes its current at the same date and time of day.
    #[arg(long, conflicts_with = "current")]
    current_file: Option<PathBuf>,
    /// The current file's TIME,SPEED,DIRECTION columns (metocean-api's NorKyst-800 names by
    /// default); its convention is --current-convention's.
    #[arg(
        long,
        default_value = "time,current_speed_0m_m_s,current_direction_0m_deg"
    )]
    current_file_columns: String,
    /// Keep hours with missing values or missing times as skipped (counted), not an error.
    #[arg(long)]
    skip_gaps: bool,
}

pub(crate) fn site_options(args: &LoadArgs) -> Result<SiteOptions> {
    let edition: Edition = args
        .edition
        .parse()
        .map_err(|e| anyhow!("--edition: {e}"))?;
    let external = match &args.external {
        Some(text) => {
            let [fx_n, fy_n, mz_nm] = parse_triple(text).map_err(|e| anyhow!("--external: {e}"))?;
            ExternalForce {
                fx_n,
                fy_n,
                mz_nm,
                axes: match args.external_axes {
                    ExternalAxes::Vessel => Axes::Vessel,
                    ExternalAxes::Earth => Axes::Earth,
                },
            }
        }
        None => ExternalForce::default(),
    };
    Ok(SiteOptions {
        edition,
        dynamic_factor: args.dynamic_factor,
        external,
    })
}

/// The model's error in the command line's words, fields under their flags.
pub(crate) fn site_error(vessel: &str, e: SiteError) -> anyhow::Error {
    match e {
        SiteError::Missing(errors) => {
            let lines: Vec<String> = errors.0.iter().map(|f| format!("  {f}")).collect();
            anyhow!(
                "vessel '{vessel}' lacks the Level 1 data:\n{}",
                lines.join("\n")
            )
        }
        SiteError::Invalid(errors) => flag_errors(&errors),
        other => anyhow!(other),
    }
}

pub(crate) fn flag_errors(
    errors: &dpcap_shared::base::validation::ValidationErrors,
) -> anyhow::Error {
    flag_errors_as(errors, |field| field)
}

/// Each field error under its flag: `flag` renames a field where the flag is not its name
/// with dashes.
fn flag_errors_as<'a>(
    errors: &'a dpcap_shared::base::validation::ValidationErrors,
    flag: impl Fn(&'a str) -> &'a str,
) -> anyhow::Error {
    let lines: Vec<String> = errors
        .0
        .iter()
        .map(|f| format!("--{}: {}", flag(&f.field).replace('_', "-"), f.reason))
        .collect();
    anyhow!(lines.join("\n"))
}

/// A `WeatherInput` field's flag in `dpcap utilisation` (wind_mps is --wind, ...).
fn weather_flag(field: &str) -> &str {
    match field {
        "wind_mps" => "wind",
        "wind_from_deg" => "wind_from",
        "hs_m" => "hs",
        "tp_s" => "tp",
        "waves_from_deg" => "waves_from",
        "current_mps" => "current",
        "current_from_deg" => "current_from",
        other => other,
    }
}

pub(crate) fn headings(args: &LoadArgs) -> Result<Vec<f64>> {
    parse_list(&args.headings).map_err(|e| anyhow!("--headings: {e}"))
}

/// `dpcap utilisation`.
pub fn utilisation_command(args: UtilisationArgs, out: &mut String) -> Result<ExitCode> {
    let c = &args.criterion;
    let vessel = load_vessel(&c.vessel)?;
    let headings_deg = headings(&c.load)?;
    let input = WeatherInput {
        wind_mps: args.wind,
        wind_from_deg: args.wind_from,
        hs_m: args.hs,
        tp_s: args.tp,
        waves_from_deg: args.waves_from,
        current_mps: args.current,
        current_from_deg: args.current_from,
    };
    // the reasons name the waves' field too: by its flag here
    let weather = input.state().map_err(|e| {
        anyhow!(
            "{}",
            flag_errors_as(&e, weather_flag)
                .to_string()
                .replace("hs_m > 0", "--hs > 0")
        )
    })?;
    let request = OperabilityRequest {
        headings_deg: headings_deg.clone(),
        failures: c.load.failures,
        options: OperabilityOptions {
            utilisation_limit: c.load.utilisation_limit,
            window_hours: None,
            sector_deg: None,
        },
    };
    request.check().map_err(|e| flag_errors(&e))?;
    let model =
        SiteModel::new(&vessel, site_options(&c.load)?).map_err(|e| site_error(&vessel.name, e))?;
    let count = if c.load.failures {
        model.cases.len()
    } else {
        1
    };
    let envelopes = (0..count)
        .map(|k| model.envelope(k, &weather, &headings_deg, c.load.utilisation_limit))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| site_error(&vessel.name, e))?;
    let names: Vec<&str> = vessel.thrusters.iter().map(|t| t.name.as_str()).collect();
    match c.format {
        Format::Json => {
            let doc = serde_json::json!({
                "vessel": vessel.name,
                "conventions": dpcap_shared::capability::site::operability::CONVENTIONS,
                "weather": input.resolved(),
                "external": model.options().external,
                "dynamic_factor": c.load.dynamic_factor,
                "utilisation_limit": c.load.utilisation_limit,
                "thrusters": names,
                "headings_deg": headings_deg,
                "intact": envelopes[0],
                "failures": &envelopes[1..],
            });
            writeln!(out, "{doc:#}")?;
        }
        Format::Csv => out.push_str(&envelope_csv(&names, &envelopes)),
        Format::Table => out.push_str(&envelope_table(
            &names,
            &envelopes,
            c.load.utilisation_limit,
        )),
    }
    if let Some(dir) = &c.plot {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        utilisation_plot(&dir.join("utilisation.svg"), &envelopes)?;
    }
    if let Some(path) = &c.report {
        let page = utilisation_report(
            &model,
            &weather,
            &headings_deg,
            &envelopes,
            c.load.utilisation_limit,
        );
        crate::level1::write(path, &page)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The utilisation report: per heading each case's total utilisation and the worst case's.
fn utilisation_report(
    model: &SiteModel,
    weather: &dpcap_shared::capability::site::weather::WeatherState,
    headings_deg: &[f64],
    envelopes: &[Envelope],
    limit: f64,
) -> String {
    let totals: Vec<Vec<f64>> = envelopes
        .iter()
        .map(|e| {
            e.headings
                .iter()
                .map(|h| h.utilisation.unwrap_or(f64::INFINITY))
                .collect()
        })
        .collect();
    let worst: Option<Vec<f64>> = (totals.len() > 1).then(|| {
        (0..headings_deg.len())
            .map(|j| totals[1..].iter().map(|t| t[j]).fold(0.0, f64::max))
            .collect()
    });
    let mut cases: Vec<(String, &[f64])> = envelopes
        .iter()
        .zip(&totals)
        .map(|(e, t)| {
            (
                e.group.clone().unwrap_or_else(|| "intact".into()),
                t.as_slice(),
            )
        })
        .collect();
    if let Some(w) = &worst {
        cases.push(("worst_case".into(), w.as_slice()));
    }
    let deg = f64::to_degrees;
    let page = CasesPage {
        title: format!("Thrust utilisation of {}", model.vessel().name),
        notes: vec![
            format!(
                "Wind {} m/s from {:.0} deg, Hs {} m and Tp {} s from {:.0} deg, current {} m/s from {:.0} deg",
                weather.wind_mps,
                deg(weather.wind_from),
                weather.hs_m,
                weather.tp_s,
                deg(weather.waves_from),
                weather.current_mps,
                deg(weather.current_from)
            ),
            "Utilisation: 1 / the largest scale of the design load the thrusters balance (100 % at \
             the limit; none where they cannot produce its direction)"
                .to_string(),
            dpcap_shared::capability::site::operability::criterion(model, limit),
            dpcap_shared::capability::site::operability::CONVENTIONS.to_string(),
        ],
        credit: None,
        key: "heading deg",
        keys: headings_deg,
        cases,
        last_row: None,
        values: Values::Utilisation,
    };
    cases_html(&page)
}

/// A table of cases: a first column `key` (`width` wide) holding `keys`, one column per case
/// (as wide as its name) with `cell` of its values, and where given a row `best`.
fn cases_table(
    key: &str,
    width: usize,
    keys: &[f64],
    cases: &[(String, &[f64])],
    best: Option<&[f64]>,
    cell: impl Fn(f64) -> String,
) -> String {
    let names: Vec<&str> = cases.iter().map(|(n, _)| n.as_str()).collect();
    let mut s = format!("{key:>width$}  {}\n", names.join("  "));
    let mut row = |first: String, values: Vec<f64>| {
        let v: Vec<String> = values
            .iter()
            .zip(&names)
            .map(|(&x, n)| format!("{:>w$}", cell(x), w = n.len()))
            .collect();
        let _ = writeln!(s, "{first:>width$}  {}", v.join("  "));
    };
    for (j, k) in keys.iter().enumerate() {
        row(k.to_string(), cases.iter().map(|(_, v)| v[j]).collect());
    }
    if let Some(best) = best {
        row("best".into(), best.to_vec());
    }
    s
}

fn case_name(e: &Envelope) -> String {
    e.group.clone().unwrap_or_else(|| "intact".into())
}

fn percent(u: Option<f64>) -> String {
    u.map_or("-".into(), |u| format!("{:.1}", 100.0 * u))
}

fn envelope_csv(names: &[&str], envelopes: &[Envelope]) -> String {
    let mut s = String::from("case,heading_deg,utilisation");
    for n in names {
        s.push(',');
        s.push_str(&field(&format!("{n}_utilisation")));
    }
    s.push('\n');
    for e in envelopes {
        for h in &e.headings {
            let mut row = vec![
                field(&case_name(e)),
                h.heading_deg.to_string(),
                h.utilisation.map_or(String::new(), |u| u.to_string()),
            ];
            row.extend(
                h.thrusters
                    .iter()
                    .map(|t| t.map_or(String::new(), |u| u.to_string())),
            );
            s.push_str(&row.join(","));
            s.push('\n');
        }
    }
    s
}

fn envelope_table(names: &[&str], envelopes: &[Envelope], limit: f64) -> String {
    let mut s = String::new();
    for e in envelopes {
        let _ = writeln!(
            s,
            "{} (utilisation, %; safe up to {:.0} %)",
            case_name(e),
            100.0 * limit
        );
        let _ = writeln!(s, "heading  total  {}", names.join("  "));
        for h in &e.headings {
            let each: Vec<String> = h.thrusters.iter().map(|&t| percent(t)).collect();
            let _ = writeln!(
                s,
                "{:>7}  {:>5}  {}",
                h.heading_deg,
                percent(h.utilisation),
                each.join("  ")
            );
        }
        let best = match (e.best_heading_deg, e.best_utilisation) {
            (Some(h), u) => format!("{h} deg at {} %", percent(u)),
            _ => "none".into(),
        };
        let sectors: Vec<String> = e
            .safe_sectors_deg
            .iter()
            .map(|[a, b]| format!("{a} to {b}"))
            .collect();
        let _ = writeln!(
            s,
            "best heading: {best}; safe sectors: {}\n",
            if sectors.is_empty() {
                "none".into()
            } else {
                sectors.join(", ")
            }
        );
    }
    s
}

fn utilisation_plot(path: &Path, envelopes: &[Envelope]) -> Result<()> {
    let traces: Vec<PolarTrace> = envelopes
        .iter()
        .enumerate()
        .map(|(k, e)| PolarTrace {
            label: e.group.as_deref().unwrap_or("intact"),
            color: palette(k),
            points: e
                .headings
                .iter()
                .map(|h| (h.heading_deg, h.utilisation.map_or(f64::NAN, |u| 100.0 * u)))
                .collect(),
        })
        .collect();
    polar_svg(path, "Thrust utilisation by heading", "%", &traces)?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

fn read_options(args: &WeatherArgs, text: &[u8]) -> Result<ReadOptions> {
    ReadOptions::asked(
        text,
        args.columns.iter().map(String::as_str),
        [
            args.wind_convention,
            args.wave_convention,
            args.current_convention,
        ],
        args.current.as_deref(),
        args.skip_gaps,
    )
    .map_err(|e| {
        let flag = if e.field == "columns" {
            "column"
        } else {
            &e.field
        };
        anyhow!("--{flag}: {}", e.reason)
    })
}

/// The Level 2-Site question the flags ask: the directions, the relation (a file's, else
/// Table 2-1) and the offsets.
pub(crate) struct SiteQuestion {
    pub directions: Vec<f64>,
    pub relation: SiteRelation,
    pub offsets: Offsets,
}

/// The flags' Level 2-Site question, each value checked under its flag.
pub(crate) fn site_question(args: &RelationArgs) -> Result<SiteQuestion> {
    let directions = parse_list(&args.directions).map_err(|e| anyhow!("--directions: {e}"))?;
    if directions.len() > 3600 {
        return Err(anyhow!(
            "--directions: at most 3600, got {}",
            directions.len()
        ));
    }
    for (flag, v) in [
        ("--waves-offset", args.waves_offset),
        ("--current-offset", args.current_offset),
    ] {
        if !v.is_finite() {
            return Err(anyhow!("{flag}: must be a finite number, got {v}"));
        }
    }
    let relation = match &args.relation {
        Some(path) => {
            let text =
                std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
            SiteRelation::read_csv(&text).map_err(|e| anyhow!("{}: {e}", path.display()))?
        }
        None => SiteRelation::table_2_1(),
    };
    Ok(SiteQuestion {
        directions,
        relation,
        offsets: Offsets {
            waves_deg: args.waves_offset,
            current_deg: args.current_offset,
        },
    })
}

/// `dpcap site`: the limiting wind per direction at the site's relation and offsets.
pub fn site_command(args: SiteArgs, out: &mut String) -> Result<ExitCode> {
    let c = &args.criterion;
    let vessel = load_vessel(&c.vessel)?;
    let SiteQuestion {
        directions,
        relation,
        offsets,
    } = site_question(&args.relation)?;
    let model =
        SiteModel::new(&vessel, site_options(&c.load)?).map_err(|e| site_error(&vessel.name, e))?;
    let r = site_limits(&model, &relation, offsets, &directions, c.load.failures)
        .map_err(|e| site_error(&vessel.name, e))?;
    let cases = r.cases();
    match c.format {
        Format::Json => {
            let mut doc = serde_json::to_value(&r)?;
            if let Some(o) = doc.as_object_mut() {
                o.insert("vessel".into(), serde_json::json!(vessel.name));
                o.insert("relation".into(), serde_json::json!(args.relation.source()));
                o.insert(
                    "dynamic_factor".into(),
                    serde_json::json!(c.load.dynamic_factor),
                );
                o.insert(
                    "conventions".into(),
                    serde_json::json!(
                        dpcap_shared::capability::site::site_limits::SITE_LIMITS_CONVENTIONS
                    ),
                );
            }
            writeln!(out, "{doc:#}")?;
        }
        Format::Csv => out.push_str(&cases_csv(
            "direction_deg",
            &r.directions_deg,
            "_limit_wind_mps",
            &cases,
            None,
        )),
        Format::Table => {
            writeln!(
                out,
                "{}: limiting wind (m/s) per wind direction (from, relative to the bow); waves {:+} deg and current {:+} deg off the wind; up to {} m/s",
                vessel.name, offsets.waves_deg, offsets.current_deg, r.strongest_wind_mps
            )?;
            out.push_str(&cases_table(
                "direction",
                9,
                &r.directions_deg,
                &cases,
                None,
                |v| format!("{v:.2}"),
            ));
        }
    }
    if let Some(dir) = &c.plot {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let traces: Vec<PolarTrace> = cases
            .iter()
            .enumerate()
            .map(|(k, (n, l))| PolarTrace {
                label: n.as_str(),
                color: palette(k),
                points: r
                    .directions_deg
                    .iter()
                    .copied()
                    .zip(l.iter().copied())
                    .collect(),
            })
            .collect();
        let path = dir.join("site_limit_wind.svg");
        polar_svg(&path, "Limiting wind at the site (m/s)", "m/s", &traces)?;
        eprintln!("wrote {}", path.display());
    }
    if let Some(path) = &c.report {
        let relation = args.relation.source();
        let page = CasesPage {
            title: format!("Limiting wind at a site: {}", vessel.name),
            notes: vec![
                format!(
                    "Level 2-Site: the site's relation of wind to sea and current ({relation}), the \
                     waves {} deg and the current {} deg off the wind",
                    args.relation.waves_offset, args.relation.current_offset
                ),
                dpcap_shared::capability::site::operability::criterion(&model, 1.0),
                dpcap_shared::capability::site::site_limits::SITE_LIMITS_CONVENTIONS.to_string(),
            ],
            credit: None,
            key: "direction deg",
            keys: &r.directions_deg,
            cases,
            last_row: None,
            values: Values::WindMps,
        };
        crate::level1::write(path, &cases_html(&page))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// `dpcap operability`.
pub fn operability_command(args: OperabilityArgs, out: &mut String) -> Result<ExitCode> {
    let c = &args.criterion;
    let vessel = load_vessel(&c.vessel)?;
    let sector_deg = match &args.sector {
        Some(text) => {
            let parts: Vec<&str> = text.split(':').collect();
            let parse = |p: &str| p.trim().parse::<f64>().ok().filter(|v| v.is_finite());
            match parts[..] {
                [a, b] => Some((
                    parse(a).ok_or_else(|| anyhow!("--sector: '{a}' is not a number"))?,
                    parse(b).ok_or_else(|| anyhow!("--sector: '{b}' is not a number"))?,
                )),
                _ => return Err(anyhow!("--sector: '{text}' is not FROM:TO")),
            }
        }
        None => None,
    };
    let request = OperabilityRequest {
        headings_deg: headings(&c.load)?,
        failures: c.load.failures,
        options: OperabilityOptions {
            utilisation_limit: c.load.utilisation_limit,
            window_hours: args.window_hours,
            sector_deg,
        },
    };
    request.check().map_err(|e| flag_errors(&e))?;
    let (series, source, text, conventions) = match read_weather(&args.weather)? {
        SiteWeather::Scatter { cells, source } => {
            return scatter_command(&args, &vessel, &request, &cells, source, out);
        }
        SiteWeather::Hindcast {
            series,
            source,
            text,
            conventions,
        } => (series, source, text, conventions),
    };
    let model =
        SiteModel::new(&vessel, site_options(&c.load)?).map_err(|e| site_error(&vessel.name, e))?;
    let table = dpcap_shared::work::parallel::site_utilisation_table(
        &model,
        &series,
        &request.headings_deg,
        request.failures,
    )
    .map_err(|e| site_error(&vessel.name, e))?;
    let r = report(
        &model,
        &series,
        &table,
        &request,
        source,
        credit(&text),
        Some(conventions),
    );
    match c.format {
        Format::Json => writeln!(out, "{}", serde_json::to_string_pretty(&r)?)?,
        Format::Csv => out.push_str(&r.to_csv()),
        Format::Table => out.push_str(&operability_table(&r)),
    }
    if let Some(dir) = &c.plot {
        operability_plots(&r, dir)?;
    }
    if let Some(path) = &c.report {
        crate::level1::write(path, &dpcap_shared::capability::site::report::html(&r))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The weather as the flags name it: a hindcast's steps (with where they came from, the file's
/// text for its credit and how its directions read) or a scatter's cells.
pub(crate) enum SiteWeather {
    Hindcast {
        series: Series,
        source: Option<String>,
        text: Vec<u8>,
        conventions: FileConventions,
    },
    Scatter {
        cells: Vec<Cell>,
        source: ScatterSource,
    },
}

/// The weather of `--scatter`, `--site` or `--hindcast` (with a stand-in current file), read.
pub(crate) fn read_weather(args: &WeatherArgs) -> Result<SiteWeather> {
    if let Some(path) = &args.scatter {
        let text = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
        let cells = read_scatter_csv(&text).map_err(|e| anyhow!("{}: {e}", path.display()))?;
        let source = ScatterSource {
            source: path.file_name().map(|n| n.to_string_lossy().into_owned()),
            ..Default::default()
        };
        return Ok(SiteWeather::Scatter { cells, source });
    }
    if let Some(name) = &args.site {
        let site = builtin_site(name).ok_or_else(|| {
            anyhow!(
                "--site: no built-in site '{name}' (there are: {})",
                builtin_site_names()
            )
        })?;
        let source = ScatterSource {
            site: Some(site.name.into()),
            source: Some(site.title.into()),
            credit: Some(site.source.into()),
        };
        return Ok(SiteWeather::Scatter {
            cells: site.cells,
            source,
        });
    }
    let Some(hindcast) = &args.hindcast else {
        return Err(anyhow!("--hindcast, --scatter or --site: give one"));
    };
    read_hindcast(args, hindcast)
}

fn read_hindcast(args: &WeatherArgs, hindcast: &Path) -> Result<SiteWeather> {
    let raw = std::fs::read(hindcast).with_context(|| format!("reading {}", hindcast.display()))?;
    let in_file = |e: HindcastError| anyhow!("{}: {e}", hindcast.display());
    // a Parquet file's rows as CSV text: its conventions and credit are read from that
    let file = HindcastFile::of(&raw).map_err(in_file)?;
    let mut read = read_options(args, &file.text)?;
    let mut series = file.read(&read).map_err(in_file)?;
    let mut source = hindcast
        .file_name()
        .map(|n| n.to_string_lossy().into_owned());
    if let Some(path) = &args.current_file {
        let current_text =
            std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
        let columns: Vec<&str> = args
            .current_file_columns
            .split(',')
            .map(str::trim)
            .collect();
        let [time, speed, direction] = columns[..] else {
            return Err(anyhow!("--current-file-columns: give TIME,SPEED,DIRECTION"));
        };
        let convention = args
            .current_convention
            .or(FileConventions::of(&current_text).current);
        read.conventions.current = convention;
        let current = CurrentSeries::read_csv(&current_text, (time, speed, direction), convention)
            .map_err(|e| anyhow!("{}: {e}", path.display()))?;
        with_stand_in_current(&mut series, &current)
            .map_err(|e| anyhow!("{}: {e}", path.display()))?;
        let name = path
            .file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned());
        source = Some(format!(
            "{}; current: {name} at the same date and time of day (a stand-in)",
            source.unwrap_or_default()
        ));
    }
    Ok(SiteWeather::Hindcast {
        series,
        source,
        text: file.text.into_owned(),
        conventions: read.conventions,
    })
}

/// `dpcap operability --scatter` or `--site`: the workable probability per heading and at the
/// best heading; `source` names where the cells came from.
fn scatter_command(
    args: &OperabilityArgs,
    vessel: &dpcap_shared::Vessel,
    request: &OperabilityRequest,
    cells: &[Cell],
    source: ScatterSource,
    out: &mut String,
) -> Result<ExitCode> {
    if request.options.window_hours.is_some() || request.options.sector_deg.is_some() {
        return Err(anyhow!(
            "--window-hours and --sector need a time series (--hindcast): a scatter diagram has no persistence"
        ));
    }
    let c = &args.criterion;
    let model =
        SiteModel::new(vessel, site_options(&c.load)?).map_err(|e| site_error(&vessel.name, e))?;
    let r = scatter_operability(
        &model,
        cells,
        &request.headings_deg,
        request.failures,
        request.options.utilisation_limit,
    )
    .map_err(|e| site_error(&vessel.name, e))?;
    let answer = ScatterReport::new(&model, source, r);
    match c.format {
        Format::Json => writeln!(out, "{}", serde_json::to_string_pretty(&answer)?)?,
        Format::Csv => out.push_str(&answer.to_csv()),
        Format::Table => out.push_str(&scatter_table(&answer)),
    }
    if let Some(path) = &c.report {
        let r = &answer.result;
        let page = CasesPage {
            title: format!("Operability of {} over a scatter diagram", answer.vessel),
            notes: vec![
                format!(
                    "{} cells{}, probability total {}",
                    r.cells,
                    answer
                        .source
                        .as_deref()
                        .map_or(String::new(), |s| format!(" ({s})")),
                    (r.probability_total * 1e9).round() / 1e9
                ),
                answer.criterion.clone(),
                answer.conventions.clone(),
            ],
            credit: answer.credit.as_deref(),
            key: "heading deg",
            keys: &r.headings_deg,
            cases: r.fixed_cases(),
            last_row: Some(("best heading", r.best_heading.shares())),
            values: Values::Share,
        };
        crate::level1::write(path, &cases_html(&page))?;
    }
    Ok(ExitCode::SUCCESS)
}

fn scatter_table(answer: &ScatterReport) -> String {
    let r = &answer.result;
    let mut s = format!(
        "{}: {} cells, probability total {}, workable at utilisation <= {:.0} %\n{}\n",
        answer.vessel,
        r.cells,
        // the sum of printed figures, without the float's last-digit noise
        (r.probability_total * 1e9).round() / 1e9,
        100.0 * r.utilisation_limit,
        answer.conventions
    );
    if let Some(credit) = &answer.credit {
        s += &format!("data: {credit}\n");
    }
    s += "\nworkable probability, %\n";
    s += &cases_table(
        "heading",
        7,
        &r.headings_deg,
        &r.fixed_cases(),
        Some(&r.best_heading.shares()),
        |v| format!("{:.1}", 100.0 * v),
    );
    s
}

fn operability_table(r: &OperabilityReport) -> String {
    let res = &r.result;
    let mut s = format!(
        "{}: {} h from {} to {} ({} skipped), workable at utilisation <= {:.0} %\n",
        r.vessel,
        res.hours,
        res.first_time,
        res.last_time,
        res.skipped_hours,
        100.0 * res.utilisation_limit
    );
    if let Some(source) = &r.source {
        let _ = writeln!(s, "weather: {source}");
    }
    if let Some(credit) = &r.credit {
        let _ = writeln!(s, "weather data: {credit}");
    }
    if let Some(c) = &r.file_conventions {
        let _ = writeln!(
            s,
            "the file's directions read as: wind {:?}, waves {:?}, current {:?}",
            c.wind, c.waves, c.current
        );
    }
    let _ = writeln!(s, "{}\n", r.conventions);
    let cases: Vec<(String, &[f64])> = r
        .fixed_cases()
        .into_iter()
        .map(|(n, c)| (n, c.workable_share.as_slice()))
        .collect();
    let b = &res.best_heading;
    s.push_str("workable share, %\n");
    s.push_str(&cases_table(
        "heading",
        7,
        &res.headings_deg,
        &cases,
        Some(&b.shares()),
        |v| format!("{:.1}", 100.0 * v),
    ));
    let months: Vec<String> = b
        .intact
        .by_month
        .iter()
        .map(|m| m.map_or("-".into(), |v| format!("{:.0}", 100.0 * v)))
        .collect();
    let _ = writeln!(
        s,
        "\nbest heading, intact, by month (Jan to Dec), %: {}",
        months.join(" ")
    );
    if let Some(w) = &b.worst_case {
        let months: Vec<String> = w
            .by_month
            .iter()
            .map(|m| m.map_or("-".into(), |v| format!("{:.0}", 100.0 * v)))
            .collect();
        let _ = writeln!(
            s,
            "best heading, worst case, by month, %: {}",
            months.join(" ")
        );
    }
    for (name, window) in [
        ("intact", &b.intact.windows),
        (
            "worst case",
            &b.worst_case.as_ref().and_then(|w| w.windows.clone()),
        ),
    ] {
        if let Some(w) = window {
            let hours = |h: Option<f64>| h.map_or("never".into(), |h| format!("{h} h"));
            let _ = writeln!(
                s,
                "{} h windows at the best heading, {name}: {:.1} % of start times; wait P50 {}, P90 {}",
                w.duration_h,
                100.0 * w.start_share,
                hours(w.p50_wait_h),
                hours(w.p90_wait_h)
            );
        }
    }
    s
}

fn operability_plots(r: &OperabilityReport, dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let res = &r.result;
    let rose: Vec<PolarTrace> = r
        .fixed_cases()
        .iter()
        .filter(|(n, _)| n == "intact" || n == "worst_case")
        .enumerate()
        .map(|(k, (n, c))| PolarTrace {
            label: if n == "intact" {
                "intact"
            } else {
                "worst case"
            },
            color: palette(k),
            points: res
                .headings_deg
                .iter()
                .zip(&c.workable_share)
                .map(|(&h, &v)| (h, 100.0 * v))
                .collect(),
        })
        .collect();
    let credit = r
        .credit
        .as_deref()
        .map_or(String::new(), |c| format!(" (data: {c})"));
    let path = dir.join("operability_rose.svg");
    polar_svg(
        &path,
        &format!("Workable share by heading{credit}"),
        "%",
        &rose,
    )?;
    eprintln!("wrote {}", path.display());
    let b = &res.best_heading;
    let mut lines = vec![month_line("best heading, intact", 0, &b.intact.by_month)];
    if let Some(w) = &b.worst_case {
        lines.push(month_line("best heading, worst case", 1, &w.by_month));
    }
    let panels = [Panel {
        y_label: "workable share, %".into(),
        lines,
    }];
    let path = dir.join("operability_months.svg");
    stacked_chart(
        &path,
        &format!("Workable share by month{credit}"),
        "month",
        &panels,
    )?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

fn month_line(label: &str, k: usize, by_month: &[Option<f64>]) -> Line {
    Line {
        label: label.into(),
        color: palette(k),
        points: by_month
            .iter()
            .enumerate()
            .filter_map(|(m, v)| v.map(|v| (m as f64 + 1.0, 100.0 * v)))
            .collect(),
    }
}
