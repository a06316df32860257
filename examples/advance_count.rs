//! Instruction counts for `valgrind --tool=callgrind`: 1000 × advance(1 ms) at V = 30 m/s.
use brake_contact::physics::*;
fn main() {
    let p = ModelParams::default();
    let base = Inputs {
        speed_m_per_s: 30.0,
        wheel_speed_rad_per_s: 0.9 * 30.0 / 0.2596,
        ..Inputs::table6(&p.tire)
    };
    let mut m = ContactModel::new(p, &base, Start::Steady).unwrap();
    for _ in 0..1000 {
        m.advance(1e-3, &base).unwrap();
    }
    println!("{}", m.report().longitudinal_force_n);
}
