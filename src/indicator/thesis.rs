//! The thesis' printed indicator polynomials (eq. 6.1–6.7), in km/h, mm and g.
/// Eq. 6.7 (= 6.2), full load.
pub fn full(lf: f64, v: f64) -> f64 {
    (2.60e-9 * lf.powi(3) - 4.62e-7 * lf * lf + 2.42e-5 * lf - 3.7e-4) * v.powi(3)
        + (-5.25e-7 * lf.powi(3) + 9.60e-5 * lf * lf - 0.005 * lf + 0.081) * v * v
        + (2.34e-5 * lf.powi(3) - 0.0044 * lf * lf + 0.25 * lf - 3.98) * v
}
/// Eq. 6.3, full load, quadratic coefficients.
pub fn full_simplified(lf: f64, v: f64) -> f64 {
    (-3.37e-8 * lf * lf + 1.857e-6 * lf - 1.184e-6) * v.powi(3)
        + (9.055e-6 * lf * lf - 6.112e-4 * lf + 8.437e-3) * v * v
        + (-5.198e-4 * lf * lf + 0.0486 * lf - 0.732) * v
}
/// Eq. 6.6 (= 6.5), empty car.
pub fn empty(lf: f64, v: f64) -> f64 {
    (1.02e-11 * lf.powi(3) - 1.72e-9 * lf * lf + 8.91e-8 * lf - 1.38e-6) * v.powi(4)
        + (-2.84e-9 * lf.powi(3) + 4.87e-7 * lf * lf - 2.56e-5 * lf + 4.13e-3) * v.powi(3)
        + (2.38e-7 * lf.powi(3) - 4.2e-5 * lf * lf + 2.22e-3 * lf - 0.038) * v * v
        + (-5.64e-6 * lf.powi(3) + 9.93e-4 * lf * lf - 0.053 * lf + 1.05) * v
}
/// Eq. 6.1, full load, L_f = 60 mm.
pub fn full_60mm(v: f64) -> f64 {
    -1.98e-5 * v.powi(3) + 0.0039 * v * v + 0.324 * v
}
/// Eq. 6.4, empty car, L_f = 60 mm.
pub fn empty_60mm(v: f64) -> f64 {
    -5.68e-8 * v.powi(4) + 2.03e-5 * v.powi(3) - 0.003 * v * v + 0.25 * v
}
