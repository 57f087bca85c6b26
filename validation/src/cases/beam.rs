//! Chapter 2 cases: the infinite beam (exact, residues) and the finite modal beam under a moving load
//! and a moving mass (Table 2.1 parameters).
use super::{Case, Compute, Quantity};
use crate::face::Face;
use railfmu::beam::modal::{Mover, Traverse};
use railfmu::beam::{dmf, static_maxima, BeamParams};
use railfmu::error::Result;
use railfmu::input::units::{kmh_to_m_s, m_s_to_kmh};

/// Span of the finite beam (not stated in the thesis; B4 in INTERPRETATIONS: no length reproduces
/// the printed numbers, 60 m is the track length of ch. 3).
pub const FINITE_BEAM_LENGTH_M: f64 = 60.0;
/// Damping ratio of sec. 2.6.2.
const MODAL_DAMPING_RATIO: f64 = 0.0005;
/// The four speeds of Figs 2.20–2.21 (km/h), v/v_cr = 0.025 … 0.1.
const SPEEDS_KMH: [f64; 4] = [44.12, 88.25, 132.38, 176.50];

pub fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "beam/infinite",
            source: "Sec. 2.3, 2.6.1, Table 2.1, Figs 2.9-2.10",
            compute: Compute::Direct(infinite),
            tolerance_pct: 20.0,
            quantities: infinite_q(),
        },
        Case {
            name: "beam/modal",
            source: "Sec. 2.4, 2.6.2, Table 2.1, Figs 2.20-2.25",
            compute: Compute::Direct(modal),
            tolerance_pct: 5.0,
            quantities: modal_q(),
        },
    ]
}

fn infinite_q() -> Vec<Quantity> {
    vec![
        Quantity::value("critical speed v_cr", "km/h", 44.12 / 0.025, 0, "implied by 44.12 km/h = 0.025 v_cr (sec. 2.6.2); ours √((b + c₁)/a)"),
        Quantity::value("Winkler vs Pasternak peak moment, v/v_cr = 0.99, undamped", "%", 6.0, 1, "Fig 2.9 'around 6 %'; absolute peaks, each model at v/v_cr of its own v_cr (normalised by its own static maximum the difference is 0: B5)"),
        Quantity::value("Winkler vs Pasternak peak deflection, v/v_cr = 1, ζ = 0.3", "%", 3.0, 2, "Fig 2.10 'around 3 %'; as above (B5)"),
    ]
}

fn infinite(_: Face) -> Result<Vec<f64>> {
    let p = BeamParams::table_2_1();
    let w = p.winkler();
    let diff = |a: f64, b: f64| 100.0 * (a - b) / a;
    let ((wst_w, mst_w, _), (wst_p, mst_p, _)) = (static_maxima(&w)?, static_maxima(&p)?);
    let (m_w, m_p) = (
        dmf(&w, 0.99, 0.0)?.moment * mst_w,
        dmf(&p, 0.99, 0.0)?.moment * mst_p,
    );
    let (d_w, d_p) = (
        dmf(&w, 1.0, 0.3)?.deflection * wst_w,
        dmf(&p, 1.0, 0.3)?.deflection * wst_p,
    );
    Ok(vec![
        m_s_to_kmh(p.critical_speed_m_s()),
        diff(m_w, m_p),
        diff(d_w, d_p),
    ])
}

fn modal_q() -> Vec<Quantity> {
    const N: &str = "Fig 2.20-2.21; max under the load / infinite-beam static max; l = 60 m, ζ = 0.0005. Thesis settings 60 modes, converged 120 (the moment under a point mass does not converge: B4); no span reproduces these (B4)";
    const F: &str = "Fig 2.22-2.23 at 88.25 km/h, normalised by the nominal beam's static max (B4)";
    const S: &str = "Fig 2.24-2.25 at 88.25 km/h: increase of the peak when k₁ goes from 3.0 to 0.1 × nominal (B4)";
    vec![
        Quantity::value("moving mass max w, 44.12 km/h", "-", 1.248, 0, N),
        Quantity::value("moving mass max w, 88.25 km/h", "-", 1.582, 1, N),
        Quantity::value("moving mass max w, 132.38 km/h", "-", 1.656, 2, N),
        Quantity::value("moving mass max w, 176.50 km/h", "-", 1.725, 3, N),
        Quantity::value("moving load max w, 44.12 km/h", "-", 1.002, 4, N),
        Quantity::value("moving load max w, 88.25 km/h", "-", 1.003, 5, N),
        Quantity::value("moving load max w, 132.38 km/h", "-", 1.005, 6, N),
        Quantity::value("moving load max w, 176.50 km/h", "-", 1.007, 7, N),
        Quantity::value("moving mass max M, 44.12 km/h", "-", 0.8767, 8, N),
        Quantity::value("moving mass max M, 88.25 km/h", "-", 1.104, 9, N),
        Quantity::value("moving mass max M, 132.38 km/h", "-", 1.211, 10, N),
        Quantity::value("moving mass max M, 176.50 km/h", "-", 1.326, 11, N),
        Quantity::value("moving load max M, 44.12 km/h", "-", 0.7063, 12, N),
        Quantity::value("moving load max M, 88.25 km/h", "-", 0.7096, 13, N),
        Quantity::value("moving load max M, 132.38 km/h", "-", 0.7127, 14, N),
        Quantity::value("moving load max M, 176.50 km/h", "-", 0.7157, 15, N),
        Quantity::value("moving load max w, 2.0 k_f", "-", 0.607, 16, F),
        Quantity::value("moving load max w, 0.5 k_f", "-", 1.667, 17, F),
        Quantity::value("moving mass max w, 2.0 k_f", "-", 0.9298, 18, F),
        Quantity::value("moving mass max w, 0.5 k_f", "-", 2.493, 19, F),
        Quantity::value("moving load max M, 2.0 k_f", "-", 0.5541, 20, F),
        Quantity::value("moving load max M, 0.5 k_f", "-", 0.8907, 21, F),
        Quantity::value("moving mass max M, 2.0 k_f", "-", 0.8545, 22, F),
        Quantity::value("moving mass max M, 0.5 k_f", "-", 1.362, 23, F),
        Quantity::value(
            "moving load max w increase, k₁ 3.0 → 0.1",
            "%",
            17.71,
            24,
            S,
        ),
        Quantity::value(
            "moving mass max w increase, k₁ 3.0 → 0.1",
            "%",
            15.22,
            25,
            S,
        ),
        Quantity::value(
            "moving load max M increase, k₁ 3.0 → 0.1",
            "%",
            26.44,
            26,
            S,
        ),
        Quantity::value(
            "moving mass max M increase, k₁ 3.0 → 0.1",
            "%",
            25.40,
            27,
            S,
        ),
    ]
}

/// (max w, max |M|) under the load, normalised by the nominal beam's static maxima.
fn peaks(beam: BeamParams, speed_kmh: f64, mover: Mover, modes: usize) -> Result<(f64, f64)> {
    let nominal = BeamParams::table_2_1();
    let (w_st, m_st, _) = static_maxima(&nominal)?;
    let t = Traverse {
        beam,
        length_m: FINITE_BEAM_LENGTH_M,
        modes,
        damping_n_s_m2: MODAL_DAMPING_RATIO * nominal.critical_damping_n_s_m2(),
        speed_m_s: kmh_to_m_s(speed_kmh),
        mover,
    };
    let r = t.run(1)?;
    Ok((
        r.max_deflection_under_m / w_st,
        r.max_moment_under_n_m / m_st,
    ))
}

fn modal(face: Face) -> Result<Vec<f64>> {
    use rayon::prelude::*;
    let modes = if face == Face::Thesis { 60 } else { 120 };
    let b = BeamParams::table_2_1();
    let kf = |s: f64| BeamParams {
        foundation_n_m2: s * b.foundation_n_m2,
        ..b
    };
    let k1 = |s: f64| BeamParams {
        shear_n: s * b.shear_n,
        ..b
    };
    // Jobs: the four speeds (mass, load), then per mover k_f × {2, 0.5} and k₁ × {3, 0.1} at 88.25 km/h.
    let mut jobs: Vec<(BeamParams, f64, Mover)> = Vec::new();
    for &v in &SPEEDS_KMH {
        jobs.push((b, v, Mover::Mass));
        jobs.push((b, v, Mover::Load));
    }
    for mover in [Mover::Load, Mover::Mass] {
        jobs.extend([kf(2.0), kf(0.5), k1(3.0), k1(0.1)].map(|p| (p, 88.25, mover)));
    }
    let r: Vec<(f64, f64)> = jobs
        .par_iter()
        .map(|&(p, v, m)| peaks(p, v, m, modes))
        .collect::<Result<_>>()?;
    let mut out = vec![0.0; 28];
    for i in 0..4 {
        let ((wm, mm), (wl, ml)) = (r[2 * i], r[2 * i + 1]);
        (out[i], out[4 + i], out[8 + i], out[12 + i]) = (wm, wl, mm, ml);
    }
    for j in 0..2 {
        let [(w2, m2), (w05, m05), (w3, m3), (w01, m01)] = [0, 1, 2, 3].map(|k| r[8 + 4 * j + k]);
        (
            out[16 + 2 * j],
            out[17 + 2 * j],
            out[20 + 2 * j],
            out[21 + 2 * j],
        ) = (w2, w05, m2, m05);
        out[24 + j] = 100.0 * (w01 / w3 - 1.0);
        out[26 + j] = 100.0 * (m01 / m3 - 1.0);
    }
    Ok(out)
}
