//! The kinestat report: the seed's consistency tables, computed from the catalogue, and the
//! same analysis of a user's own arm read from a DH table file.
//!
//! `cargo run --release -p kinestat-report` prints readable tables; `-- --format tsv` prints
//! every row, one per frame, as tab-separated `section, manipulator, frame, quantity, value`;
//! `-- --format json` gives the rows as data, numbers as numbers and units apart; `-- --help`
//! lists the options. A bad command line (an unknown option, a value that does not parse, a
//! frame or manipulator that does not exist, joint values of the wrong count) exits with
//! status 2; a failure while running (a file that cannot be read or is no DH table, an arm
//! whose numbers overflow, a folder that cannot be written) with status 1. Either way the
//! first line of the message says what went wrong.
//!
//! Sections: `joints` (the joint values used), `rules` (the type rules at work on a planar
//! R-P arm), `3.2` (units of `det(JᵀJ)` per frame, Table 3.2), `3.3` (units of `det(J Jᵀ)`,
//! Table 3.3), `decouple` (whether `J†` is consistent — a decouple frame — in each frame),
//! `rrrp2` (the demonstration of eq. 4.42–4.54), `det-poly` (determinants of the redundant
//! arms at θᵢ = i rad as polynomials in their link parameters, and eq. A.7).
//!
//! It is written as a downstream crate of kinestat should be, and uses only kinestat's public
//! API: the options are parsed once into a value ([`options`]), each section adds rows to a
//! report passed to it ([`report`], [`sections`]), and the output formats only read the rows
//! ([`output`]).

mod catalogue;
mod options;
mod output;
mod report;
mod sections;
#[cfg(test)]
mod tests;

use options::Parsed;
use report::Failure;

/// The report for these arguments (without the program name): the text to print, or why not.
fn run<I: IntoIterator<Item = String>>(args: I) -> Result<String, Failure> {
    let options = match options::parse(args)? {
        Parsed::Answer(text) => return Ok(text),
        Parsed::Run(options) => options,
    };
    if let Some(dir) = &options.export_dh {
        catalogue::export(dir)
            .map_err(|e| Failure::Run(vec![format!("--export-dh {}: {e}", dir.display())]))?;
        return Ok(format!(
            "wrote the catalogue's DH tables to {}\n",
            dir.display()
        ));
    }
    let report = report::build(&options)?;
    Ok(output::render(&report, &options))
}

fn main() {
    match run(std::env::args().skip(1)) {
        Ok(text) => print!("{text}"),
        Err(failure) => {
            eprintln!("{}", failure.message().trim_end());
            std::process::exit(failure.status());
        }
    }
}
