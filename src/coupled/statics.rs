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
use std::f64::consts::PI;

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
    /// `dg[(a, w)] = ∂G(a, w) / ∂x_w`: the flexibility's change as wheelset w moves (1/N).
    dg: DMatrix<f64>,
    irr: [f64; NWHEELS],
    /// Rate of each wheel's irregularity (m/s).
    irr_rate: [f64; NWHEELS],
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
        let mut g = shapes.transpose() * &weighted;
        // The static correction of the truncated modes: a compliance under every wheel and pad.
        for a in 0..np {
            g[(a, a)] += model.residual_compliance_m_n();
        }
        let mut slopes = DMatrix::zeros(k, 4);
        for w in 0..4 {
            let th = PI * pts[n + w] / tp.length_m;
            for m in 0..k {
                let a = (m + 1) as f64 * PI / tp.length_m;
                slopes[(m, w)] = a * ((m + 1) as f64 * th).cos();
            }
        }
        let dg = weighted.transpose() * slopes;
        let h = 1e-6 / model.cfg.speed_m_s;
        let p0 = model.cfg.static_wheel_load_n;
        let c_h = model.cfg.hertz_n_m15;
        Self {
            model,
            n,
            g,
            dg,
            irr: std::array::from_fn(|i| model.irregularity(i, t_s)),
            irr_rate: std::array::from_fn(|i| {
                (model.irregularity(i, t_s + h) - model.irregularity(i, t_s - h)) / (2.0 * h)
            }),
            wheel_x: std::array::from_fn(|w| model.wheelset_x(w, t_s)),
            kh: linearised_stiffness(c_h, p0),
            d0: hertz_overlap(c_h, p0),
            loads,
        }
    }

    fn len(&self) -> usize {
        NDOF + 4 * self.n + NWHEELS
    }

    /// Static pad force at compression `z_m` (N), or its tangent at rest (`linear`).
    fn pad_law(&self, z_m: f64, linear: bool) -> f64 {
        let (pad, _) = self.model.supports();
        if linear {
            pad.stiffness(0.0) * z_m
        } else {
            pad.elastic_force(z_m)
        }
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
        let (_, ballast) = m.supports();
        let ls = m.cfg.track.half_pad_gauge_m;
        let lp = m.cfg.vehicle.half_primary_gauge_m;
        let c_h = m.cfg.hertz_n_m15;
        let p0 = m.cfg.static_wheel_load_n;
        let pad_f = |z: f64| self.pad_law(z, linear);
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
        // Vehicle (held at zero under prescribed loads).
        let kv = m.vehicle_stiffness();
        for row in 0..NDOF {
            r[row] = match self.loads {
                Some(_) => p0 * xv[row],
                None => m.gravity()[row] - (0..NDOF).map(|c| kv[row][c] * xv[c]).sum::<f64>(),
            };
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
        if let Some(loads) = self.loads {
            for i in 0..NWHEELS {
                r[NDOF + 4 * n + i] = pc[i] - loads[i];
            }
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

    /// Tangent of the out-of-balance forces at `u` (exact for the linear parts; each scalar law
    /// differentiated by a central difference of its own).
    fn jacobian(&self, u: &[f64], linear: bool) -> DMatrix<f64> {
        let m = self.model;
        let n = self.n;
        let len = self.len();
        let (_, ballast) = m.supports();
        let ls = m.cfg.track.half_pad_gauge_m;
        let lp = m.cfg.vehicle.half_primary_gauge_m;
        let c_h = m.cfg.hertz_n_m15;
        let slope = |f: &dyn Fn(f64) -> f64, z: f64| {
            let h = 1e-7 * z.abs().max(1e-5);
            (f(z + h) - f(z - h)) / (2.0 * h)
        };
        let pad_k = |z: f64| {
            if linear {
                self.pad_law(1.0, true)
            } else {
                slope(&|z| self.pad_law(z, false), z)
            }
        };
        let bal_k = |z: f64| {
            if linear {
                ballast.stiffness(0.0)
            } else {
                slope(&|z| ballast.elastic_force(z), z)
            }
        };
        let (zs, ph) = (&u[NDOF..NDOF + n], &u[NDOF + n..NDOF + 2 * n]);
        let (izs, iph) = (|i: usize| NDOF + i, |i: usize| NDOF + n + i);
        let ifp = |rail: usize, i: usize| NDOF + 2 * n + rail * n + i;
        let ipc = |i: usize| NDOF + 4 * n + i;
        let mut jac = DMatrix::zeros(len, len);
        // Vehicle.
        let kv = m.vehicle_stiffness();
        for row in 0..NDOF {
            if self.loads.is_some() {
                jac[(row, row)] = m.cfg.static_wheel_load_n;
                continue;
            }
            for c in 0..NDOF {
                jac[(row, c)] = -kv[row][c];
            }
        }
        for i in (0..NWHEELS).filter(|_| self.loads.is_none()) {
            jac[(dof::zw(i / 2), ipc(i))] -= 1.0;
            jac[(dof::phi_w(i / 2), ipc(i))] -= vehicle::side_sign(i) * lp;
        }
        let zrail = [
            &self.g * DVector::from_vec(self.rail_forces(u, 0)),
            &self.g * DVector::from_vec(self.rail_forces(u, 1)),
        ];
        for i in 0..n {
            let seat = [zs[i] - ls * ph[i], zs[i] + ls * ph[i]];
            let b = [bal_k(seat[0]), bal_k(seat[1])];
            // Sleeper bounce and roll.
            let (rb, rr) = (NDOF + i, NDOF + n + i);
            jac[(rb, izs(i))] = -(b[0] + b[1]);
            jac[(rb, iph(i))] = ls * (b[0] - b[1]);
            jac[(rb, ifp(0, i))] = 1.0;
            jac[(rb, ifp(1, i))] = 1.0;
            jac[(rr, izs(i))] = b[0] - b[1];
            jac[(rr, iph(i))] = -ls * (b[0] + b[1]);
            jac[(rr, ifp(0, i))] = -1.0;
            jac[(rr, ifp(1, i))] = 1.0;
            // Pads: r = F − f(z_rail − seat), z_rail = G · (−F_pads, P_wheels).
            for rail in 0..2 {
                let row = ifp(rail, i);
                let k = pad_k(zrail[rail][i] - seat[rail]);
                for j in 0..n {
                    jac[(row, ifp(rail, j))] = k * self.g[(i, j)];
                }
                jac[(row, row)] += 1.0;
                for w in 0..4 {
                    jac[(row, ipc(2 * w + rail))] = -k * self.g[(i, n + w)];
                }
                jac[(row, izs(i))] = k;
                jac[(row, iph(i))] = if rail == 0 { -k } else { k } * ls;
            }
        }
        // Contact: r = P − H(z_wheel − z_rail − irregularity), or P − P_prescribed.
        if self.loads.is_some() {
            for i in 0..NWHEELS {
                jac[(ipc(i), ipc(i))] = 1.0;
            }
            return jac;
        }
        for i in 0..NWHEELS {
            let (w, rail) = (i / 2, i % 2);
            let row = ipc(i);
            let k = if linear {
                self.kh
            } else {
                let xv = &u[..NDOF];
                let zw = xv[dof::zw(w)] + vehicle::side_sign(i) * lp * xv[dof::phi_w(w)];
                let overlap = zw - zrail[rail][n + w] - self.irr[i];
                if overlap > 0.0 {
                    1.5 * c_h * overlap.sqrt()
                } else {
                    0.0
                }
            };
            jac[(row, dof::zw(w))] = -k;
            jac[(row, dof::phi_w(w))] = -k * vehicle::side_sign(i) * lp;
            for j in 0..n {
                jac[(row, ifp(rail, j))] = -k * self.g[(n + w, j)];
            }
            for w2 in 0..4 {
                jac[(row, ipc(2 * w2 + rail))] = k * self.g[(n + w, n + w2)];
            }
            jac[(row, row)] += 1.0;
        }
        jac
    }

    fn newton(&self, mut u: Vec<f64>, linear: bool) -> Result<(Vec<f64>, usize)> {
        let len = self.len();
        let mut r = vec![0.0; len];
        let mut rp = vec![0.0; len];
        let tol = 1e-9 * self.model.cfg.static_wheel_load_n;
        let norm = |v: &[f64]| v.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
        self.residual(&u, linear, &mut r);
        for it in 0..60 {
            let rn = norm(&r);
            if rn < tol {
                return Ok((u, it));
            }
            let Some(du) = Condensed::new(self.n, &self.jacobian(&u, linear)).solve(&r) else {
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

    /// Rate `du/dt` of the solution `u` as the vehicle moves (implicit function theorem,
    /// J du/dt = −∂r/∂t), with ∂r/∂t exact: the wheel columns of G move with the wheels and the flats
    /// roll under them. (A difference of residuals would not do: the free rail's flexibility is large
    /// and cancels against the pads', so its O(h²) error swamps the rate.)
    fn rate(&self, u: &[f64]) -> Result<Vec<f64>> {
        let m = self.model;
        let n = self.n;
        let v = m.cfg.speed_m_s;
        let ls = m.cfg.track.half_pad_gauge_m;
        let lp = m.cfg.vehicle.half_primary_gauge_m;
        let slope = |z: f64| {
            let h = 1e-7 * z.abs().max(1e-5);
            (self.pad_law(z + h, false) - self.pad_law(z - h, false)) / (2.0 * h)
        };
        let pc = &u[NDOF + 4 * n..];
        let mut drdt = vec![0.0; self.len()];
        for rail in 0..2 {
            let f = self.rail_forces(u, rail);
            let z = &self.g * DVector::from_column_slice(&f);
            let load = |w: usize| pc[2 * w + rail];
            for i in 0..n {
                let zs = u[NDOF + i];
                let ph = u[NDOF + n + i];
                let seat = if rail == 0 {
                    zs - ls * ph
                } else {
                    zs + ls * ph
                };
                let dz: f64 = (0..4).map(|w| self.dg[(i, w)] * load(w)).sum::<f64>() * v;
                drdt[NDOF + 2 * n + rail * n + i] = -slope(z[i] - seat) * dz;
            }
            for w in (0..4).filter(|_| self.loads.is_none()) {
                let i = 2 * w + rail;
                let xv = &u[..NDOF];
                let zw = xv[dof::zw(w)] + vehicle::side_sign(i) * lp * xv[dof::phi_w(w)];
                let overlap = zw - z[n + w] - self.irr[i];
                let kh = if overlap > 0.0 {
                    1.5 * m.cfg.hertz_n_m15 * overlap.sqrt()
                } else {
                    0.0
                };
                let pads: f64 = (0..n).map(|j| self.dg[(j, w)] * f[j]).sum();
                let wheels: f64 = (0..4)
                    .map(|w2| (self.dg[(n + w2, w)] + self.dg[(n + w, w2)]) * load(w2))
                    .sum();
                drdt[NDOF + 4 * n + i] = kh * (v * (pads + wheels) + self.irr_rate[i]);
            }
        }
        let du = Condensed::new(n, &self.jacobian(u, false))
            .solve(&drdt)
            .ok_or(Error::StaticNotConverged {
                iterations: 0,
                residual_n: f64::NAN,
            })?;
        Ok(du.iter().map(|d| -d).collect())
    }

    /// Positions of every model coordinate from the solved unknowns `u`, and their rates from the
    /// rates `du` of the unknowns (the modal amplitudes also change as the wheel loads move).
    fn positions(&self, u: &[f64], du: Option<&[f64]>) -> Vec<f64> {
        let m = self.model;
        let l = m.layout;
        let n = self.n;
        let k = l.modes;
        let (a_eff, scale) = m.static_modal_stiffness();
        let uu = du.unwrap_or(u);
        let mut x = vec![0.0; l.npos()];
        x[..NDOF].copy_from_slice(&uu[..NDOF]);
        x[l.zs()..l.zs() + n].copy_from_slice(&uu[NDOF..NDOF + n]);
        x[l.phis()..l.phis() + n].copy_from_slice(&uu[NDOF + n..NDOF + 2 * n]);
        let tp = &m.cfg.track;
        let pts: Vec<f64> = (0..n).map(|i| tp.sleeper_position_m(i)).collect();
        let mut col = vec![0.0; k];
        for rail in 0..2 {
            let f = self.rail_forces(uu, rail);
            let mut q = vec![0.0; k];
            for (a, fa) in f.iter().enumerate() {
                let xa = if a < n { pts[a] } else { self.wheel_x[a - n] };
                m.fill_shape(xa, &mut col);
                for mm in 0..k {
                    q[mm] += col[mm] * fa;
                }
            }
            if du.is_some() {
                // The wheel loads ride along: ∂/∂t sin(α x_w) = v α cos(α x_w).
                let pc = &u[NDOF + 4 * n..];
                for w in 0..4 {
                    let th = PI * self.wheel_x[w] / tp.length_m;
                    let load = m.cfg.speed_m_s * pc[2 * w + rail];
                    for (mm, qm) in q.iter_mut().enumerate() {
                        let a = (mm + 1) as f64 * PI / tp.length_m;
                        *qm += a * ((mm + 1) as f64 * th).cos() * load;
                    }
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

/// The Newton matrix with the sleeper bounce/roll condensed out: they couple only to their own two
/// pads, so a 2×2 elimination per sleeper leaves a dense system in the vehicle coordinates, the pad
/// forces and the contact forces (225 unknowns at 100 sleepers instead of 425).
struct Condensed {
    n: usize,
    /// Per sleeper: inverse of its 2×2 block, its coupling to its pad forces (sleeper rows) and the
    /// pads' coupling to it (pad rows).
    inv: Vec<[[f64; 2]; 2]>,
    to_pads: Vec<[[f64; 2]; 2]>,
    from_pads: Vec<[[f64; 2]; 2]>,
    lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
}

impl Condensed {
    fn new(n: usize, jac: &DMatrix<f64>) -> Self {
        let len = jac.nrows();
        let red = len - 2 * n;
        // Reduced index: vehicle coordinates as they are, pad and contact forces shifted down by 2n.
        let full = |j: usize| if j < NDOF { j } else { j + 2 * n };
        let mut jr = DMatrix::from_fn(red, red, |i, j| jac[(full(i), full(j))]);
        let (s, f) = (
            |i: usize, c: usize| NDOF + c * n + i,
            |i: usize, r: usize| NDOF + 2 * n + r * n + i,
        );
        let mut inv = Vec::with_capacity(n);
        let mut to_pads = Vec::with_capacity(n);
        let mut from_pads = Vec::with_capacity(n);
        for i in 0..n {
            let a: [[f64; 2]; 2] =
                std::array::from_fn(|r| std::array::from_fn(|c| jac[(s(i, r), s(i, c))]));
            let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
            let ai = [
                [a[1][1] / det, -a[0][1] / det],
                [-a[1][0] / det, a[0][0] / det],
            ];
            let c: [[f64; 2]; 2] =
                std::array::from_fn(|r| std::array::from_fn(|k| jac[(s(i, r), f(i, k))]));
            let b: [[f64; 2]; 2] =
                std::array::from_fn(|r| std::array::from_fn(|k| jac[(f(i, r), s(i, k))]));
            let aic = mat2(ai, c);
            let corr = mat2(b, aic);
            for r in 0..2 {
                for k in 0..2 {
                    jr[(f(i, r) - 2 * n, f(i, k) - 2 * n)] -= corr[r][k];
                }
            }
            inv.push(ai);
            to_pads.push(c);
            from_pads.push(b);
        }
        Self {
            n,
            inv,
            to_pads,
            from_pads,
            lu: jr.lu(),
        }
    }

    /// `J⁻¹ r`, or `None` if the matrix is singular.
    fn solve(&self, r: &[f64]) -> Option<Vec<f64>> {
        let n = self.n;
        let len = r.len();
        let (s, f) = (
            |i: usize, c: usize| NDOF + c * n + i,
            |i: usize, k: usize| NDOF + 2 * n + k * n + i,
        );
        let mut rhs = DVector::from_fn(len - 2 * n, |i, _| r[if i < NDOF { i } else { i + 2 * n }]);
        for i in 0..n {
            let rs = [r[s(i, 0)], r[s(i, 1)]];
            let t = [
                self.inv[i][0][0] * rs[0] + self.inv[i][0][1] * rs[1],
                self.inv[i][1][0] * rs[0] + self.inv[i][1][1] * rs[1],
            ];
            for k in 0..2 {
                rhs[f(i, k) - 2 * n] -=
                    self.from_pads[i][k][0] * t[0] + self.from_pads[i][k][1] * t[1];
            }
        }
        let xr = self.lu.solve(&rhs)?;
        let mut x = vec![0.0; len];
        for (i, v) in xr.iter().enumerate() {
            x[if i < NDOF { i } else { i + 2 * n }] = *v;
        }
        for i in 0..n {
            let xf = [x[f(i, 0)], x[f(i, 1)]];
            let c = &self.to_pads[i];
            let rs = [
                r[s(i, 0)] - c[0][0] * xf[0] - c[0][1] * xf[1],
                r[s(i, 1)] - c[1][0] * xf[0] - c[1][1] * xf[1],
            ];
            x[s(i, 0)] = self.inv[i][0][0] * rs[0] + self.inv[i][0][1] * rs[1];
            x[s(i, 1)] = self.inv[i][1][0] * rs[0] + self.inv[i][1][1] * rs[1];
        }
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

fn mat2(a: [[f64; 2]; 2], b: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
    std::array::from_fn(|r| std::array::from_fn(|c| a[r][0] * b[0][c] + a[r][1] * b[1][c]))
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
    use super::*;
    use crate::input::reference::small_model;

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
