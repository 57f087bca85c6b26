//! The RailVehicle model: the 17-DOF car (thesis sec. 3.2) with any number of wheel flats (sec. 3.4,
//! ch. 5), as the vehicle unit of the partitioned core model
//! ([`railfmu::coupled::cosim::advance_vehicle`]). Its rest state is the coupled static equilibrium
//! on its track parameters, so it sends RailTrack's `rest_z` by itself (`fmu/INTERFACE.md`).
use railfmu::coupled::contact::HERTZ_CONSTANT_N_M15;
use railfmu::coupled::cosim::{
    advance_vehicle, contact_point, free_acceleration, mobility, substeps,
};
use railfmu::coupled::flat::{ContactInput, Flat, FlatShape};
use railfmu::coupled::model::{Drive, Model, ModelConfig};
use railfmu::coupled::statics::initial_state;
use railfmu::input::scenario::Settings;
use railfmu::input::table::Table;
use railfmu::numerics::integrate::Rk4;
use railfmu::track::{ForceLaw, Law, TrackParams};
use railfmu::vehicle::{VehicleParams, NWHEELS};
use railfmu_fmi3::{Error, Result};

pub const NVEHICLE: usize = <VehicleParams as Table>::TABLE.len();
pub const NTRACK: usize = <TrackParams as Table>::TABLE.len();
/// Flat slots: any number of flats on any wheels, up to this many in all.
pub const MAX_FLATS: usize = 16;
/// Largest number of internal steps one `doStep` may take (bounded work).
pub const MAX_SUBSTEPS: usize = 200_000;

/// One flat slot (wheel 0 = unused).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatSlot {
    /// 1..=8 for 1L..4R, 0 = no flat.
    pub wheel: i64,
    pub length_m: f64,
    /// 0 = L²/16R (eq. 3.51).
    pub depth_m: f64,
    pub phase_rad: f64,
    pub shape: FlatShape,
}

/// The vehicle unit.
#[derive(Clone)]
pub struct Vehicle {
    pub settings: Settings,
    /// 0 = freight car (Tables 3.1/4.2), 1 = Sun–Dhanasekar (Table 4.1).
    pub vehicle_preset: usize,
    pub vehicle_overrides: [Option<f64>; NVEHICLE],
    /// 0 = Table 4.3, 1 = Table 4.1.
    pub track_preset: usize,
    pub track_overrides: [Option<f64>; NTRACK],
    pub pad: Law,
    pub ballast: Law,
    pub force_law: ForceLaw,
    pub modes: i64,
    pub internal_step_s: f64,
    pub hertz_n_m15: f64,
    pub speed_m_s: f64,
    pub static_wheel_load_n: f64,
    pub impact_position_m: f64,
    pub lead_in_m: f64,
    pub flats: [FlatSlot; MAX_FLATS],
    /// Input: contact force per wheel (N).
    pub force_n: [f64; NWHEELS],
    pub stale: bool,
    model: Option<Model>,
    y: Vec<f64>,
    dy: Vec<f64>,
    rk: Option<Rk4>,
    dt_s: f64,
    // Outputs.
    pub x_m: [f64; NWHEELS],
    pub z_m: [f64; NWHEELS],
    pub zdot_m_s: [f64; NWHEELS],
    pub accel_m_s2: [f64; NWHEELS],
    pub a_free_m_s2: [f64; NWHEELS],
    /// Second time derivative of the flat profile at the contact point (m/s²).
    pub profile_accel_m_s2: [f64; NWHEELS],
    pub mobility_1_kg: [[f64; NWHEELS]; NWHEELS],
    /// Contact forces of the rest state (N): what RailTrack's `static_load_<w>_n` should be.
    pub rest_force_n: [f64; NWHEELS],
}

impl Vehicle {
    /// Every start value: sec. 4.3 (freight car, 100 km/h, 103 kN, a 50 mm × 0.35 mm flat on 1L).
    pub fn new() -> Self {
        let none = FlatSlot {
            wheel: 0,
            length_m: 0.05,
            depth_m: 0.0,
            phase_rad: 0.0,
            shape: FlatShape::Haversine,
        };
        let mut flats = [none; MAX_FLATS];
        flats[0] = FlatSlot {
            wheel: 1,
            depth_m: 0.35e-3,
            ..none
        };
        Self {
            settings: Settings::default(),
            vehicle_preset: 0,
            vehicle_overrides: [None; NVEHICLE],
            track_preset: 0,
            track_overrides: [None; NTRACK],
            pad: Law::Nonlinear,
            ballast: Law::Nonlinear,
            force_law: ForceLaw::Tangent,
            modes: 0,
            internal_step_s: 0.0,
            hertz_n_m15: HERTZ_CONSTANT_N_M15,
            speed_m_s: 100.0 / 3.6,
            static_wheel_load_n: 103e3,
            impact_position_m: 30.0,
            lead_in_m: 1.0,
            flats,
            force_n: [103e3; NWHEELS],
            stale: true,
            model: None,
            y: Vec::new(),
            dy: Vec::new(),
            rk: None,
            dt_s: 0.0,
            x_m: [0.0; NWHEELS],
            z_m: [0.0; NWHEELS],
            zdot_m_s: [0.0; NWHEELS],
            accel_m_s2: [0.0; NWHEELS],
            a_free_m_s2: [0.0; NWHEELS],
            profile_accel_m_s2: [0.0; NWHEELS],
            mobility_1_kg: [[0.0; NWHEELS]; NWHEELS],
            rest_force_n: [0.0; NWHEELS],
        }
    }

    pub fn vehicle_preset_params(&self) -> VehicleParams {
        match self.vehicle_preset {
            1 => VehicleParams::sun_dhanasekar(),
            _ => VehicleParams::freight(),
        }
    }

    pub fn track_preset_params(&self) -> TrackParams {
        match self.track_preset {
            1 => TrackParams::thesis_4_1(),
            _ => TrackParams::thesis_4_3(),
        }
    }

    /// Effective value of vehicle-table row `k`.
    pub fn vehicle_param(&self, k: usize) -> f64 {
        self.vehicle_overrides[k]
            .unwrap_or_else(|| (VehicleParams::TABLE[k].get)(&self.vehicle_preset_params()))
    }

    /// Effective value of track-table row `k`.
    pub fn track_param(&self, k: usize) -> f64 {
        self.track_overrides[k]
            .unwrap_or_else(|| (TrackParams::TABLE[k].get)(&self.track_preset_params()))
    }

    /// The configuration in SI, validated by the core (no scenario text).
    pub fn config(&self) -> Result<(ModelConfig, f64)> {
        let mut vehicle = self.vehicle_preset_params();
        for (p, v) in VehicleParams::TABLE.iter().zip(self.vehicle_overrides) {
            if let Some(v) = v {
                (p.set)(&mut vehicle, v);
            }
        }
        let mut track = self.track_preset_params();
        for (p, v) in TrackParams::TABLE.iter().zip(self.track_overrides) {
            if let Some(v) = v {
                (p.set)(&mut track, v);
            }
        }
        let numerics = self.settings.numerics();
        let (modes0, dt0, cut0) = (numerics.modes, numerics.dt_s, numerics.rotary_cutoff_hz);
        let g_row = TrackParams::TABLE
            .iter()
            .position(|p| p.name == "rail_shear_modulus_pa")
            .expect("the track table has G");
        let r = vehicle.wheel_radius_m;
        let mut flats = Vec::new();
        for (k, f) in self.flats.iter().enumerate().filter(|(_, f)| f.wheel > 0) {
            let depth = (f.depth_m > 0.0).then_some(f.depth_m);
            let flat = Flat::new(
                (f.wheel - 1) as usize,
                f.length_m,
                depth,
                f.phase_rad,
                f.shape,
                r,
            )
            .map_err(|e| {
                let n = k + 1;
                railfmu_fmu_table::flat_error(
                    &format!("flat{n}_length_m / flat{n}_depth_m / flat{n}_shape"),
                    e,
                )
            })?;
            flats.push(flat);
        }
        let cfg = ModelConfig {
            vehicle,
            track: numerics.track(track, self.track_overrides[g_row].is_some()),
            pad: self.pad,
            ballast: self.ballast,
            force_law: self.force_law,
            modes: if self.modes > 0 {
                self.modes as usize
            } else {
                modes0
            },
            rotary_cutoff_hz: cut0,
            residual_flexibility: numerics.residual_flexibility,
            hertz_n_m15: self.hertz_n_m15,
            speed_m_s: self.speed_m_s,
            static_wheel_load_n: self.static_wheel_load_n,
            reference_wheel: flats.first().map_or(0, |f| f.wheel),
            flats,
            contact_input: ContactInput::RawProfile,
            impact_position_m: self.impact_position_m,
            lead_in_m: self.lead_in_m,
        };
        cfg.validate().map_err(railfmu_fmu_table::config_error)?;
        let dt = if self.internal_step_s > 0.0 {
            self.internal_step_s
        } else {
            dt0
        };
        Ok((cfg, dt))
    }

    fn ensure_built(&mut self) -> Result<()> {
        if !self.stale && self.model.is_some() {
            return Ok(());
        }
        let (cfg, dt) = self.config()?;
        let mut m = Model::new(cfg);
        self.y = initial_state(&mut m)
            .map_err(railfmu_fmu_table::model_error)?
            .y;
        self.dy = vec![0.0; self.y.len()];
        self.rk = Some(Rk4::new(self.y.len()));
        self.mobility_1_kg = mobility(&m);
        m.drive = Drive::Coupled;
        m.rhs(0.0, &self.y, &mut self.dy);
        self.rest_force_n = m.iface.contact_force_n;
        self.model = Some(m);
        self.dt_s = dt;
        self.stale = false;
        Ok(())
    }

    fn outputs(&mut self, t: f64) {
        let m = self.model.as_mut().expect("built");
        (self.z_m, self.zdot_m_s) = contact_point(m, &self.y, t);
        self.x_m = std::array::from_fn(|i| m.wheelset_x(i / 2, t));
        m.drive = Drive::Forces(self.force_n);
        m.rhs(t, &self.y, &mut self.dy);
        let np = m.layout.npos();
        self.accel_m_s2 = std::array::from_fn(|i| m.cfg.vehicle.contact_point(i, &self.dy[np..]));
        (self.a_free_m_s2, self.profile_accel_m_s2) =
            free_acceleration(m, &self.y, t, &mut self.dy);
    }

    /// Initialization Mode: the rest state from the parameters, and its outputs.
    pub fn outputs_in_initialization(&mut self, start: f64) -> Result<()> {
        if start != 0.0 {
            return Err(Error::invalid(
                "startTime",
                "must be 0 (the flat timeline starts at t = 0)",
            ));
        }
        self.ensure_built()?;
        self.outputs(0.0);
        Ok(())
    }

    /// `fmi3ExitInitializationMode`: as in Initialization Mode, plus the stability check.
    pub fn initialize(&mut self, start: f64) -> Result<()> {
        self.outputs_in_initialization(start)?;
        let m = self.model.as_mut().expect("built");
        railfmu_fmu_table::check_stable(m, &self.y, self.dt_s)
    }

    pub fn step(&mut self, t: f64, h: f64) -> Result<()> {
        let k = substeps(h, self.dt_s);
        if k > MAX_SUBSTEPS {
            return Err(Error::StepRefused(format!(
                "h = {h:e} s needs {k} internal steps of {:e} s (at most {MAX_SUBSTEPS} per doStep)",
                self.dt_s
            )));
        }
        let (m, rk) = (
            self.model.as_mut().expect("built"),
            self.rk.as_mut().expect("built"),
        );
        advance_vehicle(m, rk, &mut self.y, t, h, k, self.force_n, |_, _| {});
        if !self.y.iter().all(|v| v.is_finite()) {
            return Err(Error::model(format!(
                "the vehicle state became non-finite at t = {} s",
                t + h
            )));
        }
        self.outputs(t + h);
        Ok(())
    }

    /// Body coordinate `d` of the state (0 before initialisation).
    pub fn body(&self, d: usize) -> f64 {
        self.y.get(d).copied().unwrap_or(0.0)
    }

    pub fn save_state(&self, w: &mut railfmu_fmi3::bytes::Writer) {
        // Which table values were set (the variables carry the effective values).
        let set: Vec<bool> = self
            .vehicle_overrides
            .iter()
            .chain(&self.track_overrides)
            .map(Option::is_some)
            .collect();
        w.bools(&set);
        w.bool(self.model.is_some()).f64s(&self.y);
        for a in [
            &self.x_m,
            &self.z_m,
            &self.zdot_m_s,
            &self.accel_m_s2,
            &self.a_free_m_s2,
            &self.profile_accel_m_s2,
        ] {
            w.f64s(a);
        }
    }

    pub fn load_state(&mut self, r: &mut railfmu_fmi3::bytes::Reader) -> Result<()> {
        let set: [bool; NVEHICLE + NTRACK] = r.bool_array()?;
        for (o, s) in self
            .vehicle_overrides
            .iter_mut()
            .chain(self.track_overrides.iter_mut())
            .zip(set)
        {
            if !s {
                *o = None;
            }
        }
        let built = r.bool()?;
        let y = r.f64s()?;
        let mut outs = [[0.0; NWHEELS]; 6];
        for o in &mut outs {
            *o = r.f64_array()?;
        }
        if built {
            self.stale = true;
            self.ensure_built()?;
            if y.len() != self.y.len() || !y.iter().all(|v| v.is_finite()) {
                return Err(Error::State(format!(
                    "{} state values, the model has {}",
                    y.len(),
                    self.y.len()
                )));
            }
            self.y = y;
        }
        [
            self.x_m,
            self.z_m,
            self.zdot_m_s,
            self.accel_m_s2,
            self.a_free_m_s2,
            self.profile_accel_m_s2,
        ] = outs;
        Ok(())
    }
}

impl Default for Vehicle {
    fn default() -> Self {
        Self::new()
    }
}
