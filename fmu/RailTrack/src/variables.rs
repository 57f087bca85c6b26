//! The RailTrack variable table, written once: value references (the row order), start values,
//! bounds, units and docs. It drives get/set, the FMU state and `modelDescription.xml`.
use crate::model::Track;
use railfmu::coupled::flat::FlatShape;
use railfmu::vehicle::WHEEL_NAMES;
use railfmu_fmi3::{Causality, Kind, Variability};
use railfmu_fmu_table::enums::{shape_index, FLAT_SHAPE};
use railfmu_fmu_table::rail::setup_rows;
use railfmu_fmu_table::{Access, Rows};
use std::sync::OnceLock;

/// The table.
pub fn rows() -> &'static Rows<Track> {
    static T: OnceLock<Rows<Track>> = OnceLock::new();
    T.get_or_init(build)
}

fn build() -> Rows<Track> {
    use Causality::*;
    use Variability::*;
    let mut d = Track::new();
    // The z / zdot start values are the default configuration's rest state, so the FMU run alone
    // with its defaults carries its wheels at rest.
    d.outputs_in_initialization()
        .expect("the default configuration is valid");
    let mut t: Rows<Track> = Rows::new();
    setup_rows(&mut t, &d.setup, "");
    t.parameter(
        "speed_m_s",
        "Velocity",
        d.speed_m_s,
        (0.01, railfmu::coupled::config::MAX_SPEED_M_S),
        "speed at which the track moves each wheel from its input x across a step",
        0,
        |m, _| m.speed_m_s,
        |m, _, v| {
            m.speed_m_s = v;
            m.stale = true;
        },
    );
    t.parameter(
        "observe_x_m",
        "Length",
        d.observe_x_m,
        (0.0, 1000.0),
        "rail position of the observation point",
        0,
        |m, _| m.observe_x_m,
        |m, _, v| m.observe_x_m = v,
    );
    t.push(
        "observe_sleeper",
        Parameter,
        Fixed,
        Kind::Int32 {
            start: Some(d.observe_sleeper as i32),
            min: Some(1),
            max: Some(2000),
        },
        "observation sleeper (1-based)",
        0,
        Access::Int(
            |m, _| m.observe_sleeper,
            Some(|m, _, v| m.observe_sleeper = v),
        ),
    );
    for (i, w) in WHEEL_NAMES.iter().enumerate() {
        let dw = d.wheels[i];
        t.push(
            format!("wheel_active_{w}"),
            Parameter,
            Fixed,
            Kind::Boolean { start: Some(true) },
            format!(
                "slot {w} (rail {}): false = no wheel, no load, no contact",
                if i % 2 == 0 { "L" } else { "R" }
            ),
            i,
            Access::Bool(
                |m, i| m.wheels[i].active,
                Some(|m, i, v| {
                    m.wheels[i].active = v;
                    m.stale = true;
                }),
            ),
        );
        t.parameter(
            format!("static_load_{w}_n"),
            "Force",
            dw.static_load_n,
            (0.0, railfmu::coupled::config::MAX_WHEEL_LOAD_N),
            "static wheel load the initial state carries",
            i,
            |m, i| m.wheels[i].static_load_n,
            |m, i, v| {
                m.wheels[i].static_load_n = v;
                m.stale = true;
            },
        );
        t.parameter(
            format!("flat_length_{w}_m"),
            "Length",
            0.0,
            (0.0, 0.5),
            "a flat the track applies to this wheel (0 = none): for a vehicle without a flat model",
            i,
            |m, i| m.wheels[i].flat_length_m,
            |m, i, v| {
                m.wheels[i].flat_length_m = v;
                m.stale = true;
            },
        );
        t.parameter(
            format!("flat_depth_{w}_m"),
            "Length",
            0.0,
            (0.0, 0.05),
            "its depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)",
            i,
            |m, i| m.wheels[i].flat_depth_m,
            |m, i, v| {
                m.wheels[i].flat_depth_m = v;
                m.stale = true;
            },
        );
        t.enumeration(
            format!("flat_shape_{w}"),
            &FLAT_SHAPE,
            shape_index(dw.flat_shape),
            "its shape",
            i,
            |m, i| shape_index(m.wheels[i].flat_shape),
            |m, i, v| {
                m.wheels[i].flat_shape = if v == 2 {
                    FlatShape::Chord
                } else {
                    FlatShape::Haversine
                };
                m.stale = true;
            },
        );
        t.parameter(
            format!("flat_x_{w}_m"),
            "Length",
            dw.flat_x_m,
            (-1000.0, 1000.0),
            "rail position where the flat's centre first touches the rail; it recurs every 2 pi R of travel",
            i,
            |m, i| m.wheels[i].flat_x_m,
            |m, i, v| {
                m.wheels[i].flat_x_m = v;
                m.stale = true;
            },
        );
        t.parameter(
            format!("wheel_radius_{w}_m"),
            "Length",
            dw.wheel_radius_m,
            (0.1, 1.5),
            "wheel radius (for the flats the track applies)",
            i,
            |m, i| m.wheels[i].wheel_radius_m,
            |m, i, v| {
                m.wheels[i].wheel_radius_m = v;
                m.stale = true;
            },
        );
        t.input(
            format!("x_{w}_m"),
            "Length",
            dw.x_m,
            "wheel position on the rail; until the first doStep it places the wheel (the initial state follows it), after it the track moves the wheel at speed_m_s itself: a set x must agree with that position within 1 mm and is not taken",
            i,
            |m, i| m.wheels[i].x_m,
            |m, i, v| m.set_position(i, v),
        );
        // Contact-point motions far beyond any wheel on a rail (flats are < 3 mm deep, deflections a
        // few mm, impact rates ~1 m/s) are input errors, not states to integrate.
        let z = t.input(
            format!("z_{w}_m"),
            "Length",
            d.rest_z(i),
            "contact-point displacement, down positive, from the point where wheel and undeformed rail just touch (wheel minus its flat profile); at rest: rest_z",
            i,
            |m, i| m.wheels[i].z_m,
            |m, i, v| m.wheels[i].z_m = v,
        );
        t.bound(z, -0.05, 0.05);
        let zdot = t.input(
            format!("zdot_{w}_m_s"),
            "Velocity",
            d.rest_zdot(i),
            "its rate",
            i,
            |m, i| m.wheels[i].zdot_m_s,
            |m, i, v| m.wheels[i].zdot_m_s = v,
        );
        t.bound(zdot, -50.0, 50.0);
        let a_free = t.input(
            format!("a_free_{w}_m_s2"),
            "Acceleration",
            0.0,
            "free contact-point acceleration (all contact forces zero, minus the flat's second time derivative), held over the step: the track's proxy of the contact point accelerates at a_free - W P",
            i,
            |m, i| m.wheels[i].a_free_m_s2,
            |m, i, v| m.wheels[i].a_free_m_s2 = v,
        );
        t.bound(a_free, -1e8, 1e8);
        let profile_accel = t.input(
            format!("profile_accel_{w}_m_s2"),
            "Acceleration",
            0.0,
            "second time derivative of the vehicle's own flat profile at the contact point (the term a_free subtracts); 0 for a vehicle without a flat model. Only for peak_wheel_accel",
            i,
            |m, i| m.wheels[i].profile_accel_m_s2,
            |m, i, v| m.wheels[i].profile_accel_m_s2 = v,
        );
        t.bound(profile_accel, -1e8, 1e8);
        let w_ii = t.input(
            format!("mobility_{w}_1_kg"),
            "",
            0.0,
            "interface self-mobility W_ii: contact-point acceleration per newton of its own contact force (1/kg); 0 (its start): no mobility data, the proxy ignores the force and peak_wheel_accel is 0",
            i,
            |m, i| m.wheels[i].mobility_1_kg,
            |m, i, v| m.wheels[i].mobility_1_kg = v,
        );
        t.bound(w_ii, 0.0, 1.0);
    }
    for a in 0..4 {
        let cross = t.input(
            format!("mobility_cross_{}_1_kg", a + 1),
            "",
            0.0,
            "interface cross-mobility W_LR of the two wheels of axle k (kL, kR) (1/kg); W_LR^2 <= W_LL W_RR (checked at doStep)",
            a,
            |m, a| m.mobility_cross_1_kg[a],
            |m, a, v| m.mobility_cross_1_kg[a] = v,
        );
        t.bound(cross, -1.0, 1.0);
    }
    for (i, w) in WHEEL_NAMES.iter().enumerate() {
        t.output(
            format!("contact_force_{w}_n"),
            "Force",
            "contact force averaged over the last step (impulse / h); in Initialization Mode the force the current inputs give",
            i,
            |m, i| m.force_n[i],
        );
        t.output(
            format!("peak_contact_force_{w}_n"),
            "Force",
            "largest contact force at the internal steps of the last step",
            i,
            |m, i| m.peak_n[i],
        );
        t.output(
            format!("peak_wheel_accel_{w}_m_s2"),
            "Acceleration",
            "largest |wheel contact-point acceleration| at the internal steps of the last step, rebuilt from the mobility inputs: a_free + profile_accel (extrapolated over the step) - W P; 0 without mobility inputs",
            i,
            |m, i| m.peak_accel_m_s2[i],
        );
        t.output(
            format!("rail_deflection_{w}_m"),
            "Length",
            "rail deflection under the wheel, down positive",
            i,
            |m, i| m.rail_m[i],
        );
        t.output(
            format!("rest_z_{w}_m"),
            "Length",
            "the z this wheel must send at rest: rail deflection under its static load plus the Hertz overlap (static_load / C_H)^(2/3); valid in Initialization Mode",
            i,
            |m, i| m.rest_z(i),
        );
        t.output(
            format!("rest_zdot_{w}_m_s"),
            "Velocity",
            "the zdot of the quasi-static rolling state (the rate of the rail deflection under the moving wheel)",
            i,
            |m, i| m.rest_zdot(i),
        );
    }
    for (k, (name, ty, doc)) in [
        (
            "rail_accel_obs_L_m_s2",
            "Acceleration",
            "left rail acceleration at observe_x_m",
        ),
        (
            "rail_accel_obs_R_m_s2",
            "Acceleration",
            "right rail acceleration at observe_x_m",
        ),
        (
            "pad_force_obs_L_n",
            "Force",
            "left railpad force at observe_sleeper",
        ),
        (
            "ballast_force_obs_L_n",
            "Force",
            "left ballast force at observe_sleeper",
        ),
    ]
    .into_iter()
    .enumerate()
    {
        t.output(name, ty, doc, k, |m, k| m.obs[k]);
    }
    t
}
