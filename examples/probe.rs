use brake_contact::physics::*;
fn main() {
    let p = ModelParams::default();
    let i = Inputs::table6(&p.tire);
    println!("omega {:.17}", i.wheel_speed_rad_per_s);
    for n in [15, 30, 60, 120, 600, 6000] {
        let s = steady::solve(&p, &i, n).unwrap();
        println!(
            "steady n={n} Fx={:.6} xC={:.6} adh={:.4} vmax={:.4}",
            s.totals.longitudinal_force_n,
            s.totals.breakaway_x_m,
            s.totals.adhesion_fraction,
            s.totals.max_sliding_speed_m_per_s
        );
    }
    for n in [15, 30, 60, 120, 600] {
        let mut pp = p;
        pp.element_count = n;
        let m = ContactModel::new(pp, &i, Start::Steady).unwrap();
        let mut m2 = ContactModel::new(pp, &i, Start::Undeformed).unwrap();
        for _ in 0..100 {
            m2.advance(1e-3, &i).unwrap();
        }
        let mut m3 = m.clone();
        for _ in 0..100 {
            m3.advance(1e-3, &i).unwrap();
        }
        println!(
            "transient n={n} steady-init Fx={:.6} after100ms={:.6} undeformed->100ms={:.6}",
            m.report().longitudinal_force_n,
            m3.report().longitudinal_force_n,
            m2.report().longitudinal_force_n
        );
    }
    let c = Contact::new(&p.tire, p.pressure, 3000.0, 2e5).unwrap();
    println!("{c:?}");
}
