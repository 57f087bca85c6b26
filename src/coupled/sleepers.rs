//! Railpads, sleepers and ballast: the pad forces and the sleepers' bounce and roll accelerations
//! (eq. 3.39–3.46), one loop per law pair.
use crate::coupled::residual::pad_in_series;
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

impl Sleepers {
    /// Pad forces per rail and sleeper bounce/roll accelerations (eq. 3.39, 3.46), for one law pair:
    /// monomorphised, branch-free, so it runs on SIMD lanes.
    #[inline(always)]
    pub(super) fn forces<P: SupportLaw, B: SupportLaw>(
        &self,
        pad: P,
        ballast: B,
        s: &SleeperState,
        out: (&mut [f64], &mut [f64], &mut [f64], &mut [f64]),
    ) {
        if self.residual_m_n > 0.0 {
            self.forces_with::<P, B, true>(pad, ballast, s, out)
        } else {
            self.forces_with::<P, B, false>(pad, ballast, s, out)
        }
    }

    /// SERIES: each pad in series with the residual compliance of the truncated modes
    /// ([`crate::coupled::residual::pad_in_series`]).
    ///
    /// The compiled loop runs 16 sleepers per pass (two 8-lane vectors with AVX-512) and leaves the
    /// rest to a scalar loop, where the laws' exponential and square root run one at a time: the last
    /// 4 of the thesis' 100 sleepers cost half as much as the 96 before them. So the loop runs over
    /// whole blocks of 16 and the sleepers after the last one as one more block of 16 overlapping the
    /// one before (the overlap recomputes the same values). The scalar tail was 7 % of a thesis step;
    /// the overlapping block saves 0.35 µs of its 9.6.
    #[inline(always)]
    pub(super) fn forces_with<P: SupportLaw, B: SupportLaw, const SERIES: bool>(
        &self,
        pad: P,
        ballast: B,
        s: &SleeperState,
        (f_l, f_r, a_bounce, a_roll): (&mut [f64], &mut [f64], &mut [f64], &mut [f64]),
    ) {
        const BLOCK: usize = 16;
        let n = s.bounce.len();
        let main = n - n % BLOCK;
        let out = (&mut *f_l, &mut *f_r, &mut *a_bounce, &mut *a_roll);
        self.sleeper_block::<P, B, SERIES>(pad, ballast, s, out, 0, main);
        if main < n {
            // Its length is hidden from the optimiser, which would unroll this call into scalar code.
            let len = std::hint::black_box(BLOCK.min(n));
            let out = (f_l, f_r, a_bounce, a_roll);
            self.sleeper_block::<P, B, SERIES>(pad, ballast, s, out, n - len, len);
        }
    }

    /// Sleepers `first..first + len` of [`Sleepers::forces_with`].
    #[inline(always)]
    pub(super) fn sleeper_block<P: SupportLaw, B: SupportLaw, const SERIES: bool>(
        &self,
        pad: P,
        ballast: B,
        s: &SleeperState,
        (f_l, f_r, a_bounce, a_roll): (&mut [f64], &mut [f64], &mut [f64], &mut [f64]),
        first: usize,
        len: usize,
    ) {
        let r = first..first + len;
        let (f_l, f_r, a_bounce, a_roll) = (
            &mut f_l[r.clone()],
            &mut f_r[r.clone()],
            &mut a_bounce[r.clone()],
            &mut a_roll[r.clone()],
        );
        let (zl, zr, zld, zrd) = (
            &s.rail[0][r.clone()],
            &s.rail[1][r.clone()],
            &s.rail_rate[0][r.clone()],
            &s.rail_rate[1][r.clone()],
        );
        let (zs, ph, zsd, phd) = (
            &s.bounce[r.clone()],
            &s.roll[r.clone()],
            &s.bounce_rate[r.clone()],
            &s.roll_rate[r],
        );
        let ls = self.half_gauge_m;
        for i in 0..len {
            let (seat_l, seat_r) = (zs[i] - ls * ph[i], zs[i] + ls * ph[i]);
            let (seat_ld, seat_rd) = (zsd[i] - ls * phd[i], zsd[i] + ls * phd[i]);
            let (dl, dr) = (zl[i] - seat_l, zr[i] - seat_r);
            let (rl, rr) = (zld[i] - seat_ld, zrd[i] - seat_rd);
            let (fl, fr) = if SERIES {
                let c = self.residual_m_n;
                (
                    pad_in_series(&pad, dl, rl, c),
                    pad_in_series(&pad, dr, rr, c),
                )
            } else {
                (pad.force(dl, rl), pad.force(dr, rr))
            };
            let bl = ballast.force(seat_l, seat_ld);
            let br = ballast.force(seat_r, seat_rd);
            f_l[i] = fl;
            f_r[i] = fr;
            a_bounce[i] = (fl + fr - bl - br) * self.inv_mass; // eq. 3.39
            a_roll[i] = (fr - fl + bl - br) * self.half_gauge_over_inertia; // eq. 3.46
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::laws::Support;
    use crate::track::{ForceLaw, Law, TrackParams};

    /// Every sleeper count (below, at and past the 16-sleeper blocks and their overlapping last block)
    /// against the laws evaluated one sleeper at a time, bitwise, with and without the series pads.
    #[test]
    fn blocks_cover_every_sleeper() {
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
            for n in [1, 5, 15, 16, 17, 31, 32, 33, 100] {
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
                let (mut fl, mut fr, mut ab, mut ar) = (
                    vec![f64::NAN; n],
                    vec![f64::NAN; n],
                    vec![f64::NAN; n],
                    vec![f64::NAN; n],
                );
                sl.forces(pad, ballast, &s, (&mut fl, &mut fr, &mut ab, &mut ar));
                for i in 0..n {
                    let (mut el, mut er, mut eb, mut er2) = ([0.0], [0.0], [0.0], [0.0]);
                    let one = SleeperState {
                        rail: [&zl[i..=i], &zr[i..=i]],
                        rail_rate: [&zld[i..=i], &zrd[i..=i]],
                        bounce: &zs[i..=i],
                        roll: &ph[i..=i],
                        bounce_rate: &zsd[i..=i],
                        roll_rate: &phd[i..=i],
                    };
                    let out = (&mut el[..], &mut er[..], &mut eb[..], &mut er2[..]);
                    sl.forces(pad, ballast, &one, out);
                    assert_eq!(
                        [fl[i], fr[i], ab[i], ar[i]].map(f64::to_bits),
                        [el[0], er[0], eb[0], er2[0]].map(f64::to_bits),
                        "sleeper {i} of {n}, residual {residual_m_n:e}"
                    );
                }
            }
        }
    }
}
