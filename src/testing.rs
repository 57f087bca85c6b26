//! Reference problems shared by unit tests and benches.
use crate::flat::{ContactInput, Flat, FlatShape};
use crate::model::{Model, ModelConfig};
use crate::track::{ForceLaw, Law, TrackParams};
use crate::vehicle::VehicleParams;

/// The Sun–Dhanasekar validation configuration (Table 4.1, Fig. 4.1 d) with `modes` modes per field.
pub fn sun_dhanasekar_config(modes: usize) -> ModelConfig {
    let vehicle = VehicleParams::sun_dhanasekar();
    let flat = Flat::new(
        0,
        0.150,
        Some(2.15e-3),
        0.0,
        FlatShape::Haversine,
        vehicle.wheel_radius_m,
    )
    .expect("valid flat");
    ModelConfig {
        vehicle,
        track: TrackParams::thesis_4_1(),
        pad: Law::Nonlinear,
        ballast: Law::Nonlinear,
        force_law: ForceLaw::Tangent,
        modes,
        rotary_cutoff_hz: None,
        residual_flexibility: false,
        hertz_n_m15: crate::contact::HERTZ_CONSTANT_N_M15,
        speed_m_s: 117.0 / 3.6,
        static_wheel_load_n: 82e3,
        flats: vec![flat],
        contact_input: ContactInput::RawProfile,
        impact_position_m: 30.0,
        reference_wheel: 0,
        lead_in_m: 1.0,
    }
}

/// A small model for unit tests.
pub fn small_model(modes: usize) -> Model {
    Model::new(sun_dhanasekar_config(modes))
}
