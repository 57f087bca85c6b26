//! How the outputs depend on the communication step: the FMU driven by a master that sets the input
//! at each communication point, at h = 1e-5 … 1e-4 s, against the same FMU at h = 1e-6 s (the h → 0
//! limit: 5e-7 s changes nothing printed). Prints the measured errors; fails above the tolerances
//! that documentation/index.html states. Beside it: the step limit, the initial state, the alarm.
use crate::model::{Mems, MAX_STEP_S};
use railfmu::input::units::STANDARD_GRAVITY_M_S2 as G;
use railfmu_fmi3::{Error, Slave};
use std::f64::consts::PI;

/// An input signal a(t) (m/s²) and the speed it goes with (m/s).
type Signal = (Box<dyn Fn(f64) -> f64>, f64);

/// The documented tolerances at h <= MAX_STEP_S: peak acceleration and velocity change (%, relative)
/// and estimate (mm), for the calibration's strikes (30 mm at 140 km/h, the shortest, lasts 0.77 ms:
/// 8 steps of 1e-4 s) and half-sines of 10 steps …
const TOL_LONG: (f64, f64, f64) = (3.0, 2.0, 1.0);
/// … and for a half-sine of 5 steps, which the samples resolve poorly.
const TOL_SHORT: (f64, f64, f64) = (10.0, 2.0, 1.0);

const KMH: f64 = 1.0 / 3.6;
const RADIUS_M: f64 = 0.475;
/// Three revolutions and a bit: several windows closed.
const DURATION_S: f64 = 0.35;

/// The indicator outputs after `DURATION_S` at communication step `h_s`, the input sampled at the
/// communication points: (peak g, velocity change m/s, estimate mm, status).
fn run((signal, speed_m_s): &Signal, h_s: f64) -> (f64, f64, f64, i64) {
    let mut m = <Mems as Slave>::new();
    m.set_f64(8, *speed_m_s).unwrap();
    m.set_f64(2, signal(0.0)).unwrap();
    m.initialize(0.0).unwrap();
    let n = (DURATION_S / h_s).round() as usize;
    for k in 0..n {
        let t = k as f64 * h_s;
        m.set_f64(2, signal(t)).unwrap();
        m.step(t, h_s).unwrap();
    }
    let g = |vr| m.get_f64(vr).unwrap();
    (g(12), g(15), g(13), m.get_i64(16).unwrap())
}

/// A pulse once per revolution at `speed_m_s`, starting 20 ms into each.
fn per_revolution(pulse: impl Fn(f64) -> f64 + 'static, speed_m_s: f64) -> Signal {
    let rev = 2.0 * PI * RADIUS_M / speed_m_s;
    (
        Box::new(move |t: f64| pulse((t - 0.02).rem_euclid(rev))),
        speed_m_s,
    )
}

/// A half-sine of `amp_g` lasting `dur_s` once per revolution at 100 km/h.
fn half_sine(amp_g: f64, dur_s: f64) -> Signal {
    let pulse = move |s: f64| {
        if s < dur_s {
            amp_g * G * (PI * s / dur_s).sin()
        } else {
            0.0
        }
    };
    per_revolution(pulse, 100.0 * KMH)
}

/// A strike of the calibration's kind (one haversine flat of `flat_mm` on wheel 1L, depth L²/16R, full
/// load, the sec. 4.3 case of the recommended model at `speed_kmh`): wheel 1L's acceleration from the
/// core at a 5 µs step, Catmull–Rom between its samples, from 2 ms before the strike, tapered to zero
/// over the last 10 ms of the run and repeated once per revolution.
fn strike(flat_mm: f64, speed_kmh: f64) -> Signal {
    let mut scenario = railfmu::input::reference::section_4_3();
    scenario.flats = vec![railfmu::input::scenario::FlatSpec::new("1L", flat_mm)];
    scenario.speed_kmh = speed_kmh;
    let (cfg, mut opts) = scenario.build().unwrap();
    opts.dt_s = 5e-6;
    let mut model = railfmu::coupled::model::Model::new(cfg);
    let r = railfmu::coupled::simulate::run(&mut model, &opts).unwrap();
    let a: Vec<f64> = r.series.col("wheel_acc_1L_m_s2").to_vec();
    let (dt, n) = (opts.dt_s, a.len());
    let taper_s = 0.01;
    let len_s = (n - 1) as f64 * dt;
    let pulse = move |s: f64| {
        let s = s + r.summary.strike_time_s - 0.002;
        if !(0.0..len_s).contains(&s) {
            return 0.0;
        }
        let (i, u) = ((s / dt) as usize, (s / dt).fract());
        let p = |k: isize| a[(i as isize + k).clamp(0, n as isize - 1) as usize];
        let (p0, p1, p2, p3) = (p(-1), p(0), p(1), p(2));
        let v = p1
            + 0.5
                * u
                * (p2 - p0
                    + u * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + u * (3.0 * (p1 - p2) + p3 - p0)));
        let w = ((len_s - s) / taper_s).min(1.0);
        v * (0.5 - 0.5 * (PI * w).cos())
    };
    per_revolution(pulse, speed_kmh * KMH)
}

#[test]
fn outputs_do_not_depend_on_the_communication_step() {
    let signals: [(&str, Signal, (f64, f64, f64)); 7] = [
        ("strike 50 mm 100 km/h", strike(50.0, 100.0), TOL_LONG),
        ("strike 30 mm 140 km/h", strike(30.0, 140.0), TOL_LONG),
        ("strike 30 mm 130 km/h", strike(30.0, 130.0), TOL_LONG),
        ("strike 80 mm 60 km/h", strike(80.0, 60.0), TOL_LONG),
        (
            "half-sine 10 g 1 ms, 100 km/h",
            half_sine(10.0, 1e-3),
            TOL_LONG,
        ),
        (
            "half-sine 50 g 1 ms, 100 km/h",
            half_sine(50.0, 1e-3),
            TOL_LONG,
        ),
        (
            "half-sine 20 g 0.5 ms, 100 km/h",
            half_sine(20.0, 5e-4),
            TOL_SHORT,
        ),
    ];
    let mut failed = Vec::new();
    for (name, f, tol) in &signals {
        let reference = run(f, 1e-6);
        let finer = run(f, 5e-7);
        println!(
            "{name}: h -> 0 (1e-6 s): peak {:.3} g, dv {:.5} m/s, estimate {:.2} mm (status {}); 5e-7 s: {:.3} g, {:.5} m/s, {:.2} mm",
            reference.0, reference.1, reference.2, reference.3, finer.0, finer.1, finer.2
        );
        for h in [1e-5, 2e-5, 5e-5, MAX_STEP_S] {
            let r = run(f, h);
            let (dp, dv) = (
                100.0 * (r.0 / reference.0 - 1.0),
                100.0 * (r.1 / reference.1 - 1.0),
            );
            let de = r.2 - reference.2;
            println!(
                "  h = {h:.0e} s: peak {:.3} g ({dp:+.2} %), dv {:.5} m/s ({dv:+.2} %), estimate {:.2} mm ({de:+.2} mm, status {})",
                r.0, r.1, r.2, r.3
            );
            if r.3 != reference.3 || dp.abs() > tol.0 || dv.abs() > tol.1 || de.abs() > tol.2 {
                failed.push(format!("{name} at h = {h}"));
            }
        }
        println!(
            "  tolerances: peak {} %, dv {} %, estimate {} mm",
            tol.0, tol.1, tol.2
        );
    }
    assert!(
        failed.is_empty(),
        "above the documented tolerance: {failed:?}"
    );
}

/// A step above the largest accurate one is refused and changes nothing; the master may retry smaller.
#[test]
fn a_step_above_the_accurate_one_is_refused() {
    let mut m = <Mems as Slave>::new();
    m.initialize(0.0).unwrap();
    m.set_f64(2, 100.0).unwrap();
    let e = m.step(0.0, 2.0 * MAX_STEP_S).unwrap_err();
    assert!(
        matches!(&e, Error::StepRefused(s) if s.contains("1e-4") || s.contains("0.0001")),
        "{e}"
    );
    m.step(0.0, MAX_STEP_S).unwrap();
}

/// Started under a nonzero input, the sensor is at rest there: no start transient.
#[test]
fn a_nonzero_initial_input_starts_at_rest() {
    let a = 100.0 * G;
    let mut m = <Mems as Slave>::new();
    m.set_f64(2, a).unwrap();
    m.initialize(0.0).unwrap();
    let v0 = m.get_f64(6).unwrap();
    let volts_per_g = railfmu::mems::MemsParams::default()
        .design()
        .unwrap()
        .sensitivity_v_per_g;
    assert!((v0 / (100.0 * volts_per_g) - 1.0).abs() < 1e-12, "{v0}");
    for k in 0..100 {
        m.step(k as f64 * 1e-5, 1e-5).unwrap();
        assert!((m.get_f64(6).unwrap() / v0 - 1.0).abs() < 1e-12);
    }
}

/// "At most 30 mm" does not raise the alarm even at the lowest limit; a strike beyond the calibrated
/// lengths does.
#[test]
fn the_alarm_follows_the_status() {
    for (signal, limit, status, alarm) in [
        (half_sine(10.0, 1e-3), 30.0, 2, false),
        (half_sine(200.0, 1e-3), 80.0, 3, true),
    ] {
        let mut m = <Mems as Slave>::new();
        m.set_f64(11, limit).unwrap();
        m.set_f64(8, signal.1).unwrap();
        m.initialize(0.0).unwrap();
        for k in 0..(DURATION_S / 1e-4) as usize {
            let t = k as f64 * 1e-4;
            m.set_f64(2, (signal.0)(t)).unwrap();
            m.step(t, 1e-4).unwrap();
        }
        assert_eq!(
            (m.get_i64(16).unwrap(), m.get_bool(14).unwrap()),
            (status, alarm)
        );
    }
}
