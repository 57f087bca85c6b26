//! RailTrack through its exported C functions, as a master calls it.
use super::fmi3_exports::*;
use super::{variables, RailTrack};
use railfmu::vehicle::WHEEL_NAMES;
use railfmu_fmi3::sys::*;
use railfmu_fmi3::Slave;
use std::ffi::CString;
use std::ptr::{null, null_mut};

fn vr(name: &str) -> u32 {
    variables::rows()
        .vr(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

fn instance() -> fmi3Instance {
    let (name, tok) = (
        CString::new("track").unwrap(),
        CString::new(RailTrack::INFO.instantiation_token).unwrap(),
    );
    let i = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            tok.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            None,
        )
    };
    assert!(!i.is_null());
    i
}

fn set(i: fmi3Instance, name: &str, v: f64) -> fmi3Status {
    let r = vr(name);
    unsafe { fmi3SetFloat64(i, &r, 1, &v, 1) }
}

fn get(i: fmi3Instance, name: &str) -> f64 {
    let r = vr(name);
    let mut v = f64::NAN;
    assert_eq!(
        unsafe { fmi3GetFloat64(i, &r, 1, &mut v, 1) },
        fmi3Status_fmi3OK
    );
    v
}

fn do_step(i: fmi3Instance, t: f64, h: f64) -> fmi3Status {
    let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
    unsafe { fmi3DoStep(i, t, h, 1, &mut a, &mut b, &mut c, &mut d) }
}

fn enter(i: fmi3Instance) {
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(i, 0, 0.0, 0.0, 0, 0.0) },
        fmi3Status_fmi3OK
    );
}

/// The committed XML is what the variable table generates.
#[test]
fn committed_model_description_is_current() {
    railfmu_fmu_table::check_committed_xml::<RailTrack>(env!("CARGO_MANIFEST_DIR")).unwrap();
}

#[test]
fn conformance() {
    railfmu_fmi3::conformance::check::<RailTrack>(&|_| {}, 1e-4);
}

/// Issue 13 item 2: a vehicle that sends the rest z the track outputs in Initialization Mode starts
/// with a transient below 1 % of the static load; an inactive wheel carries nothing.
#[test]
fn rest_z_starts_without_a_transient_and_inactive_wheels_carry_nothing() {
    let i = instance();
    assert_eq!(set(i, "static_load_2L_n", 90e3), fmi3Status_fmi3OK);
    let r = vr("wheel_active_4R");
    assert_eq!(
        unsafe { fmi3SetBoolean(i, &r, 1, &false, 1) },
        fmi3Status_fmi3OK
    );
    enter(i);
    let rest: Vec<(f64, f64)> = WHEEL_NAMES
        .iter()
        .map(|w| {
            (
                get(i, &format!("rest_z_{w}_m")),
                get(i, &format!("rest_zdot_{w}_m_s")),
            )
        })
        .collect();
    let send = |t: f64| {
        for (w, (z, zd)) in WHEEL_NAMES.iter().zip(&rest) {
            assert_eq!(set(i, &format!("z_{w}_m"), z + zd * t), fmi3Status_fmi3OK);
            assert_eq!(set(i, &format!("zdot_{w}_m_s"), *zd), fmi3Status_fmi3OK);
        }
    };
    send(0.0);
    // Valid outputs in Initialization Mode: the static loads.
    assert!((get(i, "contact_force_2L_n") / 90e3 - 1.0).abs() < 1e-6);
    assert_eq!(unsafe { fmi3ExitInitializationMode(i) }, fmi3Status_fmi3OK);
    let h = 1e-4;
    let mut worst = 0.0_f64;
    // A wheel at rest rolling with the quasi-static state, to first order in t, over 1 ms.
    for s in 0..10 {
        let t = s as f64 * h;
        send(t);
        assert_eq!(do_step(i, t, h), fmi3Status_fmi3OK);
        for w in WHEEL_NAMES {
            let load = match w {
                "2L" => 90e3,
                "4R" => 0.0,
                _ => 103e3,
            };
            let p = get(i, &format!("peak_contact_force_{w}_n"));
            if load == 0.0 {
                assert_eq!(p, 0.0, "inactive wheel {w}");
            } else {
                worst = worst.max((p / load - 1.0).abs());
            }
        }
    }
    println!(
        "largest start transient over 1 ms: {:.3} % of the static load",
        100.0 * worst
    );
    assert!(worst < 0.01, "start transient {worst}");
    unsafe { fmi3FreeInstance(i) };
}

/// Issue 13 item 4: a wheel off the rail, an unstable internal step and a doStep of unbounded work
/// are refused with fmi3Error.
#[test]
fn wheels_off_the_rail_unstable_steps_and_huge_steps_are_refused() {
    let i = instance();
    assert_eq!(set(i, "x_1L_m", 75.0), fmi3Status_fmi3OK);
    enter(i);
    assert_eq!(
        unsafe { fmi3ExitInitializationMode(i) },
        fmi3Status_fmi3Error
    );
    unsafe { fmi3FreeInstance(i) };
    let i = instance();
    assert_eq!(set(i, "internal_step_s", 5e-4), fmi3Status_fmi3OK);
    enter(i);
    assert_eq!(
        unsafe { fmi3ExitInitializationMode(i) },
        fmi3Status_fmi3Error
    );
    unsafe { fmi3FreeInstance(i) };
    let i = instance();
    enter(i);
    assert_eq!(unsafe { fmi3ExitInitializationMode(i) }, fmi3Status_fmi3OK);
    let s = do_step(i, 0.0, 1e4);
    assert_eq!(s, fmi3Status_fmi3Error, "a 1e4 s step is refused");
    unsafe { fmi3FreeInstance(i) };
}

/// The reference result: a short default run (the FMU alone, inputs at their start values) matches
/// the committed `RailTrack_ref.csv` (`UPDATE_REF=1` rewrites it).
#[test]
fn reference_result() {
    let i = instance();
    enter(i);
    assert_eq!(unsafe { fmi3ExitInitializationMode(i) }, fmi3Status_fmi3OK);
    let cols = [
        "contact_force_1L_n",
        "rail_deflection_1L_m",
        "pad_force_obs_L_n",
    ];
    let mut csv = format!("time,{}\n", cols.join(","));
    let h = 1e-4;
    for s in 0..=100 {
        let t = s as f64 * h;
        if s > 0 {
            assert_eq!(do_step(i, t - h, h), fmi3Status_fmi3OK);
        }
        csv += &format!("{t:.4}");
        for c in cols {
            csv += &format!(",{:.6e}", get(i, c));
        }
        csv.push('\n');
    }
    unsafe { fmi3FreeInstance(i) };
    railfmu_fmi3::conformance::check_reference_csv(
        env!("CARGO_MANIFEST_DIR"),
        "RailTrack_ref.csv",
        &csv,
    );
}

/// A master whose x drifts (0.8 mm a step) cannot move the wheel: the drift is refused once it
/// exceeds 1 mm of the track's own position; a
/// communication step beyond the limit and a step whose contact force is beyond the Hertz range
/// are refused with the state kept, and the next valid step runs.
#[test]
fn drifting_x_and_absurd_steps_are_refused_not_integrated() {
    let i = instance();
    enter(i);
    assert_eq!(unsafe { fmi3ExitInitializationMode(i) }, fmi3Status_fmi3OK);
    let (h, v) = (1e-4, get(i, "speed_m_s"));
    let x0 = get(i, "x_1L_m");
    assert_eq!(do_step(i, 0.0, h), fmi3Status_fmi3OK);
    let mut t = h;
    // Drifting 0.8 mm a step: the first set is within 1 mm of the track's own position and not
    // taken, the second (1.6 mm off) is refused.
    for (k, expected) in [(1, fmi3Status_fmi3OK), (2, fmi3Status_fmi3Error)] {
        let x = x0 + v * t + 0.8e-3 * k as f64;
        assert_eq!(set(i, "x_1L_m", x), expected, "drift {k}");
        assert_eq!(do_step(i, t, h), fmi3Status_fmi3OK);
        t += h;
    }
    assert!(
        (get(i, "x_1L_m") - (x0 + v * t)).abs() < 1e-9,
        "the wheel drifted"
    );
    let p = get(i, "contact_force_1L_n");
    assert_eq!(
        do_step(i, t, 2e-3),
        fmi3Status_fmi3Error,
        "a step beyond 1e-3 s"
    );
    assert_eq!(set(i, "z_1L_m", 0.05), fmi3Status_fmi3OK);
    assert_eq!(do_step(i, t, h), fmi3Status_fmi3Error, "a 5 cm overlap");
    assert_eq!(
        get(i, "contact_force_1L_n"),
        p,
        "the refused steps kept the state"
    );
    assert_eq!(set(i, "z_1L_m", get(i, "rest_z_1L_m")), fmi3Status_fmi3OK);
    assert_eq!(do_step(i, t, h), fmi3Status_fmi3OK);
    unsafe { fmi3FreeInstance(i) };
}
