//! Fixed-step classical Runge–Kutta (RK4), allocation-free after construction.
//!
//! Why RK4: the model is non-smooth only at contact loss (a C¹ kink of δ^{3/2}), its stiffest linear
//! modes are oscillatory (eigenvalues near the imaginary axis, where RK4 is stable up to ω·dt = 2√2),
//! fourth order keeps the 1–3 kHz impact content accurate at the thesis step, and a fixed step gives
//! exact, reproducible step counts for the FMUs and the regression tests.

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
    k: [Vec<f64>; 4],
    tmp: Vec<f64>,
    /// Whether the stage loops run on AVX2 (same results, twice the lanes of SSE2).
    avx2: bool,
}

impl Rk4 {
    pub fn new(n: usize) -> Self {
        Self {
            k: std::array::from_fn(|_| vec![0.0; n]),
            tmp: vec![0.0; n],
            #[cfg(target_arch = "x86_64")]
            avx2: std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(not(target_arch = "x86_64"))]
            avx2: false,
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
        let avx2 = self.avx2;
        let half = Stage::Next { h: 0.5 * dt };
        sys.rhs_stage(t, y, k1, Stage::First);
        first_stage(sys, y, k1);
        stage(avx2, tmp, y, k1, 0.5 * dt);
        sys.rhs_stage(t + 0.5 * dt, tmp, k2, half);
        stage(avx2, tmp, y, k2, 0.5 * dt);
        sys.rhs_stage(t + 0.5 * dt, tmp, k3, half);
        stage(avx2, tmp, y, k3, dt);
        sys.rhs_stage(t + dt, tmp, k4, Stage::Next { h: dt });
        update(avx2, y, [k1, k2, k3, k4], dt / 6.0);
    }
}

/// Stage input `tmp = y + h k`.
fn stage(avx2: bool, tmp: &mut [f64], y: &[f64], k: &[f64], h: f64) {
    #[cfg(target_arch = "x86_64")]
    if avx2 {
        // SAFETY: AVX2 was detected in `Rk4::new`.
        return unsafe { stage_avx2(tmp, y, k, h) };
    }
    let _ = avx2;
    stage_inline(tmp, y, k, h)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn stage_avx2(tmp: &mut [f64], y: &[f64], k: &[f64], h: f64) {
    stage_inline(tmp, y, k, h)
}

#[inline(always)]
fn stage_inline(tmp: &mut [f64], y: &[f64], k: &[f64], h: f64) {
    for ((t, y), k) in tmp.iter_mut().zip(y).zip(k) {
        *t = y + h * k;
    }
}

/// The step `y += h6 (k1 + 2 (k2 + k3) + k4)`.
fn update(avx2: bool, y: &mut [f64], k: [&[f64]; 4], h6: f64) {
    #[cfg(target_arch = "x86_64")]
    if avx2 {
        // SAFETY: AVX2 was detected in `Rk4::new`.
        return unsafe { update_avx2(y, k, h6) };
    }
    let _ = avx2;
    update_inline(y, k, h6)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn update_avx2(y: &mut [f64], k: [&[f64]; 4], h6: f64) {
    update_inline(y, k, h6)
}

#[inline(always)]
fn update_inline(y: &mut [f64], [k1, k2, k3, k4]: [&[f64]; 4], h6: f64) {
    for ((((y, k1), k2), k3), k4) in y.iter_mut().zip(k1).zip(k2).zip(k3).zip(k4) {
        *y += h6 * (k1 + 2.0 * (k2 + k3) + k4);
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

    #[test]
    fn rk4_is_fourth_order_on_a_smooth_problem() {
        let (e1, e2) = (error(0.02), error(0.01));
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.15, "observed order {order}");
    }
}
