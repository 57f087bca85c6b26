//! The coupled vehicle–track model (thesis sec. 3.2–3.5): its state layout and the allocation-free
//! right-hand side `ẏ = f(t, y)` that the integrator, the static solver, the CLI and the FMUs share.
//!
//! Rails (sec. 3.5, corrected): with `w = Σ sin(α_k x) q_k`, `ψ = Σ cos(α_k x) p_k`, `α_k = kπ/L`, the
//! Galerkin projection of eq. 3.35–3.38 onto each mode gives
//!
//! ```text
//! q̈_k + [(κGA + k₁) α_k² q_k − κGA α_k p_k] / ρA = 2/(ρA L) · [ Σ_j P_j sin α_k x_j − Σ_i F_i sin α_k x_i ]
//! p̈_k + [(κGA + EI α_k²) p_k − κGA α_k q_k] / ρI = 0
//! ```
//!
//! (eq. 3.57–3.58 with the modal normalisation 2/(ρAL) the printed version omits, ρI instead of ρA in the
//! rotational inertia of eq. 3.36, and cos instead of sin for the rotation shape so the projection
//! decouples). Optionally the rotation of modes whose rotational frequency exceeds a cut-off is condensed
//! statically (rotary inertia neglected there), which removes the stiff high-frequency rotation modes.
use crate::coupled::flat::{ContactInput, Flat, WheelProfile};
use crate::coupled::pad_basis::{dots, PadBasis};
use crate::coupled::rail_modes::RailModes;
use crate::coupled::residual::hertz_forces_in_series;
use crate::coupled::sleepers::{Carry, CarryBuffers, CarryStage, SleeperState, Sleepers};
use crate::coupled::vehicle_accel::VehicleAccel;
use crate::numerics::aligned::Buffer;
use crate::numerics::integrate::Stage;
use crate::numerics::simd::{lanes_at, Simd};
use crate::track::laws::{Support, SupportLaw};
use crate::track::{ForceLaw, Law, TrackParams};
use crate::vehicle::{self, dof, VehicleParams, NDOF, NWHEELS};
use std::f64::consts::PI;

/// Everything that defines one coupled model.
#[derive(Debug, Clone)]
pub struct ModelConfig {
    pub vehicle: VehicleParams,
    pub track: TrackParams,
    pub pad: Law,
    pub ballast: Law,
    pub force_law: ForceLaw,
    /// Deflection modes per rail K.
    pub modes: usize,
    /// Rotation modes whose uncoupled frequency exceeds this (Hz) are condensed statically.
    pub rotary_cutoff_hz: Option<f64>,
    /// Static correction for the modes above K: their residual compliance under each wheel, in series
    /// with the Hertz spring ([`crate::coupled::residual`]).
    pub residual_flexibility: bool,
    /// Hertz constant C_H (N/m^1.5).
    pub hertz_n_m15: f64,
    /// Constant forward speed v (m/s).
    pub speed_m_s: f64,
    /// Static wheel load P₀ (N); gravity on the vehicle masses is scaled to produce it.
    pub static_wheel_load_n: f64,
    pub flats: Vec<Flat>,
    pub contact_input: ContactInput,
    /// Rail position (m) where the reference wheel stands at the phase-0 strike instant.
    pub impact_position_m: f64,
    /// Wheel whose position defines the timeline (the first flat's wheel).
    pub reference_wheel: usize,
    /// Distance (m) the reference wheel travels from t = 0 to the phase-0 strike.
    pub lead_in_m: f64,
}

/// The vehicle's block at the start of the positions (and of the velocities): its [`NDOF`]
/// coordinates padded to whole 4-lane vectors, so every track block starts on a 32-byte boundary of
/// the integrators' aligned buffers (the padding coordinates stay 0; a thesis step 1.3 % faster).
pub const VEHICLE_BLOCK: usize = NDOF.div_ceil(4) * 4;

/// Index ranges of the state vector `y = [x, ẋ]`.
#[derive(Debug, Clone, Copy)]
pub struct Layout {
    /// Deflection modes per rail.
    pub modes: usize,
    /// Dynamic rotation modes per rail (the first `rot` modes).
    pub rot: usize,
    /// Sleepers.
    pub sleepers: usize,
}

impl Layout {
    pub fn q(&self, rail: usize) -> usize {
        VEHICLE_BLOCK + rail * self.modes
    }
    pub fn p(&self, rail: usize) -> usize {
        VEHICLE_BLOCK + 2 * self.modes + rail * self.rot
    }
    pub fn zs(&self) -> usize {
        VEHICLE_BLOCK + 2 * self.modes + 2 * self.rot
    }
    pub fn phis(&self) -> usize {
        self.zs() + self.sleepers
    }
    /// Number of displacement coordinates (half the state), with the vehicle block's padding.
    pub fn npos(&self) -> usize {
        self.phis() + self.sleepers
    }
    /// Degrees of freedom of the model (the displacement coordinates without the padding).
    pub fn dofs(&self) -> usize {
        self.npos() - (VEHICLE_BLOCK - NDOF)
    }
}

/// Instantaneous interface quantities the right-hand side leaves behind (for outputs and recording).
#[derive(Debug, Clone, Default)]
pub struct Interface {
    /// Contact force per wheel (N).
    pub contact_force_n: [f64; NWHEELS],
    /// Rail deflection under each wheel (m).
    pub rail_under_wheel_m: [f64; NWHEELS],
    /// Wheel contact-point displacement (m), without the flat.
    pub wheel_m: [f64; NWHEELS],
    /// Flat irregularity at each wheel's contact (m).
    pub irregularity_m: [f64; NWHEELS],
    /// Rail position of each wheelset (m).
    pub wheelset_x_m: [f64; 4],
}

/// What drives the wheel–rail contact in the right-hand side. The monolithic model uses `Coupled`;
/// a partitioned (co-simulation) run gives each unit one of the external drives, so both units run
/// this same right-hand side (no equation written twice).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Drive {
    /// Vehicle and track integrated together.
    Coupled,
    /// Track unit: each wheel's contact-point displacement (wheel minus flat profile, m) is
    /// `z_m + zdot_m_s·(t − t0_s)`, the first-order extrapolation from the last exchange, and each
    /// wheelset rolls from `x_m` (m) at `speed_m_s`; the vehicle block is frozen (zero derivatives).
    Wheels {
        z_m: [f64; NWHEELS],
        zdot_m_s: [f64; NWHEELS],
        t0_s: f64,
        x_m: [f64; 4],
        speed_m_s: f64,
    },
    /// Vehicle unit: the contact forces (N) are given; the track block is frozen.
    Forces([f64; NWHEELS]),
}

/// The coupled model with its work buffers.
#[derive(Debug, Clone)]
pub struct Model {
    pub cfg: ModelConfig,
    pub layout: Layout,
    modes_c: RailModes,
    veh_k: [[f64; NDOF]; NDOF],
    veh_accel: VehicleAccel,
    gravity: [f64; NDOF],
    /// Wheelset positions at t = 0 (m).
    x0: [f64; 4],
    profiles: Vec<WheelProfile>,
    pad: Support,
    ballast: Support,
    /// Sleeper mode shapes sin(α_k x_i), folded.
    basis: PadBasis,
    // Work buffers.
    z: [Buffer; 2],
    zd: [Buffer; 2],
    /// Rail displacement at the pads at the current RK4 step's first stage (see [`Model::rhs_stage`]),
    /// valid while `z_first_valid`: every call since then was a later stage of that step.
    z_first: [Buffer; 2],
    z_first_valid: bool,
    /// What the pad law carries between a step's stages, valid with `z_first`.
    pad_carry: CarryBuffers,
    f: [Buffer; 2],
    g: [Buffer; 2],
    shape: [Buffer; 4],
    /// Wheelset positions `shape` was filled at.
    shape_x: Option<[f64; 4]>,
    /// The flats' irregularity at each wheel at time `irregularity_t` (RK4's middle stages share
    /// their time).
    irregularity_m: [f64; NWHEELS],
    irregularity_t: Option<f64>,
    /// Interface values of the last right-hand-side evaluation.
    pub iface: Interface,
    /// Contact drive (default: coupled).
    pub drive: Drive,
}

impl Model {
    /// Builds the model; the configuration must have been validated.
    pub fn new(cfg: ModelConfig) -> Self {
        let t = &cfg.track;
        let v = &cfg.vehicle;
        let modes_c = RailModes::new(t, cfg.modes, cfg.residual_flexibility);
        let rot = match cfg.rotary_cutoff_hz {
            None => cfg.modes,
            Some(fc) => modes_c
                .b_pp
                .iter()
                .take_while(|b| b.sqrt() / (2.0 * PI) <= fc)
                .count(),
        };
        let layout = Layout {
            modes: cfg.modes,
            rot,
            sleepers: t.sleepers,
        };
        let (kd, cd) = v.stiffness_damping();
        let veh_k = std::array::from_fn(|i| std::array::from_fn(|j| kd[(i, j)]));
        let g_eff = NWHEELS as f64 * cfg.static_wheel_load_n / v.total_mass_kg();
        let gravity = v.gravity_load(g_eff);
        let veh_accel = VehicleAccel::new(
            &v.mass_diagonal(),
            &veh_k,
            &std::array::from_fn(|i| std::array::from_fn(|j| cd[(i, j)])),
            &gravity,
        );
        let ref_ws = cfg.reference_wheel / 2;
        let car_x0 = cfg.impact_position_m - cfg.lead_in_m - v.wheelset_offset_m(ref_ws);
        let x0 = [0, 1, 2, 3].map(|w| car_x0 + v.wheelset_offset_m(w));
        let profiles = (0..NWHEELS)
            .map(|i| {
                let fl: Vec<Flat> = cfg.flats.iter().filter(|f| f.wheel == i).cloned().collect();
                WheelProfile::new(v.wheel_radius_m, fl, cfg.contact_input)
            })
            .collect();
        let n = t.sleepers;
        let k = cfg.modes;
        let xs: Vec<f64> = (0..n).map(|i| t.sleeper_position_m(i)).collect();
        let basis = PadBasis::new(&modes_c.alpha, &xs, t.length_m);
        Self {
            layout,
            veh_k,
            veh_accel,
            gravity,
            x0,
            profiles,
            pad: Support::pad(t, cfg.pad, cfg.force_law),
            ballast: Support::ballast(t, cfg.ballast, cfg.force_law),
            basis,
            z: [Buffer::zeros(n), Buffer::zeros(n)],
            zd: [Buffer::zeros(n), Buffer::zeros(n)],
            z_first: [Buffer::zeros(n), Buffer::zeros(n)],
            z_first_valid: false,
            pad_carry: CarryBuffers::new(n),
            f: [Buffer::zeros(n), Buffer::zeros(n)],
            g: [Buffer::zeros(k), Buffer::zeros(k)],
            shape: std::array::from_fn(|_| Buffer::zeros(k)),
            shape_x: None,
            irregularity_m: [0.0; NWHEELS],
            irregularity_t: None,
            iface: Interface::default(),
            drive: Drive::Coupled,
            modes_c,
            cfg,
        }
    }

    /// Length of the state vector.
    pub fn nstate(&self) -> usize {
        2 * self.layout.npos()
    }

    /// Sets the wheelset positions at t = 0 (m), e.g. from a vehicle FMU's initial outputs.
    pub fn set_start_positions(&mut self, x0_m: [f64; 4]) {
        self.x0 = x0_m;
    }

    /// Rail position of wheelset `w` at time `t_s` (m).
    pub fn wheelset_x(&self, w: usize, t_s: f64) -> f64 {
        self.x0[w] + self.cfg.speed_m_s * t_s
    }

    /// Time of the phase-0 strike (s).
    pub fn strike_time_s(&self) -> f64 {
        self.cfg.lead_in_m / self.cfg.speed_m_s
    }

    /// Flat irregularity seen by `wheel` at time `t_s` (m).
    pub fn irregularity(&self, wheel: usize, t_s: f64) -> f64 {
        self.profiles[wheel].irregularity(self.cfg.speed_m_s * t_s - self.cfg.lead_in_m)
    }

    /// The flats of `wheel` as the contact sees them.
    pub fn profile(&self, wheel: usize) -> &WheelProfile {
        &self.profiles[wheel]
    }

    /// Whether `wheel` carries a flat.
    pub fn has_flat(&self, wheel: usize) -> bool {
        self.profiles[wheel].has_flats()
    }

    /// Gravity load on the vehicle coordinates (N).
    pub fn gravity(&self) -> &[f64; NDOF] {
        &self.gravity
    }

    /// Vehicle suspension stiffness matrix.
    pub fn vehicle_stiffness(&self) -> &[[f64; NDOF]; NDOF] {
        &self.veh_k
    }

    /// Railpad and ballast laws.
    pub fn supports(&self) -> (Support, Support) {
        (self.pad, self.ballast)
    }

    /// Mode shapes sin(α_k x) at `x_m` into `out` (Chebyshev recurrence, no allocation).
    pub fn fill_shape(&self, x_m: f64, out: &mut [f64]) {
        self.fill_shapes([x_m], [out]);
    }

    /// [`Model::fill_shape`] at W positions. The first 2S modes by the three-term recurrence
    /// sin((k+1)θ) = 2cos θ sin kθ − sin((k−1)θ), the W chains interleaved; the rest by the same
    /// identity with step S, sin((k+S)θ) = 2cos(Sθ) sin kθ − sin((k−S)θ): S independent chains per
    /// position, so the modes run on SIMD lanes (the step-1 chain waits on a multiply and a subtract
    /// per mode: 1 µs of a 400-mode step). Over 400 modes the values stay within 4e-12 of sin()
    /// (against 2.5e-12 for the step-1 recurrence); the error grows fastest where sin Sθ = 0.
    #[inline(always)]
    fn fill_shapes<const W: usize>(&self, x_m: [f64; W], out: [&mut [f64]; W]) {
        const S: usize = 8;
        let th = x_m.map(|x| PI * x / self.cfg.track.length_m);
        let c2 = th.map(|t| 2.0 * t.cos());
        let len = out.iter().map(|o| o.len()).min().unwrap_or(0);
        let (mut prev, mut cur) = ([0.0; W], th.map(f64::sin));
        // cos kθ by the same recurrence, up to cos Sθ.
        let (mut cprev, mut ccur) = ([1.0; W], c2.map(|c| 0.5 * c));
        for k in 0..len.min(2 * S) {
            for w in 0..W {
                out[w][k] = cur[w];
                let next = c2[w] * cur[w] - prev[w];
                prev[w] = cur[w];
                cur[w] = next;
            }
        }
        for _ in 1..S {
            for w in 0..W {
                let next = c2[w] * ccur[w] - cprev[w];
                cprev[w] = ccur[w];
                ccur[w] = next;
            }
        }
        // S modes of every position per pass, the last two passes kept in registers, so the W
        // positions' chains run side by side (one position after the other, each pass waited on the
        // previous one's multiply, subtract and store).
        let cs = ccur.map(|c| 2.0 * c);
        let mut k = 2 * S;
        if len >= 3 * S {
            let mut back2: [[f64; S]; W] = std::array::from_fn(|w| lanes_at(out[w], 0));
            let mut back1: [[f64; S]; W] = std::array::from_fn(|w| lanes_at(out[w], S));
            while k + S <= len {
                for w in 0..W {
                    let next: [f64; S] = std::array::from_fn(|j| cs[w] * back1[w][j] - back2[w][j]);
                    out[w][k..k + S].copy_from_slice(&next);
                    (back2[w], back1[w]) = (back1[w], next);
                }
                k += S;
            }
        }
        if len >= 3 * S {
            if k < len {
                // The last S modes as one block overlapping the pass before (it recomputes the same
                // values from the same inputs, all before the block): a scalar tail compiled to 190
                // instructions.
                let first = len - S;
                for (o, cs) in out.into_iter().zip(cs) {
                    let (b1, b2): ([f64; S], [f64; S]) =
                        (lanes_at(o, first - S), lanes_at(o, first - 2 * S));
                    let next: [f64; S] = std::array::from_fn(|j| cs * b1[j] - b2[j]);
                    o[first..len].copy_from_slice(&next);
                }
            }
        } else {
            for (o, cs) in out.into_iter().zip(cs) {
                for k in k..len {
                    o[k] = cs * o[k - S] - o[k - 2 * S];
                }
            }
        }
    }

    /// Per-mode static deflection stiffness (rotation condensed) and the load scale 2/(ρAL).
    pub fn static_modal_stiffness(&self) -> (&[f64], f64) {
        (&self.modes_c.a_eff, self.modes_c.load_scale)
    }

    /// Residual compliance of the modes above K under a wheel or a pad (m/N), 0 without the static
    /// correction.
    pub fn residual_compliance_m_n(&self) -> f64 {
        self.modes_c.residual_m_n
    }

    /// Static rotation amplitude per unit deflection amplitude of mode k.
    pub fn static_rotation_ratio(&self, k: usize) -> f64 {
        self.modes_c.b_pq[k] / self.modes_c.b_pp[k]
    }

    /// Highest uncoupled rail-mode angular frequency (rad/s).
    pub fn rail_mode_omega_max(&self) -> f64 {
        let l = self.layout;
        let mut w2 = 0.0_f64;
        for k in 0..l.modes {
            if k < l.rot {
                // Eigenvalues of the 2×2 block [[a_qq, −a_qp], [−b_pq, b_pp]].
                let (a, b, c, d) = (
                    self.modes_c.a_qq[k],
                    self.modes_c.a_qp[k],
                    self.modes_c.b_pq[k],
                    self.modes_c.b_pp[k],
                );
                let tr = a + d;
                let det = a * d - b * c;
                w2 = w2.max(0.5 * (tr + (tr * tr - 4.0 * det).max(0.0).sqrt()));
            } else {
                w2 = w2.max(self.modes_c.a_eff[k]);
            }
        }
        w2.sqrt()
    }

    /// The right-hand side ẏ = f(t, y). Allocation-free; compiled for AVX2 + FMA and AVX-512 too and
    /// chosen at run time (the fused builds give the same results, the portable one differs in rounding).
    pub fn rhs(&mut self, t_s: f64, y: &[f64], dy: &mut [f64]) {
        self.rhs_dispatch(t_s, y, dy, None)
    }

    /// [`Model::rhs`] at an RK4 stage. The rail displacement at the pads is linear in the state and
    /// ẋ = v, so at a later stage, y = y₀ + h·k with k_x the velocity of the previous stage's input,
    /// it is z(y₀) + h·(the pad rates of the previous call): the pad products then run over the two
    /// velocity vectors only (equal to the direct products up to rounding).
    pub fn rhs_stage(&mut self, t_s: f64, y: &[f64], dy: &mut [f64], stage: Stage) {
        self.rhs_dispatch(t_s, y, dy, Some(stage))
    }

    fn rhs_dispatch(&mut self, t_s: f64, y: &[f64], dy: &mut [f64], stage: Option<Stage>) {
        let np = self.layout.npos();
        let (x, v) = y.split_at(np);
        let (dx, dv) = dy.split_at_mut(np);
        self.eval_dispatch(t_s, x, v, Some(dx), dv, stage)
    }

    /// The accelerations v̇ only (ẋ = v is the integrator's), for RK4 in Nyström form
    /// ([`crate::numerics::integrate::Rk4Nystrom`]). The coupled drive only: a partitioned unit
    /// freezes a block (ẋ = 0 ≠ v there), which only the first-order form [`Model::rhs`] expresses.
    pub fn accelerations_stage(
        &mut self,
        t_s: f64,
        x: &[f64],
        v: &[f64],
        dv: &mut [f64],
        stage: Stage,
    ) {
        // A frozen block would move by h·v here: a programming error, not reachable from the FMUs.
        assert!(
            matches!(self.drive, Drive::Coupled),
            "the Nyström form needs the coupled drive"
        );
        self.eval_dispatch(t_s, x, v, None, dv, Some(stage))
    }

    fn eval_dispatch(
        &mut self,
        t_s: f64,
        x: &[f64],
        v: &[f64],
        dx: Option<&mut [f64]>,
        dv: &mut [f64],
        stage: Option<Stage>,
    ) {
        // SAFETY: the basis detected the features at construction.
        #[cfg(target_arch = "x86_64")]
        match self.basis.kernels() {
            Simd::Avx512 => return unsafe { self.eval_avx512(t_s, x, v, dx, dv, stage) },
            Simd::Fma => return unsafe { self.eval_fma(t_s, x, v, dx, dv, stage) },
            Simd::Portable => {}
        }
        self.eval_inline(t_s, x, v, dx, dv, stage)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn eval_fma(
        &mut self,
        t_s: f64,
        x: &[f64],
        v: &[f64],
        dx: Option<&mut [f64]>,
        dv: &mut [f64],
        stage: Option<Stage>,
    ) {
        self.eval_inline(t_s, x, v, dx, dv, stage)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx2,fma")]
    unsafe fn eval_avx512(
        &mut self,
        t_s: f64,
        x: &[f64],
        v: &[f64],
        dx: Option<&mut [f64]>,
        dv: &mut [f64],
        stage: Option<Stage>,
    ) {
        self.eval_inline(t_s, x, v, dx, dv, stage)
    }

    /// The right-hand side on positions `x` and velocities `v`: ẋ = v into `dx` where given (the
    /// Nyström integrator forms it itself), v̇ into `dv`.
    #[inline(always)]
    fn eval_inline(
        &mut self,
        t_s: f64,
        x: &[f64],
        v: &[f64],
        mut dx: Option<&mut [f64]>,
        dv: &mut [f64],
        stage: Option<Stage>,
    ) {
        let l = self.layout;
        if let Some(dx) = dx.as_deref_mut() {
            dx.copy_from_slice(v);
        }
        dv[NDOF..VEHICLE_BLOCK].fill(0.0); // the padding stays at rest
        let (k, n) = (l.modes, l.sleepers);
        let tp = &self.cfg.track;
        if let Drive::Forces(p) = self.drive {
            self.z_first_valid = false; // the track is frozen: ẋ ≠ v there
            self.iface.contact_force_n = p;
            if let Some(dx) = dx {
                dx[NDOF..].fill(0.0); // the track block stays frozen
            }
            dv[NDOF..].fill(0.0);
            self.vehicle_accelerations(x, v, dv);
            return;
        }

        // Rail displacement and velocity at the pads.
        {
            let [z0, z1] = &mut self.z;
            let [zd0, zd1] = &mut self.zd;
            let (vq0, vq1) = (&v[l.q(0)..l.q(0) + k], &v[l.q(1)..l.q(1) + k]);
            match stage {
                Some(Stage::Next { h }) if self.z_first_valid => {
                    for (z, (z_first, zd)) in [z0, z1]
                        .into_iter()
                        .zip(self.z_first.iter().zip([&*zd0, &*zd1]))
                    {
                        for ((z, &a), &b) in z.iter_mut().zip(z_first).zip(zd) {
                            *z = a + h * b;
                        }
                    }
                    self.basis.gather([vq0, vq1], [zd0, zd1]);
                }
                _ => {
                    let (xq0, xq1) = (&x[l.q(0)..l.q(0) + k], &x[l.q(1)..l.q(1) + k]);
                    self.basis.gather([xq0, xq1, vq0, vq1], [z0, z1, zd0, zd1]);
                    self.z_first_valid = stage == Some(Stage::First);
                    if self.z_first_valid {
                        self.z_first[0].copy_from_slice(z0);
                        self.z_first[1].copy_from_slice(z1);
                    }
                }
            }
        }

        // Pads, ballast and sleepers, compiled per law pair.
        let sl = Sleepers {
            half_gauge_m: tp.half_pad_gauge_m,
            inv_mass: 1.0 / tp.sleeper_mass_kg,
            half_gauge_over_inertia: tp.half_pad_gauge_m / tp.sleeper_roll_inertia_kg_m2,
            residual_m_n: self.modes_c.residual_m_n,
        };
        {
            let (zs0, ph0) = (l.zs(), l.phis());
            let (dv_zs, dv_ph) = dv[zs0..zs0 + 2 * n].split_at_mut(n);
            let state = SleeperState {
                rail: [&self.z[0], &self.z[1]],
                rail_rate: [&self.zd[0], &self.zd[1]],
                bounce: &x[zs0..zs0 + n],
                roll: &x[ph0..ph0 + n],
                bounce_rate: &v[zs0..zs0 + n],
                roll_rate: &v[ph0..ph0 + n],
            };
            let [f0, f1] = &mut self.f;
            let out = (&mut f0[..], &mut f1[..], dv_zs, dv_ph);
            let carry = match stage {
                Some(Stage::First) => self.pad_carry.at(CarryStage::First),
                Some(Stage::Next { .. }) if self.z_first_valid => {
                    self.pad_carry.at(CarryStage::Next)
                }
                _ => Carry::off(),
            };
            match (self.pad, self.ballast) {
                (Support::Linear(p), Support::Linear(b)) => sl.forces(p, b, &state, carry, out),
                (Support::Linear(p), Support::Ballast(b)) => sl.forces(p, b, &state, carry, out),
                (Support::Pad(p), Support::Linear(b)) => sl.forces(p, b, &state, carry, out),
                (Support::Pad(p), Support::Ballast(b)) => sl.forces(p, b, &state, carry, out),
                (p, b) => sl.forces(p, b, &state, carry, out),
            }
        }
        {
            let [g0, g1] = &mut self.g;
            self.basis.scatter2([&self.f[0], &self.f[1]], [g0, g1]);
        }

        // Wheel–rail contact (eq. 3.61, 3.67).
        let mut xw = [0.0; 4];
        for (w, xw) in xw.iter_mut().enumerate() {
            *xw = match self.drive {
                Drive::Wheels {
                    t0_s,
                    x_m,
                    speed_m_s,
                    ..
                } => x_m[w] + speed_m_s * (t_s - t0_s),
                _ => self.wheelset_x(w, t_s),
            };
        }
        self.iface.wheelset_x_m = xw;
        // RK4's middle stages share their time: the wheels stand where they stood.
        if self.shape_x != Some(xw) {
            let mut shape = std::mem::take(&mut self.shape);
            {
                let [s0, s1, s2, s3] = &mut shape;
                self.fill_shapes(xw, [s0, s1, s2, s3]);
            }
            self.shape = shape;
            self.shape_x = Some(xw);
        }
        let (q_l, q_r) = (&x[l.q(0)..l.q(0) + k], &x[l.q(1)..l.q(1) + k]);
        let [s0, s1, s2, s3] = &self.shape;
        let rail_under = dots(self.basis.kernels(), [s0, s1, s2, s3], [q_l, q_r]);
        let lp = self.cfg.vehicle.half_primary_gauge_m;
        let mut overlap = [0.0; NWHEELS];
        if matches!(self.drive, Drive::Coupled) && self.irregularity_t != Some(t_s) {
            self.irregularity_m = std::array::from_fn(|i| self.irregularity(i, t_s));
            self.irregularity_t = Some(t_s);
        }
        for i in 0..NWHEELS {
            let (w, rail) = (i / 2, i % 2);
            let zr = rail_under[w][rail];
            let (zw, irr) = match self.drive {
                Drive::Wheels {
                    z_m,
                    zdot_m_s,
                    t0_s,
                    ..
                } => (z_m[i] + zdot_m_s[i] * (t_s - t0_s), 0.0),
                _ => (
                    x[dof::zw(w)] + vehicle::side_sign(i) * lp * x[dof::phi_w(w)],
                    self.irregularity_m[i],
                ),
            };
            overlap[i] = zw - zr - irr;
            self.iface.rail_under_wheel_m[i] = zr;
            self.iface.wheel_m[i] = zw;
            self.iface.irregularity_m[i] = irr;
        }
        let c = self.modes_c.residual_m_n;
        let p = hertz_forces_in_series(self.cfg.hertz_n_m15, c, overlap);
        self.iface.contact_force_n = p;
        for (zr, p) in self.iface.rail_under_wheel_m.iter_mut().zip(p) {
            *zr += c * p; // the residual modes' share under the wheel
        }

        // Rail modes: dynamic rotation for the first `rot`, condensed above.
        let mc = &self.modes_c;
        let scale = mc.load_scale;
        for rail in 0..2 {
            let (q0, p0) = (l.q(rail), l.p(rail));
            let pw = [0, 1, 2, 3].map(|w| scale * self.iface.contact_force_n[2 * w + rail]);
            let g = &self.g[rail][..k];
            let (s0, s1, s2, s3) = (&s0[..k], &s1[..k], &s2[..k], &s3[..k]);
            let (q, p) = (&x[q0..q0 + k], &x[p0..p0 + l.rot]);
            let (dv_q, dv_rest) = dv[q0..].split_at_mut(k);
            let dv_p = &mut dv_rest[p0 - q0 - k..][..l.rot];
            // Every slice cut to its loop's length, so the loops run without bounds checks.
            let r = l.rot;
            let (b_pq, b_pp, a_qp, a_qq) =
                (&mc.b_pq[..r], &mc.b_pp[..r], &mc.a_qp[..r], &mc.a_qq[..r]);
            let (dv_qr, q_r, dv_p, p) = (&mut dv_q[..r], &q[..r], &mut dv_p[..r], &p[..r]);
            let (s0r, s1r, s2r, s3r, gr) = (&s0[..r], &s1[..r], &s2[..r], &s3[..r], &g[..r]);
            for m in 0..r {
                dv_p[m] = b_pq[m] * q_r[m] - b_pp[m] * p[m];
                let load = modal_load(&pw, [s0r[m], s1r[m], s2r[m], s3r[m]], scale * gr[m]);
                dv_qr[m] = a_qp[m] * p[m] - a_qq[m] * q_r[m] + load;
            }
            // The condensed modes r..k: every slice below is k − r long.
            let (dv_qc, q_c, a_eff) = (&mut dv_q[r..], &q[r..], &mc.a_eff[r..k]);
            let (s0, s1, s2, s3, g) = (&s0[r..], &s1[r..], &s2[r..], &s3[r..], &g[r..]);
            for m in 0..k - r {
                let load = modal_load(&pw, [s0[m], s1[m], s2[m], s3[m]], scale * g[m]);
                dv_qc[m] = load - a_eff[m] * q_c[m];
            }
        }

        if matches!(self.drive, Drive::Wheels { .. }) {
            if let Some(dx) = dx {
                dx[..NDOF].fill(0.0); // the vehicle block stays frozen
            }
            dv[..NDOF].fill(0.0);
            return;
        }
        self.vehicle_accelerations(x, v, dv);
    }

    /// Vehicle accelerations (eq. 3.1–3.34 assembled spring by spring) under the contact forces of
    /// `iface.contact_force_n`.
    #[inline(always)]
    fn vehicle_accelerations(&self, x: &[f64], v: &[f64], dv: &mut [f64]) {
        let lp = self.cfg.vehicle.half_primary_gauge_m;
        let mut p = [0.0; NDOF];
        for i in 0..NWHEELS {
            let w = i / 2;
            let f = self.iface.contact_force_n[i];
            p[dof::zw(w)] += f;
            p[dof::phi_w(w)] += vehicle::side_sign(i) * lp * f;
        }
        self.veh_accel
            .eval(&x[..NDOF], &v[..NDOF], &p, &mut dv[..NDOF]);
    }

    /// Pad forces (N) of the last evaluation, rail 0 = left.
    pub fn pad_forces(&self, rail: usize) -> &[f64] {
        &self.f[rail]
    }

    /// Ballast force (N) under the seat of sleeper `i` on `rail` for state `y`.
    pub fn ballast_force(&self, y: &[f64], i: usize, rail: usize) -> f64 {
        let l = self.layout;
        let np = l.npos();
        let s = if rail == 0 { -1.0 } else { 1.0 };
        let ls = self.cfg.track.half_pad_gauge_m;
        let seat = y[l.zs() + i] + s * ls * y[l.phis() + i];
        let seat_d = y[np + l.zs() + i] + s * ls * y[np + l.phis() + i];
        self.ballast.force(seat, seat_d)
    }

    /// Rail deflection-mode vector `q` of `rail` in state slice `x`.
    pub fn rail_q<'a>(&self, x: &'a [f64], rail: usize) -> &'a [f64] {
        let l = self.layout;
        &x[l.q(rail)..l.q(rail) + l.modes]
    }

    /// Mode-shape vector under wheelset `w` from the last evaluation.
    pub fn wheelset_shape(&self, w: usize) -> &[f64] {
        &self.shape[w]
    }
}

/// Modal load of one rail mode: the wheel loads `pw` (scaled) through the mode's shapes `s` under the
/// wheelsets, minus the scaled pad load. A function, not a closure, so it is always inlined.
#[inline(always)]
fn modal_load(pw: &[f64; 4], s: [f64; 4], pads: f64) -> f64 {
    pw[0] * s[0] + pw[1] * s[1] + pw[2] * s[2] + pw[3] * s[3] - pads
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Simply supported Timoshenko beam, no foundation, midspan point load P:
    /// w(L/2) = P L³ / (48 EI) + P L / (4 κGA). The modal series converges like 1/K (shear kink).
    #[test]
    fn modal_static_deflection_matches_timoshenko_closed_form() {
        let mut t = TrackParams::thesis_4_1();
        t.foundation_shear_n = 0.0;
        t.length_m = 6.0;
        let ei = t.rail_youngs_modulus_pa * t.rail_second_moment_m4;
        let ka = t.rail_shear_coefficient * t.rail_shear_modulus_pa * t.rail_area_m2;
        let exact = t.length_m.powi(3) / (48.0 * ei) + t.length_m / (4.0 * ka);
        let k = 40_000;
        let rm = RailModes::new(&t, k, false);
        let w: f64 = (0..k)
            .map(|m| (rm.alpha[m] * 0.5 * t.length_m).sin().powi(2) * rm.load_scale / rm.a_eff[m])
            .sum();
        assert!(
            (w / exact - 1.0).abs() < 1e-4,
            "modal {w:e} vs closed form {exact:e}"
        );
    }

    /// `s[k]` against sin((k+1) π x / L) on the 60 m span of the small model.
    fn assert_shape_is_sine(x: f64, s: &[f64]) {
        for (k, v) in s.iter().enumerate() {
            let exact = ((k + 1) as f64 * PI * x / 60.0).sin();
            assert!(
                (v - exact).abs() < 1e-11,
                "x {x}, mode {}: {v} vs {exact}",
                k + 1
            );
        }
    }

    /// The four interleaved positions the right-hand side fills, at once, over the shortest output.
    #[test]
    fn four_shapes_at_once_match_sine() {
        let m = crate::input::reference::small_model(400);
        let xs = [29.37, 0.01, 7.5, 59.99];
        let mut out: Vec<Vec<f64>> = [400, 401, 405, 420].map(|n| vec![f64::NAN; n]).to_vec();
        let [a, b, c, d] = &mut out[..] else {
            unreachable!()
        };
        m.fill_shapes(xs, [a, b, c, d]);
        for (o, x) in out.iter().zip(xs) {
            assert_shape_is_sine(x, &o[..400]);
            assert!(
                o[400..].iter().all(|v| v.is_nan()),
                "x {x}: a mode past the shortest output written"
            );
        }
    }

    /// The step-1 head and the step-8 rest of the recurrence, at lengths below, at and past the head,
    /// at positions where sin 8θ or sin θ is small (the recurrences' worst conditioning).
    #[test]
    fn shape_recurrence_matches_sine() {
        let m = crate::input::reference::small_model(400);
        for len in [1, 7, 16, 17, 24, 400] {
            for x in [29.37, 0.01, 7.5, 7.5001, 30.0, 59.99] {
                let mut s = vec![0.0; len];
                m.fill_shape(x, &mut s);
                assert_shape_is_sine(x, &s);
            }
        }
    }
}
