//! `RailVehicle` (the 17-DOF car with its flats, the vehicle half of the core model coupled across the
//! Hertz contact) and `MemsAccelerometer`. The track half is `fmu/RailTrack`; the contact interface is
//! `fmu/INTERFACE.md`.
use railfmu::coupled::cosim::{
    advance_vehicle, contact_point, free_acceleration, mobility, UnitParams,
};
use railfmu::coupled::model::{Drive, Model};
use railfmu::coupled::simulate::{highest_omega, STABILITY_LIMIT};
use railfmu::coupled::statics::initial_state;
use railfmu::numerics::integrate::Rk4;
use railfmu::vehicle::{dof, side_sign, VehicleParams, NWHEELS, WHEEL_NAMES};
use railfmu_fmi3::bytes::{Reader, Writer};
use railfmu_fmi3::{Causality, Error, Info, Kind, Result, Slave, Var, Variability};
use std::sync::OnceLock;

pub mod mems;

fn unknown(vr: u32, kind: &'static str) -> Error {
    Error::UnknownVariable { vr, kind }
}

fn not_initialised() -> Error {
    Error::model("the model is not initialised")
}

/// A loaded state vector must fit the rebuilt model.
fn check_len(y: &[f64], m: &Model) -> Result<()> {
    let n = m.nstate();
    if y.len() == n && y.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::State(format!(
            "{} state values, the model has {n} (or non-finite)",
            y.len()
        )))
    }
}

/// The parameters a model is built from, as bytes: a model built in Initialization Mode (outputs read
/// by the master) is kept by `fmi3ExitInitializationMode` while they are unchanged.
fn init_key(p: &UnitParams, more: impl FnOnce(&mut Writer)) -> Vec<u8> {
    let mut key = Vec::new();
    let mut w = Writer(&mut key);
    save_params(&mut w, p);
    more(&mut w);
    key
}

/// The shared parameters into an FMU state.
fn save_params(w: &mut Writer, p: &UnitParams) {
    w.bool(p.sun_dhanasekar_vehicle)
        .bool(p.track_4_1)
        .bool(p.nonlinear_pad)
        .bool(p.nonlinear_ballast)
        .f64(p.speed_m_s)
        .f64(p.static_wheel_load_n)
        .f64(p.modes)
        .f64(p.internal_step_s)
        .f64s(&p.flat_length_m)
        .f64s(&p.flat_depth_m)
        .f64s(&p.flat_phase_rad)
        .u64(p.vehicle_overrides.len() as u64);
    for (k, v) in &p.vehicle_overrides {
        w.str(k).f64(*v);
    }
}

fn load_params(r: &mut Reader) -> Result<UnitParams> {
    let mut p = UnitParams {
        sun_dhanasekar_vehicle: r.bool()?,
        track_4_1: r.bool()?,
        nonlinear_pad: r.bool()?,
        nonlinear_ballast: r.bool()?,
        speed_m_s: r.f64()?,
        static_wheel_load_n: r.f64()?,
        modes: r.f64()?,
        internal_step_s: r.f64()?,
        flat_length_m: r.f64_array()?,
        flat_depth_m: r.f64_array()?,
        flat_phase_rad: r.f64_array()?,
        vehicle_overrides: Vec::new(),
    };
    let n = r.u64()?;
    for _ in 0..n.min(vehicle_fields().len() as u64 + 1) {
        let k = r.str()?;
        if !vehicle_fields().iter().any(|f| f.0 == k) {
            return Err(Error::State(format!("unknown vehicle field `{k}`")));
        }
        p.vehicle_overrides.push((k, r.f64()?));
    }
    if n > vehicle_fields().len() as u64 {
        return Err(Error::State("too many vehicle overrides".into()));
    }
    Ok(p)
}

fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

#[allow(clippy::too_many_arguments)] // one argument per column of the variable table
fn f64var(
    name: &'static str,
    vr: u32,
    c: Causality,
    v: Variability,
    ty: &'static str,
    start: Option<f64>,
    min: Option<f64>,
    d: &'static str,
) -> Var {
    Var {
        name,
        vr,
        causality: c,
        variability: v,
        kind: Kind::Float64 {
            declared_type: ty,
            start,
            min,
            max: None,
        },
        description: d,
    }
}

fn boolvar(name: &'static str, vr: u32, c: Causality, start: bool, d: &'static str) -> Var {
    let v = if c == Causality::Parameter {
        Variability::Fixed
    } else {
        Variability::Discrete
    };
    Var {
        name,
        vr,
        causality: c,
        variability: v,
        kind: Kind::Boolean { start: Some(start) },
        description: d,
    }
}

/// Value references 0–8: time and the shared scenario parameters.
fn common_vars() -> Vec<Var> {
    use Causality::*;
    use Variability::*;
    let d = UnitParams::default();
    vec![
        f64var(
            "time",
            0,
            Independent,
            Continuous,
            "Time",
            None,
            None,
            "simulation time",
        ),
        at_most(
            f64var(
                "speed_m_s",
                1,
                Parameter,
                Fixed,
                "Velocity",
                Some(d.speed_m_s),
                Some(0.0),
                "constant forward speed",
            ),
            100.0,
        ),
        at_most(
            f64var(
                "static_wheel_load_n",
                2,
                Parameter,
                Fixed,
                "Force",
                Some(d.static_wheel_load_n),
                Some(0.0),
                "static wheel load; gravity on the vehicle masses is scaled to it",
            ),
            1e6,
        ),
        at_most(
            f64var(
                "modes",
                3,
                Parameter,
                Fixed,
                "",
                Some(d.modes),
                Some(1.0),
                "deflection modes per rail (rounded)",
            ),
            4000.0,
        ),
        at_most(
            f64var(
                "internal_step_s",
                4,
                Parameter,
                Fixed,
                "Time",
                Some(d.internal_step_s),
                Some(1e-7),
                "internal RK4 step; a communication step is cut into ceil(h/dt) sub-steps (at most 1e6); an unstable step is refused at initialization",
            ),
            1e-3,
        ),
        boolvar(
            "sun_dhanasekar_vehicle",
            5,
            Parameter,
            d.sun_dhanasekar_vehicle,
            "Table 4.1 vehicle instead of the freight car",
        ),
        boolvar(
            "track_4_1",
            6,
            Parameter,
            d.track_4_1,
            "Table 4.1 track instead of Table 4.3",
        ),
        boolvar(
            "nonlinear_pad",
            7,
            Parameter,
            d.nonlinear_pad,
            "nonlinear railpad law (eq. 3.40-3.41)",
        ),
        boolvar(
            "nonlinear_ballast",
            8,
            Parameter,
            d.nonlinear_ballast,
            "nonlinear ballast law (eq. 3.43-3.44)",
        ),
    ]
}

fn get_common(p: &UnitParams, vr: u32) -> Option<f64> {
    Some(match vr {
        1 => p.speed_m_s,
        2 => p.static_wheel_load_n,
        3 => p.modes,
        4 => p.internal_step_s,
        _ => return None,
    })
}

fn set_common(p: &mut UnitParams, vr: u32, v: f64) -> bool {
    match vr {
        1 => p.speed_m_s = v,
        2 => p.static_wheel_load_n = v,
        3 => p.modes = v,
        4 => p.internal_step_s = v,
        _ => return false,
    }
    true
}

fn common_bool(p: &UnitParams, vr: u32) -> Option<bool> {
    Some(match vr {
        5 => p.sun_dhanasekar_vehicle,
        6 => p.track_4_1,
        7 => p.nonlinear_pad,
        8 => p.nonlinear_ballast,
        _ => return None,
    })
}

fn common_bool_mut(p: &mut UnitParams, vr: u32) -> Option<&mut bool> {
    match vr {
        5 => Some(&mut p.sun_dhanasekar_vehicle),
        6 => Some(&mut p.track_4_1),
        7 => Some(&mut p.nonlinear_pad),
        8 => Some(&mut p.nonlinear_ballast),
        _ => None,
    }
}

/// The vehicle table (Tables 3.1/4.1/4.2) as (field, freight value, Sun–Dhanasekar value), in the
/// order of its value references 60, 61, …
fn vehicle_fields() -> &'static [(&'static str, f64, f64)] {
    static F: OnceLock<Vec<(&'static str, f64, f64)>> = OnceLock::new();
    F.get_or_init(|| {
        let (f, sd) = (
            serde_json::to_value(VehicleParams::freight()).expect("serialises"),
            serde_json::to_value(VehicleParams::sun_dhanasekar()).expect("serialises"),
        );
        f.as_object()
            .expect("object")
            .iter()
            .map(|(k, v)| {
                (
                    leak(k.clone()),
                    v.as_f64().expect("number"),
                    sd[k].as_f64().expect("number"),
                )
            })
            .collect()
    })
}

/// SI unit type of a vehicle-table field, from its name.
fn field_type(name: &str) -> &'static str {
    if name.ends_with("_kg_m2") {
        "Inertia"
    } else if name.ends_with("_n_s_m") {
        "Damping"
    } else if name.ends_with("_kg") {
        "Mass"
    } else if name.ends_with("_n_m") {
        "Stiffness"
    } else if name.ends_with("_m") {
        "Length"
    } else {
        ""
    }
}

const VEHICLE_VR: u32 = 60;

/// Most internal steps one `doStep` may take (bounds its work: about 46 s of simulated time at the
/// default internal step); a longer communication step is refused.
const MAX_SUBSTEPS: f64 = 1e6;

/// Internal steps for a communication step `h` at internal step `dt`: ⌈h/dt⌉, at most
/// [`MAX_SUBSTEPS`].
fn substeps(h: f64, dt: f64) -> Result<usize> {
    let n = (h / dt - 1e-9).ceil().max(1.0);
    if n > MAX_SUBSTEPS {
        return Err(Error::StepRefused(format!(
            "a communication step of {h} s takes {n:.3e} internal steps of {dt} s (at most {MAX_SUBSTEPS:e}): use shorter steps"
        )));
    }
    Ok(n as usize)
}

/// Refuses an internal step the model is unstable for (the CLI's check: RK4 at ω_max·dt below
/// [`STABILITY_LIMIT`]), naming the largest stable step.
fn check_stable(m: &mut Model, y: &[f64], dt: f64) -> Result<()> {
    let omega = highest_omega(m, 0.0, y);
    if omega * dt > STABILITY_LIMIT || !omega.is_finite() {
        return Err(Error::invalid(
            "internal_step_s",
            format!(
                "{dt:e} s is unstable for this configuration (highest frequency {:.0} Hz): use at most {:.3e} s or fewer modes",
                omega / (2.0 * std::f64::consts::PI),
                STABILITY_LIMIT / omega
            ),
        ));
    }
    Ok(())
}

/// `v` with an upper bound.
fn at_most(mut v: Var, bound: f64) -> Var {
    if let Kind::Float64 { max, .. } = &mut v.kind {
        *max = Some(bound);
    }
    v
}

/// Body outputs of the vehicle, value references 240–248.
const BODY: [(&str, usize, &str); 9] = [
    ("car_bounce_m", dof::ZC, "Length"),
    ("car_pitch_rad", dof::THETA_C, "Angle"),
    ("car_roll_rad", dof::PHI_C, "Angle"),
    ("bogie1_bounce_m", dof::zb(0), "Length"),
    ("bogie2_bounce_m", dof::zb(1), "Length"),
    ("bogie1_pitch_rad", dof::theta_b(0), "Angle"),
    ("bogie2_pitch_rad", dof::theta_b(1), "Angle"),
    ("bogie1_roll_rad", dof::phi_b(0), "Angle"),
    ("bogie2_roll_rad", dof::phi_b(1), "Angle"),
];

/// The 17-DOF car with its wheel flats.
#[derive(Clone)]
pub struct Vehicle {
    p: UnitParams,
    /// What the built model was built from (see [`init_key`]).
    init_key: Vec<u8>,
    model: Option<Model>,
    y: Vec<f64>,
    rk: Option<Rk4>,
    force: [f64; NWHEELS],
    x: [f64; NWHEELS],
    z: [f64; NWHEELS],
    zd: [f64; NWHEELS],
    acc: [f64; NWHEELS],
    /// Free contact-point acceleration and the interface mobility (fmu/INTERFACE.md).
    a_free: [f64; NWHEELS],
    mob: [[f64; NWHEELS]; NWHEELS],
}

impl Vehicle {
    fn outputs(&mut self, t: f64) {
        let m = self.model.as_mut().expect("initialised");
        let (z, zd) = contact_point(m, &self.y, t);
        self.z = z;
        self.zd = zd;
        self.x = std::array::from_fn(|i| m.wheelset_x(i / 2, t));
        let mut dy = vec![0.0; self.y.len()];
        m.drive = Drive::Forces(self.force);
        m.rhs(t, &self.y, &mut dy);
        let np = m.layout.npos();
        let lp = m.cfg.vehicle.half_primary_gauge_m;
        self.acc = std::array::from_fn(|i| {
            dy[np + dof::zw(i / 2)] + side_sign(i) * lp * dy[np + dof::phi_w(i / 2)]
        });
        self.a_free = free_acceleration(m, &self.y, t, &mut dy);
        self.mob = mobility(m);
    }
}

impl Slave for Vehicle {
    const INFO: Info = Info {
        model_identifier: "RailVehicle",
        instantiation_token: "{0b6f8a3e-2c1d-4e5f-9a7b-3c4d5e6f7a81}",
        description: "17-DOF freight car with wheel flats (thesis 3.2, 3.4); couples to RailTrack through the contact-point displacement and the contact force",
        stop_time_s: 0.1,
        step_s: 2e-5,
    };

    fn variables() -> &'static [Var] {
        static V: OnceLock<Vec<Var>> = OnceLock::new();
        V.get_or_init(|| {
            use Causality::*;
            use Variability::*;
            let d = UnitParams::default();
            let mut v = common_vars();
            for (i, w) in WHEEL_NAMES.iter().enumerate() {
                let i32_ = i as u32;
                v.push(f64var(leak(format!("flat_length_{w}_m")), 10 + i32_, Parameter, Fixed, "Length", Some(d.flat_length_m[i]), Some(0.0), "flat length on this wheel, 0 = none"));
                v.push(f64var(leak(format!("flat_depth_{w}_m")), 20 + i32_, Parameter, Fixed, "Length", Some(d.flat_depth_m[i]), Some(0.0), "flat depth, 0 = L^2/16R (eq. 3.51)"));
                v.push(f64var(leak(format!("flat_phase_{w}_rad")), 30 + i32_, Parameter, Fixed, "Angle", Some(0.0), None, "flat phase (eq. 3.52-3.53)"));
                v.push(f64var(leak(format!("contact_force_{w}_n")), 100 + i32_, Input, Continuous, "Force", Some(d.static_wheel_load_n), None, "wheel-rail contact force, held over the step (RailTrack's step average)"));
            }
            for (i, w) in WHEEL_NAMES.iter().enumerate() {
                let i32_ = i as u32;
                v.push(f64var(leak(format!("x_{w}_m")), 200 + i32_, Output, Continuous, "Length", None, None, "longitudinal position on the rail"));
                v.push(f64var(leak(format!("z_{w}_m")), 210 + i32_, Output, Continuous, "Length", None, None, "contact-point vertical displacement (wheel minus flat profile), down positive"));
                v.push(f64var(leak(format!("zdot_{w}_m_s")), 220 + i32_, Output, Continuous, "Velocity", None, None, "its rate"));
                v.push(f64var(leak(format!("axlebox_accel_{w}_m_s2")), 230 + i32_, Output, Continuous, "Acceleration", None, None, "axle-box vertical acceleration under the applied force"));
                v.push(f64var(leak(format!("a_free_{w}_m_s2")), 250 + i32_, Output, Continuous, "Acceleration", None, None, "free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free input)"));
                v.push(f64var(leak(format!("mobility_{w}_1_kg")), 260 + i32_, Output, Continuous, "", None, None, "interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility input)"));
            }
            for k in 0..4u32 {
                v.push(f64var(leak(format!("mobility_cross_{}_1_kg", k + 1)), 270 + k, Output, Continuous, "", None, None, "interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)"));
            }
            for (k, (name, _, ty)) in BODY.iter().enumerate() {
                v.push(f64var(name, 240 + k as u32, Output, Continuous, ty, None, None, "body motion"));
            }
            for (k, (name, freight, _)) in vehicle_fields().iter().enumerate() {
                v.push(f64var(name, VEHICLE_VR + k as u32, Parameter, Fixed, field_type(name), Some(*freight), None, "vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset"));
            }
            v
        })
    }

    fn new() -> Self {
        let p = UnitParams::default();
        Self {
            force: [p.static_wheel_load_n; NWHEELS],
            p,
            init_key: Vec::new(),
            model: None,
            y: Vec::new(),
            rk: None,
            x: [0.0; 8],
            z: [0.0; 8],
            zd: [0.0; 8],
            acc: [0.0; 8],
            a_free: [0.0; 8],
            mob: [[0.0; 8]; 8],
        }
    }

    fn get_f64(&self, vr: u32) -> Result<f64> {
        if let Some(v) = get_common(&self.p, vr) {
            return Ok(v);
        }
        let i = (vr % 10) as usize;
        Ok(match vr {
            10..=17 => self.p.flat_length_m[i],
            20..=27 => self.p.flat_depth_m[i],
            30..=37 => self.p.flat_phase_rad[i],
            100..=107 => self.force[i],
            200..=207 => self.x[i],
            210..=217 => self.z[i],
            220..=227 => self.zd[i],
            230..=237 => self.acc[i],
            250..=257 => self.a_free[i],
            260..=267 => self.mob[i][i],
            270..=273 => self.mob[2 * i][2 * i + 1],
            240..=248 => self
                .y
                .get(BODY[(vr - 240) as usize].1)
                .copied()
                .unwrap_or(0.0),
            _ if (VEHICLE_VR..VEHICLE_VR + vehicle_fields().len() as u32).contains(&vr) => {
                let (name, freight, sd) = vehicle_fields()[(vr - VEHICLE_VR) as usize];
                let preset = if self.p.sun_dhanasekar_vehicle {
                    sd
                } else {
                    freight
                };
                self.p
                    .vehicle_overrides
                    .iter()
                    .find(|(k, _)| k == name)
                    .map_or(preset, |(_, v)| *v)
            }
            _ => return Err(unknown(vr, "Float64")),
        })
    }

    fn set_f64(&mut self, vr: u32, v: f64) -> Result<()> {
        if set_common(&mut self.p, vr, v) {
            return Ok(());
        }
        let i = (vr % 10) as usize;
        match vr {
            10..=17 => self.p.flat_length_m[i] = v,
            20..=27 => self.p.flat_depth_m[i] = v,
            30..=37 => self.p.flat_phase_rad[i] = v,
            100..=107 => self.force[i] = v,
            _ if (VEHICLE_VR..VEHICLE_VR + vehicle_fields().len() as u32).contains(&vr) => {
                let name = vehicle_fields()[(vr - VEHICLE_VR) as usize].0;
                self.p.vehicle_overrides.retain(|(k, _)| k != name);
                self.p.vehicle_overrides.push((name.to_string(), v));
            }
            _ => return Err(unknown(vr, "settable Float64")),
        }
        Ok(())
    }

    fn get_bool(&self, vr: u32) -> Result<bool> {
        common_bool(&self.p, vr).ok_or(unknown(vr, "Boolean"))
    }

    fn set_bool(&mut self, vr: u32, v: bool) -> Result<()> {
        *common_bool_mut(&mut self.p, vr).ok_or(unknown(vr, "Boolean"))? = v;
        Ok(())
    }

    /// The static state of the configured car (the same as at `fmi3ExitInitializationMode`).
    fn outputs_in_initialization(&mut self, start: f64) -> Result<()> {
        self.initialize(start)
    }

    fn initialize(&mut self, start: f64) -> Result<()> {
        if start != 0.0 {
            return Err(Error::model(
                "the start time must be 0 (the flat timeline starts at t = 0)",
            ));
        }
        let key = init_key(&self.p, |_| {});
        if self.model.is_none() || key != self.init_key {
            let mut m = Model::new(self.p.build().map_err(Error::model)?.0);
            self.y = initial_state(&mut m).map_err(Error::model)?.y;
            check_stable(&mut m, &self.y, self.p.internal_step_s)?;
            self.rk = Some(Rk4::new(self.y.len()));
            self.model = Some(m);
            self.init_key = key;
        }
        self.outputs(0.0);
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        let (m, rk) = (
            self.model.as_mut().ok_or_else(not_initialised)?,
            self.rk.as_mut().ok_or_else(not_initialised)?,
        );
        advance_vehicle(
            m,
            rk,
            &mut self.y,
            t,
            h,
            substeps(h, self.p.internal_step_s)?,
            self.force,
            |_, _| {},
        );
        if !self.y[0].is_finite() {
            return Err(Error::model(format!(
                "the vehicle state became non-finite at t = {}",
                t + h
            )));
        }
        self.outputs(t + h);
        Ok(())
    }

    fn save(&self, out: &mut Vec<u8>) {
        let mut w = Writer(out);
        save_params(&mut w, &self.p);
        w.bool(self.model.is_some())
            .f64s(&self.y)
            .f64s(&self.force)
            .f64s(&self.x)
            .f64s(&self.z)
            .f64s(&self.zd)
            .f64s(&self.acc)
            .f64s(&self.a_free);
        for row in &self.mob {
            w.f64s(row);
        }
    }

    /// Rebuilds the core model from the parameters and takes the saved state vector.
    fn load(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = Reader(bytes);
        self.p = load_params(&mut r)?;
        let built = r.bool()?;
        self.y = r.f64s()?;
        self.force = r.f64_array()?;
        self.x = r.f64_array()?;
        self.z = r.f64_array()?;
        self.zd = r.f64_array()?;
        self.acc = r.f64_array()?;
        self.a_free = r.f64_array()?;
        for row in self.mob.iter_mut() {
            *row = r.f64_array()?;
        }
        r.finish()?;
        if built {
            let m = Model::new(self.p.build().map_err(Error::model)?.0);
            check_len(&self.y, &m)?;
            self.rk = Some(Rk4::new(self.y.len()));
            self.model = Some(m);
        }
        Ok(())
    }
}
