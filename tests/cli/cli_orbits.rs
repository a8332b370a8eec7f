//! `shimmy cycles`, `folds` and `hopf` in-process: the JSON contracts, seed numbers where the
//! command computes them, and bad input answered at once with one line.

use serde_json::Value;

#[path = "common/cli_run.rs"]
mod cli_run;
use cli_run::run;

#[test]
fn cycles_at_point_b_list_the_stable_3_40_hz_orbit_and_the_unstable_one() {
    let v = run("cycles --model rigid --preset B3.8 --json").unwrap();
    let c = v["cycles"].as_array().unwrap();
    assert_eq!(c.len(), 2, "{v}");
    for key in [
        "frequency_hz",
        "period_s",
        "amplitude_psi_rad",
        "amplitude_q_m",
        "stable",
        "floquet_max_abs",
    ] {
        assert!(c[0].get(key).is_some(), "{key} missing");
    }
    for x in c {
        let (t, f) = (
            x["period_s"].as_f64().unwrap(),
            x["frequency_hz"].as_f64().unwrap(),
        );
        assert!((t * f - 1.0).abs() < 1e-9, "T f = 1: {x}");
        let mu = x["floquet_max_abs"].as_f64().unwrap();
        assert_eq!(x["stable"] == true, mu < 1.0, "stable iff |mu|max < 1: {x}");
    }
    let stable: Vec<&Value> = c.iter().filter(|x| x["stable"] == true).collect();
    assert_eq!(stable.len(), 1);
    let f = stable[0]["frequency_hz"].as_f64().unwrap();
    assert!((f - 3.40).abs() < 0.01, "f = {f} (seed 3.40 Hz)");
}

#[test]
fn continuation_in_l_reports_branches_and_the_hopf_branch_fold() {
    let v = run("cycles --preset B3.8 --continue l --from 0.005 --to 0.3 --n 300").unwrap();
    let b = v["branches"].as_array().unwrap();
    assert!(!b.is_empty());
    let p = &b[0]["points"][0];
    // the point's fixed parameters are B3.8's (Fig 3.8: v = 3 m/s, b_l = 0.5 N s/m), the
    // continued l is in the window, the orbit a real one
    let num = |key: &str| p[key].as_f64().unwrap_or_else(|| panic!("{key}: {p}"));
    assert_eq!(num("v_m_per_s"), 3.0, "{p}");
    assert_eq!(num("bl_ns_per_m"), 0.5, "{p}");
    assert!((0.005..=0.3).contains(&num("l_m")), "{p}");
    assert!(
        num("frequency_hz") > 0.5 && num("frequency_hz") < 50.0,
        "{p}"
    );
    assert!(
        num("amplitude_psi_rad") > 0.0 && num("amplitude_psi_rad") < 1.6,
        "{p}"
    );
    assert!(p["stable"].is_boolean(), "{p}");
    assert!(
        v["folds"]
            .as_array()
            .unwrap()
            .iter()
            .any(|f| f["kind"] == "fold" && f["refined"].is_f64())
    );
}

#[test]
fn hopf_gives_delta_its_sense_and_the_critical_damping_of_fig_3_5() {
    let v = run("hopf --V 8 --L 3 --zeta 0.05 --kappa 0.203 --chi 5.67").unwrap();
    assert_eq!(v["sense"], "subcritical");
    assert!((v["zeta_cr"].as_f64().unwrap() - 0.117).abs() < 5e-4);
    assert!((v["zeta_cr_est"].as_f64().unwrap() - 0.132).abs() < 5e-4);
    // (3.25) at the dimensionless point
    let l_cr =
        8.0 * (1.0 - 4.0 * 0.05f64.powi(2) - 2.0 * 0.05 * 0.203 * 8.0) / (2.0 * 0.05 + 0.203 * 8.0);
    assert!((v["L_cr"].as_f64().unwrap() - l_cr).abs() < 1e-12);
}

#[test]
fn bad_input_is_refused_with_one_line() {
    for (args, needle) in [
        ("cycles --v nan", "finite"),
        ("cycles --l -0.1", "outside"),
        ("cycles --Zeta 1", "unexpected argument"),
        ("cycles --preset Q", "B3.8"),
        ("cycles --continue v --from 1", "--from and --to"),
        ("cycles --continue v --from 1 --to 1", "cannot continue"),
        ("cycles --n 100000", "bound"),
        ("folds --v-max 1e9", "v_max"),
        ("folds --columns 100000", "columns"),
        ("hopf --V 1 --L 1 --zeta 2", "ζ"),
        ("hopf --V 1 --v 2 --L 1 --zeta 0.1", "not both"),
        // the tyre rig's row (issue 10): --JA-plus belongs to the rig and its points
        (
            "cycles --model steer --preset A --JA-plus 3.17",
            "belongs to the rig",
        ),
        ("cycles --model steer --JA-plus 3.17", "belongs to the rig"),
        (
            "cycles --model rigid --JA-plus 3.17",
            "belongs to the tyre rig",
        ),
        ("cycles --model steer --preset rig", "needs --l"),
        (
            "cycles --model steer --preset rig --l 0.3 --JA-plus 1 --JA 2",
            "not both",
        ),
        (
            "cycles --model steer --preset rig --l 0.3 --JA-plus nan",
            "finite",
        ),
    ] {
        let e = run(args).expect_err(args);
        assert!(e.contains(needle) && !e.contains('\n'), "{args}: {e}");
    }
}

/// `shimmy cycles --model steer --preset rig --JA-plus 3.17 --l 0.3 --continue v` (issue 10, the
/// Fig 5.23 row in pure rolling, 30 points at mesh 20): the branch starts at the meshed field's
/// Hopf speed, next to the linear row crossing 0.43685 m/s (0.2 % at this mesh; the seed: about
/// 0.44), with stable orbits (supercritical; `tests/orbit_tyre_row.rs` follows it to its folds).
#[test]
fn cycles_continue_on_the_rig_row_starts_at_its_hopf_speed() {
    let v = run(
        "cycles --model steer --preset rig --JA-plus 3.17 --l 0.3 --continue v --from 0.2 --to 0.9 --mesh 20 --n 30",
    )
    .unwrap();
    assert_eq!(v["point"]["l_m"], 0.3);
    assert_eq!(v["point"]["mesh"], 20);
    let b = &v["branches"][0]["points"];
    let v0 = b[0]["v_m_per_s"].as_f64().unwrap();
    assert!((v0 - 0.43685).abs() < 2e-3 * 0.43685, "{v0}");
    assert_eq!(b.as_array().map(|a| a.len()), Some(30));
    assert!(b[1]["stable"].as_bool().unwrap() && b[29]["v_m_per_s"].as_f64().unwrap() > v0);
}
