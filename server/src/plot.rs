//! SVG plots for the command line, drawn with plotters. Plotters has no polar axis, so the polar
//! plot maps (direction, speed) to the plane itself: 0 deg (head) up, clockwise, as a DP
//! capability plot is read.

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

/// 1, 2 or 5 times a power of ten, giving 3 to 8 rings.
fn nice_step(largest: f64) -> f64 {
    if largest.is_nan() || largest <= 0.0 {
        return 1.0;
    }
    let raw = largest / 4.0;
    let power = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * power)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * power)
}
