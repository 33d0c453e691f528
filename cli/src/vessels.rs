//! Vessels as the commands name them: a built-in vessel's name or a vessel file (TOML, or JSON by
//! extension). Every subcommand and `cli.rs` load vessels from here.

use std::path::Path;

use anyhow::{Context, Result, bail};
use dpcap_shared::Vessel;
use dpcap_shared::vessel::{VesselError, builtin_names};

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

pub fn read_vessel_file(path: &Path) -> Result<Vessel, anyhow::Error> {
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
