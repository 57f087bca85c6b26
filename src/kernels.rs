//! Mode-shape products of the right-hand side: rail displacement and velocity at the railpads
//! (`z_i = Σ_k q_k sin(α_k x_i)`) and the modal load of the pad forces (`g_k = Σ_i sin(α_k x_i) F_i`).
//! They dominate the cost of a step, so two exact identities of the sine modes cut the work:
//!
//! - **Mirror symmetry.** If the pads are placed symmetrically about mid-span (x_i + x_{N−1−i} = L),
//!   sin(α_k (L − x)) = (−1)^{k+1} sin(α_k x): odd modes see the symmetric part of the field, even modes
//!   the antisymmetric part, so each product runs over half the pads (half the work).
//! - **Aliasing.** If the pads are uniform with a half-spacing offset (x_i = (i + ½) L/N, the thesis
//!   layout 0.3 + 0.6 i on 60 m), the sampled modes repeat: mode k and 2N − k coincide at the pads and
//!   k + 2N flips sign. Any number of modes folds onto N distinct columns, so 800 or 1600 modes cost
//!   little more than 100 at the pads.
//!
//! Both hold to rounding; without them the products fall back to the dense form. The inner loops are
//! compiled twice, portable and with AVX2 + FMA chosen at run time.

/// Sampled sine modes at the pads, folded by the identities above, with its work buffers.
#[derive(Debug, Clone)]
pub struct PadBasis {
    pads: usize,
    /// Distinct pad columns per mode row: half the pads (plus the middle one) when mirrored.
    cols: usize,
    mirrored: bool,
    /// Basis row and sign of every mode (sign 0 for a mode that vanishes at every pad).
    fold: Vec<(usize, f64)>,
    /// Basis rows, row-major rows × `cols`; row r is mode r of the folded set.
    rows: Vec<f64>,
    fma: bool,
    // Work buffers: folded mode vectors (4 × rows), half-pad fields (4 × 2 × cols), basis loads (2 × rows).
    folded: [Vec<f64>; 4],
    acc: [[Vec<f64>; 2]; 4],
    sums: [[Vec<f64>; 2]; 2],
    basis_load: [Vec<f64>; 2],
}

impl PadBasis {
    /// Basis for the modes with wavenumbers `alpha` (rad/m) at pads `x` (m) on a span of `length_m`.
    pub fn new(alpha: &[f64], x: &[f64], length_m: f64) -> Self {
        Self::with_kernels(alpha, x, length_m, fma_available())
    }

    /// As [`PadBasis::new`] with the portable kernels only (for reproducibility checks).
    pub fn portable(alpha: &[f64], x: &[f64], length_m: f64) -> Self {
        Self::with_kernels(alpha, x, length_m, false)
    }

    fn with_kernels(alpha: &[f64], x: &[f64], length_m: f64, fma: bool) -> Self {
        let n = x.len();
        let tol = 1e-9 * length_m;
        let mirrored = (0..n).all(|i| (x[i] + x[n - 1 - i] - length_m).abs() < tol);
        let uniform = n > 0 && (0..n).all(|i| (x[i] - (i as f64 + 0.5) * length_m / n as f64).abs() < tol);
        let sine_series = alpha.iter().enumerate().all(|(m, a)| (a * length_m / std::f64::consts::PI - (m + 1) as f64).abs() < 1e-9);
        let fold: Vec<(usize, f64)> = if uniform && sine_series {
            (1..=alpha.len()).map(|k| alias(k, n)).collect()
        } else {
            (0..alpha.len()).map(|m| (m, 1.0)).collect()
        };
        let nrows = fold.iter().map(|&(r, _)| r + 1).max().unwrap_or(0).min(alpha.len());
        let (mirrored, cols) = if mirrored && sine_series { (true, n.div_ceil(2)) } else { (false, n) };
        let mut rows = vec![0.0; nrows * cols];
        for r in 0..nrows {
            for c in 0..cols {
                rows[r * cols + c] = (alpha[r] * x[c]).sin();
            }
        }
        let v = |len| vec![0.0; len];
        Self {
            pads: n,
            cols,
            mirrored,
            fold,
            rows,
            fma,
            folded: std::array::from_fn(|_| v(nrows)),
            acc: std::array::from_fn(|_| [v(cols), v(cols)]),
            sums: std::array::from_fn(|_| [v(cols), v(cols)]),
            basis_load: [v(nrows), v(nrows)],
        }
    }

    /// Whether the AVX2 + FMA kernels are in use.
    pub fn fma(&self) -> bool {
        self.fma
    }

    /// Number of distinct mode rows the products run over.
    pub fn basis_rows(&self) -> usize {
        self.folded[0].len()
    }

    /// `out_c[i] = Σ_k sin(α_k x_i) x_c[k]` for four mode vectors (displacement and velocity of both rails).
    pub fn gather4(&mut self, x: [&[f64]; 4], out: [&mut [f64]; 4]) {
        for (f, xc) in self.folded.iter_mut().zip(x) {
            f.fill(0.0);
            for (&(r, sgn), &xk) in self.fold.iter().zip(xc) {
                f[r] += sgn * xk;
            }
        }
        let (cols, n) = (self.cols, self.pads);
        for (c, o) in out.into_iter().enumerate() {
            let [odd, even] = &mut self.acc[c];
            if !self.mirrored {
                axpy_rows(self.fma, &self.rows, cols, &self.folded[c], 0, 1, &mut o[..n]);
                continue;
            }
            // Rows with 0-based even index are the odd (mirror-symmetric) modes.
            axpy_rows(self.fma, &self.rows, cols, &self.folded[c], 0, 2, odd);
            axpy_rows(self.fma, &self.rows, cols, &self.folded[c], 1, 2, even);
            for i in 0..n / 2 {
                o[i] = odd[i] + even[i];
                o[n - 1 - i] = odd[i] - even[i];
            }
            if n % 2 == 1 {
                o[n / 2] = odd[n / 2];
            }
        }
    }

    /// `out_c[k] = Σ_i sin(α_k x_i) f_c[i]` for two pad-force vectors (left and right rail).
    pub fn scatter2(&mut self, f: [&[f64]; 2], out: [&mut [f64]; 2]) {
        let (cols, n) = (self.cols, self.pads);
        for c in 0..2 {
            let [sym, anti] = &mut self.sums[c];
            if self.mirrored {
                for i in 0..n / 2 {
                    sym[i] = f[c][i] + f[c][n - 1 - i];
                    anti[i] = f[c][i] - f[c][n - 1 - i];
                }
                if n % 2 == 1 {
                    sym[n / 2] = f[c][n / 2];
                    anti[n / 2] = 0.0;
                }
            } else {
                sym.copy_from_slice(&f[c][..n]);
                anti.copy_from_slice(&f[c][..n]);
            }
        }
        let [s0, s1] = &self.sums;
        let [b0, b1] = &mut self.basis_load;
        dot_rows(self.fma, &self.rows, cols, [&s0[0], &s1[0]], [&s0[1], &s1[1]], self.mirrored, [b0, b1]);
        for (o, b) in out.into_iter().zip(&self.basis_load) {
            for (ok, &(r, sgn)) in o.iter_mut().zip(&self.fold) {
                *ok = sgn * b[r];
            }
        }
    }
}

/// Basis row and sign of 1-based mode k sampled at x_i = (i + ½) L/N.
fn alias(k: usize, n: usize) -> (usize, f64) {
    let mut r = k % (4 * n);
    let mut sgn = 1.0;
    if r > 2 * n {
        r -= 2 * n;
        sgn = -1.0;
    }
    if r > n {
        r = 2 * n - r;
    }
    if r == 0 || r == 2 * n { (0, 0.0) } else { (r - 1, sgn) }
}

fn fma_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// `out = Σ_{r = first, first+step, …} coef[r] · rows[r]`, four rows at a time.
fn axpy_rows(fma: bool, rows: &[f64], cols: usize, coef: &[f64], first: usize, step: usize, out: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if fma {
        // SAFETY: the features were detected at construction.
        return unsafe { axpy_rows_fma(rows, cols, coef, first, step, out) };
    }
    let _ = fma;
    axpy_rows_generic::<false>(rows, cols, coef, first, step, out)
}

/// `out_c[r] = rows[r] · (r even ? sym_c : anti_c)` (or `sym_c` for every row when not mirrored).
fn dot_rows(fma: bool, rows: &[f64], cols: usize, sym: [&[f64]; 2], anti: [&[f64]; 2], mirrored: bool, out: [&mut Vec<f64>; 2]) {
    #[cfg(target_arch = "x86_64")]
    if fma {
        // SAFETY: the features were detected at construction.
        return unsafe { dot_rows_fma(rows, cols, sym, anti, mirrored, out) };
    }
    let _ = fma;
    dot_rows_generic::<false>(rows, cols, sym, anti, mirrored, out)
}

#[inline(always)]
fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA { a.mul_add(b, c) } else { a * b + c }
}

#[inline(always)]
fn axpy_rows_generic<const FMA: bool>(rows: &[f64], cols: usize, coef: &[f64], first: usize, step: usize, out: &mut [f64]) {
    let out = &mut out[..cols];
    out.fill(0.0);
    let mut r = first;
    let nrows = coef.len();
    while r + 3 * step < nrows {
        let (a, b, c, d) = (coef[r], coef[r + step], coef[r + 2 * step], coef[r + 3 * step]);
        let (ra, rb) = (&rows[r * cols..][..cols], &rows[(r + step) * cols..][..cols]);
        let (rc, rd) = (&rows[(r + 2 * step) * cols..][..cols], &rows[(r + 3 * step) * cols..][..cols]);
        for i in 0..cols {
            out[i] = madd::<FMA>(rd[i], d, madd::<FMA>(rc[i], c, madd::<FMA>(rb[i], b, madd::<FMA>(ra[i], a, out[i]))));
        }
        r += 4 * step;
    }
    while r < nrows {
        let (a, ra) = (coef[r], &rows[r * cols..][..cols]);
        for i in 0..cols {
            out[i] = madd::<FMA>(ra[i], a, out[i]);
        }
        r += step;
    }
}

#[inline(always)]
fn dot_rows_generic<const FMA: bool>(
    rows: &[f64],
    cols: usize,
    sym: [&[f64]; 2],
    anti: [&[f64]; 2],
    mirrored: bool,
    out: [&mut Vec<f64>; 2],
) {
    const LANES: usize = 4;
    let [o0, o1] = out;
    let main = cols - cols % LANES;
    for (r, row) in rows.chunks_exact(cols).enumerate() {
        let [u0, u1] = if mirrored && r % 2 == 1 { anti } else { sym };
        let (u0, u1) = (&u0[..cols], &u1[..cols]);
        let (mut l0, mut l1) = ([0.0; LANES], [0.0; LANES]);
        for ((a, b), c) in row[..main].chunks_exact(LANES).zip(u0[..main].chunks_exact(LANES)).zip(u1[..main].chunks_exact(LANES)) {
            for j in 0..LANES {
                l0[j] = madd::<FMA>(a[j], b[j], l0[j]);
                l1[j] = madd::<FMA>(a[j], c[j], l1[j]);
            }
        }
        let (mut t0, mut t1) = ((l0[0] + l0[1]) + (l0[2] + l0[3]), (l1[0] + l1[1]) + (l1[2] + l1[3]));
        for i in main..cols {
            t0 = madd::<FMA>(row[i], u0[i], t0);
            t1 = madd::<FMA>(row[i], u1[i], t1);
        }
        o0[r] = t0;
        o1[r] = t1;
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn axpy_rows_fma(rows: &[f64], cols: usize, coef: &[f64], first: usize, step: usize, out: &mut [f64]) {
    axpy_rows_generic::<true>(rows, cols, coef, first, step, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn dot_rows_fma(rows: &[f64], cols: usize, sym: [&[f64]; 2], anti: [&[f64]; 2], mirrored: bool, out: [&mut Vec<f64>; 2]) {
    dot_rows_generic::<true>(rows, cols, sym, anti, mirrored, out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Every layout (uniform thesis layout, mirrored only, irregular; odd and even pad counts; fewer and
    /// more modes than pads) against the naive dense products.
    #[test]
    fn folded_products_equal_the_dense_ones() {
        let l = 6.0;
        let layouts: Vec<Vec<f64>> = vec![
            (0..10).map(|i| (i as f64 + 0.5) * l / 10.0).collect(),
            (0..9).map(|i| (i as f64 + 0.5) * l / 9.0).collect(),
            vec![0.4, 1.0, 2.5, 3.5, 5.0, 5.6],
            vec![0.3, 1.1, 2.0, 4.4, 5.9],
        ];
        for x in &layouts {
            for modes in [7, 10, 23, 41] {
                let alpha: Vec<f64> = (1..=modes).map(|k| k as f64 * PI / l).collect();
                let q: Vec<Vec<f64>> = (0..4).map(|c| (0..modes).map(|k| ((k * 7 + c * 3) % 11) as f64 - 5.0).collect()).collect();
                let f: Vec<Vec<f64>> = (0..2).map(|c| (0..x.len()).map(|i| ((i * 5 + c) % 7) as f64 - 3.0).collect()).collect();
                for mut b in [PadBasis::portable(&alpha, x, l), PadBasis::new(&alpha, x, l)] {
                    let mut z = vec![vec![9.0; x.len()]; 4];
                    let [z0, z1, z2, z3] = &mut z[..] else { unreachable!() };
                    b.gather4([&q[0], &q[1], &q[2], &q[3]], [z0, z1, z2, z3]);
                    for c in 0..4 {
                        for (i, xi) in x.iter().enumerate() {
                            let want: f64 = (0..modes).map(|k| (alpha[k] * xi).sin() * q[c][k]).sum();
                            assert!((z[c][i] - want).abs() < 1e-11, "gather {c} {i}: {} vs {want}", z[c][i]);
                        }
                    }
                    let mut g = vec![vec![9.0; modes]; 2];
                    let [g0, g1] = &mut g[..] else { unreachable!() };
                    b.scatter2([&f[0], &f[1]], [g0, g1]);
                    for c in 0..2 {
                        for k in 0..modes {
                            let want: f64 = x.iter().zip(&f[c]).map(|(xi, fi)| (alpha[k] * xi).sin() * fi).sum();
                            assert!((g[c][k] - want).abs() < 1e-11, "scatter {c} {k}: {} vs {want}", g[c][k]);
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn thesis_layout_folds_800_modes_onto_100_rows() {
        let alpha: Vec<f64> = (1..=800).map(|k| k as f64 * PI / 60.0).collect();
        let x: Vec<f64> = (0..100).map(|i| 0.3 + 0.6 * i as f64).collect();
        let b = PadBasis::new(&alpha, &x, 60.0);
        assert_eq!(b.basis_rows(), 100);
        assert!(b.mirrored);
        assert_eq!(b.cols, 50);
    }
}
