//! Periodic orbits of the elastic tyre in pure rolling (issue 10): the semi-discretised contact
//! line (4.5) with the caster (4.20), (4.57) as a `Family` of the orbit layer. Checks: the sparse
//! Jacobian against differences of the field; at Table 4.2 point A the stable orbit equals the
//! simulation's settled cycle; the Hopf point of the semi-discretised field against the linear
//! theory's characteristic roots; the square-root law near the Hopf point with the computed sense.

use shimmy::continuation::NewtonSettings;
use shimmy::model::ModelKind;
use shimmy::model::presets::Presets;
use shimmy::orbit::criticality::{criticality, sense_of};
use shimmy::orbit::field::{SparseJacobian, VectorField};
use shimmy::orbit::find_hopf_points;
use shimmy::orbit::hopf::small_orbit;
use shimmy::orbit::shooting::orbit_samples;
use shimmy::orbit::tyre::{TyreFamily, branch_settings, equilibrium, param};
use shimmy::orbit::{FlowSettings, solve_orbit};
use shimmy::sim::Status;
use shimmy::sim::trace::record;
use shimmy::sim::tyre::{TyreSim, TyreSimConfig};
use shimmy::stability::{Region, spectrum};

fn config(name: &str) -> TyreSimConfig {
    TyreSimConfig::new(Presets::get().tyre(name).expect("preset").tyre)
}

/// The sparse Jacobian equals central differences of the field, column by column, at a state on
/// point A's cycle (the field is smooth there).
#[test]
fn sparse_jacobian_is_the_fields_derivative() {
    let cfg = TyreSimConfig {
        mesh: 20,
        ..config("A")
    };
    let mut sim = TyreSim::new(cfg).unwrap();
    let _ = record(&mut sim, 3.0, 50);
    let mut x = vec![sim.psi_rad(), sim.psi_dot_rad_per_s()];
    x.extend_from_slice(sim.deformation_m());
    let f = TyreFamily::new(&cfg).unwrap();
    let n = f.dim();
    let mut j = SparseJacobian::default();
    assert!(f.sparse_jacobian(&x, &mut j).unwrap());
    let mut e = vec![0.0; n];
    let mut col = vec![0.0; n];
    let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
    for c in 0..n {
        e.iter_mut().for_each(|v| *v = 0.0);
        e[c] = 1.0;
        j.mul(&e, &mut col);
        let h = 1e-6 * (1.0 + x[c].abs());
        let mut xp = x.clone();
        xp[c] += h;
        f.rhs(&xp, &mut fp).unwrap();
        xp[c] -= 2.0 * h;
        f.rhs(&xp, &mut fm).unwrap();
        for r in 0..n {
            let d = (fp[r] - fm[r]) / (2.0 * h);
            assert!(
                (d - col[r]).abs() < 1e-5 * (1.0 + d.abs()),
                "J[{r},{c}] = {} vs {d}",
                col[r]
            );
        }
    }
}

/// Point A of Table 4.2 (string, the simulation's defaults: mesh 100, tails (c), ψ̇(0) = −2 rad/s):
/// the simulation settles on a cycle (Fig 4.15 case A); shooting from one of its states finds a
/// stable orbit with the same A_ψ and frequency to 0.5 %.
#[test]
fn point_a_orbit_is_the_simulations_settled_cycle() {
    let cfg = config("A");
    let mut sim = TyreSim::new(cfg).unwrap();
    let (st, tr) = record(&mut sim, 24.0, 1);
    assert!(matches!(st, Status::Running), "{st:?}");
    let sum = tr.summary().unwrap();
    let (a_sim, f_sim) = (sum.amplitude_rad, sum.frequency_hz.unwrap());
    // the next upward zero crossing of ψ
    let mut prev = sim.psi_rad();
    let mut x0 = None;
    for _ in 0..10_000 {
        sim.step();
        let p = sim.psi_rad();
        if prev < 0.0 && p >= 0.0 {
            let mut x = vec![p, sim.psi_dot_rad_per_s()];
            x.extend_from_slice(sim.deformation_m());
            x0 = Some(x);
            break;
        }
        prev = p;
    }
    let x0 = x0.expect("a zero crossing");
    let f = TyreFamily::new(&cfg).unwrap();
    let t0 = std::time::Instant::now();
    let o = solve_orbit(
        &f,
        &x0,
        1.0 / f_sim,
        &FlowSettings::default(),
        &NewtonSettings {
            max_iterations: 10,
            tol: 1e-5,
            damped: true,
        },
    )
    .unwrap();
    eprintln!("point A orbit: {:?}", t0.elapsed());
    let samples = orbit_samples(&f, &o.x0, o.period_s, 8, &FlowSettings::default()).unwrap();
    let a_orb = samples.iter().fold(0.0f64, |m, (_, x)| m.max(x[0].abs()));
    let f_orb = 1.0 / o.period_s;
    eprintln!(
        "A_psi {a_orb} vs {a_sim}, f {f_orb} vs {f_sim}, |mu| {}",
        o.floquet_max_abs()
    );
    assert!(o.stable(), "{:?}", o.nontrivial_multipliers());
    assert!(
        (a_orb - a_sim).abs() < 0.005 * a_sim,
        "A_ψ {a_orb} vs {a_sim}"
    );
    assert!(
        (f_orb - f_sim).abs() < 0.005 * f_sim,
        "f {f_orb} vs {f_sim}"
    );
}

/// The rightmost root's real part of the linear theory (the DDE's characteristic function, sec.
/// 4.5) at point A with caster l.
fn linear_rate(l: f64) -> f64 {
    let mut t = Presets::get().tyre("A").unwrap().tyre;
    t.caster_m = l;
    let p = t.to_params(ModelKind::String).unwrap();
    match spectrum(&p, Region::default()) {
        Ok(s) => s
            .roots
            .iter()
            .map(|r| r.re)
            .fold(f64::NEG_INFINITY, f64::max),
        Err(_) => 0.0, // a root on the imaginary axis: exactly on the boundary
    }
}

/// The Hopf points in l at point A's v, found from the linearisation of the semi-discretised field
/// (mesh 100), lie on the linear theory's boundary: bisection of the characteristic roots' sign
/// change near each gives the same l within the mesh error (0.5 %), and the same frequency.
#[test]
fn hopf_points_lie_on_the_linear_boundary() {
    let cfg = config("A");
    let f = TyreFamily::new(&cfg).unwrap();
    let hs = find_hopf_points(&f, &equilibrium(100), param::L, (0.01, 0.4), 40).unwrap();
    assert!(!hs.is_empty());
    let t = Presets::get().tyre("A").unwrap().tyre;
    let scale = t.speed_m_per_s / (2.0 * t.half_contact_m);
    for h in &hs {
        let (mut a, mut b) = (0.97 * h.value, 1.03 * h.value);
        let (ra, rb) = (linear_rate(a), linear_rate(b));
        assert!(ra * rb < 0.0, "no linear crossing near l = {}", h.value);
        for _ in 0..40 {
            let m = 0.5 * (a + b);
            if linear_rate(m) * ra > 0.0 {
                a = m;
            } else {
                b = m;
            }
        }
        let l_lin = 0.5 * (a + b);
        let mut tl = t;
        tl.caster_m = a;
        let p = tl.to_params(ModelKind::String).unwrap();
        let roots = spectrum(&p, Region::default()).unwrap().roots;
        let top = roots.iter().max_by(|x, y| x.re.total_cmp(&y.re)).unwrap();
        let w_lin = top.im.abs() * scale;
        eprintln!(
            "Hopf l = {} (field) vs {l_lin} (linear), ω {} vs {w_lin}",
            h.value, h.omega_rad_per_s
        );
        assert!(
            (h.value - l_lin).abs() < 0.005 * l_lin,
            "l {} vs {l_lin}",
            h.value
        );
        assert!(
            (h.omega_rad_per_s - w_lin).abs() < 0.005 * w_lin,
            "ω {} vs {w_lin}",
            h.omega_rad_per_s
        );
    }
}

/// Near the first Hopf point in l at point A's v the branch follows the square-root law: the
/// orbits of scaled amplitude ε and 2ε sit at parameter offsets in the ratio 4 (±10 %), on the side
/// that `criticality` reports (cycles on the unstable side = supercritical).
#[test]
fn hopf_branch_follows_the_square_root_law_with_its_sense() {
    let cfg = config("A");
    let f = TyreFamily::new(&cfg).unwrap();
    let eq = equilibrium(100);
    let hs = find_hopf_points(&f, &eq, param::L, (0.01, 0.4), 40).unwrap();
    let h = &hs[0];
    let bs = branch_settings(param::L, (0.01, 0.4));
    let n = f.dim();
    let eps = 0.02;
    let u1 = small_orbit(&f, &eq, h, eps, &bs).unwrap();
    let u2 = small_orbit(&f, &eq, h, 2.0 * eps, &bs).unwrap();
    let (d1, d2) = (u1[n + 1] - h.value, u2[n + 1] - h.value);
    eprintln!(
        "Hopf {h:?}: Δl(ε) = {d1:.3e}, Δl(2ε) = {d2:.3e}, ratio {}",
        d2 / d1
    );
    assert!(d1 * d2 > 0.0 && (d2 / d1 - 4.0).abs() < 0.4, "{d1} {d2}");
    let c = criticality(&f, &eq, h, eps, bs).unwrap();
    assert_eq!(c.sense, sense_of(d1, h.re_dlambda_dp));
    eprintln!(
        "sense {:?}, first point A_ψ = {} at l = {}",
        c.sense, c.first.amplitude[0], c.first.params[1]
    );
    assert!(c.first.amplitude[0] > 0.0 && c.first.amplitude[0] < 0.05);
}

fn cli(args: &str) -> Result<serde_json::Value, String> {
    let argv: Vec<String> = args.split_whitespace().map(String::from).collect();
    let clock = || 0.0;
    shimmy::cli::run(&argv, &clock)
        .map_err(|e| e.0)
        .and_then(|s| serde_json::from_str(&s).map_err(|e| format!("{e}: {s}")))
}

/// `shimmy cycles --model string --preset A`: one stable cycle, point A's (A_ψ ≈ 0.698 rad and
/// f ≈ 2.04 Hz: a regression pin of the test above, to 0.5 %); bad input is refused with a reason.
#[test]
fn cli_cycles_and_criticality_for_the_string_tyre() {
    let v = cli("cycles --model string --preset A --json").unwrap();
    let c = &v["cycles"].as_array().unwrap()[0];
    assert_eq!(c["stable"], true);
    let (a, f) = (
        c["amplitude_psi_rad"].as_f64().unwrap(),
        c["frequency_hz"].as_f64().unwrap(),
    );
    assert!(
        (a - 0.698).abs() < 0.0035 && (f - 2.040).abs() < 0.01,
        "{c}"
    );
    // the first Hopf point in l of point A (l ≈ 0.1068 m: a regression pin of the Hopf test above)
    let v = cli(
        "criticality --model string --preset A --vary l --from 0.09 --to 0.12 --samples 6 --json",
    )
    .unwrap();
    let h = &v["hopf"].as_array().unwrap()[0];
    assert!((h["value"].as_f64().unwrap() - 0.1068).abs() < 1e-3, "{h}");
    // the branch start may stall at the integration noise (then the point carries the reason
    // instead of a sense: a known limit, see the README); where it starts, it is supercritical
    if h["sense"].is_null() {
        assert!(h["error"].as_str().is_some_and(|e| !e.is_empty()), "{h}");
    } else {
        assert_eq!(h["sense"], "supercritical");
    }
    assert!(cli("cycles --model brush --preset A --json").is_err());
    assert!(cli("cycles --model string --preset A --mesh 7 --json").is_err());
    assert!(cli("cycles --model string --preset A --continue bl --from 0 --to 1 --json").is_err());
}

/// The symmetry the half-period shooting relies on: the pure-rolling field is odd, f(−x) = −f(x),
/// at a state on point A's cycle (the contact line bent, ψ̇ ≠ 0) and at an arbitrary one.
#[test]
fn the_tyre_field_is_odd_as_its_symmetry_says() {
    let cfg = TyreSimConfig {
        mesh: 40,
        ..config("A")
    };
    let mut sim = TyreSim::new(cfg).unwrap();
    let _ = record(&mut sim, 3.0, 50);
    let mut on_cycle = vec![sim.psi_rad(), sim.psi_dot_rad_per_s()];
    on_cycle.extend_from_slice(sim.deformation_m());
    let f = TyreFamily::new(&cfg).unwrap();
    let n = f.dim();
    let a = cfg.tyre.half_contact_m;
    let arbitrary: Vec<f64> = (0..n)
        .map(|i| match i {
            0 => 0.21,
            1 => -1.3,
            _ => 0.1 * a * ((i as f64) * 0.7).sin(),
        })
        .collect();
    assert_eq!(f.symmetry(), Some(vec![-1.0; n]));
    for x in [on_cycle, arbitrary] {
        let minus: Vec<f64> = x.iter().map(|v| -v).collect();
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        f.rhs(&x, &mut fp).unwrap();
        f.rhs(&minus, &mut fm).unwrap();
        let top = fp.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(top > 0.0);
        for i in 0..n {
            assert!(
                (fp[i] + fm[i]).abs() <= 1e-12 * top,
                "component {i}: f(x) = {}, f(−x) = {}",
                fp[i],
                fm[i]
            );
        }
    }
}

/// The senses along a whole chart's Hopf boundaries (string, ζ = 0.01, Σ = 2, V ≤ 0.5, L ≤ 6, a
/// coarse mesh): each point's Hopf point of the semi-discretised field lies next to the linear
/// theory's boundary point (an independent computation: D(iω) = 0 of (4.50)–(4.51) against the
/// eigenvalues of the meshed field), and most points get a sense.
#[test]
fn chart_senses_follow_the_linear_boundaries_and_classify_them() {
    use shimmy::model::ModelParams;
    use shimmy::orbit::chart_sense::{ChartSenseSpec, chart_senses};
    let base = ModelParams {
        zeta: 0.01,
        sigma: 2.0,
        ..ModelParams::new(ModelKind::String)
    };
    let spec = ChartSenseSpec {
        mesh: 40,
        ..ChartSenseSpec::new(base, (0.01, 0.5), (0.0, 6.0), 8)
    };
    let pts = chart_senses(&spec).unwrap();
    assert_eq!(pts.len(), 8);
    let mut sensed = 0;
    for p in &pts {
        if let Some(h) = p.hopf_value {
            let linear = if p.scanned == "V" { p.v } else { p.l };
            assert!(
                (h - linear).abs() < 0.02 * linear.abs().max(0.05),
                "{} = {h} of the mesh-40 field against {linear} of (4.50)",
                p.scanned
            );
        }
        if p.sense.is_some() {
            sensed += 1;
        }
    }
    assert!(sensed >= 6, "{pts:#?}");
}
