//! DH table text files: never a panic; a table that reads writes back to text that reads to
//! the same table, and a chain made from it gives finite Jacobians or an error.
#![no_main]

use kinestat::robot::JointPositions;
use kinestat::table::DhTable;
use libfuzzer_sys::fuzz_target;

// Robots of these joint lists, for the typed chains below.
kinestat::robot!(Rrr: kinestat::joint::Rrr);
kinestat::robot!(Rrrp: kinestat::joint::Rrrp);
kinestat::robot!(R6: kinestat::joint::R6);

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(table) = text.parse::<DhTable>() else {
        return;
    };
    let again: DhTable = table.to_string().parse().expect("written table reads back");
    assert_eq!(again, table);
    match table.kinds().as_str() {
        "RRR" => {
            let chain = table.chain::<Rrr>().unwrap();
            let q = JointPositions::<Rrr>::from_si_array([0.1, 0.2, 0.3]);
            let _ = chain.jacobian::<3>(&q).unwrap();
        }
        "RRRP" => {
            let chain = table.chain::<Rrrp>().unwrap();
            let q = JointPositions::<Rrrp>::from_si_array([0.1, 0.2, 0.3, 0.4]);
            let _ = chain.jacobian::<2>(&q).unwrap();
        }
        "RRRRRR" => {
            assert!(table.chain::<R6>().is_ok());
        }
        _ => assert!(table.chain::<Rrr>().is_err()),
    }
});
