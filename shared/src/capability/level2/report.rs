//! The Level 2 report (`dpcap level2 --report`): Level 1's layout, and its own parts: how its loads were found, Level 1 beside it and the two
//! methods' loads per direction at Level 1's B and D numbers (the standard's comparison).

use std::fmt::{self, Write as _};

use crate::capability::level1::report::{
    Extras, edition_text, esc, fixed, html_with, limit_wind_polar, num,
};
use crate::capability::level2::{Level2Report, LoadComparison};

/// The whole Level 2 report as one HTML document: Level 1's layout on the Level 2 result, then
/// Level 1 beside it and the two methods' loads at Level 1's B and D numbers.
pub fn html(r: &Level2Report) -> String {
    html_with(&r.level2, r)
}

impl Extras for Level2Report {
    fn level(&self) -> u8 {
        2
    }

    fn title(&self, out: &mut String) -> fmt::Result {
        level2_title(out, self)
    }

    fn appendix(&self, out: &mut String) -> fmt::Result {
        level1_beside(out, self)
    }
}

fn level2_title(out: &mut String, r: &Level2Report) -> fmt::Result {
    let f = r.dynamic_factors;
    let tables = if r.from_tables.is_empty() {
        "none (every load from Level 1's formulas)".to_string()
    } else {
        r.from_tables.join(", ").replace('_', " ")
    };
    writeln!(
        out,
        "<header>\n<h1>DP capability Level 2: {}</h1>\n<p>Computed to {} (edition {}) by the \
         quasi-static Level 2 method: the environment of Table 2-1 per DP number and Level 1's \
         thrust and failure cases, with the vessel's own load coefficients for {} (source: {}) \
         and the dynamic factors wind {}, current {}, wave drift {}.</p>",
        esc(&r.vessel),
        edition_text(&r.level2),
        r.level2.edition.as_str(),
        esc(&tables),
        esc(&r.source),
        num(f.wind),
        num(f.current),
        num(f.waves),
    )?;
    writeln!(out, "<p class=\"notation\">{}</p>", esc(&r.notation))?;
    writeln!(
        out,
        "<p>Level 1 beside it (a ship-shaped hull): <b>{}</b>.</p>\n</header>",
        esc(&r.level1.notation)
    )
}

fn level1_beside(out: &mut String, r: &Level2Report) -> fmt::Result {
    writeln!(
        out,
        "<section class=\"major\">\n<h2>Level 1 beside Level 2</h2>\n<p>{} against {}.</p>\n\
         <div class=\"plots\"><figure>{}</figure></div>",
        esc(&r.level1.notation),
        esc(&r.notation),
        limit_wind_polar(&r.level1, false)
    )?;
    writeln!(
        out,
        "<table class=\"long\"><caption>Intact DP number and limiting wind per direction, \
         Level 1 and Level 2</caption>\n<thead><tr><th>Direction &deg;</th><th>L1</th>\
         <th>L1 wind m/s</th><th>L2</th><th>L2 wind m/s</th></tr></thead>\n<tbody>"
    )?;
    let (a, b) = (&r.level1.intact, &r.level2.intact);
    for (k, d) in r.directions_deg.iter().enumerate() {
        writeln!(
            out,
            "<tr><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>\
             <td class=\"n\">{}</td><td class=\"n\">{}</td></tr>",
            fixed(*d, 1),
            a.dp_number[k],
            fixed(a.limit_wind_mps[k], 2),
            b.dp_number[k],
            fixed(b.limit_wind_mps[k], 2)
        )?;
    }
    writeln!(out, "</tbody></table>")?;
    for c in &r.comparison {
        comparison_table(out, r, c)?;
    }
    writeln!(out, "</section>")
}

/// Per direction: each method's wind, current and wave loads and the design load, kN and kN m.
fn comparison_table(out: &mut String, r: &Level2Report, c: &LoadComparison) -> fmt::Result {
    writeln!(
        out,
        "<table class=\"long\"><caption>Loads at Level 1's {} = {} (wind {} m/s, Hs {} m, Tp {} \
         s, current {} m/s): Level 1 / Level 2, kN and kN m</caption>\n<thead><tr>\
         <th>Direction &deg;</th><th>Wind X, Y, N</th><th>Current X, Y, N</th>\
         <th>Waves X, Y, N</th><th>Design X, Y, N</th></tr></thead>\n<tbody>",
        esc(&c.number),
        c.dp_number,
        num(c.wind_mps),
        num(c.hs_m),
        num(c.tp_s),
        num(c.current_mps)
    )?;
    let triple = |v: [f64; 3]| {
        format!(
            "{}, {}, {}",
            num(v[0] / 1e3),
            num(v[1] / 1e3),
            num(v[2] / 1e3)
        )
    };
    for (k, d) in r.directions_deg.iter().enumerate() {
        let (l1, l2) = (&c.level1[k], &c.level2[k]);
        writeln!(
            out,
            "<tr><td class=\"n\">{}</td><td>{} / {}</td><td>{} / {}</td><td>{} / {}</td>\
             <td>{} / {}</td></tr>",
            fixed(*d, 1),
            triple(l1.wind),
            triple(l2.wind),
            triple(l1.current),
            triple(l2.current),
            triple(l1.waves),
            triple(l2.waves),
            triple(l1.design),
            triple(l2.design),
        )?;
    }
    writeln!(out, "</tbody></table>")
}
