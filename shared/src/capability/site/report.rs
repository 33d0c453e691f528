//! The operability report: one self-contained HTML file (the Level 1 report's style, inline SVG;
//! no script, no network): the criterion and conventions, the weather's source and credit, the
//! best heading's shares by month, the workable share per heading as a polar and a table, and the
//! weather windows. A pure function of the answer: the same answer gives the same bytes.

use std::fmt::{self, Write as _};

use crate::capability::level1::report::{CSS, esc, polar_percent_svg, polar_unit_svg};
use crate::capability::site::operability::{BestHeadingCase, OperabilityReport};
use crate::capability::static_capability::csv_field;

/// A table of cases as CSV: a first column `key` holding `keys`, one column per case named
/// `{case}{suffix}`, and where given a last row `best` (the best heading's values, one per
/// case). The operability answers' and the site limits' CSV.
pub fn cases_csv(
    key: &str,
    keys: &[f64],
    suffix: &str,
    cases: &[(String, &[f64])],
    best: Option<&[f64]>,
) -> String {
    let names: Vec<String> = cases
        .iter()
        .map(|(n, _)| csv_field(&format!("{n}{suffix}")))
        .collect();
    let mut s = format!("{key},{}\n", names.join(","));
    let row = |s: &mut String, first: &str, values: &mut dyn Iterator<Item = f64>| {
        let v: Vec<String> = values.map(|v| v.to_string()).collect();
        let _ = writeln!(s, "{first},{}", v.join(","));
    };
    for (j, k) in keys.iter().enumerate() {
        row(&mut s, &k.to_string(), &mut cases.iter().map(|(_, v)| v[j]));
    }
    if let Some(best) = best {
        row(&mut s, "best", &mut best.iter().copied());
    }
    s
}

/// The whole report as one HTML document.
pub fn html(r: &OperabilityReport) -> String {
    let mut out = String::new();
    write_report(&mut out, r).expect("writing to a String cannot fail");
    out
}

const MONTHS: [&str; 12] = [
    "Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec",
];

fn percent(v: Option<f64>) -> String {
    v.map_or("&ndash;".into(), |v| format!("{:.1}", 100.0 * v))
}

fn write_report(out: &mut String, r: &OperabilityReport) -> fmt::Result {
    let res = &r.result;
    writeln!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Operability of {v}</title>\n<style>{CSS}</style>\n</head>\n<body>\n<h1>Operability of {v}</h1>",
        v = esc(&r.vessel)
    )?;
    writeln!(
        out,
        "<p>{} h from {} to {} ({} skipped, step {} h).</p>\n<p class=\"note\">{}.<br>{}.</p>",
        res.hours,
        esc(&res.first_time),
        esc(&res.last_time),
        res.skipped_hours,
        res.step_h,
        esc(&r.criterion),
        esc(&r.conventions)
    )?;
    if let Some(source) = &r.source {
        writeln!(out, "<p class=\"note\">Weather: {}.</p>", esc(source))?;
    }
    if let Some(credit) = &r.credit {
        writeln!(out, "<p class=\"note\">Weather data: {}.</p>", esc(credit))?;
    }
    best_section(out, r)?;
    headings_section(out, r)?;
    writeln!(
        out,
        "<footer>dpcap {} &middot; operability{}</footer>\n</body>\n</html>",
        env!("CARGO_PKG_VERSION"),
        r.credit.as_deref().map_or(String::new(), |c| format!(
            " &middot; weather data: {}",
            esc(c)
        ))
    )
}

/// The best heading each hour: shares per case by month and over the record, and its windows.
fn best_section(out: &mut String, r: &OperabilityReport) -> fmt::Result {
    let b = &r.result.best_heading;
    let mut cases: Vec<(String, &BestHeadingCase)> = vec![("intact".into(), &b.intact)];
    cases.extend(
        b.failures
            .iter()
            .map(|f| (format!("{} lost", f.group), &f.case)),
    );
    if let Some(w) = &b.worst_case {
        cases.push(("worst case".into(), w));
    }
    writeln!(
        out,
        "<section>\n<h2>At the best heading each hour</h2>\n<table>\n<caption>Workable share, %</caption>\n<thead><tr><th>case</th>{}<th>year</th></tr></thead>\n<tbody>",
        MONTHS
            .iter()
            .map(|m| format!("<th>{m}</th>"))
            .collect::<String>()
    )?;
    for (name, c) in &cases {
        let months: String = c
            .by_month
            .iter()
            .map(|m| format!("<td class=\"n\">{}</td>", percent(*m)))
            .collect();
        writeln!(
            out,
            "<tr><td>{}</td>{months}<td class=\"n\">{}</td></tr>",
            esc(name),
            percent(Some(c.workable_share))
        )?;
    }
    writeln!(out, "</tbody>\n</table>")?;
    for (name, c) in &cases {
        if let Some(w) = &c.windows {
            let hours = |h: Option<f64>| h.map_or("never".into(), |h| format!("{h} h"));
            writeln!(
                out,
                "<p>{} h windows, {}: {} % of start times; wait P50 {}, P90 {}.</p>",
                w.duration_h,
                esc(name),
                percent(Some(w.start_share)),
                hours(w.p50_wait_h),
                hours(w.p90_wait_h)
            )?;
        }
    }
    writeln!(out, "</section>")
}

/// Per fixed heading: the polar and the table of every case.
fn headings_section(out: &mut String, r: &OperabilityReport) -> fmt::Result {
    let res = &r.result;
    let cases = r.fixed_cases();
    let curves: Vec<(String, Vec<f64>, bool)> = cases
        .iter()
        .filter(|(n, _)| n == "intact" || n == "worst_case")
        .map(|(n, c)| {
            (
                n.replace('_', " "),
                c.workable_share.iter().map(|v| 100.0 * v).collect(),
                false,
            )
        })
        .collect();
    writeln!(
        out,
        "<section>\n<h2>At a fixed heading</h2>\n<figure>{}</figure>",
        polar_percent_svg("Workable share per heading (%)", &res.headings_deg, &curves)
    )?;
    writeln!(
        out,
        "<table>\n<caption>Workable share, %, per heading (deg)</caption>\n<thead><tr><th>heading</th>{}</tr></thead>\n<tbody>",
        cases
            .iter()
            .map(|(n, _)| format!("<th>{}</th>", esc(&n.replace('_', " "))))
            .collect::<String>()
    )?;
    for (j, h) in res.headings_deg.iter().enumerate() {
        let cells: String = cases
            .iter()
            .map(|(_, c)| {
                format!(
                    "<td class=\"n\">{}</td>",
                    percent(Some(c.workable_share[j]))
                )
            })
            .collect();
        writeln!(out, "<tr><td class=\"n\">{h}</td>{cells}</tr>")?;
    }
    writeln!(out, "</tbody>\n</table>\n</section>")
}

/// What a cases page's values are.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Values {
    /// Shares 0 to 1, shown in % on rings to 100 %.
    Share,
    /// Utilisation (1: the limit), shown in %; rings to the largest.
    Utilisation,
    /// Limiting winds, m/s.
    WindMps,
}

/// A report of cases per heading or direction (`dpcap operability --scatter|--site`, `dpcap
/// site`, `dpcap utilisation`): notes, a polar of the intact and worst cases, the table.
pub struct CasesPage<'a> {
    pub title: String,
    /// Paragraphs of plain text (escaped here): the criterion, the conventions, the source.
    pub notes: Vec<String>,
    pub credit: Option<&'a str>,
    /// The first column's name, e.g. "heading deg".
    pub key: &'a str,
    pub keys: &'a [f64],
    /// (name, value per key; NaN or infinite: none), intact first.
    pub cases: Vec<(String, &'a [f64])>,
    /// A last row, e.g. the best heading's values per case.
    pub last_row: Option<(&'a str, Vec<f64>)>,
    pub values: Values,
}

/// The page as one self-contained HTML document.
pub fn cases_html(page: &CasesPage) -> String {
    let mut out = String::new();
    write_cases(&mut out, page).expect("writing to a String cannot fail");
    out
}

fn shown(values: Values, v: f64) -> String {
    if !v.is_finite() {
        return "&ndash;".into();
    }
    match values {
        Values::Share | Values::Utilisation => format!("{:.1}", 100.0 * v),
        Values::WindMps => format!("{v:.2}"),
    }
}

fn write_cases(out: &mut String, p: &CasesPage) -> fmt::Result {
    writeln!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{t}</title>\n<style>{CSS}</style>\n</head>\n<body>\n<h1>{t}</h1>",
        t = esc(&p.title)
    )?;
    for note in &p.notes {
        writeln!(out, "<p class=\"note\">{}.</p>", esc(note))?;
    }
    if let Some(credit) = p.credit {
        writeln!(out, "<p class=\"note\">Data: {}.</p>", esc(credit))?;
    }
    let scale = if p.values == Values::WindMps {
        1.0
    } else {
        100.0
    };
    let curves: Vec<(String, Vec<f64>, bool)> = p
        .cases
        .iter()
        .filter(|(n, _)| n == "intact" || n == "worst_case")
        .map(|(n, v)| {
            let shown = v
                .iter()
                .map(|x| if x.is_finite() { scale * x } else { f64::NAN });
            (n.replace('_', " "), shown.collect(), false)
        })
        .collect();
    let polar = match p.values {
        Values::Share => polar_percent_svg(&p.title, p.keys, &curves),
        Values::Utilisation => polar_unit_svg(&p.title, " %", p.keys, &curves),
        Values::WindMps => polar_unit_svg(&p.title, " m/s", p.keys, &curves),
    };
    let unit = if p.values == Values::WindMps {
        "m/s"
    } else {
        "%"
    };
    writeln!(
        out,
        "<figure>{polar}</figure>\n<table>\n<caption>{unit}</caption>\n<thead><tr><th>{}</th>{}</tr></thead>\n<tbody>",
        esc(p.key),
        p.cases
            .iter()
            .map(|(n, _)| format!("<th>{}</th>", esc(&n.replace('_', " "))))
            .collect::<String>()
    )?;
    for (j, k) in p.keys.iter().enumerate() {
        let cells: String = p
            .cases
            .iter()
            .map(|(_, v)| format!("<td class=\"n\">{}</td>", shown(p.values, v[j])))
            .collect();
        writeln!(out, "<tr><td class=\"n\">{k}</td>{cells}</tr>")?;
    }
    if let Some((name, row)) = &p.last_row {
        let cells: String = row
            .iter()
            .map(|v| format!("<td class=\"n\">{}</td>", shown(p.values, *v)))
            .collect();
        writeln!(out, "<tr><th>{}</th>{cells}</tr>", esc(name))?;
    }
    writeln!(
        out,
        "</tbody>\n</table>\n<footer>dpcap {}{}</footer>\n</body>\n</html>",
        env!("CARGO_PKG_VERSION"),
        p.credit
            .map_or(String::new(), |c| format!(" &middot; data: {}", esc(c)))
    )
}
