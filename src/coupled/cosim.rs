//! Partitioned (co-simulation) runs of the coupled model: a vehicle unit and a track unit exchange
//! data across the Hertz contact at a communication step h, exactly as the `RailVehicle` and
//! `RailTrack` FMUs do. Both units are the core [`Model`] with an external [`Drive`], so the
//! partitioned and monolithic runs share every equation.
//!
//! Schemes (validation/../notes: `shared/notes/coupling.md`):
//! - [`Scheme::ZeroOrderHold`]: the naive Jacobi exchange, both sides hold the other's value over the
//!   step. First order and biased: it injects energy across the ~1.4e9 N/m contact.
//! - [`Scheme::ExtrapolatedAverage`]: the track extrapolates each contact-point displacement with its
//!   velocity across the step and returns the step-averaged force (impulse / h, integrated with the RK4
//!   weights of its internal stages); the vehicle applies that force over the same step. Second order.
use crate::coupled::model::{Drive, Model, ModelConfig};
use crate::coupled::simulate::RunOptions;
use crate::coupled::statics::initial_state;
use crate::error::{positive, Error, InputError, Result};
use crate::numerics::integrate::{Rk4, System};
use crate::vehicle::{self, dof, NWHEELS};
use serde::Serialize;

/// Coupling scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Scheme {
    ZeroOrderHold,
    ExtrapolatedAverage,
}

/// Peaks of a partitioned run.
#[derive(Debug, Clone, Serialize)]
pub struct CosimResult {
    pub scheme: Scheme,
    pub communication_step_s: f64,
    pub internal_step_s: f64,
    /// Peak contact force of the defective wheel / static wheel load.
    pub impact_factor: f64,
    pub peak_contact_force_n: [f64; NWHEELS],
    /// Peak contact-point (wheel) acceleration (g), rebuilt at the internal steps from the vehicle's
    /// acceleration under the applied force plus the mobility times the fine-resolution force
    /// difference, a = a(P̄) − W (P(t) − P̄), W = B M⁻¹ Bᵀ: the applied step-averaged force alone would
    /// low-pass it.
    pub peak_wheel_accel_g: [f64; NWHEELS],
    pub steps: usize,
}

/// Interface mobility W = B M⁻¹ Bᵀ of the contact points (1/kg).
fn mobility(model: &Model) -> [[f64; NWHEELS]; NWHEELS] {
    let v = &model.cfg.vehicle;
    let m = v.mass_diagonal();
    let mut w = [[0.0; NWHEELS]; NWHEELS];
    for i in 0..NWHEELS {
        for j in 0..NWHEELS {
            for (a, ca) in v.contact_row(i) {
                for (b, cb) in v.contact_row(j) {
                    if a == b {
                        w[i][j] += ca * cb / m[a];
                    }
                }
            }
        }
    }
    w
}

/// The vehicle unit's outputs at `t_s`: contact-point displacement (wheel minus flat profile, m) and
/// its rate (m/s) per wheel.
pub fn contact_point(model: &Model, y: &[f64], t_s: f64) -> ([f64; NWHEELS], [f64; NWHEELS]) {
    let np = model.layout.npos();
    let (x, v) = y.split_at(np);
    let lp = model.cfg.vehicle.half_primary_gauge_m;
    let dt = 1e-7; // profile rate by central difference (the profile is C¹ in time)
    let mut z = [0.0; NWHEELS];
    let mut zd = [0.0; NWHEELS];
    for i in 0..NWHEELS {
        let w = i / 2;
        let s = vehicle::side_sign(i) * lp;
        let r = model.irregularity(i, t_s);
        let rd = (model.irregularity(i, t_s + dt) - model.irregularity(i, t_s - dt)) / (2.0 * dt);
        z[i] = x[dof::zw(w)] + s * x[dof::phi_w(w)] - r;
        zd[i] = v[dof::zw(w)] + s * v[dof::phi_w(w)] - rd;
    }
    (z, zd)
}

/// A track unit that accumulates the impulse of its contact forces with the RK4 stage weights.
struct Impulse<'a> {
    model: &'a mut Model,
    stage: usize,
    dt: f64,
    impulse: [f64; NWHEELS],
}

impl System for Impulse<'_> {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.model.rhs(t, y, dy);
        let w = [1.0, 2.0, 2.0, 1.0][self.stage % 4] * self.dt / 6.0;
        for (j, p) in self
            .impulse
            .iter_mut()
            .zip(self.model.iface.contact_force_n)
        {
            *j += w * p;
        }
        self.stage += 1;
    }
}

/// Advances a track unit (its [`Drive::Wheels`] already set) over [t, t + h] in `substeps` RK4 steps
/// and returns the step-averaged contact force per wheel (impulse / h with the RK4 stage weights).
/// `each(k, forces)` sees the forces at the start of every sub-step.
pub fn advance_track(
    model: &mut Model,
    rk: &mut Rk4,
    y: &mut [f64],
    t: f64,
    h: f64,
    substeps: usize,
    mut each: impl FnMut(usize, &[f64; NWHEELS]),
) -> [f64; NWHEELS] {
    let dt = h / substeps as f64;
    let mut unit = Impulse {
        model,
        stage: 0,
        dt,
        impulse: [0.0; NWHEELS],
    };
    for k in 0..substeps {
        rk.step(&mut unit, t + k as f64 * dt, y, dt, |u, _, _| {
            each(k, &u.model.iface.contact_force_n)
        });
    }
    unit.impulse.map(|j| j / h)
}

/// Advances a vehicle unit under the constant contact forces `forces` over [t, t + h]; `each(k, ẏ)`
/// sees the state derivative at the start of every sub-step.
pub fn advance_vehicle(
    model: &mut Model,
    rk: &mut Rk4,
    y: &mut [f64],
    t: f64,
    h: f64,
    substeps: usize,
    forces: [f64; NWHEELS],
    mut each: impl FnMut(usize, &[f64]),
) {
    let dt = h / substeps as f64;
    model.drive = Drive::Forces(forces);
    for k in 0..substeps {
        rk.step(model, t + k as f64 * dt, y, dt, |_, _, dy| each(k, dy));
    }
}

/// Runs `cfg` partitioned with communication step `h_s`. Internally each unit takes RK4 steps of
/// h/m with m = ⌈h/dt⌉ (dt = `opts.dt_s`), so for h ≤ dt the internal step is h itself.
pub fn run_partitioned(
    cfg: ModelConfig,
    opts: &RunOptions,
    h_s: f64,
    scheme: Scheme,
) -> Result<CosimResult> {
    positive("communication_step_s", h_s)?;
    let substeps = (h_s / opts.dt_s - 1e-9).ceil().max(1.0) as usize;
    let dt = h_s / substeps as f64;
    let mut veh = Model::new(cfg.clone());
    let mut trk = Model::new(cfg);
    let y0 = initial_state(&mut veh)?.y;
    let (mut yv, mut yt) = (y0.clone(), y0.clone());
    let n = yv.len();
    let (mut rkv, mut rkt) = (Rk4::new(n), Rk4::new(n));
    // Static contact forces: the coupled right-hand side at t = 0.
    let mut scratch = vec![0.0; n];
    trk.rhs(0.0, &yt, &mut scratch);
    let mut p_last = trk.iface.contact_force_n;
    let mut peak = p_last;
    let steps = (opts.duration_s / h_s).round() as usize;
    let wheel = veh.cfg.reference_wheel;
    let w = mobility(&veh);
    let np = veh.layout.npos();
    let lp = veh.cfg.vehicle.half_primary_gauge_m;
    let mut p_sub = vec![[0.0; NWHEELS]; substeps];
    let mut peak_acc = [0.0_f64; NWHEELS];
    for s in 0..steps {
        let t = s as f64 * h_s;
        let (z, zd) = contact_point(&veh, &yv, t);
        let x_m = [0, 1, 2, 3].map(|w| veh.wheelset_x(w, t));
        let zdot_m_s = if scheme == Scheme::ZeroOrderHold {
            [0.0; NWHEELS]
        } else {
            zd
        };
        trk.drive = Drive::Wheels {
            z_m: z,
            zdot_m_s,
            t0_s: t,
            x_m,
            speed_m_s: veh.cfg.speed_m_s,
        };
        let avg = advance_track(&mut trk, &mut rkt, &mut yt, t, h_s, substeps, |k, p| {
            p_sub[k] = *p;
            for (m, p) in peak.iter_mut().zip(p) {
                *m = m.max(*p);
            }
        });
        let force = match scheme {
            Scheme::ZeroOrderHold => p_last,
            Scheme::ExtrapolatedAverage => avg,
        };
        // The force at the end of the track step (for the next hold).
        trk.rhs(t + h_s, &yt, &mut scratch);
        p_last = trk.iface.contact_force_n;
        advance_vehicle(
            &mut veh,
            &mut rkv,
            &mut yv,
            t,
            h_s,
            substeps,
            force,
            |k, dy| {
                let pk = p_sub[k];
                for i in 0..NWHEELS {
                    let ws = i / 2;
                    let a =
                        dy[np + dof::zw(ws)] + vehicle::side_sign(i) * lp * dy[np + dof::phi_w(ws)];
                    let corr: f64 = (0..NWHEELS).map(|j| w[i][j] * (pk[j] - force[j])).sum();
                    peak_acc[i] = peak_acc[i].max((a - corr).abs());
                }
            },
        );
        if !yv[0].is_finite()
            || !yt[n / 2 - 1].is_finite()
            || peak.iter().any(|p| !p.is_finite() || *p > 1e9)
        {
            return Err(Error::NonFinite { time_s: t + h_s });
        }
    }
    if steps == 0 {
        return Err(InputError::Invalid {
            field: "communication_step_s".into(),
            reason: "longer than the run".into(),
        }
        .into());
    }
    Ok(CosimResult {
        scheme,
        communication_step_s: h_s,
        internal_step_s: dt,
        impact_factor: peak[wheel] / veh.cfg.static_wheel_load_n,
        peak_contact_force_n: peak,
        peak_wheel_accel_g: peak_acc.map(|a| a / crate::input::units::STANDARD_GRAVITY_M_S2),
        steps,
    })
}

/// The scenario parameters both rail FMUs (`RailVehicle`, `RailTrack`) expose, so that a pair built
/// from the same values starts from the same coupled static equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitParams {
    /// Sun–Dhanasekar vehicle (Table 4.1) instead of the freight car (Tables 3.1/4.2).
    pub sun_dhanasekar_vehicle: bool,
    /// Track of Table 4.1 instead of Table 4.3.
    pub track_4_1: bool,
    pub nonlinear_pad: bool,
    pub nonlinear_ballast: bool,
    pub speed_m_s: f64,
    pub static_wheel_load_n: f64,
    /// Deflection modes per rail.
    pub modes: f64,
    /// Internal RK4 step (s); each communication step is cut into ⌈h/dt⌉ equal sub-steps.
    pub internal_step_s: f64,
    /// Per wheel 1L…4R: flat length (m, 0 = none), depth (m, 0 = L²/16R), phase (rad).
    pub flat_length_m: [f64; NWHEELS],
    pub flat_depth_m: [f64; NWHEELS],
    pub flat_phase_rad: [f64; NWHEELS],
    /// Vehicle-table fields set explicitly (name as in [`crate::vehicle::VehicleParams`], value SI);
    /// the others come from the preset.
    pub vehicle_overrides: Vec<(String, f64)>,
}

impl Default for UnitParams {
    /// Sec. 4.3: freight car at 100 km/h, 103 kN, 50 mm × 0.35 mm flat on 1L.
    fn default() -> Self {
        let mut flat_length_m = [0.0; NWHEELS];
        let mut flat_depth_m = [0.0; NWHEELS];
        flat_length_m[0] = 0.05;
        flat_depth_m[0] = 0.35e-3;
        Self {
            sun_dhanasekar_vehicle: false,
            track_4_1: false,
            nonlinear_pad: true,
            nonlinear_ballast: true,
            speed_m_s: 100.0 / 3.6,
            static_wheel_load_n: 103e3,
            modes: 100.0,
            internal_step_s: 4.615e-5,
            flat_length_m,
            flat_depth_m,
            flat_phase_rad: [0.0; NWHEELS],
            vehicle_overrides: Vec::new(),
        }
    }
}

impl UnitParams {
    /// The model configuration, through the scenario validation (errors name the field). The FMU
    /// parameters follow the thesis' procedure (`settings = "thesis"`: full rotary inertia, 1 m
    /// lead-in) with the given modes and step.
    pub fn build(&self) -> Result<(ModelConfig, RunOptions)> {
        use std::fmt::Write;
        let law = |n: bool| if n { "nonlinear" } else { "linear" };
        let mut t = format!(
            "{}settings = \"thesis\"\ntrack = \"{}\"\npad = \"{}\"\nballast = \"{}\"\nspeed_kmh = {:?}\nstatic_wheel_load_kn = {:?}\nmodes = {}\ndt_s = {:?}\n",
            if !self.vehicle_overrides.is_empty() {
                String::new()
            } else if self.sun_dhanasekar_vehicle {
                "vehicle = \"sun-dhanasekar\"\n".into()
            } else {
                "vehicle = \"freight\"\n".into()
            },
            if self.track_4_1 { "thesis-4.1" } else { "thesis-4.3" },
            law(self.nonlinear_pad),
            law(self.nonlinear_ballast),
            self.speed_m_s * 3.6,
            self.static_wheel_load_n * 1e-3,
            self.modes.round().max(1.0) as usize,
            self.internal_step_s,
        );
        if !self.vehicle_overrides.is_empty() {
            let _ = writeln!(
                t,
                "[vehicle]\npreset = \"{}\"",
                if self.sun_dhanasekar_vehicle {
                    "sun-dhanasekar"
                } else {
                    "freight"
                }
            );
            for (k, v) in &self.vehicle_overrides {
                let _ = writeln!(t, "{k} = {v:?}");
            }
        }
        for (i, name) in vehicle::WHEEL_NAMES.iter().enumerate() {
            if self.flat_length_m[i] > 0.0 {
                let _ = write!(
                    t,
                    "[[flat]]\nwheel = \"{name}\"\nlength_mm = {:?}\nphase_deg = {:?}\n",
                    self.flat_length_m[i] * 1e3,
                    self.flat_phase_rad[i].to_degrees()
                );
                if self.flat_depth_m[i] > 0.0 {
                    let _ = writeln!(t, "depth_mm = {:?}", self.flat_depth_m[i] * 1e3);
                }
            }
        }
        Ok(crate::input::scenario::Scenario::from_toml(&t, "FMU parameters")?.build()?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coupled::simulate::run;
    use crate::input::reference;
    use crate::track::Law;

    fn sd() -> (ModelConfig, RunOptions) {
        let mut s = reference::sun_dhanasekar(Law::Nonlinear, Law::Nonlinear);
        s.settings = crate::input::scenario::Settings::Thesis;
        s.after_strike_s = None;
        s.duration_s = Some(0.03);
        s.build().unwrap()
    }

    fn monolithic_if(cfg: &ModelConfig, opts: &RunOptions, dt: f64) -> f64 {
        let o = RunOptions {
            dt_s: dt,
            record_every: 1,
            ..opts.clone()
        };
        run(&mut Model::new(cfg.clone()), &o)
            .unwrap()
            .summary
            .impact_factor
    }

    /// The extrapolated-average scheme matches the monolithic run within 2 % at h = 2e-5 s and stays
    /// close at 1e-4 s, where the naive hold is far off.
    #[test]
    fn extrapolated_average_is_accurate_where_the_naive_hold_is_not() {
        let (cfg, opts) = sd();
        let h = 2e-5;
        let mono = monolithic_if(&cfg, &opts, h);
        let s3 = run_partitioned(cfg.clone(), &opts, h, Scheme::ExtrapolatedAverage).unwrap();
        assert!(
            (s3.impact_factor / mono - 1.0).abs() < 0.02,
            "S3 {} vs {mono}",
            s3.impact_factor
        );
        let h = 1e-4;
        let sub = (h / opts.dt_s).ceil();
        let mono = monolithic_if(&cfg, &opts, h / sub);
        let s3 = run_partitioned(cfg.clone(), &opts, h, Scheme::ExtrapolatedAverage).unwrap();
        let zoh = run_partitioned(cfg, &opts, h, Scheme::ZeroOrderHold)
            .map(|r| r.impact_factor)
            .unwrap_or(f64::INFINITY);
        let (e3, e0) = (
            (s3.impact_factor / mono - 1.0).abs(),
            (zoh / mono - 1.0).abs(),
        );
        assert!(
            e3 < 0.05 && e0 > 3.0 * e3,
            "h = 1e-4: S3 error {e3}, hold error {e0}"
        );
    }
}
