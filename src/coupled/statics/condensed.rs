//! The Newton matrix with the sleepers condensed out.
use crate::vehicle::NDOF;
use nalgebra::{DMatrix, DVector};

/// The Newton matrix with the sleeper bounce/roll condensed out: they couple only to their own two
/// pads, so a 2×2 elimination per sleeper leaves a dense system in the vehicle coordinates, the pad
/// forces and the contact forces (225 unknowns at 100 sleepers instead of 425).
pub(super) struct Condensed {
    n: usize,
    /// Per sleeper: inverse of its 2×2 block, its coupling to its pad forces (sleeper rows) and the
    /// pads' coupling to it (pad rows).
    inv: Vec<[[f64; 2]; 2]>,
    to_pads: Vec<[[f64; 2]; 2]>,
    from_pads: Vec<[[f64; 2]; 2]>,
    lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
}

impl Condensed {
    pub(super) fn new(n: usize, jac: &DMatrix<f64>) -> Self {
        let len = jac.nrows();
        let red = len - 2 * n;
        // Reduced index: vehicle coordinates as they are, pad and contact forces shifted down by 2n.
        let full = |j: usize| if j < NDOF { j } else { j + 2 * n };
        let mut jr = DMatrix::from_fn(red, red, |i, j| jac[(full(i), full(j))]);
        let (s, f) = (
            |i: usize, c: usize| NDOF + c * n + i,
            |i: usize, r: usize| NDOF + 2 * n + r * n + i,
        );
        let mut inv = Vec::with_capacity(n);
        let mut to_pads = Vec::with_capacity(n);
        let mut from_pads = Vec::with_capacity(n);
        for i in 0..n {
            let a: [[f64; 2]; 2] =
                std::array::from_fn(|r| std::array::from_fn(|c| jac[(s(i, r), s(i, c))]));
            let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
            let ai = [
                [a[1][1] / det, -a[0][1] / det],
                [-a[1][0] / det, a[0][0] / det],
            ];
            let c: [[f64; 2]; 2] =
                std::array::from_fn(|r| std::array::from_fn(|k| jac[(s(i, r), f(i, k))]));
            let b: [[f64; 2]; 2] =
                std::array::from_fn(|r| std::array::from_fn(|k| jac[(f(i, r), s(i, k))]));
            let aic = mat2(ai, c);
            let corr = mat2(b, aic);
            for r in 0..2 {
                for k in 0..2 {
                    jr[(f(i, r) - 2 * n, f(i, k) - 2 * n)] -= corr[r][k];
                }
            }
            inv.push(ai);
            to_pads.push(c);
            from_pads.push(b);
        }
        Self {
            n,
            inv,
            to_pads,
            from_pads,
            lu: jr.lu(),
        }
    }

    /// `J⁻¹ r`, or `None` if the matrix is singular.
    pub(super) fn solve(&self, r: &[f64]) -> Option<Vec<f64>> {
        let n = self.n;
        let len = r.len();
        let (s, f) = (
            |i: usize, c: usize| NDOF + c * n + i,
            |i: usize, k: usize| NDOF + 2 * n + k * n + i,
        );
        let mut rhs = DVector::from_fn(len - 2 * n, |i, _| r[if i < NDOF { i } else { i + 2 * n }]);
        for i in 0..n {
            let rs = [r[s(i, 0)], r[s(i, 1)]];
            let t = [
                self.inv[i][0][0] * rs[0] + self.inv[i][0][1] * rs[1],
                self.inv[i][1][0] * rs[0] + self.inv[i][1][1] * rs[1],
            ];
            for k in 0..2 {
                rhs[f(i, k) - 2 * n] -=
                    self.from_pads[i][k][0] * t[0] + self.from_pads[i][k][1] * t[1];
            }
        }
        let xr = self.lu.solve(&rhs)?;
        let mut x = vec![0.0; len];
        for (i, v) in xr.iter().enumerate() {
            x[if i < NDOF { i } else { i + 2 * n }] = *v;
        }
        for i in 0..n {
            let xf = [x[f(i, 0)], x[f(i, 1)]];
            let c = &self.to_pads[i];
            let rs = [
                r[s(i, 0)] - c[0][0] * xf[0] - c[0][1] * xf[1],
                r[s(i, 1)] - c[1][0] * xf[0] - c[1][1] * xf[1],
            ];
            x[s(i, 0)] = self.inv[i][0][0] * rs[0] + self.inv[i][0][1] * rs[1];
            x[s(i, 1)] = self.inv[i][1][0] * rs[0] + self.inv[i][1][1] * rs[1];
        }
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

fn mat2(a: [[f64; 2]; 2], b: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
    std::array::from_fn(|r| std::array::from_fn(|c| a[r][0] * b[0][c] + a[r][1] * b[1][c]))
}
