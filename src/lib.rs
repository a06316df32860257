//! BrakeContact: a braking tire–road contact with dynamic friction, as an FMI 2.0 and an
//! FMI 3.0 co-simulation unit from one library.
//!
//! - [`physics`]: the model, safe Rust with no FMI knowledge.
//! - `fmi`: the FMU around it; its `ffi` module is the only unsafe code.

pub mod fmi;
// The physics docs write units in brackets, [m] or [N/m³], which rustdoc takes for links;
// until they are escaped there (and its links to private items resolved), the checks are off
// for that module alone.
#[allow(rustdoc::broken_intra_doc_links, rustdoc::private_intra_doc_links)]
pub mod physics;
