//! The closed loop (issue: joystick and station keeping, dynamic polar): control, thrust
//! delivery, the paper's scenarios, determinism.

use dpcap_shared::Allocator;
use dpcap_shared::simulation::builtin_scenarios::{builtin_scenario, station_keeping};
use dpcap_shared::simulation::runner::{Run, scales, simulate};
use dpcap_shared::simulation::scenario::{Mode, Scenario};
mod common;
use common::tug;

fn run(name: &str) -> (Scenario, Run) {
    let s = builtin_scenario(name).unwrap_or_else(|| panic!("built-in {name}"));
    let r = simulate(&tug(), &s).unwrap();
    (s, r)
}

fn col<'a>(r: &'a Run, name: &str) -> &'a [f64] {
    r.series
        .column(name)
        .unwrap_or_else(|| panic!("channel {name}"))
}

#[test]
fn station_keeping_in_calm_water_holds_to_a_millimetre_for_600_s() {
    let mut s = station_keeping("calm", 0.0, 0.0, 600.0, 1);
    s.environment.wind = None;
    let r = simulate(&tug(), &s).unwrap();
    assert!(r.summary.passed);
    assert!(
        r.summary.max_position_error_m < 1e-3,
        "{}",
        r.summary.max_position_error_m
    );
    assert!(r.summary.max_heading_error_deg < 0.01);
    assert_eq!(r.summary.simulated_s, 600.0);
}

#[test]
fn setpoint_steps_settle_within_1_percent_and_stay() {
    for (name, channel, step) in [
        ("dnv-step-surge-10m", "x_m", 10.0 / 30.0),
        ("dnv-step-sway-10m", "y_m", 10.0 / 30.0),
        ("dnv-step-yaw-20deg", "psi_deg", 20.0),
    ] {
        let (_, r) = run(name);
        let t = col(&r, "t_s");
        let y = col(&r, channel);
        let settled = t.iter().position(|&t| t >= 100.0).unwrap();
        for i in settled..t.len() {
            assert!(
                (y[i] - step).abs() <= 0.01 * step,
                "{name}: {channel} = {} at {} s",
                y[i],
                t[i]
            );
        }
        // it did move: the step happened at 5 s
        let before = t.iter().position(|&t| t >= 4.9).unwrap();
        assert!(y[before].abs() < 1e-9);
    }
}

/// Peak of `channel` (signed by `sign`) between 3 s (azimuths slewed, motors spun up) and 10 s,
/// against what the allocator delivers for the run's saturated lever demand.
fn full_thrust_check(vessel: &dpcap_shared::Vessel, name: &str, axis: usize, sign: f64) {
    let mut allocator = Allocator::new(vessel).unwrap();
    let s = builtin_scenario(name).unwrap();
    let r = simulate(vessel, &s).unwrap();
    let Mode::Joystick { levers } = &s.mode else {
        panic!("joystick")
    };
    let last = levers[levers.len() - 1];
    let allocation = allocator
        .allocate(scales(vessel).to_si([last.x, last.y, last.n]))
        .unwrap();
    assert!(allocation.saturated);
    let max = allocation.delivered[axis] * sign;
    let channel = ["tau_d_x_n", "tau_d_y_n", "tau_d_n_nm"][axis];
    let (t, d) = (col(&r, "t_s"), col(&r, channel));
    let (a, b) = (
        t.iter().position(|&t| t >= 3.0).unwrap(),
        t.iter().position(|&t| t >= 10.0).unwrap(),
    );
    let peak = d[a..b].iter().map(|v| v * sign).fold(f64::MIN, f64::max);
    assert!(
        (peak / max - 1.0).abs() < 0.03,
        "{name}: delivered {peak} vs allocator maximum {max}"
    );
    assert!(
        d[a..].iter().all(|v| v * sign <= max * 1.03),
        "{name}: delivered above the allocation"
    );
}

#[test]
fn full_thrust_runs_reach_the_allocators_maximum() {
    // the thrust chain (allocator, speed loops, motors, propellers) on a hull held still
    let mut rig = tug();
    *rig.hull.mass.as_mut().unwrap() *= 1e6;
    *rig.hull.izz.as_mut().unwrap() *= 1e6;
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let name = format!(
                "dnv-full-thrust-{}-{}",
                ["surge", "sway", "yaw"][axis],
                if sign > 0.0 { "pos" } else { "neg" }
            );
            full_thrust_check(&rig, &name, axis, sign);
        }
    }
    // free to move, surge and sway still reach it; in yaw the tug spins up to 45 deg/s within
    // 2 s and the inflow of that rotation costs the voltage-limited motors about 15 % of thrust
    full_thrust_check(&tug(), "dnv-full-thrust-surge-pos", 0, 1.0);
    full_thrust_check(&tug(), "dnv-full-thrust-sway-neg", 1, -1.0);
}

#[test]
fn paper_joystick_delivers_what_is_requested_and_turns_about_180_deg() {
    let (s, r) = run("paper-joystick");
    let Mode::Joystick { levers } = &s.mode else {
        panic!("joystick")
    };
    let t = col(&r, "t_s");
    let sc = scales(&tug());
    // within each lever plateau, after 4 s of transients, delivered meets requested within 5 %
    let mut checked = 0;
    for w in levers.windows(2) {
        let (a, b) = (w[0], w[1]);
        if (a.x, a.y, a.n) != (b.x, b.y, b.n) || (a.x, a.y, a.n) == (0.0, 0.0, 0.0) {
            continue;
        }
        for (req, del, scale) in [
            ("tau_r_x_n", "tau_d_x_n", sc.force),
            ("tau_r_y_n", "tau_d_y_n", sc.force),
            ("tau_r_n_nm", "tau_d_n_nm", sc.moment),
        ] {
            let (rq, dl) = (col(&r, req), col(&r, del));
            let largest = rq.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..t.len() {
                if t[i] >= a.t_s + 4.0 && t[i] <= b.t_s {
                    // 5 % of the demand; 1 % of the channel's largest demand where it asks ~0
                    let tolerance = (0.05 * rq[i].abs()).max(0.01 * largest).max(1e-4 * scale);
                    assert!(
                        (dl[i] - rq[i]).abs() <= tolerance,
                        "{req} at {} s: {} vs {}",
                        t[i],
                        dl[i],
                        rq[i]
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 300);
    // the yaw phase (44-58 s, levers N* only) turns the boat anticlockwise about 180 deg on the spot
    let psi = col(&r, "psi_deg");
    let (x, y) = (col(&r, "x_m"), col(&r, "y_m"));
    let i0 = t.iter().position(|&v| v >= 43.0).unwrap();
    let i1 = t.iter().position(|&v| v >= 65.0).unwrap();
    let turn = psi[i1] - psi[i0];
    assert!((-210.0..=-150.0).contains(&turn), "turned {turn} deg");
    let drift = (x[i1] - x[i0]).hypot(y[i1] - y[i0]);
    assert!(
        drift < 0.1 * tug().hull.loa,
        "drifted {drift} m while turning"
    );
    // the crab goes to port
    assert!(y[t.iter().position(|&v| v >= 15.0).unwrap()] < -0.5);
}

#[test]
fn paper_station_keeping_160_deg_8_kn_stays_inside_0_7_loa() {
    let (_, r) = run("paper-sk-160-8kn");
    assert!(r.summary.passed, "{:?}", r.summary);
    assert!(r.summary.max_position_error_m < 0.7 * tug().hull.loa);
    assert_eq!(r.summary.simulated_s, 600.0);
    let wind = col(&r, "wind_speed_mps");
    let mean = dpcap_shared::base::units::knots_to_mps(8.0);
    let peak = wind.iter().fold(0.0f64, |m, v| m.max((v - mean).abs()));
    assert!(
        peak <= 0.05 * mean * 1.0001 && peak > 0.03 * mean,
        "gust peak {peak}"
    );
}

#[test]
fn same_seed_is_bit_identical_and_another_seed_gives_other_gusts() {
    let a = simulate(&tug(), &station_keeping("a", 9.0, 120.0, 120.0, 7)).unwrap();
    let b = simulate(&tug(), &station_keeping("a", 9.0, 120.0, 120.0, 7)).unwrap();
    assert_eq!(a, b);
    let c = simulate(&tug(), &station_keeping("a", 9.0, 120.0, 120.0, 8)).unwrap();
    assert_ne!(
        a.series.column("wind_speed_mps"),
        c.series.column("wind_speed_mps")
    );
}

#[test]
fn free_floating_drifts_downwind() {
    for (name, axis, sign) in [
        ("dnv-free-floating-0", "x_m", -1.0),
        ("dnv-free-floating-90", "y_m", -1.0),
        ("dnv-free-floating-180", "x_m", 1.0),
        ("dnv-free-floating-270", "y_m", 1.0),
    ] {
        let (_, r) = run(name);
        let last = *col(&r, axis).last().unwrap();
        assert!(last * sign > 0.1, "{name}: {axis} ended at {last}");
        assert!(col(&r, "thrusters[0].thrust_n").iter().all(|&t| t == 0.0));
    }
}

#[test]
fn halving_the_step_barely_changes_a_station_keeping_run() {
    // the default step against half of it
    let coarse = station_keeping("dt", 8.0, 160.0, 600.0, 3);
    let mut fine = coarse.clone();
    fine.dt_s = coarse.dt_s / 2.0;
    let (a, b) = (
        simulate(&tug(), &coarse).unwrap().summary,
        simulate(&tug(), &fine).unwrap().summary,
    );
    assert!(
        (a.max_position_error_m / b.max_position_error_m - 1.0).abs() < 0.005,
        "{a:?} vs {b:?}"
    );
    assert!((a.max_heading_error_deg / b.max_heading_error_deg - 1.0).abs() < 0.005);
}

#[test]
fn halving_the_step_changes_every_adaptive_dynamic_limit_by_less_than_half_a_percent() {
    use dpcap_shared::capability::dynamic_capability::CaseSettings;
    let vessel = tug();
    let directions: Vec<f64> = (0..19).map(|i| f64::from(i) * 10.0).collect();
    let starts = common::static_limits_kn(&vessel, &directions);
    // resolution 0.01 kn, well below the 0.5 % asked of the comparison
    let limits = |dt: f64| common::adaptive_limits_at_step(&vessel, &directions, &starts, dt);
    let step = CaseSettings::default().dt_s;
    let (coarse, fine) = (limits(step), limits(step / 2.0));
    for (c, f) in coarse.iter().zip(&fine) {
        assert!(f.limit_kn > 0.0);
        let change = (c.limit_kn / f.limit_kn - 1.0).abs();
        assert!(
            change < 0.005,
            "{} deg: {} kn at dt {step} vs {} kn at dt {}",
            c.direction_deg,
            c.limit_kn,
            f.limit_kn,
            step / 2.0
        );
    }
}

/// The onset transients a coarse step gets wrong first (`shared/examples/step_transients.rs`,
/// docs/model.md "Runner"): at the default step, the joystick's heading after 15 s of crabbing
/// and the heading peak of the 10 deg, 11 kn station-keeping case are within 0.2 % of a run at
/// 0.005 s.
#[test]
fn the_default_steps_onset_transients_are_within_0_2_percent_of_a_fine_steps() {
    let transients = |dt: f64| {
        let mut joystick = builtin_scenario("paper-joystick").unwrap();
        joystick.dt_s = dt;
        joystick.record_hz = joystick.record_hz.min(1.0 / dt);
        let r = simulate(&tug(), &joystick).unwrap();
        let at_15 = col(&r, "t_s").iter().position(|&t| t >= 15.0).unwrap();
        let crab_yaw = col(&r, "psi_deg")[at_15];
        let mut gusty = station_keeping("onset", 11.0, 10.0, 60.0, 1);
        gusty.dt_s = dt;
        let peak = simulate(&tug(), &gusty)
            .unwrap()
            .summary
            .max_heading_error_deg;
        (crab_yaw, peak)
    };
    let default = dpcap_shared::simulation::scenario::DEFAULT_DT_S;
    let ((yaw, peak), (fine_yaw, fine_peak)) = (transients(default), transients(0.005));
    assert!(
        fine_yaw < -10.0 && fine_peak > 10.0,
        "{fine_yaw}, {fine_peak}"
    );
    assert!(
        (yaw / fine_yaw - 1.0).abs() < 0.002,
        "{yaw} vs {fine_yaw} deg"
    );
    assert!(
        (peak / fine_peak - 1.0).abs() < 0.002,
        "{peak} vs {fine_peak} deg"
    );
}
