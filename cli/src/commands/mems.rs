//! `railfmu mems design|respond`: the chapter 7 accelerometer.
use super::{io, write};
use clap::Subcommand;
use railfmu::error::{InputError, Result};
use railfmu::input::units::STANDARD_GRAVITY_M_S2;
use railfmu::mems::{MemsParams, MemsSensor};
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum Mems {
    /// The design calculation of sec. 7.4–7.6 (Table 7.3 inputs).
    Design {
        /// JSON instead of one line per number.
        #[arg(long)]
        json: bool,
    },
    /// Run the dynamic sensor on a measured or simulated acceleration record (at rest under the first
    /// sample, the input linear between samples); writes displacement, capacitances and output
    /// voltage per sample.
    Respond {
        /// CSV with a header naming its units: `t_s,accel_m_s2` (SI), or `t_ms,accel_g` (converted);
        /// one sample per line, times increasing. A file without a header is refused.
        #[arg(long, value_name = "CSV")]
        input: PathBuf,
        /// Output CSV (default: stdout).
        #[arg(long, value_name = "CSV")]
        out: Option<PathBuf>,
    },
}

/// The accepted input headers and their factors to SI: (time column, s per unit; acceleration
/// column, m/s² per unit).
const HEADERS: [(&str, f64, &str, f64); 2] = [
    ("t_s", 1.0, "accel_m_s2", 1.0),
    ("t_ms", 1e-3, "accel_g", STANDARD_GRAVITY_M_S2),
];

pub fn run(cmd: &Mems) -> Result<()> {
    match cmd {
        Mems::Design { json } => {
            let d = MemsParams::default().design()?;
            let v = serde_json::to_value(&d).expect("design serialises");
            if *json {
                println!("{}", serde_json::to_string_pretty(&v).expect("json"));
            } else {
                for (k, x) in v.as_object().expect("object") {
                    println!("{k:38} {x}");
                }
            }
            Ok(())
        }
        Mems::Respond { input, out } => respond(input, out.as_ref()),
    }
}

fn respond(input: &PathBuf, out: Option<&PathBuf>) -> Result<()> {
    let text =
        std::fs::read_to_string(input).map_err(io(format!("reading {}", input.display())))?;
    let bad = |line: usize, reason: String| InputError::Invalid {
        field: format!("{}:{line}", input.display()),
        reason,
    };
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines
        .next()
        .ok_or_else(|| bad(1, "the file is empty".into()))?;
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    let known = || {
        HEADERS
            .iter()
            .map(|(t, _, a, _)| format!("`{t},{a}`"))
            .collect::<Vec<_>>()
            .join(" or ")
    };
    let &(_, t_scale, _, a_scale) = HEADERS
        .iter()
        .find(|(t, _, a, _)| cols.len() == 2 && cols[0] == *t && cols[1] == *a)
        .ok_or_else(|| {
            let reason = if cols.iter().all(|c| c.parse::<f64>().is_ok()) {
                format!(
                    "no header: the first line must name the columns and their units, {}",
                    known()
                )
            } else {
                format!("unknown header `{header}`: expected {}", known())
            };
            bad(1, reason)
        })?;
    let mut samples = Vec::new();
    for (n, line) in lines {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 2 {
            return Err(bad(
                n + 1,
                format!("expected two columns like the header `{header}`"),
            )
            .into());
        }
        let num = |s: &str| {
            let v = s
                .trim()
                .parse::<f64>()
                .map_err(|e| bad(n + 1, format!("`{s}`: {e}")))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(bad(n + 1, format!("`{s}` is not a finite number")))
            }
        };
        samples.push((t_scale * num(f[0])?, a_scale * num(f[1])?));
    }
    if samples.len() < 2 {
        return Err(bad(1, "need at least two samples".into()).into());
    }
    let mut sensor = MemsSensor::new(&MemsParams::default())?;
    let mut csv = String::from("t_s,accel_m_s2,displacement_m,c1_f,c2_f,output_v,on_stop\n");
    // At rest under the first sample, then linear between samples (exact for that interpolant).
    let (mut t_prev, mut a_prev) = samples[0];
    for (i, &(t, a)) in samples.iter().enumerate() {
        let r = if i == 0 {
            sensor.settle(a)?
        } else {
            if t <= t_prev {
                return Err(bad(i + 2, "time does not increase".into()).into());
            }
            let r = sensor.step(a_prev, a, t - t_prev)?;
            (t_prev, a_prev) = (t, a);
            r
        };
        csv.push_str(&format!(
            "{t},{a},{},{},{},{},{}\n",
            r.displacement_m,
            r.c1_f,
            r.c2_f,
            r.output_v,
            u8::from(r.on_stop)
        ));
    }
    match out {
        Some(p) => write(p, &csv),
        None => {
            print!("{csv}");
            Ok(())
        }
    }
}
