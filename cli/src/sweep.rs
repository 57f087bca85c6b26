//! Parameter sweeps: a grid over speed × flat length × load × law on top of a base scenario, run in
//! parallel, one CSV row of peaks per run, shardable across machines.
use crate::commands::{create_dir, io, progress, write, Done, Outcome};
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::{run_recording, Recorder};
use railfmu::error::{Error, InputError, Result};
use railfmu::input::scenario::Scenario;
use railfmu::track::Law;
use rayon::prelude::*;
use serde::Deserialize;
use std::ops::Range;
use std::path::Path;

/// The `[grid]` table of a sweep file; every list is optional (absent: the base scenario's value), but
/// a list that is given must not be empty.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    pub speeds_kmh: Option<Vec<f64>>,
    pub flat_lengths_mm: Option<Vec<f64>>,
    /// Depths paired with `flat_lengths_mm` (same length); omitted: L²/16R.
    pub flat_depths_mm: Option<Vec<f64>>,
    pub loads_kn: Option<Vec<f64>>,
    /// Applied to both pad and ballast.
    pub laws: Option<Vec<Law>>,
}

/// One point of the grid.
#[derive(Debug, Clone)]
pub struct Point {
    pub index: usize,
    pub scenario: Scenario,
}

impl Point {
    /// The point's grid values, as a user reads them.
    pub fn label(&self) -> String {
        let s = &self.scenario;
        let flat = s.flats.first().map_or(String::new(), |f| {
            format!(", flat_length_mm = {}", f.length_mm)
        });
        format!(
            "speed_kmh = {}{flat}, load_kn = {}",
            s.speed_kmh, s.static_wheel_load_kn
        )
    }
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
        let g = &grid;
        for (axis, len) in [
            ("speeds_kmh", g.speeds_kmh.as_ref().map(Vec::len)),
            ("flat_lengths_mm", g.flat_lengths_mm.as_ref().map(Vec::len)),
            ("flat_depths_mm", g.flat_depths_mm.as_ref().map(Vec::len)),
            ("loads_kn", g.loads_kn.as_ref().map(Vec::len)),
            ("laws", g.laws.as_ref().map(Vec::len)),
        ] {
            if len == Some(0) {
                return Err(InputError::Invalid {
                    field: format!("grid.{axis}"),
                    reason: "is empty: give at least one value, or leave the key out to use the base scenario's".into(),
                }
                .into());
            }
        }
        if let Some(d) = &g.flat_depths_mm {
            if Some(d.len()) != g.flat_lengths_mm.as_ref().map(Vec::len) {
                return Err(InputError::Invalid {
                    field: "grid.flat_depths_mm".into(),
                    reason: "must pair one to one with grid.flat_lengths_mm".into(),
                }
                .into());
            }
        }
        if g.flat_lengths_mm.is_some() && base.flats.is_empty() {
            return Err(InputError::Invalid {
                field: "grid.flat_lengths_mm".into(),
                reason: "the base scenario needs a [[flat]] to vary".into(),
            }
            .into());
        }
        let sweep = Self { base, grid };
        // Every point must describe a valid run before any runs: a bad grid value fails now.
        for p in sweep.points() {
            p.scenario.build().map_err(|e| InputError::Invalid {
                field: format!("grid point {} ({})", p.index, p.label()),
                reason: e.to_string(),
            })?;
        }
        Ok(sweep)
    }

    /// Every grid point in a fixed order (speed slowest … law fastest).
    pub fn points(&self) -> Vec<Point> {
        let b = &self.base;
        let g = &self.grid;
        let speeds = g.speeds_kmh.clone().unwrap_or(vec![b.speed_kmh]);
        let flats: Vec<(Option<f64>, Option<f64>)> = match &g.flat_lengths_mm {
            None => vec![(None, None)],
            Some(ls) => ls
                .iter()
                .enumerate()
                .map(|(i, l)| {
                    (
                        Some(*l),
                        g.flat_depths_mm.as_ref().and_then(|d| d.get(i).copied()),
                    )
                })
                .collect(),
        };
        let loads = g.loads_kn.clone().unwrap_or(vec![b.static_wheel_load_kn]);
        let laws: Vec<Option<Law>> = match &g.laws {
            None => vec![None],
            Some(ls) => ls.iter().map(|l| Some(*l)).collect(),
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

/// A sweep keeps only each run's summary, not its series.
struct Discard;

impl Recorder for Discard {
    fn start(&mut self, _: &[String], _: usize) -> Result<()> {
        Ok(())
    }
    fn row(&mut self, _: &[f64]) -> Result<()> {
        Ok(())
    }
}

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
    let result = built
        .map_err(Error::from)
        .and_then(|(cfg, opts)| run_recording(&mut Model::new(cfg), &opts, &mut Discard));
    match result {
        Ok(sm) => {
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

/// The grid indices of shard `i` of `n`: a contiguous block, the first `points % n` blocks one point
/// longer, so the shards in order are the grid in order.
pub fn shard_range(points: usize, i: usize, n: usize) -> Range<usize> {
    let (size, extra) = (points / n, points % n);
    let start = i * size + i.min(extra);
    start..start + size + usize::from(i < extra)
}

/// File name of shard `i` of `n` (`sweep.csv` when unsharded).
pub fn file_name(i: usize, n: usize) -> String {
    if n == 1 {
        "sweep.csv".into()
    } else {
        format!("sweep-{i}-of-{n}.csv")
    }
}

/// `railfmu sweep` (and `indicator calibrate`): runs the shard's points in parallel and writes their
/// rows in grid order; shard 0 (or an unsharded run) writes the header.
pub fn run(path: &Path, out: &Path, jobs: Option<usize>, shard: Option<&str>) -> Outcome {
    let text = std::fs::read_to_string(path).map_err(io(format!("reading {}", path.display())))?;
    let sw = Sweep::from_toml(&text, &path.display().to_string())?;
    let (i, n) = shard.map(parse_shard).transpose()?.unwrap_or((0, 1));
    let all = sw.points();
    let points = &all[shard_range(all.len(), i, n)];
    create_dir(out)?;
    let file = out.join(file_name(i, n));
    // Written before the runs: an unwritable --out fails now.
    write(&file, "")?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .expect("thread pool");
    let pb = progress(points.len(), "runs");
    let rows: Vec<String> = pool.install(|| {
        points
            .par_iter()
            .map(|p| {
                let row = run_point(p);
                pb.inc(1);
                row
            })
            .collect()
    });
    pb.finish_and_clear();
    let mut csv = if i == 0 {
        format!("{HEADER}\n")
    } else {
        String::new()
    };
    for r in &rows {
        csv.push_str(r);
        csv.push('\n');
    }
    write(&file, &csv)?;
    let failed = rows.iter().filter(|r| !r.ends_with(',')).count();
    eprintln!(
        "{} runs (grid points {:?} of {}) written to {}",
        rows.len(),
        shard_range(all.len(), i, n),
        all.len(),
        file.display()
    );
    Ok(Done::failures(failed, rows.len(), "runs"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_expands_and_shards_are_contiguous_blocks() {
        let text = "speed_kmh = 100\nstatic_wheel_load_kn = 103\n[[flat]]\nwheel = \"1L\"\nlength_mm = 50\n[grid]\nspeeds_kmh = [40, 80, 120]\nflat_lengths_mm = [30, 60]\nlaws = [\"linear\", \"nonlinear\"]\n";
        let sw = Sweep::from_toml(text, "s").unwrap();
        assert_eq!(sw.points().len(), 12);
        let (i, n) = parse_shard("1/3").unwrap();
        assert_eq!(shard_range(12, i, n), 4..8);
        for (points, n) in [(12, 3), (10, 4), (3, 5), (0, 2)] {
            let blocks: Vec<_> = (0..n).flat_map(|i| shard_range(points, i, n)).collect();
            assert_eq!(
                blocks,
                (0..points).collect::<Vec<_>>(),
                "{points} points, {n} shards"
            );
        }
        assert!(parse_shard("3/3").is_err());
    }

    #[test]
    fn empty_axes_and_bad_points_are_refused() {
        let base = "speed_kmh = 100\nstatic_wheel_load_kn = 103\n[[flat]]\nwheel = \"1L\"\nlength_mm = 50\n[grid]\n";
        let err = |grid: &str| {
            Sweep::from_toml(&format!("{base}{grid}"), "s")
                .unwrap_err()
                .to_string()
        };
        assert!(err("speeds_kmh = []\n").contains("grid.speeds_kmh"));
        assert!(err("laws = []\n").contains("grid.laws"));
        let e = err("speeds_kmh = [-10, 100]\n");
        assert!(
            e.contains("speed_kmh = -10") && e.contains("must be > 0"),
            "{e}"
        );
    }
}
