use shimmy::model::TrolleyDimensional;
use shimmy::model::presets::Presets;
use shimmy::orbit::rigid::{RigidFamily, param};
use shimmy::orbit::*;
use shimmy::sim::rigid::RigidSim;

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
    let t0 = std::time::Instant::now();
    // stable cycle by simulation
    let psi0: f64 = std::env::var("PSI0")
        .map(|v| v.parse().unwrap())
        .unwrap_or(1.0);
    let mut sim = RigidSim::new(trolley(v, l, bl), [psi0, 0.0, 0.0], 2e-4).unwrap();
    let mut last_cross = None;
    let mut prev = sim.state;
    let mut guess = None;
    sim.run_until(20.0, |t, y| {
        if prev[0] < 0.0 && y[0] >= 0.0 && y[1] > 0.0 {
            if let Some((tc, _)) = last_cross {
                guess = Some((y.to_vec(), t - tc));
            }
            last_cross = Some((t, y.to_vec()));
        }
        prev = *y;
    });
    println!("sim {:?} guess {:?}", t0.elapsed(), guess);
    if let Some((x, per)) = guess {
        let o = solve_orbit(&f, &x, per, &FlowSettings::default(), &Default::default());
        match o {
            Ok(o) => {
                steps_probe(&f, &o.x0, o.period_s);
                println!(
                    "stable orbit T = {} f = {} mult {:?} stable {}",
                    o.period_s,
                    1.0 / o.period_s,
                    o.multipliers,
                    o.stable()
                )
            }
            Err(e) => println!("solve failed {e}"),
        }
    }
    let hs = find_hopf_points(&f, &[0.0; 3], param::L, (0.002, 0.3), 60).unwrap();
    println!("hopf in l: {hs:?} ({:?})", t0.elapsed());
    for h in &hs {
        let t1 = std::time::Instant::now();
        let mut s = BranchSettings::new(param::L, (0.001, 0.5));
        s.max_points = 300;
        match branch_from_hopf(&f, &[0.0; 3], h, 0.01, s) {
            Ok(mut b) => {
                let end = b.run().clone();
                println!(
                    "branch: {} points in {:?}, end {end}; shots {} steps {}",
                    b.points.len(),
                    t1.elapsed(),
                    b.curve().shots,
                    b.curve().flow_steps
                );
                for (i, p) in b.points.iter().enumerate().step_by(5) {
                    println!(
                        "{i:4} l={:.5} T={:.4} Apsi={:.4} Aq={:.4} st={} mu={:.4}",
                        p.params[1],
                        p.period_s,
                        p.amplitude[0],
                        p.amplitude[2],
                        p.stable,
                        p.floquet_max_abs
                    );
                }
                println!("events {:?}", b.events);
            }
            Err(e) => println!("start failed: {e}"),
        }
    }
}

#[allow(dead_code)]
fn steps_probe(f: &RigidFamily, x: &[f64], per: f64) {
    let t = std::time::Instant::now();
    let s =
        shimmy::orbit::shooting::shoot(f, x, per, true, &[1], &FlowSettings::default()).unwrap();
    println!(
        "shoot with monodromy: {} steps in {:?}",
        s.steps,
        t.elapsed()
    );
    let t = std::time::Instant::now();
    let s =
        shimmy::orbit::shooting::shoot(f, x, per, false, &[], &FlowSettings::default()).unwrap();
    println!("shoot plain: {} steps in {:?}", s.steps, t.elapsed());
}
