//! Wheel spin (docs/model.md, The wheel): J·dω/dt = −Fx·h + Td − Tb·sgn(ω), the brake a Coulomb
//! torque; `tire_torque_nm` below is −Fx·h + Td, everything on the wheel but the brake.

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum WheelMode {
    /// ω is an input; Tb only feeds the reported acceleration.
    Prescribed,
    /// The unit integrates ω in the same substeps as the tread.
    Integrated,
}

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WheelParams {
    pub mode: WheelMode,
    /// J, spin inertia of wheel and brake (kg·m²).
    pub inertia_kg_m2: f64,
}

impl Default for WheelParams {
    fn default() -> Self {
        WheelParams {
            mode: WheelMode::Prescribed,
            inertia_kg_m2: 1.0,
        }
    }
}

/// dω/dt with the brake as a Coulomb torque: a stopped wheel stays stopped while the tire's
/// and drive torque −Fx·h + Td does not exceed Tb; otherwise the brake opposes the motion (or
/// that torque).
pub fn angular_acceleration(
    omega_rad_per_s: f64,
    tire_torque_nm: f64,
    brake_torque_nm: f64,
    inertia_kg_m2: f64,
) -> f64 {
    let brake_sign = if omega_rad_per_s > 0.0 {
        1.0
    } else if omega_rad_per_s < 0.0 {
        -1.0
    } else if tire_torque_nm.abs() <= brake_torque_nm {
        return 0.0;
    } else {
        tire_torque_nm.signum()
    };
    (tire_torque_nm - brake_torque_nm * brake_sign) / inertia_kg_m2
}

/// One substep of spin. The brake can stop the wheel but never reverse it: a crossing of
/// zero ends at zero, and the next substep decides whether the wheel breaks loose.
pub fn spin(
    omega_rad_per_s: f64,
    tire_torque_nm: f64,
    brake_torque_nm: f64,
    inertia_kg_m2: f64,
    dt: f64,
) -> f64 {
    let accel = angular_acceleration(
        omega_rad_per_s,
        tire_torque_nm,
        brake_torque_nm,
        inertia_kg_m2,
    );
    let next = omega_rad_per_s + dt * accel;
    let braking_through_zero = omega_rad_per_s != 0.0
        && next.signum() != omega_rad_per_s.signum()
        && tire_torque_nm.abs() <= brake_torque_nm;
    if braking_through_zero || (omega_rad_per_s != 0.0 && next == 0.0) {
        0.0
    } else {
        next
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brake_holds_a_stopped_wheel() {
        assert_eq!(spin(0.0, 500.0, 600.0, 1.0, 1e-3), 0.0);
        assert_eq!(angular_acceleration(0.0, -500.0, 600.0, 1.0), 0.0);
        // A tire torque above the brake's turns the wheel, against the brake.
        assert!((spin(0.0, 700.0, 600.0, 1.0, 1e-3) - 0.1).abs() < 1e-12);
    }

    #[test]
    fn brake_stops_but_does_not_reverse() {
        // 1 rad/s, 1000 N·m of brake, J = 1: 1 ms would take it to 0 exactly, 2 ms beyond.
        assert_eq!(spin(1.0, 0.0, 1000.0, 1.0, 2e-3), 0.0);
        assert_eq!(spin(-1.0, 0.0, 1000.0, 1.0, 2e-3), 0.0);
        assert!((spin(10.0, 0.0, 1000.0, 1.0, 2e-3) - 8.0).abs() < 1e-12);
    }
}
