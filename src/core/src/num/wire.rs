//! Serde helpers for numbers JSON cannot carry as they are: a non-finite `f64` (JSON has no NaN;
//! serde_json writes `null`, which does not read back) and the complex Floquet multipliers. The
//! page's workers send results as JSON (issue 20), and a diverged sweep speed's amplitude is NaN.

/// A `f64` that may be NaN or infinite: finite values as JSON numbers (exact round trip),
/// the others as the strings `"NaN"`, `"inf"`, `"-inf"`. Use as `#[serde(with = "crate::num::wire::f64_any")]`.
pub mod f64_any {
    use serde::de::{self, Visitor};
    use serde::{Deserializer, Serializer};
    use std::fmt;

    /// Writes `x`.
    pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
        if x.is_finite() {
            s.serialize_f64(*x)
        } else if x.is_nan() {
            s.serialize_str("NaN")
        } else if *x > 0.0 {
            s.serialize_str("inf")
        } else {
            s.serialize_str("-inf")
        }
    }

    struct AnyF64;

    impl Visitor<'_> for AnyF64 {
        type Value = f64;
        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str("a number, or \"NaN\", \"inf\", \"-inf\"")
        }
        fn visit_f64<E: de::Error>(self, v: f64) -> Result<f64, E> {
            Ok(v)
        }
        fn visit_i64<E: de::Error>(self, v: i64) -> Result<f64, E> {
            Ok(v as f64)
        }
        fn visit_u64<E: de::Error>(self, v: u64) -> Result<f64, E> {
            Ok(v as f64)
        }
        fn visit_unit<E: de::Error>(self) -> Result<f64, E> {
            Ok(f64::NAN)
        }
        fn visit_str<E: de::Error>(self, v: &str) -> Result<f64, E> {
            match v {
                "NaN" => Ok(f64::NAN),
                "inf" => Ok(f64::INFINITY),
                "-inf" => Ok(f64::NEG_INFINITY),
                other => Err(E::custom(format!("not a number: {other:?}"))),
            }
        }
    }

    /// Reads what [`serialize`] wrote (and `null` as NaN).
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        d.deserialize_any(AnyF64)
    }
}

/// Complex numbers as `[re, im]` pairs. Use as `#[serde(with = "crate::num::wire::complex_vec")]`.
pub mod complex_vec {
    use nalgebra::Complex;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Writes the numbers as pairs.
    pub fn serialize<S: Serializer>(v: &[Complex<f64>], s: S) -> Result<S::Ok, S::Error> {
        let pairs: Vec<[f64; 2]> = v.iter().map(|c| [c.re, c.im]).collect();
        pairs.serialize(s)
    }

    /// Reads the pairs.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Complex<f64>>, D::Error> {
        let pairs = Vec::<[f64; 2]>::deserialize(d)?;
        Ok(pairs
            .into_iter()
            .map(|[re, im]| Complex::new(re, im))
            .collect())
    }
}

/// A dense matrix as `{"rows": r, "cols": c, "data": [column-major]}`. Use as
/// `#[serde(with = "crate::num::wire::matrix")]`.
pub mod matrix {
    use nalgebra::DMatrix;
    use serde::{Deserialize, Deserializer, Serialize, Serializer, de::Error};

    #[derive(Serialize, Deserialize)]
    struct Wire {
        rows: usize,
        cols: usize,
        data: Vec<f64>,
    }

    /// Writes the matrix.
    pub fn serialize<S: Serializer>(m: &DMatrix<f64>, s: S) -> Result<S::Ok, S::Error> {
        Wire {
            rows: m.nrows(),
            cols: m.ncols(),
            data: m.as_slice().to_vec(),
        }
        .serialize(s)
    }

    /// Reads it back (its size checked against its data).
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<DMatrix<f64>, D::Error> {
        let w = Wire::deserialize(d)?;
        if w.rows.checked_mul(w.cols) != Some(w.data.len()) {
            return Err(D::Error::custom(format!(
                "a {} × {} matrix with {} numbers",
                w.rows,
                w.cols,
                w.data.len()
            )));
        }
        Ok(DMatrix::from_vec(w.rows, w.cols, w.data))
    }
}
