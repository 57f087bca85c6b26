//! What both rail FMUs share: the numerical settings, the support laws, the Hertz constant and the
//! track table (a preset and the values set explicitly), their variable rows written once, and their
//! resolution into the core's configuration.
use crate::enums::{
    law, law_index, settings, settings_index, FORCE_LAW, LAW, SETTINGS, TRACK_PRESET,
};
use crate::{Access, Rows};
use railfmu::coupled::config::MAX_MODES;
use railfmu::coupled::contact::HERTZ_CONSTANT_N_M15;
use railfmu::input::scenario::Settings;
use railfmu::input::table::Table;
use railfmu::track::{ForceLaw, Law, TrackParams};
use railfmu_fmi3::bytes::{Reader, Writer};
use railfmu_fmi3::{Causality, Kind, Result, Variability};

/// Largest number of internal steps one `doStep` may take (bounded work).
pub const MAX_SUBSTEPS: usize = 200_000;

/// Internal steps of a communication step `h_s` at the largest internal step `dt_s`; a step needing
/// more than [`MAX_SUBSTEPS`] is refused.
pub fn substeps(h_s: f64, dt_s: f64) -> Result<usize> {
    let k = railfmu::coupled::cosim::substeps(h_s, dt_s);
    if k > MAX_SUBSTEPS {
        return Err(railfmu_fmi3::Error::StepRefused(format!(
            "h = {h_s:e} s needs {k} internal steps of {dt_s:e} s (at most {MAX_SUBSTEPS} per doStep)"
        )));
    }
    Ok(k)
}

/// Number of rows of the track parameter table.
pub const NTRACK: usize = <TrackParams as Table>::TABLE.len();

/// The shared part of a rail FMU's parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct RailSetup {
    pub settings: Settings,
    /// 0 = Table 4.3, 1 = Table 4.1.
    pub track_preset: usize,
    /// Track-table values set explicitly (the others follow the preset).
    pub track_overrides: [Option<f64>; NTRACK],
    pub pad: Law,
    pub ballast: Law,
    pub force_law: ForceLaw,
    /// 0: from `settings`.
    pub modes: i64,
    /// 0: from `settings`.
    pub internal_step_s: f64,
    pub hertz_n_m15: f64,
}

/// The core configuration a [`RailSetup`] stands for.
#[derive(Debug, Clone, PartialEq)]
pub struct Resolved {
    pub track: TrackParams,
    pub pad: Law,
    pub ballast: Law,
    pub force_law: ForceLaw,
    pub modes: usize,
    pub rotary_cutoff_hz: Option<f64>,
    pub residual_flexibility: bool,
    pub hertz_n_m15: f64,
    /// Largest internal step (s).
    pub dt_s: f64,
}

impl Default for RailSetup {
    /// The recommended settings on the Table 4.3 track with nonlinear pads and ballast.
    fn default() -> Self {
        Self {
            settings: Settings::default(),
            track_preset: 0,
            track_overrides: [None; NTRACK],
            pad: Law::Nonlinear,
            ballast: Law::Nonlinear,
            force_law: ForceLaw::Tangent,
            modes: 0,
            internal_step_s: 0.0,
            hertz_n_m15: HERTZ_CONSTANT_N_M15,
        }
    }
}

impl RailSetup {
    /// The preset's track table.
    pub fn track_preset_params(&self) -> TrackParams {
        match self.track_preset {
            1 => TrackParams::thesis_4_1(),
            _ => TrackParams::thesis_4_3(),
        }
    }

    /// Value in force of track-table row `k`: the explicit one, else the settings' (the rail shear
    /// modulus) or the preset's.
    pub fn track_param(&self, k: usize) -> f64 {
        (TrackParams::TABLE[k].get)(&self.resolve().track)
    }

    /// The track table in force: the preset with the explicit values.
    pub fn track_params(&self) -> TrackParams {
        let mut t = self.track_preset_params();
        for (p, v) in TrackParams::TABLE.iter().zip(self.track_overrides) {
            if let Some(v) = v {
                (p.set)(&mut t, v);
            }
        }
        t
    }

    /// The core's choices: the settings' numerics unless `modes` / `internal_step_s` are set, and
    /// the settings' rail shear modulus unless `track_rail_shear_modulus_pa` is set.
    pub fn resolve(&self) -> Resolved {
        let n = self.settings.numerics();
        let g_row = TrackParams::TABLE
            .iter()
            .position(|p| p.name == "rail_shear_modulus_pa")
            .expect("the track table has G");
        Resolved {
            track: n.track(self.track_params(), self.track_overrides[g_row].is_some()),
            pad: self.pad,
            ballast: self.ballast,
            force_law: self.force_law,
            modes: if self.modes > 0 {
                self.modes as usize
            } else {
                n.modes
            },
            rotary_cutoff_hz: n.rotary_cutoff_hz,
            residual_flexibility: n.residual_flexibility,
            hertz_n_m15: self.hertz_n_m15,
            dt_s: if self.internal_step_s > 0.0 {
                self.internal_step_s
            } else {
                n.dt_s
            },
        }
    }

    /// For an FMU state: which track values were set (the variables carry the values).
    pub fn save(&self, w: &mut Writer) {
        let set: Vec<bool> = self.track_overrides.iter().map(Option::is_some).collect();
        w.bools(&set);
    }

    /// Restores [`RailSetup::save`] after the variables were set.
    pub fn load(&mut self, r: &mut Reader) -> Result<()> {
        let set: [bool; NTRACK] = r.bool_array()?;
        for (o, s) in self.track_overrides.iter_mut().zip(set) {
            if !s {
                *o = None;
            }
        }
        Ok(())
    }
}

/// A rail FMU's model: its [`RailSetup`]; `setup_mut` marks the model for a rebuild.
pub trait RailModel: 'static {
    fn setup(&self) -> &RailSetup;
    fn setup_mut(&mut self) -> &mut RailSetup;
}

/// The rows of a [`RailSetup`] (start values from `d`); `role` ends each description, e.g. " of the
/// track the rest state stands on".
pub fn setup_rows<M: RailModel>(t: &mut Rows<M>, d: &RailSetup, role: &str) {
    t.enumeration(
        "settings",
        &SETTINGS,
        settings_index(d.settings),
        format!("numerical settings{role} (modes, internal step, rotary cut-off, shear modulus) unless modes / internal_step_s / track_rail_shear_modulus_pa are set"),
        0,
        |m, _| settings_index(m.setup().settings),
        |m, _, v| m.setup_mut().settings = settings(v),
    );
    t.enumeration(
        "track_preset",
        &TRACK_PRESET,
        d.track_preset as i64 + 1,
        format!("track table{role}: the unset track_* parameters follow it"),
        0,
        |m, _| m.setup().track_preset as i64 + 1,
        |m, _, v| m.setup_mut().track_preset = (v - 1) as usize,
    );
    t.params::<TrackParams>(
        "track_",
        &d.resolve().track,
        |m, k| m.setup().track_param(k),
        |m, k, v| m.setup_mut().track_overrides[k] = Some(v),
    );
    t.enumeration(
        "pad_law",
        &LAW,
        law_index(d.pad),
        format!("railpad law{role}"),
        0,
        |m, _| law_index(m.setup().pad),
        |m, _, v| m.setup_mut().pad = law(v),
    );
    t.enumeration(
        "ballast_law",
        &LAW,
        law_index(d.ballast),
        format!("ballast law{role}"),
        0,
        |m, _| law_index(m.setup().ballast),
        |m, _, v| m.setup_mut().ballast = law(v),
    );
    t.enumeration(
        "force_law",
        &FORCE_LAW,
        1,
        "force of the nonlinear laws",
        0,
        |m, _| match m.setup().force_law {
            ForceLaw::Tangent => 1,
            ForceLaw::Secant => 2,
        },
        |m, _, v| {
            m.setup_mut().force_law = if v == 1 {
                ForceLaw::Tangent
            } else {
                ForceLaw::Secant
            }
        },
    );
    t.push(
        "modes",
        Causality::Parameter,
        Variability::Fixed,
        Kind::Int32 {
            start: Some(0),
            min: Some(0),
            max: Some(MAX_MODES as i32),
        },
        format!("deflection modes per rail{role}; 0 = from settings (with the static correction, at least one per sleeper)"),
        0,
        Access::Int(|m, _| m.setup().modes, Some(|m, _, v| m.setup_mut().modes = v)),
    );
    t.parameter(
        "internal_step_s",
        "Time",
        0.0,
        (0.0, 1e-3),
        format!("largest internal RK4 step; 0 = from settings. A communication step h is cut into ceil(h/dt) steps (at most {MAX_SUBSTEPS}); an unstable step is refused at exitInitializationMode with the largest stable one"),
        0,
        |m, _| m.setup().internal_step_s,
        |m, _, v| m.setup_mut().internal_step_s = v,
    );
    t.parameter(
        "hertz_constant_n_m1_5",
        "",
        d.hertz_n_m15,
        (1e8, 1e13),
        "Hertz constant C_H of P = C_H d^1.5 (eq. 3.47) (N/m^1.5)",
        0,
        |m, _| m.setup().hertz_n_m15,
        |m, _, v| m.setup_mut().hertz_n_m15 = v,
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shear modulus a master reads is the one the model uses.
    #[test]
    fn the_shear_modulus_read_is_the_one_in_force() {
        let g = TrackParams::TABLE
            .iter()
            .position(|p| p.name == "rail_shear_modulus_pa")
            .unwrap();
        let mut s = RailSetup::default();
        assert_eq!(s.track_param(g), s.resolve().track.rail_shear_modulus_pa);
        assert_eq!(s.track_param(g), 8.1e10);
        s.settings = Settings::Thesis;
        assert_eq!(s.track_param(g), 8.1e9);
        s.track_overrides[g] = Some(5e10);
        assert_eq!(s.resolve().track.rail_shear_modulus_pa, 5e10);
        s.settings = Settings::Converged;
        assert_eq!(s.track_param(g), 5e10);
    }
}
