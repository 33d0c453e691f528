//! The `dpcap` command line.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Result, anyhow};
use clap::{Parser, Subcommand, ValueEnum};
use dpcap_shared::vessel::builtin_names;
use dpcap_shared::work::ranges::{parse_list, parse_triple};
use dpcap_shared::{Allocator, StaticOptions, Vessel, static_polar};

use crate::output::{Format, plot_static, print_allocation, print_polar};
use crate::sweep::SweepFlags;
use crate::vessels::{load_vessel, read_vessel_file};

#[derive(Parser, Debug)]
#[command(
    name = "dpcap",
    version,
    about = "DP capability of a vessel: static polars, allocation, simulation, DNV-ST-0111 Level 1"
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
        #[command(flatten)]
        sweep: SweepFlags,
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
        #[arg(long, conflicts_with_all = ["cases", "timeseries", "level3"])]
        polar: bool,
        /// A Level 3 study's progress and report (CSV: the report's table, once complete).
        #[arg(long, conflicts_with_all = ["cases", "timeseries"])]
        level3: bool,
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
    Sweep(crate::sweep::SweepArgs),
    /// DNV-ST-0111 Level 1 capability: DP numbers and limiting wind per direction, intact and per
    /// redundancy group lost, the notation DP capability-L1(A, B, C, D); plots and HTML report.
    Level1(crate::level1::Level1Args),
    /// DNV-ST-0111 Level 2 capability: Level 1's method with the vessel's own load coefficients
    /// (wind, current, wave drift) and a dynamic factor per load, DP capability-L2(A, B, C, D);
    /// Level 1 beside it and both methods' loads at Level 1's B and D numbers.
    Level2(crate::level2::Level2Args),
    /// A design study: the vessel's parameters varied by path (--vary, --link), each variant's
    /// Level 1 with its installed power and thrust; the least value that meets a target.
    Study(Box<crate::study::StudyArgs>),
    /// DNV-ST-0111 Level 3 capability: 3 h station-keeping runs per direction (gusts, slow wave
    /// drift, at least 3 seeds), intact and with each redundancy group lost during the run
    /// (--failures), the notation DP capability-L3(A, B, C, D); statistics at the limits.
    Level3(crate::level3::Level3Args),
    /// Thrust utilisation at one weather state (wind, waves and current from their own
    /// directions, an external force): per heading the whole, each thruster and each power
    /// pool, intact and per redundancy group lost; the best heading and the safe sectors.
    Utilisation(crate::site::UtilisationArgs),
    /// Operability over a hindcast: the share of hours workable per heading, at the best heading
    /// each hour (or within a sector), intact, per group lost and the worst case; by month;
    /// weather windows.
    Operability(crate::site::OperabilityArgs),
    /// The limiting wind per direction at a site: its own relation of wind to Hs, Tp and
    /// current (Table 2-1 without one), the waves and the current off the wind by offsets, an
    /// external force; intact, per group lost and the worst case (Level 2-Site with Level 1's
    /// loads: plots and tables, no numbers).
    Site(crate::site::SiteArgs),
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum SeriesFormat {
    Json,
    Csv,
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
enum VesselFormat {
    Json,
    Toml,
}

/// A scenario job: a built-in scenario by name, or the document of a scenario file.
fn scenario_job(name_or_path: &str, vessel: &str) -> Result<serde_json::Value> {
    let scenario =
        if dpcap_shared::simulation::builtin_scenarios::builtin_scenario(name_or_path).is_some() {
            serde_json::json!(name_or_path)
        } else {
            serde_json::to_value(crate::simulate::load_scenario(name_or_path)?)?
        };
    Ok(serde_json::json!({"kind": "scenario", "scenario": scenario, "vessel": vessel}))
}

/// A sweep job, its lists expanded here as `dpcap sweep` expands them.
fn sweep_job(vessel: &str, flags: &SweepFlags) -> Result<serde_json::Value> {
    let (speeds_kn, directions_deg) = flags.lists()?;
    let mut job = serde_json::json!({
        "kind": "sweep", "vessel": vessel, "directions_deg": directions_deg,
        "duration_s": flags.duration, "seeds": flags.seeds,
    });
    match flags.adaptive {
        Some(resolution) => job["adaptive"] = serde_json::json!(resolution),
        None => job["speeds_kn"] = serde_json::json!(speeds_kn),
    }
    Ok(job)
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
            sweep,
            scenario,
            no_follow,
            token,
        } => {
            let job = match scenario {
                Some(name) => scenario_job(&name, &vessel)?,
                None => sweep_job(&vessel, &sweep)?,
            };
            let last = crate::client::submit(&server, &job, !no_follow, token.as_deref())?;
            writeln!(out, "{last:#}")?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Results {
            job,
            server,
            polar,
            level3,
            cases,
            timeseries,
            format,
        } => {
            let wanted = match (polar, cases, timeseries) {
                (_, _, Some(case)) => crate::client::Wanted::TimeSeries(case),
                (_, true, _) => crate::client::Wanted::Cases,
                _ if level3 => crate::client::Wanted::Level3,
                _ => crate::client::Wanted::Polar,
            };
            let text =
                crate::client::results(&server, job, wanted, matches!(format, SeriesFormat::Csv))?;
            writeln!(out, "{}", text.trim_end())?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Scenarios => {
            for name in dpcap_shared::simulation::builtin_scenarios::builtin_scenario_names() {
                if let Some(s) =
                    dpcap_shared::simulation::builtin_scenarios::builtin_scenario(&name)
                {
                    writeln!(out, "{name}\t{}", s.description)?;
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Sweep(args) => crate::sweep::command(args, out),
        Command::Level1(args) => crate::level1::command(args, out),
        Command::Level2(args) => crate::level2::command(args, out),
        Command::Study(args) => crate::study::command(*args, out),
        Command::Level3(args) => crate::level3::command(args, out),
        Command::Utilisation(args) => crate::site::utilisation_command(args, out),
        Command::Operability(args) => crate::site::operability_command(args, out),
        Command::Site(args) => crate::site::site_command(args, out),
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
