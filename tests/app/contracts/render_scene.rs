//! The tyre scene's geometry (`src/render/scene.rs`): the wheel trails the king pin, the camera keeps
//! the wheel, the contact line and its tails in view at any tilt and amplitude.

use shimmy::render::scene::*;

#[test]
fn the_wheel_trails_the_king_pin_and_turns_with_psi() {
    let mut s = TyreScene::default();
    let o = s.world_from_caster(0.0, 0.0);
    assert!((o[0] + s.caster_m).abs() < 1e-12 && o[1].abs() < 1e-12);
    s.psi_rad = 0.3;
    let o = s.world_from_caster(0.0, 0.0);
    assert!(
        (o[0] + s.caster_m * 0.3f64.cos()).abs() < 1e-12
            && (o[1] + s.caster_m * 0.3f64.sin()).abs() < 1e-12
    );
}

#[test]
fn the_tilted_view_stands_the_wheel_up_and_keeps_it_in_view() {
    let flat = TyreScene::default();
    let tilted = TyreScene {
        tilt_rad: 0.8,
        ..TyreScene::default()
    };
    // the standing disc rises above the footprint: the camera's window grows upwards
    let (bf, bt) = (flat.view_bounds(), tilted.view_bounds());
    assert!(bt[3] > bf[3] + 0.05, "{bt:?} vs {bf:?}");
    let vt = tilted.triangles(1.6);
    let disc = &vt[6..6 + 240];
    assert!(
        disc.iter()
            .all(|x| x.pos[0].abs() <= 1.0 && x.pos[1].abs() <= 1.0)
    );
}

/// Preset A's motion (ψ up to ≈ 0.7 rad, Fig 4.15) at every tilt, exaggerated 5×, in wide and
/// tall views: the wheel, the contact line, its tails and the king pin stay in the view, and
/// the camera stays still while ψ swings within the span.
#[test]
fn the_camera_keeps_the_wheel_in_view_at_any_tilt_and_amplitude() {
    let line: Vec<[f64; 2]> = (0..=20)
        .map(|i| {
            let x = -0.0395 + 0.079 * i as f64 / 20.0;
            [x, 0.004 * (1.0 + x / 0.0395)]
        })
        .collect();
    let inside = |x: &Vertex| x.pos[0].abs() <= 1.0 + 1e-5 && x.pos[1].abs() <= 1.0 + 1e-5;
    for tilt_deg in [0.0f64, 20.0, 45.0, 70.0] {
        for aspect in [0.6, 1.0, 2.5] {
            let mut first = None;
            for psi in [-0.7, -0.3, 0.0, 0.4, 0.7] {
                let s = TyreScene {
                    psi_rad: psi,
                    psi_span_rad: 0.7,
                    tilt_rad: tilt_deg.to_radians(),
                    exaggeration: 5.0,
                    contact_line_m: line.clone(),
                    sliding: vec![false; line.len()],
                    ..TyreScene::default()
                };
                let b = s.view_bounds();
                let f = *first.get_or_insert(b);
                assert_eq!(f, b, "the camera moved at ψ = {psi}");
                let v = s.triangles(aspect);
                // all but the ground line (the first 6 vertices), which runs off on purpose
                let out = v[6..].iter().filter(|x| !inside(x)).count();
                assert_eq!(out, 0, "tilt {tilt_deg}°, aspect {aspect}, ψ = {psi}");
            }
        }
    }
}

#[test]
fn every_vertex_lies_in_the_view() {
    let s = TyreScene {
        psi_rad: 0.6,
        ..TyreScene::default()
    };
    let v = s.triangles(1.6);
    assert!(v.len().is_multiple_of(3) && v.len() > 100);
    // the ground track extends beyond the view on purpose; the tyre body and the king pin are inside
    let inside = |x: &Vertex| x.pos[0].abs() <= 1.0 && x.pos[1].abs() <= 1.0;
    assert!(v[6..18].iter().all(inside), "tyre and rim");
    assert!(v[v.len() - 60..].iter().all(inside), "king pin");
}
