//! The boundary surfaces' 3-D scene (`src/render/surface_scene.rs`): the box fits the view at any
//! turn, triangles come back to front, lines have their width on screen.

use shimmy::render::surface_scene::*;

fn square(p: f64, color: [f32; 4]) -> SceneSurface {
    SceneSurface {
        vertices: vec![[0.0, 0.0, p], [1.0, 0.0, p], [1.0, 1.0, p], [0.0, 1.0, p]],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        shade: Vec::new(),
        color,
    }
}

fn scene(surfaces: Vec<SceneSurface>) -> SurfaceScene {
    SurfaceScene {
        surfaces,
        curves: Vec::new(),
        window: [(0.0, 1.0), (0.0, 1.0), (0.0, 1.0)],
        slice: None,
        point: None,
    }
}

/// Seen from above (pitch > 0) the lower of two squares is farther: it is drawn first; seen from
/// below, last. (The painter's algorithm is what makes the translucent surfaces blend right.)
#[test]
fn triangles_come_back_to_front() {
    let (low, high) = ([1.0, 0.0, 0.0, 0.5], [0.0, 0.0, 1.0, 0.5]);
    let s = scene(vec![square(0.9, high), square(0.1, low)]);
    for (pitch, first_is_low) in [(0.6, true), (-0.6, false)] {
        let cam = SurfaceCamera {
            pitch_rad: pitch,
            ..SurfaceCamera::default()
        };
        let v = Projection::new(&s, cam, [400.0, 300.0]).triangles();
        // the colour's hue survives the lighting: red low, blue high
        let red_first = v[0].color[0] > v[0].color[2];
        assert_eq!(
            red_first, first_is_low,
            "pitch {pitch}: first vertex {:?}",
            v[0].color
        );
        assert!(
            v[..12].iter().all(|x| x.color[3] == 0.5),
            "the four triangles come first"
        );
    }
}

/// The box's corners stay inside the view rect at every turn and aspect (zoom 1).
#[test]
fn the_box_fits_the_view_at_any_turn() {
    let s = scene(Vec::new());
    for yaw in 0..24 {
        for pitch in [-1.5, -0.7, 0.0, 0.5, 1.5] {
            let cam = SurfaceCamera {
                yaw_rad: f64::from(yaw) * 0.2618,
                pitch_rad: pitch,
                zoom: 1.0,
            };
            for size in [[400.0, 300.0], [300.0, 500.0], [900.0, 200.0]] {
                let p = Projection::new(&s, cam, size);
                for i in 0..8 {
                    let c = [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64];
                    let (n, _) = p.ndc(c);
                    assert!(
                        n[0].abs() <= 1.0 && n[1].abs() <= 1.0,
                        "{c:?} at {cam:?}, {size:?}: {n:?}"
                    );
                }
            }
        }
    }
}

/// A curve is drawn as quads `width` points wide on screen, over the surfaces (after them).
#[test]
fn curves_are_drawn_last_with_their_width() {
    let mut s = scene(vec![square(0.5, [0.5, 0.5, 0.5, 0.5])]);
    s.curves.push(SceneCurve {
        points: vec![[0.0, 0.5, 0.5], [1.0, 0.5, 0.5]],
        color: [0.0, 0.0, 0.0, 1.0],
        width: 4.0,
    });
    let cam = SurfaceCamera {
        yaw_rad: 0.0,
        pitch_rad: 1.2,
        zoom: 1.0,
    };
    let size = [400.0f32, 400.0];
    let v = Projection::new(&s, cam, size).triangles();
    let quad = &v[v.len() - 6..];
    assert!(quad.iter().all(|x| x.color == [0.0, 0.0, 0.0, 1.0]));
    // unturned (yaw 0) the V axis runs across the screen: the quad is 4 points tall
    let ys: Vec<f32> = quad.iter().map(|x| x.pos[1]).collect();
    let h =
        ys.iter().cloned().fold(f32::MIN, f32::max) - ys.iter().cloned().fold(f32::MAX, f32::min);
    let points = h / (2.0 / size[1]);
    assert!((points - 4.0).abs() < 0.05, "{points} points");
}

/// The colour map runs from dark blue to yellow and clamps outside [0, 1].
#[test]
fn the_shade_map_clamps() {
    assert_eq!(shade_color(-1.0), shade_color(0.0));
    assert_eq!(shade_color(2.0), shade_color(1.0));
    assert_eq!(shade_color(f64::NAN), shade_color(0.0));
    let (lo, hi) = (shade_color(0.0), shade_color(1.0));
    assert!(lo[2] > lo[0] && hi[0] > hi[2]);
}
