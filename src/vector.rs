//! Typed vectors: components in SI, units space `(S, U)` in the type.

use core::fmt;
use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

use crate::dimension::{Dimension, Prod, Quantity, Quot};
use crate::gates::{Pairing, SameScale, SameSpace};
use crate::space::{Dual, Normalize, Shape, Uniform};
use crate::typelevel::list::Component;
use crate::typelevel::storage::{Size, VectorStorage};
use crate::units::UnitSystem;

/// The storage of a vector of shape `U`: `SVector<f64, N>`.
pub type VectorSi<U> = <<U as Shape>::Len as Size>::Vector;
/// `[f64; N]` for a vector of shape `U`.
pub type ArraySi<U> = <<U as Shape>::Len as Size>::Array<f64>;

/// A vector in the units space of scale `S` and shape `U`: component `i` has units
/// `S · Uᵢ`. Values are stored in SI in an nalgebra `SVector`; the type costs nothing.
///
/// ```
/// use kinestat::Vector;
/// use kinestat::units::{m, s};
/// // The polynomial coefficients of the fit example: m, m/s, m/s².
/// let x = Vector::from_components((3.0 * m, 2.0 * m / s, -1.0 * m / s / s));
/// assert_eq!(x.get::<1>(), 2.0 * m / s);
/// assert_eq!(x.to_string(), "[3 m, 2 m/s, -1 m/s²]");
/// ```
#[repr(transparent)]
pub struct Vector<S, U: Shape> {
    si: VectorSi<U>,
    space: PhantomData<fn() -> S>,
}

/// Building vectors from tuples of quantities: the units space is read off the components.
pub trait Components {
    /// The scale: the dimension of the first component.
    type Scale: Dimension;
    /// The shape: each component's dimension divided by the first's.
    type Shape: Shape;
    /// The SI values.
    fn into_si(self) -> VectorSi<Self::Shape>;
}

macro_rules! components {
    ($n:literal; $($d:ident $q:ident),+) => {
        impl<$($d: Dimension),+> Components for ($(Quantity<$d>,)+)
        where
            components!(@list $($d),+): Normalize,
            <components!(@list $($d),+) as Normalize>::Shape:
                Shape<Len = nalgebra::Const<$n>>,
        {
            type Scale = <components!(@list $($d),+) as Normalize>::Scale;
            type Shape = <components!(@list $($d),+) as Normalize>::Shape;
            #[inline(always)]
            fn into_si(self) -> VectorSi<Self::Shape> {
                let ($($q,)+) = self;
                nalgebra::SVector::<f64, $n>::from([$($q.si()),+])
            }
        }
    };
    (@list $($d:ident),*) => { ($($d,)*) };
}
components!(1; D0 q0);
components!(2; D0 q0, D1 q1);
components!(3; D0 q0, D1 q1, D2 q2);
components!(4; D0 q0, D1 q1, D2 q2, D3 q3);
components!(5; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4);
components!(6; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5);
components!(7; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6);
components!(8; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7);
components!(9; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7, D8 q8);
components!(10; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7, D8 q8, D9 q9);
components!(11; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7, D8 q8, D9 q9, D10 q10);
components!(12; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7, D8 q8, D9 q9, D10 q10, D11 q11);

impl<S, U: Shape> Vector<S, U> {
    /// From a tuple of quantities, one per component, in any named units; the units space
    /// is inferred (or checked against an annotation).
    #[inline(always)]
    pub fn from_components<T: Components<Scale = S, Shape = U>>(components: T) -> Self {
        Self::from_si(components.into_si())
    }

    /// From SI values held in an nalgebra vector.
    #[inline(always)]
    pub const fn from_si(si: VectorSi<U>) -> Self {
        Vector {
            si,
            space: PhantomData,
        }
    }

    /// From SI values held in an array.
    #[inline(always)]
    pub fn from_si_array(values: ArraySi<U>) -> Self {
        Self::from_si(VectorStorage::from_array(values))
    }

    /// From SI values `f(0), f(1), …`: the form generic code uses, where the number of
    /// components is a type.
    #[inline(always)]
    pub fn from_si_fn(f: impl FnMut(usize) -> f64) -> Self {
        Self::from_si_array(U::Len::array_from_fn(f))
    }

    /// The zero vector.
    #[inline(always)]
    pub fn zeros() -> Self {
        Self::from_si(VectorStorage::zeros())
    }

    /// The SI values, as nalgebra's vector: the explicit way out of the typed world.
    #[inline(always)]
    pub const fn as_si(&self) -> &VectorSi<U> {
        &self.si
    }

    /// The SI values, by value.
    #[inline(always)]
    pub fn into_si(self) -> VectorSi<U> {
        self.si
    }

    /// The SI values as an array.
    #[inline(always)]
    pub fn to_si_array(&self) -> ArraySi<U> {
        self.si.to_array()
    }

    /// The number of components.
    pub const LEN: usize = U::LEN;

    /// The same vector in a tagged space `V` — a frame, a robot's joint space — of the same
    /// units: how a vector built by [`Vector::from_components`] becomes a twist in frame `F`
    /// or the joint rates of robot `R`. `V` is usually inferred from the annotation; units
    /// other than `V`'s do not compile.
    ///
    /// ```
    /// use kinestat::joint::{Prismatic, Revolute};
    /// use kinestat::robot::JointRates;
    /// use kinestat::units::{m, rad, s};
    /// kinestat::robot!(Rp: (Revolute, Prismatic));
    /// let q_dot: JointRates<Rp> =
    ///     kinestat::Vector::from_components((1.0 * rad / s, 0.5 * m / s)).tagged();
    /// ```
    ///
    /// ```compile_fail
    /// # use kinestat::joint::{Prismatic, Revolute};
    /// # use kinestat::robot::JointRates;
    /// # use kinestat::units::{m, rad, s};
    /// # kinestat::robot!(Rp: (Revolute, Prismatic));
    /// let q_dot: JointRates<Rp> = // the joints are in the other order
    ///     kinestat::Vector::from_components((0.5 * m / s, 1.0 * rad / s)).tagged();
    /// ```
    #[inline(always)]
    pub fn tagged<V>(self) -> Vector<S, V>
    where
        V: crate::space::TaggedSpace,
        U: crate::gates::UnitsOf<V::Untagged>,
    {
        Vector::from_si(self.si)
    }

    /// The same vector with its own units, tagged with `T` (a frame): for shapes that have
    /// no named tagged space, such as three velocities in a frame. Twists, wrenches and
    /// joint vectors are tagged with [`Vector::tagged`] into `TwistShape<F>`, `Joints<R>`, ….
    ///
    /// ```
    /// use kinestat::dimension::Velocity;
    /// use kinestat::{UniformShape, Vector};
    /// kinestat::frame!(Base);
    /// let v = Vector::<Velocity, UniformShape<3>>::zeros().tagged_with::<Base>();
    /// assert_eq!(v.untagged(), Vector::zeros());
    /// ```
    #[inline(always)]
    pub fn tagged_with<T: crate::space::Tag>(self) -> Vector<S, crate::space::InFrame<T, U>> {
        Vector::from_si(self.si)
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.si.as_slice().iter().all(|v| v.is_finite())
    }
}

impl<S, U: crate::space::TaggedSpace> Vector<S, U> {
    /// The same vector without its tag (frame or joint list): the explicit way to forget
    /// which frame a twist is expressed in.
    #[inline(always)]
    pub fn untagged(self) -> Vector<S, U::Untagged> {
        Vector::from_si(self.si)
    }
}

impl<S: Dimension, U: Shape> Vector<S, U> {
    /// Component `I` as a quantity of its own dimension `S · Uᵢ`.
    #[inline(always)]
    pub fn get<const I: usize>(&self) -> Quantity<Prod<S, <U as Component<I>>::Dim>>
    where
        U: Component<I>,
    {
        Quantity::from_si(self.si.as_slice().get(I).copied().unwrap_or(f64::NAN))
    }

    /// Sets component `I`.
    #[inline(always)]
    pub fn set<const I: usize>(&mut self, value: Quantity<Prod<S, <U as Component<I>>::Dim>>)
    where
        U: Component<I>,
    {
        if let Some(c) = self.si.as_mut_slice().get_mut(I) {
            *c = value.si();
        }
    }

    /// The exponents of component `i`'s dimension, if there is one.
    pub fn component_exponents(i: usize) -> Option<[i8; 7]> {
        U::exponents(i).map(|e| add_exponents(e, S::EXPONENTS))
    }

    /// The components as bare numbers in a coherent unit system (e.g. millimetres): an
    /// escape hatch, like [`Vector::as_si`] — the numbers no longer say what they are.
    pub fn numbers_in(&self, units: &UnitSystem) -> ArraySi<U> {
        let mut out = self.si;
        for (i, v) in out.as_mut_slice().iter_mut().enumerate() {
            if let Some(e) = Self::component_exponents(i) {
                *v /= units.factor(e);
            }
        }
        out.to_array()
    }

    /// From bare numbers given in a coherent unit system: an escape hatch, like
    /// [`Vector::from_si`] — nothing checks where the numbers came from.
    pub fn from_numbers_in(units: &UnitSystem, values: ArraySi<U>) -> Self {
        let mut si: VectorSi<U> = VectorStorage::from_array(values);
        for (i, v) in si.as_mut_slice().iter_mut().enumerate() {
            if let Some(e) = Self::component_exponents(i) {
                *v *= units.factor(e);
            }
        }
        Self::from_si(si)
    }

    /// The pairing `⟨x, y⟩ = xᵀy` with a vector of the dual space: power for a twist and a
    /// wrench (eq. 1.35), work for joint rates and joint forces.
    ///
    /// ```
    /// use kinestat::{shape, Vector};
    /// use kinestat::dimension::{Dimensionless, Length, InverseLength};
    /// use kinestat::units::{m, s, rad, N};
    /// let rates = Vector::from_components((1.0 * rad / s, 0.5 * m / s));      // an R-P arm
    /// let forces = Vector::from_components((2.0 * N * m, 4.0 * N));             // its joint forces
    /// assert!((rates.pair(&forces).value_in(N * m / s) - 4.0).abs() < 1e-12);
    /// ```
    #[inline(always)]
    pub fn pair<S2: Dimension, U2>(&self, y: &Vector<S2, U2>) -> Quantity<Prod<S, S2>>
    where
        U2: Pairing<Dual<U>>,
    {
        Quantity::from_si(si_dot(self.si.as_slice(), y.si.as_slice()))
    }

    /// Euclidean dot product; only for uniform units (Theorem 5, 6) and two vectors of one
    /// space: the same frame or the same robot's joint space.
    ///
    /// ```compile_fail
    /// use kinestat::robot::{Base, Link};
    /// use kinestat::{UniformShape, Vector};
    /// use kinestat::dimension::Velocity;
    /// kinestat::robot!(Arm: kinestat::joint::Rrr);
    /// let a = Vector::<Velocity, UniformShape<3>>::zeros().tagged_with::<Base<Arm>>();
    /// let b = Vector::<Velocity, UniformShape<3>>::zeros().tagged_with::<Link<Arm, 2>>();
    /// let _ = a.dot(&b); // velocities in two frames
    /// ```
    #[inline(always)]
    pub fn dot<S2: Dimension, U2: Shape>(&self, y: &Vector<S2, U2>) -> Quantity<Prod<S, S2>>
    where
        U: Uniform,
        U2::Identity: crate::gates::SameTag<U::Identity>,
        U2::Units: crate::gates::SameUnits<U::Units>,
    {
        Quantity::from_si(si_dot(self.si.as_slice(), y.si.as_slice()))
    }

    /// Squared Euclidean norm; only for uniform units.
    #[inline(always)]
    pub fn norm_squared(&self) -> Quantity<Prod<S, S>>
    where
        U: Uniform,
    {
        Quantity::from_si(self.si.dot(&self.si))
    }

    /// Euclidean norm; only for uniform units: a twist or the joint rates of an R-P arm
    /// have none (eq. 3.19).
    ///
    /// ```compile_fail
    /// use kinestat::Vector;
    /// use kinestat::units::{m, s, rad};
    /// let rates = Vector::from_components((1.0 * rad / s, 0.5 * m / s));
    /// let _ = rates.norm(); // the units of this vector … are not uniform
    /// ```
    #[inline(always)]
    pub fn norm(&self) -> Quantity<S>
    where
        U: Uniform,
    {
        Quantity::from_si(self.si.dot(&self.si).sqrt())
    }
}

/// `Σ aᵢ bᵢ` of two SI slices: the pairing and the Euclidean dot share it; only their type
/// rules differ.
#[inline(always)]
fn si_dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub(crate) fn add_exponents(a: [i8; 7], b: [i8; 7]) -> [i8; 7] {
    let mut out = a;
    for (o, e) in out.iter_mut().zip(b) {
        *o = o.saturating_add(e);
    }
    out
}

impl<S, U: Shape> Clone for Vector<S, U> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<S, U: Shape> Copy for Vector<S, U> {}

impl<S, U: Shape> PartialEq for Vector<S, U> {
    fn eq(&self, other: &Self) -> bool {
        self.si == other.si
    }
}

impl<S, U: Shape, S2: SameScale<S>, U2: SameSpace<U>> Add<Vector<S2, U2>> for Vector<S, U> {
    type Output = Vector<S, U>;
    #[inline(always)]
    fn add(self, rhs: Vector<S2, U2>) -> Self::Output {
        Vector::from_si(self.si + rhs.si)
    }
}

impl<S, U: Shape, S2: SameScale<S>, U2: SameSpace<U>> Sub<Vector<S2, U2>> for Vector<S, U> {
    type Output = Vector<S, U>;
    #[inline(always)]
    fn sub(self, rhs: Vector<S2, U2>) -> Self::Output {
        Vector::from_si(self.si - rhs.si)
    }
}

impl<S, U: Shape, S2: SameScale<S>, U2: SameSpace<U>> AddAssign<Vector<S2, U2>> for Vector<S, U> {
    #[inline(always)]
    fn add_assign(&mut self, rhs: Vector<S2, U2>) {
        self.si += rhs.si;
    }
}

impl<S, U: Shape, S2: SameScale<S>, U2: SameSpace<U>> SubAssign<Vector<S2, U2>> for Vector<S, U> {
    #[inline(always)]
    fn sub_assign(&mut self, rhs: Vector<S2, U2>) {
        self.si -= rhs.si;
    }
}

/// The sum of vectors of one space (`twists.into_iter().sum()`), zero for none.
impl<S, U: Shape> core::iter::Sum for Vector<S, U> {
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::zeros(), |a, b| Vector::from_si(a.si + b.si))
    }
}

impl<'a, S, U: Shape> core::iter::Sum<&'a Vector<S, U>> for Vector<S, U> {
    fn sum<I: Iterator<Item = &'a Self>>(iter: I) -> Self {
        iter.fold(Self::zeros(), |a, b| Vector::from_si(a.si + b.si))
    }
}

impl<S, U: Shape> Neg for Vector<S, U> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Vector::from_si(-self.si)
    }
}

impl<S, U: Shape> Mul<f64> for Vector<S, U> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, k: f64) -> Self {
        Vector::from_si(self.si * k)
    }
}

impl<S, U: Shape> Div<f64> for Vector<S, U> {
    type Output = Self;
    #[inline(always)]
    fn div(self, k: f64) -> Self {
        Vector::from_si(self.si * (1.0 / k))
    }
}

impl<S, U: Shape> Mul<Vector<S, U>> for f64 {
    type Output = Vector<S, U>;
    #[inline(always)]
    fn mul(self, x: Vector<S, U>) -> Vector<S, U> {
        Vector::from_si(x.si * self)
    }
}

impl<S: Dimension, D: Dimension, U: Shape> Mul<Quantity<D>> for Vector<S, U> {
    type Output = Vector<Prod<S, D>, U>;
    #[inline(always)]
    fn mul(self, k: Quantity<D>) -> Self::Output {
        Vector::from_si(self.si * k.si())
    }
}

impl<S: Dimension, D: Dimension, U: Shape> Div<Quantity<D>> for Vector<S, U> {
    type Output = Vector<Quot<S, D>, U>;
    #[inline(always)]
    fn div(self, k: Quantity<D>) -> Self::Output {
        Vector::from_si(self.si * (1.0 / k.si()))
    }
}

impl<S: Dimension, D: Dimension, U: Shape> Mul<Vector<S, U>> for Quantity<D> {
    type Output = Vector<Prod<D, S>, U>;
    #[inline(always)]
    fn mul(self, x: Vector<S, U>) -> Self::Output {
        Vector::from_si(x.si * self.si())
    }
}

impl<S: Dimension, U: Shape> fmt::Display for Vector<S, U> {
    /// `[1 m/s, 0 m/s, 0 m/s, 0.5 rad/s, 0 rad/s, 0 rad/s]`: each component with its units.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[")?;
        for (i, v) in self.si.as_slice().iter().enumerate() {
            if i > 0 {
                write!(f, ", ")?;
            }
            let e = Self::component_exponents(i).unwrap_or([0; 7]);
            crate::units::write_value(f, *v, e)?;
        }
        write!(f, "]")
    }
}

impl<S: Dimension, U: Shape> fmt::Debug for Vector<S, U> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Vector")?;
        fmt::Display::fmt(self, f)
    }
}
