//! The named dimensions are the types every computation lands on (`docs/diagnostics.md`):
//! a product, quotient, inverse or root whose exponents have a name *is* that type, so that
//! compile errors print `Quantity<Velocity>`. Checked at compile time (`same::<A, B>()` only
//! compiles for one type) and, for the exponents, at run time.

use kinestat::dimension::*;

/// Compiles only if `A` and `B` are one type.
fn same<A: Is<B>, B>() {}
trait Is<T> {}
impl<T> Is<T> for T {}

#[test]
fn products_quotients_and_roots_land_on_the_named_types() {
    same::<Prod<Length, Length>, Area>();
    same::<Prod<Area, Length>, Volume>();
    same::<Quot<Length, Time>, Velocity>();
    same::<Quot<Velocity, Time>, Acceleration>();
    same::<Prod<Mass, Acceleration>, Force>();
    same::<Prod<Force, Length>, Torque>();
    same::<Prod<Torque, AngularVelocity>, Power>();
    same::<Prod<Force, Velocity>, Power>();
    same::<Prod<Mass, Velocity>, Momentum>();
    same::<Prod<Momentum, Length>, AngularMomentum>();
    same::<Prod<Mass, Area>, MomentOfInertia>();
    same::<Quot<Force, Area>, Pressure>();
    same::<Quot<Force, Length>, Stiffness>();
    same::<Quot<Force, Velocity>, Damping>();
    same::<Quot<Length, Force>, Compliance>();
    same::<Sqrt<Area>, Length>();
    same::<Sqrt<Prod<Time, Time>>, Time>();
    same::<Prod<Time, Time>, TimeSquared>();
    same::<Quot<Length, Length>, Dimensionless>();
    same::<Prod<Velocity, InverseVelocity>, Dimensionless>();
    // Aliases are the same types.
    same::<Frequency, AngularVelocity>();
    same::<Energy, Torque>();
    same::<Angle, Dimensionless>();
}

#[test]
fn every_name_has_its_inverse_and_round_trips() {
    macro_rules! check {
        ($($d:ident => $inverse:ident),* $(,)?) => {$(
            same::<Inv<$d>, $inverse>();
            same::<Inv<$inverse>, $d>();
            same::<Prod<$d, Dimensionless>, $d>();
            let e = <$d as Dimension>::EXPONENTS;
            let i = <$inverse as Dimension>::EXPONENTS;
            assert!(e.iter().zip(&i).all(|(a, b)| *a == -*b), "{}: {:?} vs {:?}", stringify!($d), e, i);
        )*};
    }
    check!(
        Dimensionless => Dimensionless,
        Length => InverseLength,
        Area => InverseArea,
        Volume => InverseVolume,
        Mass => InverseMass,
        Time => AngularVelocity,
        TimeSquared => AngularAcceleration,
        Velocity => InverseVelocity,
        Acceleration => InverseAcceleration,
        Force => InverseForce,
        Torque => InverseTorque,
        Power => InversePower,
        Momentum => InverseMomentum,
        AngularMomentum => InverseAngularMomentum,
        MomentOfInertia => InverseMomentOfInertia,
        Pressure => InversePressure,
        Stiffness => Compliance,
        Damping => InverseDamping,
    );
}

#[test]
fn exponents_of_named_and_unnamed_dimensions() {
    // SI: N = kg m s⁻², W = kg m² s⁻³ (exponents in the order L, M, T, I, Θ, N, J).
    assert_eq!(Force::EXPONENTS, [1, 1, -2, 0, 0, 0, 0]);
    assert_eq!(Power::EXPONENTS, [2, 1, -3, 0, 0, 0, 0]);
    assert_eq!(Voltage::EXPONENTS, [2, 1, -3, -1, 0, 0, 0]);
    // m² s⁻⁴ has no name: it is `Derived`, with its exponents, and its inverse is too.
    type Unnamed = Prod<Acceleration, Acceleration>;
    assert_eq!(Unnamed::EXPONENTS, [2, 0, -4, 0, 0, 0, 0]);
    assert_eq!(
        <Inv<Unnamed> as Dimension>::EXPONENTS,
        [-2, 0, 4, 0, 0, 0, 0]
    );
    same::<Quot<Unnamed, Acceleration>, Acceleration>();
    // A product of an electrical and a mechanical dimension lands back on a name.
    same::<Prod<Voltage, Current>, Power>();
    same::<Prod<Resistance, Conductance>, Dimensionless>();
}
