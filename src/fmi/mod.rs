//! The FMI 2.0 co-simulation unit around [`crate::physics`].
//!
//! - `description`: the interface generated from `modelDescription/` by `build.rs`;
//! - `settings`: parameters and inputs mapped onto the physics types;
//! - `state`: the state machine, one bit mask per function;
//! - `slave`: one instance, in safe Rust;
//! - `snapshot`: FMU states and their serialized form;
//! - `ffi`: the exported C functions, the only unsafe code.

pub mod description;
pub mod ffi;
pub mod settings;
pub mod slave;
pub mod snapshot;
pub mod state;
pub mod status;
pub mod types;
