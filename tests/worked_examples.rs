//! Worked examples of the foundations issue, solved with the typed algebra.

use kinestat::dimension::{Dimensionless, Frequency, Resistance, Time};
use kinestat::units::{kOhm, m, mA, min, mm, s, Ohm, UnitSystem, A, S, V};
use kinestat::{shape, Coordinates, Matrix, Prod, Quantity, UniformShape, Vector};

/// Polynomial coefficients `(x₀, x₁, x₂)` in m, m/s, m/s²: scale m, shape (1, 1/s, 1/s²).
type Coefficients = shape![Dimensionless, Frequency, Prod<Frequency, Frequency>];
/// `F = [[1, 0, 0], [1, 1 s, 1 s²], [1, 2 s, 4 s²]]`: uniform rows, columns (1, s, s²)⁻¹ form.
type Vandermonde = Matrix<Dimensionless, UniformShape<3>, Coefficients>;

fn vandermonde() -> Vandermonde {
    Vandermonde::from_si_rows([[1.0, 0.0, 0.0], [1.0, 1.0, 1.0], [1.0, 2.0, 4.0]])
}

#[test]
fn polynomial_fit_has_units_m_m_per_s_m_per_s2() {
    let f = vandermonde();
    // Entry units read back from the type: 1, s, s².
    assert_eq!(f.get::<1, 1>().value_in(s), 1.0);
    assert_eq!(f.get::<2, 2>().value_in(s * s), 4.0);
    let y = Coordinates::from_components((3.0 * m, 4.0 * m, 5.0 * m));
    let x = f.try_inverse().unwrap() * y;
    // y(t) = 3 m + 1 m/s · t exactly fits 3, 4, 5 m at t = 0, 1, 2 s.
    assert!((x.get::<0>().value_in(m) - 3.0).abs() < 1e-12);
    assert!((x.get::<1>().value_in(m / s) - 1.0).abs() < 1e-12);
    assert!(x.get::<2>().value_in(m / s / s).abs() < 1e-12);
    assert_eq!(x.to_string().matches("m/s²").count(), 1);
}

#[test]
fn polynomial_fit_in_minutes_and_millimetres_gives_the_same_physical_answer() {
    // The same system written with t in minutes and y in mm.
    let sys = UnitSystem::si().with_time(min).with_length(mm);
    let t1 = (1.0 * s).value_in(min);
    let f = Vandermonde::from_numbers_in(
        &sys,
        [
            [1.0, 0.0, 0.0],
            [1.0, t1, t1 * t1],
            [1.0, 2.0 * t1, 4.0 * t1 * t1],
        ],
    );
    assert!((f.get_si(2, 2).unwrap() - 4.0).abs() < 1e-9);
    let y = Vector::<_, UniformShape<3>>::from_numbers_in(&sys, [3000.0, 4000.0, 5000.0]);
    let y: Vector<kinestat::dimension::Length, UniformShape<3>> = y;
    let x = f.try_inverse().unwrap() * y;
    let in_sys = x.numbers_in(&sys);
    // 1 m/s = 60 000 mm/min.
    assert!((in_sys[0] - 3000.0).abs() < 1e-6);
    assert!((in_sys[1] - 60_000.0).abs() < 1e-6);
}

#[test]
fn singular_vandermonde_is_an_error_not_a_panic() {
    // Two equal sample times: rank 2.
    let f = Vandermonde::from_si_rows([[1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 2.0, 4.0]]);
    let err = f.try_inverse().unwrap_err();
    assert!(
        matches!(err, kinestat::LinalgError::Singular { .. }),
        "{err}"
    );
}

/// Two-port in h-parameters: `[V₁; I₂] = H [I₁; V₂]`, `H = [[h₁₁ Ω, h₁₂], [h₂₁, h₂₂ S]]`.
/// Column space `(I₁, V₂)`: scale A, shape (1, Ω); row space `(V₁, I₂)`: scale V, shape (1, S).
type PortInputs = shape![Dimensionless, Resistance];
type PortOutputs = shape![Dimensionless, kinestat::dimension::Conductance];
type Hybrid = Matrix<Resistance, PortOutputs, PortInputs>;

/// A common-emitter transistor: h_ie = 1 kΩ, h_re = 2.5e-4, h_fe = 50, h_oe = 25 µS
/// (the textbook values of Sedra & Smith's small-signal model).
fn transistor() -> Hybrid {
    Hybrid::from_si_rows([[1e3, 2.5e-4], [50.0, 25e-6]])
}

#[test]
fn two_port_h_parameters_forward() {
    let h = transistor();
    assert_eq!(h.get::<0, 0>().value_in(kOhm), 1.0);
    assert_eq!(h.get::<1, 1>().value_in(S), 25e-6);
    let dimensionless: Quantity<Dimensionless> = h.get::<1, 0>();
    assert_eq!(dimensionless.value(), 50.0);
    let x = Coordinates::from_components((10e-3 * mA, 5.0 * V));
    let u = h * x;
    // V₁ = 1 kΩ · 10 µA + 2.5e-4 · 5 V = 11.25 mV; I₂ = 50 · 10 µA + 25 µS · 5 V = 0.625 mA.
    assert!((u.get::<0>().value_in(V) - 0.01125).abs() < 1e-15);
    assert!((u.get::<1>().value_in(mA) - 0.625).abs() < 1e-12);
}

#[test]
fn two_port_h_parameters_inverse_and_determinant() {
    let h = transistor();
    // Δh = h₁₁h₂₂ − h₁₂h₂₁ is dimensionless: 0.025 − 0.0125 = 0.0125.
    let det: Quantity<Dimensionless> = h.determinant().unwrap();
    assert!((det.value() - 0.0125).abs() < 1e-15);
    // Solve for the inputs that give V₁ = 11.25 mV, I₂ = 0.625 mA.
    let u = Coordinates::from_components((11.25e-3 * V, 0.625e-3 * A));
    let x = h.try_inverse().unwrap() * u;
    assert!((x.get::<0>().value_in(mA) - 0.01).abs() < 1e-12);
    assert!((x.get::<1>().value_in(V) - 5.0).abs() < 1e-9);
    // The inverse maps (V, shape (1, S)) back to (A, shape (1, Ω)); its (0,0) entry is h₂₂/Δh in S.
    let g = h.try_inverse().unwrap();
    assert!((g.get::<0, 0>().value_in(S) - 25e-6 / 0.0125).abs() < 1e-12);
    // … and its (1,1) entry is h₁₁/Δh, in Ω.
    let g11: Quantity<Resistance> = g.get::<1, 1>();
    assert!((g11.value_in(Ohm) - 1e3 / 0.0125).abs() < 1e-6);
}

#[test]
fn time_dimension_alias_is_seconds() {
    let t: Quantity<Time> = 90.0 * s;
    assert_eq!(t.value_in(min), 1.5);
}
