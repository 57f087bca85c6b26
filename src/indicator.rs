//! Smart-wheelset indicator (thesis ch. 6): a feature A(v, L_f) of the defective wheel's axle-box
//! motion as a compound polynomial (degree 3 in v for a full car, 4 for an empty one; coefficients cubic
//! in the flat length), fitted by constrained least squares with clarabel, and inverted for the flat
//! length. Two features ([`Feature`]): the thesis' peak acceleration, and the axle-box velocity change
//! across the strike (the integral of the same measured acceleration), which — unlike the peak — grows
//! monotonically with the flat length at every speed in our simulations (INTERPRETATIONS I6).
//!
//! Two bases for the same model space: the thesis' raw monomials v^a L_f^b (km/h, mm), and a
//! well-conditioned one, (v/140)^a · P_b((L_f − 55)/25) with Legendre P_b. The peak has no constant
//! in v (A(0) = 0, the thesis' form); the velocity change has one ([`Feature::lowest_speed_power`]).
//! The fit is solved in the scaled basis (the monomial normal matrix has a condition number ~1e20 and
//! an interior-point solve there loses milli-g) and converted exactly to the thesis' monomial form.
//! Constraints on a grid over the calibrated range: A ≥ 0 and A non-decreasing in L_f.
use crate::error::{finite, positive, InputError, Result};
use crate::units::STANDARD_GRAVITY_M_S2;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// The committed calibration (`validation/indicator/fit.json`, thesis settings).
const DEFAULT_FITS: &str = include_str!("../validation/indicator/fit.json");

/// Every fit (feature × load case), as `railfmu indicator fit` writes them.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Fits {
    pub peak_accel: ByLoad<Fit>,
    pub velocity_change: ByLoad<Fit>,
}

/// One value per load case.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ByLoad<T> {
    pub full: T,
    pub empty: T,
}

impl<T> ByLoad<T> {
    pub fn for_load(&self, load: LoadCase) -> &T {
        match load {
            LoadCase::Full => &self.full,
            LoadCase::Empty => &self.empty,
        }
    }
}

/// The measured quantity an indicator inverts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Feature {
    /// Peak |axle-box acceleration| of the defective wheel (g): the thesis' indicator.
    PeakAccel,
    /// Peak-to-peak vertical axle-box velocity across the strike (m/s), the integral of the measured
    /// acceleration over a window holding the whole strike (beyond the thesis).
    VelocityChange,
}

impl Feature {
    pub const ALL: [Feature; 2] = [Feature::PeakAccel, Feature::VelocityChange];

    /// Unit of the feature's values.
    pub fn unit(self) -> &'static str {
        match self {
            Feature::PeakAccel => "g",
            Feature::VelocityChange => "m/s",
        }
    }

    /// Column of a sweep CSV that holds the feature.
    pub fn sweep_column(self) -> &'static str {
        match self {
            Feature::PeakAccel => "peak_wheel_accel_g",
            Feature::VelocityChange => "wheel_velocity_change_m_s",
        }
    }

    /// Lowest power of v in the compound polynomial: the peak acceleration vanishes with the speed
    /// (the thesis' form has no constant), the velocity change does not (it is already 40–80 % of its
    /// high-speed value at 5–10 km/h, where the calibration starts).
    pub fn lowest_speed_power(self) -> usize {
        match self {
            Feature::PeakAccel => 1,
            Feature::VelocityChange => 0,
        }
    }

    /// Short name (file names, JSON).
    pub fn name(self) -> &'static str {
        match self {
            Feature::PeakAccel => "peak-accel",
            Feature::VelocityChange => "velocity-change",
        }
    }
}

impl Fits {
    /// The committed calibration.
    pub fn committed() -> Result<Fits> {
        Self::from_json(DEFAULT_FITS)
    }

    pub fn from_json(text: &str) -> Result<Fits> {
        serde_json::from_str(text).map_err(|e| {
            InputError::Invalid {
                field: "fit".into(),
                reason: e.to_string(),
            }
            .into()
        })
    }

    /// The fit of `feature` for `load`.
    pub fn get(&self, feature: Feature, load: LoadCase) -> &Fit {
        match feature {
            Feature::PeakAccel => self.peak_accel.for_load(load),
            Feature::VelocityChange => self.velocity_change.for_load(load),
        }
    }
}

/// Calibrated flat-length range (mm), sec. 6.2.
pub const FLAT_RANGE_MM: (f64, f64) = (30.0, 80.0);

/// Loading of the car.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LoadCase {
    /// 103 kN static wheel load.
    Full,
    /// 5 kN static wheel load.
    Empty,
}

impl LoadCase {
    pub fn static_wheel_load_kn(self) -> f64 {
        match self {
            LoadCase::Full => 103.0,
            LoadCase::Empty => 5.0,
        }
    }
    /// Polynomial degree in speed (sec. 6.2–6.3).
    pub fn speed_degree(self) -> usize {
        match self {
            LoadCase::Full => 3,
            LoadCase::Empty => 4,
        }
    }
    /// The more accurate indicator for this load (round trip within 5 mm at v ≥ 60 km/h, calibration
    /// grid / off-grid points): full load, velocity change 100 % / 100 % against the peak's 59 % / 60 %;
    /// empty car, peak acceleration 98 % / 100 % against the velocity change's 78 % / 80 %.
    pub fn recommended_feature(self) -> Feature {
        match self {
            LoadCase::Full => Feature::VelocityChange,
            LoadCase::Empty => Feature::PeakAccel,
        }
    }
    pub fn parse(s: &str) -> Result<Self, InputError> {
        match s {
            "full" => Ok(LoadCase::Full),
            "empty" => Ok(LoadCase::Empty),
            _ => Err(InputError::Invalid {
                field: "load".into(),
                reason: format!("`{s}`: expected `full` or `empty`"),
            }),
        }
    }
}

/// Polynomial basis of the fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Basis {
    /// v^a L_f^b with v in km/h and L_f in mm (the thesis' form, eq. 6.2 / 6.5).
    ThesisMonomials,
    /// (v/140)^a P_b((L_f − 55)/25).
    ScaledLegendre,
}

/// One calibration sample: the feature's value (in [`Feature::unit`]) at a speed and flat length.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Sample {
    pub speed_kmh: f64,
    pub flat_length_mm: f64,
    pub value: f64,
}

/// A fitted indicator.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Fit {
    pub feature: Feature,
    pub load: LoadCase,
    /// Powers of v: a₀ = `lowest_speed_power` … `speed_degree`.
    pub lowest_speed_power: usize,
    pub speed_degree: usize,
    pub flat_degree: usize,
    /// Scaled-Legendre coefficients: c[(a − a₀)·(flat_degree + 1) + b] multiplies (v/140)^a P_b(u).
    pub coefficients: Vec<f64>,
    /// The same model in the thesis' form: m[(a − a₀)·(flat_degree + 1) + j] multiplies v^a L_f^j.
    pub monomial_coefficients: Vec<f64>,
    pub speed_range_kmh: (f64, f64),
    pub samples: usize,
    /// Residuals in the feature's unit.
    pub rms_residual: f64,
    pub max_residual: f64,
    pub r_squared: f64,
    /// 2-norm condition numbers of the normal matrix AᵀA in the two bases.
    pub condition_number_scaled: f64,
    pub condition_number_monomial: f64,
}

/// Condition number of AᵀA for the samples in `basis`.
fn normal_condition(basis: Basis, a0: usize, dv: usize, samples: &[Sample]) -> f64 {
    let n = (dv + 1 - a0) * (FLAT_DEGREE + 1);
    let rows: Vec<Vec<f64>> = samples
        .iter()
        .map(|s| features(basis, a0, dv, s.speed_kmh, s.flat_length_mm))
        .collect();
    let a = DMatrix::from_fn(samples.len(), n, |i, j| rows[i][j]);
    let eig = (a.transpose() * &a).symmetric_eigen().eigenvalues;
    eig.max() / eig.min().abs().max(f64::MIN_POSITIVE)
}

/// Converts scaled-Legendre coefficients to monomials v^a L^j (km/h, mm), exactly.
fn to_monomials(a0: usize, dv: usize, c: &[f64]) -> Vec<f64> {
    // Legendre P_b in powers of u, then u = L/25 − 2.2 expanded binomially.
    const P: [[f64; 4]; 4] = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [-0.5, 0.0, 1.5, 0.0],
        [0.0, -1.5, 0.0, 2.5],
    ];
    let binom = |k: usize, j: usize| -> f64 {
        (0..j).fold(1.0, |acc, i| acc * (k - i) as f64 / (i + 1) as f64)
    };
    let w = FLAT_DEGREE + 1;
    let mut m = vec![0.0; (dv + 1 - a0) * w];
    for a in a0..=dv {
        let vs = 140f64.powi(-(a as i32));
        for b in 0..w {
            for (k, &pbk) in P[b].iter().enumerate() {
                for j in 0..=k {
                    m[(a - a0) * w + j] += c[(a - a0) * w + b]
                        * vs
                        * pbk
                        * binom(k, j)
                        * 25f64.powi(-(j as i32))
                        * (-2.2f64).powi((k - j) as i32);
                }
            }
        }
    }
    m
}

const FLAT_DEGREE: usize = 3;

fn legendre(b: usize, u: f64) -> f64 {
    match b {
        0 => 1.0,
        1 => u,
        2 => 0.5 * (3.0 * u * u - 1.0),
        3 => 0.5 * (5.0 * u * u * u - 3.0 * u),
        _ => unreachable!("flat degree is 3"),
    }
}

/// The terms v^a × (flat polynomial b) for a = a0..=dv, b = 0..=3, in `basis`.
fn features(basis: Basis, a0: usize, dv: usize, v: f64, lf: f64) -> Vec<f64> {
    let mut f = Vec::with_capacity((dv + 1 - a0) * (FLAT_DEGREE + 1));
    for a in a0..=dv {
        for b in 0..=FLAT_DEGREE {
            f.push(match basis {
                Basis::ThesisMonomials => v.powi(a as i32) * lf.powi(b as i32),
                Basis::ScaledLegendre => {
                    (v / 140.0).powi(a as i32) * legendre(b, (lf - 55.0) / 25.0)
                }
            });
        }
    }
    f
}

/// Dense row-major (rows × cols) to clarabel's CSC, optionally the upper triangle only.
fn csc(rows: usize, cols: usize, a: &[f64], upper: bool) -> CscMatrix<f64> {
    let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
    for c in 0..cols {
        for r in 0..rows {
            let v = a[r * cols + c];
            if v != 0.0 && (!upper || r <= c) {
                rowval.push(r);
                nzval.push(v);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(rows, cols, colptr, rowval, nzval)
}

impl Fit {
    /// Constrained least-squares fit of `samples` (one feature, one load case).
    pub fn calibrate(feature: Feature, load: LoadCase, samples: &[Sample]) -> Result<Fit> {
        let basis = Basis::ScaledLegendre;
        let (a0, dv) = (feature.lowest_speed_power(), load.speed_degree());
        let n = (dv + 1 - a0) * (FLAT_DEGREE + 1);
        if samples.len() < 2 * n {
            return Err(InputError::Invalid {
                field: "samples".into(),
                reason: format!(
                    "{} samples for {n} coefficients; need at least {}",
                    samples.len(),
                    2 * n
                ),
            }
            .into());
        }
        for s in samples {
            finite(feature.sweep_column(), s.value)?;
            positive("speed_kmh", s.speed_kmh)?;
            positive("flat_length_mm", s.flat_length_mm)?;
        }
        let rows: Vec<Vec<f64>> = samples
            .iter()
            .map(|s| features(basis, a0, dv, s.speed_kmh, s.flat_length_mm))
            .collect();
        let a = DMatrix::from_fn(samples.len(), n, |i, j| rows[i][j]);
        let y = nalgebra::DVector::from_iterator(samples.len(), samples.iter().map(|s| s.value));
        let scale: Vec<f64> = (0..n)
            .map(|j| a.column(j).norm().max(f64::MIN_POSITIVE))
            .collect();
        let a_s = DMatrix::from_fn(samples.len(), n, |i, j| a[(i, j)] / scale[j]);
        let p = a_s.transpose() * &a_s;
        let q: Vec<f64> = (-(a_s.transpose() * &y)).iter().copied().collect();
        // Constraints −G c ≤ 0 on a grid: A ≥ 0 and A(L_{k+1}) − A(L_k) ≥ 0.
        let (v0, v1) = samples.iter().fold((f64::MAX, f64::MIN), |(lo, hi), s| {
            (lo.min(s.speed_kmh), hi.max(s.speed_kmh))
        });
        let speeds: Vec<f64> = (0..=28).map(|i| v0 + (v1 - v0) * i as f64 / 28.0).collect();
        let lengths: Vec<f64> = (0..=20)
            .map(|i| FLAT_RANGE_MM.0 + (FLAT_RANGE_MM.1 - FLAT_RANGE_MM.0) * i as f64 / 20.0)
            .collect();
        let mut g: Vec<f64> = Vec::new();
        for &v in &speeds {
            let f: Vec<Vec<f64>> = lengths
                .iter()
                .map(|&l| features(basis, a0, dv, v, l))
                .collect();
            for k in 0..lengths.len() {
                g.extend((0..n).map(|j| -f[k][j] / scale[j]));
                if k + 1 < lengths.len() {
                    g.extend((0..n).map(|j| -(f[k + 1][j] - f[k][j]) / scale[j]));
                }
            }
        }
        let m = g.len() / n;
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(500)
            .tol_gap_abs(1e-12)
            .tol_gap_rel(1e-12)
            .tol_feas(1e-12)
            .tol_ktratio(1e-10)
            .build()
            .expect("valid clarabel settings");
        let pmat = csc(
            n,
            n,
            p.as_slice()
                .chunks(n)
                .flat_map(|c| c.to_vec())
                .collect::<Vec<_>>()
                .as_slice(),
            true,
        );
        let gmat = csc(m, n, &g, false);
        let mut solver = DefaultSolver::new(
            &pmat,
            &q,
            &gmat,
            &vec![0.0; m],
            &[NonnegativeConeT(m)],
            settings,
        )
        .map_err(|e| InputError::Invalid {
            field: "fit".into(),
            reason: format!("clarabel setup: {e:?}"),
        })?;
        solver.solve();
        if !matches!(
            solver.solution.status,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        ) {
            return Err(InputError::Invalid {
                field: "fit".into(),
                reason: format!("clarabel: {:?}", solver.solution.status),
            }
            .into());
        }
        let coefficients: Vec<f64> = solver
            .solution
            .x
            .iter()
            .zip(&scale)
            .map(|(x, s)| x / s)
            .collect();
        let mut fit = Fit {
            feature,
            load,
            lowest_speed_power: a0,
            speed_degree: dv,
            flat_degree: FLAT_DEGREE,
            monomial_coefficients: to_monomials(a0, dv, &coefficients),
            coefficients,
            speed_range_kmh: (v0, v1),
            samples: samples.len(),
            rms_residual: 0.0,
            max_residual: 0.0,
            r_squared: 0.0,
            condition_number_scaled: normal_condition(Basis::ScaledLegendre, a0, dv, samples),
            condition_number_monomial: normal_condition(Basis::ThesisMonomials, a0, dv, samples),
        };
        let res: Vec<f64> = samples
            .iter()
            .map(|s| fit.value(s.speed_kmh, s.flat_length_mm) - s.value)
            .collect();
        let mean = y.mean();
        let ss_tot: f64 = y.iter().map(|v| (v - mean).powi(2)).sum();
        let ss_res: f64 = res.iter().map(|r| r * r).sum();
        fit.rms_residual = (ss_res / res.len() as f64).sqrt();
        fit.max_residual = res.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
        fit.r_squared = 1.0 - ss_res / ss_tot;
        Ok(fit)
    }

    /// Predicted feature value (in [`Feature::unit`]) at `v_kmh` for a flat of `lf_mm`.
    pub fn value(&self, v_kmh: f64, lf_mm: f64) -> f64 {
        self.value_in(Basis::ScaledLegendre, v_kmh, lf_mm)
    }

    /// The same prediction evaluated in either basis.
    pub fn value_in(&self, basis: Basis, v_kmh: f64, lf_mm: f64) -> f64 {
        let c = match basis {
            Basis::ScaledLegendre => &self.coefficients,
            Basis::ThesisMonomials => &self.monomial_coefficients,
        };
        features(
            basis,
            self.lowest_speed_power,
            self.speed_degree,
            v_kmh,
            lf_mm,
        )
        .iter()
        .zip(c)
        .map(|(f, c)| f * c)
        .sum()
    }

    /// Flat length from a measured feature value: the roots of A(v, L_f) = measured in the calibrated
    /// range.
    pub fn estimate(&self, measured: f64, v_kmh: f64) -> Result<Estimate> {
        estimate_with(
            |l| self.value(v_kmh, l),
            self.feature,
            measured,
            v_kmh,
            self.speed_range_kmh,
        )
    }
}

/// Calibration samples of one feature, split by load case (103 kN full, 5 kN empty).
pub type LoadSamples = ByLoad<Vec<Sample>>;

/// The committed calibration sweeps (`validation/indicator/`): name, description, CSV text. The first
/// (thesis settings) is the one `fit.json` is fitted to; the others are the same grid in the converged
/// model, with the printed and with steel's rail shear modulus (INTERPRETATIONS T11, I6).
pub const COMMITTED_SWEEPS: [(&str, &str, &str); 3] = [
    (
        "sweep.csv",
        "thesis settings",
        include_str!("../validation/indicator/sweep.csv"),
    ),
    (
        "sweep-converged.csv",
        "converged, printed G = 8.1e9 Pa",
        include_str!("../validation/indicator/sweep-converged.csv"),
    ),
    (
        "sweep-converged-steel.csv",
        "converged, steel G = 8.1e10 Pa",
        include_str!("../validation/indicator/sweep-converged-steel.csv"),
    ),
];

/// The samples of `feature` in the committed calibration sweep of `fit.json`.
pub fn committed_samples(feature: Feature) -> Result<LoadSamples> {
    let (name, _, csv) = COMMITTED_SWEEPS[0];
    read_sweep(csv, name, feature)
}

/// Reads the samples of `feature` from the text of a sweep CSV (`source` names it in errors).
pub fn read_sweep(text: &str, source: &str, feature: Feature) -> Result<LoadSamples> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or_else(|| InputError::Invalid {
                field: source.to_string(),
                reason: format!("no `{name}` column"),
            })
    };
    let (iv, il, ip, ia, ie) = (
        col("speed_kmh")?,
        col("flat_length_mm")?,
        col("load_kn")?,
        col(feature.sweep_column())?,
        col("error")?,
    );
    let mut out = LoadSamples::default();
    for (n, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        let bad = |reason: String| InputError::Invalid {
            field: format!("{source}:{}", n + 2),
            reason,
        };
        if f.len() <= ie.max(ia) {
            return Err(bad("short row".into()).into());
        }
        if !f[ie].is_empty() {
            return Err(bad(format!("the run failed: {}", f[ie..].join(","))).into());
        }
        let num = |i: usize| {
            f[i].parse::<f64>()
                .map_err(|e| bad(format!("`{}`: {e}", f[i])))
        };
        let s = Sample {
            speed_kmh: num(iv)?,
            flat_length_mm: num(il)?,
            value: num(ia)?,
        };
        match num(ip)? {
            p if p == LoadCase::Full.static_wheel_load_kn() => out.full.push(s),
            p if p == LoadCase::Empty.static_wheel_load_kn() => out.empty.push(s),
            p => {
                return Err(bad(format!("load {p} kN is neither full (103) nor empty (5)")).into())
            }
        }
    }
    Ok(out)
}

/// Lowest speed of the round-trip statistics (km/h): the line speeds a smart wheelset monitors; below
/// it the strikes are weak and both features depend little on the flat.
pub const ROUND_TRIP_MIN_SPEED_KMH: f64 = 60.0;

/// How well an inversion recovers the flat lengths of a set of samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoundTrip {
    pub points: usize,
    /// Share of estimates within 5 mm of the true length (an estimate beyond the range counts as the
    /// range end it reports).
    pub within_5mm: f64,
    /// Share of estimates beyond the calibrated range ("at most 30 mm", "at least 80 mm").
    pub beyond_range: f64,
}

impl Fit {
    /// Round trip (v, L_f) → value → estimated L_f over the samples at v ≥ [`ROUND_TRIP_MIN_SPEED_KMH`].
    pub fn round_trip(&self, samples: &[Sample]) -> Result<RoundTrip> {
        let pts: Vec<&Sample> = samples
            .iter()
            .filter(|s| s.speed_kmh >= ROUND_TRIP_MIN_SPEED_KMH)
            .collect();
        let (mut ok, mut beyond) = (0, 0);
        for s in &pts {
            let e = self.estimate(s.value, s.speed_kmh)?;
            ok += usize::from((e.flat_length_mm - s.flat_length_mm).abs() <= 5.0);
            beyond += usize::from(e.bound.is_some());
        }
        let n = pts.len().max(1) as f64;
        Ok(RoundTrip {
            points: pts.len(),
            within_5mm: ok as f64 / n,
            beyond_range: beyond as f64 / n,
        })
    }
}

/// Result of an inversion.
#[derive(Debug, Clone, Serialize)]
pub struct Estimate {
    /// The smallest root in the calibrated range (mm), or the range end the measurement lies beyond.
    pub flat_length_mm: f64,
    /// Every root in the range (more than one: the feature is not monotone in L_f there).
    pub roots_mm: Vec<f64>,
    pub ambiguous: bool,
    /// Set when no length in the range explains the measurement: the flat is at most the shortest
    /// or at least the longest calibrated length (the model is non-decreasing in L_f).
    pub bound: Option<Bound>,
}

/// Which side of the calibrated range a measurement lies beyond.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Bound {
    /// Below the model at the shortest length: L_f ≤ 30 mm.
    AtMost,
    /// Above the model at the longest length: L_f ≥ 80 mm.
    AtLeast,
}

/// Roots in [30, 80] mm of `model(L) = measured` (a value of `feature`), by scanning and bisection;
/// beyond the model's values at the range ends, that end as a bound.
pub fn estimate_with(
    model: impl Fn(f64) -> f64,
    feature: Feature,
    measured: f64,
    v_kmh: f64,
    speeds: (f64, f64),
) -> Result<Estimate> {
    finite(feature.sweep_column(), measured)?;
    positive("speed_kmh", v_kmh)?;
    if v_kmh < speeds.0 - 1e-9 || v_kmh > speeds.1 + 1e-9 {
        return Err(InputError::Invalid {
            field: "speed_kmh".into(),
            reason: format!(
                "{v_kmh} km/h is outside the calibrated {}–{} km/h",
                speeds.0, speeds.1
            ),
        }
        .into());
    }
    let (l0, l1) = FLAT_RANGE_MM;
    let f = |l: f64| model(l) - measured;
    let n = 1000;
    let mut roots = Vec::new();
    let mut prev = (l0, f(l0));
    for i in 1..=n {
        let l = l0 + (l1 - l0) * i as f64 / n as f64;
        let cur = (l, f(l));
        if prev.1 == 0.0 {
            roots.push(prev.0);
        } else if prev.1 * cur.1 < 0.0 {
            let (mut a, mut b) = (prev.0, cur.0);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if f(a) * f(m) <= 0.0 {
                    b = m
                } else {
                    a = m
                }
            }
            roots.push(0.5 * (a + b));
        }
        prev = cur;
    }
    if prev.1 == 0.0 {
        roots.push(l1);
    }
    if let Some(&l) = roots.first() {
        return Ok(Estimate {
            flat_length_mm: l,
            ambiguous: roots.len() > 1,
            roots_mm: roots,
            bound: None,
        });
    }
    // No root: the measurement lies wholly below or above the model over the range.
    let (length, bound) = if measured < model(l0) {
        (l0, Bound::AtMost)
    } else {
        (l1, Bound::AtLeast)
    };
    Ok(Estimate {
        flat_length_mm: length,
        roots_mm: Vec::new(),
        ambiguous: false,
        bound: Some(bound),
    })
}

/// The two indicator features of one window of sensor samples.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Features {
    /// Peak |acceleration| (g).
    pub peak_accel_g: f64,
    /// Peak-to-peak of the integrated acceleration (m/s).
    pub velocity_change_m_s: f64,
}

impl Features {
    pub fn get(&self, feature: Feature) -> f64 {
        match feature {
            Feature::PeakAccel => self.peak_accel_g,
            Feature::VelocityChange => self.velocity_change_m_s,
        }
    }
}

/// Running features of one window.
#[derive(Debug, Clone, Copy, Default)]
struct Window {
    peak_m_s2: f64,
    velocity_m_s: f64,
    low_m_s: f64,
    high_m_s: f64,
}

impl Window {
    fn features(&self) -> Features {
        Features {
            peak_accel_g: self.peak_m_s2 / STANDARD_GRAVITY_M_S2,
            velocity_change_m_s: self.high_m_s - self.low_m_s,
        }
    }
}

/// On-board feature extraction from an acceleration stream, per wheel revolution: two windows of one
/// revolution, staggered by half a revolution, so a strike shorter than half a revolution lies whole
/// in one of any two consecutive windows (a single window would cut some strikes in two). Every half
/// revolution the window that completes one revolution closes, and the reported features are the
/// larger of the last two closed windows'. The velocity is the acceleration integrated from the
/// window's start (an ideal sensor has no offset to drift; the strike lasts milliseconds).
#[derive(Debug, Clone, Default)]
pub struct RevolutionMonitor {
    windows: [Window; 2],
    closed: [Features; 2],
    /// Time into the current half revolution (s) and half revolutions completed.
    elapsed_s: f64,
    halves: u64,
}

impl RevolutionMonitor {
    /// The monitor's state as numbers (for saving a co-simulation state): both windows, both closed
    /// features, the time into the half revolution and the half revolutions completed.
    pub fn to_values(&self) -> [f64; 14] {
        let w = |k: usize| self.windows[k];
        let c = |k: usize| self.closed[k];
        [
            w(0).peak_m_s2,
            w(0).velocity_m_s,
            w(0).low_m_s,
            w(0).high_m_s,
            w(1).peak_m_s2,
            w(1).velocity_m_s,
            w(1).low_m_s,
            w(1).high_m_s,
            c(0).peak_accel_g,
            c(0).velocity_change_m_s,
            c(1).peak_accel_g,
            c(1).velocity_change_m_s,
            self.elapsed_s,
            self.halves as f64,
        ]
    }

    /// The monitor of [`RevolutionMonitor::to_values`].
    pub fn from_values(v: [f64; 14]) -> Self {
        let w = |k: usize| Window {
            peak_m_s2: v[4 * k],
            velocity_m_s: v[4 * k + 1],
            low_m_s: v[4 * k + 2],
            high_m_s: v[4 * k + 3],
        };
        let c = |k: usize| Features {
            peak_accel_g: v[8 + 2 * k],
            velocity_change_m_s: v[9 + 2 * k],
        };
        Self {
            windows: [w(0), w(1)],
            closed: [c(0), c(1)],
            elapsed_s: v[12],
            halves: v[13] as u64,
        }
    }

    /// Feeds `accel_m_s2` held over `h_s`; `revolution_s` is the current revolution period (2πR/v,
    /// infinite at standstill). Returns the features when a window closes.
    pub fn update(&mut self, accel_m_s2: f64, h_s: f64, revolution_s: f64) -> Option<Features> {
        for w in &mut self.windows {
            w.peak_m_s2 = w.peak_m_s2.max(accel_m_s2.abs());
            w.velocity_m_s += accel_m_s2 * h_s;
            w.low_m_s = w.low_m_s.min(w.velocity_m_s);
            w.high_m_s = w.high_m_s.max(w.velocity_m_s);
        }
        self.elapsed_s += h_s;
        if !(self.elapsed_s >= 0.5 * revolution_s) {
            return None;
        }
        self.elapsed_s = 0.0;
        self.halves += 1;
        // Window k mod 2 has run a full revolution (window 1 is first restarted after half of one).
        let k = (self.halves % 2) as usize;
        let done = std::mem::take(&mut self.windows[k]);
        if self.halves == 1 {
            return None;
        }
        self.closed[k] = done.features();
        let [a, b] = self.closed;
        Some(Features {
            peak_accel_g: a.peak_accel_g.max(b.peak_accel_g),
            velocity_change_m_s: a.velocity_change_m_s.max(b.velocity_change_m_s),
        })
    }
}

/// A wheel-removal limit for a single flat.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RemovalLimit {
    pub name: &'static str,
    pub length_mm: f64,
    pub source: &'static str,
}

/// Removal limits quoted in sec. 6.2.
pub const REMOVAL_LIMITS: [RemovalLimit; 3] = [
    RemovalLimit { name: "aar", length_mm: 50.8, source: "AAR Field Manual of the Interchange Rules, Rule 41: single flat 2 in (50.8 mm) [thesis ref. 144]" },
    RemovalLimit { name: "transport-canada", length_mm: 63.5, source: "Transport Canada Railway Freight Car Inspection and Safety Rules: slid flat > 2.5 in (63.5 mm) [thesis ref. 145]" },
    RemovalLimit { name: "swedish", length_mm: 40.0, source: "Swedish railway condemning limit 40 mm / 0.35 mm deep [thesis ref. 17]" },
];

/// Looks up a removal limit by name.
pub fn removal_limit(name: &str) -> Result<RemovalLimit, InputError> {
    REMOVAL_LIMITS
        .iter()
        .copied()
        .find(|l| l.name == name)
        .ok_or_else(|| InputError::Invalid {
            field: "limit".into(),
            reason: format!("unknown limit `{name}`; known: aar, transport-canada, swedish"),
        })
}

/// The thesis' printed indicator equations (g, with v in km/h and L_f in mm).
pub mod thesis {
    /// Eq. 6.7 (= 6.2), full load.
    pub fn full(lf: f64, v: f64) -> f64 {
        (2.60e-9 * lf.powi(3) - 4.62e-7 * lf * lf + 2.42e-5 * lf - 3.7e-4) * v.powi(3)
            + (-5.25e-7 * lf.powi(3) + 9.60e-5 * lf * lf - 0.005 * lf + 0.081) * v * v
            + (2.34e-5 * lf.powi(3) - 0.0044 * lf * lf + 0.25 * lf - 3.98) * v
    }
    /// Eq. 6.3, full load, quadratic coefficients.
    pub fn full_simplified(lf: f64, v: f64) -> f64 {
        (-3.37e-8 * lf * lf + 1.857e-6 * lf - 1.184e-6) * v.powi(3)
            + (9.055e-6 * lf * lf - 6.112e-4 * lf + 8.437e-3) * v * v
            + (-5.198e-4 * lf * lf + 0.0486 * lf - 0.732) * v
    }
    /// Eq. 6.6 (= 6.5), empty car.
    pub fn empty(lf: f64, v: f64) -> f64 {
        (1.02e-11 * lf.powi(3) - 1.72e-9 * lf * lf + 8.91e-8 * lf - 1.38e-6) * v.powi(4)
            + (-2.84e-9 * lf.powi(3) + 4.87e-7 * lf * lf - 2.56e-5 * lf + 4.13e-3) * v.powi(3)
            + (2.38e-7 * lf.powi(3) - 4.2e-5 * lf * lf + 2.22e-3 * lf - 0.038) * v * v
            + (-5.64e-6 * lf.powi(3) + 9.93e-4 * lf * lf - 0.053 * lf + 1.05) * v
    }
    /// Eq. 6.1, full load, L_f = 60 mm.
    pub fn full_60mm(v: f64) -> f64 {
        -1.98e-5 * v.powi(3) + 0.0039 * v * v + 0.324 * v
    }
    /// Eq. 6.4, empty car, L_f = 60 mm.
    pub fn empty_60mm(v: f64) -> f64 {
        -5.68e-8 * v.powi(4) + 2.03e-5 * v.powi(3) - 0.003 * v * v + 0.25 * v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn synthetic(load: LoadCase) -> Vec<Sample> {
        let mut s = Vec::new();
        for l in [30.0, 40.0, 50.0, 60.0, 70.0, 80.0] {
            for i in 0..15 {
                let v = 5.0 + 9.6 * i as f64;
                let a = (0.2 + 0.004 * l) * v + 1e-3 * l * v * v / 60.0 - 2e-6 * v.powi(3)
                    + if load == LoadCase::Empty {
                        1e-8 * v.powi(4)
                    } else {
                        0.0
                    };
                s.push(Sample {
                    speed_kmh: v,
                    flat_length_mm: l,
                    value: a,
                });
            }
        }
        s
    }

    /// Data inside the model space is recovered, the monomial form predicts the same, the inversion
    /// returns the length, and the fit is reproducible.
    #[test]
    fn fit_recovers_a_model_in_its_space_and_inverts() {
        for load in [LoadCase::Full, LoadCase::Empty] {
            let data = synthetic(load);
            let f = Fit::calibrate(Feature::PeakAccel, load, &data).unwrap();
            assert!(f.max_residual < 1e-6, "{load:?}: {}", f.max_residual);
            let again = Fit::calibrate(Feature::PeakAccel, load, &data).unwrap();
            assert_eq!(f.coefficients, again.coefficients);
            for (v, l) in [(20.0, 35.0), (77.0, 57.0), (140.0, 80.0)] {
                let (a, b) = (
                    f.value_in(Basis::ScaledLegendre, v, l),
                    f.value_in(Basis::ThesisMonomials, v, l),
                );
                assert!((a - b).abs() < 1e-9 * a.abs().max(1.0), "{a} vs {b}");
            }
            let e = f.estimate(f.value(77.0, 57.0), 77.0).unwrap();
            assert!((e.flat_length_mm - 57.0).abs() < 1e-3, "{e:?}");
            assert!(f.condition_number_monomial > 1e6 * f.condition_number_scaled);
        }
    }

    /// A half-sine strike of 5 ms once per revolution: the monitor reports its peak and velocity change
    /// wherever the strike falls relative to the window boundaries.
    #[test]
    fn revolution_monitor_sees_every_strike_whole() {
        let (rev, h, dur, amp) = (0.1, 1e-5, 5e-3, 100.0);
        let dv = amp * 2.0 * dur / std::f64::consts::PI; // ∫ of the positive half-sine
        for offset in [0.0, 0.0475, 0.0499, 0.05, 0.0725, 0.0975] {
            let mut m = RevolutionMonitor::default();
            let mut last = None;
            for i in 0..(1.0 / h) as usize {
                let t = i as f64 * h;
                let tau = (t - offset).rem_euclid(rev);
                let a = if tau < dur {
                    amp * (std::f64::consts::PI * tau / dur).sin()
                } else {
                    0.0
                };
                if let Some(f) = m.update(a, h, rev) {
                    last = Some(f);
                }
            }
            let f = last.unwrap();
            assert!(
                (f.peak_accel_g * STANDARD_GRAVITY_M_S2 / amp - 1.0).abs() < 1e-3,
                "offset {offset}: {f:?}"
            );
            assert!(
                (f.velocity_change_m_s / dv - 1.0).abs() < 1e-2,
                "offset {offset}: {f:?} vs {dv}"
            );
        }
    }

    #[test]
    fn out_of_range_inputs_are_clear_errors() {
        let f = Fit::calibrate(
            Feature::VelocityChange,
            LoadCase::Full,
            &synthetic(LoadCase::Full),
        )
        .unwrap();
        let above = f.estimate(1e4, 80.0).unwrap();
        assert_eq!(
            (above.flat_length_mm, above.bound),
            (80.0, Some(Bound::AtLeast))
        );
        let below = f.estimate(0.0, 80.0).unwrap();
        assert_eq!(
            (below.flat_length_mm, below.bound),
            (30.0, Some(Bound::AtMost))
        );
        assert!(f
            .estimate(10.0, 400.0)
            .unwrap_err()
            .to_string()
            .contains("outside"));
        assert!(f.estimate(f64::NAN, 80.0).is_err());
        assert!(removal_limit("nope").is_err());
    }
}
