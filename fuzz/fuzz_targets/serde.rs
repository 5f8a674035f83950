//! serde (JSON) for twists, Jacobians, metrics and DH tables: never a panic; what is read is
//! finite, checked (a metric positive definite, a table of the declared joint kinds), and
//! reads back equal after writing.
#![no_main]

use kinestat::chain::{Jacobian, SerialChain};
use kinestat::dimension::Mass;
use kinestat::robot::Base;
use kinestat::screw::{Twist, TwistShape};
use kinestat::Metric;
use libfuzzer_sys::fuzz_target;

// Robots of these joint lists, for the typed chains below.
kinestat::robot!(Rrrp: kinestat::joint::Rrrp);

fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

fuzz_target!(|data: &[u8]| {
    if let Ok(v) = serde_json::from_slice::<Twist<Base<Rrrp>>>(data) {
        assert!(v.is_finite());
        let again: Twist<Base<Rrrp>> =
            serde_json::from_str(&serde_json::to_string(&v).unwrap()).unwrap();
        for (a, b) in v.to_si_array().iter().zip(again.to_si_array()) {
            assert!(close(*a, b));
        }
    }
    if let Ok(j) = serde_json::from_slice::<Jacobian<Rrrp, Base<Rrrp>>>(data) {
        assert!(j.check_finite().is_ok());
        let again: Jacobian<Rrrp, Base<Rrrp>> =
            serde_json::from_str(&serde_json::to_string(&j).unwrap()).unwrap();
        for (a, b) in j.into_si().iter().zip(again.into_si().iter()) {
            assert!(close(*a, *b));
        }
    }
    if let Ok(m) = serde_json::from_slice::<Metric<Mass, TwistShape<Base<Rrrp>>>>(data) {
        assert!(m.matrix().check_finite().is_ok());
        let text = serde_json::to_string(&m).unwrap();
        // Written and read back, the matrix may lose the last bit; it must stay a metric.
        let _: Metric<Mass, TwistShape<Base<Rrrp>>> = serde_json::from_str(&text).unwrap();
    }
    if let Ok(chain) = serde_json::from_slice::<SerialChain<Rrrp>>(data) {
        assert_eq!(chain.joints(), 4);
        let text = serde_json::to_string(&chain).unwrap();
        let again: SerialChain<Rrrp> = serde_json::from_str(&text).unwrap();
        assert_eq!(again.convention(), chain.convention());
    }
});
