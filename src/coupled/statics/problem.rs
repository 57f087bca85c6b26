//! The static problem: unknowns (vehicle coordinates, sleeper bounce/roll, pad and contact forces),
//! its residual and exact tangent, the Newton iteration and the quasi-static rate.
use super::condensed::Condensed;
use crate::coupled::contact::{hertz_force, hertz_overlap, linearised_stiffness};
use crate::coupled::model::Model;
use crate::error::{Error, Result};
use crate::track::laws::SupportLaw;
use crate::vehicle::{self, dof, NDOF, NWHEELS};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

pub(super) struct Problem<'a> {
    model: &'a Model,
    pub(super) n: usize,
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
    pub(super) fn new(model: &'a Model, t_s: f64, loads: Option<[f64; NWHEELS]>) -> Self {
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

    pub(super) fn len(&self) -> usize {
        NDOF + 4 * self.n + NWHEELS
    }

    /// Static pad force at compression `z_m` (N), or its tangent at rest (`linear`).
    pub(super) fn pad_law(&self, z_m: f64, linear: bool) -> f64 {
        let (pad, _) = self.model.supports();
        if linear {
            pad.stiffness(0.0) * z_m
        } else {
            pad.elastic_force(z_m)
        }
    }

    /// Rail point forces of `rail` (pads then wheelsets, downwards positive) from the unknowns.
    pub(super) fn rail_forces(&self, u: &[f64], rail: usize) -> Vec<f64> {
        let n = self.n;
        let fp = &u[NDOF + 2 * n + rail * n..NDOF + 2 * n + (rail + 1) * n];
        let pc = &u[NDOF + 4 * n..];
        fp.iter()
            .map(|f| -f)
            .chain((0..4).map(|w| pc[2 * w + rail]))
            .collect()
    }

    /// Out-of-balance forces; `linear` replaces every law by its tangent at the unloaded/static state.
    pub(super) fn residual(&self, u: &[f64], linear: bool, r: &mut [f64]) {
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
    pub(super) fn jacobian(&self, u: &[f64], linear: bool) -> DMatrix<f64> {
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

    pub(super) fn newton(&self, mut u: Vec<f64>, linear: bool) -> Result<(Vec<f64>, usize)> {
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
    pub(super) fn rate(&self, u: &[f64]) -> Result<Vec<f64>> {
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
    pub(super) fn positions(&self, u: &[f64], du: Option<&[f64]>) -> Vec<f64> {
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
