//! Fixed-step classical Runge–Kutta (RK4), allocation-free after construction.
//!
//! Why RK4: the model is non-smooth only at contact loss (a C¹ kink of δ^{3/2}), its stiffest linear
//! modes are oscillatory (eigenvalues near the imaginary axis, where RK4 is stable up to ω·dt = 2√2),
//! fourth order keeps the 1–3 kHz impact content accurate at the thesis step, and a fixed step gives
//! exact, reproducible step counts for the FMUs and the regression tests. The monolithic model runs it in
//! Nyström form ([`Rk4Nystrom`]: the same method, without forming ẋ = v).
use crate::numerics::aligned::Buffer;
use crate::numerics::simd::Simd;

/// Limit of ω·dt for RK4 on the imaginary axis.
pub const RK4_IMAG_LIMIT: f64 = 2.828_427_124_746_19;

/// A first-order system ẏ = f(t, y).
pub trait System {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]);

    /// [`System::rhs`] at an RK4 stage, told how the stage input was formed, so a system may carry
    /// linear maps of the state over from the step's first stage instead of recomputing them.
    fn rhs_stage(&mut self, t: f64, y: &[f64], dy: &mut [f64], _stage: Stage) {
        self.rhs(t, y, dy)
    }
}

/// How the input of an RK4 stage was formed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stage {
    /// The state at the start of the step, y₀.
    First,
    /// y₀ + h·k, with k the derivative the previous call of this step returned.
    Next { h: f64 },
}

impl System for crate::coupled::model::Model {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        crate::coupled::model::Model::rhs(self, t, y, dy)
    }
    fn rhs_stage(&mut self, t: f64, y: &[f64], dy: &mut [f64], stage: Stage) {
        crate::coupled::model::Model::rhs_stage(self, t, y, dy, stage)
    }
}

/// RK4 stage buffers.
#[derive(Debug, Clone)]
pub struct Rk4 {
    k: [Buffer; 4],
    tmp: Buffer,
    /// The stage loops' SIMD build (the same results in every build).
    simd: Simd,
}

impl Rk4 {
    pub fn new(n: usize) -> Self {
        Self {
            k: std::array::from_fn(|_| Buffer::zeros(n)),
            tmp: Buffer::zeros(n),
            simd: Simd::detect(),
        }
    }

    /// Advances `y` from `t` by `dt`. `first_stage` sees the system, y and ẏ at t right after the first
    /// evaluation, which is where outputs at `t` are recorded without an extra evaluation.
    pub fn step<S: System>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64],
        dt: f64,
        first_stage: impl FnOnce(&S, &[f64], &[f64]),
    ) {
        let [k1, k2, k3, k4] = &mut self.k;
        let tmp = &mut self.tmp;
        let simd = self.simd;
        let half = Stage::Next { h: 0.5 * dt };
        sys.rhs_stage(t, y, k1, Stage::First);
        first_stage(sys, y, k1);
        stage(simd, tmp, y, k1, 0.5 * dt);
        sys.rhs_stage(t + 0.5 * dt, tmp, k2, half);
        stage(simd, tmp, y, k2, 0.5 * dt);
        sys.rhs_stage(t + 0.5 * dt, tmp, k3, half);
        stage(simd, tmp, y, k3, dt);
        sys.rhs_stage(t + dt, tmp, k4, Stage::Next { h: dt });
        update(simd, y, [k1, k2, k3, k4], dt / 6.0);
    }
}

/// A second-order system ẍ = a(t, x, ẋ) with the state y = [x, v], v = ẋ.
pub trait SecondOrder {
    /// The accelerations at (t, x, v) into `a`; `stage` as in [`System::rhs_stage`], the previous
    /// call's k for the positions being its velocities.
    fn accelerations(&mut self, t: f64, x: &[f64], v: &[f64], a: &mut [f64], stage: Stage);
}

impl SecondOrder for crate::coupled::model::Model {
    fn accelerations(&mut self, t: f64, x: &[f64], v: &[f64], a: &mut [f64], stage: Stage) {
        self.accelerations_stage(t, x, v, a, stage)
    }
}

/// Classical RK4 in Nyström form for a [`SecondOrder`] system: the stage inputs are
/// x + c·h·v_prev and v + c·h·a_prev, and the step
///
/// ```text
/// x ← x + h v + h²/6 (a₁ + a₂ + a₃),   v ← v + h/6 (a₁ + 2a₂ + 2a₃ + a₄),
/// ```
///
/// equal to [`Rk4`] on y = [x, v] in exact arithmetic (its x-update h/6 Σ wᵢvᵢ, with vᵢ the stage
/// velocities, expands to the same sum). It never forms ẋ = v: no copies, a third less stage arithmetic.
/// Three acceleration buffers, not four: the third stage's loop folds a₁, a₂, a₃ into the two sums
/// the update needs (a₁ + a₂ + a₃ and a₁ + 2(a₂ + a₃), the same additions in the same order), and a₄
/// takes a₃'s place.
#[derive(Debug, Clone)]
pub struct Rk4Nystrom {
    a: [Buffer; 3],
    tmp: Buffer,
    simd: Simd,
}

impl Rk4Nystrom {
    /// Buffers for `n` positions (a state of 2n).
    pub fn new(n: usize) -> Self {
        Self {
            a: std::array::from_fn(|_| Buffer::zeros(n)),
            tmp: Buffer::zeros(2 * n),
            simd: Simd::detect(),
        }
    }

    /// Advances y = [x, v] from `t` by `dt`. `first_stage` sees the system, y and the accelerations
    /// at t right after the first evaluation.
    pub fn step<S: SecondOrder>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64],
        dt: f64,
        first_stage: impl FnOnce(&S, &[f64], &[f64]),
    ) {
        let n = self.a[0].len();
        debug_assert_eq!(y.len(), 2 * n, "y = [x, v] with {n} positions");
        let [a1, a2, a3] = &mut self.a;
        let simd = self.simd;
        let (hh, h) = (0.5 * dt, dt);
        {
            let (x, v) = y.split_at(n);
            sys.accelerations(t, x, v, a1, Stage::First);
        }
        first_stage(sys, y, a1);
        let (tx, tv) = self.tmp.split_at_mut(n);
        nystrom_stage(simd, tx, tv, y, a1, hh, false);
        sys.accelerations(t + hh, tx, tv, a2, Stage::Next { h: hh });
        nystrom_stage(simd, tx, tv, y, a2, hh, true);
        sys.accelerations(t + hh, tx, tv, a3, Stage::Next { h: hh });
        nystrom_last_stage(simd, tx, tv, y, [a1, a2, a3], h);
        // a1, a2 now hold a₁ + a₂ + a₃ and a₁ + 2(a₂ + a₃); a₄ goes into a3.
        sys.accelerations(t + h, tx, tv, a3, Stage::Next { h });
        nystrom_update(simd, y, [a1, a2, a3], h);
    }
}

/// A stage loop, compiled three times, portable, for AVX2 and for AVX-512 (the same results: it
/// multiplies and adds, never fuses; 2× and 4× the lanes of SSE2), the build chosen by `simd`
/// (detected once, [`Simd::detect`]).
macro_rules! simd_loop {
    ($(#[$doc:meta])* fn $name:ident($($arg:ident: $ty:ty),*) $body:block) => {
        $(#[$doc])*
        fn $name(simd: Simd, $($arg: $ty),*) {
            #[inline(always)]
            fn inner($($arg: $ty),*) $body
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,fma")]
            unsafe fn avx2_build($($arg: $ty),*) {
                inner($($arg),*)
            }
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx512f,avx2")]
            unsafe fn avx512_build($($arg: $ty),*) {
                inner($($arg),*)
            }
            // SAFETY: the caller detected the build's features.
            #[cfg(target_arch = "x86_64")]
            match simd {
                Simd::Avx512 => return unsafe { avx512_build($($arg),*) },
                Simd::Fma => return unsafe { avx2_build($($arg),*) },
                Simd::Portable => {}
            }
            let _ = simd;
            inner($($arg),*)
        }
    };
}

simd_loop! {
    /// Stage input `tx = x + c·vp`, `tv = v + c·a`, vp the previous stage's velocity input (`tv`
    /// itself with `from_tmp`, else y's v).
    fn nystrom_stage(tx: &mut [f64], tv: &mut [f64], y: &[f64], a: &[f64], c: f64, from_tmp: bool) {
        let (x, v) = y.split_at(tx.len());
        // One loop for both halves: each element's velocity input is read before it is replaced.
        if from_tmp {
            for (((tx, tv), x), (v, a)) in tx.iter_mut().zip(tv).zip(x).zip(v.iter().zip(a)) {
                *tx = x + c * *tv;
                *tv = v + c * a;
            }
        } else {
            for (((tx, tv), x), (v, a)) in tx.iter_mut().zip(tv).zip(x).zip(v.iter().zip(a)) {
                *tx = x + c * v;
                *tv = v + c * a;
            }
        }
    }
}

simd_loop! {
    /// The last stage's input, `tx = x + h·tv`, `tv = v + h·a₃`, with a₁ + a₂ + a₃ into `a[0]` and
    /// a₁ + 2(a₂ + a₃) into `a[1]`.
    fn nystrom_last_stage(tx: &mut [f64], tv: &mut [f64], y: &[f64], a: [&mut [f64]; 3], h: f64) {
        let (x, v) = y.split_at(tx.len());
        let [a1, a2, a3] = a;
        for (((tx, tv), (x, v)), ((a1, a2), a3)) in tx
            .iter_mut()
            .zip(tv)
            .zip(x.iter().zip(v))
            .zip(a1.iter_mut().zip(a2.iter_mut()).zip(&*a3))
        {
            *tx = x + h * *tv;
            *tv = v + h * a3;
            (*a1, *a2) = (*a1 + *a2 + a3, *a1 + 2.0 * (*a2 + a3));
        }
    }
}

simd_loop! {
    /// The Nyström step's update of y = [x, v] from the sums of the last stage and a₄:
    /// x += h v + h²/6 (a₁ + a₂ + a₃), v += h/6 (a₁ + 2(a₂ + a₃) + a₄).
    fn nystrom_update(y: &mut [f64], a: [&[f64]; 3], h: f64) {
        let [sum_x, sum_v, a4] = a;
        let (x, v) = y.split_at_mut(a4.len());
        let (h2_6, h6) = (h * h / 6.0, h / 6.0);
        // One loop for both halves: x takes the old v.
        for ((x, v), ((sx, sv), a4)) in x.iter_mut().zip(v).zip(sum_x.iter().zip(sum_v).zip(a4)) {
            *x += h * *v + h2_6 * sx;
            *v += h6 * (sv + a4);
        }
    }
}

simd_loop! {
    /// Stage input `tmp = y + h k`.
    fn stage(tmp: &mut [f64], y: &[f64], k: &[f64], h: f64) {
        for ((t, y), k) in tmp.iter_mut().zip(y).zip(k) {
            *t = y + h * k;
        }
    }
}

simd_loop! {
    /// The step `y += h6 (k1 + 2 (k2 + k3) + k4)`.
    fn update(y: &mut [f64], k: [&[f64]; 4], h6: f64) {
        let [k1, k2, k3, k4] = k;
        for ((((y, k1), k2), k3), k4) in y.iter_mut().zip(k1).zip(k2).zip(k3).zip(k4) {
            *y += h6 * (k1 + 2.0 * (k2 + k3) + k4);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Oscillator;
    impl System for Oscillator {
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = -y[0] - 0.1 * y[1] + (2.0 * _t).sin();
        }
    }

    fn error(dt: f64) -> f64 {
        let mut rk = Rk4::new(2);
        let steps = (1.0 / dt).round() as usize;
        let mut y = [1.0, 0.0];
        for n in 0..steps {
            rk.step(&mut Oscillator, n as f64 * dt, &mut y, dt, |_, _, _| {});
        }
        let mut yr = [1.0, 0.0];
        let fine = 1e-4;
        for n in 0..10_000 {
            rk.step(
                &mut Oscillator,
                n as f64 * fine,
                &mut yr,
                fine,
                |_, _, _| {},
            );
        }
        (y[0] - yr[0]).abs()
    }

    /// A damped Duffing oscillator with forcing, in both forms.
    struct Duffing;
    impl System for Duffing {
        fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            let mut a = [0.0];
            self.accelerations(t, &y[..1], &y[1..], &mut a, Stage::First);
            dy[1] = a[0];
        }
    }
    impl SecondOrder for Duffing {
        fn accelerations(&mut self, t: f64, x: &[f64], v: &[f64], a: &mut [f64], _: Stage) {
            a[0] = -x[0] - 0.5 * x[0].powi(3) - 0.1 * v[0] + (2.0 * t).sin();
        }
    }

    #[test]
    fn nystrom_form_equals_classical_rk4_to_rounding() {
        let dt = 0.01;
        let (mut rk, mut rkn) = (Rk4::new(2), Rk4Nystrom::new(1));
        let (mut y, mut yn) = ([1.0, 0.0], [1.0, 0.0]);
        let mut seen = 0.0;
        for n in 0..2000 {
            let t = n as f64 * dt;
            rk.step(&mut Duffing, t, &mut y, dt, |_, _, _| {});
            rkn.step(&mut Duffing, t, &mut yn, dt, |_, _, a| seen = a[0]);
        }
        assert!(seen != 0.0, "first_stage sees the accelerations");
        for i in 0..2 {
            assert!((y[i] - yn[i]).abs() < 1e-12, "{y:?} vs {yn:?}");
        }
        // The states compared have moved (not two untouched starts).
        assert!((y[0] - 1.0).abs() > 0.1);
    }

    #[test]
    fn rk4_is_fourth_order_on_a_smooth_problem() {
        let (e1, e2) = (error(0.02), error(0.01));
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.15, "observed order {order}");
    }
}
