//! The RailTrack model: two Timoshenko rails on discrete pads, sleepers and ballast with the Hertz
//! contact of up to eight wheels (thesis sec. 3.3–3.5), as the track unit of the partitioned core model
//! ([`railfmu::coupled::cosim::advance_track`]). The interface contract is `fmu/INTERFACE.md`.
use railfmu::coupled::cosim::{
    advance_track, TrackFlats, WheelAcceleration, WheelInput, PROXY_STATES,
};
use railfmu::coupled::flat::{ContactInput, Flat, FlatShape, WheelProfile};
use railfmu::coupled::model::{Drive, Model, ModelConfig};
use railfmu::coupled::statics::{track_initial_state, TrackStatic};
use railfmu::numerics::integrate::Rk4;
use railfmu::vehicle::{VehicleParams, NWHEELS, WHEEL_NAMES};
use railfmu_fmi3::{Error, Result};
use railfmu_fmu_table::rail::{RailModel, RailSetup};

/// Longest communication step (s): the track extrapolates the contact points across a step.
pub const MAX_COMMUNICATION_STEP_S: f64 = 1e-3;

/// Largest contact force a step may give (N): about 100 wheel loads, far beyond the elastic Hertz
/// contact; a step that gives more is refused.
pub const MAX_CONTACT_FORCE_N: f64 = 1e7;

/// A position inactive wheels are parked at (m above the rail): never in contact.
const LIFTED_M: f64 = -1.0;

/// One wheel slot: its parameters and its inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheel {
    pub active: bool,
    /// Static load (N): the track's initial state carries it.
    pub static_load_n: f64,
    /// A flat the track applies itself (length 0 = none), for a vehicle without a flat model.
    pub flat_length_m: f64,
    /// 0 = L²/16R (eq. 3.51).
    pub flat_depth_m: f64,
    pub flat_shape: FlatShape,
    /// Rail position where the flat's centre first touches the rail (m).
    pub flat_x_m: f64,
    pub wheel_radius_m: f64,
    // Inputs.
    pub x_m: f64,
    pub z_m: f64,
    pub zdot_m_s: f64,
    pub a_free_m_s2: f64,
    pub profile_accel_m_s2: f64,
    /// Self mobility W_ii (1/kg).
    pub mobility_1_kg: f64,
}

/// The track unit.
#[derive(Clone)]
pub struct Track {
    pub setup: RailSetup,
    pub speed_m_s: f64,
    pub wheels: [Wheel; NWHEELS],
    /// Cross mobility W_LR of the two wheels of each axle (1/kg).
    pub mobility_cross_1_kg: [f64; 4],
    pub observe_x_m: f64,
    /// 1-based.
    pub observe_sleeper: i64,
    /// A parameter or a wheel position changed since the static state was solved.
    pub stale: bool,
    started: bool,
    model: Option<Model>,
    statics: Option<TrackStatic>,
    flats: Option<TrackFlats>,
    y: Vec<f64>,
    y_before: Vec<f64>,
    rk: Option<Rk4>,
    scratch: Vec<f64>,
    shape: Vec<f64>,
    dt_s: f64,
    wheel_accel: WheelAcceleration,
    // Outputs.
    pub force_n: [f64; NWHEELS],
    pub peak_n: [f64; NWHEELS],
    pub peak_accel_m_s2: [f64; NWHEELS],
    pub rail_m: [f64; NWHEELS],
    pub obs: [f64; 4],
}

impl Track {
    /// Every start value: the Table 4.3 track under the freight car's 103 kN wheels.
    pub fn new() -> Self {
        let freight = VehicleParams::freight();
        let x = [36.43, 36.43, 33.93, 33.93, 26.07, 26.07, 23.57, 23.57];
        Self {
            setup: RailSetup::default(),
            speed_m_s: 100.0 / 3.6,
            wheels: std::array::from_fn(|i| Wheel {
                active: true,
                static_load_n: 103e3,
                flat_length_m: 0.0,
                flat_depth_m: 0.0,
                flat_shape: FlatShape::Haversine,
                flat_x_m: 30.0,
                wheel_radius_m: freight.wheel_radius_m,
                x_m: x[i],
                z_m: 0.0, // the table's start value: the rest z
                zdot_m_s: 0.0,
                a_free_m_s2: 0.0,
                profile_accel_m_s2: 0.0,
                mobility_1_kg: 0.0,
            }),
            mobility_cross_1_kg: [0.0; 4],
            observe_x_m: 30.0,
            observe_sleeper: 50,
            stale: true,
            started: false,
            model: None,
            statics: None,
            flats: None,
            y: Vec::new(),
            y_before: Vec::new(),
            rk: None,
            scratch: Vec::new(),
            shape: Vec::new(),
            dt_s: 0.0,
            wheel_accel: WheelAcceleration::default(),
            force_n: [0.0; NWHEELS],
            peak_n: [0.0; NWHEELS],
            peak_accel_m_s2: [0.0; NWHEELS],
            rail_m: [0.0; NWHEELS],
            obs: [0.0; 4],
        }
    }

    /// Wheelset positions (m): an axle's active wheels must agree.
    fn axle_x(&self) -> Result<[f64; 4]> {
        let mut x = [0.0; 4];
        for (a, xa) in x.iter_mut().enumerate() {
            let (l, r) = (&self.wheels[2 * a], &self.wheels[2 * a + 1]);
            *xa = match (l.active, r.active) {
                (true, true) if (l.x_m - r.x_m).abs() > 1e-6 => {
                    return Err(Error::invalid(
                        "x",
                        format!(
                            "wheels {} and {} form one axle (slots 2k, 2k+1) and must share x, got {} and {} m",
                            WHEEL_NAMES[2 * a],
                            WHEEL_NAMES[2 * a + 1],
                            l.x_m,
                            r.x_m
                        ),
                    ))
                }
                (true, _) => l.x_m,
                (false, true) => r.x_m,
                (false, false) => self.observe_x_m, // no contact: any point on the rail
            };
        }
        Ok(x)
    }

    /// Two wheelsets cannot stand closer than their wheels' radii allow. Checked from the first
    /// doStep on: a master may send every x as 0 during initialisation (fmu-manipulation-toolbox
    /// cuts the loop there) and the real positions before the first step.
    fn check_axle_spacing(&self, x: &[f64; 4]) -> Result<()> {
        let active = |a: usize| self.wheels[2 * a].active || self.wheels[2 * a + 1].active;
        let radius = |a: usize| {
            self.wheels[2 * a]
                .wheel_radius_m
                .max(self.wheels[2 * a + 1].wheel_radius_m)
        };
        for a in (0..4).filter(|&a| active(a)) {
            for b in (a + 1..4).filter(|&b| active(b)) {
                if (x[a] - x[b]).abs() < radius(a) + radius(b) {
                    return Err(Error::StepRefused(format!(
                            "axles {} and {} stand {:.3} m apart, closer than their wheels' radii allow ({:.3} m): wheelsets cannot overlap",
                            a + 1,
                            b + 1,
                            (x[a] - x[b]).abs(),
                            radius(a) + radius(b)
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Sets wheel `wheel`'s position: before the first doStep it places the wheel (the static state
    /// follows); after it the track moves the wheel itself and the value, checked by
    /// [`Track::check_position`], is not taken (so a drifting master cannot move the wheel).
    pub fn set_position(&mut self, wheel: usize, x_m: f64) {
        if !self.started {
            self.wheels[wheel].x_m = x_m;
            self.stale = true;
        }
    }

    /// After the first doStep the track moves each wheel at `speed_m_s` itself: a set position may
    /// only confirm it (within 1 mm), never make the wheel jump along the rail.
    pub fn check_position(&self, wheel: usize, x_m: f64) -> Result<()> {
        let own = self.wheels[wheel].x_m;
        if self.started && (x_m - own).abs() > 1e-3 {
            return Err(Error::invalid(
                "x",
                format!(
                    "x_{}_m = {x_m} m after the first doStep jumps {:+.4} m from the wheel's position {own} m (the track moves each wheel at speed_m_s itself; send x0 + v t or nothing)",
                    WHEEL_NAMES[wheel],
                    x_m - own
                ),
            ));
        }
        Ok(())
    }

    /// Refuses an active wheel outside the rail at `x0 + v·dt` (m).
    fn check_on_rail(&self, len_m: f64, dt_s: f64) -> Result<()> {
        for (i, w) in self.wheels.iter().enumerate().filter(|(_, w)| w.active) {
            for x in [w.x_m, w.x_m + self.speed_m_s * dt_s] {
                if !(0.0..=len_m).contains(&x) {
                    let what = format!(
                        "wheel {} at x = {x:.4} m is outside the {len_m} m rail",
                        WHEEL_NAMES[i]
                    );
                    // Before the first step it is a bad input; during a run, a refused step.
                    return Err(if dt_s == 0.0 {
                        Error::invalid("x", format!("x_{}_m: {what}", WHEEL_NAMES[i]))
                    } else {
                        Error::StepRefused(what)
                    });
                }
            }
        }
        Ok(())
    }

    fn config(&self) -> Result<(ModelConfig, f64)> {
        let r = self.setup.resolve();
        let cfg = ModelConfig {
            vehicle: VehicleParams::freight(), // not used by the track unit
            impact_position_m: 0.5 * r.track.length_m,
            track: r.track,
            pad: r.pad,
            ballast: r.ballast,
            force_law: r.force_law,
            modes: r.modes,
            rotary_cutoff_hz: r.rotary_cutoff_hz,
            residual_flexibility: r.residual_flexibility,
            hertz_n_m15: r.hertz_n_m15,
            speed_m_s: self.speed_m_s,
            static_wheel_load_n: 1e5,
            flats: Vec::new(),
            contact_input: ContactInput::RawProfile,
            reference_wheel: 0,
            lead_in_m: 1.0,
        };
        cfg.validate().map_err(railfmu_fmu_table::config_error)?;
        let sleeper = self.observe_sleeper as usize;
        if sleeper == 0 || sleeper > cfg.track.sleepers {
            return Err(Error::invalid(
                "observe_sleeper",
                format!("sleeper {sleeper} is not in 1..={}", cfg.track.sleepers),
            ));
        }
        if !(0.0..=cfg.track.length_m).contains(&self.observe_x_m) {
            return Err(Error::invalid("observe_x_m", "outside the rail"));
        }
        Ok((cfg, r.dt_s))
    }

    fn track_flats(&self) -> Result<Option<TrackFlats>> {
        if self.wheels.iter().all(|w| w.flat_length_m == 0.0) {
            return Ok(None);
        }
        let mut profiles = Vec::with_capacity(NWHEELS);
        for (i, w) in self.wheels.iter().enumerate() {
            let flats = if w.flat_length_m > 0.0 {
                let depth = (w.flat_depth_m > 0.0).then_some(w.flat_depth_m);
                vec![Flat::new(
                    i,
                    w.flat_length_m,
                    depth,
                    0.0,
                    w.flat_shape,
                    w.wheel_radius_m,
                )
                .map_err(|e| {
                    let w = WHEEL_NAMES[i];
                    railfmu_fmu_table::flat_error(
                        &format!("flat_length_{w}_m / flat_depth_{w}_m / flat_shape_{w}"),
                        e,
                    )
                })?]
            } else {
                Vec::new()
            };
            profiles.push(WheelProfile::new(
                w.wheel_radius_m,
                flats,
                ContactInput::RawProfile,
            ));
        }
        Ok(Some(TrackFlats {
            profiles,
            origin_x_m: std::array::from_fn(|i| self.wheels[i].flat_x_m),
        }))
    }

    /// Builds the model and the static state under the wheel loads at the current positions, if
    /// anything changed since the last time.
    fn ensure_static(&mut self) -> Result<()> {
        if !self.stale && self.model.is_some() {
            return Ok(());
        }
        let (cfg, dt) = self.config()?;
        let x0 = self.axle_x()?;
        self.check_on_rail(cfg.track.length_m, 0.0)?;
        self.flats = self.track_flats()?;
        let mut m = Model::new(cfg);
        m.set_start_positions(x0);
        let loads = std::array::from_fn(|i| {
            let w = &self.wheels[i];
            if w.active {
                w.static_load_n
            } else {
                0.0
            }
        });
        let st = track_initial_state(&mut m, loads).map_err(Error::model)?;
        self.y.clear();
        self.y.extend_from_slice(&st.initial.y);
        self.y.extend([0.0; PROXY_STATES]);
        self.y_before = self.y.clone();
        self.rk = Some(Rk4::new(self.y.len()));
        self.scratch = vec![0.0; st.initial.y.len()];
        self.shape = vec![0.0; m.layout.modes];
        self.statics = Some(st);
        self.model = Some(m);
        self.dt_s = dt;
        self.stale = false;
        Ok(())
    }

    /// The contact-point displacement wheel `i` must send at rest (m), once the static state exists.
    pub fn rest_z(&self, i: usize) -> f64 {
        self.statics.as_ref().map_or(0.0, |s| s.z_m[i])
    }

    /// Its quasi-static rate while rolling (m/s).
    pub fn rest_zdot(&self, i: usize) -> f64 {
        self.statics.as_ref().map_or(0.0, |s| s.zdot_m_s[i])
    }

    fn input(&self) -> Result<WheelInput> {
        let w = &self.wheels;
        let mut mob = [[0.0; NWHEELS]; NWHEELS];
        for i in 0..NWHEELS {
            if w[i].active {
                mob[i][i] = w[i].mobility_1_kg;
                let j = i ^ 1;
                if w[j].active {
                    mob[i][j] = self.mobility_cross_1_kg[i / 2];
                }
            }
        }
        // A mobility is B M⁻¹ Bᵀ: symmetric positive semi-definite, so per axle W_LR² ≤ W_LL W_RR.
        for a in 0..4 {
            let (l, r) = (2 * a, 2 * a + 1);
            let cross = mob[l][r];
            if cross * cross > mob[l][l] * mob[r][r] * (1.0 + 1e-9) {
                return Err(Error::StepRefused(format!(
                    "mobility_cross_{}_1_kg = {cross} 1/kg with mobility_{}_1_kg = {} and mobility_{}_1_kg = {}: a mobility matrix needs W_LR^2 <= W_LL W_RR (it is B M^-1 B^T)",
                    a + 1,
                    WHEEL_NAMES[l],
                    mob[l][l],
                    WHEEL_NAMES[r],
                    mob[r][r]
                )));
            }
        }
        Ok(WheelInput {
            x_m: self.axle_x()?,
            speed_m_s: self.speed_m_s,
            z_m: std::array::from_fn(|i| if w[i].active { w[i].z_m } else { LIFTED_M }),
            zdot_m_s: std::array::from_fn(|i| if w[i].active { w[i].zdot_m_s } else { 0.0 }),
            a_free_m_s2: std::array::from_fn(|i| if w[i].active { w[i].a_free_m_s2 } else { 0.0 }),
            profile_accel_m_s2: std::array::from_fn(|i| {
                if w[i].active {
                    w[i].profile_accel_m_s2
                } else {
                    0.0
                }
            }),
            mobility_1_kg: mob,
        })
    }

    /// Outputs at `t_s` from the current state and (before the first step) the current inputs.
    fn outputs(&mut self, t_s: f64, from_inputs: bool) -> Result<()> {
        let input = self.input()?;
        let m = self.model.as_mut().expect("built");
        let n = self.scratch.len();
        let y = &self.y[..n];
        let flats = self.flats.as_ref();
        m.drive = Drive::Wheels {
            z_m: std::array::from_fn(|i| {
                input.z_m[i] - flats.map_or(0.0, |f| f.irregularity(i, input.x_m[i / 2]))
            }),
            zdot_m_s: [0.0; NWHEELS],
            t0_s: t_s,
            x_m: input.x_m,
            speed_m_s: self.speed_m_s,
        };
        m.rhs(t_s, y, &mut self.scratch);
        if from_inputs {
            self.force_n = m.iface.contact_force_n;
            self.peak_n = self.force_n;
            let mut rebuild = WheelAcceleration::default();
            rebuild.begin_step(t_s, &input);
            self.peak_accel_m_s2 = rebuild.at(&input, t_s, &self.force_n).map(f64::abs);
        }
        self.rail_m = m.iface.rail_under_wheel_m;
        let np = m.layout.npos();
        m.fill_shape(self.observe_x_m, &mut self.shape);
        let acc = |rail: usize| -> f64 {
            self.shape
                .iter()
                .zip(m.rail_q(&self.scratch[np..], rail))
                .map(|(s, q)| s * q)
                .sum()
        };
        let s = self.observe_sleeper as usize - 1;
        self.obs = [acc(0), acc(1), m.pad_forces(0)[s], m.ballast_force(y, s, 0)];
        Ok(())
    }

    /// Initialization Mode: the static state under the wheel loads and the forces the current
    /// inputs give against it.
    pub fn outputs_in_initialization(&mut self) -> Result<()> {
        self.ensure_static()?;
        self.outputs(0.0, true)
    }

    /// `fmi3ExitInitializationMode`: as in Initialization Mode, plus the stability check of the
    /// internal step (refused, with the largest stable step, rather than chosen automatically).
    pub fn initialize(&mut self) -> Result<()> {
        self.outputs_in_initialization()?;
        let m = self.model.as_mut().expect("built");
        railfmu_fmu_table::check_stable(m, &self.y[..self.scratch.len()], self.dt_s)?;
        self.started = false;
        self.wheel_accel = WheelAcceleration::default();
        Ok(())
    }

    /// One communication step.
    pub fn step(&mut self, t_s: f64, h_s: f64) -> Result<()> {
        if !self.started && self.stale {
            // Wheel positions or loads changed after initialisation, before the first step.
            self.ensure_static()?;
        }
        let input = self.input()?;
        self.check_axle_spacing(&input.x_m)?;
        self.started = true;
        let len = self.model.as_ref().expect("built").cfg.track.length_m;
        self.check_on_rail(len, h_s)?;
        let k = railfmu_fmu_table::rail::substeps(h_s, self.dt_s)?;
        let (m, rk) = (
            self.model.as_mut().expect("built"),
            self.rk.as_mut().expect("built"),
        );
        if h_s > MAX_COMMUNICATION_STEP_S * (1.0 + 1e-9) {
            return Err(Error::StepRefused(format!(
                "communication step {h_s:e} s is longer than {MAX_COMMUNICATION_STEP_S:e} s: across it the track extrapolates the contact points (fmu/INTERFACE.md, the exchange)"
            )));
        }
        // Kept to undo a refused step.
        self.y_before.copy_from_slice(&self.y);
        let accel_before = self.wheel_accel;
        let mut peak = [0.0_f64; NWHEELS];
        let mut peak_accel = [0.0_f64; NWHEELS];
        let rebuild = &mut self.wheel_accel;
        rebuild.begin_step(t_s, &input);
        let dt = h_s / k as f64;
        let avg = advance_track(
            m,
            rk,
            &mut self.y,
            &input,
            self.flats.as_ref(),
            t_s,
            h_s,
            k,
            |j, p| {
                for (a, b) in peak.iter_mut().zip(p) {
                    *a = a.max(*b);
                }
                let acc = rebuild.at(&input, t_s + j as f64 * dt, p);
                for (a, b) in peak_accel.iter_mut().zip(acc) {
                    *a = a.max(b.abs());
                }
            },
        );
        let finite = avg
            .iter()
            .chain(&peak)
            .chain(&peak_accel)
            .all(|p| p.is_finite())
            && self.y.iter().all(|v| v.is_finite());
        let worst = peak.iter().fold(0.0_f64, |a, &b| a.max(b));
        if !finite || worst > MAX_CONTACT_FORCE_N {
            self.y.copy_from_slice(&self.y_before);
            self.wheel_accel = accel_before;
            return Err(Error::StepRefused(format!(
                "the step to t = {} s gives {}: check the z, zdot, a_free and profile_accel inputs and the step size (state kept at t = {t_s} s)",
                t_s + h_s,
                if finite {
                    format!("a contact force of {worst:.3e} N, beyond the Hertz law's range ({MAX_CONTACT_FORCE_N:e} N)")
                } else {
                    "a non-finite state".into()
                }
            )));
        }
        self.force_n = avg;
        self.peak_n = peak;
        self.peak_accel_m_s2 = peak_accel;
        for w in self.wheels.iter_mut() {
            w.x_m += self.speed_m_s * h_s; // the track moves the wheels itself
        }
        self.outputs(t_s + h_s, false)
    }
}

impl Track {
    /// The state beyond the variables: whether built and started, the state vector, the outputs.
    pub fn save_state(&self, w: &mut railfmu_fmi3::bytes::Writer) {
        self.setup.save(w);
        w.bool(self.model.is_some())
            .bool(self.started)
            .f64s(&self.y);
        let rest: [f64; NWHEELS] = std::array::from_fn(|i| self.rest_z(i));
        let rest_rate: [f64; NWHEELS] = std::array::from_fn(|i| self.rest_zdot(i));
        w.f64s(&rest).f64s(&rest_rate);
        for a in [
            &self.force_n,
            &self.peak_n,
            &self.peak_accel_m_s2,
            &self.rail_m,
        ] {
            w.f64s(a);
        }
        w.f64s(&self.obs);
        let history = self.wheel_accel.history();
        w.f64s(&history.iter().map(|(t, _)| *t).collect::<Vec<_>>());
        for (_, f) in history {
            w.f64s(f);
        }
    }

    /// Restores [`Track::save_state`] after the variables were set: rebuilds the model and its static
    /// state from the parameters, then takes the saved state vector.
    pub fn load_state(&mut self, r: &mut railfmu_fmi3::bytes::Reader) -> Result<()> {
        self.setup.load(r)?;
        let built = r.bool()?;
        let started = r.bool()?;
        let y = r.f64s()?;
        let (rest, rest_rate) = (r.f64_array()?, r.f64_array()?);
        let mut outs = [[0.0; NWHEELS]; 4];
        for o in &mut outs {
            *o = r.f64_array()?;
        }
        let obs = r.f64_array()?;
        let times = r.f64s()?;
        if times.len() > 3 || !times.iter().all(|t| t.is_finite()) {
            return Err(Error::State("bad wheel-acceleration history".into()));
        }
        let mut history = Vec::with_capacity(times.len());
        for t in times {
            history.push((t, r.f64_array()?));
        }
        if built {
            self.stale = true;
            self.ensure_static()?;
            if y.len() != self.y.len() || !y.iter().all(|v| v.is_finite()) {
                return Err(Error::State(format!(
                    "{} state values, the model has {}",
                    y.len(),
                    self.y.len()
                )));
            }
            self.y = y;
            // The rest state of the original initialisation (the wheels have moved since).
            let st = self.statics.as_mut().expect("built");
            st.z_m = rest;
            st.zdot_m_s = rest_rate;
        }
        self.started = started;
        [self.force_n, self.peak_n, self.peak_accel_m_s2, self.rail_m] = outs;
        self.obs = obs;
        self.wheel_accel = WheelAcceleration::from_history(&history);
        Ok(())
    }
}

impl RailModel for Track {
    fn setup(&self) -> &RailSetup {
        &self.setup
    }
    fn setup_mut(&mut self) -> &mut RailSetup {
        self.stale = true;
        &mut self.setup
    }
}

impl Default for Track {
    fn default() -> Self {
        Self::new()
    }
}
