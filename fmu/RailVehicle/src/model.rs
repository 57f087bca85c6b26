//! The RailVehicle model: the 17-DOF car (thesis sec. 3.2) with any number of wheel flats (sec. 3.4,
//! ch. 5), as the vehicle unit of the partitioned core model
//! ([`railfmu::coupled::cosim::advance_vehicle`]). Its rest state is the coupled static equilibrium
//! on its track parameters, so it sends RailTrack's `rest_z` by itself (`fmu/INTERFACE.md`).
use railfmu::coupled::cosim::{advance_vehicle, contact_point, free_acceleration, mobility};
use railfmu::coupled::flat::{ContactInput, Flat, FlatShape};
use railfmu::coupled::model::{Drive, Model, ModelConfig};
use railfmu::coupled::statics::initial_state;
use railfmu::input::table::Table;
use railfmu::numerics::integrate::Rk4;
use railfmu::vehicle::{VehicleParams, NWHEELS};
use railfmu_fmi3::{Error, Result};
use railfmu_fmu_table::rail::{RailModel, RailSetup};

pub const NVEHICLE: usize = <VehicleParams as Table>::TABLE.len();
/// Flat slots: any number of flats on any wheels, up to this many in all.
pub const MAX_FLATS: usize = 16;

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
    /// Settings, laws, Hertz constant and the track the rest state stands on.
    pub setup: RailSetup,
    /// 0 = freight car (Tables 3.1/4.2), 1 = Sun–Dhanasekar (Table 4.1).
    pub vehicle_preset: usize,
    pub vehicle_overrides: [Option<f64>; NVEHICLE],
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
            setup: RailSetup::default(),
            vehicle_preset: 0,
            vehicle_overrides: [None; NVEHICLE],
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

    /// Effective value of vehicle-table row `k`.
    pub fn vehicle_param(&self, k: usize) -> f64 {
        self.vehicle_overrides[k]
            .unwrap_or_else(|| (VehicleParams::TABLE[k].get)(&self.vehicle_preset_params()))
    }

    /// The configuration in SI, validated by the core (no scenario text).
    pub fn config(&self) -> Result<(ModelConfig, f64)> {
        let mut vehicle = self.vehicle_preset_params();
        for (p, v) in VehicleParams::TABLE.iter().zip(self.vehicle_overrides) {
            if let Some(v) = v {
                (p.set)(&mut vehicle, v);
            }
        }
        let rs = self.setup.resolve();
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
            track: rs.track,
            pad: rs.pad,
            ballast: rs.ballast,
            force_law: rs.force_law,
            modes: rs.modes,
            rotary_cutoff_hz: rs.rotary_cutoff_hz,
            residual_flexibility: rs.residual_flexibility,
            hertz_n_m15: rs.hertz_n_m15,
            speed_m_s: self.speed_m_s,
            static_wheel_load_n: self.static_wheel_load_n,
            reference_wheel: flats.first().map_or(0, |f| f.wheel),
            flats,
            contact_input: ContactInput::RawProfile,
            impact_position_m: self.impact_position_m,
            lead_in_m: self.lead_in_m,
        };
        cfg.validate().map_err(railfmu_fmu_table::config_error)?;
        Ok((cfg, rs.dt_s))
    }

    fn ensure_built(&mut self) -> Result<()> {
        if !self.stale && self.model.is_some() {
            return Ok(());
        }
        let (cfg, dt) = self.config()?;
        let mut m = Model::new(cfg);
        self.y = initial_state(&mut m).map_err(Error::model)?.y;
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
        let k = railfmu_fmu_table::rail::substeps(h, self.dt_s)?;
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
        let set: Vec<bool> = self.vehicle_overrides.iter().map(Option::is_some).collect();
        w.bools(&set);
        self.setup.save(w);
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
        let set: [bool; NVEHICLE] = r.bool_array()?;
        for (o, s) in self.vehicle_overrides.iter_mut().zip(set) {
            if !s {
                *o = None;
            }
        }
        self.setup.load(r)?;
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

impl RailModel for Vehicle {
    fn setup(&self) -> &RailSetup {
        &self.setup
    }
    fn setup_mut(&mut self) -> &mut RailSetup {
        self.stale = true;
        &mut self.setup
    }
}

impl Default for Vehicle {
    fn default() -> Self {
        Self::new()
    }
}
