//! uom interop (feature `uom`): conversions both ways keep the SI value.
#![cfg(feature = "uom")]

use kinestat::dimension::{AngularVelocity, Power, Torque};
use kinestat::interop_uom::uom::si::angular_velocity::radian_per_second;
use kinestat::interop_uom::uom::si::f64 as u;
use kinestat::interop_uom::uom::si::power::kilowatt;
use kinestat::interop_uom::uom::si::torque::newton_meter;
use kinestat::units::{kW, m, rad, s, N};
use kinestat::Quantity;

#[test]
fn conversions_keep_values_and_dimensions() {
    let t: u::Torque = (2.5 * N * m).into();
    assert_eq!(t.get::<newton_meter>(), 2.5);
    let p: u::Power = (3.0 * kW).into();
    assert!((p.get::<kilowatt>() - 3.0).abs() < 1e-12);
    let w: u::AngularVelocity = (4.0 * rad / s).into();
    assert_eq!(w.get::<radian_per_second>(), 4.0);
    let back_t: Quantity<Torque> = t.into();
    let back_p: Quantity<Power> = p.into();
    let back_w: Quantity<AngularVelocity> = w.into();
    assert_eq!((back_t.si(), back_p.si(), back_w.si()), (2.5, 3000.0, 4.0));
    // A uom product converts back with its computed dimension.
    let power =
        u::Torque::new::<newton_meter>(2.0) * u::AngularVelocity::new::<radian_per_second>(3.0);
    let ours: Quantity<Power> = power.into();
    assert_eq!(ours.si(), 6.0);
}

/// `to_uom` / `from_uom`, the conversions whose wrong-dimension error is kinestat's own
/// (`ui-tests/uom/velocity_into_length.rs`), keep the SI value both ways.
#[test]
fn to_uom_and_from_uom_keep_the_si_value() {
    use kinestat::units::{m, s, N};
    use kinestat::Quantity;
    let v: u::Velocity = (2.5 * m / s).to_uom();
    assert_eq!(v.value, 2.5);
    let f: u::Force = (3.0 * N).to_uom();
    let back = Quantity::<kinestat::dimension::Force>::from_uom(f);
    assert_eq!(back.si(), 3.0);
}
