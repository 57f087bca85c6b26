//! `railfmu convergence`: impact factor and peaks of one built-in case against the number of rail
//! modes, the time step and the rail shear modulus.
use super::{progress, Done, Outcome};
use clap::Args;
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::run;
use railfmu::error::{non_negative, positive, InputError, Result};
use railfmu::input::scenario::PresetOr;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use validation::cases;

#[derive(Args)]
pub struct Convergence {
    /// Regenerate the committed tables validation/convergence-*.md into DIR (brute force to 3200
    /// modes and the lead-in table: minutes); without it, the ad-hoc grid below is printed.
    #[arg(long, value_name = "DIR")]
    write: Option<PathBuf>,
    /// With --write: `all`, `modes` (the brute-force studies) or `lead-in`.
    #[arg(long, default_value = "all")]
    part: String,
    /// A built-in simulation case (`railfmu validate` lists them; `railfmu scenario CASE` prints one).
    #[arg(long, default_value = "sun-dhanasekar/nonlinear")]
    case: String,
    /// Deflection modes per rail to try, comma-separated (each >= 1).
    #[arg(long, value_delimiter = ',', default_value = "100,200,400,800,1600")]
    modes: Vec<usize>,
    /// Time steps to try (s), comma-separated (each > 0).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "2e-5",
        allow_hyphen_values = true
    )]
    dt: Vec<f64>,
    /// Rail shear moduli to try (Pa), comma-separated: the printed 8.1e9 and steel's 8.1e10.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "8.1e9,8.1e10",
        allow_hyphen_values = true
    )]
    shear_modulus: Vec<f64>,
    /// Rotation modes above this frequency are condensed (Hz); 0 keeps them all.
    #[arg(long, default_value_t = 5000.0)]
    rotary_cutoff_hz: f64,
}

pub fn run_study(c: &Convergence) -> Outcome {
    if let Some(dir) = &c.write {
        return write_tables(dir, &c.part);
    }
    let base = cases::simulation_scenario(&c.case)?;
    if let Some(&m) = c.modes.iter().find(|&&m| m == 0) {
        return Err(InputError::NotPositive {
            field: "--modes".into(),
            value: m as f64,
        }
        .into());
    }
    for &dt in &c.dt {
        positive("--dt", dt)?;
    }
    for &g in &c.shear_modulus {
        positive("--shear-modulus", g)?;
    }
    let cutoff = non_negative("--rotary-cutoff-hz", c.rotary_cutoff_hz)?;
    let mut grid = Vec::new();
    for &g in &c.shear_modulus {
        for &dt in &c.dt {
            for &m in &c.modes {
                grid.push((g, dt, m));
            }
        }
    }
    let pb = progress(grid.len(), "runs");
    let rows: Vec<Result<String>> = grid
        .par_iter()
        .map(|&(g, dt, m)| {
            let mut sc = base.clone();
            sc.modes = Some(m);
            sc.dt_s = Some(dt);
            sc.rotary_cutoff_hz = (cutoff > 0.0).then_some(cutoff);
            let mut t = toml::Table::new();
            let preset = match &sc.track {
                PresetOr::Name(n) => n.clone(),
                PresetOr::Table(_) => "thesis-4.1".into(),
            };
            t.insert("preset".into(), toml::Value::String(preset));
            t.insert("rail_shear_modulus_pa".into(), toml::Value::Float(g));
            sc.track = PresetOr::Table(t);
            let (cfg, opts) = sc.build()?;
            let r = run(&mut Model::new(cfg), &opts);
            pb.inc(1);
            let s = r?.summary;
            let w = &s.defective_wheel;
            Ok(format!(
                "| {g:.2e} | {dt:.3e} | {m} | {} | {:.4} | {:.2} | {:.1} | {:.3} | {:.3} | {:.2} |",
                s.rotation_modes,
                s.impact_factor,
                s.peak_wheel_accel_g[w],
                s.peak_rail_accel_g["L"],
                s.static_wheel_deflection_mm,
                s.loss_of_contact_ms,
                s.wall_time_s
            ))
        })
        .collect();
    pb.finish_and_clear();
    println!("case {}, rotary cut-off {cutoff} Hz\n", c.case);
    println!("| G (Pa) | dt (s) | modes | rotation modes | impact factor | peak wheel accel (g) | peak rail accel L (g) | static wheel defl. (mm) | loss of contact (ms) | wall (s) |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut failed = 0;
    for (r, (g, dt, m)) in rows.iter().zip(&grid) {
        match r {
            Ok(line) => println!("{line}"),
            Err(e) => {
                failed += 1;
                println!("| {g:.2e} | {dt:.3e} | {m} | – | error: {e} | | | | | |");
            }
        }
    }
    Ok(Done::failures(failed, rows.len(), "runs"))
}

/// Regenerates the committed convergence tables in `dir`; a table whose criterion fails still gets
/// written, and the command exits non-zero.
fn write_tables(dir: &Path, part: &str) -> Outcome {
    use validation::convergence::{write_lead_in, write_study, LEAD_IN_FILE, STUDIES};
    let (modes, lead_in) = match part {
        "all" => (true, true),
        "modes" => (true, false),
        "lead-in" => (false, true),
        _ => {
            return Err(InputError::Invalid {
                field: "--part".into(),
                reason: format!("`{part}`: use all, modes or lead-in"),
            }
            .into())
        }
    };
    super::create_dir(dir)?;
    let (mut failed, mut total) = (0, 0);
    if lead_in {
        total += 1;
        failed += usize::from(!write_lead_in(dir)?);
        eprintln!("wrote {}", dir.join(LEAD_IN_FILE).display());
    }
    if modes {
        for s in &STUDIES {
            total += 1;
            failed += usize::from(!write_study(dir, s)?);
            eprintln!("wrote {}", dir.join(s.file).display());
        }
    }
    Ok(Done::failures(failed, total, "convergence criteria"))
}
