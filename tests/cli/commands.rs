//! The `shimmy` CLI in-process: output shapes, numbers from the seed, and clear errors.

use serde_json::Value;

fn run(args: &str) -> Result<Value, String> {
    let argv: Vec<String> = args.split_whitespace().map(String::from).collect();
    let clock = || 0.0;
    shimmy_cli::run(&argv, &clock)
        .map_err(|e| e.0)
        .map(|s| serde_json::from_str(&s).unwrap_or(Value::String(s)))
}

#[test]
fn roots_of_point_a_are_listed_rightmost_first_with_the_exact_count() {
    let v = run("roots --model string --preset A --json").unwrap();
    assert_eq!(v["unstable"], 2);
    let roots = v["roots"].as_array().unwrap();
    assert!(roots.len() >= 6);
    let re: Vec<f64> = roots.iter().map(|r| r["re"].as_f64().unwrap()).collect();
    assert!(re.windows(2).all(|w| w[0] >= w[1]));
    assert!(roots.iter().all(|r| r["im"].as_f64().unwrap() >= 0.0));
    assert!(re[0] > 0.0 && re[1] < 0.0);
}

#[test]
fn rigid_roots_are_in_units_of_omega_n() {
    // on L = L_cr the rigid wheel has ±iω with ω = 1/√(1 − 4ζ² − 2ζκV) (3.29)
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
    assert!((w - r.hopf_omega().unwrap()).abs() < 1e-2, "{w}");
}

#[test]
fn crossings_count_changes_match_the_chart() {
    let c = run("crossings --model string --L 2.5 --zeta 0.01 --Sigma 2 --V-min 0.01 --V-max 0.6")
        .unwrap();
    let xs: Vec<f64> = c["crossings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let counts: Vec<i64> = c["counts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_i64().unwrap())
        .collect();
    assert_eq!(counts.len(), xs.len() + 1);
    assert!(!xs.is_empty());
    // C (V = 0.45) and D (V = 0.55) lie on L = 2.5 on opposite sides of a crossing (Table 4.2)
    assert!(xs.iter().any(|&x| x > 0.45 && x < 0.55), "{xs:?}");
}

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
fn boundary_and_stationary_and_asymptote_commands() {
    let b = run("boundary --model string --zeta 0.01 --V-min 0 --V-max 0.5 --L-min 0 --L-max 6")
        .unwrap();
    assert!(!b["curves"].as_array().unwrap().is_empty());
    assert!(!b["double_hopf"].as_array().unwrap().is_empty());
    let s = run("stationary --preset K").unwrap();
    assert!((s["psi_s"].as_f64().unwrap() - 0.718).abs() < 5e-4);
    let a = run("asymptote --model brush --j 2").unwrap();
    assert!((a["V_cr"].as_f64().unwrap() - 1.0 / (4.0 * std::f64::consts::PI)).abs() < 1e-9);
}

#[test]
fn dimensional_rig_chart_stabilises_with_caster_length() {
    // Table 5.4 rig, J_A+ = 0: at v = 0.25 m/s short casters shimmy, long ones do not
    let c = run("chart --dimensional --preset rig --JA-plus 0 --v-min 0 --v-max 4 --l-min 0 --l-max 0.2 --nV 8 --nL 4").unwrap();
    let rows = c["unstable"].as_array().unwrap();
    let last_col = |i: usize| {
        rows[i]
            .as_array()
            .unwrap()
            .last()
            .unwrap()
            .as_u64()
            .unwrap()
    };
    assert!(last_col(0) > 0 && last_col(3) == 0, "{rows:?}");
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
    ] {
        let e = run(args).expect_err(args);
        assert!(e.contains(needle) && !e.contains('\n'), "{args}: {e}");
    }
}

#[test]
fn simulate_rigid_point_b_reports_the_stable_cycle() {
    let v = run(
        "simulate --model rigid --preset B3.8 --psi0 1.0 --psi-dot0 0 --t-end 20 --sample-hz 100",
    )
    .unwrap();
    assert_eq!(v["status"], "ok");
    let f = v["summary"]["frequency_hz"].as_f64().unwrap();
    // the seed's 3.40 Hz (sec. 3.4, Fig 3.8 point B), to its printed digits
    assert!((f - 3.40).abs() <= 0.005, "{f}");
    // the rigid wheel's summary speaks the tyres' keys (units in the names), old keys as aliases
    let a = v["summary"]["amplitude_psi_rad"].as_f64().unwrap();
    assert!(a > 0.1 && a < 1.6, "{a}");
    assert_eq!(v["summary"]["amplitude"], v["summary"]["amplitude_psi_rad"]);
    assert!((v["t"].as_array().unwrap().len() as i64 - 2000).abs() <= 2);
    let e = run("simulate --model rigid --preset A --t-end 1").unwrap_err();
    assert!(e.contains("B3.8"), "{e}");
}

#[test]
fn simulate_tyre_preset_k_is_ok_with_psi_final_psi_s() {
    let out = run("simulate --preset K --t-end 8 --sample-hz 50").unwrap();
    let v = out;
    assert_eq!(v["status"], "ok");
    let psi = v["summary"]["psi_final_rad"].as_f64().unwrap();
    assert!((psi.abs() - 0.718).abs() < 1e-3, "{psi}");
    // the key without its unit stays one release as an alias
    assert_eq!(v["summary"]["psi_final"], v["summary"]["psi_final_rad"]);
    assert_eq!(v["t"].as_array().unwrap().len(), 401);
}

#[test]
fn simulate_tyre_preset_e_reports_divergence_and_csv_has_columns() {
    let out = run("simulate --preset E --t-end 32").unwrap();
    let v = out;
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
    for bad in [
        "simulate --preset A --t-end 1 --mesh 7",
        "simulate --preset Z --t-end 1",
        "simulate --preset A --t-end 1 --v nan",
        "simulate --preset A --t-end 1 --tails wobbly",
        "simulate --preset A --t-end 1 --sliding --mu-d 3",
    ] {
        let e = run(bad).unwrap_err();
        assert!(!e.contains('\n') && !e.is_empty(), "{bad}: {e}");
    }
}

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

/// `locus --rig`: the modal view of Figs 5.15–5.17 (roots against the belt speed at a fixed caster).
/// At S4's caster (l = 0.14 m, J_A+ = 3.17) the rightmost pair crosses where the rig chart's row
/// crossing is (v ≈ 0.572 m/s) with the same f/f_n (≈ 0.97), and f_hz = f/f_n · f_n.
#[test]
fn rig_locus_crosses_at_the_rig_charts_hopf_boundary() {
    let d = run("locus --rig 3.17 --l 0.14 --from 0.5 --to 0.65 --n 16 --roots 2").unwrap();
    let fn_hz = d["f_n_hz"].as_f64().unwrap();
    let rows = d["locus"].as_array().unwrap();
    let first_unstable = rows
        .iter()
        .position(|r| r["unstable"].as_u64() == Some(2))
        .unwrap();
    assert!(first_unstable > 0);
    let v = |i: usize| rows[i]["v_m_per_s"].as_f64().unwrap();
    assert!(v(first_unstable - 1) < 0.5721 && v(first_unstable) > 0.5721);
    let top = &rows[first_unstable]["roots"][0];
    let ratio = top["f_over_fn"].as_f64().unwrap();
    assert!((ratio - 0.972).abs() < 0.01, "f/f_n = {ratio}");
    assert!((top["f_hz"].as_f64().unwrap() - ratio * fn_hz).abs() < 1e-9);
    assert!(run("locus --rig -1 --l 0.1 --from 0.1 --to 1").is_err());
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
/// so M1 is stable as sec. 5.3.2 says (the plain string model would drop b_t and find it unstable).
#[test]
fn a_rig_preset_carries_the_steer_model_and_a_conflicting_model_is_an_error() {
    let v = run("roots --preset M1").unwrap();
    assert_eq!(v["model"], "steer");
    assert_eq!(v["unstable"], 0, "{v}");
    let zeta = v["params"]["zeta"].as_f64().unwrap();
    assert!(zeta > 0.07 && zeta < 0.075, "ζ = {zeta}");
    let e = run("roots --model string --preset M1").unwrap_err();
    assert!(e.contains("b_t") && e.contains("--model steer"), "{e}");
    assert!(run("roots --model steer --preset S1").unwrap()["unstable"].as_u64() > Some(0));
    let e = run("simulate --model brush --preset S2 --t-end 1").unwrap_err();
    assert!(e.contains("rig"), "{e}");
}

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
        for k in [
            "amplitude_psi_rad",
            "frequency_hz",
            "mean_sliding_power_w",
            "settled",
        ] {
            assert!(p.get(k).is_some(), "{k} missing in {p}");
        }
        assert!(p["settled"].is_boolean(), "{p}");
        let a = p["amplitude_psi_rad"].as_f64().unwrap();
        let w = p["mean_sliding_power_w"].as_f64().unwrap();
        assert!((0.0..1.6).contains(&a) && w >= 0.0, "{p}");
    }
    assert!(v["unstable"].as_array().unwrap().is_empty());
    assert_eq!(v["linear"].as_array().unwrap().len(), 2);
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
