//! `dpcap sweep`: the static polar beside the dynamic one from a grid (or an adaptive search) of
//! station-keeping runs on all cores.

use std::path::Path;
use std::sync::Mutex;
use std::time::Instant;

use anyhow::{Result, bail};
use dpcap_shared::dynamic_capability::{
    AdaptiveLimit, CaseResult, CaseSettings, grid_cases, grid_limits,
};
use dpcap_shared::vessel::Vessel;
use dpcap_shared::{StaticOptions, static_polar};
use indicatif::{ProgressBar, ProgressStyle};
use plotters::style::RGBColor;
use serde::Serialize;

use crate::plot::{PolarTrace, polar_svg};

#[derive(Debug, Serialize)]
pub struct SweepOutput {
    pub vessel: String,
    pub directions_deg: Vec<f64>,
    pub static_limit_kn: Vec<Option<f64>>,
    pub dynamic_limit_kn: Vec<Option<f64>>,
    pub cases: Vec<CaseResult>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adaptive: Option<Vec<AdaptiveJson>>,
    pub simulated_s: f64,
    pub wall_s: f64,
}

#[derive(Debug, Serialize)]
pub struct AdaptiveJson {
    pub direction_deg: f64,
    pub limit_kn: f64,
    pub failing_kn: f64,
    pub cases: usize,
    pub position_error_spread_m: f64,
}

pub struct SweepRequest<'a> {
    pub vessel: &'a Vessel,
    pub speeds_kn: Vec<f64>,
    pub directions_deg: Vec<f64>,
    pub settings: CaseSettings,
    pub adaptive: Option<f64>,
    pub seeds: u64,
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

pub fn run(request: &SweepRequest) -> Result<SweepOutput> {
    let v = request.vessel;
    if request.seeds == 0 || request.seeds > 100 {
        bail!("--seeds: must be between 1 and 100, got {}", request.seeds);
    }
    let started = Instant::now();
    let statics = static_polar(
        v,
        &StaticOptions {
            directions_deg: request.directions_deg.clone(),
            ..StaticOptions::default()
        },
    )?;
    let failures = Mutex::new(0usize);
    let (results, dynamic, adaptive) = match request.adaptive {
        None => {
            let cases = grid_cases(&request.speeds_kn, &request.directions_deg, request.seeds);
            let bar = progress(Some(cases.len() as u64));
            let done = |r: &CaseResult| {
                if !r.passed
                    && let Ok(mut f) = failures.lock()
                {
                    *f += 1;
                    bar.set_message(format!("{f} failed"));
                }
                bar.inc(1);
            };
            let results = dpcap_worker::run_cases(v, &request.settings, &cases, &done)?;
            bar.finish();
            let limits = grid_limits(&request.speeds_kn, &request.directions_deg, &results);
            (results, limits, None)
        }
        Some(resolution) => {
            if !(resolution.is_finite() && resolution > 0.0) {
                bail!("--adaptive: the resolution must be a number > 0 kn, got {resolution}");
            }
            let bar = progress(None);
            let done = |_: &CaseResult| bar.inc(1);
            let start: Vec<f64> = statics
                .limit_wind_kn
                .iter()
                .map(|l| l.unwrap_or(30.0))
                .collect();
            let found = dpcap_worker::adaptive_limits(
                v,
                &request.settings,
                &request.directions_deg,
                &start,
                resolution,
                request.seeds,
                &done,
            )?;
            bar.finish();
            let limits = found.iter().map(|a| Some(a.limit_kn)).collect();
            let results = found.iter().flat_map(|a| a.cases.clone()).collect();
            (results, limits, Some(found))
        }
    };
    Ok(SweepOutput {
        vessel: v.name.clone(),
        directions_deg: request.directions_deg.clone(),
        static_limit_kn: statics.limit_wind_kn,
        dynamic_limit_kn: dynamic,
        simulated_s: results.iter().map(|r| r.simulated_s).sum(),
        cases: results,
        adaptive: adaptive.map(|found: Vec<AdaptiveLimit>| {
            found
                .iter()
                .map(|a| AdaptiveJson {
                    direction_deg: a.direction_deg,
                    limit_kn: a.limit_kn,
                    failing_kn: a.failing_kn,
                    cases: a.cases.len(),
                    position_error_spread_m: a.position_error_spread_m,
                })
                .collect()
        }),
        wall_s: started.elapsed().as_secs_f64(),
    })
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
    let d = &output.directions_deg;
    let half = d.iter().all(|x| (0.0..=180.0).contains(x));
    let note = if half { ", 0-180 deg mirrored" } else { "" };
    let traces = [
        PolarTrace {
            label: "static",
            color: RGBColor(31, 119, 180),
            points: mirrored(d, &output.static_limit_kn),
        },
        PolarTrace {
            label: "dynamic",
            color: RGBColor(255, 127, 14),
            points: mirrored(d, &output.dynamic_limit_kn),
        },
    ];
    let title = format!(
        "Static and dynamic DP capability, {} (wind from, kn{note})",
        output.vessel
    );
    polar_svg(path, &title, "kn", &traces)
}
