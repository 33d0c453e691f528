//! Vessel files: bad values give errors that name the field and the reason.

use dpcap_shared::Vessel;
mod common;
use common::tug;

fn errors_of(v: &Vessel) -> Vec<String> {
    match v.validate() {
        Err(e) => e.0.iter().map(ToString::to_string).collect(),
        Ok(()) => panic!("expected validation errors"),
    }
}

#[test]
fn negative_diameter_is_named_with_its_index() {
    let mut v = tug();
    v.thrusters[1].diameter = -0.05;
    assert_eq!(
        errors_of(&v),
        vec!["thrusters[1].diameter: must be > 0, got -0.05"]
    );
}

#[test]
fn nan_and_infinite_values_are_rejected() {
    let mut v = tug();
    v.hull.mass = Some(f64::NAN);
    v.thrusters[0].motor.as_mut().unwrap().inductance = f64::INFINITY;
    let e = errors_of(&v);
    assert!(
        e.contains(&"hull.mass: must be a finite number, got NaN".to_string()),
        "{e:?}"
    );
    assert!(
        e.contains(&"thrusters[0].motor.inductance: must be a finite number, got inf".to_string()),
        "{e:?}"
    );
    // JSON has no NaN: serde writes it as null, which reads as an absent mass, and a hull with
    // the rest of its time-domain data but no mass is refused naming the field
    let mut only_mass = tug();
    only_mass.hull.mass = Some(f64::NAN);
    let json = serde_json::to_string(&only_mass).unwrap();
    let err = Vessel::from_json_str(&json).unwrap_err().to_string();
    assert!(
        err.contains("hull.mass: is required with the other time-domain data"),
        "{err}"
    );
    // the TOML reader accepts nan literals; validation still catches them
    let text = Vessel::builtin_source("tug-model")
        .unwrap()
        .replace("mass = 11.9", "mass = nan");
    let err = Vessel::from_toml_str(&text).unwrap_err().to_string();
    assert!(err.contains("hull.mass: must be a finite number"), "{err}");
}

#[test]
fn a_vessel_without_thrusters_is_rejected() {
    let mut v = tug();
    v.thrusters.clear();
    assert_eq!(
        errors_of(&v),
        vec!["thrusters: must list at least one thruster"]
    );
}

#[test]
fn an_underactuated_layout_is_rejected() {
    let mut v = tug();
    v.thrusters.truncate(1);
    let e = errors_of(&v);
    assert!(
        e.iter().any(|m| m.starts_with("thrusters: cannot produce")),
        "{e:?}"
    );
}

#[test]
fn physical_ranges_are_checked() {
    let mut v = tug();
    v.thrusters[0].wake_fraction = Some(1.2);
    v.thrusters[2].slew_rate_deg_s = Some(30.0);
    v.hull.lpp = 1.2;
    v.thrusters[0].transmission.as_mut().unwrap().eta_idle = 0.99;
    let e = errors_of(&v).join("\n");
    assert!(
        e.contains("thrusters[0].wake_fraction: must be in [0, 1), got 1.2"),
        "{e}"
    );
    assert!(
        e.contains("thrusters[2].slew_rate_deg_s: applies to azimuths and to the rudders of shaft lines only"),
        "{e}"
    );
    assert!(e.contains("hull.lpp: must not exceed loa"), "{e}");
    assert!(
        e.contains("thrusters[0].transmission.eta_idle: must not exceed eta_max"),
        "{e}"
    );
}

#[test]
fn unknown_vessels_and_unknown_fields_are_named() {
    let e = Vessel::builtin("no-such-boat").unwrap_err().to_string();
    assert!(
        e.contains("unknown vessel 'no-such-boat'") && e.contains("tug-model"),
        "{e}"
    );
    let text = Vessel::builtin_source("tug-model")
        .unwrap()
        .replace("froude_scale = 30.0", "froude_scale = 30.0\nspeed = 3");
    let e = Vessel::from_toml_str(&text).unwrap_err().to_string();
    assert!(e.contains("unknown field `speed`"), "{e}");
}
