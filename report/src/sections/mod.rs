//! The sections of the report, each adding its rows to a [`crate::report::Report`].

pub mod det_poly;
pub mod rrrp2;
pub mod rules;
pub mod tables;
