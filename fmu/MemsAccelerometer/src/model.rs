//! `MemsAccelerometer`: the dynamic MEMS sensor of `railfmu::mems` for its FMI 3.0 Co-Simulation FMU.
//! Input: axle-box acceleration (m/s²) at the communication points, taken as linear between them (the
//! sensor is discretised exactly for that interpolant, so it lags the input by one communication
//! step); steps above [`MAX_STEP_S`] are refused. Outputs: proof-mass displacement, sense
//! capacitances, bridge output voltage, stop contact, and the flat indicator.
use railfmu::indicator::{Bound, Features, Fits, LoadCase, RevolutionMonitor};
use railfmu::mems::{MemsParams, MemsSensor};
use railfmu_fmi3::bytes::{Reader, Writer};
use railfmu_fmi3::{Causality::*, EnumType, Error, Info, Kind, Result, Slave, Var, Variability::*};

#[allow(clippy::too_many_arguments)] // one argument per column of the variable table
const fn f64v(
    name: &'static str,
    vr: u32,
    causality: railfmu_fmi3::Causality,
    variability: railfmu_fmi3::Variability,
    declared_type: &'static str,
    start: Option<f64>,
    (min, max): (Option<f64>, Option<f64>),
    description: &'static str,
) -> Var {
    Var {
        name,
        vr,
        causality,
        variability,
        kind: Kind::Float64 {
            declared_type,
            start,
            min,
            max,
        },
        description,
    }
}

/// What `flat_length_estimate_mm` is.
pub static ESTIMATE_STATUS: EnumType = EnumType {
    name: "EstimateStatus",
    description: "meaning of the flat-length estimate",
    items: &[
        ("no_estimate_yet", 1, "no revolution window has closed yet, or the speed is outside the calibrated speeds: the estimate is -1"),
        ("at_most", 2, "below the model at the shortest calibrated length: the flat is at most this length (30 mm)"),
        ("at_least", 3, "above the model at the longest calibrated length: the flat is at least this length (80 mm)"),
        ("estimate", 4, "a length inside the calibrated range"),
    ],
};

/// Largest communication step (s): the interval over which the input is interpolated linearly. At it,
/// the measured errors of `step_accuracy` (tests) stay within the tolerances the documentation
/// states; a larger step is refused with this number in the message.
pub const MAX_STEP_S: f64 = 1e-4;

/// Longest interval between two looks of the indicator at the sensor output (s): a twentieth of the
/// 10 kHz resonance period.
const MONITOR_STEP_S: f64 = 5e-6;

const NONE: (Option<f64>, Option<f64>) = (None, None);

/// The variable table: drives get/set and `modelDescription/MemsAccelerometer.xml`.
pub static VARIABLES: [Var; 17] = [
    f64v("time", 0, Independent, Continuous, "Time", None, NONE, "simulation time"),
    f64v("supply_v", 1, Parameter, Fixed, "Voltage", Some(5.0), (Some(0.1), Some(10.0)), "half-bridge bias V_s (eq. 7.11); the sensitivity is proportional to it (eq. 7.17: 1.245 mV/g per volt)"),
    f64v("accel_m_s2", 2, Input, Continuous, "Acceleration", Some(0.0), (Some(-1e6), Some(1e6)), "axle-box acceleration along the sense axis at the communication point, taken as linear between points; the mechanical stop is at about 803 g"),
    f64v("displacement_m", 3, Output, Continuous, "Length", None, NONE, "proof-mass displacement relative to the frame, positive for positive acceleration (one communication step behind the input)"),
    f64v("c1_f", 4, Output, Continuous, "Capacitance", None, NONE, "sense capacitance C1 (gap closing)"),
    f64v("c2_f", 5, Output, Continuous, "Capacitance", None, NONE, "sense capacitance C2 (gap opening)"),
    f64v("output_v", 6, Output, Continuous, "Voltage", None, NONE, "bridge output (C1 - C2)/(C1 + C2) V_s, clipped to the supply (one communication step behind the input)"),
    Var { name: "on_stop", vr: 7, causality: Output, variability: Discrete, kind: Kind::Boolean { start: None }, description: "proof mass on a mechanical stop" },
    f64v("speed_m_s", 8, Input, Continuous, "Velocity", Some(0.0), (Some(0.0), Some(100.0)), "vehicle speed, for the revolution window and the indicator (calibrated 5-140 km/h)"),
    f64v("wheel_radius_m", 9, Parameter, Fixed, "Length", Some(0.475), (Some(0.1), Some(1.0)), "wheel radius: one revolution is 2 pi R / v"),
    Var { name: "full_load", vr: 10, causality: Parameter, variability: Fixed, kind: Kind::Boolean { start: Some(true) }, description: "indicator calibration: full (103 kN) or empty (5 kN) car" },
    f64v("removal_limit_mm", 11, Parameter, Fixed, "", Some(50.8), (Some(30.0), Some(80.0)), "flat length that raises the alarm, inside the calibrated 30-80 mm (AAR 50.8 mm; Transport Canada 63.5 mm; Swedish 40 mm)"),
    f64v("peak_accel_g", 12, Output, Discrete, "", None, NONE, "peak |acceleration| seen by the sensor (g, from the output voltage), the larger of the last two closed one-revolution windows (staggered by half a revolution)"),
    f64v("flat_length_estimate_mm", 13, Output, Discrete, "", None, NONE, "flat length from the more accurate indicator for the load (full: velocity change, empty: peak acceleration); what it means is flat_length_estimate_status (-1: no estimate)"),
    Var { name: "flat_alarm", vr: 14, causality: Output, variability: Discrete, kind: Kind::Boolean { start: None }, description: "the flat is at least removal_limit_mm: an estimate at or above it, or at least the longest calibrated length" },
    Var { name: "flat_length_estimate_status", vr: 16, causality: Output, variability: Discrete, kind: Kind::Enumeration { ty: &ESTIMATE_STATUS, start: None, min: None, max: None }, description: "what flat_length_estimate_mm is: no estimate yet, a bound beyond the calibrated lengths, or an estimate" },
    f64v("velocity_change_m_s", 15, Output, Discrete, "Velocity", None, NONE, "peak-to-peak of the integrated sensed acceleration over the same windows as peak_accel_g"),
];

#[derive(Clone)]
pub struct Mems {
    params: MemsParams,
    sensor: Option<MemsSensor>,
    accel: f64,
    /// The input at the last communication point and the interval since it (s): the sensor runs one
    /// interval behind, along the line from that input to the current one.
    last_accel: f64,
    pending_s: f64,
    out: [f64; 4],
    on_stop: bool,
    speed: f64,
    radius: f64,
    full_load: bool,
    limit_mm: f64,
    fits: Option<Fits>,
    monitor: RevolutionMonitor,
    /// Features of the last closed windows (what `peak_accel_g` and `velocity_change_m_s` report).
    held: Features,
    estimate_mm: f64,
    /// An [`ESTIMATE_STATUS`] item.
    status: i64,
    alarm: bool,
    volts_per_g: f64,
}

impl Mems {
    /// The sensor, its sensitivity and the committed indicator fits from the parameters.
    fn build(&mut self) -> Result<()> {
        let s = MemsSensor::new(&self.params).map_err(Error::model)?;
        self.volts_per_g = self
            .params
            .design()
            .map_err(Error::model)?
            .sensitivity_v_per_g;
        self.fits = Some(Fits::committed().map_err(Error::model)?);
        self.sensor = Some(s);
        Ok(())
    }

    /// A window closed: held features, estimate, alarm.
    fn close_window(&mut self, f: Features) {
        self.held = f;
        let load = if self.full_load {
            LoadCase::Full
        } else {
            LoadCase::Empty
        };
        let feature = load.recommended_feature();
        let est = self.fits.as_ref().and_then(|fits| {
            fits.get(feature, load)
                .estimate(f.get(feature), self.speed * 3.6)
                .ok()
        });
        // "At most 30 mm" never alarms (the limit is at least 30 mm); "at least 80 mm" always does.
        (self.status, self.estimate_mm, self.alarm) = match est {
            None => (1, -1.0, false),
            Some(e) => match e.bound {
                Some(Bound::AtMost) => (2, e.flat_length_mm, false),
                Some(Bound::AtLeast) => (3, e.flat_length_mm, true),
                None => (4, e.flat_length_mm, e.flat_length_mm >= self.limit_mm),
            },
        };
    }
}

impl Slave for Mems {
    const INFO: Info = Info {
        model_identifier: "MemsAccelerometer",
        instantiation_token: "{6c1f0a52-3b7e-4d8a-9a41-7d2b5c0e1f01}",
        description:
            "Capacitive MEMS accelerometer of the smart wheelset (thesis ch. 7), dynamic model",
        stop_time_s: 0.01,
        step_s: 1e-5,
    };

    fn variables() -> &'static [Var] {
        &VARIABLES
    }

    fn new() -> Self {
        Self {
            params: MemsParams::default(),
            sensor: None,
            accel: 0.0,
            last_accel: 0.0,
            pending_s: 0.0,
            out: [0.0; 4],
            on_stop: false,
            speed: 0.0,
            radius: 0.475,
            full_load: true,
            limit_mm: 50.8,
            fits: None,
            monitor: RevolutionMonitor::default(),
            held: Features::default(),
            estimate_mm: -1.0,
            status: 1,
            alarm: false,
            volts_per_g: 0.0,
        }
    }

    fn get_f64(&self, vr: u32) -> Result<f64> {
        match vr {
            1 => Ok(self.params.supply_v),
            2 => Ok(self.accel),
            3..=6 => Ok(self.out[vr as usize - 3]),
            8 => Ok(self.speed),
            9 => Ok(self.radius),
            11 => Ok(self.limit_mm),
            12 => Ok(self.held.peak_accel_g),
            13 => Ok(self.estimate_mm),
            15 => Ok(self.held.velocity_change_m_s),
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "Float64",
            }),
        }
    }

    fn set_f64(&mut self, vr: u32, value: f64) -> Result<()> {
        match vr {
            1 => self.params.supply_v = value,
            2 => self.accel = value,
            8 => self.speed = value,
            9 => self.radius = value,
            11 => self.limit_mm = value,
            _ => {
                return Err(Error::UnknownVariable {
                    vr,
                    kind: "settable Float64",
                })
            }
        }
        Ok(())
    }

    fn get_i64(&self, vr: u32) -> Result<i64> {
        match vr {
            16 => Ok(self.status),
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "integer",
            }),
        }
    }

    fn get_bool(&self, vr: u32) -> Result<bool> {
        match vr {
            7 => Ok(self.on_stop),
            10 => Ok(self.full_load),
            14 => Ok(self.alarm),
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "Boolean",
            }),
        }
    }

    fn set_bool(&mut self, vr: u32, value: bool) -> Result<()> {
        match vr {
            10 => self.full_load = value,
            _ => {
                return Err(Error::UnknownVariable {
                    vr,
                    kind: "settable Boolean",
                })
            }
        }
        Ok(())
    }

    /// The sensor at rest under the current input (the same as at `fmi3ExitInitializationMode`).
    fn outputs_in_initialization(&mut self, start_time_s: f64) -> Result<()> {
        self.initialize(start_time_s)
    }

    /// The sensor at rest under the input it has now (no start transient from a nonzero input).
    fn initialize(&mut self, _start_time_s: f64) -> Result<()> {
        self.build()?;
        let s = self
            .sensor
            .as_mut()
            .ok_or_else(|| Error::model("the sensor is not built"))?;
        let r = s.settle(self.accel).map_err(Error::model)?;
        self.out = [r.displacement_m, r.c1_f, r.c2_f, r.output_v];
        self.on_stop = r.on_stop;
        (self.last_accel, self.pending_s) = (self.accel, 0.0);
        Ok(())
    }

    /// Advances the sensor over the interval that ends at this communication point (the input is
    /// known at both its ends), then starts the next one of `h_s`.
    fn step(&mut self, _t_s: f64, h_s: f64) -> Result<()> {
        // A relative 1e-9 of slack: masters compute steps as differences of communication points.
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // a NaN step is refused too
        if !(h_s <= MAX_STEP_S * (1.0 + 1e-9)) {
            return Err(Error::StepRefused(format!(
                "communication step {h_s} s is above {MAX_STEP_S} s, the largest step for which the \
                 outputs meet their documented accuracy (documentation/index.html)"
            )));
        }
        let dt_s = self.pending_s;
        let revolution_s = if self.speed > 0.0 {
            2.0 * std::f64::consts::PI * self.radius / self.speed
        } else {
            f64::INFINITY
        };
        // The monitor looks at the output every MONITOR_STEP_S or finer, so it sees the sensor's
        // ringing that a communication step near the resonance period would alias.
        let n = (dt_s / MONITOR_STEP_S).ceil() as usize;
        let (a0, a1) = (self.last_accel, self.accel);
        for i in 0..n {
            let at = |k: usize| a0 + (a1 - a0) * k as f64 / n as f64;
            let sub_s = dt_s / n as f64;
            let r = self
                .sensor
                .as_mut()
                .ok_or_else(|| Error::model("the sensor is not initialised"))?
                .step(at(i), at(i + 1), sub_s)
                .map_err(Error::model)?;
            self.out = [r.displacement_m, r.c1_f, r.c2_f, r.output_v];
            self.on_stop = r.on_stop;
            // The sensed acceleration (from the output voltage, so saturation and the stops count).
            let sensed_m_s2 =
                r.output_v / self.volts_per_g * railfmu::input::units::STANDARD_GRAVITY_M_S2;
            if let Some(f) = self.monitor.update(sensed_m_s2, sub_s, revolution_s) {
                self.close_window(f);
            }
        }
        (self.last_accel, self.pending_s) = (self.accel, h_s);
        Ok(())
    }

    fn save(&self, out: &mut Vec<u8>) {
        let mut w = Writer(out);
        w.f64(self.params.supply_v)
            .f64(self.accel)
            .f64(self.last_accel)
            .f64(self.pending_s)
            .f64s(&self.out)
            .bool(self.on_stop)
            .f64(self.speed)
            .f64(self.radius)
            .bool(self.full_load)
            .f64(self.limit_mm)
            .f64s(&self.monitor.to_values())
            .f64(self.held.peak_accel_g)
            .f64(self.held.velocity_change_m_s)
            .f64(self.estimate_mm)
            .u64(self.status as u64)
            .bool(self.alarm)
            .bool(self.sensor.is_some());
        if let Some(s) = &self.sensor {
            let (x, v) = s.state();
            w.f64(x).f64(v);
        }
    }

    fn load(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = Reader(bytes);
        self.params.supply_v = r.f64()?;
        self.accel = r.f64()?;
        self.last_accel = r.f64()?;
        self.pending_s = r.f64()?;
        let interval_ok = (0.0..=MAX_STEP_S * (1.0 + 1e-9)).contains(&self.pending_s);
        if !(interval_ok && self.last_accel.is_finite() && self.last_accel.abs() <= 1e6) {
            return Err(Error::State(format!(
                "pending interval {} s from input {} m/s2",
                self.pending_s, self.last_accel
            )));
        }
        self.out = r.f64_array()?;
        self.on_stop = r.bool()?;
        self.speed = r.f64()?;
        self.radius = r.f64()?;
        self.full_load = r.bool()?;
        self.limit_mm = r.f64()?;
        self.monitor = RevolutionMonitor::from_values(r.f64_array()?);
        self.held = Features {
            peak_accel_g: r.f64()?,
            velocity_change_m_s: r.f64()?,
        };
        self.estimate_mm = r.f64()?;
        self.status = r.u64()? as i64;
        if ESTIMATE_STATUS.item(self.status).is_none() {
            return Err(Error::State(format!("estimate status {}", self.status)));
        }
        self.alarm = r.bool()?;
        if r.bool()? {
            let (x, v) = (r.f64()?, r.f64()?);
            self.build()?;
            if let Some(s) = &mut self.sensor {
                s.set_state(x, v);
            }
        }
        r.finish()
    }
}
