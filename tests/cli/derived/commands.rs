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

/// `sweep --vary l` (issue 21): the caster length swept on the rig at a held belt speed, J_A
/// following l by (5.1). Two independent checks per length: the sweep's linear verdict equals the
/// rig plane's exact root count at (v, l) (`DimensionalPlane::rig`, its own J_A(l) conversion),
/// and where straight rolling is linearly unstable the simulation grows (to a cycle, or in pure
/// rolling out of the domain).
#[test]
fn sweep_in_l_holds_the_speed_and_agrees_with_the_rig_plane() {
    let (v, ja_plus) = (0.6, 3.17);
    let out = run(&format!(
        "sweep --preset rig --JA-plus {ja_plus} --vary l --v {v} --from 0.1 --to 0.5 --n 5 \
         --mesh 20 --max-time 30 --no-unstable --json"
    ))
    .unwrap();
    assert_eq!(out["setting"]["vary"], "l", "{}", out["setting"]);
    let pts = out["points"].as_array().unwrap();
    let ls: Vec<f64> = pts.iter().map(|p| p["l_m"].as_f64().unwrap()).collect();
    let want = [0.1, 0.2, 0.3, 0.4, 0.5, 0.5, 0.4, 0.3, 0.2, 0.1];
    assert_eq!(ls.len(), want.len());
    for (a, b) in ls.iter().zip(want) {
        assert!((a - b).abs() < 1e-12, "{ls:?}");
    }
    assert!(pts.iter().all(|p| p["v_m_per_s"] == v), "the speed is held");
    let plane = shimmy_core::stability::plane::DimensionalPlane::rig(ja_plus);
    let linear = out["linear"].as_array().unwrap();
    assert_eq!(linear.len(), 5);
    let mut unstable = 0;
    for r in linear {
        let l = r["l_m"].as_f64().unwrap();
        assert_eq!(r["v_m_per_s"], v);
        let exact = plane.count_at(v, l).map(|n| n == 0);
        assert_eq!(r["straight_rolling_stable"].as_bool(), exact, "at l = {l}");
        if exact == Some(false) {
            unstable += 1;
            let up = pts
                .iter()
                .find(|p| p["sweep"] == "up" && (p["l_m"].as_f64().unwrap() - l).abs() < 1e-12)
                .unwrap();
            // it grows: to a cycle (or still growing after 30 s), or in pure rolling out of the
            // domain (|ψ| → π/2)
            // (the start's kick ψ̇ = −0.1 rad/s is ≈ 0.004 rad of ψ)
            let grew = up["outcome"] == "diverged"
                || (up["outcome"] != "decayed"
                    && up["amplitude_psi_rad"].as_f64().is_some_and(|a| a > 1e-2));
            assert!(grew, "linearly unstable at l = {l}: {up}");
        }
    }
    assert!(
        unstable >= 1,
        "the row at v = {v} crosses the unstable region: {linear:?}"
    );
}
