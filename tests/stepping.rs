//! The periodic stepping against the slot-limited reference (the speed issue): held inputs on
//! a prescribed wheel over the envelope grid of tests/envelope.rs, stepped at 1 ms and 10 ms,
//! Fx compared at every communication point, in % of μ·Fz. Slip steps over the same grid (from
//! each slip to the next) check the hand-over from slot-by-slot stepping to the shortcut.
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

/// The worst difference over the grid at steps `h`, each point from the steady state at its
/// slip to the slip `then(k)` of the grid's k-th slip: (worst, where, points). Also asserts that
/// the shortcut was taken: where it is, the two schemes differ (by rounding at least).
fn worst_over_the_grid(h: f64, then: impl Fn(usize) -> f64) -> (f64, String, usize) {
    let (mut worst, mut points, mut differing) = (0.0f64, 0, 0);
    let mut worst_at = String::new();
    for kinematics in KINEMATICS {
        for law in LAWS {
            for scale in ROAD_SCALES {
                let fast = stepped(kinematics, law, scale, Stepping::Periodic);
                let reference = stepped(kinematics, law, scale, Stepping::SlotLimited);
                for load in LOADS_N {
                    for pa in PRESSURES_PA {
                        for v in SPEEDS_M_PER_S {
                            for (k, s) in SLIPS.iter().enumerate() {
                                let first = at_slip(&fast, load, pa, v, *s);
                                let next = at_slip(&fast, load, pa, v, then(k));
                                let d = worst_difference(&fast, &reference, &first, &next, h);
                                points += 1;
                                differing += usize::from(d > 0.0);
                                if d > worst {
                                    worst = d;
                                    worst_at = format!("{kinematics:?} {law:?} scale {scale} Fz {load} pa {pa} V {v} slip {s} -> {}", then(k));
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    // Below 3 m/s (a quarter of the grid) both step slot by slot; above, the shortcut runs.
    assert!(
        differing >= points / 2,
        "the schemes differ at {differing} of {points} points only"
    );
    (worst, worst_at, points)
}

#[test]
fn periodic_stepping_follows_the_slot_limited_reference_over_the_envelope() {
    for h in [1e-3, 1e-2] {
        let (worst, worst_at, points) = worst_over_the_grid(h, |k| SLIPS[k]);
        println!(
            "h = {h} s, {points} points: worst {:.3} % of mu*Fz ({worst_at})",
            100.0 * worst
        );
        assert!(worst <= 0.002, "h = {h}: {worst} at {worst_at}");
    }
}

#[test]
fn after_slip_steps_over_the_envelope_the_periodic_shortcut_takes_over_where_the_reference_settles()
{
    // From the steady state at one slip of the grid to the next one: the tread crosses the
    // contact slot by slot until the periodic shortcut takes over, a transit later.
    for h in [1e-3, 1e-2] {
        let (worst, worst_at, points) = worst_over_the_grid(h, |k| SLIPS[(k + 1) % SLIPS.len()]);
        println!(
            "slip steps, h = {h} s, {points} points: worst {:.3} % of mu*Fz ({worst_at})",
            100.0 * worst
        );
        assert!(worst <= 0.002, "h = {h}: {worst} at {worst_at}");
    }
}
