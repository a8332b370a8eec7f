//! Fig 4.5 and Fig 4.6's statement (sec. 4.5): "the greater the damping is the smaller the
//! unstable domains are" — along the brush's stack of (V, L) slices, ζ = 0 … 0.1, the unstable
//! part of the window shrinks slice by slice; and Fig 5.8: every J_A+ of the figure's rig
//! surfaces meets the boundary surfaces (its intersection curves, the thick lines, exist).

use shimmy_core::stability::surface::{SurfaceSpec, surfaces};

#[test]
fn damping_shrinks_the_brush_tyres_unstable_domains() {
    let s = surfaces(SurfaceSpec::fig_4_5()).expect("Fig 4.5");
    let unstable: Vec<usize> = s
        .counts
        .slices
        .iter()
        .map(|c| {
            c.unstable
                .iter()
                .flatten()
                .filter(|n| n.is_some_and(|n| n > 0))
                .count()
        })
        .collect();
    assert_eq!(unstable.len(), 41);
    for w in unstable.windows(2) {
        assert!(w[1] <= w[0], "{unstable:?}");
    }
    assert!(unstable[40] < unstable[0], "{unstable:?}");
    // every region's count is that of the unstable domains the seed shades: 0 (stable), 2, 4 …
    assert!(s.regions.iter().all(|r| r.unstable % 2 == 0));
    assert!(s.regions.iter().any(|r| r.unstable == 0));
}

#[test]
fn every_rig_surface_of_fig_5_8_meets_the_boundary_surfaces() {
    let s = surfaces(SurfaceSpec::fig_5_8(&[0.0, 0.25, 1.0, 3.0])).expect("Fig 5.8");
    assert_eq!(s.parameter_surfaces.len(), 4);
    for p in &s.parameter_surfaces {
        assert!(
            p.intersections.iter().map(Vec::len).sum::<usize>() > 20,
            "J_A+ = {}",
            p.extra_inertia_kgm2
        );
    }
}
