//! The mean loads of the time-domain model against Level 1's (the vessel pinned, DNV-ST-0111
//! [6.1.3.7]) at each direction's Level 1 limit, and what the thrusters give there:
//! `cargo run --release -p dpcap-shared --example level3_loads`.
use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::level1_hull;
use dpcap_shared::environment::EnvironmentAt;
use dpcap_shared::environment::level1_loads::level1_loads;
use dpcap_shared::environment::table_2_1::{sea_at_wind, table_2_1};
use dpcap_shared::plant::Plant;

fn main() {
    let vessel = Vessel::builtin("psv-80").expect("built in");
    let hull = level1_hull(&vessel).expect("Level 1 data");
    let plant = Plant::new(&vessel).expect("simulatable");
    let rows = table_2_1(1.0);
    let winds: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    println!("from  wind  | L1 X Y N (kN, kN, MN m) wind / current / waves | TD the same");
    for (i, deg) in (0..=180).step_by(10).enumerate() {
        let wind = winds.get(i).copied().unwrap_or(17.0);
        let sea = sea_at_wind(&rows, wind);
        let from = (deg as f64).to_radians();
        let l1 = level1_loads(&hull, &sea, from);
        let env = |w: f64, c: f64, hs: f64| EnvironmentAt {
            wind_speed: w,
            wind_from: from,
            current_speed: c,
            current_from: from,
            hs,
            tp: sea.tp_s,
            waves_from: from,
            slow_drift: 0.0,
        };
        let td_wind = plant.load_at_rest(&env(sea.wind_mps, 0.0, 0.0), 0.0);
        let td_current = plant.load_at_rest(&env(0.0, sea.current_mps, 0.0), 0.0);
        let td_waves = plant.load_at_rest(&env(0.0, 0.0, sea.hs_m), 0.0);
        let f = |v: [f64; 3]| format!("{:7.1} {:7.1} {:6.2}", v[0] / 1e3, v[1] / 1e3, v[2] / 1e6);
        println!(
            "{deg:4} {wind:5.2} | {} / {} / {} | {} / {} / {}",
            f(l1.wind),
            f(l1.current),
            f(l1.waves),
            f(td_wind),
            f(td_current),
            f(td_waves)
        );
    }
}
