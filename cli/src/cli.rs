//! The `dpcap` command line.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, anyhow, bail};
use clap::{Args, Parser, Subcommand, ValueEnum};
use dpcap_shared::allocation::Allocation;
use dpcap_shared::dynamic_capability::CaseSettings;
use dpcap_shared::ranges::{parse_list, parse_triple};
use dpcap_shared::scenario::{Criteria, ThrusterStart};
use dpcap_shared::sweep::SweepSpec;
use dpcap_shared::validation::ValidationErrors;
use dpcap_shared::vessel::{VesselError, builtin_names};
use dpcap_shared::{Allocator, StaticOptions, StaticPolar, Vessel, static_polar};
use plotters::style::RGBColor;
use serde_json::json;

use crate::plot::{PolarTrace, polar_svg};

#[derive(Parser, Debug)]
#[command(
    name = "dpcap",
    version,
    about = "DP capability of a vessel: static polars, allocation, simulation"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Show, check or list vessel definitions.
    Vessel {
        #[command(subcommand)]
        command: VesselCommand,
    },
    /// Allocate one force demand tau_R = X,Y,N (N, N, N m) to the thrusters.
    Allocate {
        /// Built-in vessel name or vessel file (TOML, or JSON by extension).
        #[arg(long, default_value = "tug-model")]
        vessel: String,
        /// Demand X,Y,N in N, N, N m (body frame: x forward, y starboard).
        #[arg(long, allow_hyphen_values = true)]
        tau: String,
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Static DP capability polar: the limit wind speed per direction.
    Static {
        #[arg(long, default_value = "tug-model")]
        vessel: String,
        /// Directions the environment comes from, deg: FROM:TO:STEP or a comma list.
        #[arg(long, default_value = "0:350:10")]
        directions: String,
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
        /// Also write the polar as an SVG plot.
        #[arg(long)]
        plot: Option<PathBuf>,
        /// Add the DNV-ST-0111 Level 1 current and waves that go with each wind speed.
        #[arg(long)]
        current_and_waves: bool,
        /// Factor on the environmental load (DNV Level 1: 1.25).
        #[arg(long, default_value_t = 1.0)]
        dynamic_allowance: f64,
    },
    /// Run one scenario (built-in name or file): summary.json, timeseries.csv and figures.
    Simulate {
        #[arg(long)]
        scenario: String,
        /// Vessel (built-in name or file) instead of the scenario's own.
        #[arg(long)]
        vessel: Option<String>,
        /// Directory for summary.json and timeseries.csv (and timeseries.json with --format json).
        #[arg(long, default_value = ".")]
        out: PathBuf,
        #[arg(long, value_enum, default_value_t = SeriesFormat::Json)]
        format: SeriesFormat,
        /// Directory for the SVG figures (the paper's Figures 4-14).
        #[arg(long)]
        plot: Option<PathBuf>,
    },
    /// List the built-in scenarios.
    Scenarios,
    /// Submit a sweep job to a dpcap-server and follow its progress.
    Submit {
        #[arg(long, default_value = "http://127.0.0.1:8080")]
        server: String,
        #[arg(long, default_value = "tug-model")]
        vessel: String,
        /// Mean wind speeds, kn: FROM:TO:STEP or a comma list.
        #[arg(long, default_value = "6:15:1")]
        speeds: String,
        #[arg(long, default_value = "0:180:10")]
        directions: String,
        #[arg(long, default_value_t = 600.0)]
        duration: f64,
        #[arg(long, default_value_t = 1)]
        seeds: u64,
        /// Adaptive search per direction to this resolution, kn, instead of the speed grid.
        #[arg(long, num_args = 0..=1, default_missing_value = "0.1")]
        adaptive: Option<f64>,
        /// Run this scenario (a built-in name, or a scenario JSON file) instead of a sweep.
        #[arg(long)]
        scenario: Option<String>,
        /// Return once accepted instead of following the job.
        #[arg(long)]
        no_follow: bool,
        /// The server's bearer token, if it has one.
        #[arg(long, env = "DPCAP_TOKEN", hide_env_values = true)]
        token: Option<String>,
    },
    /// Fetch a job's results from a dpcap-server.
    Results {
        job: i64,
        #[arg(long, default_value = "http://127.0.0.1:8080")]
        server: String,
        /// The static and dynamic polar.
        #[arg(long, conflicts_with_all = ["cases", "timeseries"])]
        polar: bool,
        /// Every case's summary.
        #[arg(long, conflicts_with = "timeseries")]
        cases: bool,
        /// One case's time series, by case number.
        #[arg(long)]
        timeseries: Option<i64>,
        #[arg(long, value_enum, default_value_t = SeriesFormat::Json)]
        format: SeriesFormat,
    },
    /// Static and dynamic DP capability: a wind speed x direction grid of station-keeping runs.
    Sweep(SweepArgs),
}

#[derive(Args, Debug)]
struct SweepArgs {
    #[arg(long, default_value = "tug-model")]
    vessel: String,
    /// Mean wind speeds, kn: FROM:TO:STEP or a comma list.
    #[arg(long, default_value = "6:15:1")]
    speeds: String,
    /// Directions the wind comes from, deg.
    #[arg(long, default_value = "0:180:10")]
    directions: String,
    /// Length of each run, s.
    #[arg(long, default_value_t = 600.0)]
    duration: f64,
    /// Instead of the grid: adaptive search per direction to this resolution, kn (0.1 when
    /// given without a value).
    #[arg(long, num_args = 0..=1, default_missing_value = "0.1")]
    adaptive: Option<f64>,
    /// Gust seeds per case (the worst is taken).
    #[arg(long, default_value_t = 1)]
    seeds: u64,
    /// Integration step, s.
    #[arg(long, default_value_t = 0.02)]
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
enum SeriesFormat {
    Json,
    Csv,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum Start {
    Idle,
    Balanced,
}

#[derive(Subcommand, Debug)]
enum VesselCommand {
    /// Print a whole vessel definition.
    Show {
        /// Built-in vessel name or vessel file.
        vessel: String,
        #[arg(long, value_enum, default_value_t = VesselFormat::Toml)]
        format: VesselFormat,
    },
    /// Validate a vessel file; exit 1 on any error.
    Check { file: PathBuf },
    /// List the built-in vessels.
    List,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum Format {
    Json,
    Csv,
    Table,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum VesselFormat {
    Json,
    Toml,
}

/// A scenario job: a built-in scenario by name, or the document of a scenario file.
fn scenario_job(name_or_path: &str, vessel: &str) -> Result<serde_json::Value> {
    let scenario = if dpcap_shared::builtin_scenarios::builtin_scenario(name_or_path).is_some() {
        serde_json::json!(name_or_path)
    } else {
        serde_json::to_value(crate::simulate::load_scenario(name_or_path)?)?
    };
    Ok(serde_json::json!({"kind": "scenario", "scenario": scenario, "vessel": vessel}))
}

/// Entry point: parses arguments, runs, prints errors as `error: ...` with exit code 1.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// Writes the command's output; a reader that went away (`dpcap ... | head`) is not an error.
fn emit(text: &str) -> Result<()> {
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}

fn run(cli: Cli) -> Result<ExitCode> {
    let mut out = String::new();
    let code = execute(cli, &mut out)?;
    emit(&out)?;
    Ok(code)
}

fn execute(cli: Cli, out: &mut String) -> Result<ExitCode> {
    match cli.command {
        Command::Vessel { command } => vessel_command(command, out),
        Command::Allocate {
            vessel,
            tau,
            format,
        } => {
            let vessel = load_vessel(&vessel)?;
            let tau = parse_triple(&tau).map_err(|e| anyhow!("--tau: {e}"))?;
            let mut allocator = Allocator::new(&vessel)?;
            let allocation = allocator.allocate(tau)?;
            print_allocation(out, &vessel, &allocation, format)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Simulate {
            scenario,
            vessel,
            out: dir,
            format,
            plot,
        } => {
            let json = matches!(format, SeriesFormat::Json);
            let o =
                crate::simulate::run(&scenario, vessel.as_deref(), &dir, json, plot.as_deref())?;
            writeln!(out, "{}", serde_json::to_string_pretty(&o.run.summary)?)?;
            for f in o.files {
                eprintln!("wrote {f}");
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Submit {
            server,
            vessel,
            speeds,
            directions,
            duration,
            seeds,
            adaptive,
            scenario,
            no_follow,
            token,
        } => {
            let job = match scenario {
                Some(name) => scenario_job(&name, &vessel)?,
                None => {
                    let directions_deg =
                        parse_list(&directions).map_err(|e| anyhow!("--directions: {e}"))?;
                    let mut job = serde_json::json!({
                        "kind": "sweep", "vessel": vessel, "directions_deg": directions_deg,
                        "duration_s": duration, "seeds": seeds,
                    });
                    match adaptive {
                        Some(resolution) => job["adaptive"] = serde_json::json!(resolution),
                        None => {
                            let speeds_kn =
                                parse_list(&speeds).map_err(|e| anyhow!("--speeds: {e}"))?;
                            job["speeds_kn"] = serde_json::json!(speeds_kn);
                        }
                    }
                    job
                }
            };
            let last = crate::client::submit(&server, &job, !no_follow, token.as_deref())?;
            writeln!(out, "{last:#}")?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Results {
            job,
            server,
            polar,
            cases,
            timeseries,
            format,
        } => {
            let wanted = match (polar, cases, timeseries) {
                (_, _, Some(case)) => crate::client::Wanted::TimeSeries(case),
                (_, true, _) => crate::client::Wanted::Cases,
                _ => crate::client::Wanted::Polar,
            };
            let text =
                crate::client::results(&server, job, wanted, matches!(format, SeriesFormat::Csv))?;
            writeln!(out, "{}", text.trim_end())?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Scenarios => {
            for name in dpcap_shared::builtin_scenarios::builtin_scenario_names() {
                if let Some(s) = dpcap_shared::builtin_scenarios::builtin_scenario(&name) {
                    writeln!(out, "{name}\t{}", s.description)?;
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Sweep(args) => sweep_command(args, out),
        Command::Static {
            vessel,
            directions,
            format,
            plot,
            current_and_waves,
            dynamic_allowance,
        } => {
            let vessel = load_vessel(&vessel)?;
            let directions_deg =
                parse_list(&directions).map_err(|e| anyhow!("--directions: {e}"))?;
            let options = StaticOptions {
                directions_deg,
                current_and_waves,
                dynamic_allowance,
            };
            let polar = static_polar(&vessel, &options)?;
            print_polar(out, &polar, format)?;
            if let Some(path) = plot {
                plot_static(&polar, &path)?;
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn sweep_command(args: SweepArgs, out: &mut String) -> Result<ExitCode> {
    let spec = sweep_spec(&args)?;
    spec.validate().map_err(with_sweep_flags)?;
    let vessel = load_vessel(&args.vessel)?;
    if let Some(n) = args.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build_global()
            .map_err(|e| anyhow!("--threads: {e}"))?;
    }
    let output = crate::sweep::run(&vessel, &spec)?;
    print_sweep(out, &output, args.format)?;
    if let Some(path) = &args.plot {
        crate::sweep::plot(&output, path)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The sweep the flags ask for, not yet validated (the speeds are ignored when adaptive).
fn sweep_spec(args: &SweepArgs) -> Result<SweepSpec> {
    let speeds_kn = match args.adaptive {
        Some(_) => vec![],
        None => parse_list(&args.speeds).map_err(|e| anyhow!("--speeds: {e}"))?,
    };
    let directions_deg = parse_list(&args.directions).map_err(|e| anyhow!("--directions: {e}"))?;
    let settings = CaseSettings {
        duration_s: args.duration,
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
    };
    Ok(SweepSpec {
        speeds_kn,
        directions_deg,
        settings,
        adaptive_kn: args.adaptive,
        seeds: args.seeds,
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

fn vessel_command(command: VesselCommand, out: &mut String) -> Result<ExitCode> {
    match command {
        VesselCommand::Show { vessel, format } => {
            let v = load_vessel(&vessel)?;
            match format {
                VesselFormat::Json => writeln!(out, "{}", serde_json::to_string_pretty(&v)?)?,
                VesselFormat::Toml => out.push_str(&v.to_toml_string()),
            }
            Ok(ExitCode::SUCCESS)
        }
        VesselCommand::Check { file } => match read_vessel_file(&file) {
            Ok(v) => {
                writeln!(
                    out,
                    "{}: ok ('{}', {} thrusters)",
                    file.display(),
                    v.name,
                    v.thrusters.len()
                )?;
                Ok(ExitCode::SUCCESS)
            }
            Err(e) => {
                writeln!(out, "{}: invalid", file.display())?;
                for line in e.to_string().lines() {
                    writeln!(out, "  {line}")?;
                }
                Ok(ExitCode::FAILURE)
            }
        },
        VesselCommand::List => {
            for name in builtin_names() {
                let v = Vessel::builtin(name)?;
                writeln!(out, "{name}\t{}", v.description)?;
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// A built-in vessel by name, else a vessel file.
pub fn load_vessel(name_or_path: &str) -> Result<Vessel> {
    if builtin_names().contains(&name_or_path) {
        return Ok(Vessel::builtin(name_or_path)?);
    }
    let path = Path::new(name_or_path);
    if !path.exists() {
        bail!(
            "unknown vessel '{name_or_path}': not a built-in vessel ({}) and no such file",
            builtin_names().join(", ")
        );
    }
    read_vessel_file(path).with_context(|| format!("vessel file {}", path.display()))
}

fn read_vessel_file(path: &Path) -> Result<Vessel, anyhow::Error> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let is_json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let parsed: Result<Vessel, VesselError> = if is_json {
        Vessel::from_json_str(&text)
    } else {
        Vessel::from_toml_str(&text)
    };
    Ok(parsed?)
}

fn print_allocation(
    out: &mut String,
    vessel: &Vessel,
    a: &Allocation,
    format: Format,
) -> Result<()> {
    let rows: Vec<_> = vessel.thrusters.iter().zip(&a.thrusters).collect();
    match format {
        Format::Json => {
            let thrusters: Vec<_> = rows
                .iter()
                .map(|(t, s)| {
                    json!({"name": t.name, "thrust_n": s.thrust, "angle_deg": s.angle.to_degrees(), "fx_n": s.fx, "fy_n": s.fy})
                })
                .collect();
            let doc = json!({
                "vessel": vessel.name,
                "thrusters": thrusters,
                "delivered": a.delivered,
                "objective": a.objective,
                "saturated": a.saturated,
                "method": a.method,
            });
            writeln!(out, "{doc:#}")?;
        }
        Format::Csv => {
            writeln!(out, "name,thrust_n,angle_deg,fx_n,fy_n")?;
            for (t, s) in rows {
                writeln!(
                    out,
                    "{},{},{},{},{}",
                    t.name,
                    s.thrust,
                    s.angle.to_degrees(),
                    s.fx,
                    s.fy
                )?;
            }
        }
        Format::Table => {
            writeln!(
                out,
                "{:<20} {:>10} {:>10} {:>10} {:>10}",
                "thruster", "thrust N", "angle deg", "fx N", "fy N"
            )?;
            for (t, s) in rows {
                writeln!(
                    out,
                    "{:<20} {:>10.4} {:>10.2} {:>10.4} {:>10.4}",
                    t.name,
                    s.thrust,
                    s.angle.to_degrees(),
                    s.fx,
                    s.fy
                )?;
            }
            let [x, y, n] = a.delivered;
            writeln!(
                out,
                "delivered X {x:.4} N, Y {y:.4} N, N {n:.4} N m; objective {:.6}; saturated: {}",
                a.objective, a.saturated
            )?;
        }
    }
    Ok(())
}

fn print_polar(out: &mut String, polar: &StaticPolar, format: Format) -> Result<()> {
    match format {
        Format::Json => writeln!(out, "{}", serde_json::to_string_pretty(polar)?)?,
        Format::Csv => out.push_str(&polar.to_csv()),
        Format::Table => {
            writeln!(out, "static DP capability of {}", polar.vessel)?;
            writeln!(
                out,
                "{:>12} {:>12} {:>12}",
                "from deg", "limit kn", "limit m/s"
            )?;
            for i in 0..polar.directions_deg.len() {
                let cell = |v: Option<f64>| v.map_or("none".to_string(), |v| format!("{v:.2}"));
                writeln!(
                    out,
                    "{:>12} {:>12} {:>12}",
                    polar.directions_deg[i],
                    cell(polar.limit_wind_kn[i]),
                    cell(polar.limit_wind_mps[i])
                )?;
            }
        }
    }
    Ok(())
}

fn print_sweep(out: &mut String, s: &crate::sweep::SweepOutput, format: Format) -> Result<()> {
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

fn plot_static(polar: &StaticPolar, path: &Path) -> Result<()> {
    let points = polar
        .directions_deg
        .iter()
        .zip(&polar.limit_wind_kn)
        .map(|(&d, l)| (d, l.unwrap_or(f64::NAN)))
        .collect();
    let traces = [PolarTrace {
        label: "static limit wind speed",
        color: RGBColor(31, 119, 180),
        points,
    }];
    polar_svg(
        path,
        &format!("Static DP capability, {} (wind from, kn)", polar.vessel),
        "kn",
        &traces,
    )
}
