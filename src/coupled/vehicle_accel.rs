//! The vehicle equations solved for the accelerations (eq. 3.1–3.34), as SIMD-friendly columns.
use crate::vehicle::NDOF;

/// Vehicle coordinates padded to whole 4-lane SIMD vectors.
pub(super) const NDOF_PAD: usize = NDOF.div_ceil(4) * 4;

/// The vehicle equations solved for the accelerations, a = M⁻¹ (g − K x − C v − p), stored column by
/// column so the product runs as axpys over whole SIMD vectors.
#[derive(Debug, Clone)]
pub(super) struct VehicleAccel {
    /// Columns of −M⁻¹K (the first NDOF) and −M⁻¹C.
    pub(super) cols: [[f64; NDOF_PAD]; 2 * NDOF],
    /// M⁻¹ g.
    pub(super) gravity: [f64; NDOF_PAD],
    pub(super) inv_mass: [f64; NDOF],
}

impl VehicleAccel {
    pub(super) fn new(
        mass: &[f64; NDOF],
        k: &[[f64; NDOF]; NDOF],
        c: &[[f64; NDOF]; NDOF],
        gravity: &[f64; NDOF],
    ) -> Self {
        let mut cols = [[0.0; NDOF_PAD]; 2 * NDOF];
        let mut g = [0.0; NDOF_PAD];
        for r in 0..NDOF {
            for j in 0..NDOF {
                cols[j][r] = -k[r][j] / mass[r];
                cols[NDOF + j][r] = -c[r][j] / mass[r];
            }
            g[r] = gravity[r] / mass[r];
        }
        Self {
            cols,
            gravity: g,
            inv_mass: mass.map(|m| 1.0 / m),
        }
    }

    /// Accelerations for displacements `x`, velocities `v` and contact loads `p` (N, on the wheelset
    /// bounce and roll coordinates) into `out`.
    #[inline(always)]
    pub(super) fn eval(&self, x: &[f64], v: &[f64], p: &[f64; NDOF], out: &mut [f64]) {
        // Stiffness and damping terms in two sums, two independent chains of additions.
        let (mut acc_k, mut acc_c) = (self.gravity, [0.0; NDOF_PAD]);
        let (cols_k, cols_c) = self.cols.split_at(NDOF);
        for ((ck, cc), (&xs, &vs)) in cols_k
            .iter()
            .zip(cols_c)
            .zip(x[..NDOF].iter().zip(&v[..NDOF]))
        {
            for r in 0..NDOF_PAD {
                acc_k[r] += ck[r] * xs;
                acc_c[r] += cc[r] * vs;
            }
        }
        for r in 0..NDOF {
            out[r] = (acc_k[r] + acc_c[r]) - p[r] * self.inv_mass[r];
        }
    }
}
