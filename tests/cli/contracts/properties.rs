//! Property tests over the whole parameter space of every model and command (issue 11): extreme,
//! out-of-range and non-finite values included. Each call must return (every loop it reaches is
//! bounded: the suite itself would not finish otherwise), give finite numbers or a typed one-line
//! error, and never panic; where the spectrum is listed, its unstable count must equal the
//! argument-principle count.
//!
//! Cases per property: `PROPTEST_CASES` (default below, a few thousand in all for CI). The long
//! run of the README: `PROPTEST_CASES=20000 cargo test --release -p shimmy-cli --test cli contracts::properties`.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use proptest::test_runner::Config;
use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::count::winding;
use shimmy_core::stability::{Region, char_fn, spectrum};

fn config(default_cases: u32) -> Config {
    config_from("PROPTEST_CASES", default_cases)
}

/// The orbit properties' cases: `PROPTEST_ORBIT_CASES` (not `PROPTEST_CASES`: the long run's
/// 20 000 cases of an orbit command would take hours).
fn orbit_config(default_cases: u32) -> Config {
    config_from("PROPTEST_ORBIT_CASES", default_cases)
}

fn config_from(var: &str, default_cases: u32) -> Config {
    let cases = std::env::var(var)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default_cases);
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

/// A value anywhere: ordinary, at the ends of the accepted ranges, far outside, or not finite.
fn any_value() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..10.0f64,
        2 => (-6.0..6.0f64).prop_map(|e| 10f64.powf(e)),
        1 => (-6.0..6.0f64).prop_map(|e| -(10f64.powf(e))),
        1 => prop::sample::select(vec![
            0.0, -0.0, 1e-300, -1e-300, 1e-200, 1e-170, 1e300, -1e300, 1e-4, 1e4, 1e-3, 1e5,
            1e3, -1e3, 100.0, -100.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MIN_POSITIVE,
        ]),
    ]
}

/// A value inside what the accepted ranges allow for most parameters (log-uniform near zero).
fn kind() -> impl Strategy<Value = ModelKind> {
    prop::sample::select(ModelKind::ALL.to_vec())
}

fn point(values: [f64; 8], kind: ModelKind) -> ModelParams {
    ModelParams {
        kind,
        v: values[0],
        l: values[1],
        zeta: values[2],
        sigma: values[3],
        k: values[4],
        b: values[5],
        kappa: values[6],
        chi: values[7],
    }
}

/// A parameter point inside the accepted ranges (log-uniform in magnitude).
fn in_range_point() -> impl Strategy<Value = ModelParams> {
    (
        kind(),
        -4.0..4.0f64,
        (-3.0..3.0f64, any::<bool>()),
        -4.0..3.0f64,
        -3.0..5.0f64,
        -4.0..4.0f64,
        -4.0..4.0f64,
        (-3.0..2.0f64, any::<bool>()),
        -3.0..4.0f64,
    )
        .prop_map(|(kind, v, (l, neg), z, s, k, b, (ka, kneg), chi)| {
            let sign = |n: bool| if n { -1.0 } else { 1.0 };
            point(
                [
                    10f64.powf(v),
                    sign(neg) * 10f64.powf(l),
                    10f64.powf(z),
                    10f64.powf(s),
                    10f64.powf(k),
                    10f64.powf(b),
                    sign(kneg) * 10f64.powf(ka),
                    10f64.powf(chi),
                ],
                kind,
            )
        })
}

proptest! {
    #![proptest_config(config(600))]

    /// Anything at all: the checks and the core answer (no panic, no hang), and a point the ranges
    /// accept has a finite characteristic function.
    #[test]
    fn any_point_is_refused_or_computed_in_bounded_work(
        kind in kind(),
        values in prop::array::uniform8(any_value()),
    ) {
        let p = point(values, kind);
        let accepted = p.check_ranges().is_ok();
        if accepted {
            prop_assert!(char_fn(&p).map(|d| d.is_finite()).unwrap_or(false));
        }
        // the core itself is bounded even for points the ranges refuse
        if let Ok(d) = char_fn(&p) {
            let _ = winding(&d);
        }
        if let Ok(s) = spectrum(&p, Region::default()) {
            prop_assert!(s.roots.iter().all(|r| r.re.is_finite() && r.im.is_finite()));
        }
    }

    /// Inside the accepted ranges: the spectrum is listed or a typed error says why, roots are
    /// finite, and the listed unstable roots are the argument principle's count.
    #[test]
    fn in_range_spectra_agree_with_the_argument_principle(p in in_range_point()) {
        prop_assume!(p.check_ranges().is_ok());
        // the rigid wheel's roots are the eigenvalues of a 3×3 matrix: search all of them
        let region = if p.kind == ModelKind::Rigid {
            Region { re_min: -1.0, im_max: f64::MAX }
        } else {
            Region::default()
        };
        match spectrum(&p, region) {
            Ok(s) => {
                prop_assert!(s.roots.iter().all(|r| r.re.is_finite() && r.im.is_finite()));
                // never an unstable root the argument principle does not count
                prop_assert!(s.unstable_from_roots <= s.unstable, "{:?}", p);
                // All of them listed: always for the rigid wheel; for the tyres where their
                // frequencies fit the region |Im λ| < 60 (they grow like 1/V, (4.53): at V = 7e-4
                // the brush's unstable pair lies near Im λ ≈ 1400, and `shimmy roots` reports the
                // gap as an error rather than a short list).
                if p.kind == ModelKind::Rigid || p.v >= 0.05 {
                    prop_assert_eq!(s.unstable, s.unstable_from_roots, "{:?}", p);
                }
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }
}

/// A command-line value: a number of any size, or something that is not one.
fn token() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => any_value().prop_map(|x| format!("{x:e}")),
        1 => prop::sample::select(vec![
            "nan".to_string(), "inf".into(), "-inf".into(), "abc".into(), "".into(), "1e999".into(),
            "--V".into(), "0x10".into(),
        ]),
    ]
}

fn run(argv: Vec<String>) -> Result<String, String> {
    shimmy_cli::run(&argv, &|| 0.0).map_err(|e| e.0)
}

/// The output is a non-empty JSON object (every command these properties run prints JSON by
/// default, and serde_json writes a non-finite f64 as null: a hand-written `NaN` or `inf` would not
/// parse); an error is one non-empty line.
fn check_output(r: &Result<String, String>) -> Result<(), TestCaseError> {
    match r {
        Ok(s) => {
            let v: serde_json::Value = serde_json::from_str(s)
                .map_err(|e| TestCaseError::fail(format!("not JSON: {e}: {s}")))?;
            prop_assert!(v.as_object().is_some_and(|o| !o.is_empty()), "{}", s);
        }
        Err(e) => prop_assert!(!e.is_empty() && !e.contains('\n'), "{}", e),
    }
    Ok(())
}

const FLAGS: [&str; 8] = ["V", "L", "zeta", "Sigma", "K", "B", "kappa", "chi"];

fn models() -> impl Strategy<Value = &'static str> {
    prop::sample::select(vec!["rigid", "brush", "string", "steer"])
}

proptest! {
    #![proptest_config(config(600))]

    /// `roots` with any subset of flags and any values.
    #[test]
    fn roots_answers_any_command_line(
        model in models(),
        values in prop::collection::vec((0..8usize, token()), 0..6),
        preset in prop::option::of(prop::sample::select(vec!["A", "K", "M1", "S3", "Q", "Z"])),
    ) {
        let mut argv = vec!["roots".to_string(), "--model".into(), model.into()];
        if let Some(p) = preset {
            argv.extend(["--preset".to_string(), p.to_string()]);
        }
        for (i, v) in values {
            argv.extend([format!("--{}", FLAGS[i]), v]);
        }
        let r = run(argv);
        check_output(&r)?;
    }

    /// `crossings` and a small `chart` along random rows and windows.
    #[test]
    fn crossings_and_chart_answer_any_window(
        model in models(),
        l in token(), z in token(), v0 in token(), v1 in token(), l1 in token(),
        n in 1..6usize,
    ) {
        let r = run(vec![
            "crossings".into(), "--model".into(), model.into(), "--L".into(), l.clone(),
            "--zeta".into(), z.clone(), "--V-min".into(), v0.clone(), "--V-max".into(), v1.clone(),
        ]);
        check_output(&r)?;
        let r = run(vec![
            "chart".into(), "--model".into(), model.into(), "--zeta".into(), z,
            "--V-min".into(), v0, "--V-max".into(), v1, "--L-min".into(), l, "--L-max".into(), l1,
            "--nV".into(), n.to_string(), "--nL".into(), n.to_string(),
        ]);
        check_output(&r)?;
    }
}

proptest! {
    #![proptest_config(config(200))]

    /// `boundary` and a short `simulate` of every model.
    #[test]
    fn boundary_and_simulate_answer_any_input(
        model in models(),
        z in token(), v1 in token(), l0 in token(),
        speed in token(), t_end in token(), kick in token(),
    ) {
        let r = run(vec![
            "boundary".into(), "--model".into(), model.into(), "--zeta".into(), z,
            "--V-min".into(), "0".into(), "--V-max".into(), v1, "--L-min".into(), l0,
            "--L-max".into(), "3".into(),
        ]);
        check_output(&r)?;
        // at most 0.2 s of simulated time: the property is the answer, not the motion
        let t = t_end.parse::<f64>().map_or(t_end.clone(), |x| {
            if x.is_finite() && x > 0.2 { "0.2".to_string() } else { t_end.clone() }
        });
        let r = run(vec![
            "simulate".into(), "--model".into(), model.into(), "--v".into(), speed,
            "--t-end".into(), t, "--psi-dot0".into(), kick, "--sample-hz".into(), "50".into(),
        ]);
        check_output(&r)?;
    }
}

/// Runs an orbit command: answered (JSON or one line). That it returns at all is the bound (no
/// wall-clock limit: the suite would not finish otherwise).
fn run_bounded(argv: Vec<String>) -> Result<(), TestCaseError> {
    check_output(&run(argv))
}

/// An orbit command's value: mostly inside `lo..hi` (log-uniform; most of the space [`token`]
/// covers is refused at once, and the orbit solvers would then never run), else any token.
fn near(lo: f64, hi: f64) -> impl Strategy<Value = String> {
    prop_oneof![
        4 => (lo.log10()..hi.log10()).prop_map(|e| format!("{}", 10f64.powf(e))),
        1 => token(),
    ]
}

/// The ends of a window in increasing order when both are numbers and `keep` is not 0 (reversed
/// ends are refused at once); as given otherwise.
fn ordered(a: String, b: String, keep: u8) -> (String, String) {
    match (a.parse::<f64>(), b.parse::<f64>()) {
        (Ok(x), Ok(y)) if keep > 0 && x > y => (b, a),
        _ => (a, b),
    }
}

/// `--name value` pairs of the flags that are `Some`.
fn flags(pairs: &[(&str, &Option<String>)]) -> Vec<String> {
    pairs
        .iter()
        .filter_map(|(k, v)| v.as_ref().map(|v| [format!("--{k}"), v.clone()]))
        .flatten()
        .collect()
}

proptest! {
    // orbit commands integrate and shoot: few cases (each call ≈ 0.01–1 s)
    #![proptest_config(orbit_config(24))]

    /// The rigid wheel's `cycles`, `hopf` and a coarse `folds` at any point and window.
    #[test]
    fn rigid_orbit_commands_answer_any_point(
        v in prop::option::of(near(0.05, 20.0)), l in prop::option::of(near(1e-3, 1.0)),
        bl in prop::option::of(near(1e-3, 2.0)), kl in prop::option::of(near(10.0, 1e3)),
        preset in any::<bool>(),
        dimless in (near(0.1, 50.0), near(0.1, 10.0), near(1e-3, 0.5)),
        window in (near(0.05, 8.0), near(0.05, 8.0), near(1e-3, 0.3), near(1e-3, 0.3), 0..4u8),
        columns in prop::sample::select(vec![1usize, 2, 2, 3, 3, 4]),
    ) {
        let point = flags(&[("v", &v), ("l", &l), ("bl", &bl), ("kl", &kl)]);
        let mut argv = vec!["cycles".to_string(), "--model".into(), "rigid".into()];
        if preset {
            argv.extend(["--preset".to_string(), "B3.8".into()]);
        }
        argv.extend(point.iter().cloned());
        run_bounded(argv)?;
        let mut argv = vec!["hopf".to_string()];
        argv.extend(point);
        run_bounded(argv)?;
        let (vv, ll, z) = dimless;
        run_bounded(vec![
            "hopf".into(), "--V".into(), vv, "--L".into(), ll, "--zeta".into(), z,
        ])?;
        let (v0, v1, l0, l1, keep) = window;
        let ((v0, v1), (l0, l1)) = (ordered(v0, v1, keep), ordered(l0, l1, keep));
        let mut argv = vec![
            "folds".to_string(), "--v-min".into(), v0, "--v-max".into(), v1,
            "--l-min".into(), l0, "--l-max".into(), l1, "--columns".into(), columns.to_string(),
        ];
        argv.extend(flags(&[("bl", &bl), ("kl", &kl)]));
        run_bounded(argv)?;
    }
}

proptest! {
    // a tyre orbit simulates 24 s and shoots: fewest cases, a coarse mesh
    #![proptest_config(orbit_config(16))]

    /// The tyre's `cycles` and `criticality` (string, steer) at any point, window and mesh.
    #[test]
    fn tyre_orbit_commands_answer_any_point(
        model in prop::sample::select(vec!["string", "steer"]),
        v in prop::option::of(near(0.05, 5.0)), l in prop::option::of(near(0.01, 0.5)),
        b in prop::option::of(near(1.0, 1e3)), kt in prop::option::of(near(0.1, 100.0)),
        mesh in prop::sample::select(vec!["8", "8", "12", "12", "3", "0", "100000", "x"]),
        preset in prop::option::of(prop::sample::select(vec!["A", "K", "M1", "Q", "Z"])),
        ends in (near(0.01, 0.4), near(0.01, 0.4), 0..4u8),
        samples in 1..4usize,
    ) {
        let mut point = flags(&[("v", &v), ("l", &l), ("b", &b), ("kt", &kt)]);
        point.extend(["--mesh".to_string(), mesh.to_string()]);
        if let Some(p) = preset {
            point.extend(["--preset".to_string(), p.to_string()]);
        }
        let mut argv = vec!["cycles".to_string(), "--model".into(), model.into()];
        argv.extend(point.iter().cloned());
        run_bounded(argv)?;
        let (from, to) = ordered(ends.0, ends.1, ends.2);
        let mut argv = vec![
            "criticality".to_string(), "--model".into(), model.into(), "--vary".into(), "l".into(),
            "--from".into(), from, "--to".into(), to, "--samples".into(), samples.to_string(),
        ];
        argv.extend(point);
        run_bounded(argv)?;
    }
}
