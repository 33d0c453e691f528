//! SVG plots for the command line, drawn with plotters. Plotters has no polar axis, so the polar
//! plot maps (direction, speed) to the plane itself: 0 deg (head) up, clockwise, as a DP
//! capability plot is read.

use dpcap_shared::capability::level1::report::nice_step;
use std::path::Path;

use anyhow::{Context, Result};
use plotters::prelude::*;

/// One closed curve of a polar plot: label, colour, (direction deg, radius) points.
pub struct PolarTrace<'a> {
    pub label: &'a str,
    pub color: RGBColor,
    pub points: Vec<(f64, f64)>,
}

fn to_plane(direction_deg: f64, radius: f64) -> (f64, f64) {
    let a = direction_deg.to_radians();
    (radius * a.sin(), radius * a.cos())
}

/// Rings every `ring_step` up to the largest radius; traces closed when they go all the way round.
pub fn polar_svg(path: &Path, title: &str, unit: &str, traces: &[PolarTrace]) -> Result<()> {
    let largest = traces
        .iter()
        .flat_map(|t| t.points.iter().map(|p| p.1))
        .filter(|r| r.is_finite())
        .fold(0.0, f64::max);
    let ring_step = nice_step(largest);
    let outer = ((largest / ring_step).ceil().max(1.0)) * ring_step;
    let extent = outer * 1.18;
    let root = SVGBackend::new(path, (720, 760)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title_area, plot_area) = root.split_vertically(50);
    title_area.titled(title, ("sans-serif", 22))?;
    let mut chart = ChartBuilder::on(&plot_area)
        .margin(10)
        .build_cartesian_2d(-extent..extent, -extent..extent)?;
    let grid = RGBColor(200, 200, 200);
    for ring in 1..=((outer / ring_step).round() as usize) {
        let r = ring as f64 * ring_step;
        let circle: Vec<(f64, f64)> = (0..=360).map(|d| to_plane(f64::from(d), r)).collect();
        chart.draw_series(LineSeries::new(circle, grid))?;
        let (x, y) = to_plane(45.0, r);
        chart.draw_series(std::iter::once(Text::new(
            format!("{r} {unit}"),
            (x, y),
            ("sans-serif", 13)
                .into_font()
                .color(&RGBColor(110, 110, 110)),
        )))?;
    }
    for d in (0..360).step_by(30) {
        let d = f64::from(d);
        chart.draw_series(LineSeries::new(vec![(0.0, 0.0), to_plane(d, outer)], grid))?;
        let (x, y) = to_plane(d, outer * 1.09);
        let label = Text::new(
            format!("{d}°"),
            (x - outer * 0.03, y + outer * 0.02),
            ("sans-serif", 15).into_font(),
        );
        chart.draw_series(std::iter::once(label))?;
    }
    for t in traces {
        let mut pts: Vec<(f64, f64)> = t
            .points
            .iter()
            .filter(|p| p.1.is_finite())
            .map(|&(d, r)| to_plane(d, r))
            .collect();
        let span = t.points.last().map_or(0.0, |l| l.0) - t.points.first().map_or(0.0, |f| f.0);
        if span >= 300.0 && !pts.is_empty() {
            pts.push(pts[0]);
        }
        chart
            .draw_series(LineSeries::new(pts.clone(), t.color.stroke_width(3)))?
            .label(t.label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], t.color.stroke_width(3))
            });
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, t.color.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()?;
    root.present()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// One curve of a line chart.
pub struct Line {
    pub label: String,
    pub color: RGBColor,
    pub points: Vec<(f64, f64)>,
}

/// One panel of a stacked chart: its y-axis label and curves.
pub struct Panel {
    pub y_label: String,
    pub lines: Vec<Line>,
}

/// Colours for up to eight curves, then repeating.
pub fn palette(i: usize) -> RGBColor {
    const COLORS: [RGBColor; 8] = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(23, 190, 207),
    ];
    COLORS[i % COLORS.len()]
}

/// The least and the greatest of the finite values (None where there is none).
pub fn min_max(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.filter(|v| v.is_finite()).fold(None, |m, v| match m {
        None => Some((v, v)),
        Some((a, b)) => Some((v.min(a), v.max(b))),
    })
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let Some((lo, hi)) = min_max(values) else {
        return (-1.0, 1.0);
    };
    let pad = ((hi - lo) * 0.08).max(1e-6 * hi.abs().max(1.0)).max(1e-9);
    (lo - pad, hi + pad)
}

/// Panels stacked vertically over a shared x axis (time), each with its legend.
pub fn stacked_chart(path: &Path, title: &str, x_label: &str, panels: &[Panel]) -> Result<()> {
    let root = SVGBackend::new(path, stacked_size(panels)).into_drawing_area();
    stacked_on(&root, title, x_label, panels)?;
    root.present()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// The size of a stacked chart of `panels`, px.
pub fn stacked_size(panels: &[Panel]) -> (u32, u32) {
    (960, 90 + 260 * panels.len() as u32)
}

/// [`stacked_chart`] drawn on `root` (a file's or a string's SVG).
pub fn stacked_on(
    root: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    title: &str,
    x_label: &str,
    panels: &[Panel],
) -> Result<()> {
    root.fill(&WHITE)?;
    let (title_area, body) = root.split_vertically(50);
    title_area.titled(title, ("sans-serif", 22))?;
    let areas = body.split_evenly((panels.len(), 1));
    let all_x = panels
        .iter()
        .flat_map(|p| p.lines.iter().flat_map(|l| l.points.iter().map(|q| q.0)));
    let (x0, x1) = range(all_x);
    for (panel, area) in panels.iter().zip(areas) {
        let (y0, y1) = range(
            panel
                .lines
                .iter()
                .flat_map(|l| l.points.iter().map(|q| q.1)),
        );
        let mut chart = ChartBuilder::on(&area)
            .margin(12)
            .x_label_area_size(38)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(panel.y_label.as_str())
            .label_style(("sans-serif", 14))
            .draw()?;
        for line in &panel.lines {
            let color = line.color;
            chart
                .draw_series(LineSeries::new(
                    line.points.iter().copied(),
                    color.stroke_width(2),
                ))?
                .label(line.label.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .draw()?;
    }
    Ok(())
}

/// A vessel's path in the horizontal plane (east right, north up, in ship lengths), the hull
/// outline at the start and the end, and the allowed circle around the setpoint.
pub struct PathPlot<'a> {
    pub title: &'a str,
    /// (x north, y east, psi rad) per sample, m
    pub poses: Vec<(f64, f64, f64)>,
    pub loa: f64,
    pub beam: f64,
    /// circle centre (x, y) m and radius m
    pub circle: Option<((f64, f64), f64)>,
}

fn hull_outline(loa: f64, beam: f64, (x, y, psi): (f64, f64, f64)) -> Vec<(f64, f64)> {
    let (h, b) = (loa / 2.0, beam / 2.0);
    let shape = [
        (-h, -b * 0.85),
        (0.15 * loa, -b),
        (0.38 * loa, -b * 0.6),
        (h, 0.0),
        (0.38 * loa, b * 0.6),
        (0.15 * loa, b),
        (-h, b * 0.85),
        (-h, -b * 0.85),
    ];
    let (s, c) = psi.sin_cos();
    shape
        .iter()
        .map(|&(bx, by)| {
            let (n, e) = (x + c * bx - s * by, y + s * bx + c * by);
            (e / loa, n / loa)
        })
        .collect()
}

pub fn path_svg(path: &Path, plot: &PathPlot) -> Result<()> {
    let l = plot.loa;
    let start = *plot.poses.first().unwrap_or(&(0.0, 0.0, 0.0));
    let end = *plot.poses.last().unwrap_or(&start);
    let mut outline = hull_outline(l, plot.beam, start);
    outline.extend(hull_outline(l, plot.beam, end));
    let circle: Vec<(f64, f64)> = plot.circle.map_or(vec![], |((cx, cy), r)| {
        (0..=120)
            .map(|i| f64::from(i) * std::f64::consts::TAU / 120.0)
            .map(|a| ((cy + r * a.sin()) / l, (cx + r * a.cos()) / l))
            .collect()
    });
    let track: Vec<(f64, f64)> = plot.poses.iter().map(|&(x, y, _)| (y / l, x / l)).collect();
    let all: Vec<(f64, f64)> = track
        .iter()
        .chain(&outline)
        .chain(&circle)
        .copied()
        .collect();
    let (e0, e1) = range(all.iter().map(|p| p.0));
    let (n0, n1) = range(all.iter().map(|p| p.1));
    let half = ((e1 - e0).max(n1 - n0)) / 2.0;
    let (ec, nc) = ((e0 + e1) / 2.0, (n0 + n1) / 2.0);
    let root = SVGBackend::new(path, (760, 800)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title_area, body) = root.split_vertically(50);
    title_area.titled(plot.title, ("sans-serif", 22))?;
    let mut chart = ChartBuilder::on(&body)
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d((ec - half)..(ec + half), (nc - half)..(nc + half))?;
    chart
        .configure_mesh()
        .x_desc("y / Loa (east)")
        .y_desc("x / Loa (north)")
        .label_style(("sans-serif", 14))
        .draw()?;
    let grey = RGBColor(90, 90, 90);
    if !circle.is_empty() {
        chart
            .draw_series(LineSeries::new(circle, grey.stroke_width(2)))?
            .label("allowed position error")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(2))
            });
    }
    let cyan = RGBColor(23, 190, 207);
    chart
        .draw_series(LineSeries::new(track, cyan.stroke_width(2)))?
        .label("midship path")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], cyan.stroke_width(2)));
    let green = RGBColor(44, 160, 44);
    chart
        .draw_series(LineSeries::new(
            hull_outline(l, plot.beam, start),
            green.stroke_width(2),
        ))?
        .label("waterline at start")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], green.stroke_width(2)));
    let red = RGBColor(214, 39, 40);
    chart
        .draw_series(LineSeries::new(
            hull_outline(l, plot.beam, end),
            red.stroke_width(2),
        ))?
        .label("waterline at end")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], red.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}
