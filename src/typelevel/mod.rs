//! The type-level machinery: exponents, the `Dimension` trait and its name trie, lists of
//! dimensions, booleans and fixed-size storage.
//!
//! Nothing here needs to appear in user code. Users name dimensions by the types of
//! [`crate::dimension`], units spaces by [`crate::space`]'s aliases and the [`shape!`](crate::shape)
//! macro, and write generic code with the bounds [`Dimension`] and [`Shape`](crate::Shape).

pub mod dim;
pub mod exponent;
pub mod list;
pub mod logic;
pub mod storage;

pub use dim::{Dimension, SquareRoot};
pub use exponent::{Even, Exponent, Overflow};
pub use list::{AllDimensionless, Component, List};
pub use storage::{MatrixStorage, Size, VectorStorage};
