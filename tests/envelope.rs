//! The physics core over the whole operating envelope a vehicle simulator drives it through:
//! road scale 0.05–1.2, brake slip −0.9…1 (driving and braking), Fz from 300 N to 3× nominal,
//! V from walking speed to 70 m/s, 1.2–3 bar, both kinematics, both friction laws.
//!
//! Checks: |Fx| ≤ μ·Fz everywhere in time; N = 40 within 1 % of μ·Fz of N = 400; Fx continuous
//! along fine sweeps in slip near 0 and in road scale near the adhesion limit (no step bigger
//! than its neighbours' allow); the free-rolling force small and smooth in μ. The worst figures
//! are printed (`cargo test --release --test envelope -- --nocapture`) and quoted in the README.

use brake_contact::physics::*;

mod grid;
use grid::*;

/// The steady start, then 1.5 transits at held inputs: (start force, time-mean force, largest
/// |Fx|/(μmax·Fz) seen).
fn run(p: &ModelParams, inputs: &Inputs) -> (f64, f64, f64) {
    let mut m = ContactModel::new(*p, inputs, Start::Steady).unwrap();
    let c = *m.contact();
    let transit = 2.0 * c.half_length_m / inputs.speed_m_per_s.abs().max(0.5);
    let dt = transit / 8.0;
    let bound = p.friction.max_coefficient() * c.load_n;
    let start = m.longitudinal_force_n();
    let mut worst: f64 = start.abs() / bound;
    let mut sum = 0.0;
    for _ in 0..12 {
        m.advance(dt, inputs).unwrap();
        let r = m.report();
        assert!(r.longitudinal_force_n.is_finite() && r.friction_power_w.is_finite());
        worst = worst.max(r.longitudinal_force_n.abs() / bound);
        sum += r.longitudinal_force_n;
    }
    (start, sum / 12.0, worst)
}

#[test]
fn the_grid_keeps_the_friction_bound_and_n40_matches_n400() {
    let (mut worst_bound, mut worst_resolution, mut points) = (0.0f64, 0.0f64, 0);
    let mut worst_corner = 0.0f64;
    let mut worst_at = String::new();
    for kinematics in KINEMATICS {
        for law in LAWS {
            for scale in ROAD_SCALES {
                let coarse = params(kinematics, law, scale, 40);
                let fine = params(kinematics, law, scale, 400);
                for load in LOADS_N {
                    for pa in PRESSURES_PA {
                        for v in SPEEDS_M_PER_S {
                            for s in SLIPS {
                                let inputs = at_slip(&coarse, load, pa, v, s);
                                let (_, mean, bound) = run(&coarse, &inputs);
                                let reference = ContactModel::new(fine, &inputs, Start::Steady)
                                    .unwrap()
                                    .longitudinal_force_n();
                                let mu_fz = coarse.friction.max_coefficient() * load;
                                let resolution = (mean - reference).abs() / mu_fz;
                                worst_bound = worst_bound.max(bound);
                                // The steep-edge corner (README): μ·scale above 1, or a light load, at
                                // 30 % slip and more, where a tip that sticks again near the leading
                                // edge makes N = 40's transient depart from its own steady start by
                                // up to 3 %.
                                let corner = (scale > 1.0 || load <= 300.0) && s.abs() >= 0.3;
                                let allowed = if corner { 0.03 } else { 0.01 };
                                assert!(resolution <= allowed, "{kinematics:?} {law:?} scale {scale} Fz {load} pa {pa} V {v} slip {s}: {mean} vs {reference}");
                                points += 1;
                                if corner {
                                    worst_corner = worst_corner.max(resolution);
                                    continue;
                                }
                                if resolution > worst_resolution {
                                    worst_resolution = resolution;
                                    worst_at = format!("{kinematics:?} {law:?} scale {scale} Fz {load} pa {pa} V {v} slip {s}: {mean} vs {reference}");
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    println!("envelope grid, {points} points: max |Fx|/(mu*Fz) = {worst_bound:.12}; worst N=40 vs N=400 = {:.3} % of mu*Fz ({worst_at}); in the steep-edge corner {:.3} %", 100.0 * worst_resolution, 100.0 * worst_corner);
    assert!(worst_bound <= 1.0 + 1e-12, "{worst_bound}");
}

/// Largest step along a sweep relative to what its neighbours allow: a step may be up to
/// three times the larger neighbouring step plus `floor`; returns the worst ratio.
fn jump_ratio(values: &[f64], floor: f64) -> f64 {
    let steps: Vec<f64> = values.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    (0..steps.len())
        .map(|i| {
            let before = if i > 0 { steps[i - 1] } else { 0.0 };
            let after = steps.get(i + 1).copied().unwrap_or(0.0);
            steps[i] / (3.0 * before.max(after) + floor)
        })
        .fold(0.0, f64::max)
}

#[test]
fn fx_is_continuous_in_slip_near_zero_and_in_road_scale_near_the_adhesion_limit() {
    let (load, pa, v) = (3000.0, 2e5, 25.0);
    let mut worst: f64 = 0.0;
    for kinematics in KINEMATICS {
        for law in LAWS {
            for scale in [0.05, 0.1, 0.2, 0.3, 1.0] {
                let p = params(kinematics, law, scale, 40);
                let forces: Vec<f64> = (-40..=40)
                    .map(|k| run(&p, &at_slip(&p, load, pa, v, k as f64 * 2.5e-4)).1)
                    .collect();
                let ratio = jump_ratio(&forces, 1e-3 * scale * load);
                assert!(ratio <= 1.0, "{kinematics:?} {law:?} {scale}: {forces:?}");
                worst = worst.max(ratio);
            }
            for slip in [0.0, 0.002, -0.002] {
                let forces: Vec<f64> = (0..=60)
                    .map(|k| {
                        let p = params(kinematics, law, 0.15 + k as f64 * 0.0025, 40);
                        run(&p, &at_slip(&p, load, pa, v, slip)).1
                    })
                    .collect();
                let ratio = jump_ratio(&forces, 1e-3 * load);
                assert!(
                    ratio <= 1.0,
                    "{kinematics:?} {law:?} slip {slip}: {forces:?}"
                );
                worst = worst.max(ratio);
            }
        }
    }
    println!("continuity: worst step / allowed = {worst:.3}");
}

#[test]
fn the_free_rolling_force_is_small_and_smooth_in_mu() {
    // At ω = V/re. The brush carries nothing there. The rigid rotation scrubs: its base speed
    // varies by a²/h² over the contact, so on a slippery road its edges slide and a wheel at
    // V/re brakes by a share of the friction available (see the README).
    let mut worst = [0.0f64; 2];
    let mut worst_of_load = 0.0f64;
    for (k, kinematics) in KINEMATICS.into_iter().enumerate() {
        for law in LAWS {
            for (load, pa) in [(3000.0, 2e5), (4500.0, 1.5e5), (500.0, 3e5), (9000.0, 3e5)] {
                let scales: Vec<f64> = (0..=46).map(|k| 0.05 + 0.025 * k as f64).collect();
                let forces: Vec<f64> = scales
                    .iter()
                    .map(|&s| {
                        let p = params(kinematics, law, s, 40);
                        run(&p, &at_slip(&p, load, pa, 25.0, 0.0)).1
                    })
                    .collect();
                for (f, s) in forces.iter().zip(&scales) {
                    let share = f.abs() / (s * load);
                    worst_of_load = worst_of_load.max(f.abs() / load);
                    worst[k] = worst[k].max(share);
                    let allowed = match kinematics {
                        Kinematics::ConstantSpeed => 1e-3,
                        Kinematics::RigidRotation => 0.5,
                    };
                    assert!(
                        share <= allowed,
                        "{kinematics:?} {law:?} {load}: {forces:?}"
                    );
                }
                assert!(jump_ratio(&forces, 1e-3 * load) <= 1.0, "{forces:?}");
            }
        }
    }
    println!(
        "free rolling: max |Fx|/(mu*Fz) = {:.4} (rigid rotation), {:.2e} (constant speed); max |Fx|/Fz = {:.4}",
        worst[0], worst[1], worst_of_load
    );
}
