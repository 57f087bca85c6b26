//! Capacitive MEMS accelerometer of the smart wheelset (thesis ch. 7): the design calculation from
//! Table 7.3 and eq. 7.4–7.17 (with the Brownian noise floor), and, beyond the thesis, a dynamic sensor
//! model (second-order proof mass with squeeze-film damping, discretised exactly for an input linear
//! between samples, mechanical stop, output saturation).
use crate::error::{positive, InputError, Result};
use crate::input::units::STANDARD_GRAVITY_M_S2;
use nalgebra::{Matrix2x4, Matrix4, Vector4};
use serde::Serialize;
use std::f64::consts::PI;

/// Boltzmann constant (J/K).
const BOLTZMANN_J_K: f64 = 1.380649e-23;

/// Geometry and materials (SI). Defaults: Table 7.3 and sec. 7.4.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MemsParams {
    /// Polysilicon Young's modulus (Pa). 120 GPa is what reproduces 2K_c = 1.1545 N/m (M1).
    pub youngs_modulus_pa: f64,
    /// Spring beam width W and thickness H (m).
    pub beam_width_m: f64,
    pub beam_thickness_m: f64,
    /// Folded-spring beam lengths L₁, L₂ (m).
    pub beam_length_1_m: f64,
    pub beam_length_2_m: f64,
    /// Central plate length, width and the structural layer thickness (m).
    pub plate_length_m: f64,
    pub plate_width_m: f64,
    pub layer_thickness_m: f64,
    /// Moving fingers used for sensing and for self-test.
    pub sensing_fingers: usize,
    pub selftest_fingers: usize,
    /// Finger total length, overlap length, width, depth and gap (m).
    pub finger_length_m: f64,
    pub finger_overlap_m: f64,
    pub finger_width_m: f64,
    pub finger_depth_m: f64,
    pub gap_m: f64,
    /// Permittivity (F/m) and polysilicon density (kg/m³).
    pub permittivity_f_m: f64,
    pub density_kg_m3: f64,
    /// Bias magnitude V_s of the half-bridge (V); the thesis does not state it (M4).
    pub supply_v: f64,
    /// Gas viscosity for squeeze-film damping (Pa s; air at 20 °C) and temperature (K).
    pub gas_viscosity_pa_s: f64,
    pub temperature_k: f64,
    /// Measurement bandwidth for the noise figure (Hz): the thesis' 700 Hz … 10 kHz requirement.
    pub bandwidth_hz: f64,
    /// Fracture strength of polysilicon (Pa), for the shock check (Sharpe et al.: 1.2–3 GPa).
    pub fracture_strength_pa: f64,
}

impl Default for MemsParams {
    fn default() -> Self {
        Self {
            youngs_modulus_pa: 120e9,
            beam_width_m: 2e-6,
            beam_thickness_m: 2e-6,
            beam_length_1_m: 150e-6,
            beam_length_2_m: 150e-6,
            plate_length_m: 624e-6,
            plate_width_m: 42.11e-6,
            layer_thickness_m: 2e-6,
            sensing_fingers: 80,
            selftest_fingers: 24,
            finger_length_m: 176e-6,
            finger_overlap_m: 141e-6,
            finger_width_m: 2e-6,
            finger_depth_m: 2e-6,
            gap_m: 2e-6,
            permittivity_f_m: 8.854e-12,
            density_kg_m3: 2330.0,
            supply_v: 5.0,
            gas_viscosity_pa_s: 1.81e-5,
            temperature_k: 293.15,
            bandwidth_hz: 10e3,
            fracture_strength_pa: 1.2e9,
        }
    }
}

/// The design numbers of sec. 7.4–7.6.
#[derive(Debug, Clone, Serialize)]
pub struct Design {
    /// Eq. 7.4, one folded spring (N/m).
    pub spring_constant_single_n_m: f64,
    /// Both springs, 2K_c (N/m).
    pub spring_constant_total_n_m: f64,
    /// Central plate + all moving fingers (kg).
    pub proof_mass_kg: f64,
    pub plate_mass_kg: f64,
    pub fingers_mass_kg: f64,
    /// Eq. 7.5 with 2K_c (Hz).
    pub resonance_hz: f64,
    /// Eq. 7.10 with 2K_c (m).
    pub displacement_50g_m: f64,
    pub displacement_150g_m: f64,
    /// Eq. 7.6 over the sensing fingers (F).
    pub capacitance_f: f64,
    /// Eq. 7.8–7.9 on the self-test fingers: voltage whose force equals m·a (V).
    pub selftest_voltage_50g_v: f64,
    pub selftest_voltage_150g_v: f64,
    /// Eq. 7.16 with 2K_c on the self-test electrodes, which carry the DC voltage (V). Below the 150 g
    /// self-test voltage: that self-test would pull the mass in (M3).
    pub pull_in_voltage_v: f64,
    /// Eq. 7.16 with 2K_c and the sensing area (V).
    pub pull_in_voltage_sensing_v: f64,
    /// Eq. 7.16 with the area of one finger, the reading that gives the thesis' 33.1 V (M3).
    pub pull_in_voltage_one_finger_v: f64,
    /// Eq. 7.17 per g at `supply_v` (V/g).
    pub sensitivity_v_per_g: f64,
    /// Output at 50 g (V).
    pub output_50g_v: f64,
    /// Supply that gives the thesis' 7.2 mV/g (V).
    pub supply_for_thesis_sensitivity_v: f64,
    /// Squeeze-film damping of the finger gaps (N s/m) and the quality factor m ω₀ / c.
    pub damping_n_s_m: f64,
    pub quality_factor: f64,
    /// Brownian (thermomechanical) noise √(4 k_B T c)/m in g/√Hz, and its rms over `bandwidth_hz` (g).
    pub noise_density_g_rt_hz: f64,
    pub noise_rms_g: f64,
    /// Bending stress at the spring roots at 150 g (guided-end beams, Pa) and its safety factor.
    pub spring_stress_150g_pa: f64,
    pub shock_safety_factor: f64,
    /// Displacement at 150 g over the pull-in travel g/3: below 1 keeps the 150 g shock off the stops.
    pub shock_travel_ratio: f64,
}

impl MemsParams {
    pub fn validate(&self) -> Result<(), InputError> {
        for (f, v) in [
            ("youngs_modulus_pa", self.youngs_modulus_pa),
            ("beam_width_m", self.beam_width_m),
            ("beam_thickness_m", self.beam_thickness_m),
            ("beam_length_1_m", self.beam_length_1_m),
            ("beam_length_2_m", self.beam_length_2_m),
            ("plate_length_m", self.plate_length_m),
            ("plate_width_m", self.plate_width_m),
            ("layer_thickness_m", self.layer_thickness_m),
            ("finger_length_m", self.finger_length_m),
            ("finger_overlap_m", self.finger_overlap_m),
            ("finger_width_m", self.finger_width_m),
            ("finger_depth_m", self.finger_depth_m),
            ("gap_m", self.gap_m),
            ("permittivity_f_m", self.permittivity_f_m),
            ("density_kg_m3", self.density_kg_m3),
            ("supply_v", self.supply_v),
            ("gas_viscosity_pa_s", self.gas_viscosity_pa_s),
            ("temperature_k", self.temperature_k),
            ("bandwidth_hz", self.bandwidth_hz),
            ("fracture_strength_pa", self.fracture_strength_pa),
            ("sensing_fingers", self.sensing_fingers as f64),
        ] {
            positive(f, v)?;
        }
        if self.finger_overlap_m > self.finger_length_m {
            return Err(InputError::Invalid {
                field: "finger_overlap_m".into(),
                reason: "the overlap cannot exceed the finger length".into(),
            });
        }
        Ok(())
    }

    /// Eq. 7.4: K_c = (π⁴/6) E W H³ / ((2L₁)³ + (2L₂)³) (N/m).
    pub fn spring_constant_single_n_m(&self) -> f64 {
        PI.powi(4) / 6.0
            * self.youngs_modulus_pa
            * self.beam_width_m
            * self.beam_thickness_m.powi(3)
            / ((2.0 * self.beam_length_1_m).powi(3) + (2.0 * self.beam_length_2_m).powi(3))
    }

    /// Total stiffness of the two springs, 2K_c (N/m).
    pub fn stiffness_n_m(&self) -> f64 {
        2.0 * self.spring_constant_single_n_m()
    }

    fn masses(&self) -> (f64, f64) {
        let plate =
            self.plate_length_m * self.plate_width_m * self.layer_thickness_m * self.density_kg_m3;
        let n = (self.sensing_fingers + self.selftest_fingers) as f64;
        let fingers = n
            * self.finger_width_m
            * self.finger_length_m
            * self.finger_depth_m
            * self.density_kg_m3;
        (plate, fingers)
    }

    /// Proof mass: central plate and every moving finger (kg).
    pub fn proof_mass_kg(&self) -> f64 {
        let (p, f) = self.masses();
        p + f
    }

    /// Overlap area of `n` fingers (m²).
    fn area_m2(&self, n: usize) -> f64 {
        n as f64 * self.finger_overlap_m * self.finger_depth_m
    }

    /// Squeeze-film damping of the finger gaps (N s/m): a long strip of width d (the finger depth)
    /// squeezing a gap g gives c = μ L (d/g)³ per side (Bao 2005, eq. 3.30 for L ≫ d); both sides of
    /// every moving finger.
    pub fn damping_n_s_m(&self) -> f64 {
        let n = (self.sensing_fingers + self.selftest_fingers) as f64;
        2.0 * n
            * self.gas_viscosity_pa_s
            * self.finger_overlap_m
            * (self.finger_depth_m / self.gap_m).powi(3)
    }

    /// The design calculation.
    pub fn design(&self) -> Result<Design> {
        self.validate()?;
        let g = STANDARD_GRAVITY_M_S2;
        let kc = self.spring_constant_single_n_m();
        let k = 2.0 * kc;
        let (plate, fingers) = self.masses();
        let m = plate + fingers;
        let w0 = (k / m).sqrt();
        let x = |a_g: f64| m * a_g * g / k;
        let eps = self.permittivity_f_m;
        let a_sense = self.area_m2(self.sensing_fingers);
        let a_test = self.area_m2(self.selftest_fingers);
        // Eq. 7.9 solved for V: ε A V² / (2 g²) = m a.
        let v_test = |a_g: f64| {
            if a_test > 0.0 {
                (2.0 * self.gap_m.powi(2) * m * a_g * g / (eps * a_test)).sqrt()
            } else {
                f64::INFINITY
            }
        };
        let pull_in = |area: f64| (8.0 * k * self.gap_m.powi(3) / (27.0 * eps * area)).sqrt();
        let per_g = g / (self.gap_m * w0 * w0); // eq. 7.15 per unit supply
        let c = self.damping_n_s_m();
        let noise = (4.0 * BOLTZMANN_J_K * self.temperature_k * c).sqrt() / m / g;
        // Each of the four beams of a folded spring takes half the travel as a guided-end beam:
        // σ = 3 E W δ / L² at its roots (W = in-plane width, bending direction).
        let stress = 3.0 * self.youngs_modulus_pa * self.beam_width_m * 0.5 * x(150.0)
            / self.beam_length_1_m.min(self.beam_length_2_m).powi(2);
        Ok(Design {
            spring_constant_single_n_m: kc,
            spring_constant_total_n_m: k,
            proof_mass_kg: m,
            plate_mass_kg: plate,
            fingers_mass_kg: fingers,
            resonance_hz: w0 / (2.0 * PI),
            displacement_50g_m: x(50.0),
            displacement_150g_m: x(150.0),
            capacitance_f: eps * a_sense / self.gap_m,
            selftest_voltage_50g_v: v_test(50.0),
            selftest_voltage_150g_v: v_test(150.0),
            pull_in_voltage_v: pull_in(a_test),
            pull_in_voltage_sensing_v: pull_in(a_sense),
            pull_in_voltage_one_finger_v: pull_in(self.area_m2(1)),
            sensitivity_v_per_g: per_g * self.supply_v,
            output_50g_v: 50.0 * per_g * self.supply_v,
            supply_for_thesis_sensitivity_v: 7.2e-3 / per_g,
            damping_n_s_m: c,
            quality_factor: m * w0 / c,
            noise_density_g_rt_hz: noise,
            noise_rms_g: noise * self.bandwidth_hz.sqrt(),
            spring_stress_150g_pa: stress,
            shock_safety_factor: self.fracture_strength_pa / stress,
            shock_travel_ratio: x(150.0) / (self.gap_m / 3.0),
        })
    }
}

/// One sample of the sensor's response.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Reading {
    /// Proof-mass displacement relative to the frame, positive for positive acceleration (m).
    pub displacement_m: f64,
    /// Sense capacitances C₁ (gap g − x) and C₂ (gap g + x) (F).
    pub c1_f: f64,
    pub c2_f: f64,
    /// Half-bridge output (C₁ − C₂)/(C₁ + C₂)·V_s (eq. 7.11), clipped to ±V_s (V).
    pub output_v: f64,
    /// Whether the proof mass sits on a mechanical stop.
    pub on_stop: bool,
}

/// The dynamic sensor: ẍ + (ω₀/Q) ẋ + ω₀² x = a (ω₀ of eq. 7.5, static x = m a / 2K_c of eq. 7.10),
/// advanced exactly for an input that varies linearly over each step (first-order hold between two
/// samples), so the 10 kHz resonance is stable at any step and a sampled smooth input does not ring it
/// as a staircase would. The stops at ±g hold the mass (inelastic contact, checked at the step ends).
#[derive(Debug, Clone)]
pub struct MemsSensor {
    k_n_m: f64,
    m_kg: f64,
    omega0: f64,
    zeta: f64,
    stop_m: f64,
    gap_m: f64,
    c0_f: f64,
    supply_v: f64,
    x: f64,
    v: f64,
    /// The step's transition (rows x, ẋ of e^{M dt}, see [`MemsSensor::step`]) and its dt.
    transition: Option<(f64, Matrix2x4<f64>)>,
}

impl MemsSensor {
    pub fn new(p: &MemsParams) -> Result<Self> {
        let d = p.design()?;
        let omega0 = 2.0 * PI * d.resonance_hz;
        Ok(Self {
            k_n_m: d.spring_constant_total_n_m,
            m_kg: d.proof_mass_kg,
            omega0,
            zeta: 0.5 / d.quality_factor,
            stop_m: p.gap_m,
            gap_m: p.gap_m,
            c0_f: d.capacitance_f,
            supply_v: p.supply_v,
            x: 0.0,
            v: 0.0,
            transition: None,
        })
    }

    /// At rest under a constant `a_m_s2`: the static displacement of eq. 7.10 (on the stop beyond it),
    /// no velocity.
    pub fn settle(&mut self, a_m_s2: f64) -> Result<Reading> {
        crate::error::finite("acceleration_m_s2", a_m_s2)?;
        self.x = a_m_s2 / (self.omega0 * self.omega0);
        self.v = 0.0;
        Ok(self.hold_on_stop())
    }

    /// (displacement, velocity) state for save/restore.
    pub fn state(&self) -> (f64, f64) {
        (self.x, self.v)
    }

    pub fn set_state(&mut self, x_m: f64, v_m_s: f64) {
        self.x = x_m;
        self.v = v_m_s;
    }

    /// Advances by `dt_s` with the input acceleration going linearly from `a_start_m_s2` to
    /// `a_end_m_s2` over the step. Exact, the standard first-order-hold discretisation: the input
    /// a = a₀ + Δa τ/dt joins the state, z = (x, ẋ, a, Δa), ż = M z with ẍ = a − 2ζω₀ẋ − ω₀²x,
    /// ȧ = Δa/dt, and z(dt) = e^{M dt} z(0). Every entry of M dt stays bounded as dt → 0, so the
    /// update has no cancellation at any step.
    pub fn step(&mut self, a_start_m_s2: f64, a_end_m_s2: f64, dt_s: f64) -> Result<Reading> {
        crate::error::finite("acceleration_m_s2", a_start_m_s2)?;
        crate::error::finite("acceleration_m_s2", a_end_m_s2)?;
        positive("dt_s", dt_s)?;
        let t = match self.transition {
            Some((h, t)) if h == dt_s => t,
            _ => {
                let (w, z) = (self.omega0, self.zeta);
                #[rustfmt::skip]
                let m = Matrix4::new(
                    0.0,          dt_s,                 0.0,  0.0,
                    -w * w * dt_s, -2.0 * z * w * dt_s, dt_s, 0.0,
                    0.0,          0.0,                  0.0,  1.0,
                    0.0,          0.0,                  0.0,  0.0,
                );
                let t = m.exp().fixed_rows::<2>(0).into_owned();
                self.transition = Some((dt_s, t));
                t
            }
        };
        let next = t * Vector4::new(self.x, self.v, a_start_m_s2, a_end_m_s2 - a_start_m_s2);
        (self.x, self.v) = (next[0], next[1]);
        Ok(self.hold_on_stop())
    }

    /// The mass held on a stop it reached (inelastic contact), and the reading.
    fn hold_on_stop(&mut self) -> Reading {
        let on_stop = self.x.abs() >= self.stop_m;
        if on_stop {
            self.x = self.x.clamp(-self.stop_m, self.stop_m);
            self.v = 0.0;
        }
        self.reading(on_stop)
    }

    fn reading(&self, on_stop: bool) -> Reading {
        // A small margin keeps the capacitances finite at the stop.
        let x = self.x.clamp(-0.999 * self.gap_m, 0.999 * self.gap_m);
        let c1 = self.c0_f * self.gap_m / (self.gap_m - x);
        let c2 = self.c0_f * self.gap_m / (self.gap_m + x);
        let out = ((c1 - c2) / (c1 + c2) * self.supply_v).clamp(-self.supply_v, self.supply_v);
        Reading {
            displacement_m: self.x,
            c1_f: c1,
            c2_f: c2,
            output_v: out,
            on_stop,
        }
    }

    /// Static stiffness and mass (N/m, kg).
    pub fn stiffness_and_mass(&self) -> (f64, f64) {
        (self.k_n_m, self.m_kg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn design_reproduces_the_printed_numbers() {
        let d = MemsParams::default().design().unwrap();
        let close = |a: f64, b: f64, tol: f64| (a / b - 1.0).abs() < tol;
        assert!(
            close(d.spring_constant_total_n_m, 1.1545, 1e-3),
            "2Kc {}",
            d.spring_constant_total_n_m
        );
        assert!(
            close(d.proof_mass_kg, 2.924e-10, 0.01),
            "m {}",
            d.proof_mass_kg
        );
        assert!(close(d.resonance_hz, 10e3, 0.01), "f0 {}", d.resonance_hz);
        assert!(close(d.displacement_50g_m, 1.242e-7, 0.01));
        assert!(close(d.displacement_150g_m, 3.73e-7, 0.01));
        assert!(
            close(d.capacitance_f, 100e-15, 0.01),
            "C {}",
            d.capacitance_f
        );
        assert!(
            close(d.selftest_voltage_50g_v, 4.37, 0.01),
            "{}",
            d.selftest_voltage_50g_v
        );
        assert!(
            close(d.selftest_voltage_150g_v, 7.58, 0.01),
            "{}",
            d.selftest_voltage_150g_v
        );
        assert!(
            close(d.pull_in_voltage_one_finger_v, 33.1, 0.01),
            "{}",
            d.pull_in_voltage_one_finger_v
        );
        assert!(close(
            d.supply_for_thesis_sensitivity_v * d.sensitivity_v_per_g
                / MemsParams::default().supply_v,
            7.2e-3,
            1e-9
        ));
    }

    /// A step of 50 g settles on the static displacement, exactly at any step size, and the 10 kHz
    /// resonance stays stable with a step 10× its period.
    #[test]
    fn exact_discretisation_settles_on_the_static_displacement() {
        let p = MemsParams::default();
        let d = p.design().unwrap();
        let a = 50.0 * STANDARD_GRAVITY_M_S2;
        for dt in [1e-7, 1e-5, 1e-3] {
            let mut s = MemsSensor::new(&p).unwrap();
            s.settle(0.0).unwrap();
            let mut r = s.step(0.0, a, dt).unwrap();
            // 30 ms: ~27 decay times 2Q/ω₀ of the squeeze-film damped resonance.
            for _ in 0..((0.03 / dt) as usize).max(30) {
                r = s.step(a, a, dt).unwrap();
            }
            assert!(
                (r.displacement_m / d.displacement_50g_m - 1.0).abs() < 1e-6,
                "dt {dt}: {}",
                r.displacement_m
            );
            assert!(
                (r.output_v / (50.0 * d.sensitivity_v_per_g) - 1.0).abs() < 1e-6,
                "V {}",
                r.output_v
            );
        }
    }

    /// The first-order hold is exact: one step along a ramp lands where 10⁴ steps along the same
    /// ramp do, and a sensor settled under its input stays put.
    #[test]
    fn a_ramp_in_one_step_equals_the_ramp_in_many() {
        let p = MemsParams::default();
        let (a0, a1, dt) = (
            -20.0 * STANDARD_GRAVITY_M_S2,
            80.0 * STANDARD_GRAVITY_M_S2,
            3e-4,
        );
        let mut one = MemsSensor::new(&p).unwrap();
        one.settle(a0).unwrap();
        one.set_state(one.state().0, 1e-3);
        let mut many = one.clone();
        let r1 = one.step(a0, a1, dt).unwrap();
        let n = 10_000;
        let mut rn = r1;
        for k in 0..n {
            let at = |i: usize| a0 + (a1 - a0) * i as f64 / n as f64;
            rn = many.step(at(k), at(k + 1), dt / n as f64).unwrap();
        }
        let (x1, xn) = (r1.displacement_m, rn.displacement_m);
        assert!((x1 - xn).abs() < 1e-9 * xn.abs(), "{x1} vs {xn}");
        assert!((one.state().1 - many.state().1).abs() < 1e-9 * many.state().1.abs());
        let mut s = MemsSensor::new(&p).unwrap();
        let settled = s.settle(a1).unwrap();
        let later = s.step(a1, a1, 1e-4).unwrap();
        assert!((later.displacement_m / settled.displacement_m - 1.0).abs() < 1e-12);
        // A step of 1e-300 s moves nothing, whatever the input does over it.
        let tiny = s.step(a1, -a1, 1e-300).unwrap();
        assert!((tiny.displacement_m / later.displacement_m - 1.0).abs() < 1e-15);
    }

    /// After many decay times on a ramp of slope ȧ the sensor follows the ramp's particular solution
    /// x = (a − 2ζȧ/ω₀)/ω₀², ẋ = ȧ/ω₀² (the analytic oracle), stepped in 1e-5 s pieces.
    #[test]
    fn a_long_ramp_is_followed_with_the_analytic_lag() {
        let p = MemsParams::default();
        let mut s = MemsSensor::new(&p).unwrap();
        s.settle(0.0).unwrap();
        let (slope, dt, n) = (1e5, 1e-5, 3000); // 30 ms, 300 m/s² at the end
        let mut r = s.step(0.0, 0.0, dt).unwrap();
        for k in 0..n {
            r = s
                .step(slope * k as f64 * dt, slope * (k + 1) as f64 * dt, dt)
                .unwrap();
        }
        let (w, z) = (s.omega0, s.zeta);
        let x = (slope * n as f64 * dt - 2.0 * z * slope / w) / (w * w);
        assert!(
            (r.displacement_m / x - 1.0).abs() < 1e-9,
            "{} vs {x}",
            r.displacement_m
        );
        assert!((s.state().1 / (slope / (w * w)) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn overload_hits_the_stop_and_saturates() {
        let p = MemsParams::default();
        let mut s = MemsSensor::new(&p).unwrap();
        let a = 5e4 * STANDARD_GRAVITY_M_S2;
        let mut r = s.step(0.0, a, 1e-6).unwrap();
        for _ in 0..1000 {
            r = s.step(a, a, 1e-6).unwrap();
        }
        assert!(r.on_stop && r.displacement_m == p.gap_m);
        assert!(r.output_v.abs() <= p.supply_v);
        assert!(s.settle(-a).unwrap().on_stop);
        assert!(s.step(f64::NAN, 0.0, 1e-6).is_err());
        assert!(s.step(0.0, f64::INFINITY, 1e-6).is_err());
        assert!(s.step(1.0, 1.0, 0.0).is_err());
    }

    #[test]
    fn bad_geometry_is_refused() {
        let p = MemsParams {
            finger_overlap_m: 1.0,
            ..MemsParams::default()
        };
        assert!(p.design().is_err());
        let p = MemsParams {
            youngs_modulus_pa: -1.0,
            ..MemsParams::default()
        };
        assert!(p
            .design()
            .unwrap_err()
            .to_string()
            .contains("youngs_modulus_pa"));
    }
}
