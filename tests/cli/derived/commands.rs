//! The commands against closed forms and against a second computation.

use crate::common::run;

/// On L = L_cr the rigid wheel has ±iω with ω = 1/√(1 − 4ζ² − 2ζκV) (3.29): `roots` (the 3×3
/// eigenvalues, in units of ω_n) just past L_cr against the closed form.
#[test]
fn rigid_roots_are_in_units_of_omega_n() {
    let (v, z, k) = (4.0, 0.1, 0.203);
    let r = shimmy_core::stability::rigid::Rigid {
        v,
        zeta: z,
        kappa: k,
        chi: 5.67,
    };
    let out = run(&format!(
        "roots --model rigid --V {v} --L {} --zeta {z}",
        r.l_cr() * 1.001
    ))
    .unwrap();
    let w = out["roots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["im"].as_f64().unwrap())
        .fold(0.0, f64::max);
    let closed = 1.0 / (1.0 - 4.0 * z * z - 2.0 * z * k * v).sqrt();
    assert!((w - closed).abs() < 1e-2, "{w} vs {closed}");
}

/// `hopf`'s L_cr against the closed form (3.25) at the dimensionless point.
#[test]
fn hopf_critical_caster_is_the_closed_form_3_25() {
    let v = run("hopf --V 8 --L 3 --zeta 0.05 --kappa 0.203 --chi 5.67").unwrap();
    let l_cr =
        8.0 * (1.0 - 4.0 * 0.05f64.powi(2) - 2.0 * 0.05 * 0.203 * 8.0) / (2.0 * 0.05 + 0.203 * 8.0);
    assert!((v["L_cr"].as_f64().unwrap() - l_cr).abs() < 1e-12);
}

/// The cubic form (3.23) is the full model's expansion: at ψ0 = 0.02 rad the two simulations
/// agree to 1e-6 rad over 2 s.
#[test]
fn simulate_rigid_cubic_follows_the_full_model_at_small_amplitude() {
    let cmd = "simulate --model rigid --preset B3.8 --psi0 0.02 --psi-dot0 0 --t-end 2";
    let full = run(cmd).unwrap();
    let cubic = run(&format!("{cmd} --cubic")).unwrap();
    assert_eq!(cubic["form"], "cubic (3.23)");
    let (a, b) = (
        full["psi"].as_array().unwrap(),
        cubic["psi"].as_array().unwrap(),
    );
    assert_eq!(a.len(), b.len());
    let gap = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x.as_f64().unwrap() - y.as_f64().unwrap()).abs())
        .fold(0.0f64, f64::max);
    assert!(gap < 1e-6, "largest |Δψ| = {gap} rad");
}

/// `locus --rig`: the modal view of Figs 5.15–5.17 (roots against the belt speed at a fixed
/// caster). At S4's caster (l = 0.14 m, J_A+ = 3.17) the rightmost pair crosses where the rig
/// plane's row crossing is (bisection of the characteristic function along the row, a second
/// computation), with the same f/f_n (to 0.01); f_hz = f/f_n · f_n.
#[test]
fn rig_locus_crosses_at_the_rig_charts_hopf_boundary() {
    use shimmy_core::stability::plane::DimensionalPlane;
    let crossings = DimensionalPlane::rig(3.17)
        .row_crossings(0.14, (0.5, 0.65))
        .unwrap();
    assert_eq!(crossings.len(), 1, "{crossings:?}");
    let (v_cross, ratio_cross) = (crossings[0].speed_m_per_s, crossings[0].frequency_ratio);
    let d = run("locus --rig 3.17 --l 0.14 --from 0.5 --to 0.65 --n 16 --roots 2").unwrap();
    let fn_hz = d["f_n_hz"].as_f64().unwrap();
    let rows = d["locus"].as_array().unwrap();
    let first_unstable = rows
        .iter()
        .position(|r| r["unstable"].as_u64() == Some(2))
        .unwrap();
    assert!(first_unstable > 0);
    let v = |i: usize| rows[i]["v_m_per_s"].as_f64().unwrap();
    assert!(
        v(first_unstable - 1) < v_cross && v(first_unstable) > v_cross,
        "{v_cross} not between {} and {}",
        v(first_unstable - 1),
        v(first_unstable)
    );
    let top = &rows[first_unstable]["roots"][0];
    let ratio = top["f_over_fn"].as_f64().unwrap();
    assert!(
        (ratio - ratio_cross).abs() < 0.01,
        "f/f_n = {ratio} vs {ratio_cross}"
    );
    assert!((top["f_hz"].as_f64().unwrap() - ratio * fn_hz).abs() < 1e-9);
}
