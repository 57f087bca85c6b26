//! `railfmu modes vehicle|track`: natural frequencies (thesis 3.6).
use clap::Subcommand;
use railfmu::coupled::contact::HERTZ_CONSTANT_N_M15;
use railfmu::error::{positive, Result};
use railfmu::track::modes::{dsm_frequencies, fe_frequencies, SupportReading, TrackEigenModel};
use railfmu::track::TrackParams;
use railfmu::vehicle::modes::{vehicle_modes, MatrixSource};
use railfmu::vehicle::VehicleParams;
use serde::Serialize;

#[derive(Subcommand)]
pub enum Modes {
    /// The 17-DOF vehicle on linearised Hertz springs (eq. 3.69–3.75).
    Vehicle {
        /// Vehicle preset: freight (Tables 4.2/7.1) or sun-dhanasekar (Table 4.1).
        #[arg(long, default_value = "freight", value_parser = VehicleParams::PRESETS)]
        preset: String,
        /// Static wheel load for the linearised Hertz stiffness (kN, > 0).
        #[arg(long, default_value_t = 103.0)]
        static_wheel_load_kn: f64,
        /// Use K_v and C_v exactly as printed after eq. 3.69 instead of the consistent matrices.
        #[arg(long)]
        printed_matrices: bool,
        /// JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// The linear track by the dynamic stiffness method, cross-checked by finite elements (eq. 3.91–3.136).
    Track {
        /// Track preset: thesis-4.1 (Table 4.1) or thesis-4.3 (Table 3.3).
        #[arg(long, default_value = "thesis-4.3", value_parser = TrackParams::PRESETS)]
        preset: String,
        /// Free-ended rail over N spans (N + 1 sleepers, N >= 1); default: the core's pinned 60 m rail
        /// on 100 sleepers.
        #[arg(long, value_name = "N")]
        spans: Option<usize>,
        /// Number of frequencies (>= 1).
        #[arg(long, default_value_t = 10)]
        count: usize,
        /// Put K_s = K_p K_b/(K_p + K_b) (eq. 3.130) under the sleeper mass instead of K_b.
        #[arg(long)]
        printed_ks: bool,
        /// JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Serialize)]
struct Row {
    hz: f64,
    damped_hz: f64,
    mode: String,
}

pub fn run(cmd: &Modes) -> Result<()> {
    match cmd {
        Modes::Vehicle {
            preset,
            static_wheel_load_kn,
            printed_matrices,
            json,
        } => {
            let v = VehicleParams::preset(preset)?;
            let source = if *printed_matrices {
                MatrixSource::Printed
            } else {
                MatrixSource::Consistent
            };
            let load_kn = positive("--static-wheel-load-kn", *static_wheel_load_kn)?;
            let modes = vehicle_modes(&v, load_kn * 1e3, HERTZ_CONSTANT_N_M15, source)?;
            if *json {
                let rows: Vec<Row> = modes
                    .iter()
                    .map(|m| Row {
                        hz: m.hz,
                        damped_hz: m.damped_hz,
                        mode: m.mode.clone(),
                    })
                    .collect();
                println!(
                    "{}",
                    serde_json::to_string_pretty(&rows).expect("rows serialise")
                );
            } else {
                println!("| natural (Hz) | damped (Hz) | damping ratio | dominant motion |\n|---|---|---|---|");
                for m in &modes {
                    println!(
                        "| {:.4} | {:.4} | {:.4} | {} |",
                        m.hz, m.damped_hz, m.damping_ratio, m.mode
                    );
                }
            }
        }
        Modes::Track {
            preset,
            spans,
            count,
            printed_ks,
            json,
        } => {
            let t = TrackParams::preset(preset)?;
            let count = &super::at_least_one("--count", *count)?;
            if let Some(n) = spans {
                super::at_least_one("--spans", *n)?;
            }
            let reading = if *printed_ks {
                SupportReading::PrintedKs
            } else {
                SupportReading::Ballast
            };
            let model = TrackEigenModel::new(&t, *spans, reading)?;
            let dsm = dsm_frequencies(&model, *count)?;
            if *json {
                let rows: Vec<Row> = dsm
                    .iter()
                    .enumerate()
                    .map(|(i, &f)| Row {
                        hz: f,
                        damped_hz: f,
                        mode: format!("track mode {}", i + 1),
                    })
                    .collect();
                println!(
                    "{}",
                    serde_json::to_string_pretty(&rows).expect("rows serialise")
                );
            } else {
                let fe = fe_frequencies(&model, *count, 4)?;
                println!("| mode | dynamic stiffness (Hz) | finite elements (Hz) | Δ% |\n|---|---|---|---|");
                for (i, (a, b)) in dsm.iter().zip(&fe).enumerate() {
                    println!(
                        "| {} | {a:.3} | {b:.3} | {:+.3} |",
                        i + 1,
                        100.0 * (b / a - 1.0)
                    );
                }
            }
        }
    }
    Ok(())
}
