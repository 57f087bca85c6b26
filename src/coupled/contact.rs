//! Nonlinear Hertz wheel–rail contact (thesis eq. 3.47–3.49, 3.61, 3.67, 3.72).

/// Hertz contact constant C_H of the thesis (N/m^1.5).
pub const HERTZ_CONSTANT_N_M15: f64 = 87e9;

/// Eq. 3.47 with loss of contact: P = C_H δ^{3/2} for overlap δ > 0, else 0 (N).
#[inline]
pub fn hertz_force(c_h: f64, overlap_m: f64) -> f64 {
    if overlap_m > 0.0 {
        c_h * overlap_m * overlap_m.sqrt()
    } else {
        0.0
    }
}

/// Overlap (m) that carries the load `p_n` (inverse of eq. 3.47).
pub fn hertz_overlap(c_h: f64, p_n: f64) -> f64 {
    (p_n.max(0.0) / c_h).powf(2.0 / 3.0)
}

/// Eq. 3.72: linearised contact stiffness K_H = 1.5 C_H (P₀/C_H)^{1/3} (N/m).
pub fn linearised_stiffness(c_h: f64, p0_n: f64) -> f64 {
    1.5 * c_h * (p0_n / c_h).cbrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hertz_round_trip_and_tangent() {
        let p0 = 103e3;
        let d = hertz_overlap(HERTZ_CONSTANT_N_M15, p0);
        assert!((hertz_force(HERTZ_CONSTANT_N_M15, d) / p0 - 1.0).abs() < 1e-12);
        let h = 1e-10;
        let kt = (hertz_force(HERTZ_CONSTANT_N_M15, d + h)
            - hertz_force(HERTZ_CONSTANT_N_M15, d - h))
            / (2.0 * h);
        assert!((kt / linearised_stiffness(HERTZ_CONSTANT_N_M15, p0) - 1.0).abs() < 1e-5);
        assert_eq!(hertz_force(HERTZ_CONSTANT_N_M15, -1e-6), 0.0);
    }
}
