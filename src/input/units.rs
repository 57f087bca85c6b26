//! Unit conversions at the edges (CLI, scenario files, reports). Everything inside is SI.

/// Standard gravity (m/s²), used to express accelerations in g.
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

pub fn kmh_to_m_s(v_kmh: f64) -> f64 {
    v_kmh / 3.6
}

pub fn m_s_to_kmh(v_m_s: f64) -> f64 {
    v_m_s * 3.6
}

pub fn mm_to_m(x_mm: f64) -> f64 {
    x_mm * 1e-3
}

pub fn kn_to_n(f_kn: f64) -> f64 {
    f_kn * 1e3
}

pub fn deg_to_rad(a_deg: f64) -> f64 {
    a_deg.to_radians()
}
