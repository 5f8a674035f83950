//! DH tables as text (`kinestat::table`): read, checked, and the same arm as the catalogue's.

use kinestat::catalogue;
use kinestat::catalogue::{Panda, Scara};
use kinestat::chain::{ChainError, Convention};
use kinestat::joint::{Revolute, R6};
use kinestat::parse::ParseError;
use kinestat::robot::JointPositions;
use kinestat::table::{DhTable, TableError};
use kinestat::units::m;

const SCARA_MM: &str = "# SCARA (Table A.10), a1 = 700 mm, a2 = 450 mm
kind, d [mm], a [mm], theta [deg], alpha [deg]
R, 0, 700, 0, 0
R, 0, 450, 0, 0
revolute, 0, 0, 0, 0   # the wrist
Prismatic, 0, 0, 0, 0
";

/// The SCARA read from a table in millimetres and degrees has the catalogue's Jacobian
/// (Table A.10) at a generic configuration, to round-off.
#[test]
fn a_table_in_millimetres_is_the_catalogue_scara() {
    let table: DhTable = SCARA_MM.parse().unwrap();
    assert_eq!(table.kinds(), "RRRP");
    assert_eq!(table.convention(), Convention::Standard);
    let read = table.chain::<Scara>().unwrap();
    let reference = catalogue::scara(0.7 * m, 0.45 * m).unwrap();
    let q = JointPositions::<Scara>::from_si_array([0.37, -0.81, 1.23, 0.2]);
    for (x, y) in read
        .jacobian::<0>(&q)
        .unwrap()
        .into_si()
        .iter()
        .zip(reference.jacobian::<0>(&q).unwrap().into_si().iter())
    {
        assert!((x - y).abs() < 1e-15, "{x} vs {y}");
    }
}

/// Columns in any order, cells with their own units, the modified convention: the Panda.
#[test]
fn columns_in_any_order_with_units_in_the_cells() {
    let text = "convention, modified
        alpha, a, theta, d, kind
        0 deg, 0 m, 0 rad, 333 mm, R
        -90 deg, 0 m, 0 rad, 0 m, R
        90 deg, 0 m, 0 rad, 0.316 m, R
        90 deg, 82.5 mm, 0 rad, 0 m, R
        -90 deg, -82.5 mm, 0 rad, 38.4 cm, R
        90 deg, 0 m, 0 rad, 0 m, R
        90 deg, 0.088 m, 0 rad, 0 m, R";
    let table: DhTable = text.parse().unwrap();
    assert_eq!(table.convention(), Convention::Modified);
    let read = table.chain::<Panda>().unwrap();
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.1, -0.4, 0.3, -1.9, 0.2, 1.4, 0.6]);
    let (a, b) = (read.forward_kinematics(&q), panda.forward_kinematics(&q));
    assert!((a.translation.vector - b.translation.vector).norm() < 1e-14);
}

/// Written and read back, a table is the same to the last bit (PUMA 560, UR5, Panda).
#[test]
fn display_reads_back_exactly() {
    for table in [
        DhTable::from(&catalogue::puma560()),
        DhTable::from(&catalogue::ur5()),
        DhTable::from(&catalogue::panda()),
        DhTable::from(&catalogue::scara(0.7 * m, 0.45 * m).unwrap()),
    ] {
        let again: DhTable = table.to_string().parse().unwrap();
        assert_eq!(again, table);
    }
}

/// Each mistake is an error naming its line and column.
#[test]
fn errors_name_the_line_and_the_column() {
    let err = |text: &str| text.parse::<DhTable>().unwrap_err();
    assert_eq!(
        err(""),
        TableError::Header {
            line: 1,
            problem: "no header (kind, d, a, theta, alpha)".into()
        }
    );
    assert_eq!(err("kind, d, a, theta, alpha\n"), TableError::NoJoints);
    assert!(matches!(
        err("kind, d, a, theta\n"),
        TableError::Header { line: 1, .. }
    ));
    assert!(matches!(
        err("kind, d, a, theta, theta\n"),
        TableError::Header { .. }
    ));
    assert!(matches!(
        err("kind, d [s], a, theta, alpha\n"),
        TableError::Header { .. }
    ));
    assert!(matches!(
        err("convention, sideways\n"),
        TableError::Convention { line: 1, .. }
    ));
    let header = "kind, d, a, theta [deg], alpha [deg]\n";
    assert_eq!(
        err(&format!("{header}R, 0 m, 1 m, 0\n")),
        TableError::Cells { line: 2, found: 4 }
    );
    assert_eq!(
        err(&format!("{header}H, 0 m, 1 m, 0, 0\n")),
        TableError::Kind {
            line: 2,
            found: "H".into()
        }
    );
    // Metres are not assumed.
    assert_eq!(
        err(&format!("{header}R, 0 m, 1, 0, 0\n")),
        TableError::MissingUnit {
            line: 2,
            column: "a"
        }
    );
    let e = err(&format!("{header}R, 0 m\n\nR, 2 s, 1 m, 0, 0\n"));
    assert!(matches!(e, TableError::Cells { line: 2, .. }), "{e}");
    let e = err(&format!("{header}R, 2 s, 1 m, 0, 0\n"));
    assert!(
        matches!(
            e,
            TableError::Cell {
                line: 2,
                column: "d",
                error: ParseError::Dimension { .. }
            }
        ),
        "{e}"
    );
    assert_eq!(
        e.to_string(),
        "line 2, column d: \"s\" has dimension s, expected m"
    );
    let rows = format!("{header}{}", "R, 0 m, 1 m, 0, 0\n".repeat(13));
    assert_eq!(err(&rows), TableError::TooManyJoints(13));
}

/// The table is checked against the joint list: count, kinds, finite parameters.
#[test]
fn the_joint_list_is_checked() {
    kinestat::robot!(Six: R6);
    kinestat::robot!(FourRevolute: (Revolute, Revolute, Revolute, Revolute));
    let table: DhTable = SCARA_MM.parse().unwrap();
    assert_eq!(
        table.chain::<Six>().unwrap_err(),
        ChainError::JointCount {
            declared: 6,
            found: 4
        }
    );
    assert!(matches!(
        table.chain::<FourRevolute>(),
        Err(ChainError::JointMismatch { joint: 3, .. })
    ));
    let huge = "kind, d [m], a [m], theta [rad], alpha [rad]\nR, 0, 1e308, 0, 0\n";
    assert!(huge.parse::<DhTable>().is_ok());
    let overflow = "kind, d [km], a [m], theta [rad], alpha [rad]\nR, 1e306, 1, 0, 0\n";
    assert!(matches!(
        overflow.parse::<DhTable>(),
        Err(TableError::Cell {
            column: "d",
            error: ParseError::OutOfRange(_),
            ..
        })
    ));
}

/// The inertial columns: the PUMA 560 file (`examples/data/puma560.csv`, lengths in mm) gives
/// the same dynamics as the catalogue's Corke parameters in SI, and prints and reads back.
#[test]
fn a_table_with_inertial_columns_gives_the_catalogue_dynamics() {
    use kinestat::catalogue::Puma560;
    use kinestat::dynamics::{Dynamics, Gravity};
    use kinestat::robot::{JointAccelerations, JointRates};
    let table: DhTable = include_str!("../examples/data/puma560.csv")
        .parse()
        .unwrap();
    let from_file = table.dynamics::<Puma560>(Gravity::standard()).unwrap();
    let catalogue = Dynamics::new(
        kinestat::catalogue::puma560(),
        &kinestat::catalogue::puma560_bodies(),
        Gravity::standard(),
    )
    .unwrap();
    let q = JointPositions::<Puma560>::from_si_array([0.2, -0.6, 0.4, 0.1, 0.9, -0.3]);
    let v = JointRates::<Puma560>::from_si_array([0.5, 0.2, -0.4, 1.0, 0.3, -0.7]);
    let a = JointAccelerations::<Puma560>::from_si_array([1.0, -1.0, 0.5, 0.0, 2.0, 0.3]);
    let t1 = from_file.inverse_dynamics(&q, &v, &a).unwrap();
    let t2 = catalogue.inverse_dynamics(&q, &v, &a).unwrap();
    assert!((t1 - t2).as_si().norm() < 1e-12 * t2.as_si().norm());
    // Display writes the bodies too, in SI, and they read back exactly.
    let again: DhTable = table.to_string().parse().unwrap();
    assert_eq!(again, table);
    assert_eq!(again.bodies().unwrap().len(), 6);
    // A table without them has no dynamics; half of them is a header error.
    let plain: DhTable = include_str!("../examples/data/scara.csv").parse().unwrap();
    kinestat::robot!(ScaraTable: kinestat::joint::Rrrp);
    assert_eq!(
        plain
            .dynamics::<ScaraTable>(Gravity::standard())
            .unwrap_err(),
        kinestat::dynamics::DynamicsError::NoBodies
    );
    let partial = "kind, d [m], a [m], theta [rad], alpha [rad], mass [kg], cx [m], cy [m], cz [m], \
                   ixx [kg m^2], iyy [kg m^2], izz [kg m^2], ixy [kg m^2], ixz [kg m^2], mass [kg]\n\
                   R, 0, 1, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 1";
    let err = partial.parse::<DhTable>().unwrap_err();
    assert!(err.to_string().contains("appears twice"), "{err}");
    let wrong_unit = "kind, d [m], a [m], theta [rad], alpha [rad], mass [m], cx [m], cy [m], cz [m], \
                      ixx [kg m^2], iyy [kg m^2], izz [kg m^2], ixy [kg m^2], ixz [kg m^2], iyz [kg m^2]\n\
                      R, 0, 1, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 0";
    let err = wrong_unit.parse::<DhTable>().unwrap_err();
    assert!(err.to_string().contains("not a unit of mass"), "{err}");
    // A negative mass in a file is the dynamics' typed error, naming the link.
    let negative = table.to_string().replacen("17.4", "-17.4", 1);
    let bad: DhTable = negative.parse().unwrap();
    assert!(matches!(
        bad.dynamics::<Puma560>(Gravity::standard()),
        Err(kinestat::dynamics::DynamicsError::Body { link: 2, .. })
    ));
}
