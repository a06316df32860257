//! Physics-core benchmarks (criterion): `cargo xtask bench`. The cases of `workload.rs`, the
//! steady solve, a model state taken and restored, and one Magic Formula evaluation as the
//! yardstick, all in the same run.

mod workload;

use brake_contact::physics::*;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use workload::*;

fn params(element_count: usize, mode: WheelMode) -> ModelParams {
    let mut p = ModelParams {
        element_count,
        ..ModelParams::default()
    };
    p.wheel.mode = mode;
    p
}

/// Table 6's load and pressure at `speed`, the wheel at `slip`.
fn inputs(p: &ModelParams, speed: f64, slip: f64) -> Inputs {
    let base = Inputs::table6(&p.tire);
    let c = Contact::new(&p.tire, p.pressure, base.load_n, base.inflation_pa).unwrap();
    Inputs {
        speed_m_per_s: speed,
        wheel_speed_rad_per_s: (1.0 - slip) * speed / c.free_rolling_radius_m,
        ..base
    }
}

fn core(c: &mut Criterion) {
    c.benchmark_group("yardstick")
        .bench_function("magic_formula", |b| {
            b.iter(|| magic_formula_fx_n(black_box(0.1), black_box(LOAD_N)))
        });

    let p = ModelParams::default();
    let table6 = Inputs::table6(&p.tire);
    let mut out = SteadySolution::with_intervals(p.element_count);
    c.benchmark_group("core_steady")
        .bench_function("table6_N40", |b| {
            b.iter(|| steady::solve_into(&mut out, black_box(&p), black_box(&table6)).unwrap())
        });

    let mut held = c.benchmark_group("core_held");
    for n in ELEMENT_COUNTS {
        for v in SPEEDS_M_PER_S {
            let p = params(n, WheelMode::Prescribed);
            let i = inputs(&p, v, HELD_SLIP);
            let mut m = ContactModel::new(p, &i, Start::Steady).unwrap();
            held.bench_function(case(v, n), |b| {
                b.iter(|| m.advance(STEP_S, black_box(&i)).unwrap())
            });
        }
    }
    drop(held);

    let mut abs = c.benchmark_group("core_abs");
    for n in ELEMENT_COUNTS {
        for v in SPEEDS_M_PER_S {
            let p = params(n, WheelMode::Integrated);
            let start = inputs(&p, v, 0.0);
            let mut m = ContactModel::new(p, &start, Start::Steady).unwrap();
            let mut brake = AbsLike::new();
            abs.bench_function(case(v, n), |b| {
                b.iter(|| {
                    let (load_n, brake_torque_nm) = brake.next(m.report().slip);
                    let i = Inputs {
                        load_n,
                        brake_torque_nm,
                        ..start
                    };
                    m.advance(STEP_S, black_box(&i)).unwrap()
                })
            });
        }
    }
    drop(abs);

    let mut state = c.benchmark_group("core_state");
    for n in ELEMENT_COUNTS {
        let p = params(n, WheelMode::Integrated);
        let i = inputs(&p, 30.0, HELD_SLIP);
        let m = ContactModel::new(p, &i, Start::Steady).unwrap();
        let mut copy = m.clone();
        state.bench_function(format!("clone_from_N{n}"), |b| {
            b.iter(|| copy.clone_from(black_box(&m)))
        });
    }
}

criterion_group! {
    name = benches;
    config = workload::criterion();
    targets = core
}
criterion_main!(benches);
