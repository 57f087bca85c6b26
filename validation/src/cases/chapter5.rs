//! Chapter 5: multiple flats on the sec. 4.3 freight car (60 mm flats at 100 km/h unless a case says
//! otherwise), every number the chapter prints.
use super::{Case, Companion, Compute, Extract, Quantity, Read};
use railfmu::coupled::simulate::RunResult;
use railfmu::input::reference;
use railfmu::input::scenario::FlatSpec;
use railfmu::input::units::STANDARD_GRAVITY_M_S2;

/// A chapter 5 case on the sec. 4.3 vehicle and track at 103 kN.
fn case(
    name: &'static str,
    speed_kmh: f64,
    flats: Vec<FlatSpec>,
    quantities: Vec<Quantity>,
) -> Case {
    let mut scenario = reference::freight_100kmh();
    scenario.speed_kmh = speed_kmh;
    scenario.flats = flats;
    Case {
        name,
        source: "Ch. 5, Figs 5.1-5.20",
        compute: Compute::Run(Box::new(scenario)),
        quantities,
        tolerance_pct: 10.0,
    }
}

fn q(name: &'static str, thesis: f64, read: Read, note: &'static str) -> Quantity {
    Quantity {
        name,
        unit: "g",
        thesis,
        read,
        note,
    }
}

/// Peak |acceleration| of a wheel in [t₁, t₂] s.
fn peak_accel_g(r: &RunResult, wheel: &str, t1: f64, t2: f64) -> f64 {
    let (t, a) = (
        r.series.col("t_s"),
        r.series.col(&format!("wheel_acc_{wheel}_m_s2")),
    );
    (0..t.len())
        .filter(|&i| t[i] >= t1 && t[i] < t2)
        .fold(0.0_f64, |m, i| m.max(a[i].abs()))
        / STANDARD_GRAVITY_M_S2
}

/// Time between the strikes of two flats `PHASE_DEG` apart at `KMH` km/h: R φ / v (R = 0.475 m, C4).
fn lag_s<const PHASE_DEG: u32, const KMH: u32>() -> f64 {
    0.475 * f64::from(PHASE_DEG).to_radians() / (f64::from(KMH) / 3.6)
}

/// Peak of `W`'s acceleration around the first (phase-0) strike: [t₀ − 2 ms, t₀ + 0.6 lag).
fn first<const W: char, const PHASE_DEG: u32, const KMH: u32>(r: &RunResult) -> f64 {
    let (t0, lag) = (r.summary.strike_time_s, lag_s::<PHASE_DEG, KMH>());
    peak_accel_g(r, &format!("1{W}"), t0 - 2e-3, t0 + 0.6 * lag)
}

/// Peak of `W`'s acceleration around the second strike: [t₀ + 0.6 lag, t₀ + 2 lag).
fn second<const W: char, const PHASE_DEG: u32, const KMH: u32>(r: &RunResult) -> f64 {
    let (t0, lag) = (r.summary.strike_time_s, lag_s::<PHASE_DEG, KMH>());
    peak_accel_g(r, &format!("1{W}"), t0 + 0.6 * lag, t0 + 2.0 * lag)
}

const REGRESSION: &str = "Ch. 5 prints no value: regression row";

/// The run's impact factor, a regression row (the thesis prints none for these cases).
fn impact_factor_regression() -> Quantity {
    Quantity {
        unit: "-",
        ..q(
            "impact factor",
            f64::NAN,
            Read::Run(|r| r.summary.impact_factor),
            REGRESSION,
        )
    }
}

fn peak(wheel: &'static str) -> Extract {
    match wheel {
        "1L" => |r| r.summary.peak_wheel_accel_g["1L"],
        "1R" => |r| r.summary.peak_wheel_accel_g["1R"],
        _ => |r| r.summary.peak_wheel_accel_g["2L"],
    }
}

/// Peak 1L acceleration of the companion run less that of the case.
fn companion_minus_case(r: &RunResult, c: &RunResult) -> f64 {
    c.summary.peak_wheel_accel_g["1L"] - r.summary.peak_wheel_accel_g["1L"]
}

/// Peak 1L acceleration of the case less that of the companion run.
fn case_minus_companion(r: &RunResult, c: &RunResult) -> f64 {
    -companion_minus_case(r, c)
}

/// Sec. 5.3: two flats on 1L `PHASE_DEG` apart (Figs 5.3-5.6).
fn two_on_1l<const PHASE_DEG: u32>(name: &'static str) -> Case {
    const N: &str = "Sec. 5.3: the leading flat gives '±45.6 g at the left wheel and approximately ±13.5 g at the right wheel irrespective of the position of the trailing flat'; windows around each strike (R φ / v apart). Depth 0.45 mm as in Fig 5.2 (eq. 3.51 gives 0.474 mm; C7, C8)";
    const R: &str =
        "Sec. 5.3: trailing-flat peaks 'tend to increase with the phase angle'; no value printed (C8)";
    let flat = FlatSpec::new("1L", 60.0).depth_mm(0.45);
    case(
        name,
        100.0,
        vec![flat.clone(), flat.phase_deg(f64::from(PHASE_DEG))],
        vec![
            q(
                "leading flat peak 1L acceleration",
                45.6,
                Read::Run(first::<'L', PHASE_DEG, 100>),
                N,
            ),
            q(
                "leading flat peak 1R acceleration",
                13.5,
                Read::Run(first::<'R', PHASE_DEG, 100>),
                N,
            ),
            q(
                "trailing flat peak 1L acceleration",
                f64::NAN,
                Read::Run(second::<'L', PHASE_DEG, 100>),
                R,
            ),
            Quantity {
                unit: "-",
                ..q(
                    "trailing / leading peak",
                    f64::NAN,
                    Read::Run(|r| {
                        second::<'L', PHASE_DEG, 100>(r) / first::<'L', PHASE_DEG, 100>(r)
                    }),
                    R,
                )
            },
        ],
    )
}

/// Sec. 5.4: one flat on 1L and one on 1R, the left one ahead by `PHASE_DEG` (Figs 5.10-5.12).
fn out_of_phase<const PHASE_DEG: u32>(name: &'static str, cross_1l_g: f64) -> Case {
    const D: &str = "Sec. 5.4: 'the left or right wheel acceleration due to direct wheel flat is in the order of 47.5 g irrespective of the phase angle'; window around the wheel's own strike (C8)";
    const X: &str = "Sec. 5.4: 'the left wheel acceleration due to the right wheel flat (cross wheel flat effect) are 12.9, 14.6 and 16.4 g for 15°, 30° and 45°'; 1L in the window of the 1R strike (C8)";
    const Y: &str = "Sec. 5.4: 'the right wheel acceleration due to cross wheel flat is in the order of 12.85 g irrespective of the phase angle'; 1R in the window of the 1L strike (C8)";
    let phase = f64::from(PHASE_DEG);
    case(
        name,
        100.0,
        vec![
            FlatSpec::new("1L", 60.0),
            FlatSpec::new("1R", 60.0).phase_deg(phase),
        ],
        vec![
            q(
                "direct peak 1L acceleration",
                47.5,
                Read::Run(first::<'L', PHASE_DEG, 100>),
                D,
            ),
            q(
                "direct peak 1R acceleration",
                47.5,
                Read::Run(second::<'R', PHASE_DEG, 100>),
                D,
            ),
            q(
                "cross peak 1L acceleration (1R flat)",
                cross_1l_g,
                Read::Run(second::<'L', PHASE_DEG, 100>),
                X,
            ),
            q(
                "cross peak 1R acceleration (1L flat)",
                12.85,
                Read::Run(first::<'R', PHASE_DEG, 100>),
                Y,
            ),
        ],
    )
}

/// The chapter 5 cases.
pub fn cases() -> Vec<Case> {
    const IN_PHASE: &str = "Sec. 5.6 / Fig 5.17: 'the peak left or right wheel acceleration is in the order of 37.64 g' (C8)";
    const VS_FOUR_PAIR: &str = "Sec. 5.6: 37.64 g is 'approximately 11 g more than' the four flats on the front bogie (Fig 5.16a) (C8)";
    const BOGIE: &str =
        "Sec. 5.5 / Fig 5.16: 'for both of these cases, the peak magnitude of the impact acceleration is 26.7 g' (C8)";
    const AXLES: &str =
        "Sec. 5.7 / Fig 5.19: 'the peak left wheel acceleration is in the order of 38.80 g' (C8)";
    const VS_FOUR_AXLES: &str =
        "Sec. 5.7: 38.80 g is 'approximately 12.2 g more than' the four flats on the front bogie (C8)";
    let flat60 = || FlatSpec::new("1L", 60.0);
    vec![
        two_on_1l::<5>("multi-flat/two-on-1L-5deg"),
        two_on_1l::<15>("multi-flat/two-on-1L-15deg"),
        two_on_1l::<30>("multi-flat/two-on-1L-30deg"),
        two_on_1l::<45>("multi-flat/two-on-1L-45deg"),
        out_of_phase::<15>("multi-flat/1L-ahead-of-1R-15deg", 12.9),
        out_of_phase::<30>("multi-flat/1L-ahead-of-1R-30deg", 14.6),
        out_of_phase::<45>("multi-flat/1L-ahead-of-1R-45deg", 16.4),
        case(
            "multi-flat/1L-ahead-of-1R-15deg-110kmh",
            110.0,
            vec![flat60(), FlatSpec::new("1R", 60.0).phase_deg(15.0)],
            vec![
                q(
                    "direct peak 1L acceleration",
                    51.81,
                    Read::Run(first::<'L', 15, 110>),
                    "Sec. 5.4 / Fig 5.13: 'the left wheel ... will generate a peak acceleration of 51.81 g for a 15° phase angle' at 110 km/h (C8)",
                ),
                q(
                    "direct peak 1R acceleration",
                    55.69,
                    Read::Run(second::<'R', 15, 110>),
                    "Sec. 5.4 / Fig 5.13: 'the right wheel ... will generate a peak acceleration of 55.69 g' at 110 km/h (C8)",
                ),
            ],
        ),
        case(
            "multi-flat/front-bogie",
            100.0,
            ["1L", "1R", "2L", "2R"]
                .map(|w| FlatSpec::new(w, 60.0))
                .to_vec(),
            vec![
                q("peak 1L acceleration", 26.7, Read::Run(peak("1L")), BOGIE),
                q(
                    "single flat less four flats, peak 1L",
                    21.0,
                    Read::Versus(Companion::FirstFlatOnly, companion_minus_case),
                    "Sec. 5.5: the four flats' peak 'is 21 g less than the peak impact acceleration due to single wheel flat of same size' (C8)",
                ),
            ],
        ),
        case(
            "multi-flat/all-wheels",
            100.0,
            ["1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"]
                .map(|w| FlatSpec::new(w, 60.0))
                .to_vec(),
            vec![q("peak 1L acceleration", 26.7, Read::Run(peak("1L")), BOGIE)],
        ),
        case(
            "multi-flat/1L-and-1R",
            100.0,
            vec![flat60(), FlatSpec::new("1R", 60.0)],
            vec![
                q("peak 1L acceleration", 37.64, Read::Run(peak("1L")), IN_PHASE),
                q("peak 1R acceleration", 37.64, Read::Run(peak("1R")), IN_PHASE),
                impact_factor_regression(),
                q(
                    "peak 1L less four flats on the front bogie",
                    11.0,
                    Read::Versus(Companion::FrontBogie, case_minus_companion),
                    VS_FOUR_PAIR,
                ),
            ],
        ),
        case(
            "multi-flat/1L-and-1R-140kmh-80mm",
            140.0,
            vec![FlatSpec::new("1L", 80.0), FlatSpec::new("1R", 80.0)],
            vec![q(
                "single flat less two in-phase flats, peak 1L",
                27.3,
                Read::Versus(Companion::FirstFlatOnly, companion_minus_case),
                "Sec. 5.6 / Fig 5.18: 'for a vehicle speed of 140 km/h and flat length of 80 mm, the difference can be as high as 27.3 g' (C8)",
            )],
        ),
        case(
            "multi-flat/1L-and-2L",
            100.0,
            vec![flat60(), FlatSpec::new("2L", 60.0)],
            vec![
                q("peak 1L acceleration", 38.80, Read::Run(peak("1L")), AXLES),
                q("peak 2L acceleration", f64::NAN, Read::Run(peak("2L")), REGRESSION),
                impact_factor_regression(),
                q(
                    "peak 1L less four flats on the front bogie",
                    12.2,
                    Read::Versus(Companion::FrontBogie, case_minus_companion),
                    VS_FOUR_AXLES,
                ),
            ],
        ),
        case(
            "multi-flat/1L-and-2L-70mm",
            100.0,
            vec![FlatSpec::new("1L", 70.0), FlatSpec::new("2L", 70.0)],
            vec![q(
                "single flat less two in-phase flats, peak 1L",
                13.25,
                Read::Versus(Companion::FirstFlatOnly, companion_minus_case),
                "Sec. 5.7 / Fig 5.20: 'for a vehicle speed of 100 km/h and flat length of 70 mm, the difference ... can be as high as 13.25 g' (C8)",
            )],
        ),
    ]
}
