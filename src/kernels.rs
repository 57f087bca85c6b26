//! Dense mode-shape products of the right-hand side: rail displacement and velocity at the railpads
//! (`z = S q`) and the modal load of the pad forces (`f = Sᵀ F`). They dominate the cost of a step, so
//! each is written as an axpy over contiguous memory and compiled twice: portable, and with AVX2 + FMA
//! chosen at run time. The two differ only in floating-point rounding (FMA fuses the multiply-add).

/// Dispatches to the fastest available implementation.
#[derive(Debug, Clone, Copy)]
pub struct Kernels {
    fma: bool,
}

impl Default for Kernels {
    fn default() -> Self {
        #[cfg(target_arch = "x86_64")]
        let fma = std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
        #[cfg(not(target_arch = "x86_64"))]
        let fma = false;
        Self { fma }
    }
}

impl Kernels {
    /// Portable kernels only (for reproducibility checks).
    pub fn portable() -> Self {
        Self { fma: false }
    }

    /// `out_c = Σ_k st[k,·] x_c[k]` for the four mode vectors `x` (modes × points row-major `st`).
    pub fn gather4(&self, st: &[f64], n: usize, x: [&[f64]; 4], out: [&mut [f64]; 4]) {
        #[cfg(target_arch = "x86_64")]
        if self.fma {
            // SAFETY: the features were detected at construction.
            return unsafe { gather4_fma(st, n, x, out) };
        }
        gather4_generic::<false>(st, n, x, out)
    }

    /// `out_c[k] = Σ_i s[i,k] f_c[i]` for the two point-force vectors `f` (points × modes row-major `s`).
    pub fn scatter2(&self, s: &[f64], modes: usize, f: [&[f64]; 2], out: [&mut [f64]; 2]) {
        #[cfg(target_arch = "x86_64")]
        if self.fma {
            // SAFETY: the features were detected at construction.
            return unsafe { scatter2_fma(s, modes, f, out) };
        }
        scatter2_generic::<false>(s, modes, f, out)
    }
}

#[inline(always)]
fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA { a.mul_add(b, c) } else { a * b + c }
}

#[inline(always)]
fn gather4_generic<const FMA: bool>(st: &[f64], n: usize, x: [&[f64]; 4], out: [&mut [f64]; 4]) {
    let [o0, o1, o2, o3] = out;
    let (o0, o1, o2, o3) = (&mut o0[..n], &mut o1[..n], &mut o2[..n], &mut o3[..n]);
    o0.fill(0.0);
    o1.fill(0.0);
    o2.fill(0.0);
    o3.fill(0.0);
    for (k, row) in st.chunks_exact(n).enumerate() {
        let (a, b, c, d) = (x[0][k], x[1][k], x[2][k], x[3][k]);
        for i in 0..n {
            let s = row[i];
            o0[i] = madd::<FMA>(s, a, o0[i]);
            o1[i] = madd::<FMA>(s, b, o1[i]);
            o2[i] = madd::<FMA>(s, c, o2[i]);
            o3[i] = madd::<FMA>(s, d, o3[i]);
        }
    }
}

#[inline(always)]
fn scatter2_generic<const FMA: bool>(s: &[f64], modes: usize, f: [&[f64]; 2], out: [&mut [f64]; 2]) {
    let [o0, o1] = out;
    let (o0, o1) = (&mut o0[..modes], &mut o1[..modes]);
    o0.fill(0.0);
    o1.fill(0.0);
    for (i, row) in s.chunks_exact(modes).enumerate() {
        let (a, b) = (f[0][i], f[1][i]);
        for k in 0..modes {
            o0[k] = madd::<FMA>(row[k], a, o0[k]);
            o1[k] = madd::<FMA>(row[k], b, o1[k]);
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn gather4_fma(st: &[f64], n: usize, x: [&[f64]; 4], out: [&mut [f64]; 4]) {
    gather4_generic::<true>(st, n, x, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn scatter2_fma(s: &[f64], modes: usize, f: [&[f64]; 2], out: [&mut [f64]; 2]) {
    scatter2_generic::<true>(s, modes, f, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_paths_agree_with_a_naive_product() {
        let (modes, n) = (7, 5);
        let s: Vec<f64> = (0..n * modes).map(|i| ((i * 37 % 11) as f64 - 5.0) * 0.3).collect();
        let st: Vec<f64> = (0..modes * n).map(|j| s[(j % n) * modes + j / n]).collect();
        let x: Vec<Vec<f64>> = (0..4).map(|c| (0..modes).map(|k| (k + c) as f64 * 0.7 - 1.0).collect()).collect();
        let f: Vec<Vec<f64>> = (0..2).map(|c| (0..n).map(|i| (i * 3 + c) as f64 - 2.0).collect()).collect();
        for kern in [Kernels::portable(), Kernels::default()] {
            let mut o = vec![vec![9.0; n]; 4];
            let [a, b, c, d] = &mut o[..] else { unreachable!() };
            kern.gather4(&st, n, [&x[0], &x[1], &x[2], &x[3]], [a, b, c, d]);
            for ch in 0..4 {
                for i in 0..n {
                    let want: f64 = (0..modes).map(|k| s[i * modes + k] * x[ch][k]).sum();
                    assert!((o[ch][i] - want).abs() < 1e-12);
                }
            }
            let mut g = vec![vec![9.0; modes]; 2];
            let [a, b] = &mut g[..] else { unreachable!() };
            kern.scatter2(&s, modes, [&f[0], &f[1]], [a, b]);
            for ch in 0..2 {
                for k in 0..modes {
                    let want: f64 = (0..n).map(|i| s[i * modes + k] * f[ch][i]).sum();
                    assert!((g[ch][k] - want).abs() < 1e-12);
                }
            }
        }
    }
}
