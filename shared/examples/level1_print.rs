//! Prints the Level 1 of a built-in vessel as a markdown table (docs/validation.md):
//! `cargo run --release -p dpcap-shared --example level1_print -- psv-80 2021`.
use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::{Level1Options, level1};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args.get(1).map_or("psv-80", String::as_str);
    let edition = args
        .get(2)
        .map_or("2021", String::as_str)
        .parse()
        .unwrap_or_default();
    let vessel = Vessel::builtin(name).expect("a built-in vessel");
    let start = std::time::Instant::now();
    let r = level1(
        &vessel,
        &Level1Options {
            edition,
            ..Default::default()
        },
    )
    .expect("Level 1");
    println!("{} {} ({:?})", r.vessel, r.notation, start.elapsed());
    println!(
        "| dir (deg) | intact | wind (m/s) | binding | worst | group | wind (m/s) | binding |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- |");
    for (k, d) in r.directions_deg.iter().enumerate() {
        let i = &r.intact.details[k];
        let (wn, wg, ww, wb) = match &r.worst_case {
            Some(w) => {
                let f = r.failures.iter().find(|f| f.group == w.group[k]).unwrap();
                (
                    w.dp_number[k].to_string(),
                    w.group[k].clone(),
                    format!("{:.1}", w.limit_wind_mps[k]),
                    f.details[k].binding.join(", "),
                )
            }
            None => ("NA".into(), "-".into(), "-".into(), "-".into()),
        };
        println!(
            "| {d} | {} | {:.1} | {} | {wn} | {wg} | {ww} | {wb} |",
            i.dp_number,
            i.limit_wind_mps,
            i.binding.join(", ")
        );
    }
    for t in &r.thrusters {
        println!(
            "{}: T_nom {:.2} kN, astern {:.2} kN, sectors {:?}",
            t.name,
            t.nominal_thrust_n / 1e3,
            t.nominal_thrust_astern_n / 1e3,
            t.forbidden_sectors_deg
                .iter()
                .map(|s| [s[0].round(), s[1].round()])
                .collect::<Vec<_>>()
        );
    }
}
