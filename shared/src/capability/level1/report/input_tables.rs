//! The input tables of Appendix A: the environment (Table 2-1 as used), the hull, the
//! actuators, the power system and the forbidden sectors.

use super::*;

pub(super) fn environment_table(out: &mut String, r: &Level1Report) -> fmt::Result {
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

pub(super) fn hull_table(out: &mut String, r: &Level1Report) -> fmt::Result {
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

pub(super) fn actuator_label(t: ActuatorType) -> &'static str {
    match t {
        ActuatorType::Azimuth => "azimuth",
        ActuatorType::Pod => "pod",
        ActuatorType::ShaftLine => "shaft line",
        ActuatorType::Tunnel => "tunnel",
        ActuatorType::Cycloidal => "cycloidal",
    }
}

pub(super) fn actuator_table(out: &mut String, r: &Level1Report, u: &Units) -> fmt::Result {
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

pub(super) fn power_table(out: &mut String, r: &Level1Report, u: &Units) -> fmt::Result {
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

pub(super) fn forbidden_table(out: &mut String, r: &Level1Report) -> fmt::Result {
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
