use dpcap_shared::Vessel;
use dpcap_shared::gust::{GustSpec, Spectrum};
use dpcap_shared::scenario::*;
use dpcap_shared::simulation::simulate;
fn main() {
    let v = Vessel::builtin("tug-model").unwrap();
    let args: Vec<String> = std::env::args().collect();
    let speed: f64 = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(8.0);
    let dir: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(160.0);
    let dt: f64 = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(0.02);
    let sc = Scenario {
        name: "probe".into(),
        description: String::new(),
        vessel: "tug-model".into(),
        duration_s: 600.0,
        dt_s: dt,
        record_hz: 10.0,
        controller: None,
        mode: Mode::StationKeeping { setpoints: vec![] },
        environment: EnvironmentSpec {
            wind: Some(WindSpec {
                speed_kn: speed,
                from_deg: dir,
                gust: Some(GustSpec {
                    spectrum: Spectrum::Davenport {
                        kappa: 0.003,
                        length_m: 1200.0,
                    },
                    components: 64,
                    f_min_hz: 0.002,
                    f_max_hz: 0.5,
                    peak_fraction: Some(0.05),
                }),
            }),
            current: None,
            waves: None,
        },
        criteria: Some(Criteria {
            stop_on_failure: false,
            ..Criteria::default()
        }),
        seed: 1,
        initial: InitialState::default(),
    };
    let t0 = std::time::Instant::now();
    let run = simulate(&v, &sc).unwrap();
    println!("{:?} in {:?}", run.summary, t0.elapsed());
    let s = &run.series;
    let x = s.column("x_m").unwrap();
    let y = s.column("y_m").unwrap();
    let p = s.column("psi_deg").unwrap();
    for i in (0..s.len()).step_by(s.len() / 12) {
        println!(
            "t={:.0} x={:.3} y={:.3} psi={:.2} tauR=({:.3},{:.3},{:.3}) T0={:.3} T2={:.3}",
            s.column("t_s").unwrap()[i],
            x[i],
            y[i],
            p[i],
            s.column("tau_r_x_n").unwrap()[i],
            s.column("tau_r_y_n").unwrap()[i],
            s.column("tau_r_n_nm").unwrap()[i],
            s.column("thrusters[0].thrust_n").unwrap()[i],
            s.column("thrusters[2].thrust_n").unwrap()[i]
        );
    }
}
