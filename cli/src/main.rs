//! `railfmu`: simulate wheel-flat impacts, sweep parameters, and validate against the thesis.
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::run;
use railfmu::error::Result;
use railfmu::input::scenario::Scenario;
use railfmu::input::units::STANDARD_GRAVITY_M_S2;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use sweep::Sweep;
use validation::cases::{self, Row};

mod commands;
mod sweep;
use commands::{io, write};

#[derive(Parser)]
#[command(
    name = "railfmu",
    version,
    about = "Railway wheel-flat impact dynamics (17-DOF car on a 3-D Timoshenko track)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one scenario: timeseries.csv, summary.json and SVG plots in DIR.
    Simulate {
        scenario: PathBuf,
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Run a grid of scenarios in parallel, one CSV row of peaks per run.
    Sweep {
        sweep: PathBuf,
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Worker threads (default: all cores).
        #[arg(long)]
        jobs: Option<usize>,
        /// Run only the I-th (0-based) of N interleaved slices, e.g. 0/4.
        #[arg(long)]
        shard: Option<String>,
    },
    /// Compare every built-in case with the thesis.
    Validate {
        /// Only this case (see the list printed without it).
        #[arg(long)]
        case: Option<String>,
        /// JSON array instead of a table.
        #[arg(long)]
        json: bool,
        /// Skip the converged-settings runs (faster).
        #[arg(long)]
        thesis_only: bool,
        /// Write the full validation report (markdown + SVGs beside it) here instead of the table.
        #[arg(long)]
        report: Option<PathBuf>,
    },
    /// Beam on a Winkler / Pasternak foundation under a moving load or mass (thesis ch. 2).
    #[command(subcommand)]
    Beam(commands::beam::Beam),
    /// Coupling error of the partitioned vehicle/track (co-simulation) run vs the monolithic one.
    Cosim(commands::cosim::Cosim),
    /// The smart-wheelset flat-size indicator (thesis ch. 6).
    #[command(subcommand)]
    Indicator(commands::indicator::Indicator),
    /// The MEMS accelerometer of the smart wheelset (thesis ch. 7).
    #[command(subcommand)]
    Mems(commands::mems::Mems),
    /// Natural frequencies of the vehicle or the track (thesis 3.6).
    #[command(subcommand)]
    Modes(commands::modes::Modes),
    /// Convergence study: `--write DIR` regenerates the committed tables (brute force to 3200 modes,
    /// the lead-in table; minutes); without it, an ad-hoc grid of one case printed as a table.
    Convergence {
        /// Write validation/convergence-*.md into DIR (`--part` selects a part).
        #[arg(long)]
        write: Option<PathBuf>,
        /// With --write: `all`, `modes` (the brute-force studies) or `lead-in`.
        #[arg(long, default_value = "all")]
        part: String,
        #[arg(long, default_value = "sun-dhanasekar/nonlinear")]
        case: String,
        /// Deflection modes per rail to try.
        #[arg(long, value_delimiter = ',', default_value = "100,200,400,800,1600")]
        modes: Vec<usize>,
        /// Time steps to try (s).
        #[arg(long, value_delimiter = ',', default_value = "1.5e-5")]
        dt: Vec<f64>,
        /// Rail shear moduli to try (Pa): printed 8.1e9 and steel's 8.1e10.
        #[arg(long, value_delimiter = ',', default_value = "8.1e10")]
        shear_modulus: Vec<f64>,
        /// Lead-ins to try (m); default: the recommended model's (0.1 s of travel).
        #[arg(long, value_delimiter = ',')]
        lead_in: Vec<f64>,
    },
}

fn simulate(path: &Path, out: &Path) -> Result<()> {
    let (cfg, opts) = Scenario::load(path)?.build()?;
    std::fs::create_dir_all(out).map_err(io(format!("creating {}", out.display())))?;
    let mut model = Model::new(cfg);
    eprintln!(
        "simulating {} ({} states, {} steps)…",
        path.display(),
        model.nstate(),
        (opts.duration_s / opts.dt_s).round()
    );
    let r = run(&mut model, &opts)?;
    write(&out.join("timeseries.csv"), &r.series.to_csv(1))?;
    write(
        &out.join("summary.json"),
        &serde_json::to_string_pretty(&r.summary).expect("summary serialises"),
    )?;
    let t_ms: Vec<f64> = r.series.col("t_s").iter().map(|t| t * 1e3).collect();
    let wheels = ["1L", "1R", "2L", "2R"];
    let forces: Vec<(&str, Vec<f64>)> = wheels
        .iter()
        .map(|w| {
            (
                *w,
                r.series
                    .col(&format!("contact_force_{w}_n"))
                    .iter()
                    .map(|p| p * 1e-3)
                    .collect(),
            )
        })
        .collect();
    validation::plot::lines(
        &out.join("contact_force.svg"),
        "Contact force",
        "t (ms)",
        "P (kN)",
        &t_ms,
        &forces,
    )?;
    let acc: Vec<(&str, Vec<f64>)> = wheels
        .iter()
        .map(|w| {
            (
                *w,
                r.series
                    .col(&format!("wheel_acc_{w}_m_s2"))
                    .iter()
                    .map(|a| a / STANDARD_GRAVITY_M_S2)
                    .collect(),
            )
        })
        .collect();
    validation::plot::lines(
        &out.join("wheel_acceleration.svg"),
        "Wheel acceleration",
        "t (ms)",
        "a (g)",
        &t_ms,
        &acc,
    )?;
    println!(
        "{}",
        serde_json::to_string_pretty(&r.summary).expect("summary serialises")
    );
    Ok(())
}

fn progress(n: usize) -> ProgressBar {
    let pb = ProgressBar::new(n as u64);
    pb.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, ETA {eta}")
            .expect("valid template"),
    );
    pb
}

pub(crate) fn run_sweep(
    path: &Path,
    out: &Path,
    jobs: Option<usize>,
    shard: Option<&str>,
) -> Result<()> {
    let text = std::fs::read_to_string(path).map_err(io(format!("reading {}", path.display())))?;
    let sw = Sweep::from_toml(&text, &path.display().to_string())?;
    let (i, n) = shard.map(sweep::parse_shard).transpose()?.unwrap_or((0, 1));
    let points: Vec<_> = sw
        .points()
        .into_iter()
        .filter(|p| p.index % n == i)
        .collect();
    std::fs::create_dir_all(out).map_err(io(format!("creating {}", out.display())))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .expect("thread pool");
    let pb = progress(points.len());
    let rows: Vec<String> = pool.install(|| {
        points
            .par_iter()
            .map(|p| {
                let row = sweep::run_point(p);
                pb.inc(1);
                row
            })
            .collect()
    });
    pb.finish();
    let mut csv = if i == 0 {
        format!("{}\n", sweep::HEADER)
    } else {
        String::new()
    };
    for r in &rows {
        csv.push_str(r);
        csv.push('\n');
    }
    let name = if n == 1 {
        "sweep.csv".to_string()
    } else {
        format!("sweep-{i}-of-{n}.csv")
    };
    write(&out.join(&name), &csv)?;
    let failed = rows.iter().filter(|r| !r.ends_with(',')).count();
    eprintln!(
        "{} runs written to {}{}",
        rows.len(),
        out.join(name).display(),
        if failed > 0 {
            format!(" ({failed} failed: see the error column)")
        } else {
            String::new()
        }
    );
    Ok(())
}

fn validate(case: Option<&str>, json: bool, thesis_only: bool) -> Result<()> {
    let all = cases::registry();
    let selected: Vec<_> = all
        .iter()
        .filter(|c| case.is_none_or(|n| c.name == n))
        .collect();
    if selected.is_empty() {
        let names: Vec<_> = all.iter().map(|c| c.name).collect();
        return Err(railfmu::InputError::Invalid {
            field: "--case".into(),
            reason: format!("unknown case; known: {}", names.join(", ")),
        }
        .into());
    }
    let pb = progress(selected.len());
    let results: Vec<Result<Vec<Row>>> = selected
        .par_iter()
        .map(|c| {
            let r = cases::evaluate(c, thesis_only).map(|e| e.rows);
            pb.inc(1);
            r
        })
        .collect();
    pb.finish_and_clear();
    let mut rows = Vec::new();
    for r in results {
        rows.extend(r?);
    }
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(&rows).expect("rows serialise")
        );
        return Ok(());
    }
    let (head, rule) = validation::report::TABLE_HEADER
        .split_once('\n')
        .expect("header and rule");
    println!("| case {head}\n|---{rule}");
    for r in rows {
        println!("| {} {}", r.case, validation::report::row_line(&r));
    }
    Ok(())
}

fn convergence_write(dir: &Path, part: &str) -> Result<()> {
    use validation::convergence::{write_lead_in, write_study, STUDIES};
    std::fs::create_dir_all(dir).map_err(io(format!("creating {}", dir.display())))?;
    let (modes, lead_in) = match part {
        "all" => (true, true),
        "modes" => (true, false),
        "lead-in" => (false, true),
        _ => {
            return Err(railfmu::InputError::Invalid {
                field: "--part".into(),
                reason: format!("`{part}`: use all, modes or lead-in"),
            }
            .into())
        }
    };
    let mut ok = true;
    if lead_in {
        ok &= write_lead_in(dir)?;
        eprintln!(
            "wrote {}",
            dir.join(validation::convergence::LEAD_IN_FILE).display()
        );
    }
    if modes {
        for s in &STUDIES {
            ok &= write_study(dir, s)?;
            eprintln!("wrote {}", dir.join(s.file).display());
        }
    }
    if !ok {
        eprintln!("warning: a criterion is not met (see the tables)");
    }
    Ok(())
}

/// An ad-hoc grid (G × dt × lead-in × modes) of one case with the recommended face.
fn convergence(
    case: &str,
    modes: &[usize],
    dts: &[f64],
    gs: &[f64],
    lead_ins: &[f64],
) -> Result<()> {
    use validation::face::{set_shear_modulus, Face};
    let base = Face::Recommended.apply(&cases::simulation_scenario(case)?);
    let leads: Vec<Option<f64>> = if lead_ins.is_empty() {
        vec![None]
    } else {
        lead_ins.iter().map(|&l| Some(l)).collect()
    };
    let mut grid = Vec::new();
    for &g in gs {
        for &dt in dts {
            for &l in &leads {
                for &m in modes {
                    grid.push((g, dt, l, m));
                }
            }
        }
    }
    let pb = progress(grid.len());
    let rows: Vec<String> = grid
        .par_iter()
        .map(|&(g, dt, l, m)| -> String {
            let row = || -> Result<String> {
                let mut sc = base.clone();
                sc.modes = Some(m);
                sc.dt_s = Some(dt);
                sc.lead_in_m = l.or(sc.lead_in_m);
                set_shear_modulus(&mut sc, g);
                let (cfg, opts) = sc.build()?;
                let lead = cfg.lead_in_m;
                let r = run(&mut Model::new(cfg), &opts)?;
                pb.inc(1);
                let s = &r.summary;
                let w = &s.defective_wheel;
                Ok(format!(
                    "| {g:.2e} | {dt:.3e} | {lead} | {m} | {} | {:.4} | {:.2} | {:.1} | {:.3} | {:.3} | {:.2} |",
                    s.rotation_modes,
                    s.impact_factor,
                    s.peak_wheel_accel_g[w],
                    s.peak_rail_accel_g["L"],
                    s.static_wheel_deflection_mm,
                    s.loss_of_contact_ms,
                    s.wall_time_s
                ))
            };
            row().unwrap_or_else(|e| format!("| {g:.2e} | {dt:.3e} | {l:?} | {m} | – | error: {e} | | | | | |"))
        })
        .collect();
    pb.finish_and_clear();
    println!("case {case}, recommended face\n");
    println!("| G (Pa) | dt (s) | lead-in (m) | modes | rotation modes | impact factor | peak wheel accel (g) | peak rail accel L (g) | static wheel defl. (mm) | loss of contact (ms) | wall (s) |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        println!("{r}");
    }
    Ok(())
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Simulate { scenario, out } => simulate(scenario, out),
        Command::Sweep {
            sweep,
            out,
            jobs,
            shard,
        } => run_sweep(sweep, out, *jobs, shard.as_deref()),
        Command::Validate {
            report: Some(path), ..
        } => validation::report::write(path),
        Command::Validate {
            case,
            json,
            thesis_only,
            report: None,
        } => validate(case.as_deref(), *json, *thesis_only),
        Command::Modes(m) => commands::modes::run(m),
        Command::Beam(b) => commands::beam::run(b),
        Command::Mems(m) => commands::mems::run(m),
        Command::Indicator(i) => commands::indicator::run(i),
        Command::Cosim(c) => commands::cosim::run(c),
        Command::Convergence {
            write: Some(dir),
            part,
            ..
        } => convergence_write(dir, part),
        Command::Convergence {
            write: None,
            case,
            modes,
            dt,
            shear_modulus,
            lead_in,
            ..
        } => convergence(case, modes, dt, shear_modulus, lead_in),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
