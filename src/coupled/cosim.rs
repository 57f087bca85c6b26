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
//! - [`Scheme::InterfaceMobility`]: as the extrapolated average, but the track integrates a proxy of
//!   each contact point, z̈ = a_free − Σ_j W_ij P_j, with its rails inside the step, from the vehicle's
//!   free contact-point acceleration a_free (every contact force zero, minus the flat profile's second
//!   time derivative) and its constant interface mobility W = B M⁻¹ Bᵀ. With a_free = 0 and W = 0 the
//!   proxy is the extrapolation z + ż (t − t₀), so one track step serves all three schemes.
use crate::coupled::flat::WheelProfile;
use crate::coupled::model::{Drive, Model, ModelConfig};
use crate::coupled::simulate::RunOptions;
use crate::coupled::statics::initial_state;
use crate::error::{positive, Error, InputError, Result};
use crate::numerics::integrate::{Rk4, System};
use crate::vehicle::NWHEELS;
use serde::Serialize;

/// Coupling scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Scheme {
    ZeroOrderHold,
    ExtrapolatedAverage,
    InterfaceMobility,
}

/// Number of extra state entries of a track unit: a proxy displacement and velocity per wheel.
pub const PROXY_STATES: usize = 2 * NWHEELS;

/// What the vehicle gives the track for one communication step, at its start t₀.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelInput {
    /// Wheelset rail positions at t₀ (m); they roll on at `speed_m_s`.
    pub x_m: [f64; 4],
    pub speed_m_s: f64,
    /// Contact-point displacement (wheel minus flat profile, m, down positive) and its rate (m/s).
    pub z_m: [f64; NWHEELS],
    pub zdot_m_s: [f64; NWHEELS],
    /// Free contact-point acceleration (m/s²) at t₀, held over the step; 0 without the mobility scheme.
    pub a_free_m_s2: [f64; NWHEELS],
    /// Second time derivative of the vehicle's own flat profile at t₀ (m/s², the term a_free
    /// subtracts); 0 for a vehicle without a flat model. Used only to rebuild the wheel acceleration.
    pub profile_accel_m_s2: [f64; NWHEELS],
    /// Interface mobility W (1/kg), 0 without the mobility scheme.
    pub mobility_1_kg: [[f64; NWHEELS]; NWHEELS],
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
    /// Peak contact-point (wheel) acceleration (g), rebuilt by the track unit at its internal steps
    /// ([`WheelAcceleration`]): the vehicle's acceleration under the applied step-averaged force
    /// alone would low-pass it.
    pub peak_wheel_accel_g: [f64; NWHEELS],
    pub steps: usize,
}

/// Internal steps per communication step h for a largest internal step dt: m = ⌈h/dt⌉ (1 for h ≤ dt),
/// so each unit integrates h in m equal steps of h/m ≤ dt.
pub fn substeps(h_s: f64, dt_s: f64) -> usize {
    (h_s / dt_s - 1e-9).ceil().max(1.0) as usize
}

/// Interface mobility W = B M⁻¹ Bᵀ of the contact points (1/kg): contact-point acceleration per unit
/// contact force. Non-zero only between the two wheels of one wheelset.
pub fn mobility(model: &Model) -> [[f64; NWHEELS]; NWHEELS] {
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
    let veh = &model.cfg.vehicle;
    let dt = 1e-7; // profile rate by central difference (the profile is C¹ in time)
    let mut z = [0.0; NWHEELS];
    let mut zd = [0.0; NWHEELS];
    for i in 0..NWHEELS {
        let r = model.irregularity(i, t_s);
        let rd = (model.irregularity(i, t_s + dt) - model.irregularity(i, t_s - dt)) / (2.0 * dt);
        z[i] = veh.contact_point(i, x) - r;
        zd[i] = veh.contact_point(i, v) - rd;
    }
    (z, zd)
}

/// Wheel flats the track unit applies itself, for a vehicle without a flat model: wheel i's
/// irregularity at rail position x is its profile at rolled arc u = x − `origin_x_m[i]` (the rail
/// position where the wheel's arc 0, the phase-0 point, touches the rail).
#[derive(Debug, Clone)]
pub struct TrackFlats {
    pub profiles: Vec<WheelProfile>,
    pub origin_x_m: [f64; NWHEELS],
}

impl TrackFlats {
    /// No flats.
    pub fn none(radius_m: f64) -> Self {
        Self {
            profiles: (0..NWHEELS)
                .map(|_| WheelProfile::new(radius_m, Vec::new(), Default::default()))
                .collect(),
            origin_x_m: [0.0; NWHEELS],
        }
    }

    /// The flats of `model`'s vehicle, placed on the rail where that model's timeline strikes them.
    pub fn of_model(model: &Model) -> Self {
        Self {
            profiles: (0..NWHEELS).map(|i| model.profile(i).clone()).collect(),
            origin_x_m: std::array::from_fn(|i| model.wheelset_x(i / 2, 0.0) + model.cfg.lead_in_m),
        }
    }

    /// Irregularity of `wheel` standing at rail position `x_m` (m).
    pub fn irregularity(&self, wheel: usize, x_m: f64) -> f64 {
        self.profiles[wheel].irregularity(x_m - self.origin_x_m[wheel])
    }
}

/// What the vehicle unit gives for the mobility scheme at `t_s` (m/s²): the free contact-point
/// acceleration a_free (every contact force zero, minus the flat profile's second time derivative)
/// and that second derivative r̈ itself (central difference). `dy` is scratch of the state length.
pub fn free_acceleration(
    model: &mut Model,
    y: &[f64],
    t_s: f64,
    dy: &mut [f64],
) -> ([f64; NWHEELS], [f64; NWHEELS]) {
    let keep = model.drive;
    model.drive = Drive::Forces([0.0; NWHEELS]);
    model.rhs(t_s, y, dy);
    model.drive = keep;
    let np = model.layout.npos();
    let dt = 1e-6;
    let r_dd: [f64; NWHEELS] = std::array::from_fn(|i| {
        let r = |t: f64| model.irregularity(i, t);
        (r(t_s + dt) - 2.0 * r(t_s) + r(t_s - dt)) / (dt * dt)
    });
    let a_free = std::array::from_fn(|i| model.cfg.vehicle.contact_point(i, &dy[np..]) - r_dd[i]);
    (a_free, r_dd)
}

/// The wheels' contact-point accelerations (m/s², down positive), rebuilt by the track unit at its
/// internal steps, where the contact force has its fine resolution:
/// a_i(t) = f_i(t) − Σ_j W_ij P_j(t), with the vehicle's free wheel acceleration f = a_free + r̈
/// (every contact force zero, no flat term: smooth) extrapolated across the step by the quadratic
/// through its last three communication points. Holding f instead errs by +1.4 % (Sun–Dhanasekar) at
/// h = 1e-4 s, as its suspension part moves within the step; the vehicle's own acceleration under
/// the step-averaged force low-passes the peak by −4 %. 0 for a vehicle that gives no mobility data.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelAcceleration {
    /// (t, f) at the last communication points, newest first; the first `len` are recorded.
    points: [(f64, [f64; NWHEELS]); 3],
    len: usize,
}

impl WheelAcceleration {
    /// Records the free wheel acceleration of the step starting at `t_s`.
    pub fn begin_step(&mut self, t_s: f64, input: &WheelInput) {
        let f = std::array::from_fn(|i| input.a_free_m_s2[i] + input.profile_accel_m_s2[i]);
        // A repeated step (after an FMU state was restored) replaces its own and later points.
        let kept = self.points[..self.len]
            .iter()
            .take_while(|(t, _)| *t >= t_s)
            .count();
        self.points.copy_within(kept..self.len, 0);
        self.len -= kept;
        self.points.copy_within(0..self.len.min(2), 1);
        self.points[0] = (t_s, f);
        self.len = (self.len + 1).min(3);
    }

    /// The accelerations at `t_s` within the step under the contact forces `p_n`; 0 for a wheel
    /// without mobility data (W_ii = 0).
    pub fn at(&self, input: &WheelInput, t_s: f64, p_n: &[f64; NWHEELS]) -> [f64; NWHEELS] {
        std::array::from_fn(|i| {
            if input.mobility_1_kg[i][i] == 0.0 {
                return 0.0;
            }
            let wp: f64 = (0..NWHEELS)
                .map(|j| input.mobility_1_kg[i][j] * p_n[j])
                .sum();
            self.free(i, t_s) - wp
        })
    }

    /// f_i at `t_s`: the Lagrange polynomial through the recorded points.
    fn free(&self, i: usize, t_s: f64) -> f64 {
        let h = self.history();
        (0..h.len())
            .map(|a| {
                let l: f64 = (0..h.len())
                    .filter(|&b| b != a)
                    .map(|b| (t_s - h[b].0) / (h[a].0 - h[b].0))
                    .product();
                l * h[a].1[i]
            })
            .sum()
    }

    /// The recorded points, newest first, for an FMU state.
    pub fn history(&self) -> &[(f64, [f64; NWHEELS])] {
        &self.points[..self.len]
    }

    /// Restores [`WheelAcceleration::history`] (at most three points, newest first).
    pub fn from_history(history: &[(f64, [f64; NWHEELS])]) -> Self {
        let len = history.len().min(3);
        let mut points = [(0.0, [0.0; NWHEELS]); 3];
        points[..len].copy_from_slice(&history[..len]);
        Self { points, len }
    }
}

#[cfg(test)]
mod wheel_acceleration_tests {
    use super::*;

    fn input(f: f64) -> WheelInput {
        WheelInput {
            x_m: [0.0; 4],
            speed_m_s: 0.0,
            z_m: [0.0; NWHEELS],
            zdot_m_s: [0.0; NWHEELS],
            a_free_m_s2: [f; NWHEELS],
            profile_accel_m_s2: [0.0; NWHEELS],
            mobility_1_kg: std::array::from_fn(|i| {
                std::array::from_fn(|j| if i == j { 1e-3 } else { 0.0 })
            }),
        }
    }

    /// The extrapolation reproduces a quadratic free acceleration exactly, and a repeated step
    /// replaces its point instead of adding one.
    #[test]
    fn quadratic_extrapolation_and_repeated_steps() {
        let f = |t: f64| 3.0 + 2.0 * t + 5.0 * t * t;
        let mut w = WheelAcceleration::default();
        for t in [0.0, 0.1, 0.2] {
            w.begin_step(t, &input(f(t)));
        }
        w.begin_step(0.2, &input(f(0.2))); // the same step again
        assert_eq!(w.history().len(), 3);
        let a = w.at(&input(f(0.2)), 0.25, &[0.0; NWHEELS])[0];
        assert!((a - f(0.25)).abs() < 1e-12, "{a} vs {}", f(0.25));
        w.begin_step(0.1, &input(f(0.1))); // back to an earlier state
        assert_eq!(w.history().len(), 2);
    }
}

/// A track unit with its contact-point proxies (the last [`PROXY_STATES`] entries of the state) that
/// accumulates the impulse of its contact forces with the RK4 stage weights.
struct TrackStep<'a> {
    model: &'a mut Model,
    input: &'a WheelInput,
    flats: Option<&'a TrackFlats>,
    t0: f64,
    stage: usize,
    dt: f64,
    impulse: [f64; NWHEELS],
}

impl System for TrackStep<'_> {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        let n = y.len() - PROXY_STATES;
        let (y, proxy) = y.split_at(n);
        let (dy, dproxy) = dy.split_at_mut(n);
        let inp = self.input;
        let x_m = inp.x_m.map(|x| x + inp.speed_m_s * (t - self.t0));
        let flats = self.flats;
        self.model.drive = Drive::Wheels {
            z_m: std::array::from_fn(|i| {
                proxy[i] - flats.map_or(0.0, |f| f.irregularity(i, x_m[i / 2]))
            }),
            zdot_m_s: [0.0; NWHEELS],
            t0_s: t,
            x_m,
            speed_m_s: inp.speed_m_s,
        };
        self.model.rhs(t, y, dy);
        let p = self.model.iface.contact_force_n;
        for i in 0..NWHEELS {
            dproxy[i] = proxy[NWHEELS + i];
            let wp: f64 = (0..NWHEELS).map(|j| inp.mobility_1_kg[i][j] * p[j]).sum();
            dproxy[NWHEELS + i] = inp.a_free_m_s2[i] - wp;
        }
        let w = [1.0, 2.0, 2.0, 1.0][self.stage % 4] * self.dt / 6.0;
        for (j, p) in self.impulse.iter_mut().zip(p) {
            *j += w * p;
        }
        self.stage += 1;
    }
}

/// Advances a track unit over [t, t + h] in `substeps` RK4 steps and returns the step-averaged contact
/// force per wheel (impulse / h with the RK4 stage weights). `y` is the track state followed by the
/// [`PROXY_STATES`] proxy entries, which start from the input's z and ż; with `flats` the track
/// subtracts those flats' irregularity from them. `each(k, forces)` sees the forces at the start of
/// every sub-step.
#[allow(clippy::too_many_arguments)]
pub fn advance_track(
    model: &mut Model,
    rk: &mut Rk4,
    y: &mut [f64],
    input: &WheelInput,
    flats: Option<&TrackFlats>,
    t: f64,
    h: f64,
    substeps: usize,
    mut each: impl FnMut(usize, &[f64; NWHEELS]),
) -> [f64; NWHEELS] {
    let n = y.len() - PROXY_STATES;
    y[n..n + NWHEELS].copy_from_slice(&input.z_m);
    y[n + NWHEELS..].copy_from_slice(&input.zdot_m_s);
    let dt = h / substeps as f64;
    let mut unit = TrackStep {
        model,
        input,
        flats,
        t0: t,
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

#[allow(clippy::too_many_arguments)] // the FMU's step: unit, integrator, state, time window, forces, probe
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
    run_partitioned_with(cfg, opts, h_s, scheme, false)
}

/// [`run_partitioned`]; with `flats_on_track` the vehicle unit has no flats and the track unit
/// applies them ([`TrackFlats`]), as it does for a vehicle without a flat model.
pub fn run_partitioned_with(
    cfg: ModelConfig,
    opts: &RunOptions,
    h_s: f64,
    scheme: Scheme,
    flats_on_track: bool,
) -> Result<CosimResult> {
    positive("communication_step_s", h_s)?;
    let substeps = substeps(h_s, opts.dt_s);
    let dt = h_s / substeps as f64;
    let mut trk = Model::new(cfg.clone());
    let track_flats = flats_on_track.then(|| TrackFlats::of_model(&trk));
    let mut veh = Model::new(ModelConfig {
        flats: if flats_on_track {
            Vec::new()
        } else {
            cfg.flats.clone()
        },
        ..cfg
    });
    let y0 = initial_state(&mut veh)?.y;
    let n = y0.len();
    let mut yt = y0.clone();
    yt.extend([0.0; PROXY_STATES]);
    let mut yv = y0;
    let (mut rkv, mut rkt) = (Rk4::new(n), Rk4::new(n + PROXY_STATES));
    // Static contact forces: the coupled right-hand side at t = 0.
    let mut scratch = vec![0.0; n];
    trk.rhs(0.0, &yt[..n], &mut scratch);
    let mut p_last = trk.iface.contact_force_n;
    let mut peak = p_last;
    let steps = (opts.duration_s / h_s).round() as usize;
    let wheel = veh.cfg.reference_wheel;
    let w = mobility(&veh);
    let np = veh.layout.npos();
    let vehicle = veh.cfg.vehicle.clone();
    let mut peak_acc = [0.0_f64; NWHEELS];
    let mut rebuild = WheelAcceleration::default();
    for s in 0..steps {
        let t = s as f64 * h_s;
        let (z_m, zd) = contact_point(&veh, &yv, t);
        let mut input = WheelInput {
            x_m: [0, 1, 2, 3].map(|w| veh.wheelset_x(w, t)),
            speed_m_s: veh.cfg.speed_m_s,
            z_m,
            zdot_m_s: [0.0; NWHEELS],
            a_free_m_s2: [0.0; NWHEELS],
            profile_accel_m_s2: [0.0; NWHEELS],
            mobility_1_kg: [[0.0; NWHEELS]; NWHEELS],
        };
        if scheme != Scheme::ZeroOrderHold {
            input.zdot_m_s = zd;
        }
        if scheme == Scheme::InterfaceMobility {
            (input.a_free_m_s2, input.profile_accel_m_s2) =
                free_acceleration(&mut veh, &yv, t, &mut scratch);
            input.mobility_1_kg = w;
            rebuild.begin_step(t, &input);
        }
        let avg = advance_track(
            &mut trk,
            &mut rkt,
            &mut yt,
            &input,
            track_flats.as_ref(),
            t,
            h_s,
            substeps,
            |k, p| {
                for (m, p) in peak.iter_mut().zip(p) {
                    *m = m.max(*p);
                }
                let tk = t + k as f64 * dt;
                for (m, a) in peak_acc.iter_mut().zip(rebuild.at(&input, tk, p)) {
                    *m = m.max(a.abs());
                }
            },
        );
        let force = match scheme {
            Scheme::ZeroOrderHold => p_last,
            Scheme::ExtrapolatedAverage | Scheme::InterfaceMobility => avg,
        };
        // The force at the end of the track step (for the next hold).
        if scheme == Scheme::ZeroOrderHold {
            trk.rhs(t + h_s, &yt[..n], &mut scratch);
            p_last = trk.iface.contact_force_n;
        }
        advance_vehicle(
            &mut veh,
            &mut rkv,
            &mut yv,
            t,
            h_s,
            substeps,
            force,
            |_, dy| {
                if scheme != Scheme::InterfaceMobility {
                    // No mobility data: the vehicle's own acceleration under the applied force.
                    for (i, m) in peak_acc.iter_mut().enumerate() {
                        *m = m.max(vehicle.contact_point(i, &dy[np..]).abs());
                    }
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
        s.duration_s = Some(0.045); // the strike is at 0.031 s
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
        let sub = substeps(h, opts.dt_s) as f64;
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

    /// Issue 13 item 8: the interface-mobility scheme at h = 1e-4 s is within 0.5 % of the monolithic
    /// impact factor and peak wheel acceleration (same internal step), on both reference cases and
    /// both settings; at h = 2e-5 s within 0.1 %.
    #[test]
    fn interface_mobility_is_within_half_a_percent_at_1e_4() {
        use crate::input::scenario::Settings;
        let mut cases = Vec::new();
        for settings in [Settings::Thesis, Settings::Converged] {
            let mut s43 = reference::section_4_3();
            let mut sd = reference::sun_dhanasekar(Law::Nonlinear, Law::Nonlinear);
            s43.settings = settings;
            sd.settings = settings;
            cases.push((format!("Sun-Dhanasekar, {settings:?}"), sd));
            cases.push((format!("sec. 4.3, {settings:?}"), s43));
        }
        for (name, s) in cases {
            let (cfg, opts) = s.build().unwrap();
            let wheel = cfg.reference_wheel;
            for (h, tol) in [(1e-4, 0.005), (2e-5, 0.001)] {
                let sub = (h / opts.dt_s - 1e-9).ceil().max(1.0);
                let o = RunOptions {
                    dt_s: h / sub,
                    record_every: 1,
                    ..opts.clone()
                };
                let mono = run(&mut Model::new(cfg.clone()), &o).unwrap().summary;
                let s5 = run_partitioned(cfg.clone(), &opts, h, Scheme::InterfaceMobility).unwrap();
                let e_if = s5.impact_factor / mono.impact_factor - 1.0;
                let e_acc = s5.peak_wheel_accel_g[wheel]
                    / mono.peak_wheel_accel_g[crate::vehicle::WHEEL_NAMES[wheel]]
                    - 1.0;
                println!(
                    "{name}, h = {h:e}: impact factor {:+.3} %, peak wheel acceleration {:+.3} %",
                    100.0 * e_if,
                    100.0 * e_acc
                );
                assert!(
                    e_if.abs() < tol && e_acc.abs() < tol,
                    "{name}, h = {h:e}: {e_if:+e}, {e_acc:+e}"
                );
            }
        }
    }

    /// Issue 13 item 3: the track applying the flat itself (vehicle without a flat model) gives the
    /// impact the vehicle-side flat gives.
    #[test]
    fn flats_applied_by_the_track_give_the_same_impact() {
        let mut s = reference::sun_dhanasekar(Law::Nonlinear, Law::Nonlinear);
        s.settings = crate::input::scenario::Settings::Thesis;
        let (cfg, opts) = s.build().unwrap();
        for scheme in [Scheme::ExtrapolatedAverage, Scheme::InterfaceMobility] {
            let veh = run_partitioned_with(cfg.clone(), &opts, 2e-5, scheme, false).unwrap();
            let trk = run_partitioned_with(cfg.clone(), &opts, 2e-5, scheme, true).unwrap();
            let e = trk.impact_factor / veh.impact_factor - 1.0;
            assert!(
                e.abs() < 1e-3 && veh.impact_factor > 2.0,
                "{scheme:?}: track-side {} vs vehicle-side {}",
                trk.impact_factor,
                veh.impact_factor
            );
        }
    }
}
