use dpcap_shared::Vessel;
use dpcap_shared::builtin_scenarios::builtin_scenario;
use dpcap_shared::simulation::simulate;
fn main() {
    let v = Vessel::builtin("tug-model").unwrap();
    let name = std::env::args().nth(1).unwrap();
    let sc = builtin_scenario(&name).unwrap();
    let run = simulate(&v, &sc).unwrap();
    println!("{:?}", run.summary);
    let s = &run.series;
    let c = |n: &str, i: usize| s.column(n).unwrap()[i];
    for i in (0..s.len()).step_by((s.len() / 20).max(1)) {
        println!(
            "t={:5.1} x={:6.3} y={:6.3} psi={:7.2} u={:6.3} v={:6.3} R=({:6.3},{:6.3},{:6.3}) D=({:6.3},{:6.3},{:6.3}) az0={:6.1}/{:6.1}",
            c("t_s", i),
            c("x_m", i),
            c("y_m", i),
            c("psi_deg", i),
            c("u_mps", i),
            c("v_mps", i),
            c("tau_r_x_n", i),
            c("tau_r_y_n", i),
            c("tau_r_n_nm", i),
            c("tau_d_x_n", i),
            c("tau_d_y_n", i),
            c("tau_d_n_nm", i),
            c("thrusters[0].azimuth_cmd_deg", i),
            c("thrusters[0].azimuth_deg", i)
        );
    }
}
