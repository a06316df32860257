//! The free rolling radius laws (`tire.rollingRadius`): a/atan(a/h) by default, MF-Tyre's
//! effective rolling radius as the alternative, against hand values and the load step.

use brake_contact::physics::geometry::free_rolling_radius;
use brake_contact::physics::*;

/// The paper's tire with MF's law at its default coefficients (BREFF 8.4, DREFF 0.27,
/// FREFF 0.07, FNOMIN 3000 N, Cz 1.3e5 N/m) and the constant-speed brush it needs.
fn mf_params() -> ModelParams {
    let mut p = ModelParams::default();
    p.tire.rolling_radius = RollingRadiusLaw::MagicFormula;
    p.kinematics = Kinematics::ConstantSpeed;
    p
}

/// Hand values at 2 kN and 6.5 kN, 2 bar: Eq. 2 by its closed form, dR = q + √(q² + C1·Fz),
/// q = C2·Fz/(2·pa), then re = R0 − ρ0·(DREFF·atan(BREFF·dR/ρ0) + FREFF·dR/ρ0),
/// ρ0 = 3000/1.3e5 m (computed apart from the unit, to 17 digits).
#[test]
fn mf_law_gives_the_hand_values_at_two_loads() {
    let p = mf_params();
    for (load, dr, re) in [
        (2000.0, 0.016892339699089636, 0.27283480094882806),
        (6500.0, 0.04426402172030236, 0.27030046722308343),
    ] {
        let c = Contact::new(&p.tire, p.pressure, load, 2e5).unwrap();
        assert!(
            (c.deflection_m / dr - 1.0).abs() < 1e-14,
            "dR {}",
            c.deflection_m
        );
        assert!(
            (c.free_rolling_radius_m - re).abs() < 1e-13,
            "re {} vs {re} at {load} N",
            c.free_rolling_radius_m
        );
    }
    // About a tenth of each millimetre of deflection (2.5 mm over 27.4 mm), where
    // a/atan(a/h) gives about a half: the 0.2703 m at 2 kN and 0.2571 m at 6.5 kN.
    let d = ModelParams::default();
    let eq9 = |load: f64| {
        Contact::new(&d.tire, d.pressure, load, 2e5)
            .unwrap()
            .free_rolling_radius_m
    };
    assert!((eq9(2000.0) - 0.2703).abs() < 5e-5, "{}", eq9(2000.0));
    assert!((eq9(6500.0) - 0.2571).abs() < 5e-5, "{}", eq9(6500.0));
    // Off the ground both laws give R0.
    let air = Contact::new(&p.tire, p.pressure, 0.0, 2e5).unwrap();
    assert_eq!(air.free_rolling_radius_m, p.tire.free_radius_m);
}

/// The default is a/atan(a/h), bit for bit, whatever the MF coefficients hold.
#[test]
fn the_default_law_is_a_over_atan_a_over_h_bit_for_bit() {
    let mut p = ModelParams::default();
    assert_eq!(p.tire.rolling_radius, RollingRadiusLaw::Contact);
    p.tire.effective_radius.breff = 3.0;
    for load in [500.0, 3000.0, 6500.0] {
        let c = Contact::new(&p.tire, p.pressure, load, 2e5).unwrap();
        let expected = free_rolling_radius(c.half_length_m, c.loaded_radius_m);
        assert_eq!(c.free_rolling_radius_m.to_bits(), expected.to_bits());
        let direct = c.half_length_m / (c.half_length_m / c.loaded_radius_m).atan();
        assert!((c.free_rolling_radius_m / direct - 1.0).abs() < 1e-15);
    }
}

/// |Fx|/Fz after a load step from 3.4 to 5 kN at the spin held where the wheel rolled free at
/// 3.4 kN (40 m/s, 2 bar, constant-speed brush, prescribed wheel), once the tread has renewed.
fn load_step_force_ratio(p: ModelParams) -> f64 {
    let c = Contact::new(&p.tire, p.pressure, 3400.0, 2e5).unwrap();
    let before = Inputs {
        load_n: 3400.0,
        inflation_pa: 2e5,
        speed_m_per_s: 40.0,
        wheel_speed_rad_per_s: 40.0 / c.free_rolling_radius_m,
        ..Inputs::table6(&p.tire)
    };
    let mut m = ContactModel::new(p, &before, Start::Steady).unwrap();
    assert!(m.report().longitudinal_force_n.abs() < 1e-3 * 3400.0);
    let after = Inputs {
        load_n: 5000.0,
        ..before
    };
    for _ in 0..100 {
        m.advance(1e-3, &after).unwrap();
    }
    let fx = m.report().longitudinal_force_n;
    let steady = steady::solve(&p, &after, p.element_count).unwrap();
    assert!((fx - steady.totals.longitudinal_force_n).abs() < 1e-3 * 5000.0);
    fx / 5000.0
}

/// The case: with a/atan(a/h) the load step alone brakes at Fx = −0.20·Fz (the issue
/// says −0.21), as re falls with the deflection by about half of it; with MF's law, which
/// falls by about a tenth, the same step brakes at −0.037·Fz, less than a fifth of that.
#[test]
fn a_load_step_at_held_spin_barely_brakes_with_the_mf_law() {
    let eq9 = ModelParams {
        kinematics: Kinematics::ConstantSpeed,
        ..ModelParams::default()
    };
    let with_eq9 = load_step_force_ratio(eq9);
    assert!((with_eq9 + 0.20).abs() < 0.01, "Eq. 9: Fx/Fz = {with_eq9}");
    let with_mf = load_step_force_ratio(mf_params());
    assert!(with_mf < 0.0, "the deflection still grows: {with_mf}");
    assert!(
        with_mf.abs() < 0.2 * with_eq9.abs(),
        "MF: Fx/Fz = {with_mf}"
    );
}

/// MF's law is refused with the rigid rotation (whose tread is force-free at a/atan(a/h)
/// only) and where its re leaves (0, R0] before the deflection limit, naming the variables.
#[test]
fn mf_law_refuses_the_rigid_rotation_and_a_radius_that_vanishes() {
    let mut p = mf_params();
    p.kinematics = Kinematics::RigidRotation;
    let e = p.validate().unwrap_err().to_string();
    assert!(
        e.contains("contact.kinematics") && e.contains("tire.rollingRadius = 2"),
        "{e}"
    );
    let mut p = mf_params();
    p.tire.effective_radius.freff = 10.0;
    let e = p.validate().unwrap_err().to_string();
    assert!(e.contains("tire.FREFF"), "{e}");
    let mut p = mf_params();
    p.tire.effective_radius.vertical_stiffness_n_per_m = 0.0;
    let e = p.validate().unwrap_err().to_string();
    assert!(e.contains("tire.Cz"), "{e}");
    assert!(mf_params().validate().is_ok());
}
