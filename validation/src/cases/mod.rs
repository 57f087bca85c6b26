//! Built-in validation cases: every number the thesis reports, with its inputs and its source. One
//! registry, used by `railfmu validate`, the tests and the report.
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::{run, RunResult};
use railfmu::error::{InputError, Result};
use railfmu::input::reference;
use railfmu::input::scenario::{FlatSpec, Scenario, Settings};
use railfmu::track::Law::{self, Linear, Nonlinear};
use serde::Serialize;

mod beam;
mod indicator;
mod mems;
mod modes;

/// How a quantity is read from a run.
pub type Extract = fn(&RunResult) -> f64;

/// How a case computes its numbers.
pub enum Compute {
    /// A coupled simulation of this scenario; each quantity reads the run with its [`Read::Run`].
    Run(Box<Scenario>),
    /// A direct computation giving one value per quantity ([`Read::Value`] indexes it).
    Direct(fn(Settings) -> Result<Vec<f64>>),
}

/// Where a quantity's value comes from.
pub enum Read {
    Run(Extract),
    /// From the run and a reference run of the same scenario without flats.
    RunAndReference(fn(&RunResult, &RunResult) -> f64),
    Value(usize),
}

/// A thesis number and how to compute ours.
pub struct Quantity {
    pub name: &'static str,
    pub unit: &'static str,
    pub thesis: f64,
    pub read: Read,
    pub note: &'static str,
}

/// One built-in case.
pub struct Case {
    pub name: &'static str,
    pub source: &'static str,
    pub compute: Compute,
    pub quantities: Vec<Quantity>,
    /// Agreement with the thesis (± %) that counts as reproduced; the report states it per case.
    pub tolerance_pct: f64,
}

impl Case {
    /// The scenario of a simulation case.
    pub fn scenario(&self) -> Option<&Scenario> {
        match &self.compute {
            Compute::Run(s) => Some(s),
            Compute::Direct(_) => None,
        }
    }
}

/// One row of the validation table.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    pub case: String,
    pub quantity: String,
    pub unit: String,
    pub thesis: f64,
    pub ours: f64,
    pub ours_converged: Option<f64>,
    pub delta_pct: f64,
    pub tolerance_pct: f64,
    pub status: Status,
    pub source: String,
    pub note: String,
}

/// Agreement of a row with the thesis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Within the case's tolerance at thesis settings.
    Reproduced,
    /// Within tolerance only at converged settings.
    ReproducedConverged,
    /// Outside the tolerance: the note and INTERPRETATIONS.md say why.
    NotReproduced,
    /// The thesis prints no number (a regression-only row).
    NoThesisValue,
}

impl Status {
    pub fn label(self) -> &'static str {
        match self {
            Status::Reproduced => "reproduced",
            Status::ReproducedConverged => "reproduced (converged)",
            Status::NotReproduced => "not reproduced",
            Status::NoThesisValue => "no thesis value",
        }
    }
}

/// Rows of a case and, for simulation cases, the runs behind them (thesis settings, then converged).
pub struct Evaluation {
    pub rows: Vec<Row>,
    pub runs: Vec<(Settings, RunResult)>,
}

fn impact_factor(r: &RunResult) -> f64 {
    r.summary.impact_factor
}
fn period_ms(r: &RunResult) -> f64 {
    r.summary.dominant_period_ms
}
fn loss_ms(r: &RunResult) -> f64 {
    r.summary.loss_of_contact_ms
}
fn peak_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |a, b| a.max(b.abs()))
}
fn peak_dev(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |a, b| a.max((b - v[0]).abs()))
}
fn mm(v: f64) -> f64 {
    v * 1e3
}

/// Settling time (ms after the strike) of the flat's effect: the last time the difference between the
/// run and the same run without flats exceeds 5 % of its largest value (N9). The reference removes
/// the moving-load and sleeper-passing response, which never settles.
fn settling_ms(r: &RunResult, reference: &RunResult, channel: &str) -> f64 {
    let (t, y, y0) = (
        r.series.col("t_s"),
        r.series.col(channel),
        reference.series.col(channel),
    );
    let t0 = r.summary.strike_time_s;
    let d: Vec<f64> = y.iter().zip(y0).map(|(a, b)| a - b).collect();
    let after: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= t0).collect();
    let peak = after.iter().fold(0.0_f64, |m, &i| m.max(d[i].abs()));
    after
        .iter()
        .rev()
        .find(|&&i| d[i].abs() > 0.05 * peak)
        .map_or(0.0, |&i| (t[i] - t0) * 1e3)
}

fn sec43() -> Vec<Quantity> {
    let q = |name, unit, thesis, extract: Extract, note| Quantity {
        name,
        unit,
        thesis,
        read: Read::Run(extract),
        note,
    };
    let qr = |name, unit, thesis, extract: fn(&RunResult, &RunResult) -> f64, note| Quantity {
        name,
        unit,
        thesis,
        read: Read::RunAndReference(extract),
        note,
    };
    vec![
        q("static wheel 1L displacement", "mm", 1.15, |r| mm(r.series.col("wheel_disp_1L_m")[0]), "Fig 4.4a steady deflection"),
        q("max wheel 1L displacement", "mm", 1.24, |r| mm(r.series.col("wheel_disp_1L_m").iter().cloned().fold(f64::MIN, f64::max)), "Fig 4.4a"),
        q("peak wheel 1L velocity", "m/s", 0.128, |r| peak_abs(r.series.col("wheel_vel_1L_m_s")), "Fig 4.5a"),
        q("peak wheel 1R velocity", "m/s", 0.046, |r| peak_abs(r.series.col("wheel_vel_1R_m_s")), "Fig 4.5b"),
        q("peak wheel 1L acceleration", "g", 33.32, |r| r.summary.peak_wheel_accel_g["1L"], "Fig 4.6a"),
        q("peak wheel 1R acceleration", "g", 10.24, |r| r.summary.peak_wheel_accel_g["1R"], "Fig 4.6b"),
        q("excitation frequency (wheel 1L accel)", "Hz", 588.2, |r| {
            let s = &r.series;
            1e3 / railfmu::coupled::simulate::dominant_period_ms(s.col("t_s"), s.col("wheel_acc_1L_m_s2"), r.summary.strike_time_s - 0.005, 0.03, 100.0, 3000.0)
        }, "Fig 4.6: spectral peak (100–3000 Hz) of the wheel acceleration in 30 ms from 5 ms before the strike"),
        q("peak wheelset 1 roll acceleration", "rad/s2", 250.0, |r| peak_dev(r.series.col("wheelset1_roll_acc_rad_s2")), "Fig 4.9"),
        q("static wheelset displacement", "mm", 1.14, |r| mm(r.series.col("wheelset4_bounce_m")[0]), "Fig 4.10"),
        q("max wheelset 1 displacement", "mm", 1.18, |r| mm(r.series.col("wheelset1_bounce_m").iter().cloned().fold(f64::MIN, f64::max)), "Fig 4.10"),
        q("max wheelset 2 displacement", "mm", 1.17, |r| mm(r.series.col("wheelset2_bounce_m").iter().cloned().fold(f64::MIN, f64::max)), "Fig 4.10"),
        q("peak wheelset 1 roll", "rad", 6.32e-5, |r| peak_abs(r.series.col("wheelset1_roll_rad")), "Fig 4.11"),
        q("peak wheelset 2 roll", "rad", 3.95e-5, |r| peak_abs(r.series.col("wheelset2_roll_rad")), "Fig 4.11"),
        q("static front bogie bounce", "mm", 1.275, |r| mm(r.series.col("bogie1_bounce_m")[0]), "Fig 4.12"),
        q("max front bogie bounce", "mm", 1.305, |r| mm(r.series.col("bogie1_bounce_m").iter().cloned().fold(f64::MIN, f64::max)), "Fig 4.12"),
        q("peak front bogie pitch", "rad", 2.61e-5, |r| peak_abs(r.series.col("bogie1_pitch_rad")), "Fig 4.13"),
        q("peak front bogie roll", "rad", 3.56e-5, |r| peak_abs(r.series.col("bogie1_roll_rad")), "Fig 4.14"),
        q("peak left rail acceleration at x = 30 m", "g", 219.0, |r| r.summary.peak_rail_accel_g["L"], "Fig 4.16"),
        qr("wheel 1L displacement recovery", "ms", 15.5, |r, o| settling_ms(r, o, "wheel_disp_1L_m"), "Fig 4.4: 5 % settling after the strike (N9)"),
        q("wheel displacement oscillation", "Hz", 45.6, |r| {
            let s = &r.series;
            1e3 / railfmu::coupled::simulate::dominant_period_ms(s.col("t_s"), s.col("wheel_disp_1L_m"), r.summary.strike_time_s, 0.08, 20.0, 100.0)
        }, "Fig 4.4: spectral peak (20–100 Hz) of the wheel 1L displacement, 80 ms after the strike (12.5 Hz bins). It is the sleeper-passing frequency v/0.6 m = 46.3 Hz, not a system resonance (N9)"),
        qr("wheel 1L velocity settling", "ms", 28.3, |r, o| settling_ms(r, o, "wheel_vel_1L_m_s"), "Fig 4.5 (N9)"),
        qr("wheel 1L acceleration settling", "ms", 16.9, |r, o| settling_ms(r, o, "wheel_acc_1L_m_s2"), "Fig 4.6 (N9)"),
        qr("wheelset 1 roll settling", "ms", 45.8, |r, o| settling_ms(r, o, "wheelset1_roll_rad"), "Fig 4.11 (N9)"),
        qr("rail deflection recovery at x = 30 m", "ms", 25.0, |r, o| settling_ms(r, o, "rail_disp_obs_L_m"), "Fig 4.15 (N9)"),
        qr("left rail acceleration settling at x = 30 m", "ms", 9.5, |r, o| settling_ms(r, o, "rail_acc_obs_L_m_s2"), "Fig 4.16 (N9)"),
    ]
}

/// All built-in cases.
pub fn registry() -> Vec<Case> {
    let sd = |name, pad: Law, ballast: Law, thesis_if: f64, fig| {
        let mut quantities = vec![Quantity {
            name: "impact factor",
            unit: "-",
            thesis: thesis_if,
            read: Read::Run(impact_factor),
            note: fig,
        }];
        if pad == Law::Nonlinear && ballast == Law::Nonlinear {
            quantities.push(Quantity {
                name: "dominant period",
                unit: "ms",
                thesis: 4.1,
                read: Read::Run(period_ms),
                note: "Fig 4.1: spectral peak (100–3000 Hz) of P(t) in 30 ms after the strike",
            });
            quantities.push(Quantity {
                name: "loss of contact",
                unit: "ms",
                thesis: 2.7,
                read: Read::Run(loss_ms),
                note: "Fig 4.1",
            });
        }
        Case {
            name,
            source: "Sec. 4.2, Table 4.1, Fig 4.1",
            compute: Compute::Run(Box::new(reference::sun_dhanasekar(pad, ballast))),
            quantities,
            tolerance_pct: 10.0,
        }
    };
    let mut cases = beam::cases();
    cases.extend([
        sd("sun-dhanasekar/linear", Linear, Linear, 4.5, "Fig 4.1a"),
        sd(
            "sun-dhanasekar/lpad-nlballast",
            Linear,
            Nonlinear,
            4.18,
            "Fig 4.1b",
        ),
        sd(
            "sun-dhanasekar/nlpad-lballast",
            Nonlinear,
            Linear,
            4.12,
            "Fig 4.1c",
        ),
        sd(
            "sun-dhanasekar/nonlinear",
            Nonlinear,
            Nonlinear,
            3.9,
            "Fig 4.1d",
        ),
        Case {
            name: "single-flat-100kmh",
            source: "Sec. 4.3, Tables 4.2-4.3, Figs 4.4-4.16",
            compute: Compute::Run(Box::new(reference::section_4_3())),
            quantities: sec43(),
            tolerance_pct: 10.0,
        },
        multi_flat(
            "multi-flat/two-on-1L-45deg",
            vec![
                FlatSpec::new("1L", 60.0).depth_mm(0.45),
                FlatSpec::new("1L", 60.0).depth_mm(0.45).phase_deg(45.0),
            ],
            two_flats_45(),
        ),
        multi_flat(
            "multi-flat/1L-and-1R",
            vec![FlatSpec::new("1L", 60.0), FlatSpec::new("1R", 60.0)],
            pair("1L", "1R"),
        ),
        multi_flat(
            "multi-flat/1L-and-2L",
            vec![FlatSpec::new("1L", 60.0), FlatSpec::new("2L", 60.0)],
            pair("1L", "2L"),
        ),
        modes::vehicle(),
        modes::track(),
        mems::case(),
        indicator::case(),
    ]);
    cases
}

/// A chapter 5 multiple-flat case at 100 km/h and 103 kN on the sec. 4.3 vehicle and track.
fn multi_flat(name: &'static str, flats: Vec<FlatSpec>, quantities: Vec<Quantity>) -> Case {
    let mut scenario = reference::freight_100kmh();
    scenario.flats = flats;
    Case {
        name,
        source: "Ch. 5, Figs 5.1-5.20",
        compute: Compute::Run(Box::new(scenario)),
        quantities,
        tolerance_pct: 10.0,
    }
}

/// Peak |acceleration| of a wheel in [t₁, t₂] s.
fn peak_accel_g(r: &RunResult, wheel: &str, t1: f64, t2: f64) -> f64 {
    let (t, a) = (
        r.series.col("t_s"),
        r.series.col(&format!("wheel_acc_{wheel}_m_s2")),
    );
    (0..t.len())
        .filter(|&i| t[i] >= t1 && t[i] < t2)
        .fold(0.0_f64, |m, i| m.max(a[i].abs()))
        / railfmu::input::units::STANDARD_GRAVITY_M_S2
}

/// Second strike of the 45° flat: R φ / v after the first (R = 0.475 m, v = 100 km/h).
const SECOND_STRIKE_S: f64 = 0.475 * std::f64::consts::FRAC_PI_4 / (100.0 / 3.6);

fn two_flats_45() -> Vec<Quantity> {
    const N: &str = "Ch. 5 prints no value: the leading and trailing flats' peaks differ 'not significantly' for phase > 45° and L_f ≤ 60 mm. Depth 0.45 mm as printed (eq. 3.51 gives 0.474 mm)";
    fn lead(r: &RunResult) -> f64 {
        let t0 = r.summary.strike_time_s;
        peak_accel_g(r, "1L", t0 - 2e-3, t0 + 0.6 * SECOND_STRIKE_S)
    }
    fn trail(r: &RunResult) -> f64 {
        let t0 = r.summary.strike_time_s + SECOND_STRIKE_S;
        peak_accel_g(r, "1L", t0 - 0.4 * SECOND_STRIKE_S, t0 + SECOND_STRIKE_S)
    }
    vec![
        Quantity {
            name: "leading flat peak 1L acceleration",
            unit: "g",
            thesis: f64::NAN,
            read: Read::Run(lead),
            note: N,
        },
        Quantity {
            name: "trailing flat peak 1L acceleration",
            unit: "g",
            thesis: f64::NAN,
            read: Read::Run(trail),
            note: N,
        },
        Quantity {
            name: "trailing / leading peak",
            unit: "-",
            thesis: f64::NAN,
            read: Read::Run(|r| trail(r) / lead(r)),
            note: N,
        },
    ]
}

fn pair(a: &'static str, b: &'static str) -> Vec<Quantity> {
    const N: &str =
        "Ch. 5 prints no value for this case ('[withheld]' in the text): regression row";
    let (fa, fb): (Extract, Extract) = match (a, b) {
        ("1L", "1R") => (
            |r| r.summary.peak_wheel_accel_g["1L"],
            |r| r.summary.peak_wheel_accel_g["1R"],
        ),
        _ => (
            |r| r.summary.peak_wheel_accel_g["1L"],
            |r| r.summary.peak_wheel_accel_g["2L"],
        ),
    };
    vec![
        Quantity {
            name: "peak 1L acceleration",
            unit: "g",
            thesis: f64::NAN,
            read: Read::Run(fa),
            note: N,
        },
        Quantity {
            name: if b == "1R" {
                "peak 1R acceleration"
            } else {
                "peak 2L acceleration"
            },
            unit: "g",
            thesis: f64::NAN,
            read: Read::Run(fb),
            note: N,
        },
        Quantity {
            name: "impact factor",
            unit: "-",
            thesis: f64::NAN,
            read: Read::Run(impact_factor),
            note: N,
        },
    ]
}

/// The built-in case called `name`.
pub fn find(name: &str) -> Result<Case, InputError> {
    registry()
        .into_iter()
        .find(|c| c.name == name)
        .ok_or_else(|| InputError::Invalid {
            field: "case".into(),
            reason: format!(
                "unknown case `{name}`; known: {}",
                registry()
                    .iter()
                    .map(|c| c.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        })
}

/// The scenario of the built-in simulation case called `name`.
pub fn simulation_scenario(name: &str) -> Result<Scenario, InputError> {
    find(name)?
        .scenario()
        .cloned()
        .ok_or_else(|| InputError::Invalid {
            field: "case".into(),
            reason: format!("`{name}` is not a simulation case"),
        })
}

/// Runs a simulation case's scenario with the given settings.
pub fn run_case(case: &Case, settings: Settings) -> Result<RunResult> {
    let mut sc = case
        .scenario()
        .expect("run_case on a simulation case")
        .clone();
    sc.settings = settings;
    let (cfg, opts) = sc.build()?;
    let mut model = Model::new(cfg);
    run(&mut model, &opts)
}

/// A case's values, one per quantity, at the given settings, with the run for simulation cases.
pub fn values(case: &Case, settings: Settings) -> Result<(Vec<f64>, Option<RunResult>)> {
    let direct = match &case.compute {
        Compute::Run(_) => None,
        Compute::Direct(f) => Some(f(settings)?),
    };
    let sim = if direct.is_none() {
        Some(run_case(case, settings)?)
    } else {
        None
    };
    let reference = if case
        .quantities
        .iter()
        .any(|q| matches!(q.read, Read::RunAndReference(_)))
    {
        let mut sc = case.scenario().expect("simulation case").clone();
        sc.settings = settings;
        // Same timeline without the flats: keep the reference wheel and the duration.
        let (mut cfg, opts) = sc.build()?;
        cfg.flats.clear();
        Some(run(&mut Model::new(cfg), &opts)?)
    } else {
        None
    };
    let v = case
        .quantities
        .iter()
        .map(|q| match (&q.read, &sim, &direct) {
            (Read::Run(f), Some(r), _) => f(r),
            (Read::RunAndReference(f), Some(r), _) => {
                f(r, reference.as_ref().expect("reference run"))
            }
            (Read::Value(i), _, Some(v)) => v[*i],
            _ => unreachable!("case `{}` mixes run and value quantities", case.name),
        })
        .collect();
    Ok((v, sim))
}

/// Evaluates a case at thesis settings and, when asked, at converged settings.
pub fn evaluate(case: &Case, converged: bool) -> Result<Evaluation> {
    let (ours, run_t) = values(case, Settings::Thesis)?;
    let (conv, run_c) = if converged {
        let (v, r) = values(case, Settings::Converged)?;
        (Some(v), r)
    } else {
        (None, None)
    };
    let within = |x: f64, t: f64| (100.0 * (x - t) / t).abs() <= case.tolerance_pct;
    let rows = case
        .quantities
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let c = conv.as_ref().map(|c| c[i]);
            let status = if q.thesis.is_nan() {
                Status::NoThesisValue
            } else if within(ours[i], q.thesis) {
                Status::Reproduced
            } else if c.is_some_and(|c| within(c, q.thesis)) {
                Status::ReproducedConverged
            } else {
                Status::NotReproduced
            };
            Row {
                case: case.name.into(),
                quantity: q.name.trim().into(),
                unit: q.unit.into(),
                thesis: q.thesis,
                ours: ours[i],
                ours_converged: c,
                delta_pct: 100.0 * (ours[i] - q.thesis) / q.thesis,
                tolerance_pct: case.tolerance_pct,
                status,
                source: case.source.into(),
                note: q.note.into(),
            }
        })
        .collect();
    let runs = [(Settings::Thesis, run_t), (Settings::Converged, run_c)]
        .into_iter()
        .filter_map(|(s, r)| r.map(|r| (s, r)))
        .collect();
    Ok(Evaluation { rows, runs })
}
