//! Fast sine transform of type IV, `y_c = Σ_j x_j sin(π (2j + 1)(2c + 1) / 4M)` (j, c < M), for even
//! M whose half has no prime factor above 5: the product of the odd rail modes with the uniform pads
//! (their mirror half, [`crate::coupled::pad_basis`]).
//!
//! With z_n = x_{M−1−2n} + i x_{2n} (n < P = M/2), T = DFT_P(z_n e^{−iπn/M}) and
//! W_k = T_k e^{−iπ(4k+1)/4M}: y_{2k} = Re W_k and y_{M−1−2k} = Im W_k (the DCT-IV through a
//! half-length complex FFT, with the input reversed and every other output negated). The DFT is a
//! mixed-radix decimation in time (radices 5, 3 and 2) on digit-reversed input: O(M log M) operations
//! instead of the M² of the dense product. Two vectors run side by side in one 4-lane register
//! `[re_a, im_a, re_b, im_b]`, so a complex addition of both is one vector operation and exchanging
//! real and imaginary parts stays within each 128-bit half of the register (one cycle, where the
//! layout `[re_a, re_b, im_a, im_b]` crossed the halves: three).

use crate::numerics::aligned::Buffer;
use crate::numerics::simd::Simd;
use std::f64::consts::PI;

/// The complex values of two vectors at one slot: `[re_a, im_a, re_b, im_b]`.
type Lane = [f64; 4];

/// A rotation by e^{iθ} of a [`Lane`]: x · cos θ + swap(x) · `[−sin θ, sin θ, −sin θ, sin θ]`.
#[derive(Debug, Clone, Copy)]
struct Rotation {
    cos: f64,
    sin: Lane,
}

impl Rotation {
    fn new(theta: f64) -> Self {
        let s = theta.sin();
        Self {
            cos: theta.cos(),
            sin: [-s, s, -s, s],
        }
    }
}

/// A plan of the DST-IV of one size, with its work buffer.
#[derive(Debug, Clone)]
pub struct Dst4 {
    m: usize,
    /// The z index n that goes into each FFT slot (digit-reversed order).
    slot_input: Vec<usize>,
    /// e^{−iπn/M} for each slot's n.
    pre: Vec<Rotation>,
    stages: Vec<Stage>,
    /// e^{−iπ(4k+1)/4M}.
    post: Vec<Rotation>,
    /// The FFT's slots, m/2 lanes on cache lines.
    z: Buffer,
}

/// One butterfly pass: radix r on sub-transforms of length `span` (L), so length L·r after it.
#[derive(Debug, Clone)]
struct Stage {
    radix: usize,
    span: usize,
    /// e^{−2πi j q / (L r)} at `j (r − 1) + q − 1` for j < L, 1 ≤ q < r.
    twiddle: Vec<Rotation>,
}

impl Dst4 {
    /// The plan for size `m`, or `None` when m is 0 or odd or m/2 has a prime factor above 5.
    pub fn new(m: usize) -> Option<Self> {
        if m == 0 || !m.is_multiple_of(2) {
            return None;
        }
        let p = m / 2;
        let mut radices = Vec::new();
        let mut rest = p;
        for r in [5, 3, 2] {
            while rest.is_multiple_of(r) {
                radices.push(r);
                rest /= r;
            }
        }
        if rest != 1 {
            return None;
        }
        let mut stages = Vec::with_capacity(radices.len());
        let mut span = 1;
        for &r in &radices {
            let len = span * r;
            let twiddle = (0..span)
                .flat_map(|j| {
                    (1..r).map(move |q| Rotation::new(-2.0 * PI * (j * q) as f64 / len as f64))
                })
                .collect();
            stages.push(Stage {
                radix: r,
                span,
                twiddle,
            });
            span = len;
        }
        let slot_input = digit_reversed(&radices);
        let mf = m as f64;
        Some(Self {
            m,
            pre: slot_input
                .iter()
                .map(|&n| Rotation::new(-PI * n as f64 / mf))
                .collect(),
            slot_input,
            stages,
            post: (0..p)
                .map(|k| Rotation::new(-PI * (4 * k + 1) as f64 / (4.0 * mf)))
                .collect(),
            z: Buffer::zeros(4 * p),
        })
    }

    /// Transform size M.
    #[cfg(test)]
    pub(crate) fn size(&self) -> usize {
        self.m
    }

    /// `out_v[c · out_step] = Σ_j x_v[j · step] sin(π (2j + 1)(2c + 1) / 4M)` for c < M, V vectors
    /// (V even: they run in pairs); the outputs are written one by one, so a stride costs nothing
    /// (the pad products write the odd modes' loads straight into their rows).
    pub(crate) fn apply<const V: usize>(
        &mut self,
        kernels: Simd,
        x: [&[f64]; V],
        step: usize,
        out: [&mut [f64]; V],
        out_step: usize,
    ) {
        const { assert!(V.is_multiple_of(2)) };
        let m = self.m;
        let reach = |step: usize| (m - 1).checked_mul(step).filter(|_| step > 0);
        assert!(reach(step).is_some_and(|last| x.iter().all(|x| x.len() > last)));
        assert!(reach(out_step).is_some_and(|last| out.iter().all(|o| o.len() > last)));
        let mut out = out.into_iter();
        for pair in x.chunks_exact(2) {
            let (oa, ob) = (out.next().expect("V even"), out.next().expect("V even"));
            let (xa, xb) = (pair[0], pair[1]);
            // SAFETY: the features were detected when `kernels` was chosen.
            #[cfg(target_arch = "x86_64")]
            if kernels != Simd::Portable {
                unsafe { self.pair_avx2(xa, xb, step, oa, ob, out_step) };
                continue;
            }
            self.pair::<Lane>(xa, xb, step, oa, ob, out_step);
        }
        let _ = kernels;
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn pair_avx2(
        &mut self,
        xa: &[f64],
        xb: &[f64],
        step: usize,
        oa: &mut [f64],
        ob: &mut [f64],
        out_step: usize,
    ) {
        self.pair::<avx2::Reg>(xa, xb, step, oa, ob, out_step)
    }

    /// The transform of two vectors in the arithmetic `P`.
    #[inline(always)]
    fn pair<P: Pair>(
        &mut self,
        xa: &[f64],
        xb: &[f64],
        step: usize,
        oa: &mut [f64],
        ob: &mut [f64],
        out_step: usize,
    ) {
        let m = self.m;
        let len = (m - 1) * out_step + 1;
        let (oa, ob) = (&mut oa[..len], &mut ob[..len]);
        // `slot_input` is a permutation of 0..m/2 (built so).
        let zs: &mut [Lane] = self.z.as_chunks_mut::<4>().0;
        assert!(zs.len() == m / 2 && self.slot_input.len() == m / 2);
        for ((&n, w), z) in self.slot_input.iter().zip(&self.pre).zip(&mut *zs) {
            let (r, i) = ((m - 1 - 2 * n) * step, 2 * n * step);
            // SAFETY: n < m/2, so r and i are at most (m − 1) · step, which `apply` checked (without
            // overflow) against the inputs' lengths.
            let l = unsafe {
                [
                    *xa.get_unchecked(r),
                    *xa.get_unchecked(i),
                    *xb.get_unchecked(r),
                    *xb.get_unchecked(i),
                ]
            };
            P::new(l).rotate(w).store(z);
        }
        for st in &self.stages {
            match st.radix {
                5 => pass::<5, P>(zs, st, radix5::<P>),
                3 => pass::<3, P>(zs, st, radix3::<P>),
                _ => pass::<2, P>(zs, st, radix2::<P>),
            }
        }
        for (k, (z, w)) in zs.iter().zip(&self.post).enumerate() {
            let y = P::load(z).rotate(w).lanes();
            let (lo, hi) = (2 * k * out_step, (m - 1 - 2 * k) * out_step);
            // SAFETY: k < m/2 (z has m/2 slots), so lo and hi are at most (m − 1) · out_step, and
            // both outputs are (m − 1) · out_step + 1 long.
            unsafe {
                *oa.get_unchecked_mut(lo) = y[0];
                *oa.get_unchecked_mut(hi) = y[1];
                *ob.get_unchecked_mut(lo) = y[2];
                *ob.get_unchecked_mut(hi) = y[3];
            }
        }
    }
}

/// One stage: the radix-R butterflies of every sub-transform, their inputs rotated by the twiddles
/// (none at j = 0, where they are 1). `butterfly` is a constant function pointer, which inlines with
/// `pass`; as a generic `Fn` it went through an out-of-line `Fn::call` that lost the AVX2 features
/// (57 µs per thesis step instead of 12).
#[inline(always)]
fn pass<const R: usize, P: Pair>(z: &mut [Lane], st: &Stage, butterfly: fn([P; R]) -> [P; R]) {
    let span = st.span;
    assert!(st.twiddle.len() == span * (R - 1) && z.len().is_multiple_of(span * R));
    let mut b0 = 0;
    while b0 < z.len() {
        let block = &mut z[b0..b0 + span * R];
        let base = block.as_mut_ptr();
        for (j, tw) in st.twiddle.chunks_exact(R - 1).enumerate() {
            // SAFETY: j < span (the twiddles hold span · (R − 1), asserted above), so every
            // j + q · span < span · R, the block's length.
            let mut a = [P::load(unsafe { &*base.add(j) }); R];
            for q in 1..R {
                a[q] = P::load(unsafe { &*base.add(j + q * span) });
                if j > 0 {
                    a[q] = a[q].rotate(&tw[q - 1]);
                }
            }
            let y = butterfly(a);
            for q in 0..R {
                y[q].store(unsafe { &mut *base.add(j + q * span) });
            }
        }
        b0 += span * R;
    }
}

/// The slot order of a decimation-in-time FFT whose passes use `radices` in order (its length is
/// their product): the last pass combines the sub-transforms of the inputs n ≡ q (mod its radix).
fn digit_reversed(radices: &[usize]) -> Vec<usize> {
    match radices.split_last() {
        None => vec![0],
        Some((&r, rest)) => {
            let sub = digit_reversed(rest);
            (0..r)
                .flat_map(|q| sub.iter().map(move |&t| q + r * t))
                .collect()
        }
    }
}

/// The arithmetic of a [`Lane`] (two complex values): portable on `[f64; 4]` (separate multiply and
/// add), or in an AVX2 register (fused). Every helper is a function, not a closure, so that it
/// inlines into the AVX2 build.
trait Pair: Copy {
    fn new(l: Lane) -> Self;
    fn load(l: &Lane) -> Self;
    fn store(self, l: &mut Lane);
    fn lanes(self) -> Lane;
    fn add(self, b: Self) -> Self;
    fn sub(self, b: Self) -> Self;
    /// Real and imaginary parts exchanged.
    fn swap(self) -> Self;
    /// self · s + c, lane by lane.
    fn madd(self, s: Self, c: Self) -> Self;
    fn scale(self, s: f64) -> Self;

    /// self · e^{iθ}.
    #[inline(always)]
    fn rotate(self, w: &Rotation) -> Self {
        self.swap().madd(Self::new(w.sin), self.scale(w.cos))
    }
}

impl Pair for Lane {
    #[inline(always)]
    fn new(l: Lane) -> Self {
        l
    }
    #[inline(always)]
    fn load(l: &Lane) -> Self {
        *l
    }
    #[inline(always)]
    fn store(self, l: &mut Lane) {
        *l = self;
    }
    #[inline(always)]
    fn lanes(self) -> Lane {
        self
    }
    #[inline(always)]
    fn add(mut self, b: Self) -> Self {
        for l in 0..4 {
            self[l] += b[l];
        }
        self
    }
    #[inline(always)]
    fn sub(mut self, b: Self) -> Self {
        for l in 0..4 {
            self[l] -= b[l];
        }
        self
    }
    #[inline(always)]
    fn swap(self) -> Self {
        [self[1], self[0], self[3], self[2]]
    }
    #[inline(always)]
    fn madd(self, s: Self, mut c: Self) -> Self {
        for l in 0..4 {
            c[l] += self[l] * s[l];
        }
        c
    }
    #[inline(always)]
    fn scale(mut self, s: f64) -> Self {
        for v in &mut self {
            *v *= s;
        }
        self
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{Lane, Pair};
    use std::arch::x86_64::*;

    /// A [`Lane`] in an AVX2 register. Only [`super::Dst4::pair_avx2`] (AVX2 + FMA, which the crate
    /// calls only with a detected [`crate::numerics::simd::Simd`]) makes one, so the intrinsics
    /// below run on a CPU that has them.
    #[derive(Clone, Copy)]
    pub(super) struct Reg(__m256d);

    // SAFETY (every block below): a `Reg` exists only inside the AVX2 + FMA build; the loads and
    // stores go through references to 4 f64.
    impl Pair for Reg {
        #[inline(always)]
        fn new(l: Lane) -> Self {
            Self::load(&l)
        }
        #[inline(always)]
        fn load(l: &Lane) -> Self {
            Reg(unsafe { _mm256_loadu_pd(l.as_ptr()) })
        }
        #[inline(always)]
        fn store(self, l: &mut Lane) {
            unsafe { _mm256_storeu_pd(l.as_mut_ptr(), self.0) }
        }
        #[inline(always)]
        fn lanes(self) -> Lane {
            let mut l = [0.0; 4];
            self.store(&mut l);
            l
        }
        #[inline(always)]
        fn add(self, b: Self) -> Self {
            Reg(unsafe { _mm256_add_pd(self.0, b.0) })
        }
        #[inline(always)]
        fn sub(self, b: Self) -> Self {
            Reg(unsafe { _mm256_sub_pd(self.0, b.0) })
        }
        #[inline(always)]
        fn swap(self) -> Self {
            Reg(unsafe { _mm256_permute_pd(self.0, 0b0101) })
        }
        #[inline(always)]
        fn madd(self, s: Self, c: Self) -> Self {
            Reg(unsafe { _mm256_fmadd_pd(self.0, s.0, c.0) })
        }
        #[inline(always)]
        fn scale(self, s: f64) -> Self {
            Reg(unsafe { _mm256_mul_pd(self.0, _mm256_set1_pd(s)) })
        }
    }
}

/// p − i q and p + i q.
#[inline(always)]
fn plus_minus_i<P: Pair>(p: P, q: P) -> [P; 2] {
    const MINUS_I: Lane = [1.0, -1.0, 1.0, -1.0];
    const PLUS_I: Lane = [-1.0, 1.0, -1.0, 1.0];
    let sq = q.swap();
    [sq.madd(P::new(MINUS_I), p), sq.madd(P::new(PLUS_I), p)]
}

#[inline(always)]
fn radix2<P: Pair>(a: [P; 2]) -> [P; 2] {
    [a[0].add(a[1]), a[0].sub(a[1])]
}

/// The 3-point DFT (e^{−2πi/3} = −½ − i√3/2): y₁,₂ = a₀ − ½(a₁ + a₂) ∓ i (√3/2)(a₁ − a₂).
#[inline(always)]
fn radix3<P: Pair>(a: [P; 3]) -> [P; 3] {
    const S: f64 = 0.866_025_403_784_438_6; // √3 / 2
    let [a0, a1, a2] = a;
    let t = a1.add(a2);
    let mid = t.madd(P::new([-0.5; 4]), a0);
    let [y1, y2] = plus_minus_i(mid, a1.sub(a2).scale(S));
    [a0.add(t), y1, y2]
}

/// The 5-point DFT: with t₁ = a₁ + a₄, t₂ = a₂ + a₃, t₃ = a₁ − a₄, t₄ = a₂ − a₃,
/// y₁,₄ = a₀ + c₁t₁ + c₂t₂ ∓ i(s₁t₃ + s₂t₄), y₂,₃ = a₀ + c₂t₁ + c₁t₂ ∓ i(s₂t₃ − s₁t₄)
/// (c_j = cos 2πj/5, s_j = sin 2πj/5).
#[inline(always)]
fn radix5<P: Pair>(a: [P; 5]) -> [P; 5] {
    // cos 2π/5, cos 4π/5, sin 2π/5, sin 4π/5.
    const C1: f64 = 0.309_016_994_374_947_45;
    const C2: f64 = -0.809_016_994_374_947_5;
    const S1: f64 = 0.951_056_516_295_153_5;
    const S2: f64 = 0.587_785_252_292_473_1;
    let [a0, a1, a2, a3, a4] = a;
    let (t1, t2, t3, t4) = (a1.add(a4), a2.add(a3), a1.sub(a4), a2.sub(a3));
    let (c1, c2) = (P::new([C1; 4]), P::new([C2; 4]));
    let p1 = t2.madd(c2, t1.madd(c1, a0));
    let p2 = t2.madd(c1, t1.madd(c2, a0));
    let q1 = t4.madd(P::new([S2; 4]), t3.scale(S1));
    let q2 = t4.madd(P::new([-S1; 4]), t3.scale(S2));
    let [y1, y4] = plus_minus_i(p1, q1);
    let [y2, y3] = plus_minus_i(p2, q2);
    [a0.add(t1.add(t2)), y1, y2, y3, y4]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dense(x: &[f64]) -> Vec<f64> {
        let m = x.len();
        (0..m)
            .map(|c| {
                (0..m)
                    .map(|j| {
                        // Exact integer argument, reduced mod 8M (the sine's period in these units).
                        let arg = ((2 * j + 1) * (2 * c + 1)) % (8 * m);
                        x[j] * (PI * arg as f64 / (4 * m) as f64).sin()
                    })
                    .sum()
            })
            .collect()
    }

    fn smooth(p: usize) -> bool {
        let mut r = p;
        for f in [5, 3, 2] {
            while r > 0 && r.is_multiple_of(f) {
                r /= f;
            }
        }
        r == 1
    }

    /// Every size up to 120 (radices 2, 3 and 5 and their mixtures) against the dense product: four
    /// vectors and two (the same, bitwise), input strides 1 and 2, output strides 1 and 3, both builds (the AVX2 one where the CPU
    /// has it); the other sizes have no plan.
    #[test]
    fn matches_the_dense_transform() {
        for m in 0..=120usize {
            let supported = m > 0 && m.is_multiple_of(2) && smooth(m / 2);
            assert_eq!(Dst4::new(m).is_some(), supported, "m = {m}");
            let Some(mut plan) = Dst4::new(m) else {
                continue;
            };
            assert_eq!(plan.size(), m);
            let x: Vec<Vec<f64>> = (0..4)
                .map(|v| {
                    (0..2 * m)
                        .map(|j| ((j * 7 + v * 3) % 11) as f64 - 5.0 + 0.1 * v as f64)
                        .collect()
                })
                .collect();
            for (kernels, step) in [Simd::Portable, Simd::detect()]
                .into_iter()
                .flat_map(|k| [(k, 1), (k, 2)])
            {
                let mut out = vec![vec![f64::NAN; m]; 4];
                let [o0, o1, o2, o3] = &mut out[..] else {
                    unreachable!()
                };
                let xs = [&x[0][..], &x[1], &x[2], &x[3]];
                plan.apply(kernels, xs, step, [o0, o1, o2, o3], 1);
                for v in 0..4 {
                    let xv: Vec<f64> = x[v].iter().step_by(step).take(m).copied().collect();
                    let want = dense(&xv);
                    let norm: f64 = xv.iter().map(|a| a.abs()).sum();
                    for c in 0..m {
                        assert!(
                            (out[v][c] - want[c]).abs() < 1e-15 * norm * (m as f64).log2().max(1.0),
                            "m {m} step {step}, vector {v}, c {c}: {} vs {}",
                            out[v][c],
                            want[c]
                        );
                    }
                }
                let mut two = vec![vec![f64::NAN; m]; 2];
                let [t0, t1] = &mut two[..] else {
                    unreachable!()
                };
                plan.apply(kernels, [&x[2], &x[3]], step, [t0, t1], 1);
                assert_eq!(two[..], out[2..], "m {m}: two vectors as with four");
                // Strided outputs: the same values, every third slot, the others untouched.
                let mut wide = vec![vec![f64::NAN; 3 * m]; 2];
                let [w0, w1] = &mut wide[..] else {
                    unreachable!()
                };
                plan.apply(kernels, [&x[2], &x[3]], step, [w0, w1], 3);
                for (w, o) in wide.iter().zip(&out[2..]) {
                    let every_third: Vec<f64> = w.iter().step_by(3).copied().collect();
                    assert_eq!(&every_third, o, "m {m}: out_step 3");
                    assert!(w.iter().enumerate().all(|(i, v)| i % 3 == 0 || v.is_nan()));
                }
            }
        }
    }
}
