//! Why a contact cannot be computed.

use std::fmt;

/// A typed reason, naming the quantity and its value; the physics never returns NaN instead.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactError {
    /// An input or parameter is NaN or infinite.
    NonFinite { quantity: &'static str, value: f64 },
    /// A parameter is outside the range where the model means anything.
    OutOfRange {
        quantity: &'static str,
        value: f64,
        valid: &'static str,
    },
    /// Eq. 2 needs pa + po > 0.
    NoInflation { inflation_plus_carcass_pa: f64 },
    /// The deflection reaches the free radius: the rim is on the road.
    DeflectionExceedsRadius {
        deflection_m: f64,
        free_radius_m: f64,
    },
    /// Eq. 3 has no real root at this deflection for these constants.
    NoContactLength { deflection_m: f64, k: f64 },
}

impl fmt::Display for ContactError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ContactError::NonFinite { quantity, value } => {
                write!(f, "{quantity} = {value} is not a finite number")
            }
            ContactError::OutOfRange {
                quantity,
                value,
                valid,
            } => write!(f, "{quantity} = {value} is outside its valid range {valid}"),
            ContactError::NoInflation {
                inflation_plus_carcass_pa,
            } => write!(
                f,
                "pa + po = {inflation_plus_carcass_pa} Pa; the deflection (Eq. 2) needs pa + po > 0"
            ),
            ContactError::DeflectionExceedsRadius {
                deflection_m,
                free_radius_m,
            } => write!(
                f,
                "deflection dR = {deflection_m} m reaches the free radius R0 = {free_radius_m} m: no contact geometry"
            ),
            ContactError::NoContactLength { deflection_m, k } => write!(
                f,
                "Eq. 3 has no contact length at deflection dR = {deflection_m} m (k = {k}): (k*R0)^2 < (R0 - dR)^2"
            ),
        }
    }
}

impl std::error::Error for ContactError {}

/// Rejects NaN and infinities with the quantity's name.
pub(crate) fn finite(quantity: &'static str, value: f64) -> Result<f64, ContactError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ContactError::NonFinite { quantity, value })
    }
}
