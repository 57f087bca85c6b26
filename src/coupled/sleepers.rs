//! Railpads, sleepers and ballast: the pad forces and the sleepers' bounce and roll accelerations
//! (eq. 3.39–3.46), compiled per law pair, a few sleepers at a time on SIMD lanes.
use crate::coupled::residual::pad_in_series_lanes;
use crate::numerics::aligned::Buffer;
use crate::numerics::simd::lanes_at;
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

/// Which stage of an RK4 step a [`Carry`] serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum CarryStage {
    /// Outside a step's stages, or nothing to carry.
    Off,
    /// The step's first stage: keep the law's values and the pad compressions.
    First,
    /// A later stage of the same step: its compressions differ from the first stage's by the
    /// little the pads move within a step.
    Next,
}

/// What the pad law carries from the first stage of an RK4 step to its later ones
/// ([`SupportLaw::force_lanes_keep`]), per rail and sleeper: the kept values and the compressions
/// they were kept at.
pub(super) struct Carry<'a> {
    pub(super) stage: CarryStage,
    pub(super) kept: [&'a mut [f64]; 2],
    pub(super) z_first: [&'a mut [f64]; 2],
}

impl Carry<'_> {
    /// No carry.
    pub(super) fn off() -> Self {
        Carry {
            stage: CarryStage::Off,
            kept: [&mut [], &mut []],
            z_first: [&mut [], &mut []],
        }
    }
}

/// The buffers behind a [`Carry`].
#[derive(Debug, Clone)]
pub(super) struct CarryBuffers {
    kept: [Buffer; 2],
    z_first: [Buffer; 2],
}

impl CarryBuffers {
    pub(super) fn new(sleepers: usize) -> Self {
        let v = || [Buffer::zeros(sleepers), Buffer::zeros(sleepers)];
        Self {
            kept: v(),
            z_first: v(),
        }
    }

    /// The carry of a step's first stage (`First`, keeping) or of a later one (`Next`, reading).
    pub(super) fn at(&mut self, stage: CarryStage) -> Carry<'_> {
        let ([k0, k1], [z0, z1]) = (&mut self.kept, &mut self.z_first);
        Carry {
            stage,
            kept: [k0, k1],
            z_first: [z0, z1],
        }
    }
}

/// Sleepers per pass of the loop: the left and right pads' laws on 2 × 8 lanes, four AVX2 vectors,
/// so four exponentials' chains run side by side (with 2 × 4 lanes the loop waited on them: 946 ns
/// per thesis right-hand side instead of 591).
const CHUNK: usize = 8;

impl Sleepers {
    /// Pad forces per rail and sleeper bounce/roll accelerations (eq. 3.39, 3.46), for one law pair:
    /// monomorphised, branch-free, so it runs on SIMD lanes.
    ///
    /// One pass over chunks of [`CHUNK`] sleepers with every intermediate in registers (the last
    /// chunk overlaps the one before: it recomputes the same values); fewer than [`CHUNK`] sleepers
    /// one at a time. The former passes over all supports, one per quantity (seats and pads, the pad
    /// law, the ballast law, the sleepers' equations), cost about as much alone (585 ns per thesis
    /// right-hand side against 591), but their buffers cost 0.8 µs per thesis step in the model.
    #[inline(always)]
    pub(super) fn forces<P: SupportLaw, B: SupportLaw>(
        &self,
        pad: P,
        ballast: B,
        s: &SleeperState,
        carry: Carry,
        out: (&mut [f64], &mut [f64], &mut [f64], &mut [f64]),
    ) {
        const C: usize = CHUNK;
        let (big, series) = (s.bounce.len() >= C, self.residual_m_n > 0.0);
        // Only the pad law carries, not in series with the residual compliance, in whole chunks.
        let stage = match P::KEEPS && big && !series {
            true => carry.stage,
            false => CarryStage::Off,
        };
        match (big, series, stage) {
            (false, false, _) => self.chunks::<1, 2, false, 0, P, B>(pad, ballast, s, carry, out),
            (false, true, _) => self.chunks::<1, 2, true, 0, P, B>(pad, ballast, s, carry, out),
            (true, true, _) => {
                self.chunks::<C, { 2 * C }, true, 0, P, B>(pad, ballast, s, carry, out)
            }
            (true, false, CarryStage::Off) => {
                self.chunks::<C, { 2 * C }, false, 0, P, B>(pad, ballast, s, carry, out)
            }
            (true, false, CarryStage::First) => {
                self.chunks::<C, { 2 * C }, false, 1, P, B>(pad, ballast, s, carry, out)
            }
            (true, false, CarryStage::Next) => {
                self.chunks::<C, { 2 * C }, false, 2, P, B>(pad, ballast, s, carry, out)
            }
        }
    }

    /// [`Sleepers::forces`] over chunks of C sleepers (n ≥ C), their L = 2C supports per layer on
    /// lanes: without a carry the same operations per support whatever C, so the same results
    /// bitwise. `CARRY` is the [`CarryStage`] as a number (0 off, 1 first, 2 next), so each compiles
    /// on its own.
    #[inline(always)]
    fn chunks<
        const C: usize,
        const L: usize,
        const SERIES: bool,
        const CARRY: u8,
        P: SupportLaw,
        B: SupportLaw,
    >(
        &self,
        pad: P,
        ballast: B,
        s: &SleeperState,
        mut carry: Carry,
        (f_l, f_r, a_bounce, a_roll): (&mut [f64], &mut [f64], &mut [f64], &mut [f64]),
    ) {
        const { assert!(L == 2 * C) };
        let n = s.bounce.len();
        let (sl, sr) = (-self.half_gauge_m, self.half_gauge_m);
        for c in 0..n.div_ceil(C) {
            let i0 = (c * C).min(n - C);
            // Written out, not as a closure: closures in the AVX2 build can lose its features.
            let (zs, ph): ([f64; C], [f64; C]) = (lanes_at(s.bounce, i0), lanes_at(s.roll, i0));
            let (zsd, phd): ([f64; C], [f64; C]) =
                (lanes_at(s.bounce_rate, i0), lanes_at(s.roll_rate, i0));
            let (zl, zr): ([f64; C], [f64; C]) = (lanes_at(s.rail[0], i0), lanes_at(s.rail[1], i0));
            let (zld, zrd): ([f64; C], [f64; C]) =
                (lanes_at(s.rail_rate[0], i0), lanes_at(s.rail_rate[1], i0));
            // Lanes 0..C the left seats and pads, C..2C the right ones: the laws run on all 2C at
            // once (two calls of C lanes each ran one after the other: 888 ns instead of 591).
            let (mut seat, mut seat_rate) = ([0.0; L], [0.0; L]);
            let (mut pz, mut pr) = ([0.0; L], [0.0; L]);
            for j in 0..C {
                (seat[j], seat_rate[j]) = (zs[j] + sl * ph[j], zsd[j] + sl * phd[j]);
                let k = j + C;
                (seat[k], seat_rate[k]) = (zs[j] + sr * ph[j], zsd[j] + sr * phd[j]);
                (pz[j], pr[j]) = (zl[j] - seat[j], zld[j] - seat_rate[j]);
                (pz[k], pr[k]) = (zr[j] - seat[k], zrd[j] - seat_rate[k]);
            }
            let f = if SERIES {
                pad_in_series_lanes(&pad, pz, pr, self.residual_m_n)
            } else if CARRY == 1 {
                let (f, k) = pad.force_lanes_keep(pz, pr);
                store_sides(&mut carry.kept, i0, &k);
                store_sides(&mut carry.z_first, i0, &pz);
                f
            } else if CARRY == 2 {
                let k: [f64; L] = load_sides(&carry.kept, i0);
                let z1: [f64; L] = load_sides(&carry.z_first, i0);
                pad.force_lanes_kept(pz, pr, std::array::from_fn(|j| pz[j] - z1[j]), k)
            } else {
                pad.force_lanes(pz, pr)
            };
            let b = ballast.force_lanes(seat, seat_rate);
            let (mut ab, mut ar) = ([0.0; C], [0.0; C]);
            for j in 0..C {
                let (fl, fr, bl, br) = (f[j], f[j + C], b[j], b[j + C]);
                ab[j] = (fl + fr - bl - br) * self.inv_mass; // eq. 3.39
                ar[j] = (fr - fl + bl - br) * self.half_gauge_over_inertia; // eq. 3.46
            }
            f_l[i0..i0 + C].copy_from_slice(&f[..C]);
            f_r[i0..i0 + C].copy_from_slice(&f[C..]);
            a_bounce[i0..i0 + C].copy_from_slice(&ab);
            a_roll[i0..i0 + C].copy_from_slice(&ar);
        }
    }
}

/// Lanes 0..C from `v[0][i0..]`, C..2C from `v[1][i0..]` (left and right supports).
#[inline(always)]
fn load_sides<const L: usize>(v: &[&mut [f64]; 2], i0: usize) -> [f64; L] {
    let c = L / 2;
    let mut out = [0.0; L];
    out[..c].copy_from_slice(&v[0][i0..i0 + c]);
    out[c..].copy_from_slice(&v[1][i0..i0 + c]);
    out
}

/// The inverse of [`load_sides`].
#[inline(always)]
fn store_sides<const L: usize>(v: &mut [&mut [f64]; 2], i0: usize, lanes: &[f64; L]) {
    let c = L / 2;
    v[0][i0..i0 + c].copy_from_slice(&lanes[..c]);
    v[1][i0..i0 + c].copy_from_slice(&lanes[c..]);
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
                sl.forces(pad, ballast, &s, Carry::off(), (fl, fr, ab, ar));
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

    /// Over an RK4 step's stages (first, then later ones at y₀ + h·k), the carried pad law gives the
    /// forces and sleeper accelerations of the direct one to rounding.
    #[test]
    fn carried_stages_match_the_direct_forces() {
        let t = TrackParams::thesis_4_1();
        let pad = Support::pad(&t, Law::Nonlinear, ForceLaw::Tangent);
        let ballast = Support::ballast(&t, Law::Nonlinear, ForceLaw::Tangent);
        let Support::Pad(pad) = pad else {
            unreachable!()
        };
        let sl = Sleepers {
            half_gauge_m: t.half_pad_gauge_m,
            inv_mass: 1.0 / t.sleeper_mass_kg,
            half_gauge_over_inertia: t.half_pad_gauge_m / t.sleeper_roll_inertia_kg_m2,
            residual_m_n: 0.0,
        };
        let n = 21; // two whole chunks and an overlapping one
        let v = |c: f64, w: f64| -> Vec<f64> {
            (0..n).map(|i| c * (1.0 + (i as f64 * w).sin())).collect()
        };
        // Positions y₀ and the velocities of each stage's input.
        let x0 = [v(4e-4, 0.7), v(3e-4, 0.5), v(1e-4, 0.3), v(2e-6, 0.9)];
        let rates: Vec<[Vec<f64>; 4]> = (0..4)
            .map(|s| {
                let c = 1.0 + 0.3 * s as f64;
                [
                    v(0.02 * c, 0.4),
                    v(-0.01 * c, 0.6),
                    v(0.01 * c, 0.8),
                    v(0.003 * c, 1.1),
                ]
            })
            .collect();
        let mut buffers = CarryBuffers::new(n);
        let h = 2.3e-5;
        for stage in 0..4 {
            // Stage s at y₀ + h·(the velocities of stage s − 1's input).
            let x: Vec<Vec<f64>> = (0..4)
                .map(|q| match stage {
                    0 => x0[q].clone(),
                    s => x0[q]
                        .iter()
                        .zip(&rates[s - 1][q])
                        .map(|(x, r)| x + h * r)
                        .collect(),
                })
                .collect();
            let r = &rates[stage];
            let state = SleeperState {
                rail: [&x[0], &x[1]],
                rail_rate: [&r[0], &r[1]],
                bounce: &x[2],
                roll: &x[3],
                bounce_rate: &r[2],
                roll_rate: &r[3],
            };
            let run = |carry: Carry| {
                let mut out = [(); 4].map(|_| vec![f64::NAN; n]);
                let [fl, fr, ab, ar] = &mut out;
                sl.forces(pad, ballast, &state, carry, (fl, fr, ab, ar));
                out
            };
            let direct = run(Carry::off());
            let carried = run(buffers.at(match stage {
                0 => CarryStage::First,
                _ => CarryStage::Next,
            }));
            if stage == 3 {
                // The later stages do read the kept exponentials (no silent fallback): spoilt,
                // they spoil the forces.
                for k in buffers.kept.iter_mut().flatten() {
                    *k *= 1.0 + 1e-6;
                }
                let spoilt = run(buffers.at(CarryStage::Next));
                assert!((0..n).all(|i| spoilt[0][i] != direct[0][i]));
            }
            for (q, (c, d)) in carried.iter().zip(&direct).enumerate() {
                for i in 0..n {
                    let tol = 1e-13 * d[i].abs() + 1e-9 * if q < 2 { 1.0 } else { 1e-2 };
                    assert!(
                        (c[i] - d[i]).abs() <= tol,
                        "stage {stage}, output {q}, sleeper {i}: {} vs {}",
                        c[i],
                        d[i]
                    );
                }
            }
        }
    }
}
