//! The linear commands and the simulations at points the seed reports on.

use crate::common::run;

/// Table 4.2's point A lies in "the upper linearly unstable island" (sec. 4.9, Fig 4.15 case A):
/// one unstable pair (the count 2, the pair listed once in the upper half-plane). Also checks the
/// listing's order: rightmost first, Im ≥ 0.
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

/// Table 4.2's C (V = 0.45) and D (V = 0.55) lie on L = 2.5 "separated by a Hopf stability
/// boundary" (sec. 4.9): a crossing of the row between them. Also checks the output's shape (one
/// count more than crossings).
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
    assert!(xs.iter().any(|&x| x > 0.45 && x < 0.55), "{xs:?}");
}

/// ψs = 0.718 rad at point K, the seed's value of (4.89) (sec. 4.9), to its printed digits.
#[test]
fn stationary_angle_at_point_k_is_the_seeds() {
    let s = run("stationary --preset K").unwrap();
    assert!((s["psi_s"].as_f64().unwrap() - 0.718).abs() < 5e-4);
}

/// The asymptotes (4.53) of the Hopf boundaries, V_cr = 1/(2jπ): j = 2 gives 1/(4π).
#[test]
fn brush_asymptote_is_one_over_two_j_pi() {
    let a = run("asymptote --model brush --j 2").unwrap();
    assert!((a["V_cr"].as_f64().unwrap() - 1.0 / (4.0 * std::f64::consts::PI)).abs() < 1e-9);
}

/// The most relevant double Hopf point of the string tyre (Σ = 2, the realistic σ = 2a): the seed
/// places it in 0.2 < L < 0.5 and 1/(4π) < V < 3/(4π) (4.75); `boundary` finds one there. Also
/// checks that each double Hopf point's frequencies are f_k/ω_n = ω_k V/(2π) (sec. 4.5).
#[test]
fn boundary_finds_the_double_hopf_point_where_the_seed_places_it() {
    let b = run("boundary --model string --zeta 0.01 --V-min 0 --V-max 0.5 --L-min 0 --L-max 6")
        .unwrap();
    let pi = std::f64::consts::PI;
    let hh = b["double_hopf"].as_array().unwrap();
    let num = |p: &serde_json::Value, k: &str| p[k].as_f64().unwrap();
    assert!(
        hh.iter().any(|p| {
            (0.2..0.5).contains(&num(p, "L"))
                && (1.0 / (4.0 * pi)..3.0 / (4.0 * pi)).contains(&num(p, "V"))
        }),
        "{hh:?}"
    );
    for p in hh {
        let v = num(p, "V");
        for (f, w) in [("f1_over_omega_n", "omega1"), ("f2_over_omega_n", "omega2")] {
            assert!((num(p, f) - num(p, w) * v / (2.0 * pi)).abs() < 1e-9, "{p}");
        }
    }
}

/// The rigid wheel at Fig 3.8's point B (v = 3 m/s, l = 0.1 m), started at ψ = 1 rad, settles on
/// the stable orbit of f = 1/T = 3.40 Hz (sec. 3.4), to its printed digits.
#[test]
fn simulate_rigid_point_b_settles_at_the_seeds_3_40_hz() {
    let v = run(
        "simulate --model rigid --preset B3.8 --psi0 1.0 --psi-dot0 0 --t-end 20 --sample-hz 100",
    )
    .unwrap();
    assert_eq!(v["status"], "ok");
    let f = v["summary"]["frequency_hz"].as_f64().unwrap();
    assert!((f - 3.40).abs() <= 0.005, "{f}");
}

/// Point K (statically unstable): the simulation settles at the angle that "matches with the value
/// of the analytical formula (4.89), which is ψs = 0.718 [rad]" (sec. 4.9).
#[test]
fn simulate_tyre_preset_k_settles_at_psi_s() {
    let v = run("simulate --preset K --t-end 8 --sample-hz 50").unwrap();
    assert_eq!(v["status"], "ok");
    let psi = v["summary"]["psi_final_rad"].as_f64().unwrap();
    assert!((psi.abs() - 0.718).abs() < 1e-3, "{psi}");
}

/// The rig's measurement point M1 is "in the theoretically linearly stable domain", its paired
/// simulation point S1 in the unstable one (sec. 5.3.2, Tables 5.4–5.5): with the king pin's
/// damper b_t of the rig's steer model.
#[test]
fn rig_point_m1_is_linearly_stable_and_s1_unstable() {
    let v = run("roots --preset M1").unwrap();
    assert_eq!(v["model"], "steer");
    assert_eq!(v["unstable"], 0, "{v}");
    let s1 = run("roots --model steer --preset S1").unwrap();
    assert!(s1["unstable"].as_u64().unwrap() > 0, "{s1}");
}
