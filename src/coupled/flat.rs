//! Wheel flats (thesis sec. 3.4, chapter 5): haversine (eq. 3.50–3.51) or chord shapes, any number per
//! wheel at phase angles (eq. 3.52–3.53), recurring every revolution.
//!
//! A wheel's profile is a radial reduction `r(u)` over its arc coordinate `u ∈ [0, 2πR)`; where flats
//! overlap the deeper reduction wins. Two contact inputs are offered:
//! - [`ContactInput::RawProfile`]: `r(u)` enters the Hertz overlap directly (eq. 3.49), as the thesis does;
//! - [`ContactInput::CentreTrajectory`]: the drop of the centre of the rigid wheel rolling on a rigid rail,
//!   `R − max_ψ (R − r(ψ)) cos(ψ − u/R)` (the wheel rests on its lowest point), which bridges the concave part of a deep haversine flat
//!   (Pieringer, Kropp & Nielsen, Wear 2014).
use crate::error::{non_negative, positive, InputError};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Flat geometry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FlatShape {
    /// Eq. 3.50: r = ½ D (1 − cos 2π x_f / L_f) (a worn, rounded flat).
    Haversine,
    /// A fresh flat: the chord of length L_f, depth R (1 − cos ψ₀), sin ψ₀ = L_f / 2R.
    Chord,
}

/// What the Hertz spring sees of the flat.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ContactInput {
    #[default]
    RawProfile,
    CentreTrajectory,
}

/// One flat on one wheel.
#[derive(Debug, Clone, PartialEq)]
pub struct Flat {
    /// Wheel index 0..8 (`1L` … `4R`).
    pub wheel: usize,
    /// Flat length L_f (m).
    pub length_m: f64,
    /// Flat depth D_f (m).
    pub depth_m: f64,
    /// Phase angle φ (rad): the flat strikes R·φ/v after phase 0 (eq. 3.53).
    pub phase_rad: f64,
    pub shape: FlatShape,
}

impl Flat {
    /// Builds a flat; without a depth, a haversine flat takes D = L²/16R (eq. 3.51) and a chord flat its
    /// geometric depth. Rejects a flat longer than the wheel can carry.
    pub fn new(
        wheel: usize,
        length_m: f64,
        depth_m: Option<f64>,
        phase_rad: f64,
        shape: FlatShape,
        wheel_radius_m: f64,
    ) -> Result<Self, InputError> {
        positive("flat.length_m", length_m)?;
        crate::error::finite("flat.phase_rad", phase_rad)?;
        let circumference = 2.0 * PI * wheel_radius_m;
        if length_m >= 2.0 * wheel_radius_m || length_m >= circumference / 2.0 {
            return Err(InputError::Invalid {
                field: "flat.length_m".into(),
                reason: format!(
                    "{:.1} mm is longer than the wheel can carry (diameter {:.1} mm)",
                    length_m * 1e3,
                    2e3 * wheel_radius_m
                ),
            });
        }
        let chord_depth =
            wheel_radius_m * (1.0 - (1.0 - (length_m / (2.0 * wheel_radius_m)).powi(2)).sqrt());
        let depth_m = match (shape, depth_m) {
            (FlatShape::Haversine, None) => length_m * length_m / (16.0 * wheel_radius_m),
            (FlatShape::Haversine, Some(d)) => positive("flat.depth_m", d)?,
            (FlatShape::Chord, None) => chord_depth,
            (FlatShape::Chord, Some(d)) => {
                non_negative("flat.depth_m", d)?;
                if (d - chord_depth).abs() > 0.01 * chord_depth {
                    return Err(InputError::Invalid {
                        field: "flat.depth_m".into(),
                        reason: format!(
                            "a chord flat of {:.1} mm has depth {:.4} mm; a chord flat takes its own depth (leave the depth unset)",
                            length_m * 1e3,
                            chord_depth * 1e3
                        ),
                    });
                }
                chord_depth
            }
        };
        if depth_m >= wheel_radius_m {
            return Err(InputError::Invalid {
                field: "flat.depth_m".into(),
                reason: "deeper than the wheel radius".into(),
            });
        }
        Ok(Self {
            wheel,
            length_m,
            depth_m,
            phase_rad,
            shape,
        })
    }

    /// Radial reduction (m) at arc distance `u_m` from the flat centre (|u| ≤ half the circumference).
    pub fn reduction(&self, u_m: f64, wheel_radius_m: f64) -> f64 {
        let half = 0.5 * self.length_m;
        if u_m.abs() >= half {
            return 0.0;
        }
        match self.shape {
            FlatShape::Haversine => {
                0.5 * self.depth_m * (1.0 + (2.0 * PI * u_m / self.length_m).cos())
            }
            FlatShape::Chord => {
                let r = wheel_radius_m;
                let cos0 = 1.0 - self.depth_m / r;
                (r - r * cos0 / (u_m / r).cos()).max(0.0)
            }
        }
    }
}

/// The flats of one wheel, as seen by the contact along the rail.
#[derive(Debug, Clone)]
pub struct WheelProfile {
    radius_m: f64,
    circumference_m: f64,
    /// Flat centres on the wheel's arc coordinate (m) and the flats.
    flats: Vec<(f64, Flat)>,
    /// The smallest flat centre (m): the centre-trajectory input is flat-free before half a
    /// revolution ahead of it (see [`WheelProfile::raw`]).
    first_centre_m: f64,
    /// Centre-trajectory drop sampled on a uniform arc grid, when that input is chosen.
    trajectory: Option<Trajectory>,
}

#[derive(Debug, Clone)]
struct Trajectory {
    step_m: f64,
    drop_m: Vec<f64>,
}

impl WheelProfile {
    /// A wheel carrying `flats` (all on this wheel); arc 0 is where the wheel touches the rail at the
    /// phase-0 strike instant.
    pub fn new(radius_m: f64, flats: Vec<Flat>, input: ContactInput) -> Self {
        let circumference_m = 2.0 * PI * radius_m;
        let flats: Vec<(f64, Flat)> = flats
            .into_iter()
            .map(|f| ((radius_m * f.phase_rad).rem_euclid(circumference_m), f))
            .collect();
        let first_centre_m = flats.iter().map(|(c, _)| *c).fold(f64::INFINITY, f64::min);
        let mut p = Self {
            radius_m,
            circumference_m,
            flats,
            first_centre_m,
            trajectory: None,
        };
        if input == ContactInput::CentreTrajectory && !p.flats.is_empty() {
            p.trajectory = Some(p.centre_trajectory(5e-5));
        }
        p
    }

    /// Whether the wheel has any flat.
    pub fn has_flats(&self) -> bool {
        !self.flats.is_empty()
    }

    /// Raw radial reduction (m) at wheel arc `u_m` (any real; wrapped to one revolution). A flat acts
    /// from half a revolution before its first strike (arc `centre − C/2`): during a lead-in longer
    /// than that the wheel rolls round, so the first strike of every flat is its designated one and
    /// the run-in from the static equilibrium is flat-free (N11). The cut lies half a revolution from
    /// the flat, where its reduction is zero, so the profile stays continuous.
    pub fn raw(&self, u_m: f64) -> f64 {
        let c = self.circumference_m;
        self.flats
            .iter()
            .filter(|(centre, _)| u_m - centre >= -0.5 * c)
            .map(|(centre, f)| {
                let d = (u_m - centre + 0.5 * c).rem_euclid(c) - 0.5 * c;
                f.reduction(d, self.radius_m)
            })
            .fold(0.0, f64::max)
    }

    /// The irregularity the Hertz spring sees (m, positive = less overlap) at wheel arc `u_m`.
    #[inline]
    pub fn irregularity(&self, u_m: f64) -> f64 {
        if self.flats.is_empty() {
            return 0.0;
        }
        match &self.trajectory {
            None => self.raw(u_m),
            Some(_) if u_m < self.first_centre_m - 0.5 * self.circumference_m => 0.0,
            Some(t) => {
                let s = u_m.rem_euclid(self.circumference_m) / t.step_m;
                let i = s.floor() as usize;
                let frac = s - i as f64;
                let n = t.drop_m.len();
                t.drop_m[i % n] * (1.0 - frac) + t.drop_m[(i + 1) % n] * frac
            }
        }
    }

    /// Rigid wheel on rigid rail: drop of the wheel centre at rolled arc `u`, sampled every `step_m`.
    fn centre_trajectory(&self, step_m: f64) -> Trajectory {
        let n = (self.circumference_m / step_m).round() as usize;
        let step_m = self.circumference_m / n as f64;
        let r = self.radius_m;
        let window = self
            .flats
            .iter()
            .map(|(_, f)| f.length_m)
            .fold(0.0, f64::max);
        let radius: Vec<f64> = (0..n).map(|i| r - self.raw(i as f64 * step_m)).collect();
        let w = (window / step_m).ceil() as isize;
        let mut drop_m = vec![0.0; n];
        for (i, d) in drop_m.iter_mut().enumerate() {
            // Only arcs within a window of a flat can lift off the nominal circle.
            let near =
                (-w..=w).any(|j| radius[(i as isize + j).rem_euclid(n as isize) as usize] < r);
            if !near {
                continue;
            }
            // Height of the centre above the rail: the profile point reaching lowest carries the wheel.
            let mut height = 0.0_f64;
            for j in -w..=w {
                let k = (i as isize + j).rem_euclid(n as isize) as usize;
                height = height.max(radius[k] * (j as f64 * step_m / r).cos());
            }
            *d = r - height;
        }
        Trajectory { step_m, drop_m }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn haversine_depth_follows_eq_3_51_and_recurs() {
        let r = 0.475;
        let f = Flat::new(0, 0.05, None, 0.0, FlatShape::Haversine, r).unwrap();
        assert!((f.depth_m - 0.05 * 0.05 / (16.0 * r)).abs() < 1e-15);
        let p = WheelProfile::new(r, vec![f.clone()], ContactInput::RawProfile);
        let c = 2.0 * PI * r;
        assert!(
            (p.raw(0.0) - f.depth_m).abs() < 1e-15,
            "full depth at the centre"
        );
        assert_eq!(p.raw(0.026), 0.0);
        for n in [1.0, 3.0] {
            assert!(
                (p.raw(n * c + 0.01) - p.raw(0.01)).abs() < 1e-15,
                "recurs every revolution"
            );
        }
        for n in [-1.0, -2.0] {
            assert_eq!(p.raw(n * c + 0.01), 0.0, "round before its first strike");
        }
        // Eq. 3.50 in its own coordinate x_f ∈ [0, L_f]:
        let xf = 0.0123;
        let eq350 = 0.5 * f.depth_m * (1.0 - (2.0 * PI * xf / f.length_m).cos());
        assert!((p.raw(xf - 0.025) - eq350).abs() < 1e-15);
    }

    #[test]
    fn phase_shifts_the_flat_along_the_arc() {
        let r = 0.475;
        let f = Flat::new(0, 0.05, None, PI / 2.0, FlatShape::Haversine, r).unwrap();
        let p = WheelProfile::new(r, vec![f.clone()], ContactInput::RawProfile);
        assert!((p.raw(r * PI / 2.0) - f.depth_m).abs() < 1e-15);
        assert_eq!(p.raw(0.0), 0.0);
    }

    #[test]
    fn trajectory_bridges_a_deep_haversine_and_never_exceeds_the_profile() {
        let r = 0.475;
        let f = Flat::new(0, 0.05, None, 0.0, FlatShape::Haversine, r).unwrap();
        let raw = WheelProfile::new(r, vec![f.clone()], ContactInput::RawProfile);
        let traj = WheelProfile::new(r, vec![f.clone()], ContactInput::CentreTrajectory);
        let centre = traj.irregularity(0.0);
        assert!(
            centre < f.depth_m && centre > 0.5 * f.depth_m,
            "centre drop {centre}"
        );
        for i in -400..400 {
            let u = i as f64 * 1e-4;
            assert!(
                traj.irregularity(u) <= raw.raw(u) + 1e-8,
                "u={u}: the rigid wheel cannot sink below its profile"
            );
        }
    }

    #[test]
    fn chord_depth_and_bad_input() {
        let r = 0.475;
        let f = Flat::new(0, 0.1, None, 0.0, FlatShape::Chord, r).unwrap();
        assert!(
            (f.depth_m - 0.1 * 0.1 / (8.0 * r)).abs() < 1e-5,
            "close to L²/8R"
        );
        assert!((f.depth_m - r * (1.0 - (1.0 - (0.05 / r).powi(2)).sqrt())).abs() < 1e-15);
        assert!(Flat::new(0, 1.2, None, 0.0, FlatShape::Haversine, r).is_err());
        assert!(Flat::new(0, f64::NAN, None, 0.0, FlatShape::Haversine, r).is_err());
        assert!(Flat::new(0, 0.1, Some(0.002), 0.0, FlatShape::Chord, r).is_err());
    }
}
