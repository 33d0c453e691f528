//! The seed paper's Figures 4-14 from a run's time series, as SVG files.

use std::path::Path;

use anyhow::{Context, Result};
use dpcap_shared::estimates::DriveSpec;
use dpcap_shared::simulation::runner as simulation;
use dpcap_shared::simulation::runner::{Run, TimeSeries};
use dpcap_shared::simulation::scenario::Scenario;
use dpcap_shared::vessel::{ThrusterKind, Vessel};

use crate::plot::{Line, Panel, PathPlot, palette, path_svg, stacked_chart};

fn column<'a>(s: &'a TimeSeries, name: &str) -> Result<&'a [f64]> {
    s.column(name)
        .with_context(|| format!("time series has no channel {name}"))
}

fn line(
    s: &TimeSeries,
    x: &[f64],
    name: &str,
    label: &str,
    color: usize,
    scale: f64,
) -> Result<Line> {
    let y = column(s, name)?;
    Ok(Line {
        label: label.to_string(),
        color: palette(color),
        points: x.iter().zip(y).map(|(&t, &v)| (t, v * scale)).collect(),
    })
}

/// Writes every figure into `dir`; returns the files written.
pub fn write_figures(
    dir: &Path,
    vessel: &Vessel,
    scenario: &Scenario,
    run: &Run,
) -> Result<Vec<String>> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let dynamics = vessel.time_domain()?;
    let s = &run.series;
    let t = column(s, "t_s")?;
    let scales = simulation::scales(vessel);
    let (f, m) = (1.0 / scales.force, 1.0 / scales.moment);
    let mut written = vec![];
    let mut save = |name: &str| {
        written.push(name.to_string());
        dir.join(name)
    };

    let forces = [
        ("tau_r_x_n", "tau_d_x_n", "X*", f),
        ("tau_r_y_n", "tau_d_y_n", "Y*", f),
        ("tau_r_n_nm", "tau_d_n_nm", "N*", m),
    ];
    let panels = forces
        .iter()
        .map(|&(requested, delivered, label, scale)| {
            Ok(Panel {
                y_label: format!("{label} (non-dimensional)"),
                lines: vec![
                    line(s, t, requested, &format!("{label} requested"), 0, scale)?,
                    line(s, t, delivered, &format!("{label} delivered"), 1, scale)?,
                ],
            })
        })
        .collect::<Result<Vec<_>>>()?;
    stacked_chart(
        &save("forces.svg"),
        &format!(
            "{}: requested and delivered forces and moment",
            scenario.name
        ),
        "time (s)",
        &panels,
    )?;

    let azimuths: Vec<Panel> = vessel
        .thrusters
        .iter()
        .enumerate()
        .filter(|(_, th)| th.kind == ThrusterKind::Azimuth)
        .map(|(k, th)| {
            Ok(Panel {
                y_label: format!("{} (deg)", th.name),
                lines: vec![
                    line(
                        s,
                        t,
                        &format!("thrusters[{k}].azimuth_cmd_deg"),
                        "commanded",
                        0,
                        1.0,
                    )?,
                    line(
                        s,
                        t,
                        &format!("thrusters[{k}].azimuth_deg"),
                        "actual",
                        1,
                        1.0,
                    )?,
                ],
            })
        })
        .collect::<Result<_>>()?;
    stacked_chart(
        &save("azimuth.svg"),
        &format!("{}: azimuth angles", scenario.name),
        "time (s)",
        &azimuths,
    )?;

    // a DC motor's voltage over its limit; an electric drive's torque over its limit
    let drives = vessel
        .thrusters
        .iter()
        .enumerate()
        .map(|(k, th)| {
            let (channel, limit) = match &dynamics.thrusters[k].drive {
                DriveSpec::Dc(m) => ("voltage_v", m.voltage_limit),
                DriveSpec::Electric(d) => ("torque_nm", d.torque_limit),
            };
            line(
                s,
                t,
                &format!("thrusters[{k}].{channel}"),
                &th.name,
                k,
                1.0 / limit,
            )
        })
        .collect::<Result<Vec<_>>>()?;
    let panel = Panel {
        y_label: "voltage or torque / its limit".into(),
        lines: drives,
    };
    stacked_chart(
        &save("voltage.svg"),
        &format!(
            "{}: drive commands (DC voltage, electric torque)",
            scenario.name
        ),
        "time (s)",
        &[panel],
    )?;

    let thrusts = vessel
        .thrusters
        .iter()
        .enumerate()
        .map(|(k, th)| {
            line(
                s,
                t,
                &format!("thrusters[{k}].thrust_n"),
                &th.name,
                k,
                1.0 / dynamics.thrusters[k].max_thrust,
            )
        })
        .collect::<Result<Vec<_>>>()?;
    let panel = Panel {
        y_label: "thrust / T_max".into(),
        lines: thrusts,
    };
    stacked_chart(
        &save("thrust.svg"),
        &format!("{}: thrust", scenario.name),
        "time (s)",
        &[panel],
    )?;

    if let Some(w) = &scenario.environment.wind {
        let mean = dpcap_shared::base::units::knots_to_mps(w.speed_kn);
        if mean > 0.0 {
            let wind = line(s, t, "wind_speed_mps", "wind speed", 0, 100.0 / mean)?;
            let reference = Line {
                label: format!("mean {} kn", w.speed_kn),
                color: palette(1),
                points: vec![(t[0], 100.0), (t[t.len() - 1], 100.0)],
            };
            let panel = Panel {
                y_label: "wind speed (% of mean)".into(),
                lines: vec![wind, reference],
            };
            stacked_chart(
                &save("wind.svg"),
                &format!("{}: wind speed", scenario.name),
                "time (s)",
                &[panel],
            )?;
        }
    }

    let displacement = vec![
        Panel {
            y_label: "x / Loa".into(),
            lines: vec![line(s, t, "x_over_l", "x / Loa", 0, 1.0)?],
        },
        Panel {
            y_label: "y / Loa".into(),
            lines: vec![line(s, t, "y_over_l", "y / Loa", 1, 1.0)?],
        },
        Panel {
            y_label: "psi (deg)".into(),
            lines: vec![line(s, t, "psi_deg", "heading", 2, 1.0)?],
        },
    ];
    stacked_chart(
        &save("displacements.svg"),
        &format!("{}: displacements", scenario.name),
        "time (s)",
        &displacement,
    )?;

    let (x, y, psi) = (column(s, "x_m")?, column(s, "y_m")?, column(s, "psi_deg")?);
    let poses = (0..s.len())
        .map(|i| (x[i], y[i], psi[i].to_radians()))
        .collect();
    let criteria = scenario.criteria.clone().unwrap_or_default();
    let circle = match scenario.mode {
        dpcap_shared::simulation::scenario::Mode::StationKeeping { .. } => {
            let [cx, cy, _] = scenario.initial.pose;
            Some((
                (cx, cy),
                criteria.max_position_error_loa.min(5.0) * vessel.hull.loa,
            ))
        }
        _ => None,
    };
    let plot = PathPlot {
        title: &format!("{}: path", scenario.name),
        poses,
        loa: vessel.hull.loa,
        beam: vessel.hull.beam,
        circle,
    };
    path_svg(&save("path.svg"), &plot)?;
    Ok(written)
}
