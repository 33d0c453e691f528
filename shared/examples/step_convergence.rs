//! The tug's adaptive dynamic limits (19 directions, 600 s, resolution 0.01 kn) at the steps
//! given as arguments: `cargo run --release -p dpcap-shared --example step_convergence 0.05 0.025`.
use dpcap_shared::capability::dynamic_capability::CaseSettings;
use dpcap_shared::{StaticOptions, Vessel, static_polar};

fn main() {
    let vessel = Vessel::builtin("tug-model").expect("built in");
    let directions: Vec<f64> = (0..19).map(|i| f64::from(i) * 10.0).collect();
    let options = StaticOptions {
        directions_deg: directions.clone(),
        ..StaticOptions::default()
    };
    let polar = static_polar(&vessel, &options).expect("the static polar");
    let starts: Vec<f64> = polar
        .limit_wind_kn
        .iter()
        .map(|l| l.expect("a limit"))
        .collect();
    let steps: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("a step"))
        .collect();
    let mut all = vec![];
    for &dt in &steps {
        let settings = CaseSettings {
            dt_s: dt,
            ..CaseSettings::default()
        };
        let t = std::time::Instant::now();
        let limits = dpcap_shared::work::parallel::adaptive_limits(
            &vessel,
            &settings,
            &directions,
            &starts,
            0.01,
            1,
            &|_| {},
        )
        .expect("the limits");
        eprintln!("dt {dt}: {:.1} s", t.elapsed().as_secs_f64());
        all.push(limits);
    }
    for (k, d) in directions.iter().enumerate() {
        let row: Vec<String> = all
            .iter()
            .map(|l| format!("{:.3}", l[k].limit_kn))
            .collect();
        let worst = all
            .iter()
            .map(|l| (l[k].limit_kn / all[all.len() - 1][k].limit_kn - 1.0).abs())
            .fold(0.0, f64::max);
        println!(
            "{d:5.0} deg: {} (largest change {:.2} %)",
            row.join("  "),
            worst * 100.0
        );
    }
}
