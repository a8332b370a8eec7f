//! `shimmy cycles`, `folds`, `hopf` and `criticality` in-process: the JSON contracts and bad
//! input answered at once with one line.

use crate::common::run;

/// `cycles --continue l` from point B: every point carries B3.8's fixed parameters and a real
/// orbit, and the folds are located.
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
    // the branches hold both stable and unstable orbits (the folds exchange them)
    let stabilities: Vec<bool> = b
        .iter()
        .flat_map(|x| x["points"].as_array().unwrap())
        .map(|p| p["stable"].as_bool().unwrap())
        .collect();
    assert!(
        stabilities.contains(&true) && stabilities.contains(&false),
        "{stabilities:?}"
    );
    // each fold refined by Newton next to the branch's estimate, inside the window
    let folds = v["folds"].as_array().unwrap();
    assert!(!folds.is_empty());
    for f in folds {
        assert_eq!(f["kind"], "fold", "{f}");
        let (e, r) = (
            f["estimate"].as_f64().unwrap(),
            f["refined"].as_f64().unwrap(),
        );
        assert!(
            (0.005..=0.3).contains(&r) && (r - e).abs() < 1e-3 * r,
            "{f}"
        );
    }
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

/// The tyre's orbit commands refuse what they cannot compute: the brush model, an odd mesh, a
/// continued parameter the tyre does not have.
#[test]
fn tyre_cycles_refuse_bad_input() {
    for (args, needle) in [
        ("cycles --model brush --preset A --json", "not Brush"),
        (
            "cycles --model string --preset A --mesh 7 --json",
            "must be even",
        ),
        (
            "cycles --model string --preset A --continue bl --from 0 --to 1 --json",
            "continues in v or l",
        ),
    ] {
        let e = run(args).expect_err(args);
        assert!(e.contains(needle) && !e.contains('\n'), "{args}: {e}");
    }
}
