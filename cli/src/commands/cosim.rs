//! `railfmu cosim`: coupling error of the partitioned vehicle/track run against the monolithic one.
use super::{Done, Outcome};
use clap::Args;
use railfmu::coupled::config::MAX_STEPS;
use railfmu::coupled::cosim::{run_partitioned, substeps, Scheme};
use railfmu::coupled::model::{Model, ModelConfig};
use railfmu::coupled::simulate::{self, RunOptions};
use railfmu::error::{positive, Result};
use railfmu::input::scenario::Settings;
use rayon::prelude::*;
use validation::cases;

#[derive(Args)]
pub struct Cosim {
    /// A built-in simulation case (`railfmu validate` lists them; `railfmu scenario CASE` prints one).
    #[arg(long, default_value = "sun-dhanasekar/nonlinear")]
    case: String,
    /// Communication steps (s), comma-separated, each > 0 and at most the run's duration.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "1e-5,2e-5,4.615e-5,1e-4",
        allow_hyphen_values = true
    )]
    steps: Vec<f64>,
    /// Numerical settings: `converged` (the recommended model, the FMUs' default) or `thesis`.
    #[arg(long, default_value = "converged", value_parser = ["converged", "thesis"])]
    settings: String,
}

pub fn run(c: &Cosim) -> Outcome {
    let mut sc = cases::simulation_scenario(&c.case)?;
    sc.settings = match c.settings.as_str() {
        "thesis" => Settings::Thesis,
        _ => Settings::Converged,
    };
    let (cfg, opts) = sc.build()?;
    for &h in &c.steps {
        positive("--steps", h)?;
        if opts.duration_s / h > MAX_STEPS {
            return Err(railfmu::InputError::Invalid {
                field: "--steps".into(),
                reason: format!(
                    "{h} s makes {:.3e} steps over the run's {} s, more than the {MAX_STEPS:e} a run may take",
                    opts.duration_s / h,
                    opts.duration_s
                ),
            }
            .into());
        }
        if h > opts.duration_s {
            return Err(railfmu::InputError::Invalid {
                field: "--steps".into(),
                reason: format!("{h} s is longer than the run ({} s)", opts.duration_s),
            }
            .into());
        }
    }
    println!(
        "case {} ({} settings; errors against the monolithic run at the same internal step)\n",
        c.case, c.settings
    );
    let (table, failed) = error_table(&cfg, &opts, &c.steps)?;
    print!("{table}");
    Ok(Done::failures(
        failed,
        3 * c.steps.len(),
        "partitioned runs",
    ))
}

/// Coupling error table: impact factor and peak wheel acceleration of the defective wheel, partitioned
/// against monolithic at the same internal step, for each communication step and scheme (markdown),
/// the interface-mobility run's wall time (initialisation included) over the monolithic one's, and the
/// number of partitioned runs that failed (their cells carry the error).
pub fn error_table(cfg: &ModelConfig, opts: &RunOptions, steps: &[f64]) -> Result<(String, usize)> {
    let wheel = railfmu::vehicle::WHEEL_NAMES[cfg.reference_wheel];
    let rows: Vec<(String, usize)> = steps
        .par_iter()
        .map(|&h| {
            let sub = substeps(h, opts.dt_s) as f64;
            let o = RunOptions {
                dt_s: h / sub,
                record_every: 1,
                ..opts.clone()
            };
            let wall = std::time::Instant::now();
            let mono = simulate::run(&mut Model::new(cfg.clone()), &o)?.summary;
            let mono_s = wall.elapsed().as_secs_f64();
            let (mi, ma) = (mono.impact_factor, mono.peak_wheel_accel_g[wheel]);
            let mut line = format!("| {h:.3e} | {:.3e} | {mi:.4} | {ma:.2} |", h / sub);
            let mut failed = 0;
            let mut cost = f64::NAN;
            for scheme in [
                Scheme::ZeroOrderHold,
                Scheme::ExtrapolatedAverage,
                Scheme::InterfaceMobility,
            ] {
                let wall = std::time::Instant::now();
                match run_partitioned(cfg.clone(), opts, h, scheme) {
                    Ok(r) => {
                        if scheme == Scheme::InterfaceMobility {
                            cost = wall.elapsed().as_secs_f64() / mono_s;
                        }
                        let i = cfg.reference_wheel;
                        line += &format!(
                            " {:+.2} | {:+.2} |",
                            100.0 * (r.impact_factor / mi - 1.0),
                            100.0 * (r.peak_wheel_accel_g[i] / ma - 1.0)
                        );
                    }
                    Err(e) => {
                        failed += 1;
                        line += &format!(" {e} | |");
                    }
                }
            }
            line += &format!(" {cost:.2} |");
            Ok((line, failed))
        })
        .collect::<Result<_>>()?;
    let mut out = String::from("| h (s) | internal dt (s) | monolithic IF | monolithic peak wheel accel (g) | hold: IF error % | hold: accel error % | extrapolated-average: IF error % | extrapolated-average: accel error % | interface-mobility: IF error % | interface-mobility: accel error % | interface-mobility: wall time / monolithic |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    let mut failed = 0;
    for (r, f) in rows {
        out += &r;
        out.push('\n');
        failed += f;
    }
    Ok((out, failed))
}
