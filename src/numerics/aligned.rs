//! f64 buffers that start on a cache line, for the buffers the SIMD loops stream through. The
//! allocator aligns to 16 bytes, so from an arbitrary start every other 32-byte AVX load of a
//! buffer straddles two cache lines; aligning the right-hand side's work buffers, the per-mode
//! constants and the integrators' stage buffers (with the sine transform writing its rows in place)
//! took a thesis step from 9.33 to 9.19 µs (minimum of 40 alternated rounds).
use std::ops::{Deref, DerefMut};

/// Lanes per cache line.
const LINE: usize = 8;

/// One cache line of f64s.
#[derive(Debug, Clone, Copy)]
#[repr(C, align(64))]
struct Line([f64; LINE]);

/// `len` f64s starting on a cache line, used as a slice.
#[derive(Debug, Clone, Default)]
pub(crate) struct Buffer {
    lines: Vec<Line>,
    len: usize,
}

impl Buffer {
    /// `len` zeros.
    pub(crate) fn zeros(len: usize) -> Self {
        Self {
            lines: vec![Line([0.0; LINE]); len.div_ceil(LINE)],
            len,
        }
    }
}

impl FromIterator<f64> for Buffer {
    fn from_iter<I: IntoIterator<Item = f64>>(iter: I) -> Self {
        let v: Vec<f64> = iter.into_iter().collect();
        let mut b = Self::zeros(v.len());
        b.copy_from_slice(&v);
        b
    }
}

impl Deref for Buffer {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        // SAFETY: `Line` is repr(C) around [f64; LINE] with no padding (size 64 = 8 f64), so the
        // lines are `lines.len() · LINE ≥ len` contiguous, initialised f64s.
        unsafe { std::slice::from_raw_parts(self.lines.as_ptr().cast::<f64>(), self.len) }
    }
}

impl DerefMut for Buffer {
    fn deref_mut(&mut self) -> &mut [f64] {
        // SAFETY: as in `deref`, borrowed mutably.
        unsafe { std::slice::from_raw_parts_mut(self.lines.as_mut_ptr().cast::<f64>(), self.len) }
    }
}

impl<'a> IntoIterator for &'a Buffer {
    type Item = &'a f64;
    type IntoIter = std::slice::Iter<'a, f64>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl<'a> IntoIterator for &'a mut Buffer {
    type Item = &'a mut f64;
    type IntoIter = std::slice::IterMut<'a, f64>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter_mut()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_on_a_cache_line_and_holds_its_values() {
        for len in [0, 1, 7, 8, 9, 100, 617] {
            let mut b = Buffer::zeros(len);
            assert_eq!(b.len(), len);
            assert!(b.iter().all(|&v| v == 0.0));
            assert_eq!(b.as_ptr() as usize % 64, 0, "len {len}");
            b.iter_mut().enumerate().for_each(|(i, v)| *v = i as f64);
            let c: Buffer = b.iter().copied().collect();
            assert_eq!(&c[..], &b[..]);
            assert_eq!(c.as_ptr() as usize % 64, 0);
        }
    }
}
