//! Time integration of the coupled model from its static equilibrium, with recording and the summary
//! metrics (impact factor, peaks, loss of contact).
use crate::coupled::model::Model;
use crate::coupled::statics::initial_state;
use crate::error::{Error, Result};
use crate::input::units::STANDARD_GRAVITY_M_S2;
use crate::numerics::integrate::{Rk4Nystrom, RK4_IMAG_LIMIT};
use crate::vehicle::{dof, NDOF, NWHEELS, WHEEL_NAMES};
use serde::Serialize;
use std::collections::BTreeMap;
use std::time::Instant;

/// Largest ω·dt accepted at start: RK4's limit 2√2 less a margin for the stiffening of the Hertz
/// contact and the exponential pad under impact load.
pub const STABILITY_LIMIT: f64 = 0.85 * RK4_IMAG_LIMIT;

/// How to run a simulation.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Integration step (s).
    pub dt_s: f64,
    /// Simulated time (s).
    pub duration_s: f64,
    /// Record every n-th step.
    pub record_every: usize,
    /// Sleepers (0-based) whose pad and ballast forces are recorded.
    pub observe_sleepers: Vec<usize>,
    /// Fixed rail position where rail deflection and acceleration are recorded (m).
    pub observe_x_m: f64,
}

/// Recorded time histories, one column per channel.
#[derive(Debug, Clone, Default)]
pub struct Series {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

/// Receives the recorded rows of a run as they are produced, so a caller can stream them to disk
/// instead of keeping the whole series ([`run_recording`]).
pub trait Recorder {
    /// Called once before the first row: the channel names and the number of rows to come.
    fn start(&mut self, names: &[String], rows: usize) -> Result<()>;
    /// One recorded row, in the order of the names (`t_s` first).
    fn row(&mut self, row: &[f64]) -> Result<()>;
}

impl Recorder for Series {
    fn start(&mut self, names: &[String], rows: usize) -> Result<()> {
        self.names = names.to_vec();
        self.columns = names.iter().map(|_| Vec::with_capacity(rows)).collect();
        Ok(())
    }

    fn row(&mut self, row: &[f64]) -> Result<()> {
        for (c, v) in self.columns.iter_mut().zip(row) {
            c.push(*v);
        }
        Ok(())
    }
}

impl Series {
    /// Column by name.
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// Column by name; panics with the name if absent (for channels this module always records).
    pub fn col(&self, name: &str) -> &[f64] {
        self.get(name)
            .unwrap_or_else(|| panic!("channel {name} is always recorded"))
    }

    /// Number of recorded rows.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// CSV text, every `every`-th row.
    pub fn to_csv(&self, every: usize) -> String {
        let mut s = self.names.join(",");
        s.push('\n');
        for r in (0..self.len()).step_by(every.max(1)) {
            let row: Vec<String> = self
                .columns
                .iter()
                .map(|c| format!("{:.9e}", c[r]))
                .collect();
            s.push_str(&row.join(","));
            s.push('\n');
        }
        s
    }
}

/// Headline results of one run (SI units unless the key says otherwise).
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Peak contact force of the defective wheel / static wheel load.
    pub impact_factor: f64,
    pub defective_wheel: String,
    pub peak_contact_force_n: BTreeMap<String, f64>,
    pub peak_wheel_accel_g: BTreeMap<String, f64>,
    /// Peak-to-peak vertical velocity of each wheel's contact point over the run (m/s): the
    /// velocity-change indicator feature (the integral of the axle-box acceleration across the strike).
    pub wheel_velocity_change_m_s: BTreeMap<String, f64>,
    /// Peak rail acceleration at the fixed observation point, per rail.
    pub peak_rail_accel_g: BTreeMap<String, f64>,
    /// Longest loss of contact of the defective wheel (ms).
    pub loss_of_contact_ms: f64,
    /// Dominant period of the defective wheel's contact force after the strike (ms).
    pub dominant_period_ms: f64,
    pub static_wheel_deflection_mm: f64,
    pub static_rail_deflection_mm: f64,
    pub static_residual_n: f64,
    pub highest_frequency_hz: f64,
    pub omega_dt: f64,
    pub strike_time_s: f64,
    pub dt_s: f64,
    pub modes: usize,
    pub rotation_modes: usize,
    pub steps: usize,
    pub wall_time_s: f64,
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct RunResult {
    pub summary: Summary,
    pub series: Series,
}

/// Estimates the highest angular frequency (rad/s) of the model linearised at `y0`: the larger of the
/// stiffest uncoupled rail mode and a power iteration on −M⁻¹K_t (matrix-free, by central differences).
pub fn highest_omega(model: &mut Model, t_s: f64, y0: &[f64]) -> f64 {
    let np = model.layout.npos();
    let mut yp = vec![0.0; 2 * np];
    let mut ym = vec![0.0; 2 * np];
    let mut ap = vec![0.0; 2 * np];
    let mut am = vec![0.0; 2 * np];
    let mut d: Vec<f64> = (0..np)
        .map(|i| 1.0 + 0.37 * ((i * 7919) % 13) as f64)
        .collect();
    let mut lambda = 0.0;
    for _ in 0..300 {
        let norm = d.iter().map(|x| x * x).sum::<f64>().sqrt();
        let eps = 1e-9 / norm;
        for i in 0..np {
            yp[i] = y0[i] + eps * d[i];
            ym[i] = y0[i] - eps * d[i];
        }
        model.rhs(t_s, &yp, &mut ap);
        model.rhs(t_s, &ym, &mut am);
        for i in 0..np {
            d[i] = -(ap[np + i] - am[np + i]) / (2.0 * eps * norm);
        }
        lambda = d.iter().map(|x| x * x).sum::<f64>().sqrt();
    }
    lambda.sqrt().max(model.rail_mode_omega_max())
}

/// Names of the recorded channels, in row order (`t_s` first).
pub fn channel_names(obs_sleepers: &[usize]) -> Vec<String> {
    let mut n = vec!["t_s".to_string()];
    for (prefix, unit) in [
        ("contact_force", "n"),
        ("wheel_disp", "m"),
        ("wheel_vel", "m_s"),
        ("wheel_acc", "m_s2"),
        ("rail_disp_under", "m"),
        ("rail_acc_under", "m_s2"),
    ] {
        n.extend(WHEEL_NAMES.iter().map(|w| format!("{prefix}_{w}_{unit}")));
    }
    for name in dof::NAMES {
        let unit = if name.contains("bounce") { "m" } else { "rad" };
        n.push(format!("{name}_{unit}"));
    }
    for w in 1..=4 {
        n.push(format!("wheelset{w}_roll_acc_rad_s2"));
    }
    for r in ["L", "R"] {
        n.push(format!("rail_disp_obs_{r}_m"));
        n.push(format!("rail_acc_obs_{r}_m_s2"));
    }
    for &i in obs_sleepers {
        for r in ["L", "R"] {
            n.push(format!("pad_force_s{}_{r}_n", i + 1));
            n.push(format!("ballast_force_s{}_{r}_n", i + 1));
        }
    }
    n
}

/// Runs the model from its static equilibrium for `opts.duration_s`, keeping every recorded row.
pub fn run(model: &mut Model, opts: &RunOptions) -> Result<RunResult> {
    let mut series = Series::default();
    let summary = run_recording(model, opts, &mut series)?;
    Ok(RunResult { summary, series })
}

/// Number of integration steps of a run.
pub fn step_count(opts: &RunOptions) -> usize {
    (opts.duration_s / opts.dt_s).round() as usize
}

/// [`run`] with each recorded row handed to `recorder` as it is produced; only the summary is kept,
/// so memory does not grow with the run.
pub fn run_recording(
    model: &mut Model,
    opts: &RunOptions,
    recorder: &mut dyn Recorder,
) -> Result<Summary> {
    let wall = Instant::now();
    opts.validate(&model.cfg)?;
    check_on_track(model, opts.duration_s)?;
    let init = initial_state(model)?;
    let omega = highest_omega(model, 0.0, &init.y);
    let omega_dt = omega * opts.dt_s;
    if omega_dt > STABILITY_LIMIT {
        return Err(Error::UnstableStep {
            dt_s: opts.dt_s,
            f_max_hz: omega / (2.0 * std::f64::consts::PI),
            omega_dt,
            limit: STABILITY_LIMIT,
            dt_max_s: STABILITY_LIMIT / omega,
        });
    }
    let steps = step_count(opts);
    let l = model.layout;
    let np = l.npos();
    let k = l.modes;
    let names = channel_names(&opts.observe_sleepers);
    recorder.start(&names, steps / opts.record_every.max(1) + 2)?;
    let mut acc = SummaryAccumulator::new(model, &names, opts);
    let mut row = vec![0.0; names.len()];
    let mut obs_shape = vec![0.0; k];
    model.fill_shape(opts.observe_x_m, &mut obs_shape);
    let mut y = init.y.clone();
    let mut rk = Rk4Nystrom::new(np);
    // `a`: the accelerations (the second half of ẏ).
    let record = |m: &Model, t: f64, y: &[f64], a: &[f64], row: &mut [f64]| {
        let mut c = row.iter_mut();
        let mut push = |v: f64| *c.next().expect("channel count") = v;
        push(t);
        let (x, v) = y.split_at(np);
        for p in m.iface.contact_force_n {
            push(p);
        }
        for q in [x, v, a] {
            for i in 0..NWHEELS {
                push(m.cfg.vehicle.contact_point(i, q));
            }
        }
        for z in m.iface.rail_under_wheel_m {
            push(z);
        }
        for i in 0..NWHEELS {
            let qa = m.rail_q(a, i % 2);
            push(
                m.wheelset_shape(i / 2)
                    .iter()
                    .zip(qa)
                    .map(|(s, q)| s * q)
                    .sum(),
            );
        }
        for d in x.iter().take(NDOF) {
            push(*d);
        }
        for w in 0..4 {
            push(a[dof::phi_w(w)]);
        }
        for rail in 0..2 {
            let dot = |q: &[f64]| obs_shape.iter().zip(q).map(|(s, q)| s * q).sum::<f64>();
            push(dot(m.rail_q(x, rail)));
            push(dot(m.rail_q(a, rail)));
        }
        for &i in &opts.observe_sleepers {
            for rail in 0..2 {
                push(m.pad_forces(rail)[i]);
                push(m.ballast_force(y, i, rail));
            }
        }
    };
    let every = opts.record_every.max(1);
    for n in 0..steps {
        let t = n as f64 * opts.dt_s;
        let rec = n % every == 0;
        rk.step(model, t, &mut y, opts.dt_s, |m, ys, a| {
            if rec {
                record(m, t, ys, a, &mut row);
            }
        });
        if rec {
            acc.observe(&row);
            recorder.row(&row)?;
        }
        if !y[0].is_finite() || !y[l.q(0)].is_finite() {
            return Err(Error::NonFinite {
                time_s: t + opts.dt_s,
            });
        }
    }
    let t_end = steps as f64 * opts.dt_s;
    let mut dy = vec![0.0; y.len()];
    model.rhs(t_end, &y, &mut dy);
    record(model, t_end, &y, &dy[np..], &mut row);
    acc.observe(&row);
    recorder.row(&row)?;
    Ok(acc.finish(model, &init, omega, steps, wall.elapsed().as_secs_f64()))
}

fn check_on_track(model: &Model, duration_s: f64) -> Result<()> {
    let len = model.cfg.track.length_m;
    let margin = 2.0_f64.min(0.05 * len);
    for w in 0..4 {
        for t in [0.0, duration_s] {
            let x = model.wheelset_x(w, t);
            if x < margin || x > len - margin {
                return Err(Error::OffTrack {
                    wheel: format!("wheelset {}", w + 1),
                    x_m: x,
                    min_m: margin,
                    max_m: len - margin,
                });
            }
        }
    }
    Ok(())
}

/// Period (ms) of the strongest spectral line of `signal` between `f_lo` and `f_hi` Hz.
pub fn dominant_period_ms(
    t: &[f64],
    signal: &[f64],
    from_s: f64,
    window_s: f64,
    f_lo: f64,
    f_hi: f64,
) -> f64 {
    let idx: Vec<usize> = (0..t.len())
        .filter(|&i| t[i] >= from_s && t[i] <= from_s + window_s)
        .collect();
    if idx.len() < 8 {
        return f64::NAN;
    }
    let mean = idx.iter().map(|&i| signal[i]).sum::<f64>() / idx.len() as f64;
    let (mut best_f, mut best) = (f64::NAN, -1.0);
    let mut f = f_lo;
    while f <= f_hi {
        let w = 2.0 * std::f64::consts::PI * f;
        let (mut re, mut im) = (0.0, 0.0);
        for &i in &idx {
            let s = signal[i] - mean;
            re += s * (w * t[i]).cos();
            im += s * (w * t[i]).sin();
        }
        let mag = re * re + im * im;
        if mag > best {
            best = mag;
            best_f = f;
        }
        f += 1.0;
    }
    1e3 / best_f
}

/// Spectral window of the dominant period after the strike (s), and the closest spacing of the samples
/// kept for it (s): every sample at dt >= 1 µs, so the window holds at most 30 001 of them.
const PERIOD_WINDOW_S: f64 = 0.03;
const PERIOD_SAMPLE_SPACING_S: f64 = 1e-6;

/// The summary metrics, gathered row by row (running peaks, ranges and the loss-of-contact run), so a
/// run needs none of its series to summarise it.
struct SummaryAccumulator {
    /// Column of each wheel's contact force, velocity and acceleration, and of the rail accelerations
    /// at the observation point.
    force: [usize; NWHEELS],
    vel: [usize; NWHEELS],
    acc: [usize; NWHEELS],
    rail_acc: [usize; 2],
    rail_under: usize,
    defective: usize,
    peak_force: [f64; NWHEELS],
    static_acc: [f64; NWHEELS],
    peak_acc_dev: [f64; NWHEELS],
    vel_range: [(f64, f64); NWHEELS],
    peak_rail_acc: [f64; 2],
    static_rail_under_m: f64,
    contact_run: usize,
    longest_contact_loss: usize,
    rows: usize,
    strike_s: f64,
    dt_s: f64,
    dt_rec_s: f64,
    /// Defective wheel's contact force in the spectral window: (t, P).
    window: Vec<(f64, f64)>,
}

impl SummaryAccumulator {
    fn new(model: &Model, names: &[String], opts: &RunOptions) -> Self {
        let col = |n: String| {
            names
                .iter()
                .position(|c| *c == n)
                .unwrap_or_else(|| panic!("channel {n} is always recorded"))
        };
        let per_wheel = |prefix: &str, unit: &str| {
            std::array::from_fn(|i| col(format!("{prefix}_{}_{unit}", WHEEL_NAMES[i])))
        };
        let defective = model.cfg.reference_wheel;
        let dt_rec_s = opts.dt_s * opts.record_every.max(1) as f64;
        let window_rows = (PERIOD_WINDOW_S / dt_rec_s.max(PERIOD_SAMPLE_SPACING_S)).ceil() as usize;
        Self {
            force: per_wheel("contact_force", "n"),
            vel: per_wheel("wheel_vel", "m_s"),
            acc: per_wheel("wheel_acc", "m_s2"),
            rail_acc: [
                col("rail_acc_obs_L_m_s2".into()),
                col("rail_acc_obs_R_m_s2".into()),
            ],
            rail_under: col(format!("rail_disp_under_{}_m", WHEEL_NAMES[defective])),
            defective,
            peak_force: [0.0; NWHEELS],
            static_acc: [0.0; NWHEELS],
            peak_acc_dev: [0.0; NWHEELS],
            vel_range: [(f64::INFINITY, f64::NEG_INFINITY); NWHEELS],
            peak_rail_acc: [0.0; 2],
            static_rail_under_m: 0.0,
            contact_run: 0,
            longest_contact_loss: 0,
            rows: 0,
            strike_s: model.strike_time_s(),
            dt_s: opts.dt_s,
            dt_rec_s,
            window: Vec::with_capacity(window_rows + 2),
        }
    }

    /// Takes one recorded row into the running metrics (no allocation: the window is preallocated).
    fn observe(&mut self, row: &[f64]) {
        if self.rows == 0 {
            self.static_acc = self.acc.map(|c| row[c]);
            self.static_rail_under_m = row[self.rail_under];
        }
        self.rows += 1;
        for i in 0..NWHEELS {
            self.peak_force[i] = self.peak_force[i].max(row[self.force[i]].abs());
            let dev = (row[self.acc[i]] - self.static_acc[i]).abs();
            self.peak_acc_dev[i] = self.peak_acc_dev[i].max(dev);
            let (lo, hi) = self.vel_range[i];
            let v = row[self.vel[i]];
            self.vel_range[i] = (lo.min(v), hi.max(v));
        }
        for r in 0..2 {
            self.peak_rail_acc[r] = self.peak_rail_acc[r].max(row[self.rail_acc[r]].abs());
        }
        let (t, p) = (row[0], row[self.force[self.defective]]);
        self.contact_run = if p <= 0.0 { self.contact_run + 1 } else { 0 };
        self.longest_contact_loss = self.longest_contact_loss.max(self.contact_run);
        let spaced = self
            .window
            .last()
            .is_none_or(|&(tl, _)| t - tl >= PERIOD_SAMPLE_SPACING_S * (1.0 - 1e-9));
        if t >= self.strike_s
            && t <= self.strike_s + PERIOD_WINDOW_S
            && spaced
            && self.window.len() < self.window.capacity()
        {
            self.window.push((t, p));
        }
    }

    fn finish(
        self,
        model: &Model,
        init: &crate::coupled::statics::InitialState,
        omega: f64,
        steps: usize,
        wall: f64,
    ) -> Summary {
        let by_wheel = |v: [f64; NWHEELS]| -> BTreeMap<String, f64> {
            WHEEL_NAMES
                .iter()
                .zip(v)
                .map(|(w, x)| (w.to_string(), x))
                .collect()
        };
        let defective = self.defective;
        let dname = WHEEL_NAMES[defective];
        let (t, force): (Vec<f64>, Vec<f64>) = self.window.iter().copied().unzip();
        let static_wheel = model.cfg.vehicle.contact_point(defective, &init.y);
        Summary {
            impact_factor: self.peak_force[defective] / model.cfg.static_wheel_load_n,
            defective_wheel: dname.to_string(),
            peak_contact_force_n: by_wheel(self.peak_force),
            peak_wheel_accel_g: by_wheel(self.peak_acc_dev.map(|a| a / STANDARD_GRAVITY_M_S2)),
            wheel_velocity_change_m_s: by_wheel(self.vel_range.map(|(lo, hi)| hi - lo)),
            peak_rail_accel_g: ["L", "R"]
                .iter()
                .zip(self.peak_rail_acc)
                .map(|(r, a)| (r.to_string(), a / STANDARD_GRAVITY_M_S2))
                .collect(),
            loss_of_contact_ms: self.longest_contact_loss as f64 * self.dt_rec_s * 1e3,
            dominant_period_ms: dominant_period_ms(
                &t,
                &force,
                self.strike_s,
                PERIOD_WINDOW_S,
                100.0,
                3000.0,
            ),
            static_wheel_deflection_mm: static_wheel * 1e3,
            static_rail_deflection_mm: self.static_rail_under_m * 1e3,
            static_residual_n: init.static_residual_n,
            highest_frequency_hz: omega / (2.0 * std::f64::consts::PI),
            omega_dt: omega * self.dt_s,
            strike_time_s: self.strike_s,
            dt_s: self.dt_s,
            modes: model.layout.modes,
            rotation_modes: model.layout.rot,
            steps,
            wall_time_s: wall,
        }
    }
}
