use shimmy::model::{ModelKind, ModelParams};
use shimmy::stability::count::winding;
use shimmy::stability::char_fn;
fn main() {
    let base = ModelParams { zeta: 0.02, sigma: 2.0, ..ModelParams::new(ModelKind::String) };
    let n = 20000;
    let t = std::time::Instant::now();
    let mut s = 0usize;
    for i in 0..n { let d = char_fn(&base.at(0.0025 + 0.5 * (i as f64) / n as f64, 3.0)).unwrap(); s += d.degree(); }
    println!("char_fn {:?}/call {s}", t.elapsed() / n);
    let t = std::time::Instant::now();
    let mut r = 0.0;
    for i in 0..n { let d = char_fn(&base.at(0.0025 + 0.5 * (i as f64) / n as f64, 3.0)).unwrap(); r += d.dominance_radius().unwrap(); }
    println!("+radius {:?}/call {r}", t.elapsed() / n);
    let t = std::time::Instant::now();
    let mut steps = 0;
    for i in 0..n { let d = char_fn(&base.at(0.0025 + 0.5 * (i as f64) / n as f64, 3.0)).unwrap(); steps += winding(&d).map(|w| w.steps).unwrap_or(0); }
    println!("+winding {:?}/call, {} steps avg", t.elapsed() / n, steps / n as usize);
}
