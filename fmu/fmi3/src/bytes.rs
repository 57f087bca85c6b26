//! A small little-endian byte codec for [`crate::Slave::save`] / [`crate::Slave::load`]: exact
//! `f64` bits, lengths checked on read (garbage gives [`Error::State`], never a panic or a huge
//! allocation).
use crate::{Error, Result};

/// Appends values to a byte vector.
pub struct Writer<'a>(pub &'a mut Vec<u8>);

impl Writer<'_> {
    pub fn u64(&mut self, v: u64) -> &mut Self {
        self.0.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn f64(&mut self, v: f64) -> &mut Self {
        self.u64(v.to_bits())
    }
    pub fn bool(&mut self, v: bool) -> &mut Self {
        self.0.push(v as u8);
        self
    }
    pub fn f64s(&mut self, v: &[f64]) -> &mut Self {
        self.u64(v.len() as u64);
        for x in v {
            self.f64(*x);
        }
        self
    }
    pub fn bools(&mut self, v: &[bool]) -> &mut Self {
        self.u64(v.len() as u64);
        for x in v {
            self.bool(*x);
        }
        self
    }
    pub fn str(&mut self, s: &str) -> &mut Self {
        self.u64(s.len() as u64);
        self.0.extend_from_slice(s.as_bytes());
        self
    }
}

/// Reads values written by [`Writer`] in the same order.
pub struct Reader<'a>(pub &'a [u8]);

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        if n > self.0.len() {
            return Err(Error::State(format!(
                "truncated: {n} bytes needed, {} left",
                self.0.len()
            )));
        }
        let (a, b) = self.0.split_at(n);
        self.0 = b;
        Ok(a)
    }
    pub fn u64(&mut self) -> Result<u64> {
        let b = self.take(8)?;
        Ok(u64::from_le_bytes(b.try_into().expect("8 bytes")))
    }
    pub fn f64(&mut self) -> Result<f64> {
        self.u64().map(f64::from_bits)
    }
    pub fn bool(&mut self) -> Result<bool> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(Error::State(format!("Boolean byte {b}"))),
        }
    }
    /// A length of elements of `size` bytes each, checked against what is left.
    fn len(&mut self, size: usize) -> Result<usize> {
        let n = self.u64()?;
        if n > (self.0.len() / size) as u64 {
            return Err(Error::State(format!("length {n} exceeds the data")));
        }
        Ok(n as usize)
    }
    pub fn f64s(&mut self) -> Result<Vec<f64>> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    /// Exactly `N` values.
    pub fn f64_array<const N: usize>(&mut self) -> Result<[f64; N]> {
        let v = self.f64s()?;
        v.try_into()
            .map_err(|v: Vec<f64>| Error::State(format!("{} values, expected {N}", v.len())))
    }
    pub fn bool_array<const N: usize>(&mut self) -> Result<[bool; N]> {
        let n = self.len(1)?;
        let v = (0..n).map(|_| self.bool()).collect::<Result<Vec<_>>>()?;
        v.try_into()
            .map_err(|v: Vec<bool>| Error::State(format!("{} flags, expected {N}", v.len())))
    }
    pub fn str(&mut self) -> Result<String> {
        let n = self.len(1)?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|e| Error::State(e.to_string()))
    }
    /// `Err` unless everything was read.
    pub fn finish(&self) -> Result<()> {
        if self.0.is_empty() {
            Ok(())
        } else {
            Err(Error::State(format!("{} trailing bytes", self.0.len())))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_garbage() {
        let mut v = Vec::new();
        Writer(&mut v)
            .f64(-0.0)
            .bool(true)
            .f64s(&[1.0, f64::MIN_POSITIVE])
            .str("ab")
            .bools(&[true, false]);
        let mut r = Reader(&v);
        assert_eq!(r.f64().unwrap().to_bits(), (-0.0f64).to_bits());
        assert!(r.bool().unwrap());
        assert_eq!(r.f64s().unwrap(), vec![1.0, f64::MIN_POSITIVE]);
        assert_eq!(r.str().unwrap(), "ab");
        assert_eq!(r.bool_array::<2>().unwrap(), [true, false]);
        r.finish().unwrap();
        // A huge length is refused without allocating.
        let mut g = Vec::new();
        Writer(&mut g).u64(u64::MAX);
        assert!(Reader(&g).f64s().is_err());
        assert!(Reader(&v[..5]).f64().is_err());
    }
}
