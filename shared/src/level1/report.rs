//! The Level 1 report: one self-contained HTML file (inline CSS, inline SVG drawn here as text;
//! no script, no fonts, no network), laid out as DNV-ST-0111 Appendix A: the notation, the input
//! tables, the DP-number and limiting-wind polars, the per-direction table
//! and the state at the limit for the intact and the worst case. The output is a
//! pure function of the report (no date, no environment): the same input gives the same bytes.
//!
//! Every text that comes from the vessel (names of the vessel, thrusters, switchboards, groups)
//! is escaped. The polars are also written alone as SVG files (`dpcap level1 --plot`).

use std::fmt::{self, Write as _};

use super::ActuatorType;
use super::capability::{DirectionDetail, Level1Report};
use super::loads::DYNAMIC_FACTOR;

/// The whole report as one HTML document.
pub fn html(report: &Level1Report) -> String {
    let mut out = String::new();
    write_report(&mut out, report).expect("writing to a String cannot fail");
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

fn limit_wind_polar(report: &Level1Report, standalone: bool) -> String {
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

fn write_report(out: &mut String, r: &Level1Report) -> fmt::Result {
    let units = Units::of(r);
    head(out, r)?;
    title(out, r)?;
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
    writeln!(
        out,
        "<footer>dpcap {} &middot; DNV-ST-0111 Level 1</footer>\n</body>\n</html>",
        env!("CARGO_PKG_VERSION")
    )
}

const CSS: &str = "\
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

fn head(out: &mut String, r: &Level1Report) -> fmt::Result {
    writeln!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>DNV-ST-0111 Level 1 DP capability: {}</title>\n<style>\n{CSS}</style>\n\
         </head>\n<body>",
        esc(&r.vessel)
    )
}

fn edition_text(r: &Level1Report) -> &'static str {
    match r.edition {
        super::Edition::Dnv2016 => "DNVGL-ST-0111, July 2016",
        super::Edition::Dnv2021 => "DNV-ST-0111, December 2021",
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

fn na(n: Option<u8>) -> String {
    n.map_or_else(|| "NA".to_string(), |v| v.to_string())
}

fn numbers_section(out: &mut String, r: &Level1Report) -> fmt::Result {
    let n = &r.numbers;
    writeln!(
        out,
        "<table class=\"keep\"><caption>DP capability numbers</caption>\n\
         <thead><tr><th></th><th>Condition</th><th>Directions</th><th>DP number</th></tr></thead>\n\
         <tbody>\n\
         <tr><th>A</th><td>intact</td><td>330&deg;&ndash;30&deg; (bow &plusmn;30&deg;)</td><td class=\"n\">{}</td></tr>\n\
         <tr><th>B</th><td>intact</td><td>all</td><td class=\"n\">{}</td></tr>\n\
         <tr><th>C</th><td>worst case single failure</td><td>330&deg;&ndash;30&deg;</td><td class=\"n\">{}</td></tr>\n\
         <tr><th>D</th><td>worst case single failure</td><td>all</td><td class=\"n\">{}</td></tr>\n\
         </tbody></table>",
        n.a,
        n.b,
        na(n.c),
        na(n.d)
    )?;
    if r.failures.is_empty() {
        writeln!(
            out,
            "<p class=\"note\">No redundancy groups: C and D are NA (a non-redundant system).</p>"
        )?;
    } else {
        let groups: Vec<String> = r.failures.iter().map(|f| esc(&f.group)).collect();
        writeln!(
            out,
            "<p class=\"note\">Failure cases: loss of each redundancy group ({}); the worst \
             case is per direction the lowest of them.</p>",
            groups.join(", ")
        )?;
    }
    Ok(())
}

fn environment_table(out: &mut String, r: &Level1Report) -> fmt::Result {
    writeln!(
        out,
        "<table class=\"keep\"><caption>Table 2-1: environment per DP number{}</caption>\n\
         <thead><tr><th>DP number</th><th>Wind m/s</th><th>Hs m</th><th>Tp s</th>\
         <th>Current m/s</th></tr></thead>\n<tbody>",
        if r.froude_scale == 1.0 {
            ""
        } else {
            " (at model scale)"
        }
    )?;
    for e in &r.environment {
        writeln!(
            out,
            "<tr><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>\
             <td class=\"n\">{}</td><td class=\"n\">{}</td></tr>",
            e.dp_number,
            fixed(e.wind_mps, 2),
            num(e.hs_m),
            if e.tp_s > 0.0 {
                num(e.tp_s)
            } else {
                "NA".into()
            },
            fixed(e.current_mps, 2)
        )?;
    }
    writeln!(out, "</tbody></table>")
}

fn hull_table(out: &mut String, r: &Level1Report) -> fmt::Result {
    let h = &r.hull;
    let skegs = if h.skegs.is_empty() {
        "none".to_string()
    } else {
        h.skegs
            .iter()
            .map(|s| format!("({}, {})", num(s[0]), num(s[1])))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let rows: [(&str, &str, String, &str); 17] = [
        ("Length over all", "LOA", num(h.loa), "m"),
        ("Length between perpendiculars", "Lpp", num(h.lpp), "m"),
        ("Breadth", "B", num(h.beam), "m"),
        ("Draught", "T", num(h.draft), "m"),
        ("Length of the submerged hull", "Los", num(h.los), "m"),
        (
            "Middle of Los from Lpp/2",
            "x<sub>Los</sub>",
            num(h.x_los),
            "m",
        ),
        (
            "Bow angle",
            "&alpha;",
            format!(
                "{} ({}&deg;)",
                fixed(h.bow_angle_rad, 4),
                fixed(h.bow_angle_rad.to_degrees(), 1)
            ),
            "rad",
        ),
        (
            "Aft waterplane area coefficient",
            "C<sub>WLaft</sub>",
            fixed(h.c_wl_aft, 3),
            "-",
        ),
        (
            "Aftmost skeg point(s) (x, y)",
            "x, y<sub>skeg</sub>",
            skegs,
            "m",
        ),
        (
            "Frontal wind area",
            "A<sub>F,wind</sub>",
            num(h.wind_frontal_area),
            "m&sup2;",
        ),
        (
            "Lateral wind area",
            "A<sub>L,wind</sub>",
            num(h.wind_lateral_area),
            "m&sup2;",
        ),
        (
            "Centre of the lateral wind area",
            "x<sub>L,air</sub>",
            num(h.wind_x_lateral),
            "m",
        ),
        (
            "Frontal current area",
            "A<sub>F,current</sub>",
            num(h.current_frontal_area),
            "m&sup2;",
        ),
        (
            "Lateral current area",
            "A<sub>L,current</sub>",
            num(h.current_lateral_area),
            "m&sup2;",
        ),
        (
            "Centre of the lateral current area",
            "x<sub>L,current</sub>",
            num(h.current_x_lateral),
            "m",
        ),
        (
            "Density of air",
            "&rho;<sub>air</sub>",
            num(h.rho_air),
            "kg/m&sup3;",
        ),
        (
            "Density of water",
            "&rho;<sub>water</sub>",
            num(h.rho_water),
            "kg/m&sup3;",
        ),
    ];
    writeln!(
        out,
        "<table class=\"keep\"><caption>Table A-2: hull data</caption>\n\
         <thead><tr><th>Quantity</th><th>Symbol</th><th>Value</th><th>Unit</th></tr></thead>\n<tbody>"
    )?;
    for (what, symbol, value, unit) in rows {
        writeln!(
            out,
            "<tr><td>{what}</td><td>{symbol}</td><td class=\"n\">{value}</td><td>{unit}</td></tr>"
        )?;
    }
    writeln!(out, "</tbody></table>")
}

fn actuator_label(t: ActuatorType) -> &'static str {
    match t {
        ActuatorType::Azimuth => "azimuth",
        ActuatorType::Pod => "pod",
        ActuatorType::ShaftLine => "shaft line",
        ActuatorType::Tunnel => "tunnel",
        ActuatorType::Cycloidal => "cycloidal",
    }
}

fn actuator_table(out: &mut String, r: &Level1Report, u: &Units) -> fmt::Result {
    let f = u.force;
    writeln!(
        out,
        "<table class=\"keep\"><caption>Table A-3: actuator data and nominal thrust</caption>\n\
         <thead><tr><th>Thruster</th><th>Type</th><th>D m</th><th>P<sub>B</sub> {p}</th>\
         <th>x m</th><th>y m</th><th>z m</th><th>Switchboards</th>\
         <th>T<sub>nom</sub> ahead {f}</th><th>T<sub>nom</sub> astern {f}</th>\
         <th>T<sub>eff</sub> {f}</th><th>Source</th></tr></thead>\n<tbody>",
        p = u.power.name,
        f = f.name
    )?;
    for t in &r.thrusters {
        writeln!(
            out,
            "<tr><td>{}</td><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>\
             <td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td>{}</td>\
             <td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td>{}</td></tr>",
            esc(&t.name),
            actuator_label(t.actuator_type),
            num(t.diameter),
            t.power_kw.map_or("&ndash;".into(), |p| u.power.show(p)),
            num(t.x),
            num(t.y),
            t.z.map_or("&ndash;".into(), num),
            esc_list(&t.switchboards),
            f.show(t.nominal_thrust_n),
            f.show(t.nominal_thrust_astern_n),
            f.show(t.effective_thrust_n),
            if t.from_maker {
                "maker (max_thrust)"
            } else {
                "formula"
            }
        )?;
    }
    writeln!(
        out,
        "</tbody></table>\n<p class=\"note\">T<sub>eff</sub> = T<sub>nom</sub> &times; \
         &beta;<sub>misc</sub> (0.9), before the direction-dependent losses.</p>"
    )
}

fn power_table(out: &mut String, r: &Level1Report, u: &Units) -> fmt::Result {
    let p = u.power;
    writeln!(
        out,
        "<table class=\"keep\"><caption>Table A-5: power supply of the thrusters</caption>\n\
         <thead><tr><th>Thruster</th><th>Switchboards</th><th>P<sub>B</sub> {}</th></tr></thead>\n<tbody>",
        p.name
    )?;
    for t in &r.thrusters {
        writeln!(
            out,
            "<tr><td>{}</td><td>{}</td><td class=\"n\">{}</td></tr>",
            esc(&t.name),
            esc_list(&t.switchboards),
            t.power_kw.map_or("&ndash;".into(), |v| p.show(v))
        )?;
    }
    writeln!(out, "</tbody></table>")?;
    let pools = r
        .intact
        .details
        .first()
        .map_or(&[][..], |d| d.switchboards.as_slice());
    if pools.is_empty() {
        return writeln!(
            out,
            "<p class=\"note\">No power system given: the thrust is not limited by power.</p>"
        );
    }
    writeln!(
        out,
        "<table class=\"keep\"><caption>Switchboards (intact; joined by closed bus-ties)</caption>\n\
         <thead><tr><th>Switchboard</th><th>Available for thrusters {}</th></tr></thead>\n<tbody>",
        p.name
    )?;
    for s in pools {
        writeln!(
            out,
            "<tr><td>{}</td><td class=\"n\">{}</td></tr>",
            esc(&s.name),
            p.show(s.available_kw)
        )?;
    }
    writeln!(
        out,
        "</tbody></table>\n<p class=\"note\">Available: generated power less the 10 % reserve of \
         electrical power.</p>"
    )
}

fn forbidden_table(out: &mut String, r: &Level1Report) -> fmt::Result {
    writeln!(
        out,
        "<table class=\"keep\"><caption>Table A-6: forbidden zones (intact)</caption>\n\
         <thead><tr><th>Thruster</th><th>Forbidden thrust directions, from&ndash;to &deg;</th>\
         </tr></thead>\n<tbody>"
    )?;
    for t in &r.thrusters {
        let sectors = if t.forbidden_sectors_deg.is_empty() {
            "none".to_string()
        } else {
            t.forbidden_sectors_deg
                .iter()
                .map(|s| format!("{}&ndash;{}", fixed(s[0], 1), fixed(s[1], 1)))
                .collect::<Vec<_>>()
                .join(", ")
        };
        writeln!(out, "<tr><td>{}</td><td>{sectors}</td></tr>", esc(&t.name))?;
    }
    writeln!(out, "</tbody></table>")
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

fn per_direction_table(out: &mut String, r: &Level1Report) -> fmt::Result {
    writeln!(
        out,
        "<section class=\"major\">\n<h2>Results per direction</h2>\n\
         <table class=\"long\"><caption>Table A-1 / A-7: DP number and limiting wind per \
         direction</caption>\n<thead><tr><th>Direction &deg;</th><th>Intact</th>\
         <th>Intact wind m/s</th>"
    )?;
    for f in &r.failures {
        write!(out, "<th>Loss of {}</th>", esc(&f.group))?;
    }
    if r.worst_case.is_some() {
        write!(
            out,
            "<th>Worst case</th><th>Worst wind m/s</th><th>Worst group</th>"
        )?;
    }
    writeln!(out, "</tr></thead>\n<tbody>")?;
    for (k, d) in r.directions_deg.iter().enumerate() {
        write!(
            out,
            "<tr><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>",
            fixed(*d, 1),
            at(&r.intact.dp_number, k),
            at_wind(&r.intact.limit_wind_mps, k)
        )?;
        for f in &r.failures {
            write!(out, "<td class=\"n\">{}</td>", at(&f.dp_number, k))?;
        }
        if let Some(w) = &r.worst_case {
            write!(
                out,
                "<td class=\"n\">{}</td><td class=\"n\">{}</td><td>{}</td>",
                at(&w.dp_number, k),
                at_wind(&w.limit_wind_mps, k),
                w.group.get(k).map_or(String::new(), |g| esc(g))
            )?;
        }
        writeln!(out, "</tr>")?;
    }
    writeln!(out, "</tbody></table>\n</section>")
}

fn at(numbers: &[u8], k: usize) -> String {
    numbers.get(k).map_or("&ndash;".into(), u8::to_string)
}

fn at_wind(winds: &[f64], k: usize) -> String {
    winds.get(k).map_or("&ndash;".into(), |&w| fixed(w, 2))
}

fn intact_details(out: &mut String, r: &Level1Report, u: &Units) -> fmt::Result {
    let details: Vec<(&DirectionDetail, Option<&str>)> =
        r.intact.details.iter().map(|d| (d, None)).collect();
    details_section(
        out,
        "Intact vessel at the limit",
        &details,
        u,
        r.dynamic_factor,
    )
}

fn worst_details(out: &mut String, r: &Level1Report, u: &Units) -> fmt::Result {
    let Some(w) = &r.worst_case else {
        return Ok(());
    };
    let details: Vec<(&DirectionDetail, Option<&str>)> = w
        .group
        .iter()
        .enumerate()
        .filter_map(|(k, g)| {
            let failure = r.failures.iter().find(|f| &f.group == g)?;
            Some((failure.details.get(k)?, Some(g.as_str())))
        })
        .collect();
    details_section(
        out,
        "Worst case single failure at the limit",
        &details,
        u,
        r.dynamic_factor,
    )
}

/// Tables of one case: per direction the weather and loads at the limit, what binds,
/// every thruster and every switchboard.
fn details_section(
    out: &mut String,
    heading: &str,
    details: &[(&DirectionDetail, Option<&str>)],
    u: &Units,
    factor: f64,
) -> fmt::Result {
    writeln!(out, "<section class=\"major\">\n<h2>{heading}</h2>")?;
    loads_table(out, details, u, factor)?;
    thrusters_table(out, details, u)?;
    switchboards_table(out, details, u)?;
    writeln!(out, "</section>")
}

fn loads_table(
    out: &mut String,
    details: &[(&DirectionDetail, Option<&str>)],
    u: &Units,
    factor: f64,
) -> fmt::Result {
    let with_group = details.iter().any(|(_, g)| g.is_some());
    let (f, m) = (u.force.name, u.moment.name);
    writeln!(
        out,
        "<table class=\"long\"><caption>Table A-7: weather and design load at the limit ({} \
         &times; wind + current + waves)</caption>\n<thead><tr><th>Dir &deg;</th>{}\
         <th>DP no.</th><th>Wind m/s</th><th>Current m/s</th><th>Hs m</th><th>Tp s</th>\
         <th>X {f}</th><th>Y {f}</th><th>N {m}</th><th>Binding</th></tr></thead>\n<tbody>",
        factor,
        if with_group {
            "<th>Group lost</th>"
        } else {
            ""
        }
    )?;
    for (d, group) in details {
        write!(
            out,
            "<tr><td class=\"n\">{}</td>",
            fixed(d.direction_deg, 1)
        )?;
        if with_group {
            write!(out, "<td>{}</td>", esc(group.unwrap_or("")))?;
        }
        writeln!(
            out,
            "<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>\
             <td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>\
             <td class=\"n\">{}</td><td class=\"n\">{}</td><td>{}</td></tr>",
            d.dp_number,
            fixed(d.limit_wind_mps, 2),
            fixed(d.current_mps, 2),
            num(d.hs_m),
            num(d.tp_s),
            u.force.show(d.design_load[0]),
            u.force.show(d.design_load[1]),
            u.moment.show(d.design_load[2]),
            binding(d)
        )?;
    }
    writeln!(out, "</tbody></table>")
}

fn binding(d: &DirectionDetail) -> String {
    if d.binding.is_empty() {
        "&ndash;".into()
    } else {
        esc_list(&d.binding)
    }
}

fn thrusters_table(
    out: &mut String,
    details: &[(&DirectionDetail, Option<&str>)],
    u: &Units,
) -> fmt::Result {
    writeln!(
        out,
        "<table class=\"long\"><caption>Tables A-8 / A-9: thrusters at the limit (least-effort \
         allocation of the design load)</caption>\n<thead><tr><th>Dir &deg;</th><th>Thruster</th>\
         <th>Utilisation %</th><th>Thrust {}</th><th>Angle &deg;</th><th>Loss factor \
         &beta;<sub>T</sub></th><th>Power {}</th></tr></thead>",
        u.force.name, u.power.name
    )?;
    for (d, _) in details {
        writeln!(out, "<tbody class=\"dir\">")?;
        for (i, t) in d.thrusters.iter().enumerate() {
            write!(out, "<tr>")?;
            if i == 0 {
                write!(
                    out,
                    "<td class=\"n\" rowspan=\"{}\">{}</td>",
                    d.thrusters.len(),
                    fixed(d.direction_deg, 1)
                )?;
            }
            if t.alive {
                writeln!(
                    out,
                    "<td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>\
                     <td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>",
                    esc(&t.name),
                    fixed(100.0 * t.utilisation, 1),
                    u.force.show(t.thrust_n),
                    fixed(t.angle_deg, 1),
                    fixed(t.loss_factor, 3),
                    u.power.show(t.power_kw)
                )?;
            } else {
                writeln!(
                    out,
                    "<td>{}</td><td colspan=\"5\">lost (failed group)</td></tr>",
                    esc(&t.name)
                )?;
            }
        }
        writeln!(out, "</tbody>")?;
    }
    writeln!(out, "</table>")
}

fn switchboards_table(
    out: &mut String,
    details: &[(&DirectionDetail, Option<&str>)],
    u: &Units,
) -> fmt::Result {
    if details.iter().all(|(d, _)| d.switchboards.is_empty()) {
        return Ok(());
    }
    let p = u.power.name;
    writeln!(
        out,
        "<table class=\"long\"><caption>Table A-10: power per switchboard at the limit\
         </caption>\n<thead><tr><th>Dir &deg;</th><th>Switchboard</th><th>Power {p}</th>\
         <th>Available {p}</th><th>Utilisation %</th></tr></thead>"
    )?;
    for (d, _) in details {
        writeln!(out, "<tbody class=\"dir\">")?;
        for (i, s) in d.switchboards.iter().enumerate() {
            write!(out, "<tr>")?;
            if i == 0 {
                write!(
                    out,
                    "<td class=\"n\" rowspan=\"{}\">{}</td>",
                    d.switchboards.len(),
                    fixed(d.direction_deg, 1)
                )?;
            }
            writeln!(
                out,
                "<td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>",
                esc(&s.name),
                u.power.show(s.power_kw),
                u.power.show(s.available_kw),
                fixed(100.0 * s.utilisation, 1)
            )?;
        }
        writeln!(out, "</tbody>")?;
    }
    writeln!(out, "</table>")
}

// ---- units and numbers ----

/// A display unit: its name and the factor from the SI (or kW) value.
#[derive(Clone, Copy)]
struct Unit {
    name: &'static str,
    factor: f64,
}

impl Unit {
    fn show(self, v: f64) -> String {
        num(v * self.factor)
    }
}

/// kN, kN m and kW at full scale; N, N m and W for a model whose thrusters are smaller.
struct Units {
    force: Unit,
    moment: Unit,
    power: Unit,
}

impl Units {
    fn of(r: &Level1Report) -> Units {
        let thrust = r
            .thrusters
            .iter()
            .map(|t| t.nominal_thrust_n)
            .fold(0.0, f64::max);
        let power = r
            .thrusters
            .iter()
            .filter_map(|t| t.power_kw)
            .fold(0.0, f64::max);
        let big = thrust >= 1000.0;
        Units {
            force: if big {
                Unit {
                    name: "kN",
                    factor: 1e-3,
                }
            } else {
                Unit {
                    name: "N",
                    factor: 1.0,
                }
            },
            moment: if big {
                Unit {
                    name: "kN&middot;m",
                    factor: 1e-3,
                }
            } else {
                Unit {
                    name: "N&middot;m",
                    factor: 1.0,
                }
            },
            power: if power >= 1.0 || power == 0.0 {
                Unit {
                    name: "kW",
                    factor: 1.0,
                }
            } else {
                Unit {
                    name: "W",
                    factor: 1e3,
                }
            },
        }
    }
}

/// `v` with `decimals` decimals; "&ndash;" when not finite; no "-0".
fn fixed(v: f64, decimals: usize) -> String {
    if !v.is_finite() {
        return "&ndash;".into();
    }
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// About four significant figures (at most 6 decimals, trailing zeros dropped), as the tables
/// print measured data.
fn num(v: f64) -> String {
    if !v.is_finite() {
        return "&ndash;".into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let decimals = (3 - v.abs().log10().floor() as i32).clamp(0, 6) as usize;
    let s = fixed(v, decimals);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Text for HTML content and attribute values.
pub fn esc(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            '\'' => s.push_str("&#39;"),
            c => s.push(c),
        }
    }
    s
}

fn esc_list(items: &[String]) -> String {
    items.iter().map(|s| esc(s)).collect::<Vec<_>>().join(", ")
}

// ---- the polars, hand-drawn SVG ----

/// A polar of labelled curves, each `(label, value per direction, dashed)`: DP numbers (rings
/// 1 to 11) when `numbers`, else limiting winds in m/s. Level 3 draws itself beside Level 1 with it.
pub fn polar_curves_svg(
    title: &str,
    directions_deg: &[f64],
    curves: &[(String, Vec<f64>, bool)],
    numbers: bool,
) -> String {
    const COLORS: [&str; 4] = ["#1f77b4", "#d62728", "#1f77b4", "#d62728"];
    let traces: Vec<Trace> = curves
        .iter()
        .enumerate()
        .map(|(i, (label, values, dashed))| Trace {
            label: label.clone(),
            color: COLORS[i % COLORS.len()],
            width: if *dashed { 1.5 } else { 2.5 },
            dash: dashed.then_some("6 4"),
            values: values.clone(),
        })
        .collect();
    let largest = traces
        .iter()
        .flat_map(|t| t.values.iter().copied())
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let plot = Polar {
        title: title.to_string(),
        unit: if numbers { "" } else { " m/s" },
        rings: if numbers {
            Rings::dp_numbers()
        } else {
            Rings::up_to(largest)
        },
        directions_deg,
    };
    plot.svg(&traces, true)
}

/// One case's values per direction.
struct CaseView<'a> {
    numbers: &'a [u8],
    winds: &'a [f64],
}

struct Trace {
    label: String,
    color: &'static str,
    width: f64,
    dash: Option<&'static str>,
    values: Vec<f64>,
}

const GROUP_COLORS: [&str; 6] = [
    "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
];

/// Intact (blue), each failure group (dashed), the combined worst case (red).
fn traces(r: &Level1Report, values: impl Fn(&CaseView) -> Vec<f64>) -> Vec<Trace> {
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
struct Rings {
    outer: f64,
    radii: Vec<f64>,
}

impl Rings {
    fn dp_numbers() -> Rings {
        Rings {
            outer: 11.0,
            radii: (1..=11).map(f64::from).collect(),
        }
    }

    /// Rings every 1, 2 or 5 times a power of ten, 3 to 8 of them, reaching past `largest`.
    fn up_to(largest: f64) -> Rings {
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

const SIZE: f64 = 520.0;
const CENTRE: (f64, f64) = (260.0, 290.0);
const RADIUS: f64 = 200.0;

/// (x, y) in the SVG of (direction deg, radius fraction): 0 deg up, clockwise.
fn point(direction_deg: f64, fraction: f64) -> (f64, f64) {
    let a = direction_deg.to_radians();
    (
        CENTRE.0 + RADIUS * fraction * a.sin(),
        CENTRE.1 - RADIUS * fraction * a.cos(),
    )
}

/// A polar plot: weather direction clockwise from the bow at the top, the value as the radius.
struct Polar<'a> {
    title: String,
    unit: &'static str,
    rings: Rings,
    directions_deg: &'a [f64],
}

impl Polar<'_> {
    fn svg(&self, traces: &[Trace], standalone: bool) -> String {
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

    fn grid(&self, s: &mut String) {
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
    fn trace(&self, s: &mut String, t: &Trace) {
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

fn dash(t: &Trace) -> String {
    t.dash
        .map_or(String::new(), |d| format!(" stroke-dasharray=\"{d}\""))
}

fn legend(s: &mut String, traces: &[Trace], top: f64) {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::level1::Edition;
    use crate::level1::capability::{Level1Options, level1};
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
