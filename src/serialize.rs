//! serde support (feature `serde`): quantities and vectors are written with their units and
//! checked on reading.
//!
//! A quantity is `{"value": 0.25, "unit": "m/s"}` (the value in the unit written, SI by
//! default); a vector is the list of its components in that form. Reading accepts any unit
//! expression of the right dimension (`{"value": 250, "unit": "mm/s"}`) and rejects a wrong
//! one with the message of [`crate::parse::ParseError`].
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

use crate::dimension::{Dimension, Quantity};
use crate::parse::{parse_unit, ParseError};
use crate::space::Shape;
use crate::typelevel::storage::VectorStorage;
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
    Ok(w.value * factor)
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
