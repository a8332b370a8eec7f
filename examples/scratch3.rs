use shimmy::model::TrolleyDimensional;
use shimmy::model::presets::Presets;
use shimmy::orbit::census::*;
use shimmy::orbit::fold::*;
use shimmy::orbit::rigid::{RigidFamily, param};
use shimmy::orbit::*;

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
    let (v, l, bl) = (args[0], args[1], args[2]);
    let f = RigidFamily::new(trolley(v, l, bl)).unwrap();
    let s = CensusSettings {
        param: param::L,
        range: (0.001, 0.3),
        hopf_samples: 60,
        starts: vec![vec![1.0, 0.0, 0.0], vec![1.4, 0.0, 0.0]],
        t_max_s: 30.0,
        max_points: 400,
        flow: FlowSettings::default(),
    };
    let (_, bs) = cycles_at(&f, &[0.0; 3], &s).unwrap();
    for b in &bs {
        for e in b.events.clone() {
            let t = std::time::Instant::now();
            match refine_fold(b, &e) {
                Ok(fp) => {
                    println!("refined {:?} in {:?}", fp.params, t.elapsed());
                    let t = std::time::Instant::now();
                    match fold_curve(
                        &f,
                        &[0.0; 3],
                        &fp,
                        (param::L, param::V),
                        (0.001, 0.3),
                        (0.05, 10.0),
                        300,
                        FlowSettings::default(),
                    ) {
                        Ok(c) => {
                            println!(
                                "curve {} pts in {:?}: {}",
                                c.points.len(),
                                t.elapsed(),
                                c.end
                            );
                            for p in c.points.iter() {
                                println!(
                                    "  v={:.4} l={:.5} T={:.4} x0={:.3?}",
                                    p.params[0], p.params[1], p.period_s, p.x0
                                );
                            }
                        }
                        Err(e) => println!("curve failed {e}"),
                    }
                }
                Err(er) => println!("refine failed {er}"),
            }
        }
    }
}
