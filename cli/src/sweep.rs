//! Parameter sweeps: a grid over speed × flat length × load × law on top of a base scenario, run in
//! parallel, one CSV row of peaks per run, shardable across machines.
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::run;
use railfmu::error::{Error, InputError, Result};
use railfmu::input::scenario::Scenario;
use railfmu::track::Law;
use serde::Deserialize;

/// The `[grid]` table of a sweep file; every list is optional (the base scenario's value is used).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    #[serde(default)]
    pub speeds_kmh: Vec<f64>,
    #[serde(default)]
    pub flat_lengths_mm: Vec<f64>,
    /// Depths paired with `flat_lengths_mm` (same length); omitted: L²/16R.
    #[serde(default)]
    pub flat_depths_mm: Vec<f64>,
    #[serde(default)]
    pub loads_kn: Vec<f64>,
    /// Applied to both pad and ballast.
    #[serde(default)]
    pub laws: Vec<Law>,
}

/// One point of the grid.
#[derive(Debug, Clone)]
pub struct Point {
    pub index: usize,
    pub scenario: Scenario,
}

/// A parsed sweep: the base scenario and its grid.
#[derive(Debug, Clone)]
pub struct Sweep {
    pub base: Scenario,
    pub grid: Grid,
}

impl Sweep {
    /// Parses a sweep file: scenario keys plus a `[grid]` table.
    pub fn from_toml(text: &str, path: &str) -> Result<Self> {
        let mut table: toml::Table = toml::from_str(text).map_err(|e| Error::Scenario {
            path: path.into(),
            message: e.to_string(),
        })?;
        let grid = match table.remove("grid") {
            Some(g) => Grid::deserialize(g).map_err(|e| Error::Scenario {
                path: path.into(),
                message: format!("[grid]: {e}"),
            })?,
            None => Grid::default(),
        };
        let base =
            Scenario::deserialize(toml::Value::Table(table)).map_err(|e| Error::Scenario {
                path: path.into(),
                message: e.to_string(),
            })?;
        if !grid.flat_depths_mm.is_empty()
            && grid.flat_depths_mm.len() != grid.flat_lengths_mm.len()
        {
            return Err(InputError::Invalid {
                field: "grid.flat_depths_mm".into(),
                reason: "must pair one to one with grid.flat_lengths_mm".into(),
            }
            .into());
        }
        if !grid.flat_lengths_mm.is_empty() && base.flats.is_empty() {
            return Err(InputError::Invalid {
                field: "grid.flat_lengths_mm".into(),
                reason: "the base scenario needs a [[flat]] to vary".into(),
            }
            .into());
        }
        Ok(Self { base, grid })
    }

    /// Every grid point in a fixed order (speed slowest … law fastest).
    pub fn points(&self) -> Vec<Point> {
        let b = &self.base;
        let or = |v: &Vec<f64>, d: f64| if v.is_empty() { vec![d] } else { v.clone() };
        let speeds = or(&self.grid.speeds_kmh, b.speed_kmh);
        let flats: Vec<(Option<f64>, Option<f64>)> = if self.grid.flat_lengths_mm.is_empty() {
            vec![(None, None)]
        } else {
            self.grid
                .flat_lengths_mm
                .iter()
                .enumerate()
                .map(|(i, l)| (Some(*l), self.grid.flat_depths_mm.get(i).copied()))
                .collect()
        };
        let loads = or(&self.grid.loads_kn, b.static_wheel_load_kn);
        let laws: Vec<Option<Law>> = if self.grid.laws.is_empty() {
            vec![None]
        } else {
            self.grid.laws.iter().map(|l| Some(*l)).collect()
        };
        let mut out = Vec::new();
        for &v in &speeds {
            for &(len, depth) in &flats {
                for &p in &loads {
                    for &law in &laws {
                        let mut s = b.clone();
                        s.speed_kmh = v;
                        s.static_wheel_load_kn = p;
                        if let Some(l) = len {
                            s.flats[0].length_mm = l;
                            s.flats[0].depth_mm = depth;
                        }
                        if let Some(l) = law {
                            s.pad = l;
                            s.ballast = l;
                        }
                        out.push(Point {
                            index: out.len(),
                            scenario: s,
                        });
                    }
                }
            }
        }
        out
    }
}

/// CSV header of a sweep.
pub const HEADER: &str = "index,speed_kmh,flat_length_mm,flat_depth_mm,load_kn,pad,ballast,impact_factor,peak_contact_force_kn,peak_wheel_accel_g,wheel_velocity_change_m_s,peak_cross_wheel_accel_g,peak_rail_accel_g_L,peak_rail_accel_g_R,loss_of_contact_ms,wall_time_s,error";

/// Runs one point; a failed run becomes a row with its error, so one bad point does not stop a sweep.
pub fn run_point(p: &Point) -> String {
    let s = &p.scenario;
    let built = s.build();
    let (len, depth) = match &built {
        Ok((cfg, _)) => cfg
            .flats
            .first()
            .map_or((0.0, 0.0), |f| (f.length_m * 1e3, f.depth_m * 1e3)),
        Err(_) => (f64::NAN, f64::NAN),
    };
    let law = |l: Law| {
        if l == Law::Linear {
            "linear"
        } else {
            "nonlinear"
        }
    };
    let prefix = format!(
        "{},{},{:.4},{:.5},{},{},{}",
        p.index,
        s.speed_kmh,
        len,
        depth,
        s.static_wheel_load_kn,
        law(s.pad),
        law(s.ballast)
    );
    let result = built.map_err(Error::from).and_then(|(cfg, opts)| {
        let mut m = Model::new(cfg);
        run(&mut m, &opts)
    });
    match result {
        Ok(r) => {
            let sm = &r.summary;
            let w = &sm.defective_wheel;
            let cross = if w.ends_with('L') {
                w.replace('L', "R")
            } else {
                w.replace('R', "L")
            };
            format!(
                "{prefix},{:.6},{:.4},{:.4},{:.6},{:.4},{:.4},{:.4},{:.4},{:.3},",
                sm.impact_factor,
                sm.peak_contact_force_n[w] * 1e-3,
                sm.peak_wheel_accel_g[w],
                sm.wheel_velocity_change_m_s[w],
                sm.peak_wheel_accel_g[&cross],
                sm.peak_rail_accel_g["L"],
                sm.peak_rail_accel_g["R"],
                sm.loss_of_contact_ms,
                sm.wall_time_s
            )
        }
        Err(e) => format!("{prefix},,,,,,,,,,\"{}\"", e.to_string().replace('"', "'")),
    }
}

/// Parses `I/N` (0-based shard I of N).
pub fn parse_shard(s: &str) -> Result<(usize, usize), InputError> {
    let bad = || InputError::Invalid {
        field: "--shard".into(),
        reason: format!("`{s}` is not I/N with 0 <= I < N"),
    };
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_expands_and_shards_partition_it() {
        let text = "speed_kmh = 100\nstatic_wheel_load_kn = 103\n[[flat]]\nwheel = \"1L\"\nlength_mm = 50\n[grid]\nspeeds_kmh = [40, 80, 120]\nflat_lengths_mm = [30, 60]\nlaws = [\"linear\", \"nonlinear\"]\n";
        let sw = Sweep::from_toml(text, "s").unwrap();
        let pts = sw.points();
        assert_eq!(pts.len(), 12);
        let (i, n) = parse_shard("1/3").unwrap();
        let shard: Vec<usize> = pts
            .iter()
            .filter(|p| p.index % n == i)
            .map(|p| p.index)
            .collect();
        assert_eq!(shard, vec![1, 4, 7, 10]);
        assert!(parse_shard("3/3").is_err());
    }
}
