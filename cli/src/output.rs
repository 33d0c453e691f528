//! What the commands print: tables, CSV and JSON, and the static polar's plot.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Result;
use clap::ValueEnum;
use dpcap_shared::allocation::paper::Allocation;
use dpcap_shared::{StaticPolar, Vessel};
use plotters::style::RGBColor;
use serde_json::json;

use crate::plot::{PolarTrace, polar_svg};

/// How a command prints its result.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Format {
    Json,
    Csv,
    Table,
}

pub fn print_allocation(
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

pub fn print_polar(out: &mut String, polar: &StaticPolar, format: Format) -> Result<()> {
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

pub fn plot_static(polar: &StaticPolar, path: &Path) -> Result<()> {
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
