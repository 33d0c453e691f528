//! `dpcap simulate`: one scenario, its summary, time series and the paper's figures.

use std::path::Path;

use anyhow::{Context, Result, bail};
use dpcap_shared::simulation::builtin_scenarios::{builtin_scenario, builtin_scenario_names};
use dpcap_shared::simulation::runner::{Run, simulate};
use dpcap_shared::simulation::scenario::Scenario;
use dpcap_shared::vessel::Vessel;

use crate::figures::write_figures;
use crate::vessels::load_vessel;

/// A built-in scenario by name, else a scenario file (TOML, or JSON by extension).
pub fn load_scenario(name_or_path: &str) -> Result<Scenario> {
    if let Some(s) = builtin_scenario(name_or_path) {
        return Ok(s);
    }
    let path = Path::new(name_or_path);
    if !path.exists() {
        bail!(
            "unknown scenario '{name_or_path}': not a built-in scenario ({}) and no such file",
            builtin_scenario_names().join(", ")
        );
    }
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let is_json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let scenario: Scenario = if is_json {
        let de = &mut serde_json::Deserializer::from_str(&text);
        serde_path_to_error::deserialize(de)
            .map_err(|e| anyhow::anyhow!("{}: {}", e.path(), e.inner()))?
    } else {
        toml::from_str(&text).map_err(|e| anyhow::anyhow!("{e}"))?
    };
    scenario
        .validate()
        .map_err(|e| anyhow::anyhow!("scenario {}:\n{e}", path.display()))?;
    Ok(scenario)
}

pub struct Outputs {
    pub vessel: Vessel,
    pub scenario: Scenario,
    pub run: Run,
    pub files: Vec<String>,
}

/// Runs the scenario and writes summary.json, timeseries.csv (and timeseries.json when asked)
/// into `out`, and the figures into `plot_dir`.
pub fn run(
    scenario: &str,
    vessel: Option<&str>,
    out: &Path,
    json_series: bool,
    plot_dir: Option<&Path>,
) -> Result<Outputs> {
    let scenario = load_scenario(scenario)?;
    let vessel = load_vessel(vessel.unwrap_or(&scenario.vessel))?;
    let run = simulate(&vessel, &scenario)?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut files = vec![];
    let summary = serde_json::json!({
        "scenario": scenario.name,
        "vessel": vessel.name,
        "summary": run.summary,
    });
    write(out, "summary.json", &format!("{summary:#}\n"), &mut files)?;
    write(out, "timeseries.csv", &run.series.to_csv(), &mut files)?;
    if json_series {
        write(
            out,
            "timeseries.json",
            &run.series.to_json().to_string(),
            &mut files,
        )?;
    }
    if let Some(dir) = plot_dir {
        for f in write_figures(dir, &vessel, &scenario, &run)? {
            files.push(dir.join(f).display().to_string());
        }
    }
    Ok(Outputs {
        vessel,
        scenario,
        run,
        files,
    })
}

fn write(dir: &Path, name: &str, text: &str, files: &mut Vec<String>) -> Result<()> {
    let path = dir.join(name);
    std::fs::write(&path, text).with_context(|| format!("writing {}", path.display()))?;
    files.push(path.display().to_string());
    Ok(())
}
