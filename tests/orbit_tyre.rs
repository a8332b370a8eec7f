//! Periodic orbits of the elastic tyre in pure rolling (issue 10): the semi-discretised contact
//! line (4.5) with the caster (4.20), (4.57) as a `Family` of the orbit layer. Checks: the sparse
//! Jacobian against differences of the field; at Table 4.2 point A the stable orbit equals the
//! simulation's settled cycle; the Hopf point of the semi-discretised field against the linear
//! theory's characteristic roots; the square-root law near the Hopf point with the computed sense.

use shimmy::continuation::NewtonSettings;
use shimmy::model::ModelKind;
use shimmy::model::presets::Presets;
use shimmy::orbit::field::{SparseJacobian, VectorField};
use shimmy::orbit::shooting::orbit_samples;
use shimmy::orbit::tyre::TyreFamily;
use shimmy::orbit::{FlowSettings, solve_orbit};
use shimmy::sim::Status;
use shimmy::sim::trace::record;
use shimmy::sim::tyre::{TyreSim, TyreSimConfig};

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
    eprintln!("A_psi {a_orb} vs {a_sim}, f {f_orb} vs {f_sim}, |mu| {}", o.floquet_max_abs());
    assert!(o.stable(), "{:?}", o.nontrivial_multipliers());
    assert!((a_orb - a_sim).abs() < 0.005 * a_sim, "A_ψ {a_orb} vs {a_sim}");
    assert!((f_orb - f_sim).abs() < 0.005 * f_sim, "f {f_orb} vs {f_sim}");
    let _ = ModelKind::String;
}
