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
}

impl System for crate::coupled::model::Model {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        crate::coupled::model::Model::rhs(self, t, y, dy)
    }
}

/// RK4 stage buffers.
#[derive(Debug, Clone)]
pub struct Rk4 {
    k: [Vec<f64>; 4],
    tmp: Vec<f64>,
}

impl Rk4 {
    pub fn new(n: usize) -> Self {
        Self {
            k: std::array::from_fn(|_| vec![0.0; n]),
            tmp: vec![0.0; n],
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
        sys.rhs(t, y, k1);
        first_stage(sys, y, k1);
        for i in 0..y.len() {
            tmp[i] = y[i] + 0.5 * dt * k1[i];
        }
        sys.rhs(t + 0.5 * dt, tmp, k2);
        for i in 0..y.len() {
            tmp[i] = y[i] + 0.5 * dt * k2[i];
        }
        sys.rhs(t + 0.5 * dt, tmp, k3);
        for i in 0..y.len() {
            tmp[i] = y[i] + dt * k3[i];
        }
        sys.rhs(t + dt, tmp, k4);
        let h6 = dt / 6.0;
        for i in 0..y.len() {
            y[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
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

    #[test]
    fn rk4_is_fourth_order_on_a_smooth_problem() {
        let (e1, e2) = (error(0.02), error(0.01));
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.15, "observed order {order}");
    }
}
