//! Smart-wheelset indicator (thesis ch. 6): peak axle-box acceleration A(v, L_f) of the defective wheel
//! as a compound polynomial (degree 3 in v for a full car, 4 for an empty one; coefficients cubic in
//! the flat length), fitted by constrained least squares with clarabel, and inverted for the flat length.
//!
//! Two bases for the same model space: the thesis' raw monomials v^a L_f^b (km/h, mm), and a
//! well-conditioned one, (v/140)^a · P_b((L_f − 55)/25) with Legendre P_b. No constant in v: A(0) = 0.
//! The fit is solved in the scaled basis (the monomial normal matrix has a condition number ~1e20 and
//! an interior-point solve there loses milli-g) and converted exactly to the thesis' monomial form.
//! Constraints on a grid over the calibrated range: A ≥ 0 and A non-decreasing in L_f.
use crate::error::{finite, positive, InputError, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// The committed calibration (`validation/indicator/fit.json`, thesis settings).
const DEFAULT_FITS: &str = include_str!("../validation/indicator/fit.json");

/// Both load cases' fits, as `railfmu indicator fit` writes them.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Fits {
    pub full: Fit,
    pub empty: Fit,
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

    pub fn for_load(&self, load: LoadCase) -> &Fit {
        match load {
            LoadCase::Full => &self.full,
            LoadCase::Empty => &self.empty,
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

/// One calibration sample.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Sample {
    pub speed_kmh: f64,
    pub flat_length_mm: f64,
    pub peak_accel_g: f64,
}

/// A fitted indicator.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Fit {
    pub load: LoadCase,
    pub speed_degree: usize,
    pub flat_degree: usize,
    /// Scaled-Legendre coefficients: c[(a − 1)·(flat_degree + 1) + b] multiplies (v/140)^a P_b(u).
    pub coefficients: Vec<f64>,
    /// The same model in the thesis' form: m[(a − 1)·(flat_degree + 1) + j] multiplies v^a L_f^j.
    pub monomial_coefficients: Vec<f64>,
    pub speed_range_kmh: (f64, f64),
    pub samples: usize,
    pub rms_residual_g: f64,
    pub max_residual_g: f64,
    pub r_squared: f64,
    /// 2-norm condition numbers of the normal matrix AᵀA in the two bases.
    pub condition_number_scaled: f64,
    pub condition_number_monomial: f64,
}

/// Condition number of AᵀA for the samples in `basis`.
fn normal_condition(basis: Basis, dv: usize, samples: &[Sample]) -> f64 {
    let n = dv * (FLAT_DEGREE + 1);
    let rows: Vec<Vec<f64>> = samples
        .iter()
        .map(|s| features(basis, dv, s.speed_kmh, s.flat_length_mm))
        .collect();
    let a = DMatrix::from_fn(samples.len(), n, |i, j| rows[i][j]);
    let eig = (a.transpose() * &a).symmetric_eigen().eigenvalues;
    eig.max() / eig.min().abs().max(f64::MIN_POSITIVE)
}

/// Converts scaled-Legendre coefficients to monomials v^a L^j (km/h, mm), exactly.
fn to_monomials(dv: usize, c: &[f64]) -> Vec<f64> {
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
    let mut m = vec![0.0; dv * w];
    for a in 1..=dv {
        let vs = 140f64.powi(-(a as i32));
        for b in 0..w {
            for (k, &pbk) in P[b].iter().enumerate() {
                for j in 0..=k {
                    m[(a - 1) * w + j] += c[(a - 1) * w + b]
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

fn features(basis: Basis, dv: usize, v: f64, lf: f64) -> Vec<f64> {
    let mut f = Vec::with_capacity(dv * (FLAT_DEGREE + 1));
    for a in 1..=dv {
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
    /// Constrained least-squares fit of `samples` (one load case).
    pub fn calibrate(load: LoadCase, samples: &[Sample]) -> Result<Fit> {
        let basis = Basis::ScaledLegendre;
        let dv = load.speed_degree();
        let n = dv * (FLAT_DEGREE + 1);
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
            finite("peak_accel_g", s.peak_accel_g)?;
            positive("speed_kmh", s.speed_kmh)?;
            positive("flat_length_mm", s.flat_length_mm)?;
        }
        let rows: Vec<Vec<f64>> = samples
            .iter()
            .map(|s| features(basis, dv, s.speed_kmh, s.flat_length_mm))
            .collect();
        let a = DMatrix::from_fn(samples.len(), n, |i, j| rows[i][j]);
        let y =
            nalgebra::DVector::from_iterator(samples.len(), samples.iter().map(|s| s.peak_accel_g));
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
            let f: Vec<Vec<f64>> = lengths.iter().map(|&l| features(basis, dv, v, l)).collect();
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
            load,
            speed_degree: dv,
            flat_degree: FLAT_DEGREE,
            monomial_coefficients: to_monomials(dv, &coefficients),
            coefficients,
            speed_range_kmh: (v0, v1),
            samples: samples.len(),
            rms_residual_g: 0.0,
            max_residual_g: 0.0,
            r_squared: 0.0,
            condition_number_scaled: normal_condition(Basis::ScaledLegendre, dv, samples),
            condition_number_monomial: normal_condition(Basis::ThesisMonomials, dv, samples),
        };
        let res: Vec<f64> = samples
            .iter()
            .map(|s| fit.peak_g(s.speed_kmh, s.flat_length_mm) - s.peak_accel_g)
            .collect();
        let mean = y.mean();
        let ss_tot: f64 = y.iter().map(|v| (v - mean).powi(2)).sum();
        let ss_res: f64 = res.iter().map(|r| r * r).sum();
        fit.rms_residual_g = (ss_res / res.len() as f64).sqrt();
        fit.max_residual_g = res.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
        fit.r_squared = 1.0 - ss_res / ss_tot;
        Ok(fit)
    }

    /// Predicted peak acceleration (g) at `v_kmh` for a flat of `lf_mm`.
    pub fn peak_g(&self, v_kmh: f64, lf_mm: f64) -> f64 {
        self.peak_in(Basis::ScaledLegendre, v_kmh, lf_mm)
    }

    /// The same prediction evaluated in either basis.
    pub fn peak_in(&self, basis: Basis, v_kmh: f64, lf_mm: f64) -> f64 {
        let c = match basis {
            Basis::ScaledLegendre => &self.coefficients,
            Basis::ThesisMonomials => &self.monomial_coefficients,
        };
        features(basis, self.speed_degree, v_kmh, lf_mm)
            .iter()
            .zip(c)
            .map(|(f, c)| f * c)
            .sum()
    }

    /// Flat length from a measured peak: the roots of A(v, L_f) = accel in the calibrated range.
    pub fn estimate(&self, accel_g: f64, v_kmh: f64) -> Result<Estimate> {
        estimate_with(
            |l| self.peak_g(v_kmh, l),
            accel_g,
            v_kmh,
            self.speed_range_kmh,
        )
    }
}

/// Result of an inversion.
#[derive(Debug, Clone, Serialize)]
pub struct Estimate {
    /// The smallest root in the calibrated range (mm).
    pub flat_length_mm: f64,
    /// Every root in the range (more than one: the peak is not monotone in L_f there).
    pub roots_mm: Vec<f64>,
    pub ambiguous: bool,
}

/// Roots in [30, 80] mm of `peak(L) = accel_g`, by scanning and bisection.
pub fn estimate_with(
    peak: impl Fn(f64) -> f64,
    accel_g: f64,
    v_kmh: f64,
    speeds: (f64, f64),
) -> Result<Estimate> {
    finite("accel_g", accel_g)?;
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
    let f = |l: f64| peak(l) - accel_g;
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
    match roots.first() {
        Some(&l) => Ok(Estimate { flat_length_mm: l, ambiguous: roots.len() > 1, roots_mm: roots }),
        None => Err(InputError::Invalid {
            field: "accel_g".into(),
            reason: format!(
                "no flat of {l0}–{l1} mm gives {accel_g} g at {v_kmh} km/h (the model spans {:.2}–{:.2} g there)",
                peak(l0),
                peak(l1)
            ),
        }
        .into()),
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
                    peak_accel_g: a,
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
            let f = Fit::calibrate(load, &data).unwrap();
            assert!(f.max_residual_g < 1e-6, "{load:?}: {}", f.max_residual_g);
            let again = Fit::calibrate(load, &data).unwrap();
            assert_eq!(f.coefficients, again.coefficients);
            for (v, l) in [(20.0, 35.0), (77.0, 57.0), (140.0, 80.0)] {
                let (a, b) = (
                    f.peak_in(Basis::ScaledLegendre, v, l),
                    f.peak_in(Basis::ThesisMonomials, v, l),
                );
                assert!((a - b).abs() < 1e-9 * a.abs().max(1.0), "{a} vs {b}");
            }
            let e = f.estimate(f.peak_g(77.0, 57.0), 77.0).unwrap();
            assert!((e.flat_length_mm - 57.0).abs() < 1e-3, "{e:?}");
            assert!(f.condition_number_monomial > 1e6 * f.condition_number_scaled);
        }
    }

    #[test]
    fn out_of_range_inputs_are_clear_errors() {
        let f = Fit::calibrate(LoadCase::Full, &synthetic(LoadCase::Full)).unwrap();
        assert!(f
            .estimate(1e4, 80.0)
            .unwrap_err()
            .to_string()
            .contains("no flat"));
        assert!(f
            .estimate(10.0, 400.0)
            .unwrap_err()
            .to_string()
            .contains("outside"));
        assert!(f.estimate(f64::NAN, 80.0).is_err());
        assert!(removal_limit("nope").is_err());
    }
}
