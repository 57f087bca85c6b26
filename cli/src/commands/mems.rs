//! `railfmu mems design|respond`: the chapter 7 accelerometer.
use super::{io, write};
use clap::Subcommand;
use railfmu::error::{InputError, Result};
use railfmu::mems::{MemsParams, MemsSensor};
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum Mems {
    /// The design calculation of sec. 7.4–7.6 (Table 7.3 inputs).
    Design {
        #[arg(long)]
        json: bool,
    },
    /// Run the dynamic sensor on a CSV of `t_s,accel_m_s2` (header required); writes displacement,
    /// capacitances and output voltage.
    Respond {
        #[arg(long)]
        input: PathBuf,
        /// Output CSV (default: stdout).
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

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
    let mut samples = Vec::new();
    for (n, line) in text.lines().enumerate().skip(1) {
        if line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        if f.len() < 2 {
            return Err(bad(n + 1, "expected `t_s,accel_m_s2`".into()).into());
        }
        let num = |s: &str| {
            s.trim()
                .parse::<f64>()
                .map_err(|e| bad(n + 1, format!("`{s}`: {e}")))
        };
        samples.push((num(f[0])?, num(f[1])?));
    }
    if samples.len() < 2 {
        return Err(bad(1, "need at least two samples".into()).into());
    }
    let mut sensor = MemsSensor::new(&MemsParams::default())?;
    let mut csv = String::from("t_s,accel_m_s2,displacement_m,c1_f,c2_f,output_v,on_stop\n");
    let mut prev = samples[0].0;
    for (i, &(t, a)) in samples.iter().enumerate() {
        let r = if i == 0 {
            sensor.step(a, 1e-9)?
        } else {
            if t <= prev {
                return Err(bad(i + 2, format!("time {t} does not increase")).into());
            }
            let r = sensor.step(a, t - prev)?;
            prev = t;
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
