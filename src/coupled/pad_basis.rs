//! Mode-shape products of the right-hand side: rail displacement and velocity at the railpads
//! (`z_i = Σ_k q_k sin(α_k x_i)`) and the modal load of the pad forces (`g_k = Σ_i sin(α_k x_i) F_i`).
//! They dominate the cost of a step, so exact identities of the sine modes cut the work:
//!
//! - **Mirror symmetry.** If the pads are placed symmetrically about mid-span (x_i + x_{N−1−i} = L),
//!   sin(α_k (L − x)) = (−1)^{k+1} sin(α_k x): odd modes see the symmetric part of the field, even modes
//!   the antisymmetric part, so each product runs over half the pads (half the work).
//! - **Second mirror.** If the pads of each half are symmetric about its middle too (x_c + x_{N/2−1−c}
//!   = L/2, as for uniform pads), the even modes split the same way about L/4: sin(α_k (L/2 − x)) =
//!   (−1)^{k/2+1} sin(α_k x), so modes k ≡ 2 and k ≡ 0 (mod 4) each run over a quarter of the pads.
//!   The products then cost 3/8 of the dense ones instead of 1/2 (the odd modes do not split again).
//! - **Aliasing.** If the pads are uniform with a half-spacing offset (x_i = (i + ½) L/N, the thesis
//!   layout 0.3 + 0.6 i on 60 m), the sampled modes repeat: mode k and 2N − k coincide at the pads and
//!   k + 2N flips sign. Any number of modes folds onto N distinct columns, so 800 or 1600 modes cost
//!   little more than 100 at the pads. The sampled basis is then sin(π m / 2N) for the integer
//!   m = k (2i + 1), evaluated from m reduced mod 4N: the argument stays below 2π, so every entry is
//!   within about an ulp (α_k x_i loses digits as k grows), and the square blocks of the odd modes and
//!   of the modes k ≡ 2 (mod 4) come out exactly symmetric, so each is stored once for both products
//!   (the odd modes' not at all where the transform below takes them).
//!
//! - **Fast sine transform.** For uniform pads at the second level, with at least one mode per pad,
//!   the odd modes' block is the sine transform of type IV of the N/2 mirror-half pads (`Dst4` in
//!   `numerics::sine_transform`):
//!   where N/4 has no prime factor above 5 (the thesis' 100 pads: a 25-point FFT) it runs in
//!   O(N log N) instead of the dense N²/4, and the block holds no matrix.
//!
//! All hold to rounding; without them the products fall back to the dense form. The dense loops are
//! compiled three times, portable, AVX2 + FMA and AVX-512, the transform twice (portable, AVX2 + FMA),
//! chosen at run time.

use crate::numerics::aligned::Buffer;
use crate::numerics::simd::{lanes_at, Simd};
use crate::numerics::sine_transform::Dst4;

/// Sampled sine modes at the pads, split by the identities above, with its work buffers.
#[derive(Debug, Clone)]
pub struct PadBasis {
    pads: usize,
    /// Mirror levels used: 0 (dense), 1 (about mid-span), 2 (the even modes about L/4 and 3L/4 too).
    levels: usize,
    /// Runs of modes on consecutive basis rows (the fold and unfold run over them).
    runs: Vec<Run>,
    /// Whether `row_of` is the identity (no more modes than rows): gather reads the modes directly.
    identity: bool,
    /// One block per mode class of the mirror levels: all rows; odd and even modes; or odd modes,
    /// modes ≡ 2 and modes ≡ 0 (mod 4).
    blocks: Vec<Block>,
    kernels: Simd,
    // Work buffers: folded mode vectors (4 × rows); block fields (4 × blocks × padded cols); the even
    // modes' half-span field at level 2 (4 × N/2); split pad forces (2 × blocks × cols) and the
    // half-span antisymmetric forces at level 2 (2 × N/2); block loads (2 × slots).
    folded: [Buffer; 4],
    field: [Vec<Buffer>; 4],
    half: [Buffer; 4],
    sums: [Vec<Buffer>; 2],
    half_anti: [Buffer; 2],
    block_load: [Buffer; 2],
    /// Row-ordered loads (2 × rows).
    row_load: [Buffer; 2],
}

/// The basis rows of one mode class: rows `first_row + j · row_step`, over the block's pads; stored
/// both ways so both products run as row-axpys (once when it is symmetric), or not at all when a
/// transform takes the block.
#[derive(Debug, Clone)]
struct Block {
    first_row: usize,
    row_step: usize,
    /// First slot of the block in the load buffer.
    offset: usize,
    rows: usize,
    cols: usize,
    /// rows × `padded(cols)`, in [`Panels`] (empty with a transform).
    mat: Buffer,
    /// cols × `padded(rows)` (the transpose), in [`Panels`]; `None` when it equals `mat` or with a
    /// transform.
    tmat: Option<Buffer>,
    /// The block as a fast sine transform instead of `mat` (symmetric, so for both products).
    transform: Option<Dst4>,
}

/// Padded length: a multiple of a panel (8 lanes), so the 8-lane kernels need no 4-lane remainder.
fn padded(n: usize) -> usize {
    n.div_ceil(PANEL) * PANEL
}

const LANES: usize = 4;

impl PadBasis {
    /// Basis for the modes with wavenumbers `alpha` (rad/m) at pads `x` (m) on a span of `length_m`.
    pub fn new(alpha: &[f64], x: &[f64], length_m: f64) -> Self {
        Self::with_kernels(alpha, x, length_m, Simd::detect())
    }

    /// As [`PadBasis::new`] with the portable kernels only (for reproducibility checks).
    pub fn portable(alpha: &[f64], x: &[f64], length_m: f64) -> Self {
        Self::with_kernels(alpha, x, length_m, Simd::Portable)
    }

    fn with_kernels(alpha: &[f64], x: &[f64], length_m: f64, kernels: Simd) -> Self {
        let n = x.len();
        let tol = 1e-9 * length_m;
        let mirror = |m: usize, span: f64| (0..m).all(|i| (x[i] + x[m - 1 - i] - span).abs() < tol);
        let uniform =
            n > 0 && (0..n).all(|i| (x[i] - (i as f64 + 0.5) * length_m / n as f64).abs() < tol);
        let sine_series = alpha
            .iter()
            .enumerate()
            .all(|(m, a)| (a * length_m / std::f64::consts::PI - (m + 1) as f64).abs() < 1e-9);
        let row_of: Vec<(usize, f64)> = if uniform && sine_series {
            (1..=alpha.len()).map(|k| alias(k, n)).collect()
        } else {
            (0..alpha.len()).map(|m| (m, 1.0)).collect()
        };
        let nrows = row_of
            .iter()
            .map(|&(r, _)| r + 1)
            .max()
            .unwrap_or(0)
            .min(alpha.len());
        let levels = match (sine_series && mirror(n, length_m), n.is_multiple_of(2)) {
            (false, _) => 0,
            (true, true) if mirror(n / 2, 0.5 * length_m) => 2,
            (true, _) => 1,
        };
        // Mode classes (first basis row, row step, pads spanned) of each level.
        let classes: &[(usize, usize, usize)] = match levels {
            0 => &[(0, 1, n)],
            1 => &[(0, 2, n.div_ceil(2)), (1, 2, n.div_ceil(2))],
            _ => &[(0, 2, n / 2), (1, 4, n.div_ceil(4)), (3, 4, n.div_ceil(4))],
        };
        let sample = |r: usize, c: usize| {
            if uniform && sine_series {
                let m = ((r + 1) * (2 * c + 1)) % (4 * n);
                (std::f64::consts::PI * m as f64 / (2 * n) as f64).sin()
            } else {
                (alpha[r] * x[c]).sin()
            }
        };
        // The odd modes over the mirror half at level 2: sin(π (2j+1)(2c+1) / 2N), a DST-IV of N/2.
        let mut odd_transform = (uniform && sine_series && levels == 2 && nrows == n)
            .then(|| Dst4::new(n / 2))
            .flatten();
        let mut blocks: Vec<Block> = Vec::new();
        let mut offset = 0;
        for &(first_row, row_step, cols) in classes {
            let rows = nrows.saturating_sub(first_row).div_ceil(row_step);
            let (cols_pad, rows_pad) = (padded(cols), padded(rows));
            // The first class is the odd modes.
            let transform = odd_transform.take();
            let (mut mat, mut tmat) = (Buffer::default(), None);
            if transform.is_none() {
                let (mut m, mut t) = (vec![0.0; rows * cols_pad], vec![0.0; cols * rows_pad]);
                for j in 0..rows {
                    for c in 0..cols {
                        let s = sample(first_row + j * row_step, c);
                        m[j * cols_pad + c] = s;
                        t[c * rows_pad + j] = s;
                    }
                }
                let symmetric = rows == cols && m == t;
                mat = Panels::layout(&m, rows, cols_pad);
                tmat = (!symmetric).then(|| Panels::layout(&t, cols, rows_pad));
            }
            blocks.push(Block {
                first_row,
                row_step,
                offset,
                rows,
                cols,
                mat,
                tmat,
                transform,
            });
            offset += rows_pad;
        }
        let identity = row_of
            .iter()
            .enumerate()
            .all(|(m, &(r, sgn))| r == m && sgn == 1.0);
        let v = Buffer::zeros;
        let per_block = |len: fn(&Block) -> usize| blocks.iter().map(|b| v(len(b))).collect();
        Self {
            pads: n,
            levels,
            runs: runs(&row_of),
            identity,
            kernels,
            folded: std::array::from_fn(|_| v(nrows)),
            field: std::array::from_fn(|_| per_block(|b| padded(b.cols))),
            half: std::array::from_fn(|_| v(n / 2)),
            sums: std::array::from_fn(|_| per_block(|b| b.cols)),
            half_anti: [v(n / 2), v(n / 2)],
            block_load: [v(offset), v(offset)],
            row_load: [v(nrows), v(nrows)],
            blocks,
        }
    }

    /// Which build of the kernels is in use.
    pub fn kernels(&self) -> Simd {
        self.kernels
    }

    /// Number of distinct mode rows the products run over.
    pub fn basis_rows(&self) -> usize {
        self.blocks.iter().map(|b| b.rows).sum()
    }

    /// `out_c[i] = Σ_k sin(α_k x_i) x_c[k]` for V = 2 or 4 mode vectors (displacement and velocity of
    /// both rails, or the velocities only).
    /// Compiled per SIMD build like the kernels (the folds and mirror joins vectorise too), and kept
    /// out of the right-hand side: inlined there, the right-hand side's code grew past what the
    /// CPU's decoded-instruction cache holds, and a thesis step took 2 % longer.
    pub fn gather<const V: usize>(&mut self, x: [&[f64]; V], out: [&mut [f64]; V]) {
        // SAFETY: the features were detected at construction.
        #[cfg(target_arch = "x86_64")]
        match self.kernels {
            Simd::Avx512 => return unsafe { self.gather_avx512(x, out) },
            Simd::Fma => return unsafe { self.gather_fma(x, out) },
            Simd::Portable => {}
        }
        self.gather_inline(x, out)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn gather_fma<const V: usize>(&mut self, x: [&[f64]; V], out: [&mut [f64]; V]) {
        self.gather_inline(x, out)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx2,fma")]
    unsafe fn gather_avx512<const V: usize>(&mut self, x: [&[f64]; V], out: [&mut [f64]; V]) {
        self.gather_inline(x, out)
    }

    #[inline(always)]
    fn gather_inline<const V: usize>(&mut self, x: [&[f64]; V], out: [&mut [f64]; V]) {
        if !self.identity {
            for (f, xc) in self.folded.iter_mut().zip(x) {
                f.fill(0.0);
                for run in &self.runs {
                    let src = &xc[run.first_mode..run.first_mode + run.len];
                    let sgn = run.sign;
                    if run.descending {
                        let rows = &mut f[run.first_row + 1 - run.len..=run.first_row];
                        for (fr, &xk) in rows.iter_mut().rev().zip(src) {
                            *fr += sgn * xk;
                        }
                    } else {
                        let rows = &mut f[run.first_row..run.first_row + run.len];
                        for (fr, &xk) in rows.iter_mut().zip(src) {
                            *fr += sgn * xk;
                        }
                    }
                }
            }
        }
        for (b, blk) in self.blocks.iter_mut().enumerate() {
            let src: [&[f64]; V] = if self.identity {
                x
            } else {
                std::array::from_fn(|c| &self.folded[c][..])
            };
            // A block beyond the last mode has no rows (its field stays zero).
            let coef = src.map(|s| &s[blk.first_row.min(s.len())..]);
            let mut fields = self.field.iter_mut();
            let out: [&mut [f64]; V] =
                std::array::from_fn(|_| &mut fields.next().expect("V ≤ 4")[b][..]);
            if let Some(t) = &mut blk.transform {
                t.apply(self.kernels, coef, blk.row_step, out, 1);
                continue;
            }
            axpy_multi::<V>(self.kernels, &blk.mat, blk.rows, coef, blk.row_step, out);
        }
        let n = self.pads;
        for ((o, field), half) in out.into_iter().zip(&self.field).zip(&mut self.half) {
            match self.levels {
                0 => o[..n].copy_from_slice(&field[0][..n]),
                1 => mirror_join(&field[0], &field[1], &mut o[..n]),
                _ if quarters(n) => quarter_join(&field[0], &field[1], &field[2], &mut o[..n]),
                _ => {
                    mirror_join(&field[1], &field[2], half);
                    mirror_join(&field[0], half, &mut o[..n]);
                }
            }
        }
    }

    /// `out_c[k] = Σ_i sin(α_k x_i) f_c[i]` for two pad-force vectors (left and right rail).
    pub fn scatter2(&mut self, f: [&[f64]; 2], out: [&mut [f64]; 2]) {
        // SAFETY: the features were detected at construction.
        #[cfg(target_arch = "x86_64")]
        match self.kernels {
            Simd::Avx512 => return unsafe { self.scatter2_avx512(f, out) },
            Simd::Fma => return unsafe { self.scatter2_fma(f, out) },
            Simd::Portable => {}
        }
        self.scatter2_inline(f, out)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn scatter2_fma(&mut self, f: [&[f64]; 2], out: [&mut [f64]; 2]) {
        self.scatter2_inline(f, out)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx2,fma")]
    unsafe fn scatter2_avx512(&mut self, f: [&[f64]; 2], out: [&mut [f64]; 2]) {
        self.scatter2_inline(f, out)
    }

    #[inline(always)]
    fn scatter2_inline(&mut self, f: [&[f64]; 2], out: [&mut [f64]; 2]) {
        let n = self.pads;
        for ((f, sums), half_anti) in f.into_iter().zip(&mut self.sums).zip(&mut self.half_anti) {
            match (self.levels, &mut sums[..]) {
                (0, [all]) => all.copy_from_slice(&f[..n]),
                (1, [sym, anti]) => mirror_split(&f[..n], sym, anti),
                (_, [sym, sym2, anti2]) if quarters(n) => quarter_split(&f[..n], sym, sym2, anti2),
                (_, [sym, sym2, anti2]) => {
                    mirror_split(&f[..n], sym, half_anti);
                    mirror_split(half_anti, sym2, anti2);
                }
                _ => unreachable!("one sum per block"),
            }
        }
        // The loads in row order: the modes themselves when `identity`, else the rows to unfold.
        let [r0, r1] = &mut self.row_load;
        let (mut rows, unfold): ([&mut [f64]; 2], _) = match self.identity {
            true => (out, None),
            false => ([r0, r1], Some(out)),
        };
        for (b, blk) in self.blocks.iter_mut().enumerate() {
            let [s0, s1] = &self.sums;
            let [l0, l1] = &mut self.block_load;
            let range = blk.offset..blk.offset + padded(blk.rows);
            if let Some(t) = &mut blk.transform {
                // Straight into its rows, `row_step` apart.
                let [o0, o1] = &mut rows;
                let out = [&mut o0[blk.first_row..], &mut o1[blk.first_row..]];
                t.apply(self.kernels, [&s0[b], &s1[b]], 1, out, blk.row_step);
                continue;
            }
            axpy_multi::<2>(
                self.kernels,
                blk.tmat.as_ref().unwrap_or(&blk.mat),
                blk.cols,
                [&s0[b], &s1[b]],
                1,
                [&mut l0[range.clone()], &mut l1[range]],
            );
        }
        for (rows, load) in rows.iter_mut().zip(&self.block_load) {
            interleave(&self.blocks, load, rows);
        }
        let Some(out) = unfold else {
            return;
        };
        for (o, rows) in out.into_iter().zip(&self.row_load) {
            o.fill(0.0); // modes that vanish at every pad
            for run in &self.runs {
                let dst = &mut o[run.first_mode..run.first_mode + run.len];
                let sgn = run.sign;
                if run.descending {
                    let src = &rows[run.first_row + 1 - run.len..=run.first_row];
                    for (ok, &l) in dst.iter_mut().zip(src.iter().rev()) {
                        *ok = sgn * l;
                    }
                } else {
                    let src = &rows[run.first_row..run.first_row + run.len];
                    for (ok, &l) in dst.iter_mut().zip(src) {
                        *ok = sgn * l;
                    }
                }
            }
        }
    }
}

/// Block loads into basis-row order: basis row `first_row + j · row_step` is row j of its block
/// (the blocks of a transform wrote their rows themselves). The level-2 classes (rows 4j and 4j + 2
/// from the odd modes, 4j + 1 and 4j + 3 from the others) are written four rows at a time, the
/// rows past the last whole four by class.
#[inline(always)]
fn interleave(blocks: &[Block], load: &[f64], rows: &mut [f64]) {
    let mut done = 0;
    if let [odd, two, four] = blocks {
        if [
            (odd.first_row, odd.row_step),
            (two.first_row, two.row_step),
            (four.first_row, four.row_step),
        ] == [(0, 2), (1, 4), (3, 4)]
        {
            let whole = (odd.rows / 2)
                .min(two.rows)
                .min(four.rows)
                .min(rows.len() / 4);
            let (t, f) = (&load[two.offset..][..whole], &load[four.offset..][..whole]);
            let quads = rows[..4 * whole].chunks_exact_mut(4).enumerate();
            if odd.transform.is_some() {
                for (j, r) in quads {
                    (r[1], r[3]) = (t[j], f[j]);
                }
            } else {
                let o = &load[odd.offset..][..2 * whole];
                for (j, r) in quads {
                    r.copy_from_slice(&[o[2 * j], t[j], o[2 * j + 1], f[j]]);
                }
            }
            done = 4 * whole;
        }
    }
    for blk in blocks
        .iter()
        .filter(|b| b.rows > 0 && b.transform.is_none())
    {
        // First row of the block at or past `done`.
        let j0 = done.saturating_sub(blk.first_row).div_ceil(blk.row_step);
        let src = &load[blk.offset..][..blk.rows];
        for (j, &l) in src.iter().enumerate().skip(j0) {
            rows[blk.first_row + j * blk.row_step] = l;
        }
    }
}

/// SIMD width of the mirror loops: each runs over whole chunks, the last one overlapping the one
/// before (it recomputes the same values), so no element is left to a scalar remainder.
const CHUNK: usize = 8;

/// Chunk starts 0, 8, … with the last at `h − CHUNK` (h ≥ CHUNK).
fn chunk_starts(h: usize) -> impl Iterator<Item = usize> {
    (0..h.div_ceil(CHUNK)).map(move |c| (c * CHUNK).min(h - CHUNK))
}

/// The field over `out.len()` mirrored pads from its symmetric and antisymmetric parts over the
/// first half: `out[i] = sym[i] + anti[i]`, `out[n−1−i] = sym[i] − anti[i]` (the middle pad of an odd
/// count sees the symmetric part only).
#[inline(always)]
fn mirror_join(sym: &[f64], anti: &[f64], out: &mut [f64]) {
    let h = out.len() / 2;
    let mid = out.len() % 2 == 1;
    let (lo, hi) = out.split_at_mut(h);
    let (m, hi) = hi.split_at_mut(usize::from(mid));
    if h >= CHUNK {
        for s in chunk_starts(h) {
            let (a, b) = (&sym[s..s + CHUNK], &anti[s..s + CHUNK]);
            let (l, r) = (&mut lo[s..s + CHUNK], &mut hi[h - s - CHUNK..h - s]);
            // Reversed as a whole array: reversed indices element by element compiled to scalar code.
            let sum: [f64; CHUNK] = std::array::from_fn(|j| a[j] + b[j]);
            let mut dif: [f64; CHUNK] = std::array::from_fn(|j| a[j] - b[j]);
            dif.reverse();
            l.copy_from_slice(&sum);
            r.copy_from_slice(&dif);
        }
    } else {
        for i in 0..h {
            lo[i] = sym[i] + anti[i];
            hi[h - 1 - i] = sym[i] - anti[i];
        }
    }
    if let Some(m) = m.first_mut() {
        *m = sym[h];
    }
}

/// Lanes per pass of [`quarter_join`] and [`quarter_split`].
const QUARTER_LANES: usize = 4;

/// Whether the second level's joins and splits run fused for `n` pads: 4q pads with q ≥ 4 (fewer
/// take the two mirror passes, which add the same terms).
fn quarters(n: usize) -> bool {
    n.is_multiple_of(4) && n / 4 >= QUARTER_LANES
}

/// Both mirror joins of the second level at once, for 4q pads ([`quarters`]): with a = two + four
/// and b = two − four (the half-span field, a at pad i and b at 2q − 1 − i), the pads i, n − 1 − i,
/// 2q − 1 − i and 2q + i for each i < q, in one pass (the same additions as the two joins; the
/// half-span field stays in registers).
#[inline(always)]
fn quarter_join(odd: &[f64], two: &[f64], four: &[f64], out: &mut [f64]) {
    const L: usize = QUARTER_LANES;
    let n = out.len();
    let q = n / 4;
    assert!(quarters(n));
    let (lo, hi) = out.split_at_mut(2 * q);
    let (odd, two, four) = (&odd[..2 * q], &two[..q], &four[..q]);
    for c in 0..q.div_ceil(L) {
        let i = (c * L).min(q - L);
        let (t, f, o) = (&two[i..i + L], &four[i..i + L], &odd[i..i + L]);
        let mut o_back = [0.0; L];
        o_back.copy_from_slice(&odd[2 * q - i - L..2 * q - i]);
        o_back.reverse(); // odd[2q − 1 − i − j]
        let a: [f64; L] = std::array::from_fn(|j| t[j] + f[j]);
        let b: [f64; L] = std::array::from_fn(|j| t[j] - f[j]);
        let front: [f64; L] = std::array::from_fn(|j| o[j] + a[j]);
        let mut back: [f64; L] = std::array::from_fn(|j| o[j] - a[j]);
        let mut mid_lo: [f64; L] = std::array::from_fn(|j| o_back[j] + b[j]);
        let mid_hi: [f64; L] = std::array::from_fn(|j| o_back[j] - b[j]);
        back.reverse();
        mid_lo.reverse();
        lo[i..i + L].copy_from_slice(&front);
        lo[2 * q - i - L..2 * q - i].copy_from_slice(&mid_lo);
        hi[i..i + L].copy_from_slice(&mid_hi);
        hi[2 * q - i - L..2 * q - i].copy_from_slice(&back);
    }
}

/// The inverse of [`quarter_join`]: both mirror splits of the second level at once, for 4q pads
/// (`sym` over 2q, `sym2` and `anti2` over q; the same additions as the two splits).
#[inline(always)]
fn quarter_split(f: &[f64], sym: &mut [f64], sym2: &mut [f64], anti2: &mut [f64]) {
    const L: usize = QUARTER_LANES;
    let n = f.len();
    let q = n / 4;
    assert!(quarters(n));
    let (lo, hi) = f.split_at(2 * q);
    let (sym, sym2, anti2) = (&mut sym[..2 * q], &mut sym2[..q], &mut anti2[..q]);
    for c in 0..q.div_ceil(L) {
        let i = (c * L).min(q - L);
        // Pads i + j, n − 1 − i − j, 2q − 1 − i − j and 2q + i + j.
        let x0 = &lo[i..i + L];
        let x3 = &hi[i..i + L];
        let (mut x1, mut x2) = ([0.0; L], [0.0; L]);
        x1.copy_from_slice(&hi[2 * q - i - L..2 * q - i]);
        x2.copy_from_slice(&lo[2 * q - i - L..2 * q - i]);
        x1.reverse();
        x2.reverse();
        let s_front: [f64; L] = std::array::from_fn(|j| x0[j] + x1[j]);
        let a_front: [f64; L] = std::array::from_fn(|j| x0[j] - x1[j]);
        let mut s_back: [f64; L] = std::array::from_fn(|j| x2[j] + x3[j]);
        let a_back: [f64; L] = std::array::from_fn(|j| x2[j] - x3[j]);
        let s2: [f64; L] = std::array::from_fn(|j| a_front[j] + a_back[j]);
        let a2: [f64; L] = std::array::from_fn(|j| a_front[j] - a_back[j]);
        s_back.reverse();
        sym[i..i + L].copy_from_slice(&s_front);
        sym[2 * q - i - L..2 * q - i].copy_from_slice(&s_back);
        sym2[i..i + L].copy_from_slice(&s2);
        anti2[i..i + L].copy_from_slice(&a2);
    }
}

/// The inverse of [`mirror_join`]: `sym[i] = f[i] + f[n−1−i]`, `anti[i] = f[i] − f[n−1−i]` over the
/// first half (the middle of an odd count goes to `sym` only).
#[inline(always)]
fn mirror_split(f: &[f64], sym: &mut [f64], anti: &mut [f64]) {
    let h = f.len() / 2;
    let (lo, hi) = f.split_at(h);
    let (m, hi) = hi.split_at(f.len() % 2);
    if h >= CHUNK {
        for s in chunk_starts(h) {
            let (a, b) = (&lo[s..s + CHUNK], &hi[h - s - CHUNK..h - s]);
            let (sy, an) = (&mut sym[s..s + CHUNK], &mut anti[s..s + CHUNK]);
            // Reversed as a whole array, as in `mirror_join`.
            let mut br = [0.0; CHUNK];
            br.copy_from_slice(b);
            br.reverse();
            let sum: [f64; CHUNK] = std::array::from_fn(|j| a[j] + br[j]);
            let dif: [f64; CHUNK] = std::array::from_fn(|j| a[j] - br[j]);
            sy.copy_from_slice(&sum);
            an.copy_from_slice(&dif);
        }
    } else {
        for i in 0..h {
            sym[i] = lo[i] + hi[h - 1 - i];
            anti[i] = lo[i] - hi[h - 1 - i];
        }
    }
    if let Some(&m) = m.first() {
        sym[h] = m;
        if let Some(d) = anti.get_mut(h) {
            *d = 0.0;
        }
    }
}

/// `out[a][b] = Σ_k x_a[k] y_b[k]` for every pair (rail deflection under each wheelset): four lanes
/// of partial sums per pair (lane l sums k ≡ l mod 4), so the sums vectorise instead of waiting on
/// one another. With AVX2 the lanes are written as 4-lane registers: left to the compiler, the AVX-512
/// build packed pairs of them into 8-lane registers with shuffles and spills (6 % of a thesis step,
/// 2.4 % as written).
#[inline(always)]
pub(crate) fn dots<const A: usize, const B: usize>(
    kernels: Simd,
    x: [&[f64]; A],
    y: [&[f64]; B],
) -> [[f64; B]; A] {
    let n = x.iter().chain(&y).map(|s| s.len()).min().unwrap_or(0);
    let (x, y) = (x.map(|s| &s[..n]), y.map(|s| &s[..n]));
    let main = n - n % LANES;
    // SAFETY: the kernels other than the portable ones were chosen for a CPU with AVX2.
    #[cfg(target_arch = "x86_64")]
    let acc = if kernels == Simd::Portable {
        lane_sums(x, y, main)
    } else {
        unsafe { lane_sums_avx2(x, y, main) }
    };
    #[cfg(not(target_arch = "x86_64"))]
    let acc = {
        let _ = kernels;
        lane_sums(x, y, main)
    };
    let mut out = [[0.0; B]; A];
    for a in 0..A {
        for b in 0..B {
            let s = &acc[a][b];
            let mut t = (s[0] + s[1]) + (s[2] + s[3]);
            for k in main..n {
                t += x[a][k] * y[b][k];
            }
            out[a][b] = t;
        }
    }
    out
}

/// The lane sums of [`dots`] over the first `main` (a multiple of 4) elements.
#[inline(always)]
fn lane_sums<const A: usize, const B: usize>(
    x: [&[f64]; A],
    y: [&[f64]; B],
    main: usize,
) -> [[[f64; LANES]; B]; A] {
    let mut acc = [[[0.0; LANES]; B]; A];
    for k0 in (0..main).step_by(LANES) {
        let xv: [[f64; LANES]; A] = std::array::from_fn(|a| lanes_at(x[a], k0));
        let yv: [[f64; LANES]; B] = std::array::from_fn(|b| lanes_at(y[b], k0));
        for a in 0..A {
            for b in 0..B {
                for l in 0..LANES {
                    acc[a][b][l] += xv[a][l] * yv[b][l];
                }
            }
        }
    }
    acc
}

/// [`lane_sums`] in AVX2 registers (the same multiplications and additions, lane by lane).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn lane_sums_avx2<const A: usize, const B: usize>(
    x: [&[f64]; A],
    y: [&[f64]; B],
    main: usize,
) -> [[[f64; LANES]; B]; A] {
    use std::arch::x86_64::*;
    assert!(main.is_multiple_of(LANES) && x.iter().chain(&y).all(|s| s.len() >= main));
    // Loops, not closures: a closure does not inherit the target features, so its intrinsics would
    // not inline.
    let mut acc = [[_mm256_setzero_pd(); B]; A];
    let (mut xv, mut yv) = ([_mm256_setzero_pd(); A], [_mm256_setzero_pd(); B]);
    for k0 in (0..main).step_by(LANES) {
        // SAFETY: k0 + 4 ≤ main ≤ every length (asserted above).
        for a in 0..A {
            xv[a] = unsafe { _mm256_loadu_pd(x[a].as_ptr().add(k0)) };
        }
        for b in 0..B {
            yv[b] = unsafe { _mm256_loadu_pd(y[b].as_ptr().add(k0)) };
        }
        for a in 0..A {
            for b in 0..B {
                acc[a][b] = _mm256_add_pd(acc[a][b], _mm256_mul_pd(xv[a], yv[b]));
            }
        }
    }
    let mut out = [[[0.0; LANES]; B]; A];
    for a in 0..A {
        for b in 0..B {
            // SAFETY: each output holds 4 f64.
            unsafe { _mm256_storeu_pd(out[a][b].as_mut_ptr(), acc[a][b]) };
        }
    }
    out
}

/// A run of consecutive modes whose basis rows are consecutive too (ascending or descending), with
/// one sign: the aliasing pattern is a few such runs, so folding and unfolding are contiguous copies.
#[derive(Debug, Clone, Copy)]
struct Run {
    first_mode: usize,
    first_row: usize,
    len: usize,
    descending: bool,
    sign: f64,
}

/// The runs of `row_of` (modes of sign 0, which vanish at every pad, are left out).
fn runs(row_of: &[(usize, f64)]) -> Vec<Run> {
    let mut out: Vec<Run> = Vec::new();
    for (m, &(r, sgn)) in row_of.iter().enumerate() {
        if sgn == 0.0 {
            continue;
        }
        if let Some(run) = out.last_mut() {
            let next = run.first_mode + run.len == m && run.sign == sgn;
            let last = if run.descending {
                run.first_row - (run.len - 1)
            } else {
                run.first_row + run.len - 1
            };
            if next && run.len == 1 && (r + 1 == last || r == last + 1) {
                run.descending = r + 1 == last;
                run.len = 2;
                continue;
            }
            if next
                && run.len > 1
                && ((run.descending && r + 1 == last) || (!run.descending && r == last + 1))
            {
                run.len += 1;
                continue;
            }
        }
        out.push(Run {
            first_mode: m,
            first_row: r,
            len: 1,
            descending: false,
            sign: sgn,
        });
    }
    out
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
    if r == 0 || r == 2 * n {
        (0, 0.0)
    } else {
        (r - 1, sgn)
    }
}

/// `out_v = Σ_{r < rows} coef_v[r · step] · mat[r]` for V coefficient vectors at once: each matrix row
/// is loaded once for all V outputs, which stay in registers over a block of columns. Rows of `mat`
/// are `out_v.len()` long, a multiple of 8.
fn axpy_multi<const V: usize>(
    kernels: Simd,
    mat: &[f64],
    rows: usize,
    coef: [&[f64]; V],
    step: usize,
    out: [&mut [f64]; V],
) {
    let coef = coef.map(|c| &c[..(rows * step).saturating_sub(step - 1)]);
    // SAFETY: the features were detected at construction.
    #[cfg(target_arch = "x86_64")]
    match kernels {
        Simd::Avx512 => return unsafe { axpy_multi_avx512(mat, rows, coef, step, out) },
        Simd::Fma => return unsafe { axpy_multi_fma(mat, rows, coef, step, out) },
        Simd::Portable => {}
    }
    let _ = kernels;
    axpy_multi_generic::<V, LANES, false>(mat, rows, coef, step, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn axpy_multi_fma<const V: usize>(
    mat: &[f64],
    rows: usize,
    coef: [&[f64]; V],
    step: usize,
    out: [&mut [f64]; V],
) {
    axpy_multi_generic::<V, LANES, true>(mat, rows, coef, step, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx2,fma")]
unsafe fn axpy_multi_avx512<const V: usize>(
    mat: &[f64],
    rows: usize,
    coef: [&[f64]; V],
    step: usize,
    out: [&mut [f64]; V],
) {
    axpy_multi_generic::<V, { 2 * LANES }, true>(mat, rows, coef, step, out)
}

#[inline(always)]
fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// Column blocks of `L`-lane vectors (L = 4 or 8; the row length is a multiple of 8, [`padded`]).
#[inline(always)]
fn axpy_multi_generic<const V: usize, const L: usize, const FMA: bool>(
    mat: &[f64],
    rows: usize,
    coef: [&[f64]; V],
    step: usize,
    mut out: [&mut [f64]; V],
) {
    let stride = out[0].len();
    debug_assert!(stride.is_multiple_of(PANEL) && out.iter().all(|o| o.len() == stride));
    let panels = Panels { rows, stride };
    // Lane groups per pass: each row's FMAs wait on the previous row's, so a pass keeps as many
    // accumulators as the registers allow, 8 of AVX2's 16 (4 groups × 2 vectors, 2 × 4) and 16 of
    // AVX-512's 32 (4 × 4); more than 4 groups compiled to scalar code.
    let per_pass = ((if L == 2 * LANES { 16 } else { 8 }) / V).clamp(1, 4);
    let mut c0 = 0;
    while c0 < stride {
        // At least one lane group is left: the row length is a multiple of 8 lanes.
        let b = ((stride - c0) / L).min(per_pass);
        match b {
            1 => axpy_block::<V, 1, L, FMA>(mat, panels, c0, coef, step, &mut out),
            2 => axpy_block::<V, 2, L, FMA>(mat, panels, c0, coef, step, &mut out),
            3 => axpy_block::<V, 3, L, FMA>(mat, panels, c0, coef, step, &mut out),
            _ => axpy_block::<V, 4, L, FMA>(mat, panels, c0, coef, step, &mut out),
        }
        c0 += b * L;
    }
}

/// Matrix storage in column panels of `PANEL` columns, each panel row-major and contiguous: the kernels
/// walk every panel front to back, so the rows they load are consecutive in memory.
#[derive(Debug, Clone, Copy)]
struct Panels {
    rows: usize,
    /// Row length (a multiple of `PANEL`).
    stride: usize,
}

const PANEL: usize = 2 * LANES;

impl Panels {
    /// Index of column `c` in row 0: its panel's start plus its place in the panel (rows of a panel
    /// are `PANEL` apart).
    fn column(&self, c: usize) -> usize {
        (c - c % PANEL) * self.rows + c % PANEL
    }

    /// A rows × stride row-major matrix rearranged into panels.
    /// A rows × stride row-major matrix rearranged into panels, starting on a cache line (so the
    /// panel rows, 64 bytes, never straddle two lines).
    fn layout(dense: &[f64], rows: usize, stride: usize) -> Buffer {
        let p = Panels { rows, stride };
        let mut out = Buffer::zeros(rows * stride);
        for r in 0..rows {
            for c in 0..stride {
                out[p.column(c) + r * PANEL] = dense[r * stride + c];
            }
        }
        out
    }
}

#[inline(always)]
fn axpy_block<const V: usize, const B: usize, const L: usize, const FMA: bool>(
    mat: &[f64],
    panels: Panels,
    c0: usize,
    coef: [&[f64]; V],
    step: usize,
    out: &mut [&mut [f64]; V],
) {
    let rows = panels.rows;
    // Lane group b: its first element in row 0 (rows are PANEL apart).
    let groups: [usize; B] = std::array::from_fn(|b| panels.column(c0 + b * L));
    // Checked once here, so the row loop runs without per-element bounds checks.
    assert!(c0 + B * L <= panels.stride && mat.len() >= rows * panels.stride);
    assert!(groups.iter().all(|&first| {
        first % PANEL + L <= PANEL && (rows == 0 || first + (rows - 1) * PANEL + L <= mat.len())
    }));
    assert!(rows == 0 || coef.iter().all(|c| c.len() > (rows - 1) * step));
    let mut acc = [[[0.0; L]; B]; V];
    for r in 0..rows {
        // SAFETY: every group's row r lies inside `mat` and r·step < coef[v].len() (asserted above).
        let row: [&[f64]; B] = std::array::from_fn(|b| {
            let first = groups[b] + r * PANEL;
            unsafe { mat.get_unchecked(first..first + L) }
        });
        for v in 0..V {
            let a = unsafe { *coef[v].get_unchecked(r * step) };
            for b in 0..B {
                for l in 0..L {
                    acc[v][b][l] = madd::<FMA>(row[b][l], a, acc[v][b][l]);
                }
            }
        }
    }
    for v in 0..V {
        for b in 0..B {
            out[v][c0 + b * L..][..L].copy_from_slice(&acc[v][b]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A bound on the rounding of one term `sin(arg) · coef` of the naive reference sums: the sine of a
    /// large argument is off by about its argument's ulp.
    fn reference_error(arg: f64, coef: f64) -> f64 {
        1e-13 + 4e-16 * (1.0 + arg.abs()) * coef.abs()
    }

    /// The SIMD builds of the dot products give the portable build's results, bitwise, at every length
    /// (whole 4-lane blocks and the scalar tail).
    #[test]
    fn dot_builds_agree() {
        for n in [0, 1, 3, 4, 5, 8, 13, 100, 403] {
            let v = |c: f64| -> Vec<f64> { (0..n).map(|k| (c * k as f64 + 0.3).sin()).collect() };
            let (x, y) = ([v(0.1), v(0.7), v(1.3), v(2.9)], [v(0.5), v(3.1)]);
            let xs = [&x[0][..], &x[1], &x[2], &x[3]];
            let ys = [&y[0][..], &y[1]];
            let portable = dots(Simd::Portable, xs, ys);
            let detected = dots(Simd::detect(), xs, ys);
            assert_eq!(
                portable.map(|r| r.map(f64::to_bits)),
                detected.map(|r| r.map(f64::to_bits)),
                "n = {n}"
            );
            let naive: f64 = (0..n).map(|k| x[2][k] * y[1][k]).sum();
            assert!((portable[2][1] - naive).abs() < 1e-12 * (1.0 + naive.abs()));
        }
    }

    /// Every layout (uniform thesis layout, mirrored only, irregular; odd and even pad counts; fewer and
    /// more modes than pads) against the naive dense products.
    #[test]
    fn folded_products_equal_the_dense_ones() {
        let l = 6.0;
        let layouts: Vec<Vec<f64>> = vec![
            (0..10).map(|i| (i as f64 + 0.5) * l / 10.0).collect(),
            (0..9).map(|i| (i as f64 + 0.5) * l / 9.0).collect(),
            (0..12).map(|i| (i as f64 + 0.5) * l / 12.0).collect(),
            (0..20).map(|i| (i as f64 + 0.5) * l / 20.0).collect(),
            (0..7).map(|i| (i as f64 + 0.5) * l / 7.0).collect(),
            (0..14).map(|i| (i as f64 + 0.5) * l / 14.0).collect(),
            (0..100).map(|i| (i as f64 + 0.5) * l / 100.0).collect(),
            // Transforms with a radix-2 pass (N/4 = 6 = 3 · 2) and with 5 · 3 (N/4 = 15).
            (0..24).map(|i| (i as f64 + 0.5) * l / 24.0).collect(),
            (0..60).map(|i| (i as f64 + 0.5) * l / 60.0).collect(),
            // Mirrored twice, not uniform.
            vec![0.2, 1.3, 1.7, 2.8, 3.2, 4.3, 4.7, 5.8],
            vec![0.4, 1.0, 2.5, 3.5, 5.0, 5.6],
            vec![0.3, 1.1, 2.0, 4.4, 5.9],
        ];
        for x in &layouts {
            for modes in [1, 2, 3, 7, 10, 23, 41, 100, 400] {
                let alpha: Vec<f64> = (1..=modes).map(|k| k as f64 * PI / l).collect();
                let q: Vec<Vec<f64>> = (0..4)
                    .map(|c| {
                        (0..modes)
                            .map(|k| ((k * 7 + c * 3) % 11) as f64 - 5.0)
                            .collect()
                    })
                    .collect();
                let f: Vec<Vec<f64>> = (0..2)
                    .map(|c| {
                        (0..x.len())
                            .map(|i| ((i * 5 + c) % 7) as f64 - 3.0)
                            .collect()
                    })
                    .collect();
                for mut b in [
                    PadBasis::portable(&alpha, x, l),
                    PadBasis::new(&alpha, x, l),
                ] {
                    let mut z = vec![vec![9.0; x.len()]; 4];
                    let [z0, z1, z2, z3] = &mut z[..] else {
                        unreachable!()
                    };
                    b.gather([&q[0], &q[1], &q[2], &q[3]], [z0, z1, z2, z3]);
                    let mut z2 = vec![vec![9.0; x.len()]; 2];
                    let [y0, y1] = &mut z2[..] else {
                        unreachable!()
                    };
                    b.gather([&q[2], &q[3]], [y0, y1]);
                    assert_eq!(z2[..], z[2..], "two vectors as with four");
                    for c in 0..4 {
                        for (i, xi) in x.iter().enumerate() {
                            let want: f64 =
                                (0..modes).map(|k| (alpha[k] * xi).sin() * q[c][k]).sum();
                            let tol: f64 = (0..modes)
                                .map(|k| reference_error(alpha[k] * xi, q[c][k]))
                                .sum();
                            assert!(
                                (z[c][i] - want).abs() < tol,
                                "{} pads, {modes} modes: gather {c} {i}: {} vs {want}",
                                x.len(),
                                z[c][i]
                            );
                        }
                    }
                    let mut g = vec![vec![9.0; modes]; 2];
                    let [g0, g1] = &mut g[..] else { unreachable!() };
                    b.scatter2([&f[0], &f[1]], [g0, g1]);
                    for c in 0..2 {
                        for k in 0..modes {
                            let want: f64 = x
                                .iter()
                                .zip(&f[c])
                                .map(|(xi, fi)| (alpha[k] * xi).sin() * fi)
                                .sum();
                            let tol: f64 = x
                                .iter()
                                .zip(&f[c])
                                .map(|(xi, fi)| reference_error(alpha[k] * xi, *fi))
                                .sum();
                            assert!(
                                (g[c][k] - want).abs() < tol,
                                "{} pads, {modes} modes: scatter {c} {k}: {} vs {want}",
                                x.len(),
                                g[c][k]
                            );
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
        assert_eq!(b.levels, 2);
        let transforms: Vec<_> = b
            .blocks
            .iter()
            .map(|b| b.transform.as_ref().map(Dst4::size))
            .collect();
        assert_eq!(
            transforms,
            [Some(50), None, None],
            "odd modes by the fast sine transform"
        );
        let shape: Vec<_> = b
            .blocks
            .iter()
            .map(|b| (b.rows, b.cols, b.tmat.is_none()))
            .collect();
        assert_eq!(
            shape,
            [(50, 50, true), (25, 25, true), (25, 25, false)],
            "modes ≡ 2 (mod 4) symmetric, stored once; the odd modes with no matrix"
        );
        // 56 pads: N/4 = 14 = 2 · 7 has no transform, and the dense odd block is symmetric too.
        let x: Vec<f64> = (0..56).map(|i| (i as f64 + 0.5) * 60.0 / 56.0).collect();
        let b = PadBasis::new(&alpha, &x, 60.0);
        let shape: Vec<_> = b
            .blocks
            .iter()
            .map(|b| (b.rows, b.cols, b.tmat.is_none(), b.transform.is_none()))
            .collect();
        assert_eq!(
            shape,
            [
                (28, 28, true, true),
                (14, 14, true, true),
                (14, 14, false, true)
            ],
            "odd modes and modes ≡ 2 (mod 4) symmetric, stored once"
        );
    }
}
