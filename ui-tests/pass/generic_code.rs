// The consistent replacements of `quantity_of_another_dimension`, `wrench_where_twist_expected`
// and `generic_code_mixes_dimensions`: the annotation says what the expression is, a function
// of twists takes a twist, and generic code adds quantities of its own dimension `D`.
use kinestat::dimension::{Length, Velocity};
use kinestat::screw::Twist;
use kinestat::units::{m, s};
use kinestat::{Dimension, Quantity};

kinestat::frame!(Base);

fn speed_along_x(v: &Twist<Base>) -> f64 {
    v.as_si()[0]
}

fn offset<D: Dimension>(x: Quantity<D>, d: Quantity<D>) -> Quantity<D> {
    x + d
}

fn main() {
    let v: Quantity<Velocity> = 1.0 * m / s;
    assert_eq!(v.si(), 1.0);
    let t = Twist::<Base>::zeros();
    assert_eq!(speed_along_x(&t), 0.0);
    let d: Quantity<Length> = offset(2.0 * m, 3.0 * m);
    assert_eq!(d.value_in(m), 5.0);
}
