//! A small, explicit binary encoding for model state (used by the FMU-state serialization):
//! little-endian numbers, no pointers, no padding, every field written in a fixed order, so that
//! bytes written by one process are read by another.
//!
//! A struct defined inside [`crate::codec_struct!`] gets its [`Codec`] from its own field list
//! (a field added to the struct is encoded with nothing else to edit); [`crate::impl_codec!`]
//! implements it for a struct defined elsewhere by listing its fields; enums with fixed integer
//! values are defined with [`crate::int_enum!`].

/// Why bytes could not be decoded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DecodeError(pub String);

/// Reads values back from a byte slice.
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes }
    }

    pub fn take(&mut self, n: usize) -> Result<&'a [u8], DecodeError> {
        if self.bytes.len() < n {
            return Err(DecodeError(format!(
                "truncated: {n} more bytes needed, {} left",
                self.bytes.len()
            )));
        }
        let (head, tail) = self.bytes.split_at(n);
        self.bytes = tail;
        Ok(head)
    }

    pub fn remaining(&self) -> usize {
        self.bytes.len()
    }
}

/// A value with a fixed binary form.
pub trait Codec: Sized {
    fn encode(&self, out: &mut Vec<u8>);
    fn decode(r: &mut Reader) -> Result<Self, DecodeError>;
}

macro_rules! number_codec {
    ($($t:ty),*) => {$(
        impl Codec for $t {
            fn encode(&self, out: &mut Vec<u8>) {
                out.extend_from_slice(&self.to_le_bytes());
            }
            fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
                let b = r.take(std::mem::size_of::<$t>())?;
                Ok(<$t>::from_le_bytes(b.try_into().expect("length checked")))
            }
        }
    )*};
}
number_codec!(f64, u64, i64, u32, i32);

impl Codec for bool {
    fn encode(&self, out: &mut Vec<u8>) {
        out.push(*self as u8);
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        match r.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(DecodeError(format!("bad boolean byte {b}"))),
        }
    }
}

/// The items of a fixed-length sequence, one after the other.
fn encode_items<T: Codec>(items: &[T], out: &mut Vec<u8>) {
    for x in items {
        x.encode(out);
    }
}

/// `n` items decoded one after the other.
fn decode_items<T: Codec>(r: &mut Reader, n: usize) -> Result<Vec<T>, DecodeError> {
    let mut items = Vec::with_capacity(n);
    for _ in 0..n {
        items.push(T::decode(r)?);
    }
    Ok(items)
}

impl<T: Codec, const N: usize> Codec for [T; N] {
    fn encode(&self, out: &mut Vec<u8>) {
        encode_items(self, out);
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        Ok(decode_items(r, N)?
            .try_into()
            .unwrap_or_else(|_| unreachable!("N items were decoded")))
    }
}

/// A large array on the heap: decoded item by item into its allocation, never whole on the stack.
impl<T: Codec, const N: usize> Codec for Box<[T; N]> {
    fn encode(&self, out: &mut Vec<u8>) {
        encode_items(&self[..], out);
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        Ok(decode_items(r, N)?
            .into_boxed_slice()
            .try_into()
            .unwrap_or_else(|_| unreachable!("N items were decoded")))
    }
}

impl<T: Codec> Codec for Option<T> {
    fn encode(&self, out: &mut Vec<u8>) {
        match self {
            None => false.encode(out),
            Some(x) => {
                true.encode(out);
                x.encode(out);
            }
        }
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        Ok(if bool::decode(r)? {
            Some(T::decode(r)?)
        } else {
            None
        })
    }
}

impl<A: Codec, B: Codec> Codec for (A, B) {
    fn encode(&self, out: &mut Vec<u8>) {
        self.0.encode(out);
        self.1.encode(out);
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        Ok((A::decode(r)?, B::decode(r)?))
    }
}

impl<const R: usize, const C: usize> Codec for nalgebra::SMatrix<f64, R, C> {
    fn encode(&self, out: &mut Vec<u8>) {
        for x in self.iter() {
            x.encode(out);
        }
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        let mut m = Self::zeros();
        for x in m.iter_mut() {
            *x = f64::decode(r)?;
        }
        Ok(m)
    }
}

/// Defines a struct with named fields and implements [`Codec`] for it from the same field list:
///
/// ```
/// flexible_joint_common::codec_struct! {
///     /// Doc comments and derives pass through.
///     #[derive(Debug, Clone, PartialEq)]
///     pub struct Gains {
///         /// Proportional gain.
///         pub kp: [f64; 2],
///         pub enabled: bool,
///     }
/// }
/// ```
#[macro_export]
macro_rules! codec_struct {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident {
            $( $(#[$fmeta:meta])* $fvis:vis $field:ident : $ty:ty ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        $vis struct $name {
            $( $(#[$fmeta])* $fvis $field: $ty ),*
        }
        $crate::impl_codec!($name { $($field),* });
    };
}

/// Implements [`Codec`] for a struct by listing its fields: `impl_codec!(Name { a, b, c });`.
#[macro_export]
macro_rules! impl_codec {
    ($name:ident { $($field:ident),* $(,)? }) => {
        impl $crate::codec::Codec for $name {
            #[allow(unused_variables)]
            fn encode(&self, out: &mut Vec<u8>) {
                $( $crate::codec::Codec::encode(&self.$field, out); )*
            }
            #[allow(unused_variables)]
            fn decode(r: &mut $crate::codec::Reader) -> Result<Self, $crate::codec::DecodeError> {
                Ok($name { $( $field: $crate::codec::Codec::decode(r)?, )* })
            }
        }
    };
}

/// Defines a field-less enum whose variants carry fixed integer values, with
/// `From<Enum> for i32`, `TryFrom<i32> for Enum` (the other integers are the error) and its
/// [`Codec`] (the value as a little-endian u32):
/// `int_enum! { pub enum Mode { Off = 0, On = 1 } }`.
#[macro_export]
macro_rules! int_enum {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident {
            $( $(#[$vmeta:meta])* $variant:ident = $value:literal ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        $vis enum $name {
            $( $(#[$vmeta])* $variant ),*
        }
        impl From<$name> for i32 {
            fn from(v: $name) -> i32 {
                match v { $( $name::$variant => $value ),* }
            }
        }
        impl TryFrom<i32> for $name {
            type Error = i32;
            fn try_from(v: i32) -> Result<Self, i32> {
                match v { $( $value => Ok($name::$variant), )* other => Err(other) }
            }
        }
        impl $crate::codec::Codec for $name {
            fn encode(&self, out: &mut Vec<u8>) {
                $crate::codec::Codec::encode(&(i32::from(*self) as u32), out);
            }
            fn decode(r: &mut $crate::codec::Reader) -> Result<Self, $crate::codec::DecodeError> {
                let v = <u32 as $crate::codec::Codec>::decode(r)?;
                <$name>::try_from(v as i32).map_err(|v| {
                    $crate::codec::DecodeError(format!("bad {} {v}", stringify!($name)))
                })
            }
        }
    };
}

/// FNV-1a, 64 bit: the checksum of serialized states (detects corruption, not tampering).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, PartialEq, Clone)]
    struct Sample {
        a: f64,
        b: [i32; 3],
        c: Option<bool>,
        d: nalgebra::Vector3<f64>,
    }
    impl_codec!(Sample { a, b, c, d });

    #[test]
    fn round_trip_and_truncation() {
        let s = Sample {
            a: -1.5e-300,
            b: [1, -2, i32::MAX],
            c: Some(true),
            d: nalgebra::Vector3::new(f64::MIN_POSITIVE, 2.0, -0.0),
        };
        let mut bytes = Vec::new();
        s.encode(&mut bytes);
        assert_eq!(bytes.len(), 8 + 12 + 2 + 24);
        let back = Sample::decode(&mut Reader::new(&bytes)).unwrap();
        assert_eq!(back, s);
        assert_eq!(back.d[2].to_bits(), (-0.0f64).to_bits());
        for cut in 0..bytes.len() {
            assert!(Sample::decode(&mut Reader::new(&bytes[..cut])).is_err());
        }
    }

    crate::int_enum! {
        enum Mode { Off = 0, On = 3 }
    }

    #[test]
    fn integer_enums_convert_both_ways_and_refuse_other_values() {
        assert_eq!(i32::from(Mode::On), 3);
        assert_eq!(Mode::try_from(0), Ok(Mode::Off));
        assert_eq!(Mode::try_from(1), Err(1));
        let mut bytes = Vec::new();
        Mode::On.encode(&mut bytes);
        assert_eq!(Mode::decode(&mut Reader::new(&bytes)), Ok(Mode::On));
        let bad = 2u32.to_le_bytes();
        assert!(Mode::decode(&mut Reader::new(&bad)).is_err());
    }

    #[test]
    fn checksum_changes_with_any_byte() {
        let bytes = b"flexible joint".to_vec();
        let h = fnv1a64(&bytes);
        for i in 0..bytes.len() {
            let mut other = bytes.clone();
            other[i] ^= 1;
            assert_ne!(fnv1a64(&other), h);
        }
    }
}
