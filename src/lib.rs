//! kinestat: physically consistent robot kinematics and statics.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod dimension;
pub mod space;
pub mod typelevel;
pub mod units;

pub use dimension::{Dimension, Inv, Prod, Quantity, Quot, Sqrt};
pub use space::{Dual, Shape, Uniform, UniformShape};
pub mod vector;
pub use vector::Vector;
pub mod error;
pub mod inverse;
pub mod matrix;
pub mod metric;
pub use error::LinalgError;
pub use matrix::Matrix;
pub use metric::Metric;
