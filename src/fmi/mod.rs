//! The co-simulation unit around [`crate::physics`], for FMI 2.0 and FMI 3.0.
//!
//! - `description`: the interface generated from `modelDescription/` by `build.rs`;
//! - `settings`: parameters and inputs mapped onto the physics types;
//! - `state`: the state machine, one bit mask per function of either standard;
//! - `slave`: one instance, in safe Rust;
//! - `snapshot`: FMU states and their serialized form;
//! - `ffi`: the exported C functions of both standards, the only unsafe code;
//! - `types`: the C types of both standards' headers.

pub mod description;
pub mod ffi;
pub mod settings;
pub mod slave;
pub mod snapshot;
pub mod state;
pub mod status;
pub mod types;
