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
    let bl: f64 = std::env::args().nth(1).unwrap().parse().unwrap();
    let t0 = std::time::Instant::now();
    for k in 1..60 {
        let v = 8.0 * k as f64 / 60.0;
        let f = RigidFamily::new(trolley(v, 0.05, bl)).unwrap();
        for h in find_hopf_points(&f, &[0.0; 3], param::L, (0.001, 0.3), 60).unwrap() {
            println!("H {v} {}", h.value);
        }
    }
    let mut curves: Vec<FoldCurve> = Vec::new();
    for v in [1.0, 3.0, 5.0, 7.0] {
        let f = RigidFamily::new(trolley(v, 0.05, bl)).unwrap();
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
                let Ok(fp) = refine_fold(b, &e) else { continue };
                let near = curves.iter().any(|c| {
                    c.points.iter().any(|p| {
                        ((p.params[0] - fp.params[0]) / 8.0).abs() < 0.01
                            && ((p.params[1] - fp.params[1]) / 0.1).abs() < 0.01
                            && (p.period_s - fp.period_s).abs() < 0.01 * fp.period_s
                    })
                });
                if near {
                    continue;
                }
                if let Ok(c) = fold_curve(
                    &f,
                    &[0.0; 3],
                    &fp,
                    (param::L, param::V),
                    (0.001, 0.3),
                    (0.05, 10.0),
                    300,
                    FlowSettings::default(),
                ) {
                    eprintln!(
                        "v={v} seed {:?}: {} pts {}",
                        fp.params,
                        c.points.len(),
                        c.end
                    );
                    curves.push(c);
                }
            }
        }
    }
    eprintln!("total {:?}", t0.elapsed());
    for (i, c) in curves.iter().enumerate() {
        for p in &c.points {
            println!("F{i} {} {} {}", p.params[0], p.params[1], p.period_s);
        }
    }
}
