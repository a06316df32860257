//! The periodic stepping against the slot-limited reference (the speed issue): held inputs on
//! a prescribed wheel over the envelope grid of tests/envelope.rs, stepped at 1 ms and 10 ms,
//! Fx compared at every communication point, in % of μ·Fz. A transient (a slip step, then
//! held inputs) checks the hand-over from slot-by-slot stepping to the periodic shortcut.
//! The worst figures are printed (`cargo test --release --test stepping -- --nocapture`) and
//! quoted in the README.

use brake_contact::physics::*;

mod grid;
use grid::*;

/// The grid's model with the given stepping.
fn stepped(
    kinematics: Kinematics,
    law: FrictionLaw,
    scale: f64,
    stepping: Stepping,
) -> ModelParams {
    ModelParams {
        stepping,
        ..params(kinematics, law, scale, model::DEFAULT_ELEMENT_COUNT)
    }
}

/// Largest |Fx_periodic − Fx_reference| / (μmax·Fz) over three transits (at least three steps)
/// of steps `h`, both from `first` for one transit and then `then` held.
fn worst_difference(
    fast: &ModelParams,
    reference: &ModelParams,
    first: &Inputs,
    then: &Inputs,
    h: f64,
) -> f64 {
    let mut a = ContactModel::new(*fast, first, Start::Steady).unwrap();
    let mut b = ContactModel::new(*reference, first, Start::Steady).unwrap();
    let transit = a.contact().half_length_m * 2.0 / first.speed_m_per_s.abs();
    let steps = ((3.0 * transit / h).ceil() as usize).max(3);
    let mu_fz = fast.friction.max_coefficient() * first.load_n;
    let mut worst: f64 = 0.0;
    for k in 0..steps {
        let inputs = if (k as f64) * h < transit {
            first
        } else {
            then
        };
        a.advance(h, inputs).unwrap();
        b.advance(h, inputs).unwrap();
        let (fa, fb) = (a.longitudinal_force_n(), b.longitudinal_force_n());
        assert!(fa.is_finite());
        worst = worst.max((fa - fb).abs() / mu_fz);
    }
    worst
}

#[test]
fn periodic_stepping_follows_the_slot_limited_reference_over_the_envelope() {
    for h in [1e-3, 1e-2] {
        let (mut worst, mut points) = (0.0f64, 0);
        let mut worst_at = String::new();
        for kinematics in KINEMATICS {
            for law in LAWS {
                for scale in ROAD_SCALES {
                    let fast = stepped(kinematics, law, scale, Stepping::Periodic);
                    let reference = stepped(kinematics, law, scale, Stepping::SlotLimited);
                    for load in LOADS_N {
                        for pa in PRESSURES_PA {
                            for v in SPEEDS_M_PER_S {
                                for s in SLIPS {
                                    let inputs = at_slip(&fast, load, pa, v, s);
                                    let d =
                                        worst_difference(&fast, &reference, &inputs, &inputs, h);
                                    points += 1;
                                    if d > worst {
                                        worst = d;
                                        worst_at = format!("{kinematics:?} {law:?} scale {scale} Fz {load} pa {pa} V {v} slip {s}");
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        println!(
            "h = {h} s, {points} points: worst {:.3} % of mu*Fz ({worst_at})",
            100.0 * worst
        );
        assert!(worst <= 0.002, "h = {h}: {worst} at {worst_at}");
    }
}

#[test]
fn after_a_slip_step_the_periodic_stepping_takes_over_where_the_reference_settles() {
    let mut worst: f64 = 0.0;
    for kinematics in KINEMATICS {
        for law in LAWS {
            for (scale, v) in [(1.0, 30.0), (0.3, 60.0), (0.6, 10.0)] {
                let fast = stepped(kinematics, law, scale, Stepping::Periodic);
                let reference = stepped(kinematics, law, scale, Stepping::SlotLimited);
                for (s0, s1) in [(0.02, 0.15), (0.15, -0.05), (0.0, 1.0), (0.3, 0.01)] {
                    let first = at_slip(&fast, 3000.0, 2e5, v, s0);
                    let then = at_slip(&fast, 3000.0, 2e5, v, s1);
                    for h in [1e-3, 1e-2] {
                        let d = worst_difference(&fast, &reference, &first, &then, h);
                        worst = worst.max(d);
                        assert!(
                            d <= 0.002,
                            "{kinematics:?} {law:?} {scale} {v} {s0}->{s1} h {h}: {d}"
                        );
                    }
                }
            }
        }
    }
    println!(
        "slip steps: worst periodic vs slot-limited {:.3} % of mu*Fz",
        100.0 * worst
    );
}
