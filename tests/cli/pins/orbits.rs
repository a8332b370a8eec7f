//! Orbit commands' numbers that this program produced (the seed prints other digits or none).

use crate::common::run;

/// `shimmy cycles --model steer --preset rig --JA-plus 3.17 --l 0.3 --continue v` (issue 10, the
/// Fig 5.23 row in pure rolling, 30 points at mesh 20): the branch starts at the meshed field's
/// Hopf speed, pinned next to the linear row crossing 0.43685 m/s (0.2 % at this mesh; the seed
/// prints only "0.44", asserted in `seed::orbits`), with stable orbits (supercritical).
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

/// `shimmy cycles --model string --preset A`: one stable cycle, point A's, pinned at
/// A_ψ ≈ 0.698 rad and f ≈ 2.04 Hz (0.5 %; the seed prints neither: shooting against simulation
/// is `derived::orbit_tyre::point_a_orbit_is_the_simulations_settled_cycle`).
#[test]
fn cli_cycles_of_the_string_tyre_at_point_a() {
    let v = run("cycles --model string --preset A --json").unwrap();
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
}

/// `shimmy criticality` finds point A's first Hopf point in l at l ≈ 0.1068 m (a pin; the meshed
/// field against the characteristic function is `derived::orbit_tyre::hopf_points_lie_on_the_linear_boundary`,
/// the sense `derived::orbit_tyre::cli_criticality_senses_by_l1_and_by_the_branch_agree`).
#[test]
fn cli_criticality_first_hopf_point_of_point_a() {
    let v = run(
        "criticality --model string --preset A --vary l --from 0.09 --to 0.12 --samples 6 --json",
    )
    .unwrap();
    let h = &v["hopf"].as_array().unwrap()[0];
    assert!((h["value"].as_f64().unwrap() - 0.1068).abs() < 1e-3, "{h}");
}
