//! `advance` allocates nothing on the heap: counted with a wrapping global allocator.

use brake_contact::physics::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Only this test's thread counts; the harness allocates on its own threads.
    static COUNTING: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn advance_and_report_do_not_allocate() {
    let mut p = ModelParams::default();
    p.wheel.mode = WheelMode::Integrated;
    let base = Inputs::table6(&p.tire);
    let mut m = ContactModel::new(p, &base, Start::Steady).unwrap();
    COUNTING.with(|c| c.set(true));
    // The counter sees an allocation when there is one.
    let probe = ALLOCATIONS.load(Ordering::SeqCst);
    std::hint::black_box(Box::new(1u64));
    assert_eq!(ALLOCATIONS.load(Ordering::SeqCst), probe + 1);
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    for k in 0..500 {
        let phase = (k % 50) as f64 / 50.0;
        let inputs = Inputs {
            load_n: 3000.0 + 800.0 * phase,
            brake_torque_nm: 900.0 * phase,
            ..base
        };
        m.advance(1e-3, &inputs).unwrap();
        let ramp_end = Inputs {
            load_n: 3500.0,
            ..inputs
        };
        m.advance_ramp(1e-3, &inputs, &ramp_end).unwrap();
        std::hint::black_box(m.report());
        std::hint::black_box(m.profile_at(0.01));
    }
    COUNTING.with(|c| c.set(false));
    assert_eq!(ALLOCATIONS.load(Ordering::SeqCst) - before, 0);
}
