//! The RailVehicle variable table, written once: value references (the row order), start values,
//! bounds, units and docs. It drives get/set, the FMU state and `modelDescription.xml`.
use crate::model::{Vehicle, MAX_FLATS};
use railfmu::vehicle::{dof, VehicleParams, WHEEL_NAMES};
use railfmu_fmi3::EnumType;
use railfmu_fmu_table::enums::{shape, shape_index, FLAT_SHAPE, VEHICLE_PRESET};
use railfmu_fmu_table::rail::setup_rows;
use railfmu_fmu_table::Rows;
use std::sync::OnceLock;

static FLAT_WHEEL: EnumType = EnumType {
    name: "FlatWheel",
    description: "the wheel a flat slot is on",
    items: &[
        ("none", 0, "slot unused"),
        ("w1L", 1, "wheel 1L"),
        ("w1R", 2, "wheel 1R"),
        ("w2L", 3, "wheel 2L"),
        ("w2R", 4, "wheel 2R"),
        ("w3L", 5, "wheel 3L"),
        ("w3R", 6, "wheel 3R"),
        ("w4L", 7, "wheel 4L"),
        ("w4R", 8, "wheel 4R"),
    ],
};

/// Body outputs: name, state coordinate, declared type.
const BODY: [(&str, usize, &str); 9] = [
    ("car_bounce_m", dof::ZC, "Length"),
    ("car_pitch_rad", dof::THETA_C, "Angle"),
    ("car_roll_rad", dof::PHI_C, "Angle"),
    ("bogie1_bounce_m", dof::zb(0), "Length"),
    ("bogie2_bounce_m", dof::zb(1), "Length"),
    ("bogie1_pitch_rad", dof::theta_b(0), "Angle"),
    ("bogie2_pitch_rad", dof::theta_b(1), "Angle"),
    ("bogie1_roll_rad", dof::phi_b(0), "Angle"),
    ("bogie2_roll_rad", dof::phi_b(1), "Angle"),
];

/// The table.
pub fn rows() -> &'static Rows<Vehicle> {
    static T: OnceLock<Rows<Vehicle>> = OnceLock::new();
    T.get_or_init(build)
}

fn build() -> Rows<Vehicle> {
    let mut d = Vehicle::new();
    // The contact-force start values are the default configuration's rest loads, so the FMU run
    // alone with its defaults stays at rest.
    d.outputs_in_initialization(0.0)
        .expect("the default configuration is valid");
    let mut t: Rows<Vehicle> = Rows::new();
    t.enumeration(
        "vehicle_preset",
        &VEHICLE_PRESET,
        1,
        "vehicle table the unset vehicle parameters follow",
        0,
        |m, _| m.vehicle_preset as i64 + 1,
        |m, _, v| {
            m.vehicle_preset = (v - 1) as usize;
            m.stale = true;
        },
    );
    t.params::<VehicleParams>(
        "",
        &d.vehicle_preset_params(),
        |m, k| m.vehicle_param(k),
        |m, k, v| {
            m.vehicle_overrides[k] = Some(v);
            m.stale = true;
        },
    );
    t.parameter(
        "speed_m_s",
        "Velocity",
        d.speed_m_s,
        (0.01, railfmu::coupled::config::MAX_SPEED_M_S),
        "constant forward speed",
        0,
        |m, _| m.speed_m_s,
        |m, _, v| {
            m.speed_m_s = v;
            m.stale = true;
        },
    );
    t.parameter(
        "static_wheel_load_n",
        "Force",
        d.static_wheel_load_n,
        (1.0, railfmu::coupled::config::MAX_WHEEL_LOAD_N),
        "static wheel load; gravity on the vehicle masses is scaled to produce it",
        0,
        |m, _| m.static_wheel_load_n,
        |m, _, v| {
            m.static_wheel_load_n = v;
            m.stale = true;
        },
    );
    t.parameter(
        "impact_position_m",
        "Length",
        d.impact_position_m,
        (0.01, 1000.0),
        "rail position of the first flat's wheel at its phase-0 strike",
        0,
        |m, _| m.impact_position_m,
        |m, _, v| {
            m.impact_position_m = v;
            m.stale = true;
        },
    );
    t.parameter(
        "lead_in_m",
        "Length",
        d.lead_in_m,
        (0.01, 1000.0),
        "distance that wheel rolls from t = 0 to that strike",
        0,
        |m, _| m.lead_in_m,
        |m, _, v| {
            m.lead_in_m = v;
            m.stale = true;
        },
    );
    for k in 0..MAX_FLATS {
        let f = d.flats[k];
        let n = k + 1;
        t.enumeration(
            format!("flat{n}_wheel"),
            &FLAT_WHEEL,
            f.wheel,
            format!("flat slot {n}: its wheel (none = unused); any number of flats per wheel, {MAX_FLATS} in all"),
            k,
            |m, k| m.flats[k].wheel,
            |m, k, v| {
                m.flats[k].wheel = v;
                m.stale = true;
            },
        );
        t.parameter(
            format!("flat{n}_length_m"),
            "Length",
            f.length_m,
            (1e-4, 0.5),
            "flat length",
            k,
            |m, k| m.flats[k].length_m,
            |m, k, v| {
                m.flats[k].length_m = v;
                m.stale = true;
            },
        );
        t.parameter(
            format!("flat{n}_depth_m"),
            "Length",
            f.depth_m,
            (0.0, 0.05),
            "flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)",
            k,
            |m, k| m.flats[k].depth_m,
            |m, k, v| {
                m.flats[k].depth_m = v;
                m.stale = true;
            },
        );
        t.parameter(
            format!("flat{n}_phase_rad"),
            "Angle",
            f.phase_rad,
            (-100.0, 100.0),
            "phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)",
            k,
            |m, k| m.flats[k].phase_rad,
            |m, k, v| {
                m.flats[k].phase_rad = v;
                m.stale = true;
            },
        );
        t.enumeration(
            format!("flat{n}_shape"),
            &FLAT_SHAPE,
            shape_index(f.shape),
            "flat shape",
            k,
            |m, k| shape_index(m.flats[k].shape),
            |m, k, v| {
                m.flats[k].shape = shape(v);
                m.stale = true;
            },
        );
    }
    // The track the rest state stands on: give RailTrack the same values.
    setup_rows(
        &mut t,
        &d.setup,
        " of the track the rest state stands on (give RailTrack the same)",
    );
    for (i, w) in WHEEL_NAMES.iter().enumerate() {
        t.input(
            format!("contact_force_{w}_n"),
            "Force",
            d.rest_force_n[i],
            "wheel-rail contact force, held over the step (RailTrack's step average); start: the default rest load",
            i,
            |m, i| m.force_n[i],
            |m, i, v| m.force_n[i] = v,
        );
    }
    for (i, w) in WHEEL_NAMES.iter().enumerate() {
        t.output(
            format!("x_{w}_m"),
            "Length",
            "contact-point position along the rail",
            i,
            |m, i| m.x_m[i],
        );
        t.output(
            format!("z_{w}_m"),
            "Length",
            "contact-point displacement (wheel minus flat profile), down positive, from the point where wheel and undeformed rail just touch",
            i,
            |m, i| m.z_m[i],
        );
        t.output(
            format!("zdot_{w}_m_s"),
            "Velocity",
            "its rate",
            i,
            |m, i| m.zdot_m_s[i],
        );
        t.output(
            format!("axlebox_accel_{w}_m_s2"),
            "Acceleration",
            "axle-box (= contact point, V7) vertical acceleration under the applied force, down positive",
            i,
            |m, i| m.accel_m_s2[i],
        );
        t.output(
            format!("a_free_{w}_m_s2"),
            "Acceleration",
            "free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free)",
            i,
            |m, i| m.a_free_m_s2[i],
        );
        t.output(
            format!("profile_accel_{w}_m_s2"),
            "Acceleration",
            "second time derivative of the flat profile at the contact point (the term a_free subtracts; RailTrack's profile_accel)",
            i,
            |m, i| m.profile_accel_m_s2[i],
        );
        t.output(
            format!("mobility_{w}_1_kg"),
            "",
            "interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility)",
            i,
            |m, i| m.mobility_1_kg[i][i],
        );
    }
    for (i, w) in WHEEL_NAMES.iter().enumerate() {
        t.output(
            format!("rest_contact_force_{w}_n"),
            "Force",
            "contact force of the rest state: RailTrack's static_load for this wheel",
            i,
            |m, i| m.rest_force_n[i],
        );
    }
    for k in 0..4 {
        t.output(
            format!("mobility_cross_{}_1_kg", k + 1),
            "",
            "interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)",
            k,
            |m, k| m.mobility_1_kg[2 * k][2 * k + 1],
        );
    }
    for (k, (name, _, ty)) in BODY.iter().enumerate() {
        t.output(*name, ty, "body motion", k, |m, k| m.body(BODY[k].1));
    }
    t
}
