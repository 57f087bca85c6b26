//! The constrained least-squares fit (clarabel) of the compound polynomial and its round trip.
use super::*;
use crate::error::{finite, positive, InputError, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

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
