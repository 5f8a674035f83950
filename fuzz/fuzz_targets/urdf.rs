//! URDF text: never a panic; a chain that loads gives finite poses and Jacobians at finite
//! joint values. The first line names the base and tip links, the rest is the document.
#![no_main]

use kinestat::robot::JointPositions;
use kinestat::urdf::UrdfChain;
use libfuzzer_sys::fuzz_target;

// Robots of these joint lists, for the typed chains below.
kinestat::robot!(Rrr: kinestat::joint::Rrr);
kinestat::robot!(R6: kinestat::joint::R6);

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let (names, document) = text.split_once('\n').unwrap_or(("base_link tool0", text));
    // urdf-rs's XML layer (RustyXML 0.3) panics on some namespaced attributes. kinestat
    // catches that (`tests/urdf.rs`), but libFuzzer's panic hook aborts before any unwinding,
    // so such documents are left out here.
    if document.contains("xmlns") {
        return;
    }
    let mut names = names.split_whitespace();
    let base = names.next().unwrap_or("base_link");
    let tip = names.next().unwrap_or("tool0");
    if let Ok(chain) = UrdfChain::<R6>::from_urdf_str(document, base, tip) {
        let q = JointPositions::<R6>::from_si_array([0.1, -0.2, 0.3, -0.4, 0.5, -0.6]);
        let pose = chain.forward_kinematics(&q);
        assert!(pose.translation.vector.iter().all(|x| x.is_finite()));
        assert!(chain.jacobian(&q).check_finite().is_ok());
    }
    if let Ok(chain) = UrdfChain::<Rrr>::from_urdf_str(document, base, tip) {
        let q = JointPositions::<Rrr>::from_si_array([0.1, -0.2, 0.3]);
        assert!(chain.jacobian(&q).check_finite().is_ok());
        // The file's limits are ordered, and the middle of them is within them.
        assert!(chain.limits().contains(&chain.limits().middle()));
    }
    // The ends of the document's chains, and a chain with the third name (if any) locked at
    // 0.01: whole models of the same text.
    let _ = kinestat::urdf::chain_ends(document);
    if let Some(locked) = names.next() {
        if let Ok(arm) =
            kinestat::urdf::UrdfArm::from_urdf_str_locked(document, base, tip, &[(locked, 0.01)])
        {
            // (Bodies are checked where they are used: `Dynamics::new` refuses non-finite ones.)
            assert_eq!(arm.bodies().len(), arm.joints());
            let q = vec![0.1; arm.joints()];
            if let Ok(pose) = arm.forward_kinematics(&q) {
                assert!(pose.translation.vector.iter().all(|x| x.is_finite()));
            }
        }
    }
});
