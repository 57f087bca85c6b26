//! `railfmu indicator calibrate|fit|estimate`: the smart-wheelset flat-size indicator (thesis ch. 6).
use super::{io, write, Done, Outcome};
use clap::Subcommand;
use railfmu::error::{positive, Result};
use railfmu::indicator::{
    read_sweep, removal_limit, Basis, Bound, ByLoad, Feature, Fit, Fits, LoadCase, FLAT_RANGE_MM,
    ROUND_TRIP_MIN_SPEED_KMH,
};
use serde_json::json;
use std::path::{Path, PathBuf};
use validation::plot::{plot, Curve, Style};

#[derive(Subcommand)]
pub enum Indicator {
    /// Run the calibration sweep (speed × flat length × load) in parallel and fit it: DIR/sweep.csv,
    /// plots, and DIR/fit.json (or the `--fit-out` file). The shipped calibration: `railfmu indicator calibrate
    /// validation/indicator/calibration.toml --out validation/indicator --fit-out src/indicator/fit.json`.
    Calibrate {
        /// Sweep file (a scenario with a [grid]), e.g. validation/indicator/calibration.toml.
        sweep: PathBuf,
        /// Output directory for sweep.csv.
        #[arg(long, value_name = "DIR", default_value = "out")]
        out: PathBuf,
        /// Worker threads (default: all cores).
        #[arg(long, value_name = "N")]
        jobs: Option<usize>,
        /// Write the fit here instead of DIR/fit.json (the shipped calibration is src/indicator/fit.json).
        #[arg(long)]
        fit_out: Option<PathBuf>,
    },
    /// Fit the compound polynomials to DIR/sweep.csv: DIR/fit.json and plots.
    Fit {
        /// Directory holding sweep.csv from `indicator calibrate`; fit.json and the plots go there too.
        dir: PathBuf,
    },
    /// Flat length from a measured axle-box velocity change or peak acceleration, with the alarm.
    Estimate {
        /// Peak-to-peak axle-box vertical velocity across the strike (m/s, > 0): the recommended
        /// indicator at full load.
        #[arg(long, required_unless_present = "accel_g", conflicts_with = "accel_g")]
        velocity_change_m_s: Option<f64>,
        /// Peak axle-box acceleration (g, > 0): the thesis' indicator, recommended for the empty car.
        #[arg(long)]
        accel_g: Option<f64>,
        /// Train speed (km/h, > 0).
        #[arg(long)]
        speed_kmh: f64,
        /// Wheel load of the calibration: full (103 kN) or empty (5 kN).
        #[arg(long, value_parser = ["full", "empty"])]
        load: String,
        /// A fit.json from `indicator fit` (default: the committed calibration).
        #[arg(long, value_name = "FILE")]
        fit: Option<PathBuf>,
        /// Removal limit for the alarm: AAR 50.8 mm, Transport Canada 63.5 mm, Swedish 40 mm.
        #[arg(long, default_value = "aar", value_parser = ["aar", "transport-canada", "swedish"])]
        limit: String,
        /// JSON instead of one line.
        #[arg(long)]
        json: bool,
    },
}

pub fn run(cmd: &Indicator) -> Outcome {
    match cmd {
        Indicator::Calibrate {
            sweep,
            out,
            jobs,
            fit_out,
        } => {
            let t = std::time::Instant::now();
            let done = crate::sweep::run(sweep, out, *jobs, None)?;
            eprintln!("calibration sweep: {:.1} s", t.elapsed().as_secs_f64());
            fit(out, fit_out.as_deref())?;
            Ok(done)
        }
        Indicator::Fit { dir } => fit(dir, None).map(|()| Done::All),
        Indicator::Estimate {
            velocity_change_m_s,
            accel_g,
            speed_kmh,
            load,
            fit,
            limit,
            json,
        } => {
            // A sign error of a sensor must not read as a small flat: only positive magnitudes.
            let (feature, measured) = match (velocity_change_m_s, accel_g) {
                (Some(d), _) => (
                    Feature::VelocityChange,
                    positive("--velocity-change-m-s", *d)?,
                ),
                (None, Some(a)) => (Feature::PeakAccel, positive("--accel-g", *a)?),
                (None, None) => unreachable!("clap requires one of them"),
            };
            estimate(
                feature,
                measured,
                positive("--speed-kmh", *speed_kmh)?,
                load,
                fit.as_deref(),
                limit,
                *json,
            )
            .map(|()| Done::All)
        }
    }
}

/// Fits both load cases of `feature` and plots them into `dir`.
fn fit_feature(dir: &Path, feature: Feature) -> Result<ByLoad<Fit>> {
    let path = dir.join("sweep.csv");
    let text = std::fs::read_to_string(&path).map_err(io(format!("reading {}", path.display())))?;
    let data = read_sweep(&text, &path.display().to_string(), feature)?;
    let fits = ByLoad {
        full: Fit::calibrate(feature, LoadCase::Full, &data.full)?,
        empty: Fit::calibrate(feature, LoadCase::Empty, &data.empty)?,
    };
    let unit = feature.unit();
    for (f, data, name) in [
        (&fits.full, &data.full, "full"),
        (&fits.empty, &data.empty, "empty"),
    ] {
        println!(
            "{} {name}: {} samples, R² = {:.5}, rms {:.4} {unit}, max {:.4} {unit}; cond(AᵀA) scaled {:.3e}, monomial {:.3e}",
            feature.name(),
            f.samples,
            f.r_squared,
            f.rms_residual,
            f.max_residual,
            f.condition_number_scaled,
            f.condition_number_monomial
        );
        let rt = f.round_trip(data)?;
        println!(
            "  round trip at v >= {ROUND_TRIP_MIN_SPEED_KMH} km/h: {:.0} % of {} grid points within 5 mm, {:.0} % beyond the calibrated lengths",
            100.0 * rt.within_5mm,
            rt.points,
            100.0 * rt.beyond_range
        );
        let mut lengths: Vec<f64> = data.iter().map(|s| s.flat_length_mm).collect();
        lengths.sort_by(f64::total_cmp);
        lengths.dedup();
        let v: Vec<f64> = (0..=140).map(f64::from).collect();
        let mut curves = Vec::new();
        for (i, &l) in lengths.iter().enumerate() {
            let fitted = v
                .iter()
                .map(|&v| f.value_in(Basis::ThesisMonomials, v, l))
                .collect();
            curves.push(Curve::line(&format!("{l} mm"), &v, fitted, i));
            let (xs, ys): (Vec<f64>, Vec<f64>) = data
                .iter()
                .filter(|s| s.flat_length_mm == l)
                .map(|s| (s.speed_kmh, s.value))
                .unzip();
            curves.push(Curve {
                label: None,
                x: xs,
                y: ys,
                style: Style::Points,
                colour: i,
            });
        }
        let (file, label) = match feature {
            Feature::PeakAccel => (format!("fit_{name}.svg"), "peak axle-box acceleration (g)"),
            Feature::VelocityChange => (
                format!("fit_velocity_{name}.svg"),
                "axle-box velocity change (m/s)",
            ),
        };
        plot(
            &dir.join(file),
            &format!(
                "Indicator fit ({}), {name} load: lines fitted, dots simulated",
                feature.name()
            ),
            "v (km/h)",
            label,
            &curves,
        )?;
    }
    Ok(fits)
}

fn fit(dir: &Path, out: Option<&Path>) -> Result<()> {
    let fits = Fits {
        peak_accel: fit_feature(dir, Feature::PeakAccel)?,
        velocity_change: fit_feature(dir, Feature::VelocityChange)?,
    };
    let path = out.map_or_else(|| dir.join("fit.json"), Path::to_path_buf);
    write(
        &path,
        &(serde_json::to_string_pretty(&fits).expect("fit serialises") + "\n"),
    )?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

fn estimate(
    feature: Feature,
    measured: f64,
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
    let e = fits.get(feature, load).estimate(measured, v)?;
    let out = json!({
        "flat_length_mm": e.flat_length_mm,
        "feature": feature.name(),
        "flat_depth_mm": e.flat_length_mm.powi(2) / (16.0 * 475.0), // eq. 3.51, R = 475 mm
        "roots_mm": e.roots_mm,
        "ambiguous": e.ambiguous,
        "bound": e.bound,
        "alarm": e.flat_length_mm >= lim.length_mm,
        "limit": lim.name,
        "limit_mm": lim.length_mm,
        "limit_source": lim.source,
        "calibrated_range_mm": [FLAT_RANGE_MM.0, FLAT_RANGE_MM.1],
    });
    if feature != load.recommended_feature() {
        eprintln!(
            "note: for the {} car the {} indicator is the more accurate one (README, \"Smart-wheelset indicator\")",
            if load == LoadCase::Full { "full" } else { "empty" },
            load.recommended_feature().name()
        );
    }
    if as_json {
        println!("{}", serde_json::to_string_pretty(&out).expect("json"));
    } else {
        println!(
            "flat length {}{:.1} mm{} ({} indicator) — {} ({} limit {} mm)",
            match e.bound {
                Some(Bound::AtMost) => "at most ",
                Some(Bound::AtLeast) => "at least ",
                None => "",
            },
            e.flat_length_mm,
            if e.ambiguous {
                format!(" (ambiguous: {:?})", e.roots_mm)
            } else if e.bound.is_some() {
                " (beyond the calibrated range)".into()
            } else {
                String::new()
            },
            feature.name(),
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
