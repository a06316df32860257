//! Instruction counts for `valgrind --tool=callgrind` (`cargo xtask bench` runs it):
//! 1000 × (advance(1 ms) + report()) (a step and the outputs the FMU computes for its first
//! fmi2GetReal), with held inputs on a prescribed wheel (`held`, the default) or the
//! benchmarks' ABS-like inputs on an integrated wheel (`abs`), at V [m/s] from the second
//! argument (30 by default) and N elements from the third (40 by default).
#[path = "../benches/workload/cases.rs"]
mod workload;

use brake_contact::physics::*;
use workload::{AbsLike, HELD_SLIP, STEP_S};

fn main() {
    let abs = std::env::args().nth(1).as_deref() == Some("abs");
    let arg = |k: usize, default: &str| std::env::args().nth(k).unwrap_or(default.into());
    let mut p = ModelParams {
        element_count: arg(3, "40").parse().expect("N"),
        ..ModelParams::default()
    };
    if abs {
        p.wheel.mode = WheelMode::Integrated;
    }
    let table6 = Inputs::table6(&p.tire);
    let c = Contact::new(&p.tire, p.pressure, table6.load_n, table6.inflation_pa).unwrap();
    let slip = if abs { 0.0 } else { HELD_SLIP };
    let speed: f64 = arg(2, "30").parse().expect("V in m/s");
    let base = Inputs {
        speed_m_per_s: speed,
        wheel_speed_rad_per_s: (1.0 - slip) * speed / c.free_rolling_radius_m,
        ..table6
    };
    let mut m = ContactModel::new(p, &base, Start::Steady).unwrap();
    let mut brake = AbsLike::new();
    let mut report = m.report();
    for _ in 0..1000 {
        let inputs = if abs {
            let (load_n, brake_torque_nm) = brake.next(report.slip);
            Inputs {
                load_n,
                brake_torque_nm,
                ..base
            }
        } else {
            base
        };
        m.advance(STEP_S, &inputs).unwrap();
        report = m.report();
    }
    println!("{}", report.longitudinal_force_n);
}
