use dpcap_shared::*;
fn main() {
    let v = Vessel::builtin("tug-model").unwrap();
    let p = static_polar(&v, &StaticOptions::default()).unwrap();
    for (d, l) in p.directions_deg.iter().zip(&p.limit_wind_kn) { print!("{d}:{:.2} ", l.unwrap_or(f64::NAN)); }
    println!();
    let mut o = StaticOptions::default(); o.current_and_waves = true;
    let p = static_polar(&v, &o).unwrap();
    for (d, l) in p.directions_deg.iter().zip(&p.limit_wind_kn) { print!("{d}:{:.2} ", l.unwrap_or(f64::NAN)); }
    println!();
    // bollard steady state at voltage limit
    let plant = Plant::new(&v).unwrap();
    let integ = Integrator::new(&plant, 0.01);
    let mut s = PlantState::default();
    let mut inp = ActuatorInputs::default();
    for k in 0..3 { inp.voltage[k] = plant.thrusters[k].motor.voltage_limit; }
    inp.azimuth_command[0] = std::f64::consts::FRAC_PI_2; inp.azimuth_command[1] = -std::f64::consts::FRAC_PI_2;
    s.set_azimuth(2, std::f64::consts::FRAC_PI_2);
    let mut t = 0.0;
    for _ in 0..300 { s = integ.step(&plant, &s, &inp, |_| EnvironmentAt::calm(), t); t += 0.01; s.set_pose([0.0;3]); s.set_velocity([0.0;3]); }
    let (_, outs) = plant.thruster_forces(&s);
    for k in 0..3 { println!("{}: T={:.3} N omega={:.1} i={:.3}", plant.thrusters[k].name, outs[k].thrust, s.motor_speed(k), s.current(k)); }
}
