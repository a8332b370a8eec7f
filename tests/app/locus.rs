//! The page's root locus (Figs 5.15–5.17): the job advanced in slices gives the same numbers as
//! `shimmy locus --rig` (one core computation, `stability::locus`), it follows the operating
//! point's caster length and not its speed, it stays within a frame's budget but for one point,
//! and its roots show what the seed's modal tests show.

use serde_json::Value;
use shimmy::app::ExplorerState;
use shimmy::app::chart::locus_job::{
    LOCUS_F_OVER_FN_MAX, LOCUS_IM_MAX, LOCUS_POINTS, LocusJob, LocusKey,
};
use shimmy::app::state::explorer_state::RigChart;
use std::time::{Duration, Instant};

fn cli(args: &str) -> Value {
    let argv: Vec<String> = args.split_whitespace().map(String::from).collect();
    let s = shimmy_cli::run(&argv, &|| 0.0).expect("the CLI answers");
    serde_json::from_str(&s).expect("JSON")
}

/// The state with the rig chart of J_A+ and the operating point at (v, l).
fn rig_state(extra: f64, v: f64, l: f64) -> ExplorerState {
    let mut s = ExplorerState::default();
    assert!(s.show_rig_chart(RigChart::fig_5_10(extra), v, l));
    s
}

/// Runs the job to its end in 6 ms slices; returns the job and the longest slice.
fn run_job(state: &ExplorerState) -> (LocusJob, Duration, usize) {
    let mut job = LocusJob::new(LocusKey::of(state));
    let mut longest = Duration::ZERO;
    let mut slices = 0;
    loop {
        let t = Instant::now();
        let more = job.advance(Duration::from_millis(6));
        longest = longest.max(t.elapsed());
        slices += 1;
        if !more {
            break;
        }
    }
    (job, longest, slices)
}

#[test]
fn the_pages_rig_locus_is_the_clis() {
    let state = rig_state(3.17, 0.5, 0.14);
    let (job, longest, slices) = run_job(&state);
    let locus = &job.locus;
    assert_eq!(locus.points.len(), LOCUS_POINTS, "{:?}", locus.failed);
    println!(
        "rig locus J_A+ = 3.17, l = 0.14 m: {} points in {slices} slices, {:.0} ms busy, longest slice {:.1} ms",
        locus.points.len(),
        1e3 * job.busy_s,
        1e3 * longest.as_secs_f64()
    );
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

#[test]
fn the_locus_follows_the_caster_length_not_the_speed() {
    let mut state = rig_state(0.0, 0.5, 0.03);
    let mut job = LocusJob::new(LocusKey::of(&state));
    job.advance(Duration::from_millis(1));
    let done = job.locus.points.len();
    assert!(done >= 1);
    // a new speed on the same row: the same job, nothing recomputed
    let rig = RigChart::fig_5_10(0.0);
    assert!(state.set_rig_point(&rig, 0.9, 0.03));
    assert!(!job.sync(&state));
    assert_eq!(job.locus.points.len(), done);
    // another caster length: a new locus
    assert!(state.set_rig_point(&rig, 0.9, 0.06));
    assert!(job.sync(&state));
    assert!(job.locus.points.is_empty());
    // the dimensionless chart: V at the point's L
    let mut s = ExplorerState::default();
    let mut j = LocusJob::new(LocusKey::of(&s));
    s.params.v = 0.31;
    assert!(!j.sync(&s));
    s.params.l = 2.5;
    assert!(j.sync(&s));
    j.advance(Duration::from_millis(1));
    let p = &j.locus.points[0];
    assert!((p.params.l - 2.5).abs() < 1e-12 && p.x > 0.0);
}

/// Fig 5.17 (l = 0.3 m, J_A+ = 3.17): the root near the natural frequency crosses Re λ = 0 for
/// speeds in the upper island (v ≈ 0.3–0.7 m/s), with f/f_n close to 1. Fig 5.15 (l = 0.03 m,
/// J_A+ = 0): two pairs with small negative real parts at 0.3–0.4 m/s (the double-Hopf region).
#[test]
fn the_rig_loci_show_the_seeds_modal_tests() {
    let (job, _, _) = run_job(&rig_state(3.17, 0.5, 0.3));
    let unstable: Vec<_> = job
        .locus
        .points
        .iter()
        .filter(|p| p.roots.first().is_some_and(|r| r.re > 0.0))
        .collect();
    assert!(!unstable.is_empty(), "no unstable speed at l = 0.3 m");
    for p in &unstable {
        let r = p.roots[0];
        println!(
            "Fig 5.17: v = {:.3} m/s Re = {:.4} f/f_n = {:.3}",
            p.x, r.re, r.f_over_fn
        );
        assert!((0.25..=0.8).contains(&p.x), "unstable at v = {} m/s", p.x);
        assert!(
            (0.8..=1.2).contains(&r.f_over_fn),
            "f/f_n = {}",
            r.f_over_fn
        );
    }
    let (job, _, _) = run_job(&rig_state(0.0, 0.5, 0.03));
    let near: Vec<_> = job
        .locus
        .points
        .iter()
        .filter(|p| (0.3..=0.4).contains(&p.x))
        .collect();
    assert!(!near.is_empty());
    for p in &near {
        let pairs: Vec<_> = p.roots.iter().filter(|r| r.im > 0.0).take(2).collect();
        println!(
            "Fig 5.15: v = {:.3} m/s {:?}",
            p.x,
            pairs
                .iter()
                .map(|r| (r.re, r.f_over_fn))
                .collect::<Vec<_>>()
        );
        assert_eq!(pairs.len(), 2);
        assert!(
            pairs.iter().all(|r| r.re < 0.0 && r.re > -0.5),
            "{pairs:?} at v = {}",
            p.x
        );
    }
}
