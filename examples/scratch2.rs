use shimmy::model::TrolleyDimensional;
use shimmy::model::presets::Presets;
use shimmy::orbit::rigid::{RigidFamily, param};
use shimmy::orbit::*;
use shimmy::stability::rigid::Rigid;

fn trolley(v: f64, l: f64, bl: f64) -> TrolleyDimensional {
    let ps = Presets::get();
    TrolleyDimensional {
        speed_m_per_s: v,
        caster_m: l,
        lateral_damping_ns_per_m: bl,
        lateral_stiffness_n_per_m: 100.0,
        wheel_jy_kgm2: ps.trolley_jwy_chi_consistent_kgm2,
        ..ps.trolley
    }
}

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let (v, bl, lmax) = (args[0], args[1], args[2]);
    let f = RigidFamily::new(trolley(v, 0.05, bl)).unwrap();
    let hs = find_hopf_points(&f, &[0.0; 3], param::L, (0.002, lmax), 80).unwrap();
    println!("hopf: {hs:?}");
    for h in &hs {
        let t1 = std::time::Instant::now();
        let mut s = BranchSettings::new(param::L, (0.001, lmax));
        s.max_points = std::env::var("MAXP")
            .map(|v| v.parse().unwrap())
            .unwrap_or(400);
        let mut b = branch_from_hopf(&f, &[0.0; 3], h, 0.01, s).unwrap();
        let end = b.run().clone();
        println!(
            "branch: {} points in {:?}, end {end}; shots {} steps {}",
            b.points.len(),
            t1.elapsed(),
            b.curve().shots,
            b.curve().flow_steps
        );
        for (i, p) in b.points.iter().enumerate().step_by(3) {
            let l = p.params[1];
            let dp = trolley(v, l, bl).to_params().unwrap();
            let th = Rigid::of(&dp).hopf_amplitudes(dp.l).map(|x| x.1);
            println!(
                "{i:4} l={:.5} f={:.3} Apsi={:.4} theo={:?} st={} mu={:.4}",
                l,
                1.0 / p.period_s,
                p.amplitude[0],
                th,
                p.stable,
                p.floquet_max_abs
            );
        }
        println!("events {:?}", b.events);
    }
}
