//! FMU state snapshots: an in-memory `Clone` of the instance's model state, and its
//! serialised form — explicit, versioned, GUID-tagged, little-endian and free of pointers,
//! so it restores in another process.

use std::fmt;

/// Tag of a serialized FMU state of this layer (the GUID after it names the model).
pub const MAGIC: &[u8; 8] = b"FMI2STAT";
pub const FORMAT_VERSION: u32 = 4;

#[derive(Clone, Debug, PartialEq)]
pub enum SnapshotError {
    Truncated,
    BadMagic,
    Version(u32),
    Guid(String),
    Invalid(String),
    TrailingBytes(usize),
    /// The CRC-32 trailer does not match the bytes: the state was corrupted.
    Checksum,
}

impl fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SnapshotError::Truncated => write!(f, "the serialized FMU state is truncated"),
            SnapshotError::BadMagic => {
                write!(f, "the bytes are not a serialized state of this FMU")
            }
            SnapshotError::Version(v) => write!(
                f,
                "serialized state format version {v} is not supported (expected {FORMAT_VERSION})"
            ),
            SnapshotError::Guid(g) => {
                write!(f, "the serialized state belongs to another FMU (GUID {g})")
            }
            SnapshotError::Invalid(m) => write!(f, "invalid serialized state: {m}"),
            SnapshotError::Checksum => write!(
                f,
                "the serialized state is corrupt (its CRC-32 checksum does not match)"
            ),
            SnapshotError::TrailingBytes(n) => {
                write!(f, "{n} unexpected bytes after the serialized state")
            }
        }
    }
}

/// Little-endian encoder.
#[derive(Default, Debug)]
pub struct Writer {
    pub buf: Vec<u8>,
}

impl Writer {
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }
    pub fn u32(&mut self, v: u32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    pub fn bool(&mut self, v: bool) {
        self.u8(u8::from(v));
    }
    pub fn f64s(&mut self, v: &[f64]) {
        v.iter().for_each(|&x| self.f64(x));
    }
    pub fn bytes(&mut self, v: &[u8]) {
        self.u64(v.len() as u64);
        self.buf.extend_from_slice(v);
    }
}

/// Little-endian decoder over a byte slice.
pub struct Reader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Reader { data, pos: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], SnapshotError> {
        let end = self.pos.checked_add(n).ok_or(SnapshotError::Truncated)?;
        let s = self
            .data
            .get(self.pos..end)
            .ok_or(SnapshotError::Truncated)?;
        self.pos = end;
        Ok(s)
    }
    pub fn u8(&mut self) -> Result<u8, SnapshotError> {
        Ok(self.take(1)?[0])
    }
    pub fn u32(&mut self) -> Result<u32, SnapshotError> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    pub fn u64(&mut self) -> Result<u64, SnapshotError> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    pub fn f64(&mut self) -> Result<f64, SnapshotError> {
        Ok(f64::from_bits(self.u64()?))
    }
    pub fn bool(&mut self) -> Result<bool, SnapshotError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(SnapshotError::Invalid(format!("boolean byte {v}"))),
        }
    }
    pub fn f64s<const N: usize>(&mut self) -> Result<[f64; N], SnapshotError> {
        let mut out = [0.0; N];
        for v in out.iter_mut() {
            *v = self.f64()?;
        }
        Ok(out)
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], SnapshotError> {
        let n = self.u64()?;
        let n = usize::try_from(n).map_err(|_| SnapshotError::Truncated)?;
        self.take(n)
    }
    pub fn remaining(&self) -> usize {
        self.data.len() - self.pos
    }
}

/// Writes the header: magic, format version, GUID.
pub fn write_header(w: &mut Writer, guid: &str) {
    w.buf.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.bytes(guid.as_bytes());
}

/// Checks the header.
pub fn read_header(r: &mut Reader, guid: &str) -> Result<(), SnapshotError> {
    if r.take(8).map_err(|_| SnapshotError::BadMagic)? != MAGIC {
        return Err(SnapshotError::BadMagic);
    }
    let v = r.u32()?;
    if v != FORMAT_VERSION {
        return Err(SnapshotError::Version(v));
    }
    let g = r.bytes()?;
    if g != guid.as_bytes() {
        return Err(SnapshotError::Guid(String::from_utf8_lossy(g).into_owned()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_rejections() {
        let mut w = Writer::default();
        write_header(&mut w, "{abc}");
        w.f64(-0.5);
        w.u64(7);
        w.bool(true);
        let bytes = w.buf.clone();
        let mut r = Reader::new(&bytes);
        read_header(&mut r, "{abc}").unwrap();
        assert_eq!(r.f64().unwrap(), -0.5);
        assert_eq!(r.u64().unwrap(), 7);
        assert!(r.bool().unwrap());
        assert_eq!(r.remaining(), 0);
        assert_eq!(
            read_header(&mut Reader::new(&bytes), "{xyz}"),
            Err(SnapshotError::Guid("{abc}".into()))
        );
        assert_eq!(
            read_header(&mut Reader::new(&bytes[..5]), "{abc}"),
            Err(SnapshotError::BadMagic)
        );
        let mut r = Reader::new(&bytes[..bytes.len() - 3]);
        read_header(&mut r, "{abc}").unwrap();
        r.f64().unwrap();
        assert_eq!(r.u64(), Err(SnapshotError::Truncated));
        let mut bad = bytes.clone();
        bad[8] = 9;
        assert_eq!(
            read_header(&mut Reader::new(&bad), "{abc}"),
            Err(SnapshotError::Version(9))
        );
    }
}
