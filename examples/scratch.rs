use shimmy::model::ModelKind;
use shimmy::stability::asymptote::v_cr;
fn main() {
    for j in 1..4 { println!("brush j={j} {:?}", v_cr(ModelKind::Brush, 0.0, 0.0, (0.5/(j as f64*std::f64::consts::PI), 1.5/(j as f64*std::f64::consts::PI)), (1.0, 30.0))); }
    for sg in [0.5, 1.0, 2.0, 4.0, 10.0, 50.0, 1000.0, 1e5] {
        println!("Σ={sg} {:?}", v_cr(ModelKind::String, 0.0, sg, (0.16, 0.4), (1.0, 8.0)));
    }
}
