//! The periodic stepping against the slot-limited reference (the speed issue): held inputs on
//! a prescribed wheel over the envelope grid of tests/envelope.rs, stepped at 1 ms and 10 ms,
//! Fx compared at every communication point, in % of μ·Fz. Slip steps over the same grid (from
//! each slip to the next) check the hand-over from slot-by-slot stepping to the shortcut.
//! The worst figures are printed (`cargo test --release --test stepping -- --nocapture`) and
//! quoted in the README.

use brake_contact::physics::*;

mod grid;
use grid::*;

/// The grid's parameters with a stepping: the unit's, or a reference (the `reference-steppers`
/// feature).
#[derive(Debug, Clone, Copy)]
struct Stepped {
    params: ModelParams,
    stepping: Stepping,
}

impl Stepped {
    /// The model from the steady state of `first`.
    fn model(&self, first: &Inputs) -> ContactModel {
        ContactModel::new(self.params, first, Start::Steady)
            .unwrap()
            .with_stepping(self.stepping)
    }
}

impl std::ops::Deref for Stepped {
    type Target = ModelParams;
    fn deref(&self) -> &ModelParams {
        &self.params
    }
}

impl std::ops::DerefMut for Stepped {
    fn deref_mut(&mut self) -> &mut ModelParams {
        &mut self.params
    }
}

/// The grid's model with the given stepping.
fn stepped(kinematics: Kinematics, law: FrictionLaw, scale: f64, stepping: Stepping) -> Stepped {
    Stepped {
        params: params(kinematics, law, scale, model::DEFAULT_ELEMENT_COUNT),
        stepping,
    }
}

/// Largest |Fx_periodic − Fx_reference| / (μmax·Fz) over three transits (at least three steps)
/// of steps `h`, both from `first` for one transit and then `then` held.
fn worst_difference(
    fast: &Stepped,
    reference: &Stepped,
    first: &Inputs,
    then: &Inputs,
    h: f64,
) -> f64 {
    let mut a = fast.model(first);
    let mut b = reference.model(first);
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
                let fast = stepped(kinematics, law, scale, Stepping::MultiSlot);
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

/// The integrated wheel at one grid point: from the steady state at `first`, held by the torque
/// that balances it, the brake (or drive) torque steps by 5 % of μ·Fz·h, and the wheel runs three
/// transits (at least 20 ms) of communication steps `h`, each taken in `substeps` advances. Fx
/// at every communication point.
fn after_a_torque_step(p: &Stepped, first: &Inputs, h: f64, substeps: usize) -> Vec<f64> {
    let mut m = p.model(first);
    let h_r = m.contact().loaded_radius_m;
    let balance = -m.longitudinal_force_n() * h_r;
    let step_nm = 0.05 * p.friction.road_scale * first.load_n * h_r;
    let inputs = if balance >= 0.0 {
        Inputs {
            brake_torque_nm: balance + step_nm,
            ..*first
        }
    } else {
        Inputs {
            drive_torque_nm: -balance + step_nm,
            ..*first
        }
    };
    let transit = m.contact().half_length_m * 2.0 / first.speed_m_per_s;
    let steps = ((3.0 * transit).max(0.02) / h).ceil() as usize;
    (0..steps)
        .map(|_| {
            for _ in 0..substeps {
                m.advance(h / substeps as f64, &inputs).unwrap();
            }
            let fx = m.longitudinal_force_n();
            assert!(fx.is_finite());
            fx
        })
        .collect()
}

/// The largest difference of two force histories in units of μmax·Fz.
fn largest(a: &[f64], b: &[f64], mu_fz: f64) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / mu_fz)
        .fold(0.0, f64::max)
}

/// Over the grid's roads, loads, pressures and the slips within ±30 % (beyond, the wheel locks
/// or spins up and leaves the torque step's regime), at speeds `speeds`, an integrated wheel
/// after a torque step: `each(fast, the grid point, μ·Fz)` for every point; returns the worst
/// of what it gives and where.
fn over_the_grid_after_torque_steps(
    speeds: &[f64],
    mut each: impl FnMut(&Stepped, &Inputs, f64) -> f64,
) -> (f64, String, usize) {
    let (mut worst, mut worst_at, mut points) = (0.0f64, String::new(), 0);
    for kinematics in KINEMATICS {
        for law in LAWS {
            for scale in ROAD_SCALES {
                let mut fast = stepped(kinematics, law, scale, Stepping::MultiSlot);
                fast.wheel.mode = WheelMode::Integrated;
                for load in LOADS_N {
                    for pa in PRESSURES_PA {
                        for v in speeds {
                            for s in SLIPS.into_iter().filter(|s| s.abs() < 0.5) {
                                let first = at_slip(&fast, load, pa, *v, s);
                                let d = each(&fast, &first, fast.friction.max_coefficient() * load);
                                points += 1;
                                if d > worst {
                                    worst = d;
                                    worst_at = format!(
                                        "{kinematics:?} {law:?} scale {scale} Fz {load} pa {pa} V {v} slip {s}"
                                    );
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    (worst, worst_at, points)
}

#[test]
fn an_integrated_wheels_travels_follow_the_slot_by_slot_tread_over_the_envelope() {
    // The same wheel scheme both sides, the tread moved slot by slot in the reference: the
    // travel's own error (moves of many slots in one update).
    for h in [1e-3, 1e-2] {
        let mut differing = 0;
        let (worst, worst_at, points) =
            over_the_grid_after_torque_steps(&SPEEDS_M_PER_S, |fast, first, mu_fz| {
                let reference = Stepped {
                    stepping: Stepping::SlotLimitedTread,
                    ..*fast
                };
                let d = largest(
                    &after_a_torque_step(fast, first, h, 1),
                    &after_a_torque_step(&reference, first, h, 1),
                    mu_fz,
                );
                differing += usize::from(d > 0.0);
                d
            });
        println!(
            "integrated wheel, travel vs slot-by-slot tread, h = {h} s, {points} points: worst {:.4} % of mu*Fz ({worst_at})",
            100.0 * worst
        );
        assert!(worst <= 0.002, "h = {h}: {worst} at {worst_at}");
        // Below 3 m/s (the low-speed damping) both step slot by slot; elsewhere a sliding tip's
        // one update over a long stretch leaves rounding at least.
        assert!(
            differing >= points / 2,
            "the schemes differ at {differing} of {points} points only"
        );
    }
}

#[test]
fn an_integrated_wheel_at_1_ms_is_as_close_to_fine_steps_with_travels_as_slot_by_slot() {
    // Against 20 µs steps of the slot-limited stepping (the converged solution), the travel with
    // its implicit wheel at 1 ms steps, and the slot-limited stepping with its explicit wheel at
    // 1 ms: the travel may not be the farther by more than 0.05 % of mu*Fz at any point.
    let (mut worst_fast, mut worst_slots) = (0.0f64, 0.0f64);
    let (worst, worst_at, points) =
        over_the_grid_after_torque_steps(&[10.0, 40.0], |fast, first, mu_fz| {
            let slots = Stepped {
                stepping: Stepping::SlotLimited,
                ..*fast
            };
            let fine = after_a_torque_step(&slots, first, 1e-3, 50);
            let d_fast = largest(&after_a_torque_step(fast, first, 1e-3, 1), &fine, mu_fz);
            let d_slots = largest(&after_a_torque_step(&slots, first, 1e-3, 1), &fine, mu_fz);
            worst_fast = worst_fast.max(d_fast);
            worst_slots = worst_slots.max(d_slots);
            d_fast - d_slots
        });
    println!(
        "integrated wheel at 1 ms against 20 us steps, {points} points: travel worst {:.3} %, slot-limited worst {:.3} % of mu*Fz; travel farther by {:.3} % at most ({worst_at})",
        100.0 * worst_fast,
        100.0 * worst_slots,
        100.0 * worst
    );
    assert!(worst <= 0.0005, "{worst} at {worst_at}");
}

/// The triangle at time t (in steps) that the ramps follow: 0, up to 1, down to −1 and back
/// over 10 steps.
fn triangle(t: f64) -> f64 {
    let phase = (t / 10.0).fract();
    if phase < 0.25 {
        4.0 * phase
    } else if phase < 0.75 {
        2.0 - 4.0 * phase
    } else {
        4.0 * phase - 4.0
    }
}

/// One communication step of `h` whose inputs ramp from `start` to `end`, taken as `pieces`
/// advances along that ramp (every input linear in time, the ends exact).
fn advance_in_pieces(m: &mut ContactModel, h: f64, pieces: usize, start: &Inputs, end: &Inputs) {
    let on_the_ramp = |i: usize| match i {
        0 => *start,
        i if i == pieces => *end,
        _ => start.lerp(end, i as f64 / pieces as f64),
    };
    for i in 0..pieces {
        m.advance_ramp(h / pieces as f64, &on_the_ramp(i), &on_the_ramp(i + 1))
            .unwrap();
    }
}

/// Inputs whose ends of step follow a triangle (fmi2SetRealInputDerivatives), from the steady
/// state at `first`: the load ±10 % and, on a prescribed wheel, the slip by ±(20 % of itself + 1
/// point); on an integrated one, the torque that holds `first` rises by up to 5 % of μ·Fz·h and
/// falls back. Over three transits (at least 20 steps), each step of `h` taken as `pieces` ramps
/// of h/pieces along the step's own linear ramp; Fx at every communication point.
fn under_ramps(p: &Stepped, first: &Inputs, h: f64, pieces: usize) -> Vec<f64> {
    let mut m = p.model(first);
    let (re, h_r) = (
        m.contact().free_rolling_radius_m,
        m.contact().loaded_radius_m,
    );
    let slip = 1.0 - first.wheel_speed_rad_per_s * re / first.speed_m_per_s;
    let balance = -m.longitudinal_force_n() * h_r;
    let torque_step = 0.05 * p.friction.max_coefficient() * first.load_n * h_r;
    let transit = m.contact().half_length_m * 2.0 / first.speed_m_per_s;
    let steps = ((3.0 * transit / h).ceil() as usize).max(20);
    let at = |t: f64| {
        let tri = triangle(t);
        let s = slip * (1.0 + 0.2 * tri) + 0.01 * tri;
        let torque = balance.abs() + 0.5 * (1.0 + tri) * torque_step;
        let (brake_torque_nm, drive_torque_nm) = match p.wheel.mode {
            WheelMode::Prescribed => (0.0, 0.0),
            WheelMode::Integrated if balance >= 0.0 => (torque, 0.0),
            WheelMode::Integrated => (0.0, torque),
        };
        Inputs {
            load_n: first.load_n * (1.0 + 0.1 * tri),
            wheel_speed_rad_per_s: (1.0 - s) * first.speed_m_per_s / re,
            brake_torque_nm,
            drive_torque_nm,
            ..*first
        }
    };
    (0..steps)
        .map(|k| {
            advance_in_pieces(&mut m, h, pieces, &at(k as f64), &at(k as f64 + 1.0));
            let fx = m.longitudinal_force_n();
            assert!(fx.is_finite());
            fx
        })
        .collect()
}

#[test]
fn ramped_inputs_follow_the_ramp_taken_in_fine_pieces() {
    // Against each step's ramp taken in 50 pieces, a step's ramp in one advance: over the grid's
    // roads, loads and speeds at braking and driving slips, on both wheels (an integrated one
    // travels in ramps of up to 0.25 ms above 3 m/s). The pieces also cut the sweeps finer, which
    // moves Fx on its own (sub-slot refinement; under the low-speed damping, by where the cuts
    // fall): the figure bounds the ramp's own error from above. Reported for 1.5 m/s (the
    // damping) and above; the limit, in units of mu*Fz, for both: with its inputs at a substep's
    // start, not its middle, a prescribed wheel's ramp of 1 ms was 1.43 % off at 40 m/s.
    for mode in [WheelMode::Prescribed, WheelMode::Integrated] {
        for (h, limit) in [(1e-3, 0.007), (1e-2, 0.005)] {
            for speeds in [&SPEEDS_M_PER_S[..1], &SPEEDS_M_PER_S[1..]] {
                let (mut worst, mut worst_at, mut points) = (0.0f64, String::new(), 0);
                for law in LAWS {
                    for scale in [0.2, 1.2] {
                        let mut p =
                            stepped(Kinematics::RigidRotation, law, scale, Stepping::MultiSlot);
                        p.wheel.mode = mode;
                        for load in LOADS_N {
                            for &v in speeds {
                                for s in [-0.1, -0.01, 0.0, 0.01, 0.03, 0.1, 0.3] {
                                    let first = at_slip(&p, load, 2e5, v, s);
                                    let mu_fz = p.friction.max_coefficient() * load;
                                    let d = largest(
                                        &under_ramps(&p, &first, h, 1),
                                        &under_ramps(&p, &first, h, 50),
                                        mu_fz,
                                    );
                                    points += 1;
                                    if d > worst {
                                        worst = d;
                                        worst_at = format!(
                                            "{law:?} scale {scale} Fz {load} V {v} slip {s}"
                                        );
                                    }
                                }
                            }
                        }
                    }
                }
                println!(
                    "ramped inputs, {mode:?} wheel, h = {h} s, V in {speeds:?}, {points} points: one advance against 50 pieces worst {:.4} % of mu*Fz ({worst_at})",
                    100.0 * worst
                );
                assert!(worst <= limit, "{mode:?}, h = {h}: {worst} at {worst_at}");
            }
        }
    }
}

/// An integrated wheel whose brake torque ramps into lock and out again: from free rolling at
/// `v`, the brake torque ramps over 10 steps to one that locks the wheel, holds for 30 and ramps
/// back to zero over 10; Fx and the spin at every communication point over 60 steps, each step taken as
/// `pieces` ramps.
fn braked_into_lock(p: &Stepped, v: f64, h: f64, pieces: usize) -> Vec<(f64, f64)> {
    let first = at_slip(p, 3000.0, 2e5, v, 0.0);
    let mut m = p.model(&first);
    // Enough to stop the wheel before the ramp up ends.
    let lock = p.friction.max_coefficient() * first.load_n * m.contact().loaded_radius_m;
    let peak = lock + p.wheel.inertia_kg_m2 * first.wheel_speed_rad_per_s / 0.003;
    let torque = |k: usize| {
        let up = (k as f64 / 10.0).min(1.0);
        let down = ((50 - k.min(50)) as f64 / 10.0).min(1.0);
        peak * up.min(down)
    };
    let with = |t: f64| Inputs {
        brake_torque_nm: t,
        ..first
    };
    (0..60)
        .map(|k| {
            advance_in_pieces(&mut m, h, pieces, &with(torque(k)), &with(torque(k + 1)));
            let (fx, spin) = (m.longitudinal_force_n(), m.wheel_speed_rad_per_s());
            assert!(fx.is_finite() && spin.is_finite());
            (fx, spin)
        })
        .collect()
}

#[test]
fn an_integrated_wheel_ramped_into_lock_follows_the_ramp_in_fine_pieces() {
    // Up to lock the wheel travels, from lock on (where a travel declines) it steps slot by slot;
    // the torque ramps within the steps. With the inputs at a substep's start (0.1 ms substeps
    // slot by slot, before travels in ramps) this was 5.9 % of mu*Fz and 0.91 % of the spin off.
    let (mut worst_fx, mut worst_spin) = (0.0f64, 0.0f64);
    for law in LAWS {
        for scale in [0.2, 1.2] {
            let mut p = stepped(Kinematics::RigidRotation, law, scale, Stepping::MultiSlot);
            p.wheel.mode = WheelMode::Integrated;
            for v in [10.0, 40.0] {
                let one = braked_into_lock(&p, v, 1e-3, 1);
                let fine = braked_into_lock(&p, v, 1e-3, 50);
                let mu_fz = p.friction.max_coefficient() * 3000.0;
                let free = fine[0].1;
                assert!(one.iter().any(|&(_, spin)| spin == 0.0), "the wheel locks");
                for ((fa, sa), (fb, sb)) in one.iter().zip(&fine) {
                    worst_fx = worst_fx.max((fa - fb).abs() / mu_fz);
                    worst_spin = worst_spin.max((sa - sb).abs() / free);
                }
            }
        }
    }
    println!(
        "integrated wheel ramped into lock and out, 1 ms against 50 pieces: worst {:.3} % of mu*Fz, spin {:.3} % of free rolling",
        100.0 * worst_fx,
        100.0 * worst_spin
    );
    assert!(
        worst_fx <= 0.01 && worst_spin <= 0.001,
        "{worst_fx} {worst_spin}"
    );
}
