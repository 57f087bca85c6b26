//! The revolution monitor: per-revolution peak and velocity change of the measured acceleration.
use super::*;
use crate::input::units::STANDARD_GRAVITY_M_S2;

/// The two indicator features of one window of sensor samples.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Features {
    /// Peak |acceleration| (g).
    pub peak_accel_g: f64,
    /// Peak-to-peak of the integrated acceleration (m/s).
    pub velocity_change_m_s: f64,
}

impl Features {
    pub fn get(&self, feature: Feature) -> f64 {
        match feature {
            Feature::PeakAccel => self.peak_accel_g,
            Feature::VelocityChange => self.velocity_change_m_s,
        }
    }
}

/// Running features of one window.
#[derive(Debug, Clone, Copy, Default)]
struct Window {
    peak_m_s2: f64,
    velocity_m_s: f64,
    low_m_s: f64,
    high_m_s: f64,
}

impl Window {
    fn features(&self) -> Features {
        Features {
            peak_accel_g: self.peak_m_s2 / STANDARD_GRAVITY_M_S2,
            velocity_change_m_s: self.high_m_s - self.low_m_s,
        }
    }
}

/// On-board feature extraction from an acceleration stream, per wheel revolution: two windows of one
/// revolution, staggered by half a revolution, so a strike shorter than half a revolution lies whole
/// in one of any two consecutive windows (a single window would cut some strikes in two). Every half
/// revolution the window that completes one revolution closes, and the reported features are the
/// larger of the last two closed windows'. The velocity is the acceleration integrated from the
/// window's start (an ideal sensor has no offset to drift; the strike lasts milliseconds).
#[derive(Debug, Clone, Default)]
pub struct RevolutionMonitor {
    windows: [Window; 2],
    closed: [Features; 2],
    /// Time into the current half revolution (s) and half revolutions completed.
    elapsed_s: f64,
    halves: u64,
}

impl RevolutionMonitor {
    /// The monitor's state as numbers (for saving a co-simulation state): both windows, both closed
    /// features, the time into the half revolution and the half revolutions completed.
    pub fn to_values(&self) -> [f64; 14] {
        let w = |k: usize| self.windows[k];
        let c = |k: usize| self.closed[k];
        [
            w(0).peak_m_s2,
            w(0).velocity_m_s,
            w(0).low_m_s,
            w(0).high_m_s,
            w(1).peak_m_s2,
            w(1).velocity_m_s,
            w(1).low_m_s,
            w(1).high_m_s,
            c(0).peak_accel_g,
            c(0).velocity_change_m_s,
            c(1).peak_accel_g,
            c(1).velocity_change_m_s,
            self.elapsed_s,
            self.halves as f64,
        ]
    }

    /// The monitor of [`RevolutionMonitor::to_values`].
    pub fn from_values(v: [f64; 14]) -> Self {
        let w = |k: usize| Window {
            peak_m_s2: v[4 * k],
            velocity_m_s: v[4 * k + 1],
            low_m_s: v[4 * k + 2],
            high_m_s: v[4 * k + 3],
        };
        let c = |k: usize| Features {
            peak_accel_g: v[8 + 2 * k],
            velocity_change_m_s: v[9 + 2 * k],
        };
        Self {
            windows: [w(0), w(1)],
            closed: [c(0), c(1)],
            elapsed_s: v[12],
            halves: v[13] as u64,
        }
    }

    /// Feeds `accel_m_s2` held over `h_s`; `revolution_s` is the current revolution period (2πR/v,
    /// infinite at standstill). Returns the features when a window closes.
    pub fn update(&mut self, accel_m_s2: f64, h_s: f64, revolution_s: f64) -> Option<Features> {
        for w in &mut self.windows {
            w.peak_m_s2 = w.peak_m_s2.max(accel_m_s2.abs());
            w.velocity_m_s += accel_m_s2 * h_s;
            w.low_m_s = w.low_m_s.min(w.velocity_m_s);
            w.high_m_s = w.high_m_s.max(w.velocity_m_s);
        }
        self.elapsed_s += h_s;
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // a NaN speed must not close the window
        if !(self.elapsed_s >= 0.5 * revolution_s) {
            return None;
        }
        self.elapsed_s = 0.0;
        self.halves += 1;
        // Window k mod 2 has run a full revolution (window 1 is first restarted after half of one).
        let k = (self.halves % 2) as usize;
        let done = std::mem::take(&mut self.windows[k]);
        if self.halves == 1 {
            return None;
        }
        self.closed[k] = done.features();
        let [a, b] = self.closed;
        Some(Features {
            peak_accel_g: a.peak_accel_g.max(b.peak_accel_g),
            velocity_change_m_s: a.velocity_change_m_s.max(b.velocity_change_m_s),
        })
    }
}
