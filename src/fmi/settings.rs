//! The values of parameters and inputs, mapped onto the physics types.

use super::description::{
    items, BooleanVariable, IntegerVariable, RealVariable, BOOLEAN_VARIABLES, INTEGER_VARIABLES,
    REAL_VARIABLES,
};
use crate::physics::{
    FrictionLaw, FrictionParams, Inputs, Kinematics, LowSpeedDamping, ModelParams, PressureShape,
    TireParams, WheelMode, WheelParams,
};

/// Everything a master can set, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Settings {
    pub tire: TireParams,
    pub tread_stiffness_n_per_m3: f64,
    pub element_count: i32,
    pub kinematics: i32,
    pub pressure_shape: i32,
    pub pressure_limit_pa: f64,
    pub friction: FrictionParams,
    pub friction_law: i32,
    pub wheel_mode: i32,
    pub wheel_inertia_kg_m2: f64,
    pub damping: LowSpeedDamping,
    pub steady_start: bool,
    pub inputs: Inputs,
}

impl Settings {
    /// The start values of the model description.
    pub fn from_start_values() -> Settings {
        let physics = ModelParams::default();
        let mut s = Settings {
            tire: physics.tire,
            tread_stiffness_n_per_m3: physics.tread_stiffness_n_per_m3,
            element_count: physics.element_count as i32,
            kinematics: items::KINEMATICS_RIGID_ROTATION,
            pressure_shape: items::PRESSURE_SHAPE_PARABOLIC,
            pressure_limit_pa: 0.0,
            friction: physics.friction,
            friction_law: items::FRICTION_LAW_LINEAR,
            wheel_mode: items::WHEEL_MODE_PRESCRIBED,
            wheel_inertia_kg_m2: physics.wheel.inertia_kg_m2,
            damping: physics.damping,
            steady_start: true,
            inputs: Inputs::table6(&physics.tire),
        };
        for info in REAL_VARIABLES {
            if let (Some(slot), Some(start)) = (s.real_mut(info.variable), info.start) {
                *slot = start;
            }
        }
        for info in INTEGER_VARIABLES {
            if let (Some(slot), Some(start)) = (s.integer_mut(info.variable), info.start) {
                *slot = start as i32;
            }
        }
        for info in BOOLEAN_VARIABLES {
            if let (Some(slot), Some(start)) = (s.boolean_mut(info.variable), info.start) {
                *slot = start != 0.0;
            }
        }
        s
    }

    /// Where a Real parameter or input lives; None for outputs.
    pub fn real_mut(&mut self, v: RealVariable) -> Option<&mut f64> {
        use RealVariable::*;
        Some(match v {
            TireR0 => &mut self.tire.free_radius_m,
            TireWc => &mut self.tire.contact_width_m,
            TireC1 => &mut self.tire.deflection_c1_m2_per_n,
            TireC2 => &mut self.tire.deflection_c2_per_m,
            TirePo => &mut self.tire.carcass_rigidity_pa,
            TireA => &mut self.tire.length_coeff_a,
            TireB => &mut self.tire.length_coeff_b_per_m,
            TreadKx => &mut self.tread_stiffness_n_per_m3,
            PressurePLim => &mut self.pressure_limit_pa,
            FrictionMu0 => &mut self.friction.static_coefficient,
            FrictionMuMin => &mut self.friction.minimum_coefficient,
            FrictionMuK => &mut self.friction.kinetic_coefficient,
            FrictionScale => &mut self.friction.road_scale,
            FrictionBeta => &mut self.friction.speed_decay_s_per_m,
            FrictionVS => &mut self.friction.stribeck_speed_m_per_s,
            WheelJ => &mut self.wheel_inertia_kg_m2,
            TreadLowSpeedDamping => &mut self.damping.time_s,
            TreadDampingFadeSpeed => &mut self.damping.fade_speed_m_per_s,
            Fz => &mut self.inputs.load_n,
            Pa => &mut self.inputs.inflation_pa,
            V => &mut self.inputs.speed_m_per_s,
            Omega => &mut self.inputs.wheel_speed_rad_per_s,
            Tb => &mut self.inputs.brake_torque_nm,
            _ => return None,
        })
    }

    pub fn integer_mut(&mut self, v: IntegerVariable) -> Option<&mut i32> {
        use IntegerVariable::*;
        Some(match v {
            TreadN => &mut self.element_count,
            ContactKinematics => &mut self.kinematics,
            PressureShape => &mut self.pressure_shape,
            FrictionLaw => &mut self.friction_law,
            WheelMode => &mut self.wheel_mode,
        })
    }

    pub fn boolean_mut(&mut self, v: BooleanVariable) -> Option<&mut bool> {
        match v {
            BooleanVariable::InitSteady => Some(&mut self.steady_start),
        }
    }

    /// Cross-variable rules that a single min/max cannot express.
    pub fn check_combinations(&self) -> Result<(), String> {
        let inflation = self.inputs.inflation_pa + self.tire.carcass_rigidity_pa;
        if inflation <= 0.0 {
            return Err(format!(
                "pa + tire.po must be > 0 for the deflection (Eq. 2); pa = {} Pa, tire.po = {} Pa",
                self.inputs.inflation_pa, self.tire.carcass_rigidity_pa
            ));
        }
        Ok(())
    }

    /// The physics parameters these settings describe (enumerations already range-checked).
    pub fn model_params(&self) -> ModelParams {
        ModelParams {
            tire: self.tire,
            tread_stiffness_n_per_m3: self.tread_stiffness_n_per_m3,
            element_count: self.element_count.max(0) as usize,
            kinematics: if self.kinematics == items::KINEMATICS_CONSTANT_SPEED {
                Kinematics::ConstantSpeed
            } else {
                Kinematics::RigidRotation
            },
            pressure: if self.pressure_shape == items::PRESSURE_SHAPE_LIMITED {
                PressureShape::Limited {
                    limit_pa: self.pressure_limit_pa,
                }
            } else {
                PressureShape::Parabolic
            },
            friction: FrictionParams {
                law: if self.friction_law == items::FRICTION_LAW_EXPONENTIAL {
                    FrictionLaw::Exponential
                } else {
                    FrictionLaw::Linear
                },
                ..self.friction
            },
            wheel: WheelParams {
                mode: if self.wheel_mode == items::WHEEL_MODE_INTEGRATED {
                    WheelMode::Integrated
                } else {
                    WheelMode::Prescribed
                },
                inertia_kg_m2: self.wheel_inertia_kg_m2,
            },
            damping: self.damping,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The description's start values are the physics core's Table 6 defaults.
    #[test]
    fn start_values_match_the_physics_defaults() {
        let s = Settings::from_start_values();
        let physics = ModelParams::default();
        let mut expected = physics;
        expected.pressure = PressureShape::Parabolic;
        assert_eq!(s.model_params(), expected);
        let table6 = Inputs::table6(&physics.tire);
        assert_eq!(s.inputs.load_n, table6.load_n);
        assert_eq!(s.inputs.inflation_pa, table6.inflation_pa);
        assert_eq!(s.inputs.speed_m_per_s, table6.speed_m_per_s);
        assert!(
            (s.inputs.wheel_speed_rad_per_s / table6.wheel_speed_rad_per_s - 1.0).abs() < 1e-15
        );
        assert_eq!(
            s.pressure_limit_pa,
            crate::physics::model::DEFAULT_PRESSURE_LIMIT_PA
        );
        assert!(s.steady_start);
    }
}
