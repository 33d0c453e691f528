//! The DP-number and limiting-wind polars as inline SVG drawn as text: rings, spokes, one trace
//! per case (intact, each failure group, the worst case), a legend.

use super::*;

/// A polar of labelled curves, each `(label, value per direction, dashed)`: DP numbers (rings
/// 1 to 11) when `numbers`, else limiting winds in m/s. Level 3 draws itself beside Level 1 with it.
pub fn polar_curves_svg(
    title: &str,
    directions_deg: &[f64],
    curves: &[(String, Vec<f64>, bool)],
    numbers: bool,
) -> String {
    let traces = curve_traces(curves, &["#1f77b4", "#d62728", "#1f77b4", "#d62728"]);
    let plot = Polar {
        title: title.to_string(),
        unit: if numbers { "" } else { " m/s" },
        rings: if numbers {
            Rings::dp_numbers()
        } else {
            Rings::up_to(largest(&traces))
        },
        directions_deg,
    };
    plot.svg(&traces, true)
}

/// A polar of labelled curves in any unit (`unit` as " m/s" or " %"), rings to the largest
/// value: the site reports' limiting winds and utilisation.
pub fn polar_unit_svg(
    title: &str,
    unit: &'static str,
    directions_deg: &[f64],
    curves: &[(String, Vec<f64>, bool)],
) -> String {
    let traces = curve_traces(curves, &["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e"]);
    let plot = Polar {
        title: title.to_string(),
        unit,
        rings: Rings::up_to(largest(&traces)),
        directions_deg,
    };
    plot.svg(&traces, false)
}

/// A polar of labelled shares in percent, each `(label, value per direction, dashed)`, rings
/// every 20 % to 100 %: the operability report's workable share per heading.
pub fn polar_percent_svg(
    title: &str,
    directions_deg: &[f64],
    curves: &[(String, Vec<f64>, bool)],
) -> String {
    let traces = curve_traces(curves, &["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e"]);
    let plot = Polar {
        title: title.to_string(),
        unit: " %",
        rings: Rings {
            outer: 100.0,
            radii: vec![20.0, 40.0, 60.0, 80.0, 100.0],
        },
        directions_deg,
    };
    plot.svg(&traces, false)
}

/// The largest finite value of the traces (0 without one).
fn largest(traces: &[Trace]) -> f64 {
    traces
        .iter()
        .flat_map(|t| t.values.iter().copied())
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

/// Labelled curves `(label, value per direction, dashed)` as traces, coloured in turn.
fn curve_traces(curves: &[(String, Vec<f64>, bool)], colors: &[&'static str]) -> Vec<Trace> {
    curves
        .iter()
        .enumerate()
        .map(|(i, (label, values, dashed))| Trace {
            label: label.clone(),
            color: colors[i % colors.len()],
            width: if *dashed { 1.5 } else { 2.5 },
            dash: dashed.then_some("6 4"),
            values: values.clone(),
        })
        .collect()
}

/// One case's values per direction.
pub(super) struct CaseView<'a> {
    pub(super) numbers: &'a [u8],
    pub(super) winds: &'a [f64],
}

pub(super) struct Trace {
    pub(super) label: String,
    pub(super) color: &'static str,
    pub(super) width: f64,
    pub(super) dash: Option<&'static str>,
    pub(super) values: Vec<f64>,
}

pub(super) const GROUP_COLORS: [&str; 6] = [
    "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
];

/// Intact (blue), each failure group (dashed), the combined worst case (red).
pub(super) fn traces(r: &Level1Report, values: impl Fn(&CaseView) -> Vec<f64>) -> Vec<Trace> {
    let mut out = vec![Trace {
        label: "intact".into(),
        color: "#1f77b4",
        width: 2.5,
        dash: None,
        values: values(&CaseView {
            numbers: &r.intact.dp_number,
            winds: &r.intact.limit_wind_mps,
        }),
    }];
    for (i, f) in r.failures.iter().enumerate() {
        out.push(Trace {
            label: format!("loss of {}", f.group),
            color: GROUP_COLORS[i % GROUP_COLORS.len()],
            width: 1.5,
            dash: Some("6 4"),
            values: values(&CaseView {
                numbers: &f.dp_number,
                winds: &f.limit_wind_mps,
            }),
        });
    }
    if let Some(w) = &r.worst_case {
        out.push(Trace {
            label: "worst case single failure".into(),
            color: "#d62728",
            width: 2.5,
            dash: None,
            values: values(&CaseView {
                numbers: &w.dp_number,
                winds: &w.limit_wind_mps,
            }),
        });
    }
    out
}

/// The rings of a polar: their radii and the outer radius.
pub(super) struct Rings {
    pub(super) outer: f64,
    pub(super) radii: Vec<f64>,
}

impl Rings {
    pub(super) fn dp_numbers() -> Rings {
        Rings {
            outer: 11.0,
            radii: (1..=11).map(f64::from).collect(),
        }
    }

    /// Rings every 1, 2 or 5 times a power of ten, 3 to 8 of them, reaching past `largest`.
    pub(super) fn up_to(largest: f64) -> Rings {
        let step = nice_step(largest);
        let count = (largest / step).ceil().max(1.0) as usize;
        Rings {
            outer: count as f64 * step,
            radii: (1..=count).map(|i| i as f64 * step).collect(),
        }
    }
}

/// A round tick step (1, 2 or 5 times a power of ten) that splits `largest` in about four.
pub fn nice_step(largest: f64) -> f64 {
    if !largest.is_finite() || largest <= 0.0 {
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

pub(super) const SIZE: f64 = 520.0;

pub(super) const CENTRE: (f64, f64) = (260.0, 290.0);

pub(super) const RADIUS: f64 = 200.0;

/// (x, y) in the SVG of (direction deg, radius fraction): 0 deg up, clockwise.
pub(super) fn point(direction_deg: f64, fraction: f64) -> (f64, f64) {
    let a = direction_deg.to_radians();
    (
        CENTRE.0 + RADIUS * fraction * a.sin(),
        CENTRE.1 - RADIUS * fraction * a.cos(),
    )
}

/// A polar plot: weather direction clockwise from the bow at the top, the value as the radius.
pub(super) struct Polar<'a> {
    pub(super) title: String,
    pub(super) unit: &'static str,
    pub(super) rings: Rings,
    pub(super) directions_deg: &'a [f64],
}

impl Polar<'_> {
    pub(super) fn svg(&self, traces: &[Trace], standalone: bool) -> String {
        let legend_top = CENTRE.1 + RADIUS + 40.0;
        let height = legend_top + 18.0 * traces.len() as f64 + 10.0;
        let ns = if standalone {
            " xmlns=\"http://www.w3.org/2000/svg\""
        } else {
            ""
        };
        let mut s = String::new();
        let _ = write!(
            s,
            "<svg{ns} width=\"{SIZE}\" height=\"{height}\" viewBox=\"0 0 {SIZE} {height}\" \
             font-family=\"sans-serif\" font-size=\"12\">\n\
             <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
             <text x=\"{}\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">{}</text>\n",
            SIZE / 2.0,
            esc(&self.title)
        );
        self.grid(&mut s);
        for t in traces {
            self.trace(&mut s, t);
        }
        legend(&mut s, traces, legend_top);
        s.push_str("</svg>\n");
        s
    }

    pub(super) fn grid(&self, s: &mut String) {
        let rings = &self.rings;
        for r in &rings.radii {
            let _ = writeln!(
                s,
                "<circle cx=\"{}\" cy=\"{}\" r=\"{:.2}\" fill=\"none\" stroke=\"#ccc\"/>",
                CENTRE.0,
                CENTRE.1,
                RADIUS * r / rings.outer
            );
            // labels between the 0 and 30 deg spokes, clear of the head-on values
            let (x, y) = point(15.0, r / rings.outer);
            let _ = writeln!(
                s,
                "<text x=\"{:.2}\" y=\"{:.2}\" fill=\"#777\" font-size=\"10\">{}{}</text>",
                x + 3.0,
                y - 2.0,
                num(*r),
                self.unit
            );
        }
        for d in (0..360).step_by(30) {
            let d = f64::from(d);
            let (x, y) = point(d, 1.0);
            let _ = writeln!(
                s,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{x:.2}\" y2=\"{y:.2}\" stroke=\"#ccc\"/>",
                CENTRE.0, CENTRE.1
            );
            let (lx, ly) = point(d, 1.09);
            let _ = writeln!(
                s,
                "<text x=\"{lx:.2}\" y=\"{:.2}\" text-anchor=\"middle\">{d}&#176;</text>",
                ly + 4.0
            );
        }
    }

    /// One case as a polyline, closed when the directions go (nearly) all the way round.
    pub(super) fn trace(&self, s: &mut String, t: &Trace) {
        let dirs = self.directions_deg;
        let mut pts: Vec<(f64, f64)> = dirs
            .iter()
            .zip(&t.values)
            .filter(|(_, v)| v.is_finite())
            .map(|(&d, &v)| point(d, (v / self.rings.outer).clamp(0.0, 1.0)))
            .collect();
        let span = dirs.last().unwrap_or(&0.0) - dirs.first().unwrap_or(&0.0);
        if span >= 300.0 && !pts.is_empty() {
            pts.push(pts[0]);
        }
        let list: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.2},{y:.2}")).collect();
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{}/>",
            list.join(" "),
            t.color,
            t.width,
            dash(t)
        );
    }
}

pub(super) fn dash(t: &Trace) -> String {
    t.dash
        .map_or(String::new(), |d| format!(" stroke-dasharray=\"{d}\""))
}

pub(super) fn legend(s: &mut String, traces: &[Trace], top: f64) {
    for (i, t) in traces.iter().enumerate() {
        let y = top + 18.0 * i as f64;
        let _ = writeln!(
            s,
            "<line x1=\"40\" y1=\"{y}\" x2=\"80\" y2=\"{y}\" stroke=\"{}\" \
             stroke-width=\"{}\"{}/><text x=\"90\" y=\"{}\">{}</text>",
            t.color,
            t.width,
            dash(t),
            y + 4.0,
            esc(&t.label)
        );
    }
}
