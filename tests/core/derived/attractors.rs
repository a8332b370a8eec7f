//! Issue 18, items 3 and 4: the censuses list the attractors a simulation finds. The facts checked
//! come from simulations run here (the library's fixed-step simulators, independent of the
//! shooting's adaptive integrator), not from the census's own numbers:
//! (a) the rigid wheel at B3.8 with k_l = 200 N/m has a stable large shimmy (A_ψ ≈ 1.377 rad) that
//!     a simulation from ψ0 = 1.0 rad settles on, and the census lists it with the same A_ψ and
//!     period;
//! (b) the tyre of Table 4.2 point B (string, rim tails) at v = 0.376 m/s is bistable: the census
//!     lists a stable orbit (a simulation started on it stays on it) and an unstable one (a
//!     simulation started 5 % inside it decays, 5 % outside it grows to the stable one).

use shimmy_core::model::presets::Presets;
use shimmy_core::orbit::branches_job::BranchesJob;
use shimmy_core::orbit::rigid::param;
use shimmy_core::orbit::trolley::trolley;
use shimmy_core::orbit::tyre_census::census;
use shimmy_core::sim::rigid::RigidSim;
use shimmy_core::sim::signal::SettledMotion;
use shimmy_core::sim::trace::record;
use shimmy_core::sim::tyre::{ContactModel, TailTransport, TyreSim, TyreSimConfig};

/// (a) `shimmy cycles --model rigid --preset B3.8 --kl 200`: the census (the CLI's job, branches
/// in l over (0.001, 0.3) m and the simulated cycles) lists a stable orbit whose A_ψ and period
/// agree with the settled motion of a simulation from ψ0 = 1.0 rad to 1e-3.
#[test]
fn rigid_b38_kl200_census_lists_the_simulations_stable_shimmy() {
    let t = trolley(3.0, 0.1, 0.5, 200.0);
    // the simulation: RK4 at 1e-4 s for 40 s, the last 10 s measured
    let mut sim = RigidSim::new(t, [1.0, 0.0, 0.0], 1e-4).unwrap();
    let mut m = SettledMotion::new(30.0);
    let st = sim.run_until(40.0, |t, x| m.push(t, x[0]));
    assert_eq!(st, shimmy_core::sim::Status::Running, "{st:?}");
    let (a_sim, f_sim) = m.result().expect("the simulation oscillates");
    assert!(a_sim > 1.3, "a large shimmy: A_psi = {a_sim}");
    let p_sim = 1.0 / f_sim;

    let mut job = BranchesJob::new(t, param::L, 0.001, 0.3, 400).unwrap();
    while job.step() {}
    let cycles = job.cycles_here();
    for (_, r) in &cycles {
        eprintln!(
            "census: A_psi {:.6} rad, T {:.6} s, stable {}, |mu|max {:.4}",
            r.amplitude_psi_rad, r.period_s, r.stable, r.floquet_max_abs
        );
    }
    eprintln!("simulation: A_psi {a_sim:.6} rad, T {p_sim:.6} s");
    let c = cycles
        .iter()
        .map(|(_, r)| r)
        .find(|r| r.stable)
        .expect("a stable orbit in the census");
    assert!(
        (c.amplitude_psi_rad - a_sim).abs() < 1e-3 * a_sim,
        "A_psi {} vs the simulation's {a_sim}",
        c.amplitude_psi_rad
    );
    assert!(
        (c.period_s - p_sim).abs() < 1e-3 * p_sim,
        "T {} vs the simulation's {p_sim}",
        c.period_s
    );
    // and the unstable orbit of the Hopf branch is still there
    assert!(cycles.iter().any(|(_, r)| !r.stable));
}

/// Point B of Table 4.2, string model, tails at the rim speed, at v = `v`, `mesh` intervals.
fn tyre_b(v: f64, mesh: usize) -> TyreSimConfig {
    let mut t = Presets::get().tyre("B").expect("preset B").tyre;
    t.speed_m_per_s = v;
    TyreSimConfig {
        contact: ContactModel::String,
        tails: TailTransport::Rim,
        mesh,
        ..TyreSimConfig::new(t)
    }
}

/// max |ψ| over the last 3 s of a `t_s` run of `cfg` from the state `x` (ψ, ψ̇, q…).
fn settled_amplitude(cfg: TyreSimConfig, x: &[f64], t_s: f64) -> f64 {
    let mut sim = TyreSim::from_state(cfg, x[0], x[1], &x[2..]).unwrap();
    let (st, tr) = record(&mut sim, t_s, 5);
    assert!(
        !matches!(st, shimmy_core::sim::Status::Diverged { .. }),
        "{st:?}"
    );
    let from = tr.t_s.iter().position(|&t| t >= t_s - 3.0).unwrap_or(0);
    tr.psi_rad[from..]
        .iter()
        .fold(0.0f64, |m, p| m.max(p.abs()))
}

/// (b) `shimmy cycles --model string --preset B --v 0.376 --tails rim`, at mesh 40 (the branch
/// of `--continue v` holds the same two orbits there as at mesh 100: A_ψ ≈ 0.51 unstable and
/// 0.67 stable): the census lists both; a simulation started on the stable one stays at its A_ψ;
/// started on the unstable one scaled by 0.95 it decays, by 1.05 it grows to the stable one.
#[test]
fn tyre_b_bistable_census_lists_the_stable_and_the_unstable_orbit() {
    let cfg = tyre_b(0.376, 40);
    let c = census(&cfg, 24.0).unwrap();
    for o in &c.cycles {
        eprintln!(
            "census: A_psi {:.5} rad, {:.5} Hz, stable {}, |mu|max {:.4}, {:?}",
            o.amplitude_psi_rad,
            1.0 / o.orbit.period_s,
            o.orbit.stable(),
            o.orbit.floquet_max_abs(),
            o.found
        );
    }
    eprintln!("notes: {:?}", c.notes);
    assert!(c.cycles.len() >= 2, "{:?}", c.cycles.len());
    let stable = c
        .cycles
        .iter()
        .find(|o| o.orbit.stable())
        .expect("a stable orbit");
    let unstable = c
        .cycles
        .iter()
        .find(|o| !o.orbit.stable() && o.amplitude_psi_rad > 0.05)
        .expect("an unstable orbit");
    assert!(unstable.amplitude_psi_rad < stable.amplitude_psi_rad);

    // the stable orbit is the simulation's attractor: started on it, the run stays at its A_psi
    let a_s = stable.amplitude_psi_rad;
    let on = settled_amplitude(cfg, &stable.orbit.x0, 30.0);
    eprintln!("from the stable orbit: A_psi {on} (census {a_s})");
    assert!((on - a_s).abs() < 1e-3 * a_s, "{on} vs {a_s}");

    // the unstable orbit separates decay from growth
    let a_u = unstable.amplitude_psi_rad;
    let scaled = |k: f64| -> Vec<f64> { unstable.orbit.x0.iter().map(|x| k * x).collect() };
    let inside = settled_amplitude(cfg, &scaled(0.95), 60.0);
    let outside = settled_amplitude(cfg, &scaled(1.05), 60.0);
    eprintln!("unstable A_psi {a_u}: from 0.95x {inside}, from 1.05x {outside}");
    // (slowly: the unstable multiplier is ≈ 1.06; measured 0.79 a_u after 60 s inside, and the
    // stable orbit's A_psi to 1e-5 outside)
    assert!(inside < 0.85 * a_u, "inside: {inside} vs {a_u}");
    assert!(
        (outside - a_s).abs() < 1e-3 * a_s,
        "outside: {outside} vs {a_s}"
    );
}
