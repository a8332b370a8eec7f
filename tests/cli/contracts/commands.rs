//! The linear commands and the simulations: output shapes, aliases, sample counts, and bad input
//! answered at once with one line.

use crate::common::run;

#[test]
fn chart_has_the_requested_shape() {
    let c = run(
        "chart --model brush --zeta 0.02 --V-min 0 --V-max 0.6 --nV 7 --L-min -1 --L-max 4 --nL 5",
    )
    .unwrap();
    assert_eq!(c["V"].as_array().unwrap().len(), 7);
    let rows = c["unstable"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    assert!(rows.iter().all(|r| r.as_array().unwrap().len() == 7));
    let csv = run("chart --model brush --zeta 0.02 --V-min 0 --V-max 0.6 --nV 7 --L-min -1 --L-max 4 --nL 5 --csv").unwrap();
    assert_eq!(csv.as_str().unwrap().lines().count(), 1 + 35);
}

#[test]
fn bad_input_gives_one_line_errors() {
    for (args, needle) in [
        ("roots --model string --V nan --L 1", "finite"),
        ("roots --model string --V -1 --L 1", "positive"),
        (
            "roots --model wobbly --V 1 --L 1",
            "possible values: rigid, brush, string, steer",
        ),
        ("roots --model string --V 0.3", "missing --L"),
        ("roots --model string --V 0.3 --L 1 --Sigma 0", "Sigma"),
        (
            "chart --model string --V-min 0 --V-max 0.5 --nV 0 --L-min 0 --L-max 1",
            "nV",
        ),
        (
            "chart --model string --V-min 1 --V-max 0.5 --L-min 0 --L-max 1",
            "V-max",
        ),
        ("roots --model rigid --V 1 --L 0", "L = 0"),
        ("frobnicate", "unrecognized subcommand"),
        ("roots --V", "a value is required for '--V"),
        (
            "roots --V 0.3 --L 5 --Zeta 0.5",
            "similar argument exists: '--zeta'",
        ),
        (
            "roots --V 0.3 --L 5 --V 0.4",
            "cannot be used multiple times",
        ),
        ("simulate --preset A --t-end 1 --coupled", "--sliding"),
        (
            "cycles --model steer --preset rig --JA-plus 3.17 --l 0.3 --continue l --from 0.1 --to 0.3 --sliding",
            "--continue v",
        ),
        (
            "cycles --model steer --preset rig --JA-plus 3.17 --l 0.3 --continue v --from 0.9 --to 0.2 --sliding",
            "speed range",
        ),
        (
            "cycles --model steer --preset rig --JA-plus 3.17 --l 0.3 --continue v --from 0.2 --to 0.9 --sliding --v 1.5",
            "outside the range",
        ),
        (
            "cycles --model steer --preset rig --JA-plus 3.17 --l 0.3 --continue v --from 0.2 --to 0.9 --sliding --coupled",
            "split",
        ),
    ] {
        let e = run(args).expect_err(args);
        assert!(e.contains(needle) && !e.contains('\n'), "{args}: {e}");
    }
}

/// The rigid wheel's `simulate` summary speaks the tyres' keys (units in the names) with the old
/// keys as aliases, samples at --sample-hz, and names the rigid presets when given a tyre's. (The
/// frequency, the seed's 3.40 Hz, is `seed::commands::simulate_rigid_point_b_settles_at_the_seeds_3_40_hz`.)
#[test]
fn simulate_rigid_point_b_reports_the_stable_cycle() {
    let v = run(
        "simulate --model rigid --preset B3.8 --psi0 1.0 --psi-dot0 0 --t-end 20 --sample-hz 100",
    )
    .unwrap();
    assert_eq!(v["status"], "ok");
    let a = v["summary"]["amplitude_psi_rad"].as_f64().unwrap();
    assert!(a > 0.1 && a < 1.6, "{a}");
    assert_eq!(v["summary"]["amplitude"], v["summary"]["amplitude_psi_rad"]);
    assert!((v["t"].as_array().unwrap().len() as i64 - 2000).abs() <= 2);
    let e = run("simulate --model rigid --preset A --t-end 1").unwrap_err();
    assert!(e.contains("B3.8"), "{e}");
}

/// The tyre's `simulate` keeps `psi_final` one release as an alias of `psi_final_rad`, and
/// samples t = 0 … t_end at --sample-hz. (K's final angle, the seed's ψs, is
/// `seed::commands::simulate_tyre_preset_k_settles_at_psi_s`.)
#[test]
fn simulate_tyre_preset_k_is_ok_with_psi_final_psi_s() {
    let v = run("simulate --preset K --t-end 1 --sample-hz 50").unwrap();
    assert_eq!(v["status"], "ok");
    assert!(v["summary"]["psi_final_rad"].as_f64().unwrap().is_finite());
    assert_eq!(v["summary"]["psi_final"], v["summary"]["psi_final_rad"]);
    assert_eq!(v["t"].as_array().unwrap().len(), 51);
}

/// Point E's run (the seed's Fig 4.15 case E, leaving the straight rolling in a lower unstable
/// island) ends in a divergence reported as a status and a reason, not an error; `--csv` writes
/// the header with units and one line per sample.
#[test]
fn simulate_tyre_preset_e_reports_divergence_and_csv_has_columns() {
    let v = run("simulate --preset E --t-end 32").unwrap();
    assert_eq!(v["status"], "diverged");
    assert!(v["reason"].as_str().unwrap().contains("near-vertical"));
    let csv = run("simulate --preset A --sliding --t-end 1 --csv").unwrap();
    let csv = csv.as_str().unwrap();
    let mut lines = csv.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .starts_with("t_s,psi_rad,psi_dot_rad_per_s,psi_ddot_rad_per_s2,a_t_m_per_s2")
    );
    assert_eq!(lines.count(), 201);
}

#[test]
fn simulate_rejects_bad_tyre_input_in_one_line() {
    for (bad, needle) in [
        ("simulate --preset A --t-end 1 --mesh 7", "must be even"),
        ("simulate --preset Z --t-end 1", "unknown --preset `Z`"),
        ("simulate --preset A --t-end 1 --v nan", "finite"),
        (
            "simulate --preset A --t-end 1 --tails wobbly",
            "possible values: edge, rim, local, straight",
        ),
        (
            "simulate --preset A --t-end 1 --sliding --mu-d 3",
            "must not exceed µs",
        ),
        (
            "locus --rig -1 --l 0.1 --from 0.1 --to 1",
            "J_A+ must be in 0..100",
        ),
    ] {
        let e = run(bad).unwrap_err();
        assert!(e.contains(needle) && !e.contains('\n'), "{bad}: {e}");
    }
}

/// The hangs of issue 11 answer at once with the accepted range (they ran for minutes).
#[test]
fn out_of_range_points_are_refused_up_front_with_the_accepted_range() {
    for (args, needle) in [
        ("roots --model string --V 1e-200 --L 1", "V = 1e-200"),
        ("roots --model brush --V 1e-170 --L 2", "[1e-4, 1e4]"),
        (
            "crossings --model steer --L 8.08 --zeta 0.2 --Sigma 1e-06 --K 0.1078 --B 1.378 --V-min 0 --V-max 1.57",
            "Sigma = 1e-6",
        ),
        (
            "crossings --model steer --L -1.7733 --zeta 0.05706 --Sigma 0.3533 --K 6.1846 --B 0.9216 --V-min 0 --V-max 1e-06",
            "accepted range",
        ),
        (
            "roots --model string --V 0.3 --L 1 --kappa 2",
            "not a parameter of the string model",
        ),
        (
            "crossings --model string --L 1 --V 0.3 --V-min 0 --V-max 1",
            "--V is not read",
        ),
    ] {
        let e = run(args).expect_err(args);
        assert!(e.contains(needle) && !e.contains('\n'), "{args}: {e}");
    }
}

/// A rig preset carries the rig's model: the string with the king pin's damper b_t (Table 5.4),
/// and its ζ; a conflicting --model is refused, naming b_t, and a rig preset is refused by a model
/// without the rig. (M1 stable and S1 unstable, as sec. 5.3.2 says, is
/// `seed::commands::rig_point_m1_is_linearly_stable_and_s1_unstable`.)
#[test]
fn a_rig_preset_carries_the_steer_model_and_a_conflicting_model_is_an_error() {
    let v = run("roots --preset M1").unwrap();
    assert_eq!(v["model"], "steer");
    let zeta = v["params"]["zeta"].as_f64().unwrap();
    assert!(zeta > 0.07 && zeta < 0.075, "ζ = {zeta}");
    let e = run("roots --model string --preset M1").unwrap_err();
    assert!(e.contains("b_t") && e.contains("--model steer"), "{e}");
    let e = run("simulate --model brush --preset S2 --t-end 1").unwrap_err();
    assert!(e.contains("rig"), "{e}");
}

/// `sweep` up then down in v with the issue's fields per point: at max-time 4 s no point settles
/// (`settled` false, `outcome` "unsettled", 4 s simulated), the oscillation near the rig's
/// natural frequency (3–4.5 Hz), amplitudes and sliding powers positive; the speeds 0.5 and 0.6
/// m/s lie inside the linearly unstable range of the row (`linear`).
#[test]
fn sweep_reports_both_directions_with_the_issues_fields() {
    let v = run(
        "sweep --preset rig --JA-plus 3.17 --l 0.3 --vary v --from 0.5 --to 0.6 --n 2 --sliding \
         --mesh 20 --max-time 4 --no-unstable --json",
    )
    .unwrap();
    let pts = v["points"].as_array().unwrap();
    let dirs: Vec<&str> = pts.iter().map(|p| p["sweep"].as_str().unwrap()).collect();
    assert_eq!(dirs, ["up", "up", "down", "down"]);
    let speeds: Vec<f64> = pts
        .iter()
        .map(|p| p["v_m_per_s"].as_f64().unwrap())
        .collect();
    assert_eq!(speeds, [0.5, 0.6, 0.6, 0.5]);
    for p in pts {
        assert_eq!(p["settled"], false, "{p}");
        assert_eq!(p["outcome"], "unsettled", "{p}");
        assert_eq!(p["simulated_s"], 4.0, "{p}");
        let a = p["amplitude_psi_rad"].as_f64().unwrap();
        let w = p["mean_sliding_power_w"].as_f64().unwrap();
        let f = p["frequency_hz"].as_f64().unwrap();
        assert!((0.0..1.6).contains(&a) && a > 0.0 && w > 0.0, "{p}");
        assert!((3.0..4.5).contains(&f), "{p}");
    }
    assert!(v["unstable"].as_array().unwrap().is_empty());
    let linear = v["linear"].as_array().unwrap();
    assert_eq!(linear.len(), 2);
    assert!(
        linear.iter().all(|r| r["straight_rolling_stable"] == false),
        "{linear:?}"
    );
}

#[test]
fn sweep_rejects_bad_input_in_one_line() {
    for (args, needle) in [
        ("sweep --preset rig --from 0.2 --to 0.9", "--l"),
        (
            "sweep --preset rig --l 0.3 --from 0.9 --to 0.2",
            "speed range",
        ),
        (
            "sweep --preset rig --l 0.3 --from 0.2 --to 0.9 --n 1",
            "speeds",
        ),
        ("sweep --preset A --JA-plus 3 --from 0.2 --to 0.9", "rig"),
        (
            "sweep --preset rig --l 0.3 --from 0.2 --to 0.9 --vary l",
            "--vary",
        ),
        (
            "sweep --preset rig --l 0.3 --v 0.6 --from 0.2 --to 0.4 --vary l",
            "--l",
        ),
        (
            "sweep --preset rig --l 0.3 --v 0.6 --from 0.2 --to 0.9",
            "--v",
        ),
        (
            "sweep --preset rig --v 0.6 --from 0.4 --to 0.2 --vary l",
            "caster range",
        ),
        (
            "sweep --preset rig --v 0.6 --from 0.2 --to 0.3 --n 1 --vary l",
            "1 caster lengths",
        ),
        (
            "sweep --preset rig --l 0.3 --from 0.2 --to 0.9 --Fz 100",
            "--sliding",
        ),
        (
            "sweep --preset rig --l 0.3 --from 0.2 --to 0.9 --max-time -1",
            "settings",
        ),
        (
            "sweep --preset rig --l 0.3 --from 0.2 --to 0.9 --mesh 7",
            "mesh",
        ),
        ("sweep --preset Z --from 0.2 --to 0.9", "preset"),
    ] {
        let e = run(args).unwrap_err();
        assert!(e.contains(needle) && !e.contains('\n'), "{args}: {e}");
    }
}

/// `shimmy surface`: the issue's shape (`third`, `surfaces[]` with `kind`, `vertices`, `omega`,
/// `triangles`, `slices`), and with `--preset rig --JA-plus` the parameter surfaces and their
/// intersection curves.
#[test]
fn surface_has_the_requested_shape() {
    let v = run("surface --model brush --from 0 --to 0.04 --n 3 --count-cells 4").unwrap();
    assert_eq!(v["third"], "zeta");
    assert_eq!(v["slices"], 3);
    let s = &v["surfaces"][0];
    assert_eq!(s["kind"], "hopf");
    let n = s["vertices"].as_array().unwrap().len();
    assert!(n > 100);
    assert_eq!(s["omega"].as_array().unwrap().len(), n);
    for t in s["triangles"].as_array().unwrap() {
        let t = t.as_array().unwrap();
        assert_eq!(t.len(), 3);
        assert!(t.iter().all(|i| (i.as_u64().unwrap() as usize) < n));
    }
    let r = run("surface --preset rig --JA-plus 0,3 --n 3 --count-cells 4").unwrap();
    assert_eq!(r["model"], "steer");
    let ps = r["parameter_surfaces"].as_array().unwrap();
    assert_eq!(ps.len(), 2);
    assert_eq!(ps[1]["JA_plus"], 3.0);
    let curves = r["intersections"].as_array().unwrap();
    assert!(!curves.is_empty());
    assert!(
        curves
            .iter()
            .flat_map(|c| c.as_array().unwrap())
            .all(|p| p.as_array().unwrap().len() == 3)
    );
}

#[test]
fn surface_rejects_bad_input_in_one_line() {
    for (args, needle) in [
        (
            "surface --model brush --third K --from 0 --to 1",
            "K is not a parameter of the brush model",
        ),
        (
            "surface --model brush --third Sigma --from 0 --to 1",
            "Sigma is not a parameter",
        ),
        (
            "surface --model string --third kappa --from 0 --to 1",
            "kappa is not a parameter",
        ),
        (
            "surface --model steer --third kappa --from 0 --to 1",
            "kappa is not a parameter",
        ),
        (
            "surface --model brush --third chi --from 0 --to 1",
            "not a third parameter",
        ),
        (
            "surface --model brush --from 0 --to 0.1 --n 0",
            "0 slices: the surfaces take 2 to 201",
        ),
        (
            "surface --model brush --from 0 --to 0.1 --n 1000000",
            "1000000 slices",
        ),
        (
            "surface --model brush --from 0.1 --to 0.1",
            "range [0.1, 0.1] is empty",
        ),
        ("surface --model brush --from 0.1 --to 0", "is empty"),
        ("surface --model brush --from nan --to 0.1", "finite"),
        (
            "surface --model brush --from 0 --to 0.1 --L-max nan",
            "finite",
        ),
        (
            "surface --model brush --from 0 --to 0.1 --L-min 5 --L-max 1",
            "L range",
        ),
        ("surface --model brush --from -1 --to 0.1", "zeta"),
        ("surface --model brush --to 0.1", "missing --from"),
        (
            "surface --model brush --from 0 --to 0.1 --JA-plus 1",
            "--preset rig",
        ),
        ("surface --preset rig --model string --JA-plus 1", "steer"),
        (
            "surface --preset rig --Sigma 2 --JA-plus 1",
            "--Sigma is not read",
        ),
        (
            "surface --model brush --zeta 0.1 --from 0 --to 0.1",
            "--zeta is not read",
        ),
        (
            "surface --model brush --V 0.1 --from 0 --to 0.1",
            "--V is not read",
        ),
        ("surface --preset rig --JA-plus nan", "finite"),
    ] {
        let e = run(args).expect_err(args);
        assert!(e.contains(needle) && !e.contains('\n'), "{args}: {e}");
    }
}
