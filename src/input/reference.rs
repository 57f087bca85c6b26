//! The thesis' reference problems as typed scenarios, written once: the validation cases, the FMUs'
//! defaults, the tests and the benches all start from these.
use crate::coupled::model::{Model, ModelConfig};
use crate::input::scenario::{FlatSpec, Scenario, Settings};
use crate::track::Law;

/// Time simulated after the strike in the Sun–Dhanasekar case (s): 75 ms from the start at the
/// thesis settings' 1 m lead-in (117 km/h), whatever the lead-in.
pub const SUN_DHANASEKAR_AFTER_STRIKE_S: f64 = 0.075 - 1.0 / (117.0 / 3.6);

/// Time simulated after the strike in the sec. 4.3 and chapter 5 cases (s): 90 ms from the start at
/// the thesis settings' 1 m lead-in (100 km/h), whatever the lead-in.
pub const FREIGHT_AFTER_STRIKE_S: f64 = 0.09 - 1.0 / (100.0 / 3.6);

/// The Sun–Dhanasekar validation case (sec. 4.2, Table 4.1, Fig 4.1): the Table 4.1 vehicle at
/// 117 km/h and 82 kN on the Table 4.1 track, a 150 mm × 2.15 mm flat on 1L, 44 ms after the strike.
pub fn sun_dhanasekar(pad: Law, ballast: Law) -> Scenario {
    let mut s = Scenario::new("sun-dhanasekar", "thesis-4.1", 117.0, 82.0);
    s.pad = pad;
    s.ballast = ballast;
    s.after_strike_s = Some(SUN_DHANASEKAR_AFTER_STRIKE_S);
    s.flats = vec![FlatSpec::new("1L", 150.0).depth_mm(2.15)];
    s
}

/// The freight car of sec. 4.3 (Tables 4.2–4.3) at 100 km/h and 103 kN, no flat, 54 ms after the
/// strike: the base of the single-flat case and of the chapter 5 multiple-flat cases.
pub fn freight_100kmh() -> Scenario {
    let mut s = Scenario::new("freight", "thesis-4.3", 100.0, 103.0);
    s.after_strike_s = Some(FREIGHT_AFTER_STRIKE_S);
    s
}

/// The single-flat case of sec. 4.3 (Figs 4.4–4.16): a 50 mm × 0.35 mm flat on 1L.
pub fn section_4_3() -> Scenario {
    let mut s = freight_100kmh();
    s.flats = vec![FlatSpec::new("1L", 50.0).depth_mm(0.35)];
    s
}

/// The wheel-flat run of sec. 7.3 (Tables 7.1–7.2, Fig 7.1c): the sec. 4.3 case at 130 km/h.
pub fn section_7_3() -> Scenario {
    let mut s = section_4_3();
    s.speed_kmh = 130.0;
    s
}

/// The Sun–Dhanasekar nonlinear case at thesis numerics with `modes` modes per rail (tests, benches).
pub fn sun_dhanasekar_config(modes: usize) -> ModelConfig {
    let mut s = sun_dhanasekar(Law::Nonlinear, Law::Nonlinear);
    s.settings = Settings::Thesis;
    s.modes = Some(modes);
    s.build().expect("the reference scenario is valid").0
}

/// A small model for unit tests.
pub fn small_model(modes: usize) -> Model {
    Model::new(sun_dhanasekar_config(modes))
}
