//! Symmetric banded matrices and their inertia (Sylvester): the number of negative pivots of an LDLᵀ
//! factorisation equals the number of negative eigenvalues. Both track eigen-solvers count natural
//! frequencies below ω this way (Wittrick–Williams for the dynamic stiffness, Sturm for the finite
//! elements).

/// A symmetric matrix stored by its upper band: `a[i][d]` is entry (i, i + d), d ≤ `half_band`.
#[derive(Debug, Clone)]
pub struct SymBand {
    n: usize,
    half_band: usize,
    a: Vec<f64>,
}

impl SymBand {
    /// Zero matrix of order `n` with `half_band` super-diagonals.
    pub fn zeros(n: usize, half_band: usize) -> Self {
        Self {
            n,
            half_band,
            a: vec![0.0; n * (half_band + 1)],
        }
    }

    /// Order of the matrix.
    pub fn order(&self) -> usize {
        self.n
    }

    /// Adds `v` to entry (i, j) (and, by symmetry, (j, i)). Panics outside the band.
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (r, c) = if i <= j { (i, j) } else { (j, i) };
        assert!(
            c - r <= self.half_band,
            "entry ({i}, {j}) outside the half band {}",
            self.half_band
        );
        self.a[r * (self.half_band + 1) + (c - r)] += v;
    }

    /// Adds the symmetric element matrix `k` at the global indices `dofs` (`None` = constrained).
    pub fn add_element<const N: usize>(&mut self, dofs: [Option<usize>; N], k: &[[f64; N]; N]) {
        for (a, da) in dofs.iter().enumerate() {
            for (b, db) in dofs.iter().enumerate() {
                if let (Some(i), Some(j)) = (da, db) {
                    if i <= j {
                        self.add(
                            *i,
                            *j,
                            if i == j {
                                k[a][b]
                            } else {
                                0.5 * (k[a][b] + k[b][a])
                            },
                        );
                    }
                }
            }
        }
    }

    /// `self + s · other` (same shape).
    pub fn plus_scaled(&self, s: f64, other: &SymBand) -> SymBand {
        assert_eq!((self.n, self.half_band), (other.n, other.half_band));
        SymBand {
            n: self.n,
            half_band: self.half_band,
            a: self
                .a
                .iter()
                .zip(&other.a)
                .map(|(x, y)| x + s * y)
                .collect(),
        }
    }

    /// Number of negative eigenvalues, by LDLᵀ without pivoting. A zero pivot (the matrix singular to
    /// rounding) is nudged to a tiny positive value, which moves the count by at most the multiplicity
    /// of an eigenvalue at exactly zero.
    pub fn negative_eigenvalues(&self) -> usize {
        let (n, b, w) = (self.n, self.half_band, self.half_band + 1);
        let mut a = self.a.clone();
        let scale = a
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()))
            .max(f64::MIN_POSITIVE);
        let mut negative = 0;
        for k in 0..n {
            let mut d = a[k * w];
            if d.abs() < 1e-300 * scale {
                d = 1e-300 * scale;
            }
            if d < 0.0 {
                negative += 1;
            }
            let last = (k + b).min(n - 1);
            for i in k + 1..=last {
                let lik = a[k * w + (i - k)] / d;
                if lik == 0.0 {
                    continue;
                }
                for j in i..=last {
                    a[i * w + (j - i)] -= lik * a[k * w + (j - k)];
                }
            }
        }
        negative
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertia_counts_eigenvalues_below_a_shift() {
        // Tridiagonal (2, −1): eigenvalues 2 − 2 cos(kπ/(n+1)).
        let n = 12;
        let mut t = SymBand::zeros(n, 2);
        for i in 0..n {
            t.add(i, i, 2.0);
            if i + 1 < n {
                t.add(i, i + 1, -1.0);
            }
        }
        let mut id = SymBand::zeros(n, 2);
        for i in 0..n {
            id.add(i, i, 1.0);
        }
        let eig: Vec<f64> = (1..=n)
            .map(|k| 2.0 - 2.0 * (k as f64 * std::f64::consts::PI / (n as f64 + 1.0)).cos())
            .collect();
        for s in [0.05, 0.5, 1.0, 2.3, 3.9] {
            let want = eig.iter().filter(|&&e| e < s).count();
            assert_eq!(
                t.plus_scaled(-s, &id).negative_eigenvalues(),
                want,
                "shift {s}"
            );
        }
    }
}
