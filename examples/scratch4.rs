use shimmy::model::TrolleyDimensional;
use shimmy::model::presets::Presets;
use shimmy::orbit::census::*;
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
    let t = std::time::Instant::now();
    let s = CensusSettings {
        param: param::L,
        range: (0.001, 0.3),
        hopf_samples: 60,
        starts: vec![
            vec![1.0, 0.0, 0.0],
            vec![1.4, 0.0, 0.0],
            vec![0.5, 0.0, 0.0],
        ],
        t_max_s: 30.0,
        max_points: 400,
        flow: FlowSettings::default(),
    };
    let (cs, bs) = cycles_at(&f, &[0.0; 3], &s).unwrap();
    println!("{:?}", t.elapsed());
    for c in &cs {
        println!(
            "f={:.4} Hz A={:?} stable={} mu={:.4} {:?}",
            1.0 / c.orbit.period_s,
            c.amplitude,
            c.orbit.stable(),
            c.orbit.floquet_max_abs(),
            c.found
        );
    }
    probe(&bs[1], 74);
    for b in &bs {
        println!(
            "branch {} pts, end {:?}, events {:?}",
            b.points.len(),
            b.end,
            b.events
        );
    }
}
#[allow(dead_code)]
fn dump(b: &Branch<RigidFamily>) {
    for (i, p) in b.points.iter().enumerate().take(150) {
        println!(
            "{i} l={:.5} T={:.5} A={:.4} st={} x0={:?} mu={:?}",
            p.params[1], p.period_s, p.amplitude[0], p.stable, p.x0, p.multipliers
        );
    }
}
#[allow(dead_code)]
fn probe(b: &Branch<RigidFamily>, i: usize) {
    let p = &b.points[i];
    for dl in [0.0, 0.0005, 0.002, 0.01, 0.05] {
        let f = b.field().with_param(param::L, p.params[1] + dl).unwrap();
        let r = solve_orbit(
            &f,
            &p.x0,
            p.period_s,
            &FlowSettings::default(),
            &Default::default(),
        );
        match r {
            Ok(o) => println!(
                "l={:.5}: T={:.5} mu={:?}",
                p.params[1] + dl,
                o.period_s,
                o.nontrivial_multipliers()
            ),
            Err(e) => println!("l={:.5}: {e}", p.params[1] + dl),
        }
    }
}
