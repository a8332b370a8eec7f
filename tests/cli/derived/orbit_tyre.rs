//! Periodic orbits of the elastic tyre in pure rolling (issue 10): the semi-discretised contact
//! line (4.5) with the caster (4.20), (4.57) as a `Family` of the orbit layer. Checks: the sparse
//! Jacobian against differences of the field; at Table 4.2 point A the stable orbit equals the
//! simulation's settled cycle; the Hopf point of the semi-discretised field against the linear
//! theory's characteristic roots; the square-root law near the Hopf point with the computed sense.

use crate::common::run;
use shimmy_core::continuation::NewtonSettings;
use shimmy_core::model::ModelKind;
use shimmy_core::model::presets::Presets;
use shimmy_core::orbit::chart_sense::{BranchOrbit, Scanned};
use shimmy_core::orbit::criticality::{criticality, sense_of};
use shimmy_core::orbit::field::{SparseJacobian, VectorField};
use shimmy_core::orbit::find_hopf_points;
use shimmy_core::orbit::hopf::small_orbit;
use shimmy_core::orbit::shooting::orbit_samples;
use shimmy_core::orbit::tyre::{TyreFamily, branch_settings, equilibrium, param};
use shimmy_core::orbit::{FlowSettings, solve_orbit};
use shimmy_core::sim::Status;
use shimmy_core::sim::trace::record;
use shimmy_core::sim::tyre::{TyreSim, TyreSimConfig};
use shimmy_core::stability::{Region, spectrum};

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

/// Point A of Table 4.2 (string, the simulation's defaults: mesh 100, ψ̇(0) = −2 rad/s) under each
/// of the four readings of the tails' transport speed ((a) rim, (b) the tail's own q, (c) the edge
/// value, the default, (d) straight; `TailTransport`): the simulation settles on a cycle (Fig 4.15
/// case A); shooting from one of its states finds a stable orbit with the same A_ψ and frequency to
/// 0.5 %.
#[test]
fn point_a_orbit_is_the_simulations_settled_cycle() {
    use shimmy_core::sim::tyre::TailTransport;
    for tails in [
        TailTransport::Rim,
        TailTransport::TailLocal,
        TailTransport::Edge,
        TailTransport::Straight,
    ] {
        point_a_orbit_matches_simulation(TyreSimConfig {
            tails,
            ..config("A")
        });
    }
}

fn point_a_orbit_matches_simulation(cfg: TyreSimConfig) {
    let tails = cfg.tails;
    let mut sim = TyreSim::new(cfg).unwrap();
    let (st, tr) = record(&mut sim, 24.0, 1);
    assert!(matches!(st, Status::Running), "{tails:?}: {st:?}");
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
    let samples = orbit_samples(&f, &o.x0, o.period_s, 8, &FlowSettings::default()).unwrap();
    let a_orb = samples.iter().fold(0.0f64, |m, (_, x)| m.max(x[0].abs()));
    let f_orb = 1.0 / o.period_s;
    eprintln!(
        "{tails:?}: A_psi {a_orb} vs {a_sim}, f {f_orb} vs {f_sim}, |mu| {}",
        o.floquet_max_abs()
    );
    assert!(o.stable(), "{tails:?}: {:?}", o.nontrivial_multipliers());
    assert!(
        (a_orb - a_sim).abs() < 0.005 * a_sim,
        "{tails:?}: A_ψ {a_orb} vs {a_sim}"
    );
    assert!(
        (f_orb - f_sim).abs() < 0.005 * f_sim,
        "{tails:?}: f {f_orb} vs {f_sim}"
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
    // the normal form's sense (l₁) agrees with the side of these small orbits, and with the
    // branch's check orbit at A_ψ ≈ 0.04 rad
    let c = criticality(&f, &eq, h, bs).unwrap();
    assert_eq!(c.sense, sense_of(d1, h.re_dlambda_dp));
    assert_eq!(c.agree(), Some(true), "{:?}", c.check);
    let check = c.check.as_ref().unwrap();
    eprintln!(
        "sense {:?} (l1 {}), check orbit A_ψ = {} at l = {}",
        c.sense, c.normal_form.l1, check.orbit.amplitude[0], check.orbit.params[1]
    );
    assert!((check.orbit.amplitude[0] - 0.04).abs() < 0.004);
}

/// `shimmy criticality` at point A's first Hopf point in l: the sense by the first Lyapunov
/// coefficient l₁ (the normal form) and by the side of the branch's small orbits (a second,
/// independent method) agree, supercritical, and l₁ is negative beyond its error estimate.
#[test]
fn cli_criticality_senses_by_l1_and_by_the_branch_agree() {
    let v = run(
        "criticality --model string --preset A --vary l --from 0.09 --to 0.12 --samples 6 --json",
    )
    .unwrap();
    let h = &v["hopf"].as_array().unwrap()[0];
    assert_eq!(h["sense"], "supercritical", "{h}");
    assert_eq!(h["branch_sense"], "supercritical", "{h}");
    assert_eq!(h["agree"], true, "{h}");
    assert!(
        h["l1"].as_f64().unwrap() < -h["l1_error"].as_f64().unwrap(),
        "{h}"
    );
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

/// The string chart of the sense tests: ζ = 0.01, Σ = 2.
fn string_chart_base() -> shimmy_core::model::ModelParams {
    shimmy_core::model::ModelParams {
        zeta: 0.01,
        sigma: 2.0,
        ..shimmy_core::model::ModelParams::new(ModelKind::String)
    }
}

/// The senses along a whole chart's Hopf boundaries (string, ζ = 0.01, Σ = 2, V ≤ 0.5, L ≤ 6, a
/// coarse mesh): each point's Hopf point of the semi-discretised field lies next to the linear
/// theory's boundary point (an independent computation: D(iω) = 0 of (4.50)–(4.51) against the
/// eigenvalues of the meshed field), and most points get a sense.
#[test]
fn chart_senses_follow_the_linear_boundaries_and_classify_them() {
    use shimmy_core::orbit::chart_sense::{ChartSenseSpec, chart_senses};
    let base = string_chart_base();
    let spec = ChartSenseSpec {
        mesh: 40,
        ..ChartSenseSpec::new(base, (0.01, 0.5), (0.0, 6.0), 8)
    };
    let pts = chart_senses(&spec).unwrap();
    assert_eq!(pts.len(), 8);
    let mut sensed = 0;
    for p in &pts {
        if let Some(h) = p.hopf_value {
            let linear = if p.scanned == Scanned::V { p.v } else { p.l };
            assert!(
                (h - linear).abs() < 0.02 * linear.abs().max(0.05),
                "{:?} = {h} of the mesh-40 field against {linear} of (4.50)",
                p.scanned
            );
        }
        if p.sense.is_some() {
            sensed += 1;
        }
    }
    assert!(sensed >= 6, "{pts:#?}");
}

/// A_ψ of a branch's orbits at `x` of the scanned coordinate, interpolated between the first two
/// orbits that bracket it (the branch's first crossing of x).
fn branch_amplitude_at(orbits: &[BranchOrbit], x: f64) -> Option<(f64, bool)> {
    orbits.windows(2).find_map(|w| {
        let (x0, a0, s0) = (w[0].value, w[0].amplitude_psi_rad, w[0].stable);
        let (x1, a1) = (w[1].value, w[1].amplitude_psi_rad);
        ((x0 - x) * (x1 - x) <= 0.0 && x0 != x1)
            .then(|| (a0 + (a1 - a0) * (x - x0) / (x1 - x0), s0))
    })
}

/// Largest |ψ| of a pure-rolling simulation over the last `tail_s` of `t_end_s`, and its status.
fn simulated_tail(cfg: TyreSimConfig, t_end_s: f64, tail_s: f64) -> (Status, f64) {
    let mut sim = TyreSim::new(TyreSimConfig {
        friction: None,
        ..cfg
    })
    .unwrap();
    let (st, tr) = record(&mut sim, t_end_s, 5);
    let from = tr
        .t_s
        .iter()
        .position(|&t| t >= t_end_s - tail_s)
        .unwrap_or(0);
    let tail = tr.psi_rad[from..]
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    (st, tail)
}

/// The sense of the rig's lower Hopf point at l = 0.3 m, J_A+ = 3.17 kg m² (Fig 5.23's setting, pure
/// rolling, mesh 40), checked by simulation on both sides: the branch says supercritical (small
/// stable cycles where the straight rolling is unstable); a simulation 1 % above the Hopf speed
/// settles (slowly: the kick's ψ doubles every ≈ 50 s) on a cycle of the branch's A_ψ there
/// (±5 %; measured 0.152 against 0.155 rad), 1 % below it decays.
#[test]
fn rig_lower_hopf_point_is_supercritical_and_the_simulation_agrees() {
    use shimmy_core::orbit::criticality::Sense;
    use shimmy_core::orbit::plane_sense::{PlaneSenseSpec, plane_sense_at, plane_sense_marks};
    use shimmy_core::stability::plane::DimensionalPlane;
    let plane = DimensionalPlane::rig(3.17);
    let spec = PlaneSenseSpec {
        mesh: 40,
        folds: true,
        ..PlaneSenseSpec::new(plane, (0.2, 0.9), (0.2999, 0.3001), 2)
    };
    let mut pts = plane_sense_marks(&spec).unwrap();
    // the two linear boundary points of the row (the seed's 0.44 and 0.75 m/s:
    // seed::orbits::rig_row_at_l_0_3_is_linearly_unstable_from_0_44_to_0_75)
    assert_eq!(pts.len(), 2, "{pts:?}");
    let p = &mut pts[0];
    plane_sense_at(&spec, p).unwrap();
    assert_eq!(p.sense, Some(Sense::Supercritical), "{p:?}");
    let v_h = p.hopf_value.unwrap();
    let b = p.branch.as_ref().unwrap();
    let (a_branch, stable) =
        branch_amplitude_at(&b.orbits, 1.01 * v_h).expect("the branch reaches 1.01 v_H");
    assert!(stable, "{b:?}");
    let cfg = |v: f64| TyreSimConfig {
        mesh: 40,
        psi_dot0_rad_per_s: -0.1,
        ..TyreSimConfig::new(plane.tyre_at(v, p.l).unwrap())
    };
    let (st, above) = simulated_tail(cfg(1.01 * v_h), 500.0, 10.0);
    eprintln!("v_H = {v_h}: branch A_psi {a_branch} at 1.01 v_H, simulation {above} ({st:?})");
    assert!(
        (above - a_branch).abs() < 0.05 * a_branch,
        "{above} vs {a_branch}"
    );
    let (_, start) = simulated_tail(cfg(0.99 * v_h), 5.0, 5.0);
    let (_, below) = simulated_tail(cfg(0.99 * v_h), 300.0, 5.0);
    eprintln!("1 % below: |psi| {start} in the first 2 s, {below} at the end");
    assert!(below < 0.2 * start, "{below} vs {start}");
}

/// A subcritical point of the string chart (ζ = 0.01, Σ = 2, Table 4.1's tyre, mesh 40; the
/// boundary point at L = 0.914, V ≈ 0.184 of (4.50)): on the linearly stable side (the exact
/// count of (4.50) is 0 there), between the Hopf point and the branch's end, the branch's cycles
/// are unstable, and a simulation started from a point of one scaled by 0.9 shrinks towards the
/// straight rolling while one scaled by 1.1 grows (or leaves the domain) over 40 s: the unstable
/// cycle separates the two, as a subcritical Hopf bifurcation has it.
#[test]
fn string_subcritical_point_separates_decay_from_growth_in_simulation() {
    use shimmy_core::model::TyreDimensional;
    use shimmy_core::orbit::chart_sense::{ChartSenseSpec, sense_at, sense_marks};
    use shimmy_core::orbit::criticality::Sense;
    let base = string_chart_base();
    let spec = ChartSenseSpec {
        mesh: 40,
        folds: true,
        ..ChartSenseSpec::new(base, (0.0, 10.0), (-3.0, 3.0), 16)
    };
    let mut pts = sense_marks(&spec).unwrap();
    let p = pts
        .iter_mut()
        .find(|p| p.scanned == Scanned::V && (p.l - 0.914).abs() < 0.01)
        .expect("the boundary point near L = 0.914");
    sense_at(&spec, p).unwrap();
    assert_eq!(p.sense, Some(Sense::Subcritical), "{p:?}");
    let v_h = p.hopf_value.unwrap();
    let b = p.branch.as_ref().unwrap();
    // the first orbit of the branch 0.5 % past both the meshed field's and (4.50)'s boundary
    // (they differ by 0.2 % at mesh 40): where, and how large
    let past = 1.005 * v_h.max(p.v);
    let o = b
        .orbits
        .iter()
        .find(|o| o.value > past)
        .expect("orbits past the boundary");
    let (v, a_u, stable) = (o.value, o.amplitude_psi_rad, o.stable);
    assert!(!stable && v > v_h, "{b:?}");
    let point = base.at(v, p.l);
    let t =
        TyreDimensional::from_params(&point, 0.0395, 62600.0, 4.0 * std::f64::consts::PI).unwrap();
    assert_eq!(
        t.to_params(ModelKind::String)
            .map(|q| shimmy_core::stability::chart::count_at(&q, q.v, q.l))
            .unwrap(),
        Some(0)
    );
    let cfg = TyreSimConfig {
        mesh: 40,
        ..TyreSimConfig::new(t)
    };
    // from the orbit's own state scaled by `k` (a point just inside or outside the cycle)
    let run = |k: f64| {
        let x: Vec<f64> = o.x0.iter().map(|x| k * x).collect();
        let mut sim = TyreSim::from_state(cfg, x[0], x[1], &x[2..]).unwrap();
        let (st, tr) = record(&mut sim, 40.0, 5);
        let from = tr.t_s.iter().position(|&t| t >= 37.0).unwrap_or(0);
        (
            st,
            tr.psi_rad[from..]
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs())),
        )
    };
    let (_, inside) = run(0.9);
    let (st, outside) = run(1.1);
    eprintln!(
        "V = {v}: unstable cycle A_psi {a_u}; from 0.9x: {inside}; from 1.1x: {outside} ({st:?})"
    );
    // both move away from the cycle (slowly: its multiplier is near 1; measured 0.77 and 1.45 a_u)
    assert!(inside < 0.85 * a_u, "inside: {inside} vs {a_u}");
    assert!(
        outside > 1.2 * a_u || !matches!(st, Status::Running | Status::Settled { .. }),
        "outside: {outside} vs {a_u} ({st:?})"
    );
}

/// Mesh convergence at point A (issue 10: branch points converged at 100/200/400 intervals): the
/// first Hopf point in l moves less from 200 to 400 intervals than from 100 to 200, and by less
/// than 0.1 %; the stable orbit's A_ψ and frequency agree at 100 and 200 intervals to 1e-4
/// (measured: 2.04034/2.04035 Hz, 0.69798/0.69800 rad; at 400 intervals, by `shimmy cycles
/// --mesh 400` in 114 s, 2.04035 Hz and 0.69803 rad: README).
#[test]
fn point_a_hopf_point_and_orbit_are_mesh_converged() {
    use shimmy_core::orbit::tyre_cycles::settled_cycle;
    let hopf = |mesh: usize| {
        let cfg = TyreSimConfig {
            mesh,
            ..config("A")
        };
        let f = TyreFamily::new(&cfg).unwrap();
        let hs = find_hopf_points(&f, &equilibrium(mesh), param::L, (0.01, 0.4), 40).unwrap();
        hs[0].value
    };
    let (h1, h2, h4) = (hopf(100), hopf(200), hopf(400));
    eprintln!("first Hopf l at mesh 100/200/400: {h1} {h2} {h4}");
    assert!((h4 - h2).abs() < (h2 - h1).abs(), "{h1} {h2} {h4}");
    assert!((h4 - h2).abs() < 1e-3 * h4, "{h2} {h4}");
    let orbit = |mesh: usize| {
        let cfg = TyreSimConfig {
            mesh,
            ..config("A")
        };
        settled_cycle(&cfg, 24.0)
            .unwrap()
            .expect("point A settles on a cycle")
    };
    let (o1, o2) = (orbit(100), orbit(200));
    let (f1, f2) = (1.0 / o1.orbit.period_s, 1.0 / o2.orbit.period_s);
    eprintln!(
        "orbit at mesh 100/200: {f1}/{f2} Hz, A_psi {}/{}",
        o1.amplitude_psi_rad, o2.amplitude_psi_rad
    );
    assert!((f1 - f2).abs() < 1e-4 * f2, "{f1} {f2}");
    assert!(
        (o1.amplitude_psi_rad - o2.amplitude_psi_rad).abs() < 1e-4 * o2.amplitude_psi_rad,
        "{o1:?} {o2:?}"
    );
}
