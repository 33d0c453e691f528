//! `dpcap study --plot DIR`: a study's charts as SVG. The objective against the first axis (the
//! DP numbers A to D with the target's, and the mean limiting wind intact and in the worst case),
//! a heat map over two axes, the Pareto front of installed power against the capability figure,
//! and a tornado design's bars.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use dpcap_shared::capability::level1::results::Numbers;
use dpcap_shared::capability::study::searches::{figure, mean, mean_limits};
use dpcap_shared::capability::study::{StudyReport, Tornado, Variant};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::plot::{Line, Panel, min_max, palette, stacked_on, stacked_size};

/// The charts that fit the study, as (file name, SVG): the objective against the axis (one
/// axis), a heat map (two axes), the Pareto front, the tornado (a tornado design).
pub fn study_charts(r: &StudyReport) -> Result<Vec<(&'static str, String)>> {
    let mut charts = vec![];
    if r.axes.len() == 1 && r.tornado.is_none() {
        let chart = match r.objective.as_str() {
            "level1" | "level3" => axis_chart(r)?,
            _ => site_axis_chart(r)?,
        };
        charts.push(("study-axis.svg", chart));
    }
    if r.axes.len() == 2 && r.tornado.is_none() {
        charts.push(("study-heatmap.svg", heat_map(r)?));
    }
    charts.push(("study-pareto.svg", pareto_chart(r)?));
    if let Some(t) = &r.tornado {
        charts.push(("study-tornado.svg", tornado_chart(r, t)?));
    }
    Ok(charts)
}

/// Writes the charts into `dir`; returns the files written.
pub fn plot_study(r: &StudyReport, dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    study_charts(r)?
        .into_iter()
        .map(|(name, svg)| {
            let path = dir.join(name);
            std::fs::write(&path, svg).with_context(|| format!("writing {}", path.display()))?;
            Ok(path)
        })
        .collect()
}

/// An SVG of `size` px, white, its `title` along the top and the rest drawn by `draw`.
fn titled_svg(
    size: (u32, u32),
    title: &str,
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<()>,
) -> Result<String> {
    svg(size, |root| {
        root.fill(&WHITE)?;
        let (top, body) = root.split_vertically(50);
        top.titled(title, ("sans-serif", 20))?;
        draw(&body)
    })
}

/// An SVG drawn by `draw` on a canvas of `size` px.
fn svg(
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<()>,
) -> Result<String> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        draw(&root)?;
        root.present()?;
    }
    Ok(out)
}

/// (axis value, figure) of the variants that have one, by axis value.
fn along(r: &StudyReport, figure: impl Fn(&Variant) -> Option<f64>) -> Vec<(f64, f64)> {
    let path = &r.axes[0].path;
    let mut points: Vec<(f64, f64)> = r
        .variants
        .iter()
        .filter_map(|v| Some((*v.values.get(path)?, figure(v)?)))
        .collect();
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    points
}

fn axis_chart(r: &StudyReport) -> Result<String> {
    let numbers = |v: &Variant| v.numbers().map(|(_, n)| n);
    let mut dp = vec![];
    let (lo, hi) = r.axes[0].range();
    for (k, name) in ["A", "B", "C", "D"].iter().enumerate() {
        let get = |n: Numbers| [Some(n.a), Some(n.b), n.c, n.d][k];
        let points = along(r, |v| numbers(v).and_then(get).map(f64::from));
        if points.is_empty() {
            continue;
        }
        dp.push(Line {
            label: (*name).to_string(),
            color: palette(k),
            points,
        });
        let wanted = r
            .target
            .as_ref()
            .and_then(|t| t.notation())
            .and_then(|t| match *name {
                "A" => Some(t.a),
                "B" => Some(t.b),
                "C" => t.c,
                _ => t.d,
            });
        if let Some(w) = wanted.filter(|w| *w > 0) {
            dp.push(Line {
                label: format!("target {name} = {w}"),
                color: lighter(palette(k)),
                points: vec![(lo, f64::from(w)), (hi, f64::from(w))],
            });
        }
    }
    let wind = vec![
        Line {
            label: "intact".into(),
            color: palette(0),
            points: along(r, |v| mean_limits(v).map(|m| m.0)),
        },
        Line {
            label: "worst case".into(),
            color: palette(1),
            points: along(r, |v| mean_limits(v).and_then(|m| m.1)),
        },
    ];
    let panels = [
        Panel {
            y_label: "DP number".into(),
            lines: dp,
        },
        Panel {
            y_label: "mean limiting wind, m/s".into(),
            lines: wind,
        },
    ];
    let title = format!(
        "{}: {} against {}",
        r.vessel,
        crate::study::judged_by(r),
        r.axes[0].path
    );
    svg(stacked_size(&panels), |root| {
        stacked_on(root, &title, &r.axes[0].path, &panels)
    })
}

/// A site objective's figures against the first axis, intact and in the worst case: the
/// best-heading workable share (operability) or the mean limiting wind (Level 2-Site).
fn site_axis_chart(r: &StudyReport) -> Result<String> {
    let (intact, worst) = match r.objective.as_str() {
        "operability" => {
            let o = |v: &Variant| v.operability.clone();
            (
                along(r, |v| o(v).map(|o| o.intact.best_heading)),
                along(r, |v| o(v)?.worst_case.map(|w| w.best_heading)),
            )
        }
        _ => (
            along(r, |v| mean(&v.level2_site.as_ref()?.intact)),
            along(r, |v| {
                mean(&v.level2_site.as_ref()?.worst_case.as_ref()?.limit_wind_mps)
            }),
        ),
    };
    let mut lines = vec![Line {
        label: "intact".into(),
        color: palette(0),
        points: intact,
    }];
    if !worst.is_empty() {
        lines.push(Line {
            label: "worst case".into(),
            color: palette(1),
            points: worst,
        });
    }
    let panels = [Panel {
        y_label: r.figure.label.clone(),
        lines,
    }];
    let title = format!("{}: {} against {}", r.vessel, r.objective, r.axes[0].path);
    svg(stacked_size(&panels), |root| {
        stacked_on(root, &title, &r.axes[0].path, &panels)
    })
}

/// Half way to white: a target line beside its number's.
fn lighter(c: RGBColor) -> RGBColor {
    let half = |x: u8| ((u16::from(x) + 255) / 2) as u8;
    RGBColor(half(c.0), half(c.1), half(c.2))
}

/// A blue (low) to red (high) scale on [0, 1].
fn heat(u: f64) -> RGBColor {
    let u = u.clamp(0.0, 1.0);
    let mix = |a: f64, b: f64| (a + (b - a) * u).round() as u8;
    RGBColor(mix(49.0, 215.0), mix(130.0, 48.0), mix(189.0, 39.0))
}

/// The capability figure over the two axes' grid, each cell labelled with its D number.
fn heat_map(r: &StudyReport) -> Result<String> {
    let (xs, ys) = (&r.axes[0].values, &r.axes[1].values);
    let cells: Vec<(usize, usize, Option<f64>, String)> = r
        .variants
        .iter()
        .filter_map(|v| {
            let i = xs
                .iter()
                .position(|x| Some(x) == v.values.get(&r.axes[0].path))?;
            let j = ys
                .iter()
                .position(|y| Some(y) == v.values.get(&r.axes[1].path))?;
            let label = match v.numbers() {
                Some((_, n)) => n.d.map_or("NA".into(), |d| d.to_string()),
                None => figure(v).map_or("-".to_string(), |f| format!("{f:.2}")),
            };
            Some((i, j, figure(v), label))
        })
        .collect();
    let (lo, hi) = min_max(cells.iter().filter_map(|c| c.2)).unwrap_or((0.0, 0.0));
    let label = if matches!(r.objective.as_str(), "level1" | "level3") {
        "D"
    } else {
        "value"
    };
    let title = format!(
        "{}: {} (colour) and {label} (label)",
        r.vessel, r.figure.label
    );
    titled_svg((900, 760), &title, |body| {
        let mut chart = ChartBuilder::on(body)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..xs.len() as f64, 0.0..ys.len() as f64)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(r.axes[0].path.as_str())
            .y_desc(r.axes[1].path.as_str())
            .x_labels(xs.len().min(12))
            .y_labels(ys.len().min(12))
            .x_label_formatter(&|x| label_at(xs, *x))
            .y_label_formatter(&|y| label_at(ys, *y))
            .draw()?;
        for (i, j, figure, label) in &cells {
            let (x, y) = (*i as f64, *j as f64);
            let color = figure.map_or(RGBColor(220, 220, 220), |f| {
                heat(if hi > lo { (f - lo) / (hi - lo) } else { 0.5 })
            });
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x, y), (x + 1.0, y + 1.0)],
                color.filled(),
            )))?;
            chart.draw_series(std::iter::once(Text::new(
                label.clone(),
                (x + 0.42, y + 0.62),
                ("sans-serif", 14).into_font().color(&WHITE),
            )))?;
        }
        Ok(())
    })
}

/// The value of a grid cell's centre on an axis of cells.
fn label_at(values: &[f64], at: f64) -> String {
    let k = at.floor() as usize;
    values.get(k).map_or(String::new(), |v| format!("{v}"))
}

/// Every variant's (installed power, capability figure), the front joined.
fn pareto_chart(r: &StudyReport) -> Result<String> {
    let point = |v: &Variant| Some((v.installed_power_kw?, figure(v)?));
    let all: Vec<(f64, f64)> = r.variants.iter().filter_map(point).collect();
    let front: Vec<(f64, f64)> = r
        .pareto
        .iter()
        .filter_map(|&k| point(r.variants.get(k)?))
        .collect();
    let span = |f: fn(&(f64, f64)) -> f64| match min_max(all.iter().map(f)) {
        Some((a, b)) => {
            // a share spans at most 1: pad it by a hundredth, winds and powers by a unit
            let least = if r.figure.unit == "share" { 0.01 } else { 1.0 };
            let pad = ((b - a) * 0.08).max(least);
            (a - pad, b + pad)
        }
        None => (0.0, 1.0),
    };
    let ((x0, x1), (y0, y1)) = (span(|p| p.0), span(|p| p.1));
    let title = format!(
        "{}: installed power against capability (Pareto front)",
        r.vessel
    );
    titled_svg((900, 640), &title, |body| {
        let mut chart = ChartBuilder::on(body)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc("installed thruster power, kW")
            .y_desc(r.figure.label.as_str())
            .draw()?;
        let grey = RGBColor(150, 150, 150);
        chart
            .draw_series(all.iter().map(|&p| Circle::new(p, 3, grey.filled())))?
            .label("variants")
            .legend(move |(x, y)| Circle::new((x + 10, y), 3, grey.filled()));
        let red = palette(1);
        chart
            .draw_series(LineSeries::new(front.clone(), red.stroke_width(2)))?
            .label("Pareto front")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], red.stroke_width(2)));
        chart.draw_series(front.iter().map(|&p| Circle::new(p, 5, red.filled())))?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
        Ok(())
    })
}

/// Each axis's bar from its low to its high value's figure around the base's, widest on top.
fn tornado_chart(r: &StudyReport, t: &Tornado) -> Result<String> {
    let base = t.base_mps.unwrap_or(0.0);
    let ends = t
        .bars
        .iter()
        .flat_map(|b| [b.low_mps, b.high_mps])
        .flatten()
        .chain([base]);
    let (lo, hi) = min_max(ends).unwrap_or((base, base));
    let pad = ((hi - lo) * 0.1).max(0.1);
    let n = t.bars.len() as f64;
    let title = format!(
        "{}: sensitivity of the {} (base {base:.2} {})",
        r.vessel, r.figure.label, r.figure.unit
    );
    titled_svg((960, 120 + 70 * t.bars.len() as u32), &title, |body| {
        let mut chart = ChartBuilder::on(body)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(230)
            .build_cartesian_2d((lo - pad)..(hi + pad), 0.0..n)?;
        let names: Vec<String> = t.bars.iter().map(|b| b.path.clone()).collect();
        chart
            .configure_mesh()
            .disable_y_mesh()
            .x_desc(r.figure.label.as_str())
            .y_labels(t.bars.len())
            .y_label_formatter(&|y| {
                let k = (n - y.floor() - 1.0) as usize;
                names.get(k).cloned().unwrap_or_default()
            })
            .draw()?;
        for (k, b) in t.bars.iter().enumerate() {
            let y = n - k as f64 - 1.0;
            for (end, value, color) in [
                (b.low_mps, b.low_value, palette(0)),
                (b.high_mps, b.high_value, palette(1)),
            ] {
                let Some(end) = end else { continue };
                chart.draw_series(std::iter::once(Rectangle::new(
                    [(base, y + 0.2), (end, y + 0.8)],
                    color.mix(0.8).filled(),
                )))?;
                chart.draw_series(std::iter::once(Text::new(
                    format!("{value}"),
                    (end, y + 0.5),
                    ("sans-serif", 13).into_font(),
                )))?;
            }
        }
        chart.draw_series(LineSeries::new(vec![(base, 0.0), (base, n)], BLACK))?;
        Ok(())
    })
}
