//! Natural-frequency cases (thesis 3.6): Table 3.2 and Fig 3.6.
use super::{Case, Compute, Quantity, Read};
use crate::face::Face;
use railfmu::coupled::contact::HERTZ_CONSTANT_N_M15;
use railfmu::error::Result;
use railfmu::track::modes::{dsm_frequencies, SupportReading, TrackEigenModel};
use railfmu::track::TrackParams;
use railfmu::vehicle::modes::{vehicle_modes, MatrixSource};
use railfmu::vehicle::VehicleParams;

pub fn vehicle() -> Case {
    Case {
        name: "vehicle-modes",
        source: "Sec. 3.6.1, Table 3.1, Table 3.2",
        compute: Compute::Direct(vehicle_table_3_2),
        tolerance_pct: 1.0,
        quantities: table_3_2(),
    }
}

pub fn track() -> Case {
    Case {
        name: "track-modes",
        source: "Sec. 3.6.2, Table 3.3, Fig 3.6",
        compute: Compute::DirectRail(track_fig_3_6),
        tolerance_pct: 1.0,
        quantities: fig_3_6(),
    }
}

/// Table 3.2: (natural Hz, damped Hz, dominant mode as printed, its damped-frequency row).
const TABLE_3_2: [(f64, f64, &str, &str); 13] = [
    (2.0308, 2.0301, "car body roll", "car body roll, damped"),
    (2.7544, 2.7528, "car body bounce", "car body bounce, damped"),
    (4.7818, 4.7818, "car body pitch", "car body pitch, damped"),
    (
        137.4785,
        137.3983,
        "front bogie roll",
        "front bogie roll, damped",
    ),
    (
        137.5231,
        137.3984,
        "rear bogie roll",
        "rear bogie roll, damped",
    ),
    (
        156.1791,
        155.7443,
        "front bogie bounce",
        "front bogie bounce, damped",
    ),
    (
        156.0906,
        155.7442,
        "rear bogie bounce",
        "rear bogie bounce, damped",
    ),
    (
        312.0656,
        312.0656,
        "axle bounce (j = 1, 2)",
        "axle bounce (j = 1, 2), damped",
    ),
    (
        346.8085,
        345.8302,
        "axle bounce (j = 3, 4)",
        "axle bounce (j = 3, 4), damped",
    ),
    (
        405.1506,
        405.1506,
        "front bogie pitch",
        "front bogie pitch, damped",
    ),
    (
        405.1506,
        405.1506,
        "rear bogie pitch",
        "rear bogie pitch, damped",
    ),
    (
        407.6833,
        407.6833,
        "axle roll (j = 1, 2)",
        "axle roll (j = 1, 2), damped",
    ),
    (
        423.5512,
        423.1655,
        "axle roll (j = 3, 4)",
        "axle roll (j = 3, 4), damped",
    ),
];

fn table_3_2() -> Vec<Quantity> {
    const NOTE: &str = "Table 3.2; our mode nearest in natural frequency. Thesis settings = K_v, C_v as printed (sign-flipped); converged = consistent matrices (V9)";
    let mut q: Vec<Quantity> = Vec::new();
    for (i, (hz, damped, name, damped_name)) in TABLE_3_2.iter().enumerate() {
        q.push(Quantity {
            name,
            unit: "Hz",
            thesis: *hz,
            read: Read::Value(2 * i),
            note: NOTE,
        });
        q.push(Quantity {
            name: damped_name,
            unit: "Hz",
            thesis: *damped,
            read: Read::Value(2 * i + 1),
            note: NOTE,
        });
    }
    q
}

fn vehicle_table_3_2(face: Face) -> Result<Vec<f64>> {
    let source = if face == Face::Thesis {
        MatrixSource::Printed
    } else {
        MatrixSource::Consistent
    };
    let modes = vehicle_modes(
        &VehicleParams::freight(),
        103e3,
        HERTZ_CONSTANT_N_M15,
        source,
    )?;
    Ok(TABLE_3_2
        .iter()
        .flat_map(|(hz, _, _, _)| {
            let m = modes
                .iter()
                .min_by(|a, b| (a.hz - hz).abs().total_cmp(&(b.hz - hz).abs()))
                .expect("17 modes");
            [m.hz, m.damped_hz]
        })
        .collect())
}

/// Fig 3.6: the first 10 track frequencies (Hz).
const FIG_3_6: [f64; 10] = [
    161.54, 165.68, 175.86, 179.84, 187.80, 193.53, 201.49, 206.10, 213.26, 218.52,
];

fn fig_3_6() -> Vec<Quantity> {
    const NAMES: [&str; 10] = [
        "track mode 1",
        "track mode 2",
        "track mode 3",
        "track mode 4",
        "track mode 5",
        "track mode 6",
        "track mode 7",
        "track mode 8",
        "track mode 9",
        "track mode 10",
    ];
    const NOTE: &str = "Fig 3.6; dynamic stiffness + Wittrick–Williams, pinned 60 m rail on 100 sleepers. Thesis settings = K_s of eq. 3.130 under the sleeper, recommended = K_b and steel's G, converged with printed G = K_b. No reading tried reproduces it (T14)";
    FIG_3_6
        .iter()
        .zip(NAMES)
        .enumerate()
        .map(|(i, (hz, name))| Quantity::value(name, "Hz", *hz, i, NOTE))
        .collect()
}

fn track_fig_3_6(face: Face) -> Result<Vec<f64>> {
    let reading = if face == Face::Thesis {
        SupportReading::PrintedKs
    } else {
        SupportReading::Ballast
    };
    let mut track = TrackParams::thesis_4_3();
    if face == Face::Recommended {
        track.rail_shear_modulus_pa = crate::face::STEEL_SHEAR_MODULUS_PA;
    }
    dsm_frequencies(&TrackEigenModel::new(&track, None, reading)?, FIG_3_6.len())
}
