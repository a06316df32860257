//! A C-ABI harness for valgrind: instantiate / initialize / step / get and set state /
//! serialize / free, many times. `cargo xtask test` runs it under memcheck; it also checks
//! that the peak resident memory does not grow with the number of cycles.
//!
//!     cargo run --release --example lifecycle -- <cycles> [--no-rss-check]
//!
//! Under valgrind the resident memory is valgrind's, so the RSS check is skipped there.

#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use std::ptr::null_mut;

fn peak_rss_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

fn cycle(api: &Api, k: usize) {
    let inst = Instance::new(api, &format!("cycle{k}"));
    inst.set(vr("Tb"), 200.0);
    inst.initialize(None);
    let mut state = null_mut();
    for n in 0..10 {
        assert_eq!(inst.step(n as f64 * 1e-3, 1e-3), OK);
        if n == 4 {
            unsafe { assert_eq!((api.fmi2GetFMUstate)(inst.c, &mut state), OK) };
        }
    }
    let fx = inst.get(vr("Fx"));
    let tau = inst.get(vr("contact.tau[20]"));
    assert!(fx.is_finite() && tau.is_finite());
    unsafe {
        assert_eq!((api.fmi2GetFMUstate)(inst.c, &mut state), OK); // reuse
        assert_eq!((api.fmi2SetFMUstate)(inst.c, state), OK);
        let mut size = 0;
        assert_eq!(
            (api.fmi2SerializedFMUstateSize)(inst.c, state, &mut size),
            OK
        );
        let mut bytes = vec![0; size];
        assert_eq!(
            (api.fmi2SerializeFMUstate)(inst.c, state, bytes.as_mut_ptr(), size),
            OK
        );
        let mut copy = null_mut();
        assert_eq!(
            (api.fmi2DeSerializeFMUstate)(inst.c, bytes.as_ptr(), size, &mut copy),
            OK
        );
        assert_eq!((api.fmi2FreeFMUstate)(inst.c, &mut copy), OK);
        bytes[60] ^= 0x10;
        assert_eq!(
            (api.fmi2DeSerializeFMUstate)(inst.c, bytes.as_ptr(), size, &mut copy),
            ERROR
        );
        // That fmi2Error left the error state; the state taken before restores the instance.
        assert_eq!((api.fmi2SetFMUstate)(inst.c, state), OK);
        assert_eq!((api.fmi2FreeFMUstate)(inst.c, &mut state), OK);
        assert_eq!((api.fmi2Terminate)(inst.c), OK);
    }
}

fn main() {
    let cycles: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1000);
    let api = Api::load();
    let warm = (cycles / 10).max(1);
    for k in 0..warm {
        cycle(&api, k);
    }
    let after_warm_up = peak_rss_kib();
    for k in warm..cycles {
        cycle(&api, k);
    }
    let after_all = peak_rss_kib();
    println!("{cycles} cycles; peak RSS {after_warm_up} KiB after {warm}, {after_all} KiB after {cycles}");
    if std::env::args().any(|a| a == "--no-rss-check") {
        return;
    }
    // Growth with the cycle count would be a leak; allow allocator noise.
    assert!(
        after_all <= after_warm_up + 1024,
        "peak RSS grew from {after_warm_up} to {after_all} KiB"
    );
}
