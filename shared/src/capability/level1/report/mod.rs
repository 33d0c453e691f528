//! The Level 1 report: one self-contained HTML file (inline CSS, inline SVG drawn here as text;
//! no script, no fonts, no network), laid out as DNV-ST-0111 Appendix A: the notation, the input
//! tables, the DP-number and limiting-wind polars, the per-direction table
//! and the state at the limit for the intact and the worst case. The output is a
//! pure function of the report (no date, no environment): the same input gives the same bytes.
//!
//! Every text that comes from the vessel (names of the vessel, thrusters, switchboards, groups)
//! is escaped. The polars are also written alone as SVG files (`dpcap level1 --plot`).

use std::fmt::{self, Write as _};

use crate::capability::level1::capability::{DirectionDetail, Level1Report};
use crate::environment::level1_loads::DYNAMIC_FACTOR;
use crate::vessel::ActuatorType;

mod format;
mod input_tables;
mod polar;
mod result_tables;

use format::*;
pub use format::{esc, fixed, num};
use input_tables::*;
use polar::*;
pub use polar::{nice_step, polar_curves_svg, polar_percent_svg, polar_unit_svg};
use result_tables::*;

/// The whole report as one HTML document.
pub fn html(report: &Level1Report) -> String {
    let mut out = String::new();
    write_report(&mut out, report, None).expect("writing to a String cannot fail");
    out
}

/// What another method's report (Level 2) puts into Level 1's layout: its own title, and
/// sections after the results.
pub trait Extras {
    /// The DNV-ST-0111 level in the page's title and footer.
    fn level(&self) -> u8;
    fn title(&self, out: &mut String) -> fmt::Result;
    fn appendix(&self, out: &mut String) -> fmt::Result;
}

/// Level 1's layout on `report`, with `extras`' title and sections.
pub fn html_with(report: &Level1Report, extras: &dyn Extras) -> String {
    let mut out = String::new();
    write_report(&mut out, report, Some(extras)).expect("writing to a String cannot fail");
    out
}

/// The DP-number polar (intact, each failure group, the combined worst case; rings 0 to 11) as a
/// standalone SVG document.
pub fn dp_number_svg(report: &Level1Report) -> String {
    dp_number_polar(report, true)
}

/// The limiting-wind polar (m/s; the same cases) as a standalone SVG document.
pub fn limit_wind_svg(report: &Level1Report) -> String {
    limit_wind_polar(report, true)
}

/// `standalone`: with the SVG namespace (a file of its own); inline in HTML it is implied.
fn dp_number_polar(report: &Level1Report, standalone: bool) -> String {
    let traces = traces(report, |c| {
        c.numbers.iter().map(|&n| f64::from(n)).collect()
    });
    let plot = Polar {
        title: format!("DP capability numbers, {}", report.vessel),
        unit: "",
        rings: Rings::dp_numbers(),
        directions_deg: &report.directions_deg,
    };
    plot.svg(&traces, standalone)
}

/// The limiting-wind polar, inline (`standalone`: as a file of its own).
pub fn limit_wind_polar(report: &Level1Report, standalone: bool) -> String {
    let traces = traces(report, |c| c.winds.to_vec());
    let largest = report
        .environment
        .iter()
        .map(|r| r.wind_mps)
        .chain(traces.iter().flat_map(|t| t.values.iter().copied()))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let plot = Polar {
        title: format!("Limiting wind speed (m/s), {}", report.vessel),
        unit: " m/s",
        rings: Rings::up_to(largest),
        directions_deg: &report.directions_deg,
    };
    plot.svg(&traces, standalone)
}

fn write_report(out: &mut String, r: &Level1Report, extras: Option<&dyn Extras>) -> fmt::Result {
    let units = Units::of(r);
    let level = extras.map_or(1, |e| e.level());
    head(out, r, level)?;
    match extras {
        Some(e) => e.title(out)?,
        None => title(out, r)?,
    }
    numbers_section(out, r)?;
    environment_table(out, r)?;
    writeln!(
        out,
        "<section class=\"major\">\n<h2>Input data</h2>\n<p class=\"note\">Body frame: x forward \
         from Lpp/2, y to starboard, z up from the keel. Thrust directions clockwise from ahead \
         (90&deg; = pushing to starboard).</p>"
    )?;
    hull_table(out, r)?;
    actuator_table(out, r, &units)?;
    power_table(out, r, &units)?;
    forbidden_table(out, r)?;
    writeln!(out, "</section>")?;
    plots_section(out, r)?;
    per_direction_table(out, r)?;
    intact_details(out, r, &units)?;
    worst_details(out, r, &units)?;
    if let Some(e) = extras {
        e.appendix(out)?;
    }
    writeln!(
        out,
        "<footer>dpcap {} &middot; DNV-ST-0111 Level {level}</footer>\n</body>\n</html>",
        env!("CARGO_PKG_VERSION")
    )
}

/// The reports' style sheet (the operability report uses it too).
pub const CSS: &str = "\
body{font-family:\"DejaVu Sans\",\"Liberation Sans\",Arial,Helvetica,sans-serif;font-size:10pt;\
color:#111;max-width:190mm;margin:1em auto;padding:0 1em;line-height:1.35}
h1{font-size:17pt;margin:0.2em 0}h2{font-size:13pt;border-bottom:1px solid #888;margin-top:1.4em}
h3{font-size:11pt;margin:1em 0 0.3em}
.notation{font-size:20pt;font-weight:bold;border:2px solid #1f3a68;color:#1f3a68;\
display:inline-block;padding:0.2em 0.6em;margin:0.5em 0}
.note{color:#444;font-size:9pt}
table{border-collapse:collapse;margin:0.4em 0 0.8em;font-size:9pt}
th,td{border:1px solid #999;padding:2px 6px;vertical-align:top}
th{background:#e8ecf2;text-align:left}td.n{text-align:right;font-variant-numeric:tabular-nums}
caption{text-align:left;font-weight:bold;padding:0.2em 0}
tbody.dir{border-top:2px solid #555}
.plots{display:flex;flex-wrap:wrap;gap:1em}.plots figure{margin:0;flex:1 1 85mm}
svg{max-width:100%;height:auto}
footer{margin-top:2em;color:#666;font-size:8pt;border-top:1px solid #ccc}
@page{size:A4;margin:14mm}
@media print{body{max-width:none;margin:0;padding:0;font-size:8.5pt}\
section.major{break-before:page}table,figure,.keep{break-inside:avoid}\
table.long{break-inside:auto}thead{display:table-header-group}tr,tbody.dir{break-inside:avoid}\
h2,h3,caption{break-after:avoid}}
";

fn head(out: &mut String, r: &Level1Report, level: u8) -> fmt::Result {
    writeln!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>DNV-ST-0111 Level {level} DP capability: {}</title>\n<style>\n{CSS}</style>\n\
         </head>\n<body>",
        esc(&r.vessel)
    )
}

/// The edition's full name.
pub fn edition_text(r: &Level1Report) -> &'static str {
    match r.edition {
        crate::thrust::Edition::Dnv2016 => "DNVGL-ST-0111, July 2016",
        crate::thrust::Edition::Dnv2021 => "DNV-ST-0111, December 2021",
    }
}

fn title(out: &mut String, r: &Level1Report) -> fmt::Result {
    writeln!(
        out,
        "<header>\n<h1>DP capability Level 1: {}</h1>\n<p>Computed to {} (edition {}) by \
         the quasi-static Level 1 method: the environment of Table 2-1 per DP number, the \
         dynamic allowance {} on wind, current and wave drift{}.</p>",
        esc(&r.vessel),
        edition_text(r),
        r.edition.as_str(),
        r.dynamic_factor,
        if r.dynamic_factor == DYNAMIC_FACTOR {
            ""
        } else {
            " (not the standard's 1.25: a comparison, not a DP capability statement)"
        },
    )?;
    writeln!(out, "<p class=\"notation\">{}</p>", esc(&r.notation))?;
    if r.froude_scale != 1.0 {
        writeln!(
            out,
            "<p class=\"note\">Model scale 1:{}: Table 2-1 Froude-scaled (speeds / &radic;&lambda;, \
             Hs / &lambda;, Tp / &radic;&lambda;).</p>",
            num(r.froude_scale)
        )?;
    }
    if !r.simulatable {
        writeln!(
            out,
            "<p class=\"note\">This vessel has no time-domain data: Level 1 only, it cannot be \
             simulated.</p>"
        )?;
    }
    writeln!(out, "</header>")
}

fn plots_section(out: &mut String, r: &Level1Report) -> fmt::Result {
    writeln!(
        out,
        "<section class=\"major\">\n<h2>Capability plots</h2>\n<p class=\"note\">Directions \
         the weather comes from, clockwise from the bow at the top (0&deg; = weather from \
         ahead, 90&deg; = from starboard).</p>\n<div class=\"plots\">\n\
         <figure>{}</figure>\n<figure>{}</figure>\n</div>\n</section>",
        dp_number_polar(r, false),
        limit_wind_polar(r, false)
    )
}

// ---- units and numbers ----

// ---- the polars, hand-drawn SVG ----

#[cfg(test)]
mod tests {
    use super::*;
    use crate::capability::level1::capability::{Level1Options, level1};
    use crate::thrust::Edition;
    use crate::vessel::Vessel;

    fn report(name: &str) -> Level1Report {
        let vessel = Vessel::builtin(name).unwrap();
        let options = Level1Options {
            edition: Edition::Dnv2021,
            directions_deg: vec![0.0, 30.0, 90.0, 180.0, 270.0],
            ..Level1Options::default()
        };
        level1(&vessel, &options).unwrap()
    }

    #[test]
    fn the_report_has_the_notation_every_thruster_and_the_tables() {
        let r = report("psv-80");
        let page = html(&r);
        assert!(page.starts_with("<!DOCTYPE html>"));
        assert!(page.contains(&r.notation), "{}", r.notation);
        for t in &r.thrusters {
            assert!(page.contains(&format!("<td>{}</td>", t.name)), "{}", t.name);
        }
        for table in [
            "Table A-2",
            "Table A-3",
            "Table A-5",
            "Table A-6",
            "Table A-7",
            "A-8",
            "A-10",
        ] {
            assert!(page.contains(table), "{table}");
        }
        assert!(page.contains("Loss of SWBD 1") && page.contains("Loss of SWBD 2"));
        // the two polars: intact, two groups and the worst case each
        assert_eq!(page.matches("<svg").count(), 2);
        assert_eq!(page.matches("<polyline").count(), 8);
        assert!(page.contains("@media print") && page.contains("break-before:page"));
    }

    #[test]
    fn the_report_is_deterministic_and_self_contained() {
        let r = report("psv-80");
        let page = html(&r);
        assert_eq!(page, html(&r.clone()));
        // inline SVG in HTML needs no namespace: not even that names a URL
        assert!(!page.contains("http"), "a URL in the report");
        assert!(!page.contains("<script"));
        assert!(!page.contains("<link") && !page.contains("url(") && !page.contains("@import"));
    }

    #[test]
    fn vessel_text_is_escaped() {
        let mut r = report("psv-80");
        r.vessel = "<b>&\"x\"".into();
        r.thrusters[0].name = "<i>'AZ'".into();
        r.failures[0].group = "a<b".into();
        let page = html(&r);
        assert!(!page.contains("<b>&\"x\""));
        assert!(page.contains("&lt;b&gt;&amp;&quot;x&quot;"));
        assert!(page.contains("&lt;i&gt;&#39;AZ&#39;"));
        assert!(!page.contains("<i>"));
        assert!(page.contains("Loss of a&lt;b"));
    }

    #[test]
    fn a_vessel_without_redundancy_groups_has_na_and_no_worst_case() {
        let r = report("tug-model");
        let page = html(&r);
        assert!(page.contains("NA)"), "{}", r.notation);
        assert!(page.contains("C and D are NA"));
        assert!(!page.contains("Worst case single failure at the limit"));
        assert_eq!(page.matches("<polyline").count(), 2);
        // model scale: N, not kN of 0.000
        assert!(page.contains("T<sub>nom</sub> ahead N"));
    }

    #[test]
    fn the_polars_are_standalone_svg() {
        let r = report("psv-80");
        let svg = dp_number_svg(&r);
        assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
        assert!(svg.contains("90&#176;") && svg.contains(">11</text>"));
        let wind = limit_wind_svg(&r);
        assert!(wind.contains(" m/s</text>") && wind.contains("worst case single failure"));
    }

    #[test]
    fn numbers_print_without_negative_zero() {
        assert_eq!(fixed(-0.0001, 2), "0.00");
        assert_eq!(num(377.52), "377.5");
        assert_eq!(num(0.04512), "0.04512");
        assert_eq!(num(f64::NAN), "&ndash;");
        assert_eq!(num(80.0), "80");
        assert_eq!(num(0.9), "0.9");
    }
}
