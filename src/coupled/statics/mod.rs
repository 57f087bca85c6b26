//! Static equilibrium of the coupled model under the scaled vehicle weight, and the consistent initial
//! velocities of the quasi-static moving solution (so a run starts without a start-up transient).
//!
//! The rails enter through their static flexibility at the railpads and the wheels,
//! `G(a,b) = Σ_k sin α_k x_a sin α_k x_b · 2/(ρAL) / a_eff,k`, built from the same truncated modes as the
//! dynamic model, so the static state is an exact equilibrium of the dynamic equations. The unknowns are
//! the vehicle coordinates, the sleeper bounce/roll, the pad forces and the contact forces: their number
//! does not grow with the mode count.
mod condensed;
mod problem;

use crate::coupled::contact::hertz_overlap;
use crate::coupled::model::Model;
use crate::error::Result;
use crate::vehicle::{NDOF, NWHEELS};
use problem::Problem;

/// A static state: positions of every coordinate (`npos` long) and how well it balances.
#[derive(Debug, Clone)]
pub struct StaticState {
    pub positions: Vec<f64>,
    /// Largest out-of-balance force of the dynamic equations at this state (N or N m).
    pub residual_n: f64,
    pub iterations: usize,
}

/// Initial state: static positions and the velocities of the quasi-static moving solution.
#[derive(Debug, Clone)]
pub struct InitialState {
    pub y: Vec<f64>,
    pub static_residual_n: f64,
    pub newton_iterations: usize,
}

/// Largest out-of-balance generalised force of the dynamic equations at rest in positions `x` (N).
pub fn dynamic_residual(model: &mut Model, t_s: f64, x: &[f64]) -> f64 {
    let l = model.layout;
    let np = l.npos();
    let mut y = vec![0.0; 2 * np];
    y[..np].copy_from_slice(x);
    let mut dy = vec![0.0; 2 * np];
    model.rhs(t_s, &y, &mut dy);
    let acc = &dy[np..];
    let vm = model.cfg.vehicle.mass_diagonal();
    let tp = &model.cfg.track;
    let modal_mass = 0.5 * tp.rail_mass_kg_m * tp.length_m;
    let mut worst = 0.0_f64;
    for (i, a) in acc.iter().enumerate() {
        let mass = if i < NDOF {
            vm[i]
        } else if i < l.p(0) {
            modal_mass
        } else if i < l.zs() {
            0.5 * tp.rail_density_kg_m3() * tp.rail_second_moment_m4 * tp.length_m
        } else if i < l.phis() {
            tp.sleeper_mass_kg
        } else {
            tp.sleeper_roll_inertia_kg_m2
        };
        worst = worst.max((a * mass).abs());
    }
    worst
}

/// Static equilibrium at time `t_s` (wheel positions and flats at that instant). Newton starts from the
/// solution with every law linearised (a linear solve), which keeps all wheels in contact on the way.
pub fn solve_static(model: &mut Model, t_s: f64) -> Result<StaticState> {
    let prob = Problem::new(model, t_s, None);
    let (u, iterations) = equilibrium(&prob)?;
    let positions = prob.positions(&u, None);
    let residual_n = dynamic_residual(model, t_s, &positions);
    Ok(StaticState {
        positions,
        residual_n,
        iterations,
    })
}

fn equilibrium(prob: &Problem) -> Result<(Vec<f64>, usize)> {
    let (u, it0) = prob.newton(vec![0.0; prob.len()], true)?;
    let (u, it1) = prob.newton(u, false)?;
    Ok((u, it0 + it1))
}

/// The initial state at t = 0: static positions, and velocities `∂x_static/∂t` of the quasi-static
/// solution moving with the vehicle (the tangent of the static solution, so one extra linear solve).
pub fn initial_state(model: &mut Model) -> Result<InitialState> {
    let (positions, velocities, newton_iterations) = {
        let prob = Problem::new(model, 0.0, None);
        let (u, iterations) = equilibrium(&prob)?;
        let du = prob.rate(&u)?;
        (
            prob.positions(&u, None),
            prob.positions(&u, Some(&du)),
            iterations,
        )
    };
    let static_residual_n = dynamic_residual(model, 0.0, &positions);
    let mut y = positions;
    y.extend(velocities);
    Ok(InitialState {
        y,
        static_residual_n,
        newton_iterations,
    })
}

/// The track alone at t = 0 under prescribed static wheel loads (N, 0 for a wheel that is not there)
/// at the model's wheelset positions, moving at the model's speed.
#[derive(Debug, Clone)]
pub struct TrackStatic {
    /// Full state (the vehicle block zero): track positions and quasi-static velocities.
    pub initial: InitialState,
    /// Contact-point displacement each wheel must have at rest (m): rail deflection under it (with the
    /// residual compliance of the truncated modes, if used) plus the Hertz overlap of its load (eq. 3.47
    /// inverted).
    pub z_m: [f64; NWHEELS],
    /// Its quasi-static rate while rolling (m/s): the rate of the rail deflection under the moving
    /// wheel.
    pub zdot_m_s: [f64; NWHEELS],
}

/// Static state of the track alone under the wheel loads `loads_n` (N): the track unit's initial
/// state, and the contact-point displacement each wheel must send to start without a transient.
pub fn track_initial_state(model: &mut Model, loads_n: [f64; NWHEELS]) -> Result<TrackStatic> {
    let (x, v, newton_iterations) = {
        let prob = Problem::new(model, 0.0, Some(loads_n));
        let (u, iterations) = equilibrium(&prob)?;
        let du = prob.rate(&u)?;
        (
            prob.positions(&u, None),
            prob.positions(&u, Some(&du)),
            iterations,
        )
    };
    let k = model.layout.modes;
    let d = 1e-6; // m, for the slope of the deflection line under the wheel
    let mut shape = [vec![0.0; k], vec![0.0; k], vec![0.0; k]];
    let mut z_m = [0.0; NWHEELS];
    let mut zdot_m_s = [0.0; NWHEELS];
    for i in 0..NWHEELS {
        let xw = model.wheelset_x(i / 2, 0.0);
        for (s, dx) in shape.iter_mut().zip([0.0, d, -d]) {
            model.fill_shape(xw + dx, s);
        }
        let dot = |s: &[f64], y: &[f64]| -> f64 {
            s.iter()
                .zip(model.rail_q(y, i % 2))
                .map(|(a, b)| a * b)
                .sum()
        };
        // Rail under the wheel: the retained modes plus the static correction of the truncated ones,
        // in series with the Hertz overlap of the load (the contact of `Model::rhs`).
        z_m[i] = dot(&shape[0], &x)
            + model.residual_compliance_m_n() * loads_n[i]
            + hertz_overlap(model.cfg.hertz_n_m15, loads_n[i]);
        let slope = (dot(&shape[1], &x) - dot(&shape[2], &x)) / (2.0 * d);
        zdot_m_s[i] = dot(&shape[0], &v) + model.cfg.speed_m_s * slope;
    }
    let mut y = x;
    y.extend(v);
    Ok(TrackStatic {
        initial: InitialState {
            y,
            static_residual_n: 0.0,
            newton_iterations,
        },
        z_m,
        zdot_m_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::reference::small_model;

    #[test]
    fn static_contact_forces_carry_the_weight() {
        let mut m = small_model(24);
        let st = solve_static(&mut m, 0.0).unwrap();
        let mut y = st.positions.clone();
        y.extend(vec![0.0; st.positions.len()]);
        let mut dy = vec![0.0; y.len()];
        m.rhs(0.0, &y, &mut dy);
        let total: f64 = m.iface.contact_force_n.iter().sum();
        let weight = 8.0 * m.cfg.static_wheel_load_n;
        assert!(
            (total / weight - 1.0).abs() < 1e-9,
            "sum of contact forces {total} vs weight {weight}"
        );
        assert!(
            st.residual_n < 1e-6 * weight,
            "dynamic residual {} N",
            st.residual_n
        );
    }
}

#[cfg(test)]
mod rate_tests {
    use super::*;
    use crate::input::reference::small_model;

    /// The tangent velocities equal the central difference of two full static solutions (±1 mm), to
    /// the difference's own O(h²) error.
    #[test]
    fn tangent_velocities_match_the_difference_of_static_solutions() {
        let mut m = small_model(60);
        let init = initial_state(&mut m).unwrap();
        let h = 1e-3 / m.cfg.speed_m_s;
        let plus = solve_static(&mut m, h).unwrap();
        let minus = solve_static(&mut m, -h).unwrap();
        let np = plus.positions.len();
        let scale = (0..np)
            .map(|i| ((plus.positions[i] - minus.positions[i]) / (2.0 * h)).abs())
            .fold(0.0, f64::max);
        for i in 0..np {
            let fd = (plus.positions[i] - minus.positions[i]) / (2.0 * h);
            assert!(
                (init.y[np + i] - fd).abs() < 1e-4 * scale,
                "coordinate {i}: tangent {} vs difference {fd}",
                init.y[np + i]
            );
        }
    }
}

#[cfg(test)]
mod jacobian_tests {
    use super::condensed::Condensed;
    use super::*;
    use crate::input::reference::small_model;
    use nalgebra::DVector;

    /// The assembled tangent against central differences of the residual, and the condensed solve
    /// against a dense LU of the full matrix, at a loaded state.
    #[test]
    fn tangent_and_condensed_solve_match_the_dense_forms() {
        let m = small_model(60);
        let prob = Problem::new(&m, 0.0, None);
        let (u, _) = equilibrium(&prob).unwrap();
        let len = prob.len();
        for linear in [true, false] {
            let jac = prob.jacobian(&u, linear);
            let (mut rp, mut rm) = (vec![0.0; len], vec![0.0; len]);
            let mut w = u.clone();
            for j in 0..len {
                let h = if j < NDOF + 2 * prob.n { 1e-9 } else { 1e-3 };
                w[j] = u[j] + h;
                prob.residual(&w, linear, &mut rp);
                w[j] = u[j] - h;
                prob.residual(&w, linear, &mut rm);
                w[j] = u[j];
                let col: Vec<f64> = (0..len).map(|i| (rp[i] - rm[i]) / (2.0 * h)).collect();
                let scale = col.iter().fold(1e-3, |a: f64, b| a.max(b.abs()));
                for i in 0..len {
                    assert!(
                        (jac[(i, j)] - col[i]).abs() < 1e-5 * scale,
                        "linear {linear}, d r{i} / d u{j}: {} vs {}",
                        jac[(i, j)],
                        col[i]
                    );
                }
            }
            let r: Vec<f64> = (0..len).map(|i| ((i * 37) % 11) as f64 - 5.0).collect();
            let x = Condensed::new(prob.n, &jac).solve(&r).unwrap();
            let dense = jac
                .clone()
                .lu()
                .solve(&DVector::from_vec(r.clone()))
                .unwrap();
            let scale = dense.iter().fold(0.0, |a: f64, b| a.max(b.abs()));
            for i in 0..len {
                assert!(
                    (x[i] - dense[i]).abs() < 1e-9 * scale,
                    "solve {i}: {} vs {}",
                    x[i],
                    dense[i]
                );
            }
        }
    }

    /// The track alone under the coupled state's contact forces is the coupled state's track, and the
    /// contact-point displacement and rate it asks for are the vehicle's: with and without the static
    /// correction of the truncated modes.
    #[test]
    fn track_alone_under_the_static_loads_reproduces_the_coupled_state() {
        for residual in [false, true] {
            let mut cfg = crate::input::reference::sun_dhanasekar_config(24);
            cfg.residual_flexibility = residual;
            track_alone_matches_coupled(Model::new(cfg));
        }
    }

    fn track_alone_matches_coupled(mut m: Model) {
        let full = initial_state(&mut m).unwrap();
        let mut dy = vec![0.0; full.y.len()];
        m.rhs(0.0, &full.y, &mut dy);
        let loads = m.iface.contact_force_n;
        let (z, zd) = crate::coupled::cosim::contact_point(&m, &full.y, 0.0);
        let trk = track_initial_state(&mut m, loads).unwrap();
        let np = m.layout.npos();
        for (lo, hi) in [(NDOF, np), (np + NDOF, 2 * np)] {
            let scale = full.y[lo..hi].iter().fold(0.0_f64, |a, b| a.max(b.abs()));
            for i in lo..hi {
                assert!(
                    (trk.initial.y[i] - full.y[i]).abs() < 1e-7 * scale,
                    "coordinate {i}: {} vs {}",
                    trk.initial.y[i],
                    full.y[i]
                );
            }
        }
        let zd_scale = zd.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
        for i in 0..NWHEELS {
            assert!(
                (trk.z_m[i] - z[i]).abs() < 1e-9 * z[i].abs(),
                "wheel {i}: {} vs {}",
                trk.z_m[i],
                z[i]
            );
            assert!(
                (trk.zdot_m_s[i] - zd[i]).abs() < 1e-3 * zd_scale,
                "wheel {i}: {} vs {} m/s",
                trk.zdot_m_s[i],
                zd[i]
            );
        }
    }
}
