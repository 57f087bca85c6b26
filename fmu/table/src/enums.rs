//! The Enumeration types the rail FMUs share, and their mapping to the core's enums.
use railfmu::coupled::flat::FlatShape;
use railfmu::input::scenario::Settings;
use railfmu::track::Law;
use railfmu_fmi3::EnumType;

pub static SETTINGS: EnumType = EnumType {
    name: "Settings",
    description: "numerical settings, as the CLI's `settings`",
    items: &[
        (
            "thesis",
            1,
            "the thesis' procedure: 100 modes per rail, dt = 4.615e-5 s, full rotary inertia, the printed G = 8.1e9 Pa (thesis sec. 3.5, 4.2); not converged",
        ),
        (
            "converged",
            2,
            "the recommended model (default): 400 modes per rail with the static correction of the rest, rotation condensed above 10 kHz, dt = 3e-5 s, steel's G = 8.1e10 Pa",
        ),
    ],
};
pub static TRACK_PRESET: EnumType = EnumType {
    name: "TrackPreset",
    description: "track table the unset track parameters follow",
    items: &[
        (
            "thesis_4_3",
            1,
            "Table 4.3 (the freight-car track of sec. 4.3)",
        ),
        (
            "thesis_4_1",
            2,
            "Table 4.1 (the Sun-Dhanasekar validation track)",
        ),
    ],
};
pub static LAW: EnumType = EnumType {
    name: "SupportLaw",
    description: "railpad or ballast law",
    items: &[
        ("linear", 1, "linear spring-damper"),
        (
            "nonlinear",
            2,
            "nonlinear law (pad eq. 3.40-3.41, ballast eq. 3.43-3.44)",
        ),
    ],
};
pub static FORCE_LAW: EnumType = EnumType {
    name: "ForceLaw",
    description: "how a nonlinear stiffness K(z) becomes a force",
    items: &[
        (
            "tangent",
            1,
            "F = integral of K from 0 to z (K is the tangent stiffness)",
        ),
        ("secant", 2, "F = K(z) z, as eq. 3.59 reads literally"),
    ],
};
pub static FLAT_SHAPE: EnumType = EnumType {
    name: "FlatShape",
    description: "wheel-flat geometry",
    items: &[
        ("haversine", 1, "eq. 3.50: r = D/2 (1 - cos 2 pi x / L)"),
        ("chord", 2, "a fresh flat: the chord of length L"),
    ],
};

pub fn settings_index(s: Settings) -> i64 {
    match s {
        Settings::Thesis => 1,
        Settings::Converged => 2,
    }
}
pub fn law_index(l: Law) -> i64 {
    match l {
        Law::Linear => 1,
        Law::Nonlinear => 2,
    }
}
pub fn law(v: i64) -> Law {
    if v == 1 {
        Law::Linear
    } else {
        Law::Nonlinear
    }
}
pub fn shape_index(s: FlatShape) -> i64 {
    match s {
        FlatShape::Haversine => 1,
        FlatShape::Chord => 2,
    }
}

pub static VEHICLE_PRESET: EnumType = EnumType {
    name: "VehiclePreset",
    description: "vehicle table the unset vehicle parameters follow",
    items: &[
        ("freight", 1, "the loaded freight car of Tables 3.1 / 4.2"),
        (
            "sun_dhanasekar",
            2,
            "the Sun-Dhanasekar vehicle of Table 4.1",
        ),
    ],
};

/// The settings of an Enumeration value (the layer has checked it is an item).
pub fn settings(v: i64) -> Settings {
    if v == 1 {
        Settings::Thesis
    } else {
        Settings::Converged
    }
}

/// The flat shape of an Enumeration value.
pub fn shape(v: i64) -> FlatShape {
    if v == 2 {
        FlatShape::Chord
    } else {
        FlatShape::Haversine
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The `settings` items describe the core's numerics as they are (the text is written by hand).
    #[test]
    fn settings_descriptions_state_the_core_numerics() {
        for (item, settings) in SETTINGS
            .items
            .iter()
            .zip([Settings::Thesis, Settings::Converged])
        {
            let n = settings.numerics();
            let text = item.2;
            assert!(text.contains(&format!("{} modes", n.modes)), "{text}");
            assert!(text.contains(&format!("dt = {:e} s", n.dt_s)), "{text}");
            if let Some(c) = n.rotary_cutoff_hz {
                assert!(text.contains(&format!("{} kHz", c / 1e3)), "{text}");
            }
            assert_eq!(
                text.contains("static correction"),
                n.residual_flexibility,
                "{text}"
            );
        }
    }
}
