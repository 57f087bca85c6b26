//! Built-in validation cases: every number the thesis reports, with its inputs and its source. One
//! registry, used by `railfmu validate`, the tests and the report. Each case is evaluated with the
//! thesis' procedure, the recommended model and the converged numerics at the printed G
//! ([`Face`]); its verdict compares the first two with the thesis.
pub use crate::face::Face;
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::{run, RunResult};
use railfmu::error::{InputError, Result};
use railfmu::input::reference;
use railfmu::input::scenario::{FlatSpec, Scenario};
use railfmu::track::Law::{self, Linear, Nonlinear};
use serde::Serialize;

mod beam;
mod chapter5;
mod indicator;
mod mems;
mod modes;

/// How a quantity is read from a run.
pub type Extract = fn(&RunResult) -> f64;

/// How a case computes its numbers.
pub enum Compute {
    /// A coupled simulation of this scenario; each quantity reads the run with its [`Read`].
    Run(Box<Scenario>),
    /// A direct computation giving one value per quantity ([`Read::Value`] indexes it), independent of
    /// the rail (no printed-G face).
    Direct(fn(Face) -> Result<Vec<f64>>),
    /// A direct computation on the rail: evaluated with the printed-G face too.
    DirectRail(fn(Face) -> Result<Vec<f64>>),
}

/// A second run of a case's scenario that a quantity compares with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Companion {
    /// The same timeline without flats (settling times, N9).
    NoFlats,
    /// Only the case's first flat (the single-flat comparison of ch. 5).
    FirstFlatOnly,
    /// The first flat on each of the four wheels of the front bogie, in phase (sec. 5.5).
    FrontBogie,
}

impl Companion {
    /// The companion of `sc`.
    pub fn scenario(self, sc: &Scenario) -> Scenario {
        let mut c = sc.clone();
        match self {
            Companion::NoFlats => c.flats.clear(),
            Companion::FirstFlatOnly => c.flats.truncate(1),
            Companion::FrontBogie => {
                let f = sc.flats[0].clone();
                c.flats = ["1L", "1R", "2L", "2R"]
                    .map(|w| FlatSpec {
                        wheel: w.into(),
                        ..f.clone()
                    })
                    .to_vec();
            }
        }
        c
    }
}

/// Where a quantity's value comes from.
pub enum Read {
    Run(Extract),
    /// From the run and a companion run (same face, same timeline).
    Versus(Companion, fn(&RunResult, &RunResult) -> f64),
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

impl Quantity {
    /// The `i`-th value of a case that computes a list of values ([`Read::Value`]).
    pub fn value(
        name: &'static str,
        unit: &'static str,
        thesis: f64,
        i: usize,
        note: &'static str,
    ) -> Self {
        Self {
            name,
            unit,
            thesis,
            read: Read::Value(i),
            note,
        }
    }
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
            Compute::Direct(_) | Compute::DirectRail(_) => None,
        }
    }

    /// Whether the case depends on the rail (so the printed-G face differs from the recommended one).
    pub fn on_rail(&self) -> bool {
        !matches!(self.compute, Compute::Direct(_))
    }
}

/// One row of the validation table.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    pub case: String,
    pub quantity: String,
    pub unit: String,
    pub thesis: f64,
    /// Ours at thesis settings.
    pub ours: f64,
    /// Ours with the recommended model.
    pub ours_recommended: Option<f64>,
    /// Ours at converged numerics with the printed G (rail cases only).
    pub ours_printed_g: Option<f64>,
    pub delta_pct: f64,
    pub delta_recommended_pct: Option<f64>,
    pub tolerance_pct: f64,
    pub status: Status,
    pub source: String,
    pub note: String,
}

/// Agreement of a row with the thesis, from the thesis-settings and the recommended values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Within the case's tolerance with both the thesis' procedure and the recommended model.
    Reproduced,
    /// Within tolerance with the thesis' procedure only; the cause says what moves the recommended
    /// model away.
    ThesisSettingsOnly(Cause),
    /// Within tolerance with the recommended model only.
    RecommendedOnly,
    /// Outside the tolerance with both: the note and INTERPRETATIONS.md say why.
    NotReproduced,
    /// The thesis prints no number (a regression-only row).
    NoThesisValue,
}

/// Why a value the thesis' procedure reproduces leaves the tolerance in the recommended model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Cause {
    /// The converged numerics at the printed G still reproduce it: steel's G (erratum T11) moves it.
    ShearModulus,
    /// The converged numerics move it already at the printed G: the thesis' 100 modes (N8).
    Numerics,
    /// Not a rail quantity: the recommended face uses the consistent reading, the thesis face the
    /// printed one (the note names it).
    Reading,
}

impl Status {
    pub fn label(self) -> &'static str {
        match self {
            Status::Reproduced => "reproduced",
            Status::ThesisSettingsOnly(Cause::ShearModulus) => {
                "thesis settings only: steel's G moves it (T11)"
            }
            Status::ThesisSettingsOnly(Cause::Numerics) => {
                "thesis settings only: converged numerics move it (N8)"
            }
            Status::ThesisSettingsOnly(Cause::Reading) => "thesis settings only: printed reading",
            Status::RecommendedOnly => "recommended only",
            Status::NotReproduced => "not reproduced",
            Status::NoThesisValue => "no thesis value",
        }
    }

    /// The verdict from the thesis-settings, recommended and printed-G values (`None`: not run).
    pub fn of(
        thesis: f64,
        tolerance_pct: f64,
        ours: f64,
        recommended: Option<f64>,
        printed_g: Option<f64>,
    ) -> Self {
        let within = |x: f64| (100.0 * (x - thesis) / thesis).abs() <= tolerance_pct;
        if thesis.is_nan() {
            return Status::NoThesisValue;
        }
        let t = within(ours);
        match (t, recommended.map_or(t, within)) {
            (true, true) => Status::Reproduced,
            (true, false) => Status::ThesisSettingsOnly(match printed_g {
                Some(p) if within(p) => Cause::ShearModulus,
                Some(_) => Cause::Numerics,
                None => Cause::Reading,
            }),
            (false, true) => Status::RecommendedOnly,
            (false, false) => Status::NotReproduced,
        }
    }
}

/// Rows of a case and, for simulation cases, the runs behind them (one per evaluated face).
pub struct Evaluation {
    pub rows: Vec<Row>,
    pub runs: Vec<(Face, RunResult)>,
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
pub(crate) fn settling_ms(r: &RunResult, reference: &RunResult, channel: &str) -> f64 {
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
        read: Read::Versus(Companion::NoFlats, extract),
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

fn sec73() -> Vec<Quantity> {
    vec![
        Quantity {
            name: "peak wheel 1L acceleration",
            unit: "g",
            thesis: 46.86,
            read: Read::Run(|r| r.summary.peak_wheel_accel_g["1L"]),
            note: "Fig 7.1c: 'as high as 46.86 g' at 130 km/h (the front wheel read as 1L, as in sec. 4.3)",
        },
        Quantity {
            name: "wheel 1L acceleration settling",
            unit: "ms",
            thesis: 17.1,
            read: Read::Versus(Companion::NoFlats, |r, o| {
                settling_ms(r, o, "wheel_acc_1L_m_s2")
            }),
            note: "Fig 7.1c: the peaks 'die out after about 17.1 ms' (N9)",
        },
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
        Case {
            name: "single-flat-130kmh",
            source: "Sec. 7.3, Tables 7.1-7.2, Fig 7.1",
            compute: Compute::Run(Box::new(reference::section_7_3())),
            quantities: sec73(),
            tolerance_pct: 10.0,
        },
    ]);
    cases.extend(chapter5::cases());
    cases.extend([
        modes::vehicle(),
        modes::track(),
        mems::case(),
        indicator::case(),
    ]);
    cases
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

/// Runs `sc` with `face`.
fn run_face(sc: &Scenario, face: Face) -> Result<RunResult> {
    let (cfg, opts) = face.apply(sc).build()?;
    run(&mut Model::new(cfg), &opts)
}

/// Runs a simulation case's scenario with `face`.
pub fn run_case(case: &Case, face: Face) -> Result<RunResult> {
    run_face(
        case.scenario().expect("run_case on a simulation case"),
        face,
    )
}

/// A case's values, one per quantity, with `face`, and the run for simulation cases.
pub fn values(case: &Case, face: Face) -> Result<(Vec<f64>, Option<RunResult>)> {
    let sc = match &case.compute {
        Compute::Run(sc) => sc,
        Compute::Direct(f) | Compute::DirectRail(f) => {
            let v = f(face)?;
            return Ok((
                case.quantities
                    .iter()
                    .map(|q| match q.read {
                        Read::Value(i) => v[i],
                        _ => unreachable!("case `{}` mixes run and value quantities", case.name),
                    })
                    .collect(),
                None,
            ));
        }
    };
    let sim = run_face(sc, face)?;
    let mut companions: Vec<(Companion, RunResult)> = Vec::new();
    for q in &case.quantities {
        if let Read::Versus(c, _) = q.read {
            if !companions.iter().any(|(k, _)| *k == c) {
                companions.push((c, run_face(&c.scenario(sc), face)?));
            }
        }
    }
    let v = case
        .quantities
        .iter()
        .map(|q| match &q.read {
            Read::Run(f) => f(&sim),
            Read::Versus(c, f) => {
                let other = &companions
                    .iter()
                    .find(|(k, _)| k == c)
                    .expect("run above")
                    .1;
                f(&sim, other)
            }
            Read::Value(_) => unreachable!("case `{}` mixes run and value quantities", case.name),
        })
        .collect();
    Ok((v, Some(sim)))
}

/// Evaluates a case with the thesis' procedure and, unless `thesis_only`, the recommended model and
/// (rail cases) the printed-G converged numerics.
pub fn evaluate(case: &Case, thesis_only: bool) -> Result<Evaluation> {
    let faces: Vec<Face> = Face::ALL
        .into_iter()
        .filter(|f| match f {
            Face::Thesis => true,
            Face::Recommended => !thesis_only,
            Face::PrintedG => !thesis_only && case.on_rail(),
        })
        .collect();
    let mut values_of = Vec::new();
    let mut runs = Vec::new();
    for &face in &faces {
        let (v, r) = values(case, face)?;
        values_of.push((face, v));
        if let Some(r) = r {
            runs.push((face, r));
        }
    }
    let of = |face: Face, i: usize| {
        values_of
            .iter()
            .find(|(f, _)| *f == face)
            .map(|(_, v)| v[i])
    };
    let pct = |x: f64, t: f64| 100.0 * (x - t) / t;
    let rows = case
        .quantities
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let ours = of(Face::Thesis, i).expect("thesis face always runs");
            let (rec, pg) = (of(Face::Recommended, i), of(Face::PrintedG, i));
            Row {
                case: case.name.into(),
                quantity: q.name.trim().into(),
                unit: q.unit.into(),
                thesis: q.thesis,
                ours,
                ours_recommended: rec,
                ours_printed_g: pg,
                delta_pct: pct(ours, q.thesis),
                delta_recommended_pct: rec.map(|r| pct(r, q.thesis)),
                tolerance_pct: case.tolerance_pct,
                status: Status::of(q.thesis, case.tolerance_pct, ours, rec, pg),
                source: case.source.into(),
                note: q.note.into(),
            }
        })
        .collect();
    Ok(Evaluation { rows, runs })
}
