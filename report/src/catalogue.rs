//! The catalogue arms of the report, with the link parameters of its tables, and what is
//! done with each: its tables, its DH table file, its name.

use std::path::Path;

use kinestat::catalogue::{self, CesarParameters, GeneralRrrParameters};
use kinestat::chain::{ChainError, SerialChain};
use kinestat::robot::Robot;
use kinestat::table::DhTable;
use kinestat::units::{m, rad};

use crate::options::Options;
use crate::report::Report;
use crate::sections;

/// What is done with each catalogue arm.
pub trait Visit {
    /// The arm `name` and its chain; `redundant` for the arms of Table 3.3.
    fn arm<J: Robot>(&mut self, name: &str, chain: &SerialChain<J>, redundant: bool);
    /// The arm `name` could not be built.
    fn failed(&mut self, _name: &str, _error: ChainError) {}
}

/// Sections 3.2/3.3 and `decouple` for each arm, through its DH table: one instantiation of
/// the analysis per joint list rather than one per robot.
pub struct Tables<'a> {
    /// Where the rows go.
    pub report: &'a mut Report,
    /// The joint values and the length unit.
    pub options: &'a Options,
}

impl Visit for Tables<'_> {
    fn arm<J: Robot>(&mut self, name: &str, chain: &SerialChain<J>, _redundant: bool) {
        let table = DhTable::from(chain);
        if let Err(e) = sections::tables::add(self.report, self.options, name, &table) {
            self.report.problem(name, e);
        }
    }
    fn failed(&mut self, name: &str, error: ChainError) {
        self.report.problem(name, format!("{name}: {error}"));
    }
}

/// The names of the catalogue's arms (for the message of a `--manipulator` that matches none).
pub struct Names<'a>(pub &'a mut Vec<String>);

impl Visit for Names<'_> {
    fn arm<J: Robot>(&mut self, name: &str, _: &SerialChain<J>, _: bool) {
        self.0.push(name.to_string());
    }
}

/// Each arm's DH table written to a file in a folder (`--export-dh`).
struct Export<'a> {
    dir: &'a Path,
    result: std::io::Result<()>,
}

impl Visit for Export<'_> {
    fn arm<J: Robot>(&mut self, name: &str, chain: &SerialChain<J>, _: bool) {
        let file = self.dir.join(format!("{}.csv", slug(name)));
        let text = format!(
            "# {name}, from the kinestat catalogue\n{}",
            DhTable::from(chain)
        );
        if self.result.is_ok() {
            self.result = std::fs::write(file, text);
        }
    }
}

/// `--export-dh DIR`: every catalogue arm as a DH table file in `dir`.
pub fn export(dir: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let mut visit = Export {
        dir,
        result: Ok(()),
    };
    each_arm(&mut visit);
    visit.result
}

/// A file name for an arm: `"SCARA (RRRP)"` → `"scara-rrrp"`.
pub fn slug(name: &str) -> String {
    let lower: String = name
        .to_lowercase()
        .chars()
        .map(|c| if c.is_alphanumeric() { c } else { '-' })
        .collect();
    lower
        .split('-')
        .filter(|w| !w.is_empty())
        .collect::<Vec<_>>()
        .join("-")
}

/// Every catalogue arm of the report, with the link parameters of its tables.
pub fn each_arm(visit: &mut impl Visit) {
    let (a1, a2) = (0.7 * m, 0.45 * m);
    fn arm<J: Robot>(
        visit: &mut impl Visit,
        name: &str,
        chain: Result<SerialChain<J>, ChainError>,
        redundant: bool,
    ) {
        match chain {
            Ok(c) => visit.arm(name, &c, redundant),
            Err(e) => visit.failed(name, e),
        }
    }
    arm(visit, "PR Virtual", catalogue::pr_virtual(0.3 * m), false);
    arm(visit, "Planar RRR", catalogue::planar_rrr(a1, a2), false);
    arm(
        visit,
        "Non-planar RRR",
        catalogue::nonplanar_rrr(a1, a2, 0.2 * m),
        false,
    );
    let general = GeneralRrrParameters {
        d: [0.1 * m, 0.25 * m, 0.05 * m],
        a: [0.3 * m, a2, 0.2 * m],
        alpha: [0.6 * rad, 1.1 * rad, -0.4 * rad],
    };
    arm(visit, "General RRR", catalogue::general_rrr(general), false);
    arm(visit, "Spherical RRR", catalogue::spherical_rrr(), false);
    arm(visit, "PPP Orthogonal", catalogue::ppp(), false);
    arm(visit, "SAR (PRP)", catalogue::sar(), false);
    arm(visit, "RPR", catalogue::rpr(), false);
    arm(visit, "SCARA (RRRP)", catalogue::scara(a1, a2), false);
    arm(visit, "RRRP-2", catalogue::rrrp2(a1, a2), false);
    arm(visit, "RRRP-3", catalogue::rrrp3(a1, a2), false);
    arm(visit, "P50 (5R)", catalogue::ge_p50(a1, a2), false);
    arm(visit, "PUMA 560 (6R)", Ok(catalogue::puma560()), false);
    arm(visit, "UR5 (6R)", Ok(catalogue::ur5()), false);
    arm(
        visit,
        "Anthropomorphic Arm (7R)",
        catalogue::anthropomorphic_7r(a1, a2),
        true,
    );
    arm(
        visit,
        "Puma-260 + 1 (7R)",
        catalogue::puma260_plus_1(a1, 0.12 * m, a2),
        true,
    );
    arm(
        visit,
        "CESAR (7R)",
        catalogue::cesar(CesarParameters::default()),
        true,
    );
    arm(
        visit,
        "K-1207 (7R)",
        catalogue::k1207([0.1 * m; 6], 0.3 * m, 0.3 * m),
        true,
    );
    arm(visit, "3P-4R", catalogue::p3r4_spherical_wrist(), true);
    arm(
        visit,
        "GP66 +1 (2R-P-4R)",
        catalogue::gp66_plus_1(a1, a2),
        true,
    );
    arm(visit, "Panda (7R)", Ok(catalogue::panda()), true);
}
