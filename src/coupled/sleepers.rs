//! Railpads, sleepers and ballast: the pad forces and the sleepers' bounce and roll accelerations
//! (eq. 3.39–3.46), compiled per law pair, in passes over all supports.
use crate::coupled::residual::pad_in_series_slice;
use crate::track::laws::SupportLaw;

/// Sleeper constants for the pad/ballast loop.
pub(super) struct Sleepers {
    /// Half distance between the railpads L_s (m).
    pub(super) half_gauge_m: f64,
    pub(super) inv_mass: f64,
    /// L_s / J_s.
    pub(super) half_gauge_over_inertia: f64,
    /// Residual compliance of the truncated rail modes under a pad (m/N), in series with the pad.
    pub(super) residual_m_n: f64,
}

/// What the pad/ballast loop reads: rail deflection and rate at the pads, sleeper bounce and roll.
pub(super) struct SleeperState<'a> {
    pub(super) rail: [&'a [f64]; 2],
    pub(super) rail_rate: [&'a [f64]; 2],
    pub(super) bounce: &'a [f64],
    pub(super) roll: &'a [f64],
    pub(super) bounce_rate: &'a [f64],
    pub(super) roll_rate: &'a [f64],
}

/// Work buffers of the sleeper loop, each over both rails' supports: lanes `0..n` the left seats and
/// pads, `n..2n` the right ones.
#[derive(Debug, Clone)]
pub(super) struct SleeperWork {
    seat: Vec<f64>,
    seat_rate: Vec<f64>,
    pad: Vec<f64>,
    pad_rate: Vec<f64>,
    pad_force: Vec<f64>,
    ballast_force: Vec<f64>,
    /// For the Newton steps of the series pads.
    newton: [Vec<f64>; 3],
}

impl SleeperWork {
    pub(super) fn new(sleepers: usize) -> Self {
        let v = || vec![0.0; 2 * sleepers];
        Self {
            seat: v(),
            seat_rate: v(),
            pad: v(),
            pad_rate: v(),
            pad_force: v(),
            ballast_force: v(),
            newton: [v(), v(), v()],
        }
    }
}

impl Sleepers {
    /// Pad forces per rail and sleeper bounce/roll accelerations (eq. 3.39, 3.46), for one law pair:
    /// monomorphised, branch-free, so it runs on SIMD lanes.
    ///
    /// In passes over all 2n supports (seats and pads, the pad law, the ballast law, the sleepers'
    /// equations), not one pass per sleeper: the exponential of the pad law is a chain of dependent
    /// FMAs (13 with Horner's polynomial, when this was measured), and in one pass per sleeper the
    /// compiled AVX2 loop ran one 4-lane vector at a time, waiting on that chain (26 % of a thesis step and 41 % of a recommended one on an AVX2
    /// CPU). A pass over the pad law alone runs several chains side by side.
    #[inline(always)]
    pub(super) fn forces<P: SupportLaw, B: SupportLaw>(
        &self,
        pad: P,
        ballast: B,
        s: &SleeperState,
        w: &mut SleeperWork,
        (f_l, f_r, a_bounce, a_roll): (&mut [f64], &mut [f64], &mut [f64], &mut [f64]),
    ) {
        let n = s.bounce.len();
        let ls = self.half_gauge_m;
        let (seat, seat_rate) = (&mut w.seat[..2 * n], &mut w.seat_rate[..2 * n]);
        let (pad_z, pad_rate) = (&mut w.pad[..2 * n], &mut w.pad_rate[..2 * n]);
        for (rail, side) in [(0, -1.0), (1, 1.0)] {
            let lanes = rail * n..(rail + 1) * n;
            let (seat, seat_rate) = (&mut seat[lanes.clone()], &mut seat_rate[lanes.clone()]);
            let (pad_z, pad_rate) = (&mut pad_z[lanes.clone()], &mut pad_rate[lanes]);
            let sl = side * ls;
            // Every input cut to n, so the loop runs without bounds checks.
            let (zs, ph, zsd, phd) = (
                &s.bounce[..n],
                &s.roll[..n],
                &s.bounce_rate[..n],
                &s.roll_rate[..n],
            );
            let (z, zd) = (&s.rail[rail][..n], &s.rail_rate[rail][..n]);
            for i in 0..n {
                let (st, st_rate) = (zs[i] + sl * ph[i], zsd[i] + sl * phd[i]);
                (seat[i], seat_rate[i]) = (st, st_rate);
                (pad_z[i], pad_rate[i]) = (z[i] - st, zd[i] - st_rate);
            }
        }
        let f = &mut w.pad_force[..2 * n];
        if self.residual_m_n > 0.0 {
            let [k, z, g] = &mut w.newton;
            let work = [&mut k[..2 * n], &mut z[..2 * n], &mut g[..2 * n]];
            pad_in_series_slice(&pad, pad_z, pad_rate, self.residual_m_n, f, work);
        } else {
            // The stiffness into a work buffer: the pad law's SIMD form computes it anyway.
            pad.force_and_stiffness_slice(pad_z, pad_rate, f, &mut w.newton[0][..2 * n]);
        }
        let b = &mut w.ballast_force[..2 * n];
        ballast.force_slice(seat, seat_rate, b);
        let (fl, fr) = f.split_at(n);
        let (bl, br) = b.split_at(n);
        let (f_l, f_r) = (&mut f_l[..n], &mut f_r[..n]);
        let (a_bounce, a_roll) = (&mut a_bounce[..n], &mut a_roll[..n]);
        f_l.copy_from_slice(fl);
        f_r.copy_from_slice(fr);
        for i in 0..n {
            a_bounce[i] = (fl[i] + fr[i] - bl[i] - br[i]) * self.inv_mass; // eq. 3.39
            a_roll[i] = (fr[i] - fl[i] + bl[i] - br[i]) * self.half_gauge_over_inertia;
            // eq. 3.46
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::laws::Support;
    use crate::track::{ForceLaw, Law, TrackParams};

    /// The passes over all supports against the laws evaluated one support at a time (the scalar
    /// [`SupportLaw::force`] and [`pad_in_series`]), bitwise, for several sleeper counts, with and
    /// without the series pads.
    #[test]
    fn passes_match_one_support_at_a_time() {
        use crate::coupled::residual::pad_in_series;
        let t = TrackParams::thesis_4_1();
        let pad = Support::pad(&t, Law::Nonlinear, ForceLaw::Tangent);
        let ballast = Support::ballast(&t, Law::Nonlinear, ForceLaw::Tangent);
        for residual_m_n in [0.0, 2e-11] {
            let sl = Sleepers {
                half_gauge_m: t.half_pad_gauge_m,
                inv_mass: 1.0 / t.sleeper_mass_kg,
                half_gauge_over_inertia: t.half_pad_gauge_m / t.sleeper_roll_inertia_kg_m2,
                residual_m_n,
            };
            for n in [1, 5, 16, 17, 40, 100] {
                let v = |c: f64| -> Vec<f64> {
                    (0..n).map(|i| c * (1.0 + (i as f64 * 0.7).sin())).collect()
                };
                let (zl, zr, zld, zrd) = (v(4e-4), v(3e-4), v(0.02), v(-0.01));
                let (zs, ph, zsd, phd) = (v(1e-4), v(2e-5), v(0.01), v(0.003));
                let s = SleeperState {
                    rail: [&zl, &zr],
                    rail_rate: [&zld, &zrd],
                    bounce: &zs,
                    roll: &ph,
                    bounce_rate: &zsd,
                    roll_rate: &phd,
                };
                let mut out = [(); 4].map(|_| vec![f64::NAN; n]);
                let [fl, fr, ab, ar] = &mut out;
                let mut work = SleeperWork::new(n + 3); // longer than needed, as in a model
                sl.forces(pad, ballast, &s, &mut work, (fl, fr, ab, ar));
                let ls = t.half_pad_gauge_m;
                for i in 0..n {
                    let (seat_l, seat_r) = (zs[i] - ls * ph[i], zs[i] + ls * ph[i]);
                    let (seat_ld, seat_rd) = (zsd[i] - ls * phd[i], zsd[i] + ls * phd[i]);
                    let law = |z: f64, zd: f64| {
                        if residual_m_n > 0.0 {
                            pad_in_series(&pad, z, zd, residual_m_n)
                        } else {
                            pad.force(z, zd)
                        }
                    };
                    let el = law(zl[i] - seat_l, zld[i] - seat_ld);
                    let er = law(zr[i] - seat_r, zrd[i] - seat_rd);
                    let (bl, br) = (
                        ballast.force(seat_l, seat_ld),
                        ballast.force(seat_r, seat_rd),
                    );
                    let expect = [
                        el,
                        er,
                        (el + er - bl - br) * sl.inv_mass,
                        (er - el + bl - br) * sl.half_gauge_over_inertia,
                    ];
                    assert_eq!(
                        out.each_ref().map(|o| o[i].to_bits()),
                        expect.map(f64::to_bits),
                        "sleeper {i} of {n}, residual {residual_m_n:e}"
                    );
                }
            }
        }
    }
}
