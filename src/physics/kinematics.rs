//! Where a tread base point is, and how fast it moves, as the wheel turns (Eq. 6–8).
//!
//! Positions are written in a normalised coordinate ξ ∈ [−1, 1] that a base point crosses at
//! the constant rate ω·re/a; ξ = +1 is the leading edge for forward rolling. For the rigid
//! rotation ξ = φ/φa with x = h·tan φ, so V1 = dx/dt = ω·h/cos²φ = ω·(h² + x²)/h (Eq. 6).
//! For the constant-speed brush x = a·ξ and V1 = ω·re.

use super::geometry::Contact;
use super::math;

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Kinematics {
    /// The paper's rigid rotation, V1(x) = ω·(h² + x²)/h.
    RigidRotation,
    /// The classic brush: V1 = ω·re everywhere.
    ConstantSpeed,
}

impl Kinematics {
    /// Base-point x at the `count + 1` equally spaced ξ nodes from +1 down to −1.
    /// The rigid rotation uses tan(φ − δ) = (tan φ − tan δ)/(1 + tan φ·tan δ) to avoid a tan per
    /// node.
    pub fn fill_nodes(self, contact: &Contact, nodes: &mut [f64]) {
        let count = nodes.len() - 1;
        let a = contact.half_length_m;
        match self {
            Kinematics::ConstantSpeed => {
                for (k, x) in nodes.iter_mut().enumerate() {
                    *x = a * (1.0 - 2.0 * k as f64 / count as f64);
                }
            }
            Kinematics::RigidRotation => {
                let h = contact.loaded_radius_m;
                let phi_a = math::atan(a / h);
                let tan_step = math::tan(2.0 * phi_a / count as f64);
                let mut tan_phi = a / h;
                for x in nodes.iter_mut() {
                    *x = h * tan_phi;
                    tan_phi = (tan_phi - tan_step) / (1.0 + tan_phi * tan_step);
                }
            }
        }
        // Exact edges, whatever the recurrence accumulated.
        nodes[0] = a;
        nodes[count] = -a;
    }

    /// V1(x) for a wheel spinning at ω ≥ 0 in the travel frame.
    #[inline]
    pub fn base_speed(self, contact: &Contact, omega_rad_per_s: f64, x_m: f64) -> f64 {
        self.base_speed_law(contact, omega_rad_per_s).at(x_m)
    }

    /// V1(x) as c0 + c2·x², its coefficients computed once for a sweep of the tread.
    #[inline]
    pub fn base_speed_law(self, contact: &Contact, omega_rad_per_s: f64) -> BaseSpeed {
        match self {
            Kinematics::RigidRotation => {
                let h = contact.loaded_radius_m;
                BaseSpeed {
                    at_centre_m_per_s: omega_rad_per_s * h,
                    curvature_per_m_s: omega_rad_per_s / h,
                }
            }
            Kinematics::ConstantSpeed => BaseSpeed {
                at_centre_m_per_s: omega_rad_per_s * contact.free_rolling_radius_m,
                curvature_per_m_s: 0.0,
            },
        }
    }

    /// x of a point ξ (the node map, evaluated directly).
    pub fn x(self, contact: &Contact, xi: f64) -> f64 {
        let a = contact.half_length_m;
        match self {
            Kinematics::RigidRotation => {
                let h = contact.loaded_radius_m;
                h * math::tan(xi * math::atan(a / h))
            }
            Kinematics::ConstantSpeed => a * xi,
        }
    }

    /// ξ of a point x (inverse of the node map): atan(x/h)/φa for the rigid rotation, x/a for
    /// the brush.
    pub fn xi(self, contact: &Contact, x_m: f64) -> f64 {
        let a = contact.half_length_m;
        match self {
            Kinematics::RigidRotation => {
                let h = contact.loaded_radius_m;
                math::atan(x_m / h) / math::atan(a / h)
            }
            Kinematics::ConstantSpeed => x_m / a,
        }
    }
}

/// V1(x) = c0 + c2·x² (Eq. 6 for the rigid rotation, ω·(h² + x²)/h; c2 = 0 for the brush).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseSpeed {
    pub at_centre_m_per_s: f64,
    pub curvature_per_m_s: f64,
}

impl BaseSpeed {
    #[inline(always)]
    pub fn at(&self, x_m: f64) -> f64 {
        self.at_centre_m_per_s + self.curvature_per_m_s * (x_m * x_m)
    }
}

/// dξ/dt = ω·re/a, the same for both kinematics (for the rigid rotation ω/φa = ω·re/a).
#[inline]
pub fn xi_rate(contact: &Contact, omega_rad_per_s: f64) -> f64 {
    omega_rad_per_s * contact.free_rolling_radius_m / contact.half_length_m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::geometry::TireParams;
    use crate::physics::pressure::PressureShape;

    #[test]
    fn rigid_nodes_follow_h_tan_phi_and_speed_matches_eq6() {
        let c = Contact::new(
            &TireParams::default(),
            PressureShape::Parabolic,
            3000.0,
            2e5,
        )
        .unwrap();
        let mut nodes = vec![0.0; 41];
        Kinematics::RigidRotation.fill_nodes(&c, &mut nodes);
        let h = c.loaded_radius_m;
        let phi_a = (c.half_length_m / h).atan();
        for (k, &x) in nodes.iter().enumerate() {
            let phi = phi_a * (1.0 - 2.0 * k as f64 / 40.0);
            assert!((x - h * phi.tan()).abs() < 1e-13);
        }
        // V1 = dx/dt with dξ/dt = ω·re/a, by finite difference.
        let omega = 100.0;
        let x = 0.03;
        let xi = Kinematics::RigidRotation.xi(&c, x);
        let d = 1e-7;
        let x_of = |xi: f64| h * (xi * phi_a).tan();
        let dx_dxi = (x_of(xi + d) - x_of(xi - d)) / (2.0 * d);
        let v1 = dx_dxi * xi_rate(&c, omega);
        let eq6 = Kinematics::RigidRotation.base_speed(&c, omega, x);
        assert!((v1 - eq6).abs() < 1e-6 * eq6);
    }
}
