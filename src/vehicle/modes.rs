//! Natural frequencies and mode shapes of the 17-DOF vehicle on linearised Hertz springs (thesis 3.6.1,
//! eq. 3.69–3.75).
//!
//! The quadratic eigenproblem (λ²M + λC + K) v = 0 is solved through the first-order form of eq. 3.70
//! (real Schur decomposition of the 34 × 34 state matrix), each eigenvector by complex inverse iteration.
//! A mode is named after the motion that carries most of its kinetic energy m_d |v_d|²: the thesis picks
//! the largest raw eigenvector entry, which compares metres with radians.
use crate::coupled::contact::linearised_stiffness;
use crate::error::{positive, Result};
use crate::vehicle::{dof, VehicleParams, NDOF, NWHEELS};
use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;
use std::f64::consts::PI;

/// Which mass, damping and stiffness matrices to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MatrixSource {
    /// The core's matrices, assembled spring by spring (symmetric), plus K_H at every wheel.
    Consistent,
    /// K_v and C_v as printed after eq. 3.69, with their coupling errors, under the global sign flip
    /// the thesis must have used (taken literally, −K and −C give 17 pairs of real eigenvalues and no
    /// oscillation at all, unlike Table 3.2).
    Printed,
}

/// One natural mode.
#[derive(Debug, Clone, Serialize)]
pub struct VehicleMode {
    /// Natural frequency |λ|/2π (eq. 3.74), Hz.
    pub hz: f64,
    /// Damped natural frequency |Im λ|/2π (eq. 3.75), Hz.
    pub damped_hz: f64,
    /// Damping ratio −Re λ / |λ|.
    pub damping_ratio: f64,
    /// Dominant motion, named as in Table 3.2.
    pub mode: String,
    /// Kinetic-energy share of each coordinate (sums to 1), in the order of [`dof::NAMES`].
    #[serde(skip)]
    pub energy_share: [f64; NDOF],
}

/// (M, C, K) of the vehicle with the linearised contact stiffness `kh_n_m` (eq. 3.72) at each wheel.
pub fn matrices(
    v: &VehicleParams,
    kh_n_m: f64,
    source: MatrixSource,
) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let m = DMatrix::from_diagonal(&DVector::from_row_slice(&v.mass_diagonal()));
    match source {
        MatrixSource::Consistent => {
            let (mut k, c) = v.stiffness_damping();
            for wheel in 0..NWHEELS {
                for (a, ca) in v.contact_row(wheel) {
                    for (b, cb) in v.contact_row(wheel) {
                        k[(a, b)] += kh_n_m * ca * cb;
                    }
                }
            }
            (m, c, k)
        }
        MatrixSource::Printed => {
            let k = -printed(
                v,
                v.primary_stiffness_n_m,
                v.secondary_stiffness_n_m,
                kh_n_m,
            );
            let c = -printed(v, v.primary_damping_n_s_m, v.secondary_damping_n_s_m, 0.0);
            (m, c, k)
        }
    }
}

/// The matrix printed after eq. 3.69 for primary `p`, secondary `s` and contact `h` coefficients
/// (K_v with (K_p, K_s, K_H); C_v with (C_p, C_s, 0)). Entries copied as printed, including the sign
/// flip and the errors listed in INTERPRETATIONS.md (V9).
fn printed(v: &VehicleParams, p: f64, s: f64, h: f64) -> DMatrix<f64> {
    let (lc, lb, ls, lp) = (
        v.half_bogie_spacing_m,
        v.half_wheelbase_m,
        v.half_secondary_gauge_m,
        v.half_primary_gauge_m,
    );
    let mut k = DMatrix::zeros(NDOF, NDOF);
    let mut set = |r: usize, c: usize, val: f64| k[(r - 1, c - 1)] = val;
    set(1, 1, -4.0 * s);
    set(1, 4, 2.0 * s);
    set(1, 5, 2.0 * s);
    set(2, 2, -4.0 * s * lc * lc);
    set(2, 4, 2.0 * s * lc);
    set(2, 5, -2.0 * s * lc);
    set(3, 3, -4.0 * s * ls * ls);
    set(3, 8, 2.0 * s * ls * ls);
    set(3, 9, 2.0 * s * ls * ls);
    for b in 0..2 {
        let (zb, tb, pb) = (4 + b, 6 + b, 8 + b);
        let (w1, w2) = (10 + 2 * b, 11 + 2 * b);
        set(zb, 1, 2.0 * s);
        set(zb, zb, -2.0 * s - 4.0 * p);
        set(zb, w1, 2.0 * p);
        set(zb, w2, 2.0 * p);
        set(tb, tb, -4.0 * p * lb * lb);
        set(tb, w1, 2.0 * p * lb);
        set(tb, w2, -2.0 * p * lb);
        set(pb, 3, 2.0 * s * ls * ls);
        set(pb, pb, -4.0 * p * lp * lp - 2.0 * s * ls * ls);
        set(pb, w1 + 4, 2.0 * p * lp * lp);
        set(pb, w2 + 4, 2.0 * p * lp * lp);
        for w in [w1, w2] {
            set(w, zb, 2.0 * p);
            set(w, tb, -2.0 * p * lb); // printed with the same sign for both wheelsets
            set(w, w, -2.0 * (p + h));
            set(w + 4, pb, 2.0 * p * lp * lp);
            set(w + 4, w + 4, -2.0 * lp * lp * (p + h));
        }
    }
    k
}

/// All 17 modes, sorted by natural frequency, for static wheel load `p0_n` and Hertz constant `c_h`.
pub fn vehicle_modes(
    v: &VehicleParams,
    p0_n: f64,
    c_h: f64,
    source: MatrixSource,
) -> Result<Vec<VehicleMode>> {
    v.validate()?;
    positive("static_wheel_load_n", p0_n)?;
    positive("hertz_n_m15", c_h)?;
    let (m, c, k) = matrices(v, linearised_stiffness(c_h, p0_n), source);
    Ok(solve(&m, &c, &k))
}

/// Modes of M z̈ + C ż + K z = 0 (eq. 3.69) by the first-order form of eq. 3.70.
pub fn solve(m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<VehicleMode> {
    let n = m.nrows();
    let minv = m
        .clone()
        .try_inverse()
        .expect("diagonal mass matrix with positive entries");
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, 0), (n, n)).copy_from(&(-(&minv * c)));
    a.view_mut((0, n), (n, n)).copy_from(&(-(&minv * k)));
    a.view_mut((n, 0), (n, n)).fill_with_identity();
    let mass: Vec<f64> = m.diagonal().iter().copied().collect();
    let eig: Vec<Complex<f64>> = a.complex_eigenvalues().iter().copied().collect();
    let is_real = |l: &Complex<f64>| l.im.abs() <= 1e-9 * l.norm();
    // One root of each conjugate pair; real roots (overdamped, or the ±ε of a rigid-body mode) in pairs
    // of adjacent magnitude, one mode per pair with frequency √|λ₁λ₂|.
    let mut roots: Vec<(Complex<f64>, f64)> = eig
        .iter()
        .filter(|l| !is_real(l) && l.im > 0.0)
        .map(|&l| (l, l.norm()))
        .collect();
    let mut real: Vec<Complex<f64>> = eig.iter().filter(|l| is_real(l)).copied().collect();
    real.sort_by(|p, q| p.norm().total_cmp(&q.norm()));
    roots.extend(
        real.chunks(2)
            .map(|p| (p[0], p.iter().map(|l| l.norm()).product::<f64>().sqrt())),
    );
    let mut modes: Vec<VehicleMode> = roots
        .into_iter()
        .map(|(l, omega)| {
            let x = eigenvector(&a, l);
            let share = energy_share(&x.rows(n, n).iter().copied().collect::<Vec<_>>(), &mass);
            VehicleMode {
                hz: omega / (2.0 * PI),
                damped_hz: if is_real(&l) { 0.0 } else { l.im / (2.0 * PI) },
                damping_ratio: if is_real(&l) { 1.0 } else { -l.re / l.norm() },
                mode: name(&share),
                energy_share: share,
            }
        })
        .collect();
    modes.sort_by(|p, q| p.hz.total_cmp(&q.hz));
    name_degenerate_pairs(&mut modes);
    modes
}

/// Relative frequency difference below which two modes are one degenerate pair.
const DEGENERATE: f64 = 1e-6;

/// The eigenvectors of a degenerate pair are any basis of its plane, so each alone can be dominated
/// by either bogie: both modes are named from the pair's summed energy, e.g. "front and rear bogie
/// pitch (degenerate pair)".
fn name_degenerate_pairs(modes: &mut [VehicleMode]) {
    for i in 1..modes.len() {
        let (a, b) = (&modes[i - 1], &modes[i]);
        if (b.hz - a.hz).abs() <= DEGENERATE * b.hz {
            let mut sum = [0.0; NDOF];
            for (d, s) in sum.iter_mut().enumerate() {
                *s = 0.5 * (a.energy_share[d] + b.energy_share[d]);
            }
            let n = format!("{} (degenerate pair)", pair_name(&sum));
            modes[i - 1].mode = n.clone();
            modes[i].mode = n;
        }
    }
}

/// [`name`] of a degenerate pair's summed share: a bogie motion shared by both bogies (each at
/// least a quarter of the largest share) names them both.
fn pair_name(share: &[f64; NDOF]) -> String {
    let d = (0..NDOF)
        .max_by(|&a, &b| share[a].total_cmp(&share[b]))
        .unwrap_or(0);
    let motion = match d {
        3 | 4 => Some(("bounce", 3)),
        5 | 6 => Some(("pitch", 5)),
        7 | 8 => Some(("roll", 7)),
        _ => None,
    };
    match motion {
        Some((m, first)) if share[first].min(share[first + 1]) >= 0.25 * share[d] => {
            format!("front and rear bogie {m}")
        }
        _ => name(share),
    }
}

/// Right eigenvector of `a` for eigenvalue `l` by two steps of shifted inverse iteration.
fn eigenvector(a: &DMatrix<f64>, l: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let shift = l + Complex::new(1e-9 * l.norm().max(1.0), 1e-9 * l.norm().max(1.0));
    let mut shifted: DMatrix<Complex<f64>> = a.map(|x| Complex::new(x, 0.0));
    for i in 0..n {
        shifted[(i, i)] -= shift;
    }
    let lu = shifted.lu();
    let mut x = DVector::from_fn(n, |i, _| Complex::new(1.0 + 0.1 * i as f64, 0.3));
    for _ in 0..3 {
        x = lu.solve(&x).unwrap_or(x);
        let norm = x.norm();
        x /= Complex::new(norm, 0.0);
    }
    x
}

fn energy_share(x: &[Complex<f64>], mass: &[f64]) -> [f64; NDOF] {
    let mut e = [0.0; NDOF];
    for d in 0..NDOF {
        e[d] = mass[d] * x[d].norm_sqr();
    }
    let total: f64 = e.iter().sum();
    e.map(|v| v / total)
}

/// Table 3.2 style name of the dominant motion. Wheelsets whose share of the same motion is at least a
/// quarter of the largest are listed together, e.g. "axle bounce (1, 2)".
fn name(share: &[f64; NDOF]) -> String {
    let d = (0..NDOF)
        .max_by(|&a, &b| share[a].total_cmp(&share[b]))
        .unwrap_or(0);
    let bogie = |b: usize| if b == 0 { "front" } else { "rear" };
    match d {
        dof::ZC => "car body bounce".into(),
        dof::THETA_C => "car body pitch".into(),
        dof::PHI_C => "car body roll".into(),
        3..=8 => {
            let (b, motion) = match d {
                3 | 4 => (d - 3, "bounce"),
                5 | 6 => (d - 5, "pitch"),
                _ => (d - 7, "roll"),
            };
            format!("{} bogie {motion}", bogie(b))
        }
        _ => {
            let (first, motion) = if d < dof::phi_w(0) {
                (dof::zw(0), "bounce")
            } else {
                (dof::phi_w(0), "roll")
            };
            let top = share[d];
            let axles: Vec<String> = (0..4)
                .filter(|w| share[first + w] >= 0.25 * top)
                .map(|w| (w + 1).to_string())
                .collect();
            format!("axle {motion} ({})", axles.join(", "))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coupled::contact::HERTZ_CONSTANT_N_M15;

    fn freight_consistent() -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let v = VehicleParams::freight();
        matrices(
            &v,
            linearised_stiffness(HERTZ_CONSTANT_N_M15, 103e3),
            MatrixSource::Consistent,
        )
    }

    /// Undamped: the state-space route against the symmetric generalised eigensolver on the same M, K.
    #[test]
    fn undamped_frequencies_match_the_symmetric_generalised_solver() {
        let (m, c, k) = freight_consistent();
        let modes = solve(&m, &(c * 0.0), &k);
        let mh = m.map_diagonal(|x| 1.0 / x.sqrt());
        let mh = DMatrix::from_diagonal(&mh);
        let mut w2: Vec<f64> = (&mh * &k * &mh)
            .symmetric_eigen()
            .eigenvalues
            .iter()
            .copied()
            .collect();
        w2.sort_by(f64::total_cmp);
        assert_eq!(modes.len(), NDOF);
        for (md, w2) in modes.iter().zip(w2) {
            let want = w2.sqrt() / (2.0 * PI);
            assert!((md.hz / want - 1.0).abs() < 1e-9, "{} vs {want}", md.hz);
            assert!((md.damped_hz / md.hz - 1.0).abs() < 1e-12);
        }
    }

    /// Damped: every eigenpair satisfies the quadratic eigenproblem to rounding.
    #[test]
    fn damped_eigenpairs_solve_the_quadratic_problem() {
        let (m, c, k) = freight_consistent();
        let n = NDOF;
        let minv = m.clone().try_inverse().unwrap();
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, 0), (n, n)).copy_from(&(-(&minv * &c)));
        a.view_mut((0, n), (n, n)).copy_from(&(-(&minv * &k)));
        a.view_mut((n, 0), (n, n)).fill_with_identity();
        let to_c = |x: &DMatrix<f64>| x.map(|v| Complex::new(v, 0.0));
        let (mc, cc, kc) = (to_c(&m), to_c(&c), to_c(&k));
        let eig = a.complex_eigenvalues();
        assert_eq!(eig.len(), 2 * n);
        for &l in eig.iter().filter(|l| l.im > 0.0) {
            let x = eigenvector(&a, l);
            let v = x.rows(n, n).into_owned();
            let r = (&mc * (l * l) + &cc * l + &kc) * &v;
            assert!(
                r.norm() < 1e-9 * k.norm() * v.norm(),
                "residual {} at {l}",
                r.norm()
            );
        }
    }

    /// Without contact springs the car floats: bounce, pitch and roll of the whole car and each bogie
    /// pitching with its wheelsets are zero-frequency modes.
    #[test]
    fn rigid_body_modes_appear_without_contact() {
        let v = VehicleParams::freight();
        let (m, c, k) = matrices(&v, 0.0, MatrixSource::Consistent);
        let modes = solve(&m, &(c * 0.0), &k);
        let zero = modes.iter().filter(|md| md.hz < 1e-3).count();
        assert_eq!(
            zero,
            5,
            "{:?}",
            modes.iter().map(|m| m.hz).collect::<Vec<_>>()
        );
    }

    #[test]
    fn names_follow_the_kinetic_energy() {
        let modes = vehicle_modes(
            &VehicleParams::freight(),
            103e3,
            HERTZ_CONSTANT_N_M15,
            MatrixSource::Consistent,
        )
        .unwrap();
        assert_eq!(modes[0].mode, "car body roll");
        assert!(modes.iter().any(|m| m.mode == "car body bounce"));
        assert!(modes.iter().any(|m| m.mode.starts_with("axle roll")));
        for m in &modes {
            assert!((m.energy_share.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn bad_input_is_refused() {
        assert!(vehicle_modes(
            &VehicleParams::freight(),
            -1.0,
            HERTZ_CONSTANT_N_M15,
            MatrixSource::Consistent
        )
        .is_err());
        let v = VehicleParams {
            car_mass_kg: f64::NAN,
            ..VehicleParams::freight()
        };
        assert!(vehicle_modes(&v, 103e3, HERTZ_CONSTANT_N_M15, MatrixSource::Consistent).is_err());
    }
}
