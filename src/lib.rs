//! BrakeContact: a braking tire–road contact with dynamic friction, as an FMI 2.0
//! co-simulation unit.
//!
//! - [`physics`]: the model, safe Rust with no FMI knowledge.
//! - `fmi`: the FMU around it; its `ffi` module is the only unsafe code.

// Units are written in brackets, [m] or [N/m³], which rustdoc would take for links.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod fmi;
pub mod physics;
