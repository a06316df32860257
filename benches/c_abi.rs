//! The packaged FMU through its C ABI (dlopen, instantiate, step loops): `cargo xtask bench`.

#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use criterion::{criterion_group, criterion_main, Criterion};

fn c_abi(c: &mut Criterion) {
    let api = Api::load();
    let instance = Instance::new(&api, "bench");
    assert_eq!(instance.set(vr("V"), 30.0), OK);
    assert_eq!(instance.set(vr("omega"), 0.9 * 30.0 / 0.2596), OK);
    instance.initialize(None);
    let mut t = 0.0;
    c.bench_function("fmi2DoStep 1 ms, V = 30 m/s", |b| {
        b.iter(|| {
            assert_eq!(instance.step(t, 1e-3), OK);
            t += 1e-3;
        })
    });
    let fx = vr("Fx");
    c.bench_function("fmi2GetReal, Fx after a step", |b| {
        b.iter(|| {
            assert_eq!(instance.step(t, 1e-3), OK);
            t += 1e-3;
            instance.get(fx)
        })
    });
    let one = vr("mu");
    c.bench_function("fmi2GetReal, one scalar (outputs cached)", |b| {
        b.iter(|| instance.get(one))
    });
    let all: Vec<u32> = [
        "Fx",
        "mu",
        "slip",
        "lambda0",
        "omegaWheel",
        "omegaDot",
        "dR",
        "lc",
        "h",
        "re",
        "pMax",
        "xC",
        "adhesionFraction",
        "vSlideMax",
        "frictionPower",
    ]
    .iter()
    .map(|n| vr(n))
    .collect();
    let mut state = std::ptr::null_mut();
    unsafe { assert_eq!((api.fmi2GetFMUstate)(instance.c, &mut state), OK) };
    c.bench_function("fmi2GetFMUstate, reusing a state", |b| {
        b.iter(|| unsafe { (api.fmi2GetFMUstate)(instance.c, &mut state) })
    });
    c.bench_function("fmi2SetFMUstate", |b| {
        b.iter(|| unsafe { (api.fmi2SetFMUstate)(instance.c, state) })
    });
    unsafe { (api.fmi2FreeFMUstate)(instance.c, &mut state) };
    let mut values = vec![0.0; all.len()];
    c.bench_function("fmi2GetReal, all 15 scalar outputs (cached)", |b| {
        b.iter(|| unsafe {
            (api.fmi2GetReal)(instance.c, all.as_ptr(), all.len(), values.as_mut_ptr())
        })
    });
}

criterion_group!(benches, c_abi);
criterion_main!(benches);
