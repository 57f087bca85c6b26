//! `railfmu indicator calibrate|fit|estimate`: the smart-wheelset flat-size indicator (thesis ch. 6).
use super::{io, write};
use clap::Subcommand;
use railfmu::error::{InputError, Result};
use railfmu::indicator::{removal_limit, Basis, Fit, Fits, LoadCase, Sample, FLAT_RANGE_MM};
use railfmu::plot::lines;
use serde_json::json;
use std::path::{Path, PathBuf};

#[derive(Subcommand)]
pub enum Indicator {
    /// Run the calibration sweep (speed × flat length × load) in parallel: DIR/sweep.csv.
    Calibrate {
        sweep: PathBuf,
        #[arg(long, default_value = "out")]
        out: PathBuf,
        #[arg(long)]
        jobs: Option<usize>,
    },
    /// Fit the compound polynomials to DIR/sweep.csv: DIR/fit.json and plots.
    Fit { dir: PathBuf },
    /// Flat length from a measured peak axle-box acceleration.
    Estimate {
        #[arg(long)]
        accel_g: f64,
        #[arg(long)]
        speed_kmh: f64,
        /// `full` (103 kN) or `empty` (5 kN).
        #[arg(long)]
        load: String,
        /// A fit.json from `indicator fit` (default: the committed calibration).
        #[arg(long)]
        fit: Option<PathBuf>,
        /// Removal limit for the alarm: aar (50.8 mm), transport-canada (63.5 mm), swedish (40 mm).
        #[arg(long, default_value = "aar")]
        limit: String,
        #[arg(long)]
        json: bool,
    },
}

pub fn run(cmd: &Indicator) -> Result<()> {
    match cmd {
        Indicator::Calibrate { sweep, out, jobs } => crate::run_sweep(sweep, out, *jobs, None),
        Indicator::Fit { dir } => fit(dir),
        Indicator::Estimate {
            accel_g,
            speed_kmh,
            load,
            fit,
            limit,
            json,
        } => estimate(*accel_g, *speed_kmh, load, fit.as_deref(), limit, *json),
    }
}

/// Reads the calibration samples of a sweep CSV, split by load case (103 kN full, 5 kN empty).
pub fn read_samples(path: &Path) -> Result<(Vec<Sample>, Vec<Sample>)> {
    let text = std::fs::read_to_string(path).map_err(io(format!("reading {}", path.display())))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or_else(|| InputError::Invalid {
                field: path.display().to_string(),
                reason: format!("no `{name}` column"),
            })
    };
    let (iv, il, ip, ia, ie) = (
        col("speed_kmh")?,
        col("flat_length_mm")?,
        col("load_kn")?,
        col("peak_wheel_accel_g")?,
        col("error")?,
    );
    let (mut full, mut empty) = (Vec::new(), Vec::new());
    for (n, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        let bad = |reason: String| InputError::Invalid {
            field: format!("{}:{}", path.display(), n + 2),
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
            peak_accel_g: num(ia)?,
        };
        match num(ip)? {
            p if p == LoadCase::Full.static_wheel_load_kn() => full.push(s),
            p if p == LoadCase::Empty.static_wheel_load_kn() => empty.push(s),
            p => {
                return Err(bad(format!("load {p} kN is neither full (103) nor empty (5)")).into())
            }
        }
    }
    Ok((full, empty))
}

fn fit(dir: &Path) -> Result<()> {
    let (full, empty) = read_samples(&dir.join("sweep.csv"))?;
    let fits = Fits {
        full: Fit::calibrate(LoadCase::Full, &full)?,
        empty: Fit::calibrate(LoadCase::Empty, &empty)?,
    };
    write(
        &dir.join("fit.json"),
        &(serde_json::to_string_pretty(&fits).expect("fit serialises") + "\n"),
    )?;
    for (f, data, name) in [(&fits.full, &full, "full"), (&fits.empty, &empty, "empty")] {
        println!(
            "{name}: {} samples, R² = {:.5}, rms {:.3} g, max {:.3} g; cond(AᵀA) scaled {:.3e}, monomial {:.3e}",
            f.samples, f.r_squared, f.rms_residual_g, f.max_residual_g, f.condition_number_scaled, f.condition_number_monomial
        );
        let mut lengths: Vec<f64> = data.iter().map(|s| s.flat_length_mm).collect();
        lengths.sort_by(f64::total_cmp);
        lengths.dedup();
        let v: Vec<f64> = (0..=140).map(f64::from).collect();
        let mut ys: Vec<(String, Vec<f64>)> = Vec::new();
        for &l in &lengths {
            ys.push((
                format!("fit {l} mm"),
                v.iter()
                    .map(|&v| f.peak_in(Basis::ThesisMonomials, v, l))
                    .collect(),
            ));
        }
        let ys: Vec<(&str, Vec<f64>)> = ys.iter().map(|(n, y)| (n.as_str(), y.clone())).collect();
        lines(
            &dir.join(format!("fit_{name}.svg")),
            &format!("Indicator fit, {name} load"),
            "v (km/h)",
            "peak axle-box acceleration (g)",
            &v,
            &ys,
        )?;
    }
    eprintln!("wrote {}", dir.join("fit.json").display());
    Ok(())
}

fn estimate(
    accel_g: f64,
    v: f64,
    load: &str,
    fit: Option<&Path>,
    limit: &str,
    as_json: bool,
) -> Result<()> {
    let fits = match fit {
        Some(p) => Fits::from_json(
            &std::fs::read_to_string(p).map_err(io(format!("reading {}", p.display())))?,
        )?,
        None => Fits::committed()?,
    };
    let load = LoadCase::parse(load)?;
    let lim = removal_limit(limit)?;
    let f = fits.for_load(load);
    let e = f.estimate(accel_g, v)?;
    let out = json!({
        "flat_length_mm": e.flat_length_mm,
        "flat_depth_mm": e.flat_length_mm.powi(2) / (16.0 * 475.0), // eq. 3.51, R = 475 mm
        "roots_mm": e.roots_mm,
        "ambiguous": e.ambiguous,
        "alarm": e.flat_length_mm >= lim.length_mm,
        "limit": lim.name,
        "limit_mm": lim.length_mm,
        "limit_source": lim.source,
        "calibrated_range_mm": [FLAT_RANGE_MM.0, FLAT_RANGE_MM.1],
    });
    if as_json {
        println!("{}", serde_json::to_string_pretty(&out).expect("json"));
    } else {
        println!(
            "flat length {:.1} mm{} — {} ({} limit {} mm)",
            e.flat_length_mm,
            if e.ambiguous {
                format!(" (ambiguous: {:?})", e.roots_mm)
            } else {
                String::new()
            },
            if out["alarm"] == true {
                "ALARM: remove the wheel"
            } else {
                "within limit"
            },
            lim.name,
            lim.length_mm
        );
    }
    Ok(())
}
