//! `dpcap study`: a design study of a vessel, its parameters varied by path (`--vary
//! PATH=FROM:TO:STEP|V1,V2,...`, `--link PATH=AXIS`), each variant's objective with its installed
//! power and thrust, on all cores: DNV-ST-0111 Level 1 (`--objective level1`), operability at a
//! site (`operability`, with `dpcap operability`'s weather flags) or Level 2-Site limiting winds
//! (`level2-site`, with `dpcap site`'s relation flags). With `--target` (`'L1(A, B, C, D)'`,
//! `90%`, `'15 m/s'`) on one axis, the least value that meets it. `--list-parameters` prints the
//! paths a vessel offers.

use std::fmt::Write as _;
use std::process::ExitCode;

use anyhow::{Result, anyhow};
use clap::Args;
use dpcap_shared::capability::level1::capability::Level1Options;
use dpcap_shared::capability::site::operability::{OperabilityOptions, OperabilityRequest};
use dpcap_shared::capability::site::utilisation::SiteModel;
use dpcap_shared::capability::study::design::{Axis, Design, Link};
use dpcap_shared::capability::study::objectives::{Level2SiteSpec, OperabilitySpec, StudyWeather};
use dpcap_shared::capability::study::parameters::{check_paths, parameters};
use dpcap_shared::capability::study::targets::Target;
use dpcap_shared::capability::study::{Objective, Study, StudyReport, Variant, run_study};
use dpcap_shared::work::parallel::AllVariants;
use dpcap_shared::work::ranges::parse_list;

use dpcap_shared::work::parquet::records_parquet;

use crate::vessels::load_vessel;

/// Binary output on stdout, refused on a terminal (redirect it to a file).
fn write_binary(bytes: &[u8]) -> Result<()> {
    use std::io::{IsTerminal, Write};
    let mut stdout = std::io::stdout().lock();
    if stdout.is_terminal() {
        return Err(anyhow!(
            "--format parquet writes a binary file to stdout: redirect it (> study.parquet)"
        ));
    }
    stdout.write_all(bytes)?;
    Ok(stdout.flush()?)
}

/// The flags of `dpcap study`.
#[derive(Args, Debug)]
pub struct StudyArgs {
    /// Built-in vessel name or vessel file (TOML, or JSON by extension): the base design.
    #[arg(long)]
    vessel: String,
    /// An axis: PATH=FROM:TO:STEP or PATH=V1,V2,... (repeatable; `--list-parameters` shows the
    /// paths).
    #[arg(long = "vary")]
    vary: Vec<String>,
    /// A parameter that takes an axis's value: PATH=AXIS_PATH (repeatable).
    #[arg(long = "link")]
    links: Vec<String>,
    /// What each variant is judged by: level1, operability (with --hindcast, --scatter or
    /// --site and the headings, --failures, --utilisation-limit), level2-site (with
    /// --relation, --directions and the offsets) or level3 (with --directions, --failures,
    /// --seeds, --duration and the other flags of dpcap level3).
    #[arg(long, default_value = "level1")]
    objective: String,
    /// What to reach, read as "at least": a notation 'L1(8, 6, 5, 3)' (C, D may be NA; level1),
    /// a workable share at the best heading '90%' or 0.9 (operability: the worst case with
    /// --failures, else intact) or a least limiting wind over the directions '15 m/s'
    /// (level2-site: the worst case with --failures, else intact).
    #[arg(long)]
    target: Option<String>,
    /// With --target on one axis: narrow the least value to this width (the axis's unit) by
    /// further variants: bisection where the grid is monotone in the axis, its quarters where
    /// not.
    #[arg(long)]
    resolution: Option<f64>,
    /// The edition, the dynamic factor and the external force (every objective), the headings,
    /// --failures and --utilisation-limit (operability, level2-site's --failures).
    #[command(flatten)]
    load: crate::site::LoadArgs,
    #[command(flatten)]
    weather: crate::site::WeatherArgs,
    #[command(flatten)]
    relation: crate::site::RelationArgs,
    /// How each Level 3 run is simulated (level3: its directions are --directions, its failures
    /// --failures).
    #[command(flatten)]
    level3: crate::level3::Level3RunArgs,
    /// The design of the variants: full (every combination), sobol:N (N space-filling points,
    /// for many axes; N a power of 2 gives every axis's values in equal shares), latin:N (a
    /// Latin hypercube of N points) or tornado
    /// (each axis at its least and greatest value around the base design).
    #[arg(long, default_value = "full")]
    design: String,
    /// Print the vessel's parameters (path and value) and stop.
    #[arg(long)]
    list_parameters: bool,
    /// json, csv (one row per variant), parquet (the same rows, written to stdout, which must
    /// not be a terminal) or table.
    #[arg(long, value_enum, default_value_t = StudyFormat::Table)]
    format: StudyFormat,
    /// Write the study's charts as SVG into this folder: the objective against the axis (one
    /// axis), a heat map (two axes), the Pareto front, the tornado (a tornado design).
    #[arg(long)]
    plot: Option<std::path::PathBuf>,
    /// Leave out each variant's intact per-direction state at the limit (`intact.details`), for
    /// studies of thousands of variants.
    #[arg(long)]
    no_details: bool,
    /// Write the study as one HTML page (prints to PDF): the findings, the charts, the variants.
    #[arg(long)]
    report: Option<std::path::PathBuf>,
}

/// What `dpcap study` writes.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum StudyFormat {
    Json,
    Csv,
    Parquet,
    Table,
}

/// `PATH=VALUES` as an axis.
fn axis(text: &str) -> Result<Axis> {
    let (path, values) = text
        .split_once('=')
        .ok_or_else(|| anyhow!("--vary: '{text}' is not PATH=FROM:TO:STEP or PATH=V1,V2,..."))?;
    let values = parse_list(values).map_err(|e| anyhow!("--vary {path}: {e}"))?;
    Ok(Axis {
        path: path.trim().to_string(),
        values,
    })
}

fn link(text: &str) -> Result<Link> {
    let (path, follows) = text
        .split_once('=')
        .ok_or_else(|| anyhow!("--link: '{text}' is not PATH=AXIS_PATH"))?;
    Ok(Link {
        path: path.trim().to_string(),
        follows: follows.trim().to_string(),
    })
}

/// `dpcap study`.
pub fn command(args: StudyArgs, out: &mut String) -> Result<ExitCode> {
    let vessel = load_vessel(&args.vessel)?;
    let known = parameters(&vessel);
    if args.list_parameters {
        for (path, value) in &known {
            writeln!(out, "{path} = {value}")?;
        }
        return Ok(ExitCode::SUCCESS);
    }
    let design: Design = args.design.parse().map_err(|e| anyhow!("--design: {e}"))?;
    let axes = args
        .vary
        .iter()
        .map(|t| axis(t))
        .collect::<Result<Vec<_>>>()?;
    let links = args
        .links
        .iter()
        .map(|t| link(t))
        .collect::<Result<Vec<_>>>()?;
    // an unknown path fails the study at once, naming the paths near it
    let paths = axes.iter().map(|a| a.path.as_str());
    check_paths(&vessel, paths.chain(links.iter().map(|l| l.path.as_str()))).map_err(|e| {
        anyhow!(
            "{e} (dpcap study --vessel {} --list-parameters lists them)",
            args.vessel
        )
    })?;
    let objective = objective(&args, &vessel)?;
    let target = args
        .target
        .as_deref()
        .map(|t| Target::for_objective(t, objective.name()))
        .transpose()
        .map_err(|e| anyhow!("--target: {e}"))?;
    let study = Study {
        design,
        axes,
        links,
        objective,
        target,
        resolution: args.resolution,
    };
    study
        .check_resolution()
        .map_err(|e| anyhow!("--resolution: {e}"))?;
    let r = run_study(&vessel, &study, &AllVariants).map_err(|e| anyhow!("--vary: {e}"))?;
    match args.format {
        StudyFormat::Json => writeln!(out, "{}", serde_json::to_string_pretty(&r)?)?,
        StudyFormat::Csv => out.push_str(&r.to_csv()),
        StudyFormat::Parquet => write_binary(&records_parquet(&r.records())?)?,
        StudyFormat::Table => out.push_str(&table(&r)),
    }
    if let Some(dir) = &args.plot {
        for file in crate::study_plots::plot_study(&r, dir)? {
            eprintln!("wrote {}", file.display());
        }
    }
    if let Some(path) = &args.report {
        let html = crate::study_report::study_html(&r)?;
        std::fs::write(path, html).map_err(|e| anyhow!("--report {}: {e}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// The objective `--objective` names, with its flags' options (checked under their flags).
fn objective(args: &StudyArgs, vessel: &dpcap_shared::Vessel) -> Result<Objective> {
    // a weather source or a relation that the objective would not read is refused, not ignored
    let misfit = match args.objective.as_str() {
        "operability" => args.relation.given(),
        "level2-site" => args.weather.given(),
        _ => args.weather.given().or(args.relation.given()),
    };
    if let Some(flag) = misfit {
        return Err(anyhow!(
            "{flag}: the {} objective does not take it (operability takes a weather source, \
             level2-site a relation)",
            args.objective
        ));
    }
    let load = &args.load;
    let site = crate::site::site_options(load)?;
    let objective = match args.objective.as_str() {
        "level1" => Objective::Level1 {
            options: Level1Options {
                edition: site.edition,
                dynamic_factor: load.dynamic_factor,
                directions_deg: parse_list(args.relation.directions())
                    .map_err(|e| anyhow!("--directions: {e}"))?,
            },
            details: !args.no_details,
        },
        "operability" => {
            let request = OperabilityRequest {
                headings_deg: crate::site::headings(load)?,
                failures: load.failures,
                options: OperabilityOptions {
                    utilisation_limit: load.utilisation_limit,
                    window_hours: None,
                    sector_deg: None,
                },
            };
            request.check().map_err(|e| crate::site::flag_errors(&e))?;
            let weather = match crate::site::read_weather(&args.weather)? {
                crate::site::SiteWeather::Hindcast { series, .. } => {
                    StudyWeather::Hindcast { series }
                }
                crate::site::SiteWeather::Scatter { cells, .. } => StudyWeather::Scatter { cells },
            };
            Objective::Operability(OperabilitySpec {
                site,
                headings_deg: request.headings_deg,
                failures: request.failures,
                utilisation_limit: request.options.utilisation_limit,
                weather,
            })
        }
        "level2-site" => {
            let q = crate::site::site_question(&args.relation)?;
            Objective::Level2Site(Level2SiteSpec {
                site,
                // a file's rows; none (Table 2-1) keeps the objective as the API plans it
                relation: args.relation.given().map(|_| q.relation.rows()),
                offsets: q.offsets,
                directions_deg: q.directions,
                failures: load.failures,
            })
        }
        "level3" => Objective::Level3 {
            options: args
                .level3
                .options(vessel, args.relation.directions(), load.failures)?,
        },
        other => {
            return Err(anyhow!(
                "--objective: '{other}' is not level1, operability, level2-site or level3"
            ));
        }
    };
    if matches!(
        objective,
        Objective::Operability(_) | Objective::Level2Site(_)
    ) {
        // the base vessel and the options once, under their flags, before any variant
        SiteModel::new(vessel, site).map_err(|e| crate::site::site_error(&vessel.name, e))?;
    }
    Ok(objective)
}

/// What the variants are judged by, in words.
pub(crate) fn judged_by(r: &StudyReport) -> &'static str {
    match r.objective.as_str() {
        "operability" => "operability at the site",
        "level2-site" => "DNV-ST-0111 Level 2-Site",
        "level3" => "DNV-ST-0111 Level 3",
        _ => "DNV-ST-0111 Level 1",
    }
}

/// A variant's answer in a few words: its notation, its share or its winds, else its status.
pub(crate) fn result_text(v: &Variant) -> String {
    if let Some((notation, _)) = v.numbers() {
        return notation.to_string();
    }
    if let Some(o) = &v.operability {
        return format!("{:.1} % workable at the best heading", 100.0 * o.share());
    }
    match v
        .level2_site
        .as_ref()
        .map(|l| (l.mean_mps(), l.least_mps()))
    {
        Some((Some(mean), Some(least))) => {
            format!("limiting wind {mean:.2} m/s mean, {least:.2} m/s least")
        }
        _ => v.status.clone(),
    }
}

fn table(r: &StudyReport) -> String {
    let mut s = format!(
        "{} study of {} ({} variants, edition {})\n",
        judged_by(r),
        r.vessel,
        r.variants.len(),
        r.edition.as_str()
    );
    for v in &r.variants {
        let values: Vec<String> = v.values.iter().map(|(p, x)| format!("{p} = {x}")).collect();
        let result = result_text(v);
        let power = v
            .installed_power_kw
            .map_or(String::new(), |p| format!("  ({p:.0} kW)"));
        let _ = writeln!(s, "{}{power}: {result}", values.join(", "));
    }
    if let Some(l) = &r.least {
        let _ = match (l.value, &l.reason) {
            (Some(v), _) => writeln!(s, "least value meeting the target: {v}{}", l.qualifiers()),
            (None, Some(reason)) => writeln!(s, "no least value: {reason}"),
            (None, None) => Ok(()),
        };
    }
    if let Some(p) = &r.least_power {
        let _ = match (p.variant, p.installed_power_kw) {
            (Some(k), Some(kw)) => writeln!(
                s,
                "least installed power meeting the target: {kw:.0} kW (variant {k}; {} of {} meet it)",
                p.meeting,
                r.variants.len()
            ),
            _ => writeln!(s, "no least power: no variant meets the target"),
        };
    }
    let _ = writeln!(
        s,
        "Pareto front (installed power against the {}): variants {:?}",
        r.figure.label, r.pareto
    );
    if let Some(t) = &r.tornado {
        let mps = |x: Option<f64>| x.map_or("-".to_string(), |x| format!("{x:.2}"));
        let unit = &r.figure.unit;
        let _ = writeln!(s, "tornado around the base ({} {unit}):", mps(t.base_mps));
        for b in &t.bars {
            let _ = writeln!(
                s,
                "  {}: {} at {}, {} at {} (swing {} {unit})",
                b.path,
                mps(b.low_mps),
                b.low_value,
                mps(b.high_mps),
                b.high_value,
                mps(b.swing_mps)
            );
        }
    }
    s
}
