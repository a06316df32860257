//! Physics-core benchmarks (criterion): `cargo xtask bench`.

use brake_contact::physics::*;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn steady(c: &mut Criterion) {
    let p = ModelParams::default();
    let i = Inputs::table6(&p.tire);
    let mut out = SteadySolution::with_intervals(p.element_count);
    c.bench_function("steady solve, Table 6, default N", |b| {
        b.iter(|| steady::solve_into(&mut out, black_box(&p), black_box(&i)).unwrap())
    });
}

fn advance(c: &mut Criterion) {
    let p = ModelParams::default();
    let base = Inputs {
        speed_m_per_s: 30.0,
        wheel_speed_rad_per_s: 0.9 * 30.0 / 0.2596,
        ..Inputs::table6(&p.tire)
    };
    let mut m = ContactModel::new(p, &base, Start::Steady).unwrap();
    c.bench_function("advance 1 ms, V = 30 m/s, constant inputs", |b| {
        b.iter(|| m.advance(1e-3, black_box(&base)).unwrap())
    });

    let mut m = ContactModel::new(p, &base, Start::Steady).unwrap();
    let mut k = 0u32;
    c.bench_function("advance 1 ms, inputs changing every step (ABS-like)", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let phase = (k % 100) as f64 / 100.0;
            let inputs = Inputs {
                load_n: 3000.0 + 600.0 * phase,
                wheel_speed_rad_per_s: base.wheel_speed_rad_per_s * (0.8 + 0.2 * phase),
                brake_torque_nm: 800.0 * phase,
                ..base
            };
            m.advance(1e-3, black_box(&inputs)).unwrap()
        })
    });
}

criterion_group!(benches, steady, advance);
criterion_main!(benches);
