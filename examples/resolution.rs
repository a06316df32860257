//! Prints the resolution study of the README: steady-solver and transient error against N
//! for the Table 6 case. `cargo run --release --example resolution`
use brake_contact::physics::*;

fn main() {
    let p = ModelParams::default();
    let i = Inputs::table6(&p.tire);
    let reference = steady::solve(&p, &i, 20_000)
        .unwrap()
        .totals
        .longitudinal_force_n;
    println!("| N | steady Fx [N] | steady vs 10·N | steady vs N = 20000 | transient Fx [N] | transient vs N = 20000 |");
    println!("| --- | --- | --- | --- | --- | --- |");
    for n in [10, 20, 40, 60, 120, 240] {
        let coarse = steady::solve(&p, &i, n)
            .unwrap()
            .totals
            .longitudinal_force_n;
        let fine = steady::solve(&p, &i, 10 * n)
            .unwrap()
            .totals
            .longitudinal_force_n;
        let mut pp = p;
        pp.element_count = n;
        let mut m = ContactModel::new(pp, &i, Start::Undeformed).unwrap();
        for _ in 0..50 {
            m.advance(1e-3, &i).unwrap();
        }
        let transient = m.report().longitudinal_force_n;
        println!(
            "| {n} | {coarse:.2} | {:.4} % | {:.4} % | {transient:.2} | {:.4} % |",
            100.0 * (coarse / fine - 1.0).abs(),
            100.0 * (coarse / reference - 1.0).abs(),
            100.0 * (transient / reference - 1.0).abs()
        );
    }
}
