//! Scenario files (TOML): the user-facing description of one run, converted to SI at this edge.
//!
//! ```toml
//! vehicle = "sun-dhanasekar"          # or a table: [vehicle] preset = "freight", car_mass_kg = 70000
//! track = "thesis-4.1"                # or [track] preset = "thesis-4.1", rail_shear_modulus_pa = 8.1e10
//! pad = "nonlinear"                   # "linear" | "nonlinear"
//! ballast = "nonlinear"
//! force_law = "tangent"               # "tangent" | "secant"
//! settings = "converged"              # default: the recommended model; "thesis" for the thesis' procedure
//! speed_kmh = 117
//! static_wheel_load_kn = 82
//! [[flat]]
//! wheel = "1L"
//! length_mm = 150
//! depth_mm = 2.15                     # optional: L²/16R by default
//! phase_deg = 0                       # optional
//! shape = "haversine"                 # or "chord"
//! ```
use crate::coupled::flat::{ContactInput, Flat, FlatShape};
use crate::coupled::model::ModelConfig;
use crate::coupled::simulate::RunOptions;
use crate::error::{finite, non_negative, positive, Error, InputError, Result};
use crate::input::table::Table;
use crate::input::units::{deg_to_rad, kmh_to_m_s, kn_to_n, mm_to_m};
use crate::track::{ForceLaw, Law, TrackParams};
use crate::vehicle::{wheel_index, VehicleParams};
use serde::{Deserialize, Serialize};

/// Numerical settings: the recommended (converged) model, or the thesis' procedure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Settings {
    /// 100 modes per field, dt = 4.615e-5 s, full rotary inertia (thesis sec. 3.5, 4.2), the printed
    /// rail shear modulus: reproduces the thesis' procedure; asked for with `settings = "thesis"`.
    Thesis,
    /// The recommended model (the default): steel's rail shear modulus (erratum T11), 400 deflection
    /// modes per rail with the static correction of the rest ([`crate::coupled::residual`]), rotation
    /// condensed above 10 kHz, dt = 3e-5 s: within 1 % of the K → ∞, dt → 0 values
    /// (validation/convergence-*.md, `validation/tests/converged_reference.rs`).
    #[default]
    Converged,
}

/// What a [`Settings`] face fixes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Numerics {
    pub modes: usize,
    pub dt_s: f64,
    pub rotary_cutoff_hz: Option<f64>,
    /// Static correction of the truncated modes ([`crate::coupled::residual`]).
    pub residual_flexibility: bool,
    /// Rail shear modulus replacing the preset's, unless the scenario sets one (Pa).
    pub rail_shear_modulus_pa: Option<f64>,
}

impl Numerics {
    /// The track these numerics run on: `track` with the settings' rail shear modulus, unless the user
    /// set one explicitly (`explicit_g`).
    pub fn track(&self, mut track: TrackParams, explicit_g: bool) -> TrackParams {
        if let (Some(g), false) = (self.rail_shear_modulus_pa, explicit_g) {
            track.rail_shear_modulus_pa = g;
        }
        track
    }
}

/// Shear modulus of rail steel (Pa): the value the thesis' 8.1e9 was meant to be (erratum T11).
pub const STEEL_SHEAR_MODULUS_PA: f64 = 8.1e10;

impl Settings {
    pub fn numerics(self) -> Numerics {
        match self {
            Settings::Thesis => Numerics {
                modes: 100,
                dt_s: 4.615e-5,
                rotary_cutoff_hz: None,
                residual_flexibility: false,
                rail_shear_modulus_pa: None,
            },
            Settings::Converged => Numerics {
                modes: 400,
                dt_s: 3e-5,
                rotary_cutoff_hz: Some(10_000.0),
                residual_flexibility: true,
                rail_shear_modulus_pa: Some(STEEL_SHEAR_MODULUS_PA),
            },
        }
    }

    /// Default distance the reference wheel runs from the static equilibrium to the phase-0 strike
    /// (m) at `speed_m_s`. Thesis settings keep the 1 m of their validation snapshots (the start
    /// transient of the contact force is still ~1.5 % there at 117 km/h); the recommended model runs
    /// [`CONVERGED_LEAD_IN_S`], long enough that doubling it changes the impact factor and peak wheel
    /// acceleration of every built-in case by < 0.5 % (validation/convergence-lead-in.md).
    pub fn lead_in_m(self, speed_m_s: f64) -> f64 {
        match self {
            Settings::Thesis => 1.0,
            Settings::Converged => CONVERGED_LEAD_IN_S * speed_m_s,
        }
    }
}

/// Default lead-in of the recommended model in time (s): see [`Settings::lead_in_m`]. The start
/// transient from the static equilibrium decays in time (the contact force's deviation from the
/// steady sleeper-passing response halves about every 20 ms, from ~6 % at the start to ~0.2 % at
/// 0.12 s), so the lead-in scales with the speed. 0.1 s left one case at 0.51 % (N11).
pub const CONVERGED_LEAD_IN_S: f64 = 0.12;

/// A preset name, or a table with an optional `preset` key and field overrides.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PresetOr {
    Name(String),
    Table(toml::Table),
}

/// One flat as written in a scenario.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlatSpec {
    pub wheel: String,
    pub length_mm: f64,
    pub depth_mm: Option<f64>,
    #[serde(default)]
    pub phase_deg: f64,
    #[serde(default = "haversine")]
    pub shape: FlatShape,
}

fn haversine() -> FlatShape {
    FlatShape::Haversine
}

/// A run as written in a scenario file (units in the key names).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    #[serde(default = "default_vehicle")]
    pub vehicle: PresetOr,
    #[serde(default = "default_track")]
    pub track: PresetOr,
    #[serde(default = "nonlinear")]
    pub pad: Law,
    #[serde(default = "nonlinear")]
    pub ballast: Law,
    #[serde(default = "tangent")]
    pub force_law: ForceLaw,
    #[serde(default)]
    pub settings: Settings,
    pub speed_kmh: f64,
    pub static_wheel_load_kn: f64,
    pub dt_s: Option<f64>,
    pub modes: Option<usize>,
    pub rotary_cutoff_hz: Option<f64>,
    /// Static correction of the truncated rail modes; default: the settings'.
    pub residual_flexibility: Option<bool>,
    #[serde(default)]
    pub contact_input: ContactInput,
    /// Distance the reference wheel runs before the phase-0 strike (m); default [`Settings::lead_in_m`].
    pub lead_in_m: Option<f64>,
    /// Rail position of the reference wheel at the phase-0 strike (m).
    #[serde(default = "default_impact")]
    pub impact_position_m: f64,
    /// Simulated time (s); default: lead-in plus `after_strike_s`, or plus 1.2 wheel revolutions.
    pub duration_s: Option<f64>,
    /// Simulated time after the phase-0 strike (s), whatever the lead-in; exclusive with `duration_s`.
    pub after_strike_s: Option<f64>,
    /// Sleepers (1-based) whose pad and ballast forces are recorded.
    #[serde(default = "default_obs")]
    pub observe_sleepers: Vec<usize>,
    /// Fixed rail point for rail deflection / acceleration (m); default: the impact position.
    pub observe_x_m: Option<f64>,
    #[serde(default = "one")]
    pub record_every: usize,
    #[serde(default, rename = "flat")]
    pub flats: Vec<FlatSpec>,
}

fn default_vehicle() -> PresetOr {
    PresetOr::Name("freight".into())
}
fn default_track() -> PresetOr {
    PresetOr::Name("thesis-4.3".into())
}
fn nonlinear() -> Law {
    Law::Nonlinear
}
fn tangent() -> ForceLaw {
    ForceLaw::Tangent
}
fn default_impact() -> f64 {
    30.0
}
fn default_obs() -> Vec<usize> {
    vec![50, 51]
}
fn one() -> usize {
    1
}

/// A preset, with a table's fields set through the parameter table `T::TABLE` (units in the keys).
fn with_overrides<T: Table>(
    spec: &PresetOr,
    field: &str,
    preset: impl Fn(&str) -> Result<T, InputError>,
    default: &str,
) -> Result<T, InputError> {
    let table = match spec {
        PresetOr::Name(n) => return preset(n),
        PresetOr::Table(t) => t,
    };
    let name = match table.get("preset") {
        Some(toml::Value::String(s)) => s.as_str(),
        Some(_) => {
            return Err(InputError::Invalid {
                field: format!("{field}.preset"),
                reason: "must be a string".into(),
            })
        }
        None => default,
    };
    let mut params = preset(name)?;
    let prefix = format!("{field}.");
    for (k, v) in table.iter().filter(|(k, _)| *k != "preset") {
        let value = match v {
            toml::Value::Float(x) => *x,
            toml::Value::Integer(i) => *i as f64,
            _ => {
                return Err(InputError::Invalid {
                    field: format!("{prefix}{k}"),
                    reason: "must be a number".into(),
                })
            }
        };
        params.set_param(&prefix, k, value)?;
    }
    Ok(params)
}

impl FlatSpec {
    /// A haversine flat of `length_mm` on `wheel` (`1L` … `4R`), depth L²/16R, phase 0.
    pub fn new(wheel: &str, length_mm: f64) -> Self {
        Self {
            wheel: wheel.into(),
            length_mm,
            depth_mm: None,
            phase_deg: 0.0,
            shape: FlatShape::Haversine,
        }
    }

    /// The same flat with an explicit depth (mm).
    pub fn depth_mm(mut self, depth_mm: f64) -> Self {
        self.depth_mm = Some(depth_mm);
        self
    }

    /// The same flat at a phase angle (degrees).
    pub fn phase_deg(mut self, phase_deg: f64) -> Self {
        self.phase_deg = phase_deg;
        self
    }
}

impl Scenario {
    /// A run of the `vehicle` preset on the `track` preset at `speed_kmh` and `static_wheel_load_kn`,
    /// every other key at its default (nonlinear pad and ballast, tangent law, no flat).
    pub fn new(vehicle: &str, track: &str, speed_kmh: f64, static_wheel_load_kn: f64) -> Self {
        Self {
            vehicle: PresetOr::Name(vehicle.into()),
            track: PresetOr::Name(track.into()),
            pad: nonlinear(),
            ballast: nonlinear(),
            force_law: tangent(),
            settings: Settings::default(),
            speed_kmh,
            static_wheel_load_kn,
            dt_s: None,
            modes: None,
            rotary_cutoff_hz: None,
            residual_flexibility: None,
            contact_input: ContactInput::default(),
            lead_in_m: None,
            impact_position_m: default_impact(),
            duration_s: None,
            after_strike_s: None,
            observe_sleepers: default_obs(),
            observe_x_m: None,
            record_every: one(),
            flats: Vec::new(),
        }
    }

    /// Parses TOML text; errors name the offending key.
    pub fn from_toml(text: &str, path: &str) -> Result<Self> {
        toml::from_str(text).map_err(|e| Error::Scenario {
            path: path.into(),
            message: e.to_string(),
        })
    }

    /// Reads a scenario file.
    pub fn load(path: &std::path::Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            context: format!("reading {}", path.display()),
            source,
        })?;
        Self::from_toml(&text, &path.display().to_string())
    }

    /// Validates and converts to SI: the model configuration and the run options.
    pub fn build(&self) -> Result<(ModelConfig, RunOptions), InputError> {
        let vehicle = with_overrides(&self.vehicle, "vehicle", VehicleParams::preset, "freight")?;
        let numerics = self.settings.numerics();
        let explicit_g =
            matches!(&self.track, PresetOr::Table(t) if t.contains_key("rail_shear_modulus_pa"));
        let track = numerics.track(
            with_overrides(&self.track, "track", TrackParams::preset, "thesis-4.3")?,
            explicit_g,
        );
        let speed_m_s = kmh_to_m_s(positive("speed_kmh", self.speed_kmh)?);
        let static_wheel_load_n =
            kn_to_n(positive("static_wheel_load_kn", self.static_wheel_load_kn)?);
        let modes = self.modes.unwrap_or(numerics.modes);
        if modes == 0 {
            return Err(InputError::NotPositive {
                field: "modes".into(),
                value: 0.0,
            });
        }
        let dt_s = positive("dt_s", self.dt_s.unwrap_or(numerics.dt_s))?;
        let rotary_cutoff_hz = match self.rotary_cutoff_hz {
            Some(c) => Some(positive("rotary_cutoff_hz", c)?),
            None => numerics.rotary_cutoff_hz,
        };
        let r = vehicle.wheel_radius_m;
        let mut flats = Vec::with_capacity(self.flats.len());
        for (i, f) in self.flats.iter().enumerate() {
            let wheel = wheel_index(&f.wheel)?;
            let depth = f
                .depth_mm
                .map(|d| finite(&format!("flat[{i}].depth_mm"), d).map(mm_to_m))
                .transpose()?;
            let flat = Flat::new(
                wheel,
                mm_to_m(f.length_mm),
                depth,
                deg_to_rad(f.phase_deg),
                f.shape,
                r,
            )
            .map_err(|e| {
                e.renamed("flat.length_m", &format!("flat[{i}].length_mm"), 1e3)
                    .renamed("flat.depth_m", &format!("flat[{i}].depth_mm"), 1e3)
                    .renamed(
                        "flat.phase_rad",
                        &format!("flat[{i}].phase_deg"),
                        1f64.to_degrees(),
                    )
            })?;
            flats.push(flat);
        }
        let reference_wheel = flats.first().map_or(0, |f| f.wheel);
        let lead_in_m = positive(
            "lead_in_m",
            self.lead_in_m.unwrap_or(self.settings.lead_in_m(speed_m_s)),
        )?;
        let impact_position_m = positive("impact_position_m", self.impact_position_m)?;
        let duration_s = match (self.duration_s, self.after_strike_s) {
            (Some(_), Some(_)) => {
                return Err(InputError::Invalid {
                    field: "after_strike_s".into(),
                    reason: "give either duration_s or after_strike_s".into(),
                })
            }
            (Some(d), None) => positive("duration_s", d)?,
            (None, Some(a)) => lead_in_m / speed_m_s + positive("after_strike_s", a)?,
            (None, None) => (lead_in_m + 1.2 * 2.0 * std::f64::consts::PI * r) / speed_m_s,
        };
        let strike_s = lead_in_m / speed_m_s;
        if !flats.is_empty() && duration_s <= strike_s {
            return Err(InputError::Invalid {
                field: "duration_s".into(),
                reason: format!(
                    "{duration_s} s ends before the first strike at {strike_s:.4} s (lead_in_m = {lead_in_m} m at speed_kmh = {}): give a longer duration_s or a shorter lead_in_m",
                    self.speed_kmh
                ),
            });
        }
        if let Some(&s) = self.observe_sleepers.iter().find(|&&s| s == 0) {
            return Err(InputError::Invalid {
                field: "observe_sleepers".into(),
                reason: format!("sleeper {s}: sleepers are numbered from 1"),
            });
        }
        let observe_x_m =
            non_negative("observe_x_m", self.observe_x_m.unwrap_or(impact_position_m))?;
        let cfg = ModelConfig {
            vehicle,
            track,
            pad: self.pad,
            ballast: self.ballast,
            force_law: self.force_law,
            modes,
            rotary_cutoff_hz,
            residual_flexibility: self
                .residual_flexibility
                .unwrap_or(numerics.residual_flexibility),
            hertz_n_m15: crate::coupled::contact::HERTZ_CONSTANT_N_M15,
            speed_m_s,
            static_wheel_load_n,
            flats,
            contact_input: self.contact_input,
            impact_position_m,
            reference_wheel,
            lead_in_m,
        };
        let opts = RunOptions {
            dt_s,
            duration_s,
            record_every: self.record_every,
            observe_sleepers: self.observe_sleepers.iter().map(|s| s - 1).collect(),
            observe_x_m,
        };
        cfg.validate()?;
        opts.validate(&cfg)?;
        Ok((cfg, opts))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = "vehicle = \"sun-dhanasekar\"\ntrack = \"thesis-4.1\"\nspeed_kmh = 117\nstatic_wheel_load_kn = 82\n";

    fn err(extra: &str) -> String {
        match Scenario::from_toml(&format!("{BASE}{extra}"), "t.toml") {
            Err(e) => e.to_string(),
            Ok(s) => s
                .build()
                .map(|_| String::from("ok"))
                .unwrap_or_else(|e| e.to_string()),
        }
    }

    #[test]
    fn good_scenario_builds() {
        let s = Scenario::from_toml(
            &format!("{BASE}[[flat]]\nwheel = \"1L\"\nlength_mm = 150\ndepth_mm = 2.15\n"),
            "t",
        )
        .unwrap();
        let (cfg, opts) = s.build().unwrap();
        let n = Settings::Converged.numerics();
        let (modes, dt_s) = (n.modes, n.dt_s);
        assert_eq!(
            s.settings,
            Settings::Converged,
            "no settings key: the recommended model"
        );
        assert_eq!((cfg.modes, opts.dt_s), (modes, dt_s));
        assert_eq!(cfg.lead_in_m, CONVERGED_LEAD_IN_S * cfg.speed_m_s);
        assert!((cfg.flats[0].depth_m - 2.15e-3).abs() < 1e-15);
        let t = Scenario::from_toml(&format!("{BASE}settings = \"thesis\"\n"), "t").unwrap();
        let (cfg, opts) = t.build().unwrap();
        assert_eq!((cfg.modes, opts.dt_s, cfg.lead_in_m), (100, 4.615e-5, 1.0));
    }

    #[test]
    fn after_strike_window_follows_the_lead_in() {
        let s = Scenario::from_toml(
            &format!("{BASE}lead_in_m = 6.5\nafter_strike_s = 0.05\n"),
            "t",
        )
        .unwrap();
        let (cfg, opts) = s.build().unwrap();
        assert!((opts.duration_s - (6.5 / cfg.speed_m_s + 0.05)).abs() < 1e-15);
        assert!(err("duration_s = 0.1\nafter_strike_s = 0.05\n").contains("after_strike_s"));
    }

    #[test]
    fn bad_input_names_the_field() {
        assert!(err("[[flat]]\nwheel = \"5L\"\nlength_mm = 50\n").contains("5L"));
        assert!(err("[[flat]]\nwheel = \"1L\"\nlength_mm = 3000\n").contains("flat[0].length_mm"));
        assert!(err("[[flat]]\nwheel = \"1L\"\nlength_mm = nan\n").contains("flat[0].length_mm"));
        assert!(err("colour = 3\n").contains("colour"));
        let neg = Scenario::from_toml("speed_kmh = -5\nstatic_wheel_load_kn = 82\n", "t")
            .unwrap()
            .build()
            .unwrap_err()
            .to_string();
        assert!(neg.contains("speed_kmh"), "{neg}");
    }

    /// The converged face uses steel's G unless the scenario sets one; the thesis face keeps the print.
    #[test]
    fn converged_settings_use_steel_shear_modulus_unless_set() {
        let g = |extra: &str| {
            Scenario::from_toml(&format!("{BASE}{extra}"), "t")
                .unwrap()
                .build()
                .unwrap()
                .0
                .track
                .rail_shear_modulus_pa
        };
        assert_eq!(g("settings = \"thesis\"\n"), 8.1e9);
        assert_eq!(
            g(""),
            STEEL_SHEAR_MODULUS_PA,
            "the default is the recommended model"
        );
        assert_eq!(g("settings = \"converged\"\n"), STEEL_SHEAR_MODULUS_PA);
        let table = "speed_kmh = 117\nstatic_wheel_load_kn = 82\nsettings = \"converged\"\n[track]\npreset = \"thesis-4.1\"\nrail_shear_modulus_pa = 8.1e9\n";
        let (cfg, _) = Scenario::from_toml(table, "t").unwrap().build().unwrap();
        assert_eq!(cfg.track.rail_shear_modulus_pa, 8.1e9);
        assert!(cfg.residual_flexibility);
    }

    #[test]
    fn overrides_apply_and_unknown_overrides_fail() {
        let s = Scenario::from_toml("speed_kmh = 100\nstatic_wheel_load_kn = 103\n[track]\npreset = \"thesis-4.1\"\nrail_shear_modulus_pa = 8.1e10\n", "t").unwrap();
        assert_eq!(s.build().unwrap().0.track.rail_shear_modulus_pa, 8.1e10);
        let s = Scenario::from_toml(
            "speed_kmh = 100\nstatic_wheel_load_kn = 103\n[vehicle]\ncar_mas = 1\n",
            "t",
        )
        .unwrap();
        assert!(s
            .build()
            .unwrap_err()
            .to_string()
            .contains("vehicle.car_mas"));
    }
}
