//! serde support (feature `serde`): quantities, vectors (twists, wrenches, joint vectors),
//! matrices, metrics and Denavit–Hartenberg tables are written with their units and checked
//! on reading.
//!
//! A quantity is `{"value": 0.25, "unit": "m/s"}` (the value in the unit written, SI by
//! default; a revolute joint's position in `rad`); a vector is the list of its components in
//! that form, a matrix the list of its rows. Data also says where it lives: a twist or a
//! wrench names its frame (`{"frame": "kinestat::catalogue::Scara link 2", "components": […]}`),
//! joint vectors their robot (`{"joints": "kinestat::catalogue::Scara", …}`), a Jacobian both
//! (`"row_frame"`, `"column_joints"`), and a chain its robot; reading into another frame or
//! robot is an error ([`SpaceMismatch`]), so a twist of one arm never comes back as another's.
//! The names written are the types' paths ([`crate::space::Tag::write_identity`]), so a robot
//! of one's own called `Scara` does not read the catalogue's SCARA's data. Reading accepts any unit expression of
//! the right dimension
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

use alloc::format;
use alloc::string::String;
use alloc::string::ToString;
use alloc::vec::Vec;
use serde::de::{self, Deserializer};
use serde::ser::{SerializeStruct, Serializer};
use serde::{Deserialize, Serialize};

use crate::chain::{Convention, DhRow, SerialChain};
use crate::dimension::{Dimension, Quantity};
use crate::joint::JointList;
use crate::matrix::{Matrix, MatrixSi};
use crate::metric::Metric;
use crate::parse::{parse_unit, ParseError};
use crate::robot::{JointVector, Robot, Side};
use crate::screw::{Twist, Wrench};
use crate::space::Dual;
use crate::space::TypedVector;
use crate::space::{Shape, Tag};
use crate::typelevel::storage::VectorStorage;
use crate::typelevel::storage::{MatrixStorage, Size};
use crate::units::symbol;
use crate::vector::Coordinates;
use crate::vector::{component_exponents, VectorSi};

/// The serialised form of one component: a value and its unit.
#[derive(Serialize)]
struct Written {
    value: f64,
    unit: String,
}

/// By hand rather than derived, so that a bare number or a string where a quantity is
/// expected is reported in the user's terms, not as the internal struct's name.
impl<'de> Deserialize<'de> for Written {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        deserializer.deserialize_struct("Quantity", WRITTEN_FIELDS, WrittenVisitor)
    }
}

const WRITTEN_FIELDS: &[&str] = &["value", "unit"];

struct WrittenVisitor;

impl<'de> de::Visitor<'de> for WrittenVisitor {
    type Value = Written;

    fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(r#"a quantity with its unit, such as {"value": 0.25, "unit": "m/s"}"#)
    }

    fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<Written, A::Error> {
        let (mut value, mut unit) = (None, None);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "value" if value.is_none() => value = Some(map.next_value::<f64>()?),
                "unit" if unit.is_none() => unit = Some(map.next_value::<String>()?),
                "value" | "unit" => {
                    return Err(de::Error::custom(format!("field `{key}` given twice")))
                }
                other => return Err(de::Error::unknown_field(other, WRITTEN_FIELDS)),
            }
        }
        Ok(Written {
            value: value.ok_or_else(|| de::Error::missing_field("value"))?,
            unit: unit.ok_or_else(|| de::Error::missing_field("unit"))?,
        })
    }

    // Formats that write structs as sequences (bincode, postcard): value, then unit.
    fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Written, A::Error> {
        let value = seq
            .next_element::<f64>()?
            .ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let unit = seq
            .next_element::<String>()?
            .ok_or_else(|| de::Error::invalid_length(1, &self))?;
        Ok(Written { value, unit })
    }
}

fn write<S: Serializer>(serializer: S, si: f64, exponents: [i8; 7]) -> Result<S::Ok, S::Error> {
    let mut s = serializer.serialize_struct("Quantity", 2)?;
    s.serialize_field("value", &si)?;
    s.serialize_field("unit", &symbol(exponents).to_string())?;
    s.end()
}

/// The SI value of a written component, checked against the expected exponents.
fn read(w: &Written, expected: [i8; 7]) -> Result<f64, ParseError> {
    let (factor, exponents) = parse_unit(&w.unit)?;
    if exponents != expected {
        return Err(ParseError::Dimension {
            unit: w.unit.clone(),
            found: symbol(exponents).to_string(),
            expected: symbol(expected).to_string(),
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
struct Component(f64, [i8; 7], bool);

impl Serialize for Component {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        if self.2 && self.1 == [0; 7] {
            // A revolute joint's position: an angle, written in radians.
            let mut s = serializer.serialize_struct("Quantity", 2)?;
            s.serialize_field("value", &self.0)?;
            s.serialize_field("unit", "rad")?;
            s.end()
        } else {
            write(serializer, self.0, self.1)
        }
    }
}

/// Serialized data was written in another frame or joint space than the type it is read
/// into: a twist of `Link<Scara, 2>` read as a twist of `Link<Rrrp2, 2>`, or joint rates of
/// one robot read as another's. Reported through serde's error as this message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpaceMismatch {
    /// `"frame"` or `"joints"`, and `"row "` / `"column "` before it for a matrix.
    pub what: String,
    /// The name the type expects.
    pub expected: String,
    /// The name the data gives, if any.
    pub found: Option<String>,
}

impl core::fmt::Display for SpaceMismatch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match &self.found {
            Some(found) => write!(
                f,
                "written in {} \"{found}\", read as {} \"{}\"",
                self.what, self.what, self.expected
            ),
            None => write!(
                f,
                "no {} given: expected {} \"{}\"",
                self.what, self.what, self.expected
            ),
        }
    }
}

impl core::error::Error for SpaceMismatch {}

/// Checks a written tag against the one a shape expects.
fn check_tag<U: Shape>(prefix: &str, found: Option<&String>) -> Result<(), SpaceMismatch> {
    match U::tag() {
        None => Ok(()),
        Some(tag) if found != Some(&tag.identity().to_string()) => Err(SpaceMismatch {
            what: format!("{prefix}{}", tag.kind()),
            expected: tag.identity().to_string(),
            found: found.cloned(),
        }),
        Some(_) => Ok(()),
    }
}

/// The tag fields written with a tagged vector or matrix.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TaggedVector {
    frame: Option<String>,
    joints: Option<String>,
    components: Vec<Written>,
}

/// A vector is the list of its components; a vector of a frame or a robot's joint space is
/// `{"frame": "kinestat::catalogue::Scara link 2", "components": [...]}` or
/// `{"joints": "kinestat::catalogue::Scara", "components": [...]}`: the tag's written
/// identity, its type's path, so that two robots of one name do not read each other's data.
fn serialize_vector<V: TypedVector, Se: Serializer>(
    v: &V,
    serializer: Se,
) -> Result<Se::Ok, Se::Error> {
    type U<V> = <V as TypedVector>::Shape;
    let values = v.as_si().as_slice();
    let components: Vec<Component> = values
        .iter()
        .enumerate()
        .map(|(i, x)| {
            Component(
                *x,
                component_exponents::<V::Scale, U<V>>(i).unwrap_or([0; 7]),
                U::<V>::is_angle(i),
            )
        })
        .collect();
    match U::<V>::tag() {
        None => components.serialize(serializer),
        Some(tag) => {
            let mut s = serializer.serialize_struct("Vector", 2)?;
            let name = tag.identity().to_string();
            match tag.kind() {
                "joints" => s.serialize_field("joints", &name)?,
                _ => s.serialize_field("frame", &name)?,
            }
            s.serialize_field("components", &components)?;
            s.end()
        }
    }
}

fn deserialize_vector<'de, V: TypedVector, De: Deserializer<'de>>(
    deserializer: De,
) -> Result<V, De::Error> {
    type U<V> = <V as TypedVector>::Shape;
    let components = match U::<V>::tag() {
        None => Vec::<Written>::deserialize(deserializer)?,
        Some(tag) => {
            let t = TaggedVector::deserialize(deserializer)?;
            let found = if tag.kind() == "joints" {
                t.joints
            } else {
                t.frame
            };
            check_tag::<U<V>>("", found.as_ref()).map_err(de::Error::custom)?;
            t.components
        }
    };
    if components.len() != U::<V>::LEN {
        return Err(de::Error::custom(format!(
            "expected {} components, found {}",
            U::<V>::LEN,
            components.len()
        )));
    }
    let mut si: VectorSi<U<V>> = VectorStorage::zeros();
    for (i, (slot, w)) in si.as_mut_slice().iter_mut().zip(&components).enumerate() {
        let expected = component_exponents::<V::Scale, U<V>>(i).unwrap_or([0; 7]);
        *slot = read(w, expected).map_err(|e| de::Error::custom(format!("component {i}: {e}")))?;
    }
    Ok(V::from_si(si))
}

/// Serde for each kind of vector, by the two functions above.
macro_rules! serde_vector {
    ($name:ident<$($p:ident: $b:path),*>) => {
        impl<$($p: $b),*> Serialize for $name<$($p),*> {
            fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
                serialize_vector(self, serializer)
            }
        }
        impl<'de, $($p: $b),*> Deserialize<'de> for $name<$($p),*> {
            fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
                deserialize_vector(deserializer)
            }
        }
    };
}
serde_vector!(Coordinates<S: Dimension, U: Shape>);
serde_vector!(Twist<F: Tag, S: Dimension>);
serde_vector!(Wrench<F: Tag, S: Dimension>);
serde_vector!(JointVector<R: Robot, S: Dimension, J: Side>);

/// The tag fields written with a matrix of tagged spaces.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TaggedMatrix {
    row_frame: Option<String>,
    row_joints: Option<String>,
    column_frame: Option<String>,
    column_joints: Option<String>,
    rows: Vec<Vec<Written>>,
}

/// A matrix is the list of its rows, each entry written with its units; a matrix between
/// tagged spaces names them: a Jacobian is
/// `{"row_frame": "kinestat::catalogue::Scara link 0", "column_joints":
/// "kinestat::catalogue::Scara", "rows": [...]}`.
impl<K: Dimension, R: Shape, C: Shape> Serialize for Matrix<K, R, C> {
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let si = self.as_si();
        let rows: Vec<Vec<Component>> = (0..R::LEN)
            .map(|i| {
                (0..C::LEN)
                    .map(|j| {
                        Component(
                            si.get(i, j).unwrap_or(0.0),
                            Self::entry_exponents(i, j).unwrap_or([0; 7]),
                            false,
                        )
                    })
                    .collect()
            })
            .collect();
        if R::tag().is_none() && C::tag().is_none() {
            return rows.serialize(serializer);
        }
        let mut s = serializer.serialize_struct("Matrix", 3)?;
        if let Some(tag) = R::tag() {
            let name = tag.identity().to_string();
            match tag.kind() {
                "joints" => s.serialize_field("row_joints", &name)?,
                _ => s.serialize_field("row_frame", &name)?,
            }
        }
        if let Some(tag) = C::tag() {
            let name = tag.identity().to_string();
            match tag.kind() {
                "joints" => s.serialize_field("column_joints", &name)?,
                _ => s.serialize_field("column_frame", &name)?,
            }
        }
        s.serialize_field("rows", &rows)?;
        s.end()
    }
}

impl<'de, K: Dimension, R: Shape, C: Shape> Deserialize<'de> for Matrix<K, R, C> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let rows = if R::tag().is_none() && C::tag().is_none() {
            Vec::<Vec<Written>>::deserialize(deserializer)?
        } else {
            let t = TaggedMatrix::deserialize(deserializer)?;
            let pick = |tag: Option<crate::space::TagName>, frame, joints| match tag {
                Some(tag) if tag.kind() == "joints" => joints,
                _ => frame,
            };
            let row = pick(R::tag(), t.row_frame, t.row_joints);
            let column = pick(C::tag(), t.column_frame, t.column_joints);
            check_tag::<R>("row ", row.as_ref()).map_err(de::Error::custom)?;
            check_tag::<C>("column ", column.as_ref()).map_err(de::Error::custom)?;
            t.rows
        };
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
#[serde(deny_unknown_fields)]
struct Table {
    #[serde(default)]
    robot: Option<String>,
    convention: Convention,
    rows: Vec<DhRow>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    tool: Option<ToolPose>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    limits: Option<Limits>,
}

/// A tool's pose in the last link frame: a translation in m and a unit quaternion
/// `[w, x, y, z]`.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ToolPose {
    translation_m: [f64; 3],
    rotation_wxyz: [f64; 4],
}

/// Joint limits in SI (rad or m, rad/s or m/s, N·m or N), `null` for none.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Limits {
    lower: Vec<Option<f64>>,
    upper: Vec<Option<f64>>,
    velocity: Vec<Option<f64>>,
    effort: Vec<Option<f64>>,
}

fn written(values: &[f64]) -> Vec<Option<f64>> {
    values.iter().map(|v| v.is_finite().then_some(*v)).collect()
}

/// A chain is `{"robot": "kinestat::catalogue::Scara", "convention": …, "rows": […]}` (the
/// robot's written identity, [`crate::space::Tag::write_identity`]), with `"tool"` and
/// `"limits"` when it has them. On reading, `"robot"` may be left out (a description of an
/// arm, not yet of one robot); if it is given, it must be the identity of the robot read into.
impl<R: Robot> Serialize for SerialChain<R> {
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let tool = self.tool_transform();
        let q = tool.rotation.quaternion();
        let limits = self.limits();
        let table = Table {
            robot: Some(crate::space::TagName::of::<R>().identity().to_string()),
            convention: self.convention(),
            rows: self.rows().to_vec(),
            tool: (tool != nalgebra::Isometry3::identity()).then(|| ToolPose {
                translation_m: tool.translation.vector.into(),
                rotation_wxyz: [q.w, q.i, q.j, q.k],
            }),
            limits: (*limits != crate::limits::JointLimits::unlimited()).then(|| Limits {
                lower: written(limits.lower().as_si_slice()),
                upper: written(limits.upper().as_si_slice()),
                velocity: written(limits.velocity().as_si_slice()),
                effort: written(limits.effort().as_si_slice()),
            }),
        };
        table.serialize(serializer)
    }
}

/// Read as a table, then checked like [`SerialChain::new`]: the number of rows and each row's
/// joint kind must be those of `J`, and the parameters finite; a tool like
/// [`SerialChain::with_tool`] (a rotation that is not a unit quaternion is an error), limits
/// like [`JointLimits::new`](crate::limits::JointLimits::new).
impl<'de, R: Robot> Deserialize<'de> for SerialChain<R> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let table = Table::deserialize(deserializer)?;
        if let Some(found) = table
            .robot
            .filter(|name| *name != crate::space::TagName::of::<R>().identity().to_string())
        {
            return Err(de::Error::custom(SpaceMismatch {
                what: "robot".into(),
                expected: crate::space::TagName::of::<R>().identity().to_string(),
                found: Some(found),
            }));
        }
        let n = <<<R::Joints as JointList>::Shape as Shape>::Len as Size>::N;
        if table.rows.len() != n {
            return Err(de::Error::custom(format!(
                "the table has {} rows, the joint list declares {n} joints",
                table.rows.len()
            )));
        }
        let rows = <<<R::Joints as JointList>::Shape as Shape>::Len as Size>::array_from_fn(|k| {
            table.rows.get(k).copied().unwrap_or(DhRow {
                kind: crate::joint::JointKind::Revolute,
                d: Quantity::from_si(0.0),
                a: Quantity::from_si(0.0),
                theta: Quantity::from_si(0.0),
                alpha: Quantity::from_si(0.0),
            })
        });
        let mut chain = SerialChain::new(table.convention, rows).map_err(de::Error::custom)?;
        if let Some(tool) = table.tool {
            let [w, x, y, z] = tool.rotation_wxyz;
            let q = nalgebra::Quaternion::new(w, x, y, z);
            if !((q.norm() - 1.0).abs() <= 1e-9) {
                return Err(de::Error::custom(format!(
                    "the tool's rotation [{w}, {x}, {y}, {z}] is not a unit quaternion"
                )));
            }
            let pose = nalgebra::Isometry3::from_parts(
                nalgebra::Translation3::from(nalgebra::Vector3::from(tool.translation_m)),
                nalgebra::UnitQuaternion::from_quaternion(q),
            );
            chain = chain.with_tool(pose).map_err(de::Error::custom)?;
        }
        if let Some(limits) = table.limits {
            let read = |values: &[Option<f64>], none: f64, what: &str| {
                if values.len() != n {
                    return Err(de::Error::custom(format!(
                        "the {what} limits have {} values, the joint list declares {n} joints",
                        values.len()
                    )));
                }
                Ok(crate::robot::JointPositions::<R>::from_si_fn(|i| {
                    values.get(i).copied().flatten().unwrap_or(none)
                }))
            };
            let (lower, upper) = (
                read(&limits.lower, f64::NEG_INFINITY, "lower")?,
                read(&limits.upper, f64::INFINITY, "upper")?,
            );
            let (velocity, effort) = (
                read(&limits.velocity, f64::INFINITY, "velocity")?,
                read(&limits.effort, f64::INFINITY, "effort")?,
            );
            let limits = crate::limits::JointLimits::new(lower, upper)
                .and_then(|l| {
                    l.with_velocity(crate::robot::JointRates::from_si_fn(|i| {
                        velocity.as_si_slice().get(i).copied().unwrap_or(f64::NAN)
                    }))
                })
                .and_then(|l| {
                    l.with_effort(crate::robot::JointForces::<R>::from_si_fn(|i| {
                        effort.as_si_slice().get(i).copied().unwrap_or(f64::NAN)
                    }))
                })
                .map_err(de::Error::custom)?;
            chain = chain.with_limits(limits);
        }
        Ok(chain)
    }
}
