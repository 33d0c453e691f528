//! The results: the numbers, the per-direction table, and the state at the limit
//! for the intact and the worst case: loads, thrusters and switchboards.

use super::*;

pub(super) fn numbers_section(out: &mut String, r: &Level1Report) -> fmt::Result {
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

pub(super) fn per_direction_table(out: &mut String, r: &Level1Report) -> fmt::Result {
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

pub(super) fn intact_details(out: &mut String, r: &Level1Report, u: &Units) -> fmt::Result {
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

pub(super) fn worst_details(out: &mut String, r: &Level1Report, u: &Units) -> fmt::Result {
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
pub(super) fn details_section(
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

pub(super) fn loads_table(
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

pub(super) fn binding(d: &DirectionDetail) -> String {
    if d.binding.is_empty() {
        "&ndash;".into()
    } else {
        esc_list(&d.binding)
    }
}

pub(super) fn thrusters_table(
    out: &mut String,
    details: &[(&DirectionDetail, Option<&str>)],
    u: &Units,
) -> fmt::Result {
    writeln!(
        out,
        "<table class=\"long\"><caption>Tables A-8 / A-9: thrusters at the limit (the allocation \
         that holds the design load there)</caption>\n<thead><tr><th>Dir &deg;</th><th>Thruster</th>\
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

pub(super) fn switchboards_table(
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
