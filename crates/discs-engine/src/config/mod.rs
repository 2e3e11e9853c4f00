//! What a scene is made of, before any physics runs: every parameter declared once, the values
//! each takes, and the error that names a bad one.

pub mod error;
pub mod param;
pub mod values;
