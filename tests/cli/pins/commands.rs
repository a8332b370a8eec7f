//! The linear commands' results at points the seed does not print.

use crate::common::run;

/// The rig's chart of Table 5.4 with J_A+ = 0 (Fig 5.10a's configuration) on a coarse 8 × 4 grid:
/// at the window's fastest column the shortest caster (l = 0) is unstable and the longest
/// (l = 0.2 m) stable. A pin of this program's counts: the seed prints no such cell
/// (its Fig 5.9 shows the picture only).
#[test]
fn dimensional_rig_chart_stabilises_with_caster_length() {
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
