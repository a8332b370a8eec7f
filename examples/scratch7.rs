use shimmy::orbit::rigid::param;
use shimmy::orbit::trolley::*;
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    let t = trolley(a[0], a[1], a[2], 100.0);
    let bs = branches(&t, param::L, 0.001, 0.12, 600).unwrap();
    for b in &bs {
        println!(
            "branch {} pts end {:?} events {:?}",
            b.points.len(),
            b.end,
            b.events
        );
        for p in b.points.iter().step_by(8) {
            println!(
                "   l={:.4} f={:.3} A={:.3} st={}",
                p.params[1],
                1.0 / p.period_s,
                p.amplitude[0],
                p.stable
            );
        }
    }
}
