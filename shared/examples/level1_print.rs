use dpcap_shared::Vessel;
use dpcap_shared::level1::capability::{Level1Options, level1};
fn main() {
    for name in ["psv-80", "tug-model"] {
        let v = Vessel::builtin(name).unwrap();
        for edition in [
            dpcap_shared::level1::Edition::Dnv2021,
            dpcap_shared::level1::Edition::Dnv2016,
        ] {
            let t = std::time::Instant::now();
            let r = level1(
                &v,
                &Level1Options {
                    edition,
                    ..Default::default()
                },
            )
            .unwrap();
            println!(
                "{name} {:?} {} in {:?} solves {}",
                edition,
                r.notation,
                t.elapsed(),
                dpcap_shared::sector_allocation::SOLVES
                    .swap(0, std::sync::atomic::Ordering::Relaxed)
            );
            println!(
                " iterations {}",
                dpcap_shared::sector_allocation::ITERATIONS
                    .swap(0, std::sync::atomic::Ordering::Relaxed)
            );
            println!(" intact {:?}", r.intact.dp_number);
            for f in &r.failures {
                println!(" {} {:?}", f.group, f.dp_number);
            }
            println!(
                " lim {:?}",
                r.intact
                    .limit_wind_mps
                    .iter()
                    .map(|v| (v * 10.0).round() / 10.0)
                    .collect::<Vec<_>>()
            );
            println!(
                " binding {:?}",
                r.intact
                    .details
                    .iter()
                    .map(|d| d.binding.join("|"))
                    .collect::<Vec<_>>()
            );
            for th in &r.thrusters {
                println!(
                    "  {} {:.1} kN sectors {:?}",
                    th.name,
                    th.nominal_thrust_n / 1e3,
                    th.forbidden_sectors_deg
                );
            }
        }
    }
}
