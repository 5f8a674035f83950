//! Type-level booleans, for the one choice made on units rather than required of them: whether
//! a joint space is its own dual (every joint in the same units).

/// A type-level boolean.
pub trait Bool: 'static {
    /// `Self ∧ B`.
    type And<B: Bool>: Bool;
    /// `A` if `Self` is true, else `B`.
    type Pick<A, B>;
}

/// True.
pub enum True {}
/// False.
pub enum False {}

impl Bool for True {
    type And<B: Bool> = B;
    type Pick<A, B> = A;
}

impl Bool for False {
    type And<B: Bool> = False;
    type Pick<A, B> = B;
}
