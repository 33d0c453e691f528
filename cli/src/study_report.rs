//! `dpcap study --report FILE.html`: the study as one self-contained HTML page that prints to
//! PDF: what varied and how, the searches' answers (the least value, the least installed power,
//! the Pareto front, the tornado), the charts of `--plot` inline, and one row per variant.

use std::fmt::Write as _;

use anyhow::Result;
use dpcap_shared::capability::level1::report::{CSS, esc};
use dpcap_shared::capability::study::StudyReport;
use dpcap_shared::capability::study::searches::figure;

use crate::study::{judged_by, result_text};

use crate::study_plots::study_charts;

/// The page.
pub fn study_html(r: &StudyReport) -> Result<String> {
    let mut out = String::new();
    let title = format!("Design study of {}", r.vessel);
    writeln!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{t}</title>\n<style>{CSS}</style>\n</head>\n<body>\n<h1>{t}</h1>",
        t = esc(&title)
    )?;
    writeln!(
        out,
        "<p class=\"note\">{} variants ({} design), each judged by {}, edition {}, in {} directions.</p>",
        r.variants.len(),
        esc(&String::from(r.design)),
        judged_by(r),
        r.edition.as_str(),
        r.directions_deg.len()
    )?;
    for a in &r.axes {
        let values: Vec<String> = a.values.iter().map(f64::to_string).collect();
        writeln!(
            out,
            "<p class=\"note\">Axis {}: {}.</p>",
            esc(&a.path),
            values.join(", ")
        )?;
    }
    for l in &r.links {
        writeln!(
            out,
            "<p class=\"note\">{} follows {}.</p>",
            esc(&l.path),
            esc(&l.follows)
        )?;
    }
    write_searches(&mut out, r)?;
    writeln!(out, "<h2>Charts</h2>")?;
    for (_, svg) in study_charts(r)? {
        writeln!(out, "<figure>{svg}</figure>")?;
    }
    write_variants(&mut out, r)?;
    writeln!(
        out,
        "<footer>dpcap {} &middot; design study</footer>\n</body>\n</html>",
        env!("CARGO_PKG_VERSION")
    )?;
    Ok(out)
}

fn write_searches(out: &mut String, r: &StudyReport) -> std::fmt::Result {
    writeln!(out, "<h2>Findings</h2>")?;
    if let Some(t) = &r.target {
        writeln!(
            out,
            "<p>Target, read as at least: {}.</p>",
            esc(&t.to_string())
        )?;
    }
    if let Some(l) = &r.least {
        match l.value {
            Some(v) => writeln!(
                out,
                "<p>Least {} meeting the target: <strong>{v}</strong>{}.</p>",
                esc(&r.axes[0].path),
                esc(&l.qualifiers())
            )?,
            None => writeln!(
                out,
                "<p>No least value: {}.</p>",
                esc(l.reason.as_deref().unwrap_or(""))
            )?,
        }
    }
    if let Some(p) = &r.least_power {
        match (p.variant, p.installed_power_kw) {
            (Some(k), Some(kw)) => writeln!(
                out,
                "<p>Least installed power meeting the target: <strong>{kw:.0} kW</strong> (variant {k}; {} of {} meet it).</p>",
                p.meeting,
                r.variants.len()
            )?,
            _ => writeln!(out, "<p>No variant meets the target.</p>")?,
        }
    }
    writeln!(
        out,
        "<p>Pareto front of installed power against the {}: variants {:?}.</p>",
        esc(&r.figure.label),
        r.pareto
    )?;
    if let Some(t) = &r.tornado {
        let mps = |x: Option<f64>| x.map_or("&ndash;".to_string(), |x| format!("{x:.2}"));
        let unit = esc(&r.figure.unit);
        writeln!(
            out,
            "<table>\n<caption>Tornado around the base design ({} {unit})</caption>\n<thead><tr><th>axis</th><th>least value</th><th>{unit}</th><th>greatest value</th><th>{unit}</th><th>swing, {unit}</th></tr></thead>\n<tbody>",
            mps(t.base_mps)
        )?;
        for b in &t.bars {
            writeln!(
                out,
                "<tr><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>",
                esc(&b.path),
                b.low_value,
                mps(b.low_mps),
                b.high_value,
                mps(b.high_mps),
                mps(b.swing_mps)
            )?;
        }
        writeln!(out, "</tbody>\n</table>")?;
    }
    Ok(())
}

fn write_variants(out: &mut String, r: &StudyReport) -> std::fmt::Result {
    let paths = r.value_paths();
    writeln!(
        out,
        "<h2>Variants</h2>\n<table>\n<thead><tr><th>variant</th>{}<th>installed power, kW</th><th>{}</th><th>{}</th></tr></thead>\n<tbody>",
        paths
            .iter()
            .map(|p| format!("<th>{}</th>", esc(p)))
            .collect::<String>(),
        esc(&r.objective),
        esc(&r.figure.label)
    )?;
    for (k, v) in r.variants.iter().enumerate() {
        let values: String = paths
            .iter()
            .map(|p| {
                format!(
                    "<td class=\"n\">{}</td>",
                    v.values.get(p).map_or(String::new(), f64::to_string)
                )
            })
            .collect();
        let result = esc(&result_text(v));
        writeln!(
            out,
            "<tr><td class=\"n\">{k}{}</td>{values}<td class=\"n\">{}</td><td>{result}</td><td class=\"n\">{}</td></tr>",
            if r.pareto.contains(&k) {
                " (Pareto)"
            } else {
                ""
            },
            v.installed_power_kw
                .map_or(String::new(), |p| format!("{p:.0}")),
            figure(v).map_or(String::new(), |c| format!("{c:.2}"))
        )?;
    }
    writeln!(out, "</tbody>\n</table>")
}
