//! The page's rig locus, advanced in slices, against `shimmy locus --rig` (the same core
//! computation in one go).

use crate::common::locus::*;
use shimmy::app::chart::locus_job::{LOCUS_F_OVER_FN_MAX, LOCUS_IM_MAX, LOCUS_POINTS};

#[test]
fn the_pages_rig_locus_is_the_clis() {
    let state = rig_state(3.17, 0.5, 0.14);
    let job = run_job(&state);
    let locus = &job.locus;
    assert_eq!(locus.points.len(), LOCUS_POINTS, "{:?}", locus.failed);
    let (from, to) = (locus.value_at(0), locus.value_at(LOCUS_POINTS - 1));
    // the CLI's full region (|Im λ| < 60) and many roots: the page searches only up to
    // f/f_n = LOCUS_F_OVER_FN_MAX and |Im λ| = LOCUS_IM_MAX, so its roots are the CLI's roots in
    // that band
    let d = cli(&format!(
        "locus --rig 3.17 --l 0.14 --from {from} --to {to} --n {LOCUS_POINTS} --roots 60"
    ));
    let rows = d["locus"].as_array().expect("rows");
    assert_eq!(rows.len(), locus.points.len());
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs());
    for (row, p) in rows.iter().zip(&locus.points) {
        let at = format!("v = {} m/s", p.x);
        assert!(
            close(row["v_m_per_s"].as_f64().unwrap_or(f64::NAN), p.x),
            "{at}"
        );
        assert_eq!(row["unstable"].as_u64(), Some(p.unstable as u64), "{at}");
        let cli_roots: Vec<(f64, f64, f64)> = row["roots"]
            .as_array()
            .expect("roots")
            .iter()
            .map(|r| {
                let f = |k: &str| r[k].as_f64().unwrap_or(f64::NAN);
                (f("re"), f("im"), f("f_over_fn"))
            })
            .collect();
        assert!(!p.roots.is_empty(), "{at}");
        for q in &p.roots {
            assert!(
                cli_roots
                    .iter()
                    .any(|c| close(c.0, q.re) && close(c.1, q.im) && close(c.2, q.f_over_fn)),
                "{at}: the page's root {q:?} is not the CLI's"
            );
        }
        // the rightmost root of the band is the same
        let top = cli_roots
            .iter()
            .find(|c| c.2 < 0.99 * LOCUS_F_OVER_FN_MAX && c.1 < 0.99 * LOCUS_IM_MAX)
            .expect("a root in the band");
        assert!(
            close(top.0, p.roots[0].re) && close(top.1, p.roots[0].im),
            "{at}: {top:?} vs {:?}",
            p.roots[0]
        );
    }
}
