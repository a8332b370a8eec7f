//! Periodic orbits and Hopf points where the seed prints their numbers.

use crate::common::run;
use serde_json::Value;

/// Fig 3.8's point B (v = 3 m/s, l = 0.1 m): an unstable and a stable periodic motion (Fig 3.10),
/// the stable one of f = 1/T = 3.40 Hz (sec. 3.4), to the printed digits (±0.01 Hz). Also checks
/// the orbits' own consistency: T f = 1, "stable" iff the largest |Floquet multiplier| < 1, and
/// the stable orbit encloses the unstable one (larger A_ψ and A_q: the unstable cycle separates
/// the stable straight rolling from the stable shimmy).
#[test]
fn cycles_at_point_b_list_the_stable_3_40_hz_orbit_and_the_unstable_one() {
    let v = run("cycles --model rigid --preset B3.8 --json").unwrap();
    let c = v["cycles"].as_array().unwrap();
    assert_eq!(c.len(), 2, "{v}");
    for x in c {
        let (t, f) = (
            x["period_s"].as_f64().unwrap(),
            x["frequency_hz"].as_f64().unwrap(),
        );
        assert!((t * f - 1.0).abs() < 1e-9, "T f = 1: {x}");
        let mu = x["floquet_max_abs"].as_f64().unwrap();
        assert_eq!(x["stable"] == true, mu < 1.0, "stable iff |mu|max < 1: {x}");
    }
    let stable: Vec<&Value> = c.iter().filter(|x| x["stable"] == true).collect();
    assert_eq!(stable.len(), 1);
    let f = stable[0]["frequency_hz"].as_f64().unwrap();
    assert!((f - 3.40).abs() < 0.01, "f = {f} (seed 3.40 Hz)");
    let unstable = c.iter().find(|x| x["stable"] == false).unwrap();
    for key in ["amplitude_psi_rad", "amplitude_q_m"] {
        let (a_u, a_s) = (
            unstable[key].as_f64().unwrap(),
            stable[0][key].as_f64().unwrap(),
        );
        assert!(0.0 < a_u && a_u < a_s, "{key}: {a_u} (unstable) vs {a_s}");
    }
}

/// At V = 8, κ = 0.203, χ = 5.67 the sign of Δ (3.35) changes at ζ_cr = 0.117 and the estimate
/// (3.36) is ζ_cr^est = 0.132 (sec. 3.3, Fig 3.5): `hopf` reports both (to their printed digits)
/// and, at ζ = 0.05 < ζ_cr (Δ > 0), the subcritical sense.
#[test]
fn hopf_gives_delta_its_sense_and_the_critical_damping_of_fig_3_5() {
    let v = run("hopf --V 8 --L 3 --zeta 0.05 --kappa 0.203 --chi 5.67").unwrap();
    assert_eq!(v["sense"], "subcritical");
    assert!((v["zeta_cr"].as_f64().unwrap() - 0.117).abs() < 5e-4);
    assert!((v["zeta_cr_est"].as_f64().unwrap() - 0.132).abs() < 5e-4);
}

/// The rig at l = 0.3 m, J_A+ = 3.17 kg m² (Fig 5.23's setting): "the linearly unstable speed
/// range is predicted for ... 0.44 − 0.75 [m/s]" (sec. 5.3): the linear boundary's two points on
/// that row, to the printed digits (±0.01, and ±0.015 at the upper end read from the figure).
#[test]
fn rig_row_at_l_0_3_is_linearly_unstable_from_0_44_to_0_75() {
    use shimmy_core::orbit::plane_sense::{PlaneSenseSpec, plane_sense_marks};
    use shimmy_core::stability::plane::DimensionalPlane;
    let spec = PlaneSenseSpec {
        mesh: 40,
        ..PlaneSenseSpec::new(DimensionalPlane::rig(3.17), (0.2, 0.9), (0.2999, 0.3001), 2)
    };
    let pts = plane_sense_marks(&spec).unwrap();
    assert_eq!(pts.len(), 2, "{pts:?}");
    assert!(
        (pts[0].v - 0.44).abs() < 0.01 && (pts[1].v - 0.75).abs() < 0.015,
        "{pts:?}"
    );
}
