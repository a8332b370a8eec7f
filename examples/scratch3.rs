use shimmy::model::TrolleyDimensional;
use shimmy::model::presets::Presets;
use shimmy::orbit::rigid::{RigidFamily, param};
use shimmy::orbit::*;
use shimmy::orbit::fold::*;

fn trolley(v: f64, l: f64, bl: f64) -> TrolleyDimensional {
    let ps = Presets::get();
    TrolleyDimensional { speed_m_per_s: v, caster_m: l, lateral_damping_ns_per_m: bl, lateral_stiffness_n_per_m: 100.0, wheel_jy_kgm2: ps.trolley_jwy_chi_consistent_kgm2, ..ps.trolley }
}

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let (v, bl, p2) = (args[0], args[1], args[2] as usize);
    let f = RigidFamily::new(trolley(v, 0.05, bl)).unwrap();
    let hs = find_hopf_points(&f, &[0.0; 3], param::L, (0.002, 0.3), 80).unwrap();
    let mut s = BranchSettings::new(param::L, (0.001, 0.3));
    s.max_points = 400;
    let mut b = branch_from_hopf(&f, &[0.0; 3], &hs[0], 0.01, s).unwrap();
    b.run();
    println!("events {:?}", b.events);
    for e in b.events.clone() {
        let t = std::time::Instant::now();
        match refine_fold(&b, &e) {
            Ok(fp) => {
                println!("refined {:?} in {:?}", fp.params, t.elapsed());
                let t = std::time::Instant::now();
                let r2 = if p2 == param::BL { (0.0, 2.0) } else { (0.05, 10.0) };
                match fold_curve(&f, &[0.0; 3], &fp, (param::L, p2), (0.001, 0.3), r2, 300, FlowSettings::default()) {
                    Ok(c) => {
                        println!("curve {} pts in {:?}: {}", c.points.len(), t.elapsed(), c.end);
                        for p in c.points.iter().step_by(4) { println!("  v={:.4} l={:.5} bl={:.4} T={:.4}", p.params[0], p.params[1], p.params[2], p.period_s); }
                    }
                    Err(e) => println!("curve failed {e}"),
                }
            }
            Err(er) => println!("refine failed {er}"),
        }
    }
}
