use shimmy_core::model::presets::Presets;
use shimmy_core::orbit::find_hopf_points;
use shimmy_core::orbit::normal_form::normal_form;
use shimmy_core::orbit::rigid::{RigidFamily, param as rparam};
use shimmy_core::orbit::trolley::trolley;
use shimmy_core::sim::tyre::TyreSimConfig;
use shimmy_core::sim::tyre::config::TailTransport;
use shimmy_core::stability::rigid::Rigid;

/// The rigid wheel's first Hopf point in l at speed v and damping b_l, its l₁ (jets) and the
/// seed's Δ (3.34) at the same dimensionless point, converted: 4Δ / (|s1_ψ|² ω).
pub(crate) fn rigid_l1_and_delta(v: f64, bl: f64) -> (f64, f64, f64) {
    let t = trolley(v, 0.1, bl, 100.0);
    let f = RigidFamily::new(t).unwrap();
    let eq = [0.0; 3];
    let hs = find_hopf_points(&f, &eq, rparam::L, (0.001, 0.3), 300).unwrap();
    let h = hs.first().expect("a Hopf point in l").clone();
    let nf = normal_form(&f, &eq, &h, 0).unwrap();
    let mut td = t;
    td.caster_m = h.value;
    let p = td.to_params().unwrap();
    let r = Rigid::of(&p);
    // the dimensionless Hopf point is the dimensional one
    assert!(
        (r.l_cr() - p.l).abs() < 1e-6 * p.l,
        "L_cr(V) = {} vs L = {}",
        r.l_cr(),
        p.l
    );
    let (s1, _) = r.eigenvectors().unwrap();
    let w = r.hopf_omega().unwrap();
    // l₁ = Re c₁/ω does not depend on the time unit (Δ's is 1/ω_n, the jets' 1 s)
    let converted = 4.0 * r.delta().unwrap() / (s1[0].norm_sqr() * w);
    (nf.l1, converted, h.value)
}

pub(crate) fn row_b(mesh: usize, tails: TailTransport) -> TyreSimConfig {
    TyreSimConfig {
        mesh,
        tails,
        ..TyreSimConfig::new(Presets::get().tyre("B").expect("preset").tyre)
    }
}
