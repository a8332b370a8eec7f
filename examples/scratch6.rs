use shimmy::orbit::trolley::*;
fn main() {
    let bl: f64 = std::env::args().nth(1).unwrap().parse().unwrap();
    let t = std::time::Instant::now();
    let mut job = FoldChartJob::new(FoldChartSpec::fig_3_8(bl)).unwrap();
    let mut worst = 0.0f64;
    let mut n = 0;
    loop {
        let t1 = std::time::Instant::now();
        let more = job.step();
        worst = worst.max(t1.elapsed().as_secs_f64());
        n += 1;
        if !more {
            break;
        }
    }
    let c = job.chart();
    dump(c);
    println!(
        "{:?} units {n} worst slice {:.1} ms",
        t.elapsed(),
        worst * 1e3
    );
    println!(
        "hopf {} folds {} polys {} notes {:?}",
        c.hopf.len(),
        c.folds.len(),
        c.bistable.len(),
        c.notes
    );
    for f in &c.folds {
        println!("fold {} pts: {}", f.points.len(), f.end);
    }
    for p in &c.bistable {
        println!("poly area {} : {:?}", p.area(), &p.0);
    }
    for h in c.hopf.iter().step_by(5) {
        println!("H {:?}", h);
    }
}
#[allow(dead_code)]
fn dump(c: &FoldChart) {
    for (i, f) in c.folds.iter().enumerate() {
        for p in &f.points {
            eprintln!("F{i} {} {}", p.params[0], p.params[1]);
        }
    }
    for (i, p) in c.bistable.iter().enumerate() {
        for q in &p.0 {
            eprintln!("P{i} {} {}", q[0], q[1]);
        }
    }
    for h in &c.hopf {
        eprintln!("H {} {}", h.v_m_per_s, h.l_m);
    }
}
