//! RailVehicle + RailTrack loaded from their `.fmu` archives through the `fmi` crate (the real C ABI,
//! dlopen) and coupled with the recommended scheme; compared with the monolithic core run.
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::import;
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::{run, RunOptions};
use railfmu::input::reference;
use railfmu::input::scenario::{Scenario, Settings};
use railfmu::track::Law;
use std::path::PathBuf;
use std::time::Instant;

const WHEELS: [&str; 8] = ["1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"];

fn fmu(id: &str) -> Fmi3Import {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../target/fmu/{id}.fmu"));
    assert!(
        p.exists(),
        "{} missing: run `cargo xtask fmu` first",
        p.display()
    );
    import::from_path(&p).expect("FMU imports")
}

/// The value reference of `name` in FMU `id`, from its model description (as any master finds it).
fn vr(id: &str, name: &str) -> u32 {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../modelDescription/{id}.xml"));
    let xml = std::fs::read_to_string(&path).expect("model description");
    let key = format!("name=\"{name}\" valueReference=\"");
    let at = xml
        .find(&key)
        .unwrap_or_else(|| panic!("{id} has no variable {name}"))
        + key.len();
    xml[at..].split('"').next().unwrap().parse().unwrap()
}

fn vrs(id: &str, f: impl Fn(&str) -> String) -> Vec<u32> {
    WHEELS.iter().map(|w| vr(id, &f(w))).collect()
}

struct Outcome {
    impact_factor: f64,
    peak_accel_1l_g: f64,
    wall_s: f64,
}

/// One of the two reference cases, as FMU parameters.
struct Case {
    sun_dhanasekar: bool,
    speed_m_s: f64,
    static_wheel_load_n: f64,
    flat_m: (f64, f64),
}

const SD: Case = Case {
    sun_dhanasekar: true,
    speed_m_s: 117.0 / 3.6,
    static_wheel_load_n: 82e3,
    flat_m: (0.150, 2.15e-3),
};
const SEC_4_3: Case = Case {
    sun_dhanasekar: false,
    speed_m_s: 100.0 / 3.6,
    static_wheel_load_n: 103e3,
    flat_m: (0.050, 0.35e-3),
};

impl Case {
    /// The same case as a core scenario (thesis settings).
    fn scenario(&self) -> Scenario {
        let mut s = if self.sun_dhanasekar {
            reference::sun_dhanasekar(Law::Nonlinear, Law::Nonlinear)
        } else {
            reference::section_4_3()
        };
        s.settings = Settings::Thesis;
        s
    }
}

/// Co-simulates case `p` (`None`: both FMUs on their defaults) for `stop_s` at communication step
/// `h`; with `mobility` the vehicle's free contact-point accelerations and mobilities go to the
/// track too (the interface-mobility scheme).
fn cosimulate(p: Option<&Case>, h: f64, stop_s: f64, mobility: bool) -> Outcome {
    let (vi, ti) = (fmu("RailVehicle"), fmu("RailTrack"));
    let mut veh = vi
        .instantiate_cs("vehicle", false, true, false, false, &[])
        .expect("vehicle instance");
    let mut trk = ti
        .instantiate_cs("track", false, true, false, false, &[])
        .expect("track instance");
    let start = Instant::now();
    if let Some(p) = p {
        // Thesis settings on both; the same track, speed and wheel loads (fmu/INTERFACE.md).
        let preset = if p.sun_dhanasekar { 2 } else { 1 };
        veh.set_int64(
            &[
                vr("RailVehicle", "vehicle_preset"),
                vr("RailVehicle", "track_preset"),
                vr("RailVehicle", "settings"),
            ],
            &[preset, preset, 1],
        )
        .unwrap();
        veh.set_float64(
            &[
                vr("RailVehicle", "speed_m_s"),
                vr("RailVehicle", "static_wheel_load_n"),
                vr("RailVehicle", "flat1_length_m"),
                vr("RailVehicle", "flat1_depth_m"),
            ],
            &[p.speed_m_s, p.static_wheel_load_n, p.flat_m.0, p.flat_m.1],
        )
        .unwrap();
        trk.set_int64(
            &[vr("RailTrack", "track_preset"), vr("RailTrack", "settings")],
            &[preset, 1],
        )
        .unwrap();
        trk.set_float64(&[vr("RailTrack", "speed_m_s")], &[p.speed_m_s])
            .unwrap();
        trk.set_float64(
            &vrs("RailTrack", |w| format!("static_load_{w}_n")),
            &[p.static_wheel_load_n; 8],
        )
        .unwrap();
    }
    veh.enter_initialization_mode(None, 0.0, None).unwrap();
    veh.exit_initialization_mode().unwrap();
    let (vx, vz, vzd, vp, va) = (
        vrs("RailVehicle", |w| format!("x_{w}_m")),
        vrs("RailVehicle", |w| format!("z_{w}_m")),
        vrs("RailVehicle", |w| format!("zdot_{w}_m_s")),
        vrs("RailVehicle", |w| format!("contact_force_{w}_n")),
        vr("RailVehicle", "axlebox_accel_1L_m_s2"),
    );
    let (tx, tz, tzd, tp, tpk, tpa) = (
        vrs("RailTrack", |w| format!("x_{w}_m")),
        vrs("RailTrack", |w| format!("z_{w}_m")),
        vrs("RailTrack", |w| format!("zdot_{w}_m_s")),
        vrs("RailTrack", |w| format!("contact_force_{w}_n")),
        vr("RailTrack", "peak_contact_force_1L_n"),
        vr("RailTrack", "peak_wheel_accel_1L_m_s2"),
    );
    let mut links = vec![(vx.clone(), tx.clone()), (vz, tz), (vzd, tzd)];
    if mobility {
        links.push((
            vrs("RailVehicle", |w| format!("a_free_{w}_m_s2")),
            vrs("RailTrack", |w| format!("a_free_{w}_m_s2")),
        ));
        links.push((
            vrs("RailVehicle", |w| format!("profile_accel_{w}_m_s2")),
            vrs("RailTrack", |w| format!("profile_accel_{w}_m_s2")),
        ));
        links.push((
            vrs("RailVehicle", |w| format!("mobility_{w}_1_kg")),
            vrs("RailTrack", |w| format!("mobility_{w}_1_kg")),
        ));
        let cross = |k: usize| format!("mobility_cross_{k}_1_kg");
        let (a, b): (Vec<u32>, Vec<u32>) = (1..=4)
            .map(|k| (vr("RailVehicle", &cross(k)), vr("RailTrack", &cross(k))))
            .unzip();
        links.push((a, b));
    }
    let mut buf = [0.0; 8];
    veh.get_float64(&vx, &mut buf).unwrap();
    trk.set_float64(&tx, &buf).unwrap();
    trk.enter_initialization_mode(None, 0.0, None).unwrap();
    trk.exit_initialization_mode().unwrap();
    let mut a0 = [0.0];
    veh.get_float64(&[va], &mut a0).unwrap();
    let (mut peak_p, mut peak_a) = (0.0_f64, 0.0_f64);
    let steps = (stop_s / h).round() as usize;
    let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
    for s in 0..steps {
        let t = s as f64 * h;
        for (from, to) in &links {
            let n = from.len();
            veh.get_float64(from, &mut buf[..n]).unwrap();
            trk.set_float64(to, &buf[..n]).unwrap();
        }
        trk.do_step(t, h, true, &mut e, &mut term, &mut early, &mut last)
            .unwrap();
        let mut pk = [0.0];
        trk.get_float64(&[tpk], &mut pk).unwrap();
        peak_p = peak_p.max(pk[0]);
        if mobility {
            // The track rebuilds the wheel's acceleration at its internal steps.
            trk.get_float64(&[tpa], &mut pk).unwrap();
            peak_a = peak_a.max(pk[0]);
        }
        trk.get_float64(&tp, &mut buf).unwrap();
        veh.set_float64(&vp, &buf).unwrap();
        veh.do_step(t, h, true, &mut e, &mut term, &mut early, &mut last)
            .unwrap();
        if !mobility {
            // The vehicle's own, under the step-averaged force (low-passed at large h).
            let mut a = [0.0];
            veh.get_float64(&[va], &mut a).unwrap();
            peak_a = peak_a.max((a[0] - a0[0]).abs());
        }
    }
    let mut load_n = [0.0];
    veh.get_float64(&[vr("RailVehicle", "static_wheel_load_n")], &mut load_n)
        .unwrap();
    Outcome {
        impact_factor: peak_p / load_n[0],
        peak_accel_1l_g: peak_a / 9.80665,
        wall_s: start.elapsed().as_secs_f64(),
    }
}

/// The monolithic core run of the same case at internal step `dt`.
fn monolithic(p: &Case, dt: f64, stop_s: f64) -> (f64, f64, f64) {
    let (cfg, opts) = p.scenario().build().unwrap();
    let o = RunOptions {
        dt_s: dt,
        duration_s: stop_s,
        record_every: 1,
        ..opts
    };
    let start = Instant::now();
    let r = run(&mut Model::new(cfg), &o).unwrap();
    (
        r.summary.impact_factor,
        r.summary.peak_wheel_accel_g["1L"],
        start.elapsed().as_secs_f64(),
    )
}

#[test]
fn coupled_fmus_reproduce_the_monolithic_runs() {
    let h = 2e-5;
    let c = cosimulate(Some(&SD), h, 0.06, false);
    let (m_if, _, m_wall) = monolithic(&SD, h, 0.06);
    let err = c.impact_factor / m_if - 1.0;
    eprintln!("Sun-Dhanasekar: impact factor {:.4} vs monolithic {m_if:.4} ({:+.2} %); wall {:.2} s vs {m_wall:.2} s ({:.2}x)", c.impact_factor, 100.0 * err, c.wall_s, c.wall_s / m_wall);
    assert!(err.abs() < 0.02);
    let c = cosimulate(Some(&SEC_4_3), h, 0.09, false);
    let (_, m_acc, _) = monolithic(&SEC_4_3, h, 0.09);
    let err = c.peak_accel_1l_g / m_acc - 1.0;
    eprintln!(
        "sec. 4.3: peak 1L acceleration {:.2} g vs monolithic {m_acc:.2} g ({:+.2} %)",
        c.peak_accel_1l_g,
        100.0 * err
    );
    assert!(err.abs() < 0.05);
}

/// Issue 13 item 8 through the packaged FMUs: at h = 1e-4 s the interface-mobility scheme keeps the
/// impact factor and the peak wheel acceleration (RailTrack's rebuilt `peak_wheel_accel`) within
/// 0.5 % of the monolithic run at the same internal step, on both cases, at a wall time (both FMUs'
/// initialisation included) that is printed against the monolithic run's.
#[test]
fn interface_mobility_through_the_fmus_at_1e_4() {
    let h = 1e-4;
    let thesis_dt = Settings::Thesis.numerics().dt_s;
    for (name, p, stop) in [("Sun-Dhanasekar", &SD, 0.06), ("sec. 4.3", &SEC_4_3, 0.09)] {
        let dt = h / (h / thesis_dt - 1e-9).ceil();
        let (m_if, m_acc, m_wall) = monolithic(p, dt, stop);
        for mobility in [false, true] {
            let c = cosimulate(Some(p), h, stop, mobility);
            let err = c.impact_factor / m_if - 1.0;
            let err_acc = c.peak_accel_1l_g / m_acc - 1.0;
            eprintln!("{name}, h = 1e-4 s, {}: impact factor {:+.2} %, peak 1L acceleration {:+.2} %, wall {:.2} s vs monolithic {m_wall:.2} s ({:.2}x)", if mobility { "interface mobility" } else { "extrapolated average" }, 100.0 * err, 100.0 * err_acc, c.wall_s, c.wall_s / m_wall);
            if mobility {
                assert!(err.abs() < 0.005, "{name}: {err:+e}");
                assert!(err_acc.abs() < 0.005, "{name}: acceleration {err_acc:+e}");
            }
        }
    }
}

/// The figure `fmu/tests/tools_agree.py` compares with fmpy, an fmu-manipulation-toolbox container
/// and cofmupy: both FMUs on their defaults (one case: sec. 4.3, the recommended model), the
/// interface-mobility scheme at h = 2e-5 s for 50 ms (the flat strikes at 37 ms).
#[test]
fn tools_agree_defaults() {
    let c = cosimulate(None, 2e-5, 0.05, true);
    eprintln!(
        "tools_agree: Rust master impact factor {:e} wall {:.3} s",
        c.impact_factor, c.wall_s
    );
    assert!((1.0..3.0).contains(&c.impact_factor), "{}", c.impact_factor);
}
