//! `railfmu beam load|mass|dmf`: the chapter 2 beam (Table 2.1 parameters by default).
use super::{create_dir, write};
use clap::{Args, Subcommand};
use railfmu::beam::modal::{Mover, Traverse};
use railfmu::beam::{dmf, static_maxima, BeamParams, SteadyState};
use railfmu::error::{non_negative, positive, Result};
use railfmu::input::units::{kmh_to_m_s, m_s_to_kmh};
use serde_json::json;
use std::path::{Path, PathBuf};
use validation::plot::{lines, plot, Curve, Style};

#[derive(Args)]
pub struct Foundation {
    /// One-parameter Winkler foundation (k₁ = 0) instead of Table 2.1's Pasternak.
    #[arg(long)]
    winkler: bool,
    /// Scale the foundation modulus k_f of Table 2.1 (> 0).
    #[arg(long, default_value_t = 1.0)]
    kf_scale: f64,
    /// Scale the shear parameter k₁ of Table 2.1 (>= 0).
    #[arg(long, default_value_t = 1.0)]
    k1_scale: f64,
}

impl Foundation {
    fn beam(&self) -> Result<BeamParams> {
        positive("--kf-scale", self.kf_scale)?;
        non_negative("--k1-scale", self.k1_scale)?;
        let b = BeamParams::table_2_1();
        let b = BeamParams {
            foundation_n_m2: self.kf_scale * b.foundation_n_m2,
            shear_n: self.k1_scale * b.shear_n,
            ..b
        };
        Ok(if self.winkler { b.winkler() } else { b })
    }
}

#[derive(Subcommand)]
pub enum Beam {
    /// Infinite beam, steady state under a moving load (exact, eq. 2.40): DMFs, and curves with --out.
    Load {
        /// Load speed over the critical speed, v / v_cr (>= 0).
        #[arg(long)]
        speed_ratio: f64,
        /// Damping c / c_cr with c_cr = 2√(ρ k_f) (>= 0).
        #[arg(long, default_value_t = 0.0)]
        damping_ratio: f64,
        #[command(flatten)]
        foundation: Foundation,
        /// JSON instead of one line per number.
        #[arg(long)]
        json: bool,
        /// Write curves.csv and SVG plots of w/w_st, M/M_st, T/T_st vs ξλ here.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Finite simply supported beam (modal, eq. 2.66–2.72): moving mass vs moving load.
    Mass {
        /// Speed of the load or mass (km/h, > 0).
        #[arg(long)]
        speed_kmh: f64,
        /// Span of the simply supported beam (m, > 0).
        #[arg(long, default_value_t = 60.0)]
        length_m: f64,
        /// Modes of the modal expansion (>= 1).
        #[arg(long, default_value_t = 60)]
        modes: usize,
        /// Damping c / c_cr (>= 0).
        #[arg(long, default_value_t = 0.0005)]
        damping_ratio: f64,
        #[command(flatten)]
        foundation: Foundation,
        /// JSON instead of one line per number.
        #[arg(long)]
        json: bool,
        /// Write history.csv and SVG plots here.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// DMF curves vs v/v_cr for several damping ratios (Figs 2.16–2.19): dmf.csv and SVGs in DIR.
    Dmf {
        /// Output directory.
        #[arg(long, value_name = "DIR", default_value = "out")]
        out: PathBuf,
        #[command(flatten)]
        foundation: Foundation,
    },
}

pub fn run(cmd: &Beam) -> Result<()> {
    match cmd {
        Beam::Load {
            speed_ratio,
            damping_ratio,
            foundation,
            json,
            out,
        } => load(
            foundation.beam()?,
            non_negative("--speed-ratio", *speed_ratio)?,
            non_negative("--damping-ratio", *damping_ratio)?,
            *json,
            out.as_ref(),
        ),
        Beam::Mass {
            speed_kmh,
            length_m,
            modes,
            damping_ratio,
            foundation,
            json,
            out,
        } => mass(
            foundation.beam()?,
            positive("--speed-kmh", *speed_kmh)?,
            positive("--length-m", *length_m)?,
            super::at_least_one("--modes", *modes)?,
            non_negative("--damping-ratio", *damping_ratio)?,
            *json,
            out.as_ref(),
        ),
        Beam::Dmf { out, foundation } => dmf_curves(foundation.beam()?, out),
    }
}

fn load(b: BeamParams, r: f64, z: f64, as_json: bool, out: Option<&PathBuf>) -> Result<()> {
    let d = dmf(&b, r, z)?;
    let (w_st, m_st, t_st) = static_maxima(&b)?;
    let v = r * b.critical_speed_m_s();
    let summary = json!({
        "v_cr_m_s": b.critical_speed_m_s(), "speed_m_s": v, "speed_ratio": r, "damping_ratio": z,
        "dmf_deflection": d.deflection, "dmf_moment": d.moment, "dmf_deflection_under": d.deflection_under,
        "dmf_moment_under": d.moment_under, "settlement_behind": d.settlement_behind, "uplift_ahead": d.uplift_ahead,
        "static_deflection_m": w_st, "static_moment_n_m": m_st,
    });
    if let Some(dir) = out {
        create_dir(dir)?;
        let s = SteadyState::new(&b, v, z * b.critical_damping_n_s_m2())?;
        let lam = b.lambda();
        let xl: Vec<f64> = (0..=2000).map(|i| -10.0 + 0.01 * i as f64).collect();
        let rows: Vec<[f64; 4]> = xl
            .iter()
            .map(|&x| {
                [
                    x,
                    s.deflection_m(x / lam) / w_st,
                    s.moment_n_m(x / lam) / m_st,
                    s.shear_n(x / lam) / t_st,
                ]
            })
            .collect();
        let mut csv =
            String::from("xi_lambda,w_over_w_static,moment_over_static,shear_over_static\n");
        for r in &rows {
            csv.push_str(&format!("{},{},{},{}\n", r[0], r[1], r[2], r[3]));
        }
        write(&dir.join("curves.csv"), &csv)?;
        for (i, (name, label)) in [
            ("deflection", "w / w_st (down +)"),
            ("moment", "M / M_st"),
            ("shear", "T / T_st"),
        ]
        .iter()
        .enumerate()
        {
            let ys = vec![(*name, rows.iter().map(|r| r[i + 1]).collect())];
            lines(
                &dir.join(format!("{name}.svg")),
                &format!("v/v_cr = {r}, c/c_cr = {z}"),
                "ξλ",
                label,
                &xl,
                &ys,
            )?;
        }
    }
    print_summary(&summary, as_json);
    Ok(())
}

fn mass(
    b: BeamParams,
    v_kmh: f64,
    l: f64,
    modes: usize,
    z: f64,
    as_json: bool,
    out: Option<&PathBuf>,
) -> Result<()> {
    let (w_st, m_st, _) = static_maxima(&b)?;
    let base = Traverse {
        beam: b,
        length_m: l,
        modes,
        damping_n_s_m2: z * b.critical_damping_n_s_m2(),
        speed_m_s: kmh_to_m_s(v_kmh),
        mover: Mover::Load,
    };
    let load = base.run(2000)?;
    let mass = Traverse {
        mover: Mover::Mass,
        ..base
    }
    .run(2000)?;
    let x: Vec<f64> = load.history.iter().map(|h| h[1]).collect();
    let steady = |r: &railfmu::beam::modal::TraverseResult, i: usize, st: f64| {
        steady_level(
            &x,
            &r.history.iter().map(|h| h[i] / st).collect::<Vec<_>>(),
            l,
        )
    };
    let summary = json!({
        "speed_kmh": v_kmh, "speed_ratio": kmh_to_m_s(v_kmh) / b.critical_speed_m_s(), "v_cr_kmh": m_s_to_kmh(b.critical_speed_m_s()),
        "length_m": l, "modes": modes,
        "load": {"max_deflection_normalised": load.max_deflection_under_m / w_st, "max_moment_normalised": load.max_moment_under_n_m / m_st,
                 "steady_deflection_normalised": steady(&load, 2, w_st), "steady_moment_normalised": steady(&load, 3, m_st)},
        "mass": {"max_deflection_normalised": mass.max_deflection_under_m / w_st, "max_moment_normalised": mass.max_moment_under_n_m / m_st,
                 "steady_deflection_normalised": steady(&mass, 2, w_st), "steady_moment_normalised": steady(&mass, 3, m_st)},
        "note": "max_* include the start-up transient: the mass enters the span at rest, so it oscillates about its steady level (steady_*: mean over the middle half of the span)",
    });
    if let Some(dir) = out {
        create_dir(dir)?;
        let mut csv = String::from("t_s,x_m,load_w_over_static,load_moment_over_static,mass_w_over_static,mass_moment_over_static\n");
        for (a, m) in load.history.iter().zip(&mass.history) {
            csv.push_str(&format!(
                "{},{},{},{},{},{}\n",
                a[0],
                a[1],
                a[2] / w_st,
                a[3] / m_st,
                m[2] / w_st,
                m[3] / m_st
            ));
        }
        write(&dir.join("history.csv"), &csv)?;
        let x: Vec<f64> = load.history.iter().map(|h| h[1]).collect();
        for (i, name) in [(2, "deflection"), (3, "moment")] {
            let st = if i == 2 { w_st } else { m_st };
            let load_y: Vec<f64> = load.history.iter().map(|h| h[i] / st).collect();
            let mass_y: Vec<f64> = mass.history.iter().map(|h| h[i] / st).collect();
            let steady = steady_level(&x, &mass_y, l);
            let curves = [
                Curve::line("moving load", &x, load_y, 0),
                Curve::line("moving mass", &x, mass_y, 1),
                Curve {
                    label: Some(format!("moving mass, steady level {steady:.3}")),
                    x: vec![x[0], x[x.len() - 1]],
                    y: vec![steady; 2],
                    style: Style::Dashed,
                    colour: 6,
                },
            ];
            plot(
                &dir.join(format!("{name}.svg")),
                &format!("{v_kmh} km/h, l = {l} m, {modes} modes, ζ = {z}: the mass enters at rest and oscillates about its steady level"),
                "load position (m)",
                &format!("{name} under the load / static"),
                &curves,
            )?;
        }
    }
    print_summary(&summary, as_json);
    Ok(())
}

const DMF_DAMPING: [f64; 6] = [0.0005, 0.05, 0.1, 0.3, 1.0, 1.5];

fn dmf_curves(b: BeamParams, dir: &Path) -> Result<()> {
    create_dir(dir)?;
    let ratios: Vec<f64> = (0..=120).map(|i| 0.025 * i as f64).collect();
    let mut csv = String::from("speed_ratio,damping_ratio,deflection,deflection_under,settlement_behind,uplift_ahead,moment,moment_under\n");
    let mut curves: Vec<Vec<[f64; 4]>> = Vec::new();
    for &z in &DMF_DAMPING {
        let mut c = Vec::new();
        for &r in &ratios {
            let d = dmf(&b, r, z)?;
            csv.push_str(&format!(
                "{r},{z},{},{},{},{},{},{}\n",
                d.deflection,
                d.deflection_under,
                d.settlement_behind,
                d.uplift_ahead,
                d.moment,
                d.moment_under
            ));
            c.push([
                d.deflection_under,
                d.moment_under,
                d.settlement_behind,
                d.uplift_ahead,
            ]);
        }
        curves.push(c);
    }
    write(&dir.join("dmf.csv"), &csv)?;
    let figs = [
        ("fig2_16_deflection_under", "deflection under the load"),
        ("fig2_17_moment_under", "moment under the load"),
        ("fig2_18_settlement_behind", "settlement behind the load"),
        ("fig2_19_uplift_ahead", "uplift ahead of the load"),
    ];
    let labels: Vec<String> = DMF_DAMPING
        .iter()
        .map(|z| format!("c/c_cr = {z}"))
        .collect();
    for (k, (file, title)) in figs.iter().enumerate() {
        let ys: Vec<(&str, Vec<f64>)> = labels
            .iter()
            .zip(&curves)
            .map(|(l, c)| (l.as_str(), c.iter().map(|v| v[k].min(20.0)).collect()))
            .collect();
        lines(
            &dir.join(format!("{file}.svg")),
            &format!("DMF: {title}"),
            "v / v_cr",
            "DMF (clipped at 20)",
            &ratios,
            &ys,
        )?;
    }
    eprintln!("DMF curves written to {}", dir.display());
    Ok(())
}

/// Mean of `y` over the middle half of the span (the load between l/4 and 3l/4): the level the
/// response oscillates about once the entry at x = 0 is far behind.
fn steady_level(x: &[f64], y: &[f64], l: f64) -> f64 {
    let mid: Vec<f64> = x
        .iter()
        .zip(y)
        .filter(|(x, _)| (0.25 * l..=0.75 * l).contains(*x))
        .map(|(_, y)| *y)
        .collect();
    mid.iter().sum::<f64>() / mid.len().max(1) as f64
}

fn print_summary(v: &serde_json::Value, as_json: bool) {
    if as_json {
        println!(
            "{}",
            serde_json::to_string_pretty(v).expect("summary serialises")
        );
    } else {
        for (k, x) in v.as_object().expect("object") {
            println!("{k:32} {x}");
        }
    }
}
