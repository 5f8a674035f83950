// The position tolerance is a length: an angle there (the tolerances swapped) is rejected.
use kinestat::catalogue::Panda;
use kinestat::ik::IkOptions;
use kinestat::units::{m, rad};

fn main() {
    let _ = IkOptions::<Panda>::default().tolerances(1e-5 * rad, 1e-5 * m);
}
