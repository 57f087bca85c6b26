//! The validation report (`validation/REPORT.md`): every case's table against the thesis, the
//! Fig 4.1 / Fig 4.2 / convergence figures, and the interpretations. Deterministic: numbers are printed
//! to 4 significant digits and no wall time appears, so a test can regenerate it and compare.
use crate::cases::{self, Cause, Evaluation, Face, Row, Status};
use crate::evidence::COMMITTED_SWEEPS;
use crate::plot::{lines, plot, Curve, Style};
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::{run, RunResult};
use railfmu::error::Result;
use railfmu::input::reference;
use railfmu::track::Law;
use rayon::prelude::*;
use std::fmt::Write;
use std::path::Path;

/// The interpretations, included verbatim.
const INTERPRETATIONS: &str = include_str!("../INTERPRETATIONS.md");

/// `v` to 4 significant digits (the precision of the report and the snapshots).
pub fn sig4(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if (1e-3..1e5).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        format!("{v:.3e}")
    }
}

/// The indicator: fit quality and round trip on each committed calibration sweep.
fn indicator_section() -> Result<String> {
    use railfmu::indicator::{read_sweep, Feature, Fit, LoadCase, ROUND_TRIP_MIN_SPEED_KMH};
    let mut md = String::from("## Indicator calibration and round trip (ch. 6)\n\n");
    let _ = writeln!(
        md,
        "Each feature fitted by clarabel in the thesis' compound-polynomial form to each committed sweep (`validation/indicator/`), and the round trip (v, L_f) → feature → estimated L_f on that grid at v ≥ {ROUND_TRIP_MIN_SPEED_KMH} km/h (20 off-grid points with the recommended model: `tests/indicator.rs`). The shipped calibration `src/indicator/fit.json` (CLI, MEMS FMU) is the fit to the recommended model's sweep (`railfmu indicator calibrate validation/indicator/calibration.toml --out validation/indicator --fit-out src/indicator/fit.json`); the thesis-settings fit `fit-thesis.json` stays as evidence. The thesis' indicator is the peak acceleration; the velocity change is ours (I6); \"recommended\" is the feature each load uses.\n"
    );
    let _ = writeln!(md, "| sweep | feature | load | R² | rms residual | cond(AᵀA) scaled / monomial | within 5 mm | beyond 30–80 mm | recommended |\n|---|---|---|---|---|---|---|---|---|");
    for (name, what, csv) in COMMITTED_SWEEPS {
        for feature in Feature::ALL {
            let samples = read_sweep(csv, name, feature)?;
            for load in [LoadCase::Full, LoadCase::Empty] {
                let f = Fit::calibrate(feature, load, samples.for_load(load))?;
                let rt = f.round_trip(samples.for_load(load))?;
                let _ = writeln!(
                    md,
                    "| {what} | {} | {load:?} | {} | {} {} | {} / {} | {:.0} % | {:.0} % | {} |",
                    feature.name(),
                    sig4(f.r_squared),
                    sig4(f.rms_residual),
                    feature.unit(),
                    sig4(f.condition_number_scaled),
                    sig4(f.condition_number_monomial),
                    100.0 * rt.within_5mm,
                    100.0 * rt.beyond_range,
                    if load.recommended_feature() == feature {
                        "yes"
                    } else {
                        ""
                    }
                );
            }
        }
    }
    md.push('\n');
    Ok(md)
}

/// Progress callback of the report: called once per finished unit of work (a case, a figure's run).
pub type Tick<'a> = &'a (dyn Fn() + Sync);

/// Fig 4.2's speeds (km/h).
const FIG42_SPEEDS_KMH: [f64; 7] = [20.0, 40.0, 60.0, 80.0, 100.0, 120.0, 140.0];

/// Number of [`Tick`]s of [`write`]: one per case and one per run of Fig 4.2.
pub fn progress_steps() -> usize {
    cases::registry().len() + 2 * FIG42_SPEEDS_KMH.len()
}

/// Evaluates every case (all three faces), in parallel.
pub fn evaluate_all() -> Result<Vec<(&'static str, Evaluation)>> {
    evaluate_all_ticking(&|| {})
}

fn evaluate_all_ticking(tick: Tick) -> Result<Vec<(&'static str, Evaluation)>> {
    let all = cases::registry();
    all.par_iter()
        .map(|c| {
            let e = cases::evaluate(c, false)?;
            tick();
            Ok((c.name, e))
        })
        .collect()
}

/// Heading of the validation table (markdown, with its rule).
pub const TABLE_HEADER: &str = "| quantity | unit | thesis | ours (thesis settings) | Δ% | ours (recommended) | Δ% | converged, printed G | verdict | note |\n|---|---|---|---|---|---|---|---|---|---|";

/// One table row in markdown.
pub fn row_line(r: &Row) -> String {
    let opt = |v: Option<f64>| v.map_or("–".into(), sig4);
    let delta = |d: Option<f64>| match d {
        Some(d) if d.is_finite() => format!("{d:+.1}"),
        _ => "–".into(),
    };
    format!(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
        r.quantity,
        r.unit,
        sig4(r.thesis),
        sig4(r.ours),
        delta(Some(r.delta_pct)),
        opt(r.ours_recommended),
        delta(r.delta_recommended_pct),
        opt(r.ours_printed_g),
        r.status.label(),
        r.note
    )
}

/// Contact force of the defective wheel over static load against time from the strike, every face
/// (interpolated onto the thesis run's time base).
fn fig41(dir: &Path, name: &str, e: &Evaluation) -> Result<String> {
    let file = format!("{}.svg", name.replace('/', "_"));
    let curves: Vec<(Face, Vec<f64>, Vec<f64>)> = e
        .runs
        .iter()
        .map(|(s, r)| {
            let w = &r.summary.defective_wheel;
            let (t, p) = window(r, &format!("contact_force_{w}_n"));
            let p0 = r.series.col(&format!("contact_force_{w}_n"))[0];
            (*s, t, p.iter().map(|p| p / p0).collect())
        })
        .collect();
    let t = curves[0].1.clone();
    let ys: Vec<(&str, Vec<f64>)> = curves
        .iter()
        .map(|(s, tc, y)| {
            (
                s.heading()
                    .trim_start_matches("ours (")
                    .trim_end_matches(')'),
                t.iter().map(|&x| interp(tc, y, x)).collect(),
            )
        })
        .collect();
    lines(
        &dir.join(&file),
        &format!(
            "{name}: contact force / static load ({})",
            crate::plot::scenario_title(&cases::simulation_scenario(name)?)
        ),
        "t − t_strike (ms)",
        "P / P₀",
        &t,
        &ys,
    )?;
    Ok(file)
}

/// Computed points joined by a line, each marked.
fn points(label: &str, x: &[f64], y: Vec<f64>, colour: usize) -> Curve {
    Curve {
        style: Style::LinePoints,
        ..Curve::line(label, x, y, colour)
    }
}

fn interp(x: &[f64], y: &[f64], at: f64) -> f64 {
    let i = x.partition_point(|&v| v < at).clamp(1, x.len() - 1);
    let f = ((at - x[i - 1]) / (x[i] - x[i - 1])).clamp(0.0, 1.0);
    y[i - 1] + f * (y[i] - y[i - 1])
}

/// A channel in [strike − 2 ms, strike + 30 ms], with the time axis in ms from the strike.
fn window(r: &RunResult, channel: &str) -> (Vec<f64>, Vec<f64>) {
    let t = r.series.col("t_s");
    let y = r.series.col(channel);
    let t0 = r.summary.strike_time_s;
    let idx: Vec<usize> = (0..t.len())
        .filter(|&i| t[i] >= t0 - 2e-3 && t[i] <= t0 + 30e-3)
        .collect();
    (
        idx.iter().map(|&i| (t[i] - t0) * 1e3).collect(),
        idx.iter().map(|&i| y[i]).collect(),
    )
}

/// Down-sampled history of the defective wheel (contact force in kN, wheel acceleration in g) around
/// the strike, every `step_ms`, 4 significant digits: the snapshot form of a run.
pub fn history_csv(r: &RunResult, step_ms: f64) -> String {
    let w = &r.summary.defective_wheel;
    let t = r.series.col("t_s");
    let p = r.series.col(&format!("contact_force_{w}_n"));
    let a = r.series.col(&format!("wheel_acc_{w}_m_s2"));
    let t0 = r.summary.strike_time_s;
    let mut out = String::from("t_minus_strike_ms,contact_force_kn,wheel_accel_g\n");
    let mut next = -2.0;
    for i in 0..t.len() {
        let ms = (t[i] - t0) * 1e3;
        if ms + 1e-9 >= next && ms <= 30.0 {
            let _ = writeln!(
                out,
                "{},{},{}",
                sig4(ms),
                sig4(p[i] * 1e-3),
                sig4(a[i] / railfmu::input::units::STANDARD_GRAVITY_M_S2)
            );
            next += step_ms;
        }
    }
    out
}

/// Fig 4.2 style: peak impact factor vs speed, linear and nonlinear supports (Sun–Dhanasekar case,
/// thesis settings). Returns the markdown paragraph.
fn fig42(dir: &Path, tick: Tick) -> Result<String> {
    let speeds = FIG42_SPEEDS_KMH.to_vec();
    let mut jobs = Vec::new();
    for law in [Law::Linear, Law::Nonlinear] {
        for &v in &speeds {
            jobs.push((law, v));
        }
    }
    let ifs: Vec<f64> = jobs
        .par_iter()
        .map(|&(law, v)| {
            let mut sc = reference::sun_dhanasekar(law, law);
            sc.speed_kmh = v;
            sc.after_strike_s = None;
            let (cfg, opts) = Face::Thesis.apply(&sc).build()?;
            let impact_factor = run(&mut Model::new(cfg), &opts)?.summary.impact_factor;
            tick();
            Ok(impact_factor)
        })
        .collect::<Result<_>>()?;
    let (lin, non) = ifs.split_at(speeds.len());
    let sd = reference::sun_dhanasekar(Law::Nonlinear, Law::Nonlinear);
    plot(
        &dir.join("fig4_2_speed_sweep.svg"),
        &format!(
            "Impact factor vs speed (Sun–Dhanasekar, {} kN, {} mm × {} mm flat on 1L, thesis settings)",
            sd.static_wheel_load_kn,
            sd.flats[0].length_mm,
            sd.flats[0].depth_mm.unwrap_or(f64::NAN)
        ),
        "v (km/h)",
        "P_max / P₀",
        &[
            points("linear pad and ballast", &speeds, lin.to_vec(), 0),
            points("nonlinear", &speeds, non.to_vec(), 1),
        ],
    )?;
    let higher = lin.iter().zip(non).filter(|(l, n)| l > n).count();
    let mut s = String::from("| v (km/h) | linear | nonlinear |\n|---|---|---|\n");
    for i in 0..speeds.len() {
        let _ = writeln!(s, "| {} | {} | {} |", speeds[i], sig4(lin[i]), sig4(non[i]));
    }
    let _ = write!(
        s,
        "\nThe thesis states (Fig 4.2, no numbers printed) that the linear supports give the higher impact force at every speed: here at {higher} of {} speeds.\n",
        speeds.len()
    );
    Ok(s)
}

/// The verdict lines of the committed convergence study (`validation/convergence-*.md`).
fn convergence_section() -> String {
    let files = [
        include_str!("../convergence-sun-dhanasekar.md"),
        include_str!("../convergence-single-flat.md"),
        include_str!("../convergence-lead-in.md"),
    ];
    let mut s = String::new();
    for f in files {
        for l in f.lines() {
            if l.starts_with("## ") {
                let _ = write!(s, "- {}: ", l.trim_start_matches("## "));
            } else if l.starts_with("Recommended vs K")
                || l.starts_with("Recommended model: doubling")
            {
                let _ = writeln!(s, "{l}");
            } else if l.starts_with("Recommended: ") && !s.contains("Recommended: ") {
                let _ = writeln!(s, "{l}\n");
            }
        }
    }
    s
}

/// Builds the report from fresh evaluations; SVGs go to `dir/report/` when `dir` is given.
pub fn build(svg_dir: Option<&Path>, tick: Tick) -> Result<String> {
    build_ticking(&evaluate_all_ticking(tick)?, svg_dir, tick)
}

/// Builds the report from `evals` (every registered case, in registry order).
pub fn build_from(evals: &[(&'static str, Evaluation)], svg_dir: Option<&Path>) -> Result<String> {
    build_ticking(evals, svg_dir, &|| {})
}

fn build_ticking(
    evals: &[(&'static str, Evaluation)],
    svg_dir: Option<&Path>,
    tick: Tick,
) -> Result<String> {
    let tmp = std::env::temp_dir().join(format!("railfmu-report-{}", std::process::id()));
    let dir = svg_dir.map(|d| d.join("report")).unwrap_or(tmp);
    std::fs::create_dir_all(&dir).map_err(|source| railfmu::Error::Io {
        context: format!("creating {}", dir.display()),
        source,
    })?;
    let mut md = String::new();
    let _ = writeln!(md, "# railfmu validation report\n");
    let _ = writeln!(md, "Generated by `railfmu validate --report validation/REPORT.md`; do not edit (a test fails when it is stale).");
    let (rc, ro) = Face::Recommended
        .apply(&reference::sun_dhanasekar(Law::Nonlinear, Law::Nonlinear))
        .build()?;
    let (m, dt, lead) = (rc.modes, ro.dt_s, rc.lead_in_m);
    let lead_s = railfmu::input::scenario::CONVERGED_LEAD_IN_S;
    let _ = writeln!(md, "Three faces of the model: **thesis settings** reproduce the thesis' procedure (100 modes, dt 4.615e-5 s, the printed G = 8.1e9 Pa, printed matrices and readings where they differ); **recommended** is the default model (`Settings::Converged`: {m} modes per rail, dt {dt:.1e} s, lead-in {lead_s} s of travel ({lead} m at 117 km/h), consistent readings) with steel's rail shear modulus G = 8.1e10 Pa (**erratum T11**: the printed 8.1e9 Pa is ten times too soft; with it the converged flat-free wheel rides hard over the sleepers and the impact depends on the lead-in); **converged, printed G** is the recommended numerics with the printed G, the evidence for T11. Numbers to 4 significant digits.\n");
    let _ = writeln!(md, "Verdicts compare the thesis-settings and the recommended values with the thesis within the case's tolerance: *reproduced* (both), *thesis settings only* with its cause (*steel's G moves it*: the printed-G converged value is still within tolerance, so erratum T11 alone moves it; *converged numerics move it*: already the printed-G converged value is out, so the thesis' 100-mode truncation made the number, N8; *printed reading*: not a rail quantity, the thesis face uses the printed reading the note names), *recommended only*, *not reproduced* (the note and the interpretations say why) and *no thesis value* (regression rows).\n");
    let total = evals.iter().map(|(_, e)| e.rows.len()).sum::<usize>();
    let count = |s: Status| {
        evals
            .iter()
            .flat_map(|(_, e)| &e.rows)
            .filter(|r| r.status == s)
            .count()
    };
    let thesis_only = |c| count(Status::ThesisSettingsOnly(c));
    let _ = writeln!(
        md,
        "**{total} rows, {} thesis values:** {} reproduced by both faces; {} by the thesis settings only ({} moved by steel's G, {} by the converged numerics, {} by the printed reading); {} by the recommended model only; {} not reproduced (each with its reason).\n",
        total - count(Status::NoThesisValue),
        count(Status::Reproduced),
        thesis_only(Cause::ShearModulus) + thesis_only(Cause::Numerics) + thesis_only(Cause::Reading),
        thesis_only(Cause::ShearModulus),
        thesis_only(Cause::Numerics),
        thesis_only(Cause::Reading),
        count(Status::RecommendedOnly),
        count(Status::NotReproduced)
    );
    let reg = cases::registry();
    for (name, e) in evals {
        let c = reg.iter().find(|c| c.name == *name).expect("registered");
        let _ = writeln!(
            md,
            "## {name}\n\nSource: {}. Tolerance ±{} %.\n",
            c.source, c.tolerance_pct
        );
        if !e.runs.is_empty() && name.starts_with("sun-dhanasekar") {
            let _ = writeln!(md, "![{name}](report/{})\n", fig41(&dir, name, e)?);
        }
        let _ = writeln!(md, "{TABLE_HEADER}");
        for r in &e.rows {
            let _ = writeln!(md, "{}", row_line(r));
        }
        md.push('\n');
    }
    let _ = writeln!(
        md,
        "## Fig 4.2: speed sweep\n\n![speed sweep](report/fig4_2_speed_sweep.svg)\n\n{}",
        fig42(&dir, tick)?
    );
    let _ = writeln!(md, "## Convergence of the recommended model\n\nFrom the committed study (`railfmu convergence --write validation`; full tables: `validation/convergence-sun-dhanasekar.md`, `validation/convergence-single-flat.md`, `validation/convergence-lead-in.md`).\n\n{}", convergence_section());
    md.push_str(&indicator_section()?);
    let _ = writeln!(md, "## Newton–Clark and Sun–Dhanasekar\n");
    let _ = writeln!(
        md,
        "The thesis compares with Newton & Clark (1979, measured) and Sun & Dhanasekar (2002, analysis) only through Fig 4.1: the impact factor of a 150 mm / 2.15 mm flat at 117 km/h on an 82 kN wheel, a dominant period of ≈4.1 ms and ≈2.7 ms loss of contact. Those three numbers are compared above (sun-dhanasekar/*). Newton & Clark's force records and Sun & Dhanasekar's time histories are not in the thesis: a comparison of waveforms, spectra or the measured scatter needs the original data.\n"
    );
    let _ = writeln!(md, "## Errata and interpretations\n");
    md.push_str(
        INTERPRETATIONS
            .trim_start_matches("# Interpretations and errata")
            .trim_start(),
    );
    if svg_dir.is_none() {
        let _ = std::fs::remove_dir_all(&dir);
    }
    Ok(md)
}

/// Writes the report to `path` with its SVGs beside it, calling `tick` [`progress_steps`] times.
pub fn write(path: &Path, tick: Tick) -> Result<()> {
    let dir = path.parent().unwrap_or(Path::new("."));
    let md = build(Some(dir), tick)?;
    std::fs::write(path, md).map_err(|source| railfmu::Error::Io {
        context: format!("writing {}", path.display()),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::sig4;

    #[test]
    fn four_significant_digits() {
        assert_eq!(sig4(1.23456), "1.235");
        assert_eq!(sig4(1234.56), "1235");
        assert_eq!(sig4(0.0123456), "0.01235");
        assert_eq!(sig4(1.23456e-7), "1.235e-7");
        assert_eq!(sig4(-42.0), "-42.00");
        assert_eq!(sig4(f64::NAN), "NaN");
    }
}
