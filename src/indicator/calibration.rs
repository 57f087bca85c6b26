//! Calibration samples: reading a sweep CSV of the calibration grid.
use super::*;
use crate::error::{InputError, Result};

pub type LoadSamples = ByLoad<Vec<Sample>>;

/// Reads the samples of `feature` from the text of a sweep CSV (`source` names it in errors).
pub fn read_sweep(text: &str, source: &str, feature: Feature) -> Result<LoadSamples> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or_else(|| InputError::Invalid {
                field: source.to_string(),
                reason: format!("no `{name}` column"),
            })
    };
    let (iv, il, ip, ia, ie) = (
        col("speed_kmh")?,
        col("flat_length_mm")?,
        col("load_kn")?,
        col(feature.sweep_column())?,
        col("error")?,
    );
    let mut out = LoadSamples::default();
    for (n, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        let bad = |reason: String| InputError::Invalid {
            field: format!("{source}:{}", n + 2),
            reason,
        };
        if f.len() <= ie.max(ia) {
            return Err(bad("short row".into()).into());
        }
        if !f[ie].is_empty() {
            return Err(bad(format!("the run failed: {}", f[ie..].join(","))).into());
        }
        let num = |i: usize| {
            f[i].parse::<f64>()
                .map_err(|e| bad(format!("`{}`: {e}", f[i])))
        };
        let s = Sample {
            speed_kmh: num(iv)?,
            flat_length_mm: num(il)?,
            value: num(ia)?,
        };
        match num(ip)? {
            p if p == LoadCase::Full.static_wheel_load_kn() => out.full.push(s),
            p if p == LoadCase::Empty.static_wheel_load_kn() => out.empty.push(s),
            p => {
                return Err(bad(format!("load {p} kN is neither full (103) nor empty (5)")).into())
            }
        }
    }
    Ok(out)
}
