//! Static equilibrium of the coupled model under the scaled vehicle weight, and the consistent initial
//! velocities of the quasi-static moving solution (so a run starts without a start-up transient).
//!
//! The rails enter through their static flexibility at the railpads and the wheels,
//! `G(a,b) = Σ_k sin α_k x_a sin α_k x_b · 2/(ρAL) / a_eff,k`, built from the same truncated modes as the
//! dynamic model, so the static state is an exact equilibrium of the dynamic equations. The unknowns are
//! the vehicle coordinates, the sleeper bounce/roll, the pad forces and the contact forces: their number
//! does not grow with the mode count.
use crate::coupled::contact::{hertz_force, hertz_overlap, linearised_stiffness};
use crate::coupled::model::Model;
use crate::error::{Error, Result};
use crate::track::laws::SupportLaw;
use crate::vehicle::{self, dof, NDOF, NWHEELS};
use nalgebra::{DMatrix, DVector};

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

struct Problem<'a> {
    model: &'a Model,
    n: usize,
    g: DMatrix<f64>,
    irr: [f64; NWHEELS],
    wheel_x: [f64; 4],
    kh: f64,
    d0: f64,
    /// Prescribed contact forces (N): the track alone under given wheel loads, the vehicle coordinates
    /// held at zero.
    loads: Option<[f64; NWHEELS]>,
}

impl<'a> Problem<'a> {
    fn new(model: &'a Model, t_s: f64, loads: Option<[f64; NWHEELS]>) -> Self {
        let tp = &model.cfg.track;
        let n = tp.sleepers;
        let k = model.layout.modes;
        let pts: Vec<f64> = (0..n)
            .map(|i| tp.sleeper_position_m(i))
            .chain((0..4).map(|w| model.wheelset_x(w, t_s)))
            .collect();
        let np = pts.len();
        let (a_eff, scale) = model.static_modal_stiffness();
        let mut shapes = DMatrix::zeros(k, np);
        let mut col = vec![0.0; k];
        for (a, &xa) in pts.iter().enumerate() {
            model.fill_shape(xa, &mut col);
            for m in 0..k {
                shapes[(m, a)] = col[m];
            }
        }
        let mut weighted = shapes.clone();
        for m in 0..k {
            weighted.row_mut(m).scale_mut(scale / a_eff[m]);
        }
        let g = shapes.transpose() * weighted;
        let p0 = model.cfg.static_wheel_load_n;
        let c_h = model.cfg.hertz_n_m15;
        Self {
            model,
            n,
            g,
            irr: std::array::from_fn(|i| model.irregularity(i, t_s)),
            wheel_x: std::array::from_fn(|w| model.wheelset_x(w, t_s)),
            kh: linearised_stiffness(c_h, p0),
            d0: hertz_overlap(c_h, p0),
            loads,
        }
    }

    fn len(&self) -> usize {
        NDOF + 4 * self.n + NWHEELS
    }

    /// Rail point forces of `rail` (pads then wheelsets, downwards positive) from the unknowns.
    fn rail_forces(&self, u: &[f64], rail: usize) -> Vec<f64> {
        let n = self.n;
        let fp = &u[NDOF + 2 * n + rail * n..NDOF + 2 * n + (rail + 1) * n];
        let pc = &u[NDOF + 4 * n..];
        fp.iter()
            .map(|f| -f)
            .chain((0..4).map(|w| pc[2 * w + rail]))
            .collect()
    }

    /// Out-of-balance forces; `linear` replaces every law by its tangent at the unloaded/static state.
    fn residual(&self, u: &[f64], linear: bool, r: &mut [f64]) {
        let m = self.model;
        let n = self.n;
        let (pad, ballast) = m.supports();
        let ls = m.cfg.track.half_pad_gauge_m;
        let lp = m.cfg.vehicle.half_primary_gauge_m;
        let c_h = m.cfg.hertz_n_m15;
        let p0 = m.cfg.static_wheel_load_n;
        let pad_f = |z: f64| {
            if linear {
                pad.stiffness(0.0) * z
            } else {
                pad.elastic_force(z)
            }
        };
        let bal_f = |z: f64| {
            if linear {
                ballast.stiffness(0.0) * z
            } else {
                ballast.elastic_force(z)
            }
        };
        let xv = &u[..NDOF];
        let (zs, ph) = (&u[NDOF..NDOF + n], &u[NDOF + n..NDOF + 2 * n]);
        let fpad = [
            &u[NDOF + 2 * n..NDOF + 3 * n],
            &u[NDOF + 3 * n..NDOF + 4 * n],
        ];
        let pc = &u[NDOF + 4 * n..];
        if let Some(loads) = self.loads {
            for row in 0..NDOF {
                r[row] = xv[row] * p0;
            }
            for i in 0..NWHEELS {
                r[NDOF + 4 * n + i] = pc[i] - loads[i];
            }
        }
        // Vehicle.
        let kv = m.vehicle_stiffness();
        for row in (0..NDOF).filter(|_| self.loads.is_none()) {
            r[row] = m.gravity()[row] - (0..NDOF).map(|c| kv[row][c] * xv[c]).sum::<f64>();
        }
        for i in (0..NWHEELS).filter(|_| self.loads.is_none()) {
            r[dof::zw(i / 2)] -= pc[i];
            r[dof::phi_w(i / 2)] -= vehicle::side_sign(i) * lp * pc[i];
        }
        let zrail = [
            &self.g * DVector::from_vec(self.rail_forces(u, 0)),
            &self.g * DVector::from_vec(self.rail_forces(u, 1)),
        ];
        for i in 0..n {
            let seat = [zs[i] - ls * ph[i], zs[i] + ls * ph[i]];
            let b = [bal_f(seat[0]), bal_f(seat[1])];
            r[NDOF + i] = fpad[0][i] + fpad[1][i] - b[0] - b[1];
            r[NDOF + n + i] = fpad[1][i] - fpad[0][i] + b[0] - b[1];
            for rail in 0..2 {
                r[NDOF + 2 * n + rail * n + i] = fpad[rail][i] - pad_f(zrail[rail][i] - seat[rail]);
            }
        }
        if self.loads.is_some() {
            return;
        }
        for i in 0..NWHEELS {
            let zw = xv[dof::zw(i / 2)] + vehicle::side_sign(i) * lp * xv[dof::phi_w(i / 2)];
            let overlap = zw - zrail[i % 2][n + i / 2] - self.irr[i];
            let p = if linear {
                p0 + self.kh * (overlap - self.d0)
            } else {
                hertz_force(c_h, overlap)
            };
            r[NDOF + 4 * n + i] = pc[i] - p;
        }
    }

    fn newton(&self, mut u: Vec<f64>, linear: bool) -> Result<(Vec<f64>, usize)> {
        let len = self.len();
        let mut r = vec![0.0; len];
        let mut rp = vec![0.0; len];
        let mut rm = vec![0.0; len];
        let tol = 1e-9 * self.model.cfg.static_wheel_load_n;
        let norm = |v: &[f64]| v.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
        self.residual(&u, linear, &mut r);
        for it in 0..60 {
            let rn = norm(&r);
            if rn < tol {
                return Ok((u, it));
            }
            let mut jac = DMatrix::zeros(len, len);
            for j in 0..len {
                let h = if j < NDOF + 2 * self.n { 1e-9 } else { 1e-3 };
                let keep = u[j];
                u[j] = keep + h;
                self.residual(&u, linear, &mut rp);
                u[j] = keep - h;
                self.residual(&u, linear, &mut rm);
                u[j] = keep;
                for i in 0..len {
                    jac[(i, j)] = (rp[i] - rm[i]) / (2.0 * h);
                }
            }
            let Some(du) = jac.lu().solve(&DVector::from_column_slice(&r)) else {
                return Err(Error::StaticNotConverged {
                    iterations: it,
                    residual_n: rn,
                });
            };
            let mut lambda = 1.0;
            loop {
                let trial: Vec<f64> = u
                    .iter()
                    .zip(du.iter())
                    .map(|(a, d)| a - lambda * d)
                    .collect();
                self.residual(&trial, linear, &mut rp);
                if norm(&rp) < rn || lambda < 1e-4 {
                    u = trial;
                    std::mem::swap(&mut r, &mut rp);
                    break;
                }
                lambda *= 0.5;
            }
        }
        Err(Error::StaticNotConverged {
            iterations: 60,
            residual_n: norm(&r),
        })
    }

    /// Positions of every model coordinate from the solved unknowns.
    fn positions(&self, u: &[f64]) -> Vec<f64> {
        let m = self.model;
        let l = m.layout;
        let n = self.n;
        let k = l.modes;
        let (a_eff, scale) = m.static_modal_stiffness();
        let mut x = vec![0.0; l.npos()];
        x[..NDOF].copy_from_slice(&u[..NDOF]);
        x[l.zs()..l.zs() + n].copy_from_slice(&u[NDOF..NDOF + n]);
        x[l.phis()..l.phis() + n].copy_from_slice(&u[NDOF + n..NDOF + 2 * n]);
        let tp = &m.cfg.track;
        let pts: Vec<f64> = (0..n).map(|i| tp.sleeper_position_m(i)).collect();
        let mut col = vec![0.0; k];
        for rail in 0..2 {
            let f = self.rail_forces(u, rail);
            let mut q = vec![0.0; k];
            for (a, fa) in f.iter().enumerate() {
                let xa = if a < n { pts[a] } else { self.wheel_x[a - n] };
                m.fill_shape(xa, &mut col);
                for mm in 0..k {
                    q[mm] += col[mm] * fa;
                }
            }
            for mm in 0..k {
                let qk = q[mm] * scale / a_eff[mm];
                x[l.q(rail) + mm] = qk;
                if mm < l.rot {
                    x[l.p(rail) + mm] = m.static_rotation_ratio(mm) * qk;
                }
            }
        }
        x
    }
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
    solve(model, t_s, None)
}

fn solve(model: &mut Model, t_s: f64, loads: Option<[f64; NWHEELS]>) -> Result<StaticState> {
    let (positions, iterations) = {
        let prob = Problem::new(model, t_s, loads);
        let (u, it0) = prob.newton(vec![0.0; prob.len()], true)?;
        let (u, it1) = prob.newton(u, false)?;
        (prob.positions(&u), it0 + it1)
    };
    let residual_n = if loads.is_some() {
        0.0 // the vehicle block is not in equilibrium: it is not part of the track unit
    } else {
        dynamic_residual(model, t_s, &positions)
    };
    Ok(StaticState {
        positions,
        residual_n,
        iterations,
    })
}

/// Positions and quasi-static velocities `v · ∂x/∂s` (central difference over ±1 mm of travel) from a
/// static solve at t = 0 and ±1 mm.
/// Also returns the travel time h and the positions at ±h.
fn moving_state(
    model: &mut Model,
    mut solve_at: impl FnMut(&mut Model, f64) -> Result<StaticState>,
) -> Result<(InitialState, f64, [Vec<f64>; 2])> {
    let st = solve_at(model, 0.0)?;
    let h = 1e-3 / model.cfg.speed_m_s;
    let plus = solve_at(model, h)?;
    let minus = solve_at(model, -h)?;
    let np = st.positions.len();
    let mut y = vec![0.0; 2 * np];
    y[..np].copy_from_slice(&st.positions);
    for i in 0..np {
        y[np + i] = (plus.positions[i] - minus.positions[i]) / (2.0 * h);
    }
    let state = InitialState {
        y,
        static_residual_n: st.residual_n,
        newton_iterations: st.iterations,
    };
    Ok((state, h, [plus.positions, minus.positions]))
}

/// The initial state at t = 0: static positions, and velocities `v · ∂x_static/∂s` of the quasi-static
/// solution moving with the vehicle (central difference over ±1 mm of travel).
pub fn initial_state(model: &mut Model) -> Result<InitialState> {
    Ok(moving_state(model, |m, t| solve(m, t, None))?.0)
}

/// The track alone at t = 0 under prescribed static wheel loads (N, 0 for a wheel that is not there)
/// at the model's wheelset positions, moving at the model's speed.
#[derive(Debug, Clone)]
pub struct TrackStatic {
    /// Full state (the vehicle block zero): track positions and quasi-static velocities.
    pub initial: InitialState,
    /// Contact-point displacement each wheel must have at rest (m): rail deflection under it plus the
    /// Hertz overlap of its load (eq. 3.47 inverted).
    pub z_m: [f64; NWHEELS],
    /// Its quasi-static rate while rolling (m/s).
    pub zdot_m_s: [f64; NWHEELS],
}

/// Static state of the track alone under the wheel loads `loads_n` (N): the track unit's initial state.
pub fn track_initial_state(model: &mut Model, loads_n: [f64; NWHEELS]) -> Result<TrackStatic> {
    let (initial, h, [plus, minus]) = moving_state(model, |m, t| solve(m, t, Some(loads_n)))?;
    let overlap = loads_n.map(|p| hertz_overlap(model.cfg.hertz_n_m15, p));
    let z_m = rail_under_wheels(model, &initial.y, 0.0);
    let (zp, zm) = (
        rail_under_wheels(model, &plus, h),
        rail_under_wheels(model, &minus, -h),
    );
    Ok(TrackStatic {
        initial,
        z_m: std::array::from_fn(|i| z_m[i] + overlap[i]),
        zdot_m_s: std::array::from_fn(|i| (zp[i] - zm[i]) / (2.0 * h)),
    })
}

/// Rail deflection under each wheel (m) for positions `x` with the wheelsets where they are at `t_s`.
fn rail_under_wheels(model: &Model, x: &[f64], t_s: f64) -> [f64; NWHEELS] {
    let k = model.layout.modes;
    let mut shape = vec![0.0; k];
    let mut z = [0.0; NWHEELS];
    for (i, z) in z.iter_mut().enumerate() {
        model.fill_shape(model.wheelset_x(i / 2, t_s), &mut shape);
        *z = shape
            .iter()
            .zip(model.rail_q(x, i % 2))
            .map(|(a, b)| a * b)
            .sum();
    }
    z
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

    /// The track alone under the coupled state's contact forces is the coupled state's track, and the
    /// contact-point displacement it asks for is the vehicle's.
    #[test]
    fn track_alone_under_the_static_loads_reproduces_the_coupled_state() {
        let mut m = small_model(24);
        let full = initial_state(&mut m).unwrap();
        let mut dy = vec![0.0; full.y.len()];
        m.rhs(0.0, &full.y, &mut dy);
        let loads = m.iface.contact_force_n;
        let wheel = m.iface.wheel_m;
        let irr = m.iface.irregularity_m;
        let trk = track_initial_state(&mut m, loads).unwrap();
        let np = m.layout.npos();
        let scale = full.y[NDOF..np].iter().fold(0.0_f64, |a, b| a.max(b.abs()));
        for i in NDOF..np {
            assert!(
                (trk.initial.y[i] - full.y[i]).abs() < 1e-9 * scale,
                "coordinate {i}: {} vs {}",
                trk.initial.y[i],
                full.y[i]
            );
        }
        for i in 0..NWHEELS {
            let z = wheel[i] - irr[i];
            assert!(
                (trk.z_m[i] - z).abs() < 1e-9 * z.abs(),
                "wheel {i}: {} vs {z}",
                trk.z_m[i]
            );
        }
    }
}
