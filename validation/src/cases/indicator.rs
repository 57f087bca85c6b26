//! Chapter 6 cases: the thesis' indicator equations at its own worked examples, and our simulated
//! peaks at the same points.
use super::{Case, Compute, Quantity};
use crate::face::Face;
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::run;
use railfmu::error::Result;
use railfmu::indicator::thesis;
use railfmu::input::scenario::{FlatSpec, Scenario};

pub fn case() -> Case {
    let q = Quantity::value;
    Case {
        name: "indicator",
        source: "Sec. 6.2-6.4, eq. 6.1-6.7",
        compute: Compute::DirectRail(values),
        tolerance_pct: 5.0,
        quantities: vec![
            q(
                "eq. 6.1 (L_f = 60 mm) at 80 km/h",
                "g",
                40.3,
                0,
                "the full-load worked example (40.3 g ↔ 60 mm) follows from the single-length fit",
            ),
            q(
                "eq. 6.7 at 80 km/h, L_f = 60 mm",
                "g",
                40.3,
                1,
                "the printed compound polynomial does not reproduce its own example (I1)",
            ),
            q(
                "eq. 6.7 inverted at 40.3 g, 80 km/h",
                "mm",
                60.0,
                2,
                "positive root of the printed eq. 6.7 (I1)",
            ),
            q(
                "eq. 6.4 (L_f = 60 mm) at 80 km/h",
                "g",
                7.9,
                3,
                "the empty worked example",
            ),
            q(
                "eq. 6.6 at 80 km/h, L_f = 60 mm",
                "g",
                7.9,
                4,
                "the printed v³ coefficient (4.13e-3) makes it ~1900 g (I2)",
            ),
            q(
                "eq. 6.6 inverted at 7.9 g, 80 km/h",
                "mm",
                60.0,
                5,
                "no root in 1-200 mm: NaN (I2)",
            ),
            q(
                "eq. 6.2 v² coefficient at L_f = 60 mm",
                "-",
                0.0039,
                6,
                "against eq. 6.1's 0.0039: 3-digit coefficients cancel (I1)",
            ),
            q(
                "eq. 6.2 v coefficient at L_f = 60 mm",
                "-",
                0.324,
                7,
                "against eq. 6.1's 0.324 (I1)",
            ),
            q(
                "simulated peak axle-box accel., full, 80 km/h, 60 mm",
                "g",
                40.3,
                8,
                "our core model, single flat on 1L, depth L²/16R",
            ),
            q(
                "simulated peak axle-box accel., empty, 80 km/h, 60 mm",
                "g",
                7.9,
                9,
                "as above at 5 kN",
            ),
        ],
    }
}

/// Positive roots of `f(L) = target` for L in 1–200 mm.
fn root(f: impl Fn(f64) -> f64, target: f64) -> f64 {
    let g = |l: f64| f(l) - target;
    let mut prev = 1.0;
    for i in 1..=2000 {
        let l = 1.0 + 0.1 * i as f64;
        if g(prev) * g(l) <= 0.0 {
            let (mut a, mut b) = (prev, l);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if g(a) * g(m) <= 0.0 {
                    b = m
                } else {
                    a = m
                }
            }
            return 0.5 * (a + b);
        }
        prev = l;
    }
    f64::NAN
}

fn simulated(load_kn: f64, face: Face) -> Result<f64> {
    let mut sc = Scenario::new("freight", "thesis-4.3", 80.0, load_kn);
    sc.flats = vec![FlatSpec::new("1L", 60.0)];
    let (cfg, opts) = face.apply(&sc).build()?;
    Ok(run(&mut Model::new(cfg), &opts)?.summary.peak_wheel_accel_g["1L"])
}

fn values(face: Face) -> Result<Vec<f64>> {
    let lf: f64 = 60.0;
    let c2 = -5.25e-7 * lf.powi(3) + 9.60e-5 * lf * lf - 0.005 * lf + 0.081;
    let c1 = 2.34e-5 * lf.powi(3) - 0.0044 * lf * lf + 0.25 * lf - 3.98;
    Ok(vec![
        thesis::full_60mm(80.0),
        thesis::full(60.0, 80.0),
        root(|l| thesis::full(l, 80.0), 40.3),
        thesis::empty_60mm(80.0),
        thesis::empty(60.0, 80.0),
        root(|l| thesis::empty(l, 80.0), 7.9),
        c2,
        c1,
        simulated(103.0, face)?,
        simulated(5.0, face)?,
    ])
}
