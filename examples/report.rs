//! The kinestat report: the type rules at work on a few matrices.
//!
//! `cargo run --release --example report`
//!
//! For now it shows, on the Jacobian of a planar R-P arm, which operations the types accept,
//! and why the Moore–Penrose answer changes with the units while the weighted generalized
//! inverse does not. The analysis issue grows this into the full report of the seed's tables.

use kinestat::dimension::{
    AngularVelocity, Dimensionless, InverseLength, Length, Mass, MomentOfInertia, Velocity,
};
use kinestat::units::{m, mm, rad, s, UnitSystem};
use kinestat::{shape, Dual, Matrix, Metric, Vector};

/// A planar twist `(v_x, v_y, ω)`: m/s, m/s, rad/s.
type PlanarTwist = shape![Dimensionless, Dimensionless, InverseLength];
/// Joint rates of an R-P arm: rad/s, m/s.
type RpJoints = shape![Dimensionless, Length];
type Jacobian = Matrix<Length, PlanarTwist, RpJoints>;

fn main() {
    println!("kinestat report — type rules on the planar R-P arm\n");

    // θ = 30°, d = 0.8 m: v = ω × (d·x̂) + ḋ·x̂ in base coordinates.
    let (theta, d) = (30f64.to_radians(), 0.8);
    let (c, s_) = (theta.cos(), theta.sin());
    let j = Jacobian::from_si_rows([[-d * s_, c], [d * c, s_], [1.0, 0.0]]);
    println!("Jacobian J (rows v_x, v_y, ω; columns θ̇, ḋ), entries with their units:");
    print!("{j:.4}");

    // Each rejection is proven by the compile-fail test named in the last column.
    println!(
        "\n{:<18}| {:<9}| {:<48}| ui-test",
        "operation", "compiles", "why"
    );
    println!("{}", "-".repeat(110));
    for (op, ok, why, test) in [
        (
            "J q̇",
            "yes",
            "column units of J are the joint-rate units",
            "pass/matrix_vector_wrong_space",
        ),
        (
            "|q̇| (Euclidean)",
            "no",
            "rad/s and m/s do not add (eq. 3.19)",
            "euclidean_norm_non_uniform",
        ),
        (
            "|q̇|²_M",
            "yes",
            "a metric is dimensionally symmetric (eq. 1.83)",
            "pass/euclidean_norm_non_uniform",
        ),
        (
            "JᵀJ",
            "no",
            "rows of J are not uniform (Theorem 5)",
            "ata_non_uniform_rows",
        ),
        (
            "svd(J)",
            "no",
            "noncommensurate: no consistent SVD (Theorem 4)",
            "svd_non_uniform",
        ),
        (
            "eig, trace of J",
            "no",
            "rows ≠ columns: not squarable (Theorem 3)",
            "eigen_non_squarable",
        ),
        (
            "Jᵀ(J Jᵀ)⁻¹",
            "no",
            "needs commensurate joints (Theorem 6)",
            "moore_penrose_rule_fails",
        ),
        (
            "J# (weighted)",
            "yes",
            "metrics on both spaces (eq. 1.79–1.81)",
            "pass/moore_penrose_rule_fails",
        ),
        (
            "J⁻ᵁ (Uhlmann)",
            "yes",
            "invariant under any diagonal rescaling",
            "pass/moore_penrose_rule_fails",
        ),
    ] {
        println!("{op:<18}| {ok:<9}| {why:<48}| ui-tests/{test}.rs");
    }

    // A twist to realise, and metrics: a body of 2 kg with 0.05 kg·m² about z; joint inertias.
    let twist = Vector::from_components((0.1 * m / s, 0.2 * m / s, 0.5 * rad / s));
    let mv = Metric::<Mass, PlanarTwist>::from_diagonal_si([2.0, 2.0, 0.05]).unwrap();
    let mq = Metric::<MomentOfInertia, RpJoints>::from_diagonal_si([0.3, 1.5]).unwrap();
    let rates = j.weighted_inverse(&mv, &mq).unwrap() * twist;
    println!("\nJ# V with V = {twist}:");
    println!("  q̇ = {:.6}", rates);

    // The same problem with every length in millimetres.
    let mm_units = UnitSystem::si().with_length(mm);
    let j_mm = Jacobian::from_si(j.values_in(&mm_units));
    let v_mm = Vector::<Velocity, PlanarTwist>::from_si_array(twist.values_in(&mm_units));
    let mv_mm = Metric::<Mass, PlanarTwist>::new(
        Matrix::<Mass, Dual<PlanarTwist>, PlanarTwist>::from_si(mv.matrix().values_in(&mm_units)),
    )
    .unwrap();
    let mq_mm =
        Metric::<MomentOfInertia, RpJoints>::from_si(mq.matrix().values_in(&mm_units)).unwrap();
    let rates_mm = j_mm.weighted_inverse(&mv_mm, &mq_mm).unwrap() * v_mm;
    let back =
        Vector::<AngularVelocity, RpJoints>::from_values_in(&mm_units, rates_mm.to_si_array());
    println!("  the same in millimetres, converted back: {:.6}", back);

    // The pseudo-inverse on bare numbers, in metres and in millimetres.
    let pinv = |a: nalgebra::SMatrix<f64, 3, 2>, v: [f64; 3]| {
        let a = nalgebra::DMatrix::from_column_slice(3, 2, a.as_slice());
        a.pseudo_inverse(1e-12).unwrap() * nalgebra::DVector::from_column_slice(&v)
    };
    let p_m = pinv(*j.as_si(), twist.to_si_array());
    let p_mm = pinv(*j_mm.as_si(), twist.values_in(&mm_units));
    let p_mm = Vector::<AngularVelocity, RpJoints>::from_values_in(&mm_units, [p_mm[0], p_mm[1]]);
    println!("\nJ† V on raw numbers (what the types refuse):");
    println!(
        "  in metres:                         [{:.6} rad/s, {:.6} m/s]",
        p_m[0], p_m[1]
    );
    println!("  in millimetres, converted back:    {:.6}", p_mm);
    let drift = (p_mm.get::<0>().value_in(rad / s) - p_m[0]).abs() / p_m[0].abs();
    println!(
        "  the first joint rate moves by {:.1} % with the choice of length unit.",
        100.0 * drift
    );
}
