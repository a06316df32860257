//! BrakeContact: a braking tire–road contact with dynamic friction, as an FMI 2.0 and an
//! FMI 3.0 co-simulation unit from one library.
//!
//! - [`physics`]: the model, safe Rust with no FMI knowledge.
//! - `fmi`: the FMU around it; its `ffi` module is the only unsafe code.

pub mod fmi;
pub mod physics;
