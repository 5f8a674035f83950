//! serde support (feature `serde`): quantities, vectors (twists, wrenches, joint vectors),
//! matrices, metrics and Denavit–Hartenberg tables are written with their units and checked
//! on reading.
//!
//! A quantity is `{"value": 0.25, "unit": "m/s"}` (the value in the unit written, SI by
//! default); a vector is the list of its components in that form, a matrix the list of its
//! rows. Reading accepts any unit expression of the right dimension
//! (`{"value": 250, "unit": "mm/s"}`) and rejects a wrong one with the message of
//! [`crate::parse::ParseError`], naming the component or entry. A [`Metric`] is its matrix,
//! checked to be symmetric positive definite on reading; a [`SerialChain`] is
//! `{"convention": "standard", "rows": [{"kind": "revolute", "d": …, "a": …, "theta": …,
//! "alpha": …}, …]}`, checked against the declared joint list on reading.
//!
//! ```
//! # #[cfg(feature = "serde")] {
//! use kinestat::Quantity;
//! use kinestat::dimension::Velocity;
//! let v: Quantity<Velocity> = serde_json::from_str(r#"{"value": 250, "unit": "mm/s"}"#).unwrap();
//! assert!((v.si() - 0.25).abs() < 1e-15);
//! assert_eq!(serde_json::to_string(&v).unwrap(), r#"{"value":0.25,"unit":"m/s"}"#);
//! assert!(serde_json::from_str::<Quantity<Velocity>>(r#"{"value": 1, "unit": "N"}"#).is_err());
//! # }
//! ```

use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::ser::{SerializeSeq, SerializeStruct, Serializer};
use serde::{Deserialize, Serialize};

use crate::chain::{Convention, DhRow, SerialChain};
use crate::dimension::{Dimension, Quantity};
use crate::joint::JointList;
use crate::matrix::{Matrix, MatrixSi};
use crate::metric::Metric;
use crate::parse::{parse_unit, ParseError};
use crate::space::Dual;
use crate::space::Shape;
use crate::typelevel::storage::VectorStorage;
use crate::typelevel::storage::{Length, MatrixStorage};
use crate::units::symbol;
use crate::vector::{Vector, VectorSi};

/// The serialised form of one component: a value and its unit.
#[derive(Serialize, Deserialize)]
struct Written {
    value: f64,
    unit: String,
}

fn write<S: Serializer>(serializer: S, si: f64, exponents: [i8; 7]) -> Result<S::Ok, S::Error> {
    let mut s = serializer.serialize_struct("Quantity", 2)?;
    s.serialize_field("value", &si)?;
    s.serialize_field("unit", &symbol(exponents))?;
    s.end()
}

/// The SI value of a written component, checked against the expected exponents.
fn read(w: &Written, expected: [i8; 7]) -> Result<f64, ParseError> {
    let (factor, exponents) = parse_unit(&w.unit)?;
    if exponents != expected {
        return Err(ParseError::Dimension {
            unit: w.unit.clone(),
            found: symbol(exponents),
            expected: symbol(expected),
        });
    }
    if !w.value.is_finite() {
        return Err(ParseError::Number(w.value.to_string()));
    }
    let si = w.value * factor;
    if !si.is_finite() {
        return Err(ParseError::OutOfRange(format!("{} {}", w.value, w.unit)));
    }
    Ok(si)
}

impl<D: Dimension> Serialize for Quantity<D> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        write(serializer, self.si(), D::EXPONENTS)
    }
}

impl<'de, D: Dimension> Deserialize<'de> for Quantity<D> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let w = Written::deserialize(deserializer)?;
        read(&w, D::EXPONENTS)
            .map(Quantity::from_si)
            .map_err(de::Error::custom)
    }
}

/// One component written with its units.
struct Component(f64, [i8; 7]);

impl Serialize for Component {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        write(serializer, self.0, self.1)
    }
}

impl<S: Dimension, U: Shape> Serialize for Vector<S, U> {
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let values = self.as_si().as_slice();
        let mut seq = serializer.serialize_seq(Some(values.len()))?;
        for (i, v) in values.iter().enumerate() {
            seq.serialize_element(&Component(
                *v,
                Self::component_exponents(i).unwrap_or([0; 7]),
            ))?;
        }
        seq.end()
    }
}

impl<'de, S: Dimension, U: Shape> Deserialize<'de> for Vector<S, U> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        struct Components<S, U: Shape>(core::marker::PhantomData<fn() -> (S, U)>);
        impl<'de, S: Dimension, U: Shape> Visitor<'de> for Components<S, U> {
            type Value = Vector<S, U>;
            fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(
                    f,
                    "a list of {} components, each {{\"value\", \"unit\"}}",
                    U::LEN
                )
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
                let mut si: VectorSi<U> = VectorStorage::zeros();
                for (i, slot) in si.as_mut_slice().iter_mut().enumerate() {
                    let w: Written = seq
                        .next_element()?
                        .ok_or_else(|| de::Error::invalid_length(i, &self))?;
                    let expected = Vector::<S, U>::component_exponents(i).unwrap_or([0; 7]);
                    *slot = read(&w, expected)
                        .map_err(|e| de::Error::custom(format!("component {i}: {e}")))?;
                }
                if seq.next_element::<Written>()?.is_some() {
                    return Err(de::Error::invalid_length(U::LEN + 1, &self));
                }
                Ok(Vector::from_si(si))
            }
        }
        deserializer.deserialize_seq(Components(core::marker::PhantomData))
    }
}

/// A matrix is the list of its rows, each entry written with its units.
impl<K: Dimension, R: Shape, C: Shape> Serialize for Matrix<K, R, C> {
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let si = self.as_si();
        let mut rows = serializer.serialize_seq(Some(R::LEN))?;
        for i in 0..R::LEN {
            let row: Vec<Component> = (0..C::LEN)
                .map(|j| {
                    Component(
                        si.get(i, j).unwrap_or(0.0),
                        Self::entry_exponents(i, j).unwrap_or([0; 7]),
                    )
                })
                .collect();
            rows.serialize_element(&row)?;
        }
        rows.end()
    }
}

impl<'de, K: Dimension, R: Shape, C: Shape> Deserialize<'de> for Matrix<K, R, C> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let rows = Vec::<Vec<Written>>::deserialize(deserializer)?;
        if rows.len() != R::LEN || rows.iter().any(|row| row.len() != C::LEN) {
            return Err(de::Error::custom(format!(
                "expected {} rows of {} entries",
                R::LEN,
                C::LEN
            )));
        }
        let mut si: MatrixSi<R, C> = MatrixStorage::zeros();
        for (i, row) in rows.iter().enumerate() {
            for (j, w) in row.iter().enumerate() {
                let expected = Self::entry_exponents(i, j).unwrap_or([0; 7]);
                let value = read(w, expected)
                    .map_err(|e| de::Error::custom(format!("entry ({i}, {j}): {e}")))?;
                // Column-major storage: entry (i, j) is at i + j·rows.
                if let Some(slot) = si.as_mut_slice().get_mut(i + j * R::LEN) {
                    *slot = value;
                }
            }
        }
        Ok(Matrix::from_si(si))
    }
}

/// A metric is its matrix.
impl<K: Dimension, U: Shape> Serialize for Metric<K, U> {
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        self.matrix().serialize(serializer)
    }
}

/// Read as a matrix, then checked like [`Metric::new`]: not symmetric positive definite is an
/// error.
impl<'de, K: Dimension, U: Shape> Deserialize<'de> for Metric<K, U> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let matrix = Matrix::<K, Dual<U>, U>::deserialize(deserializer)?;
        Metric::new(matrix).map_err(|e| de::Error::custom(format!("not a metric: {e}")))
    }
}

/// The serialised form of a chain.
#[derive(Serialize, Deserialize)]
struct Table {
    convention: Convention,
    rows: Vec<DhRow>,
}

impl<J: JointList> Serialize for SerialChain<J> {
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let mut table = serializer.serialize_struct("Table", 2)?;
        table.serialize_field("convention", &self.convention())?;
        table.serialize_field("rows", self.rows())?;
        table.end()
    }
}

/// Read as a table, then checked like [`SerialChain::new`]: the number of rows and each row's
/// joint kind must be those of `J`, and the parameters finite.
impl<'de, J: JointList> Deserialize<'de> for SerialChain<J> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let table = Table::deserialize(deserializer)?;
        let n = <<J::Shape as Shape>::Len as Length>::N;
        if table.rows.len() != n {
            return Err(de::Error::custom(format!(
                "the table has {} rows, the joint list declares {n} joints",
                table.rows.len()
            )));
        }
        let rows = <<J::Shape as Shape>::Len as Length>::array_from_fn(|k| {
            table.rows.get(k).copied().unwrap_or(DhRow {
                kind: crate::joint::JointKind::Revolute,
                d: Quantity::from_si(0.0),
                a: Quantity::from_si(0.0),
                theta: Quantity::from_si(0.0),
                alpha: Quantity::from_si(0.0),
            })
        });
        SerialChain::new(table.convention, rows).map_err(de::Error::custom)
    }
}
