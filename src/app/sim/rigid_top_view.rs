//! The rigid wheel's live view (issue 23): the caster and wheel seen from above in the frame towed
//! with the king pin's mean path — the king pin displaced by q, the caster turned by ψ, the wheel
//! at the arm's end — with the contact point's track on the ground behind it (it does not slip
//! sideways, (3.19)). The tyre's contact-line view means nothing for a single contact point.

use crate::app::sim::rigid_live::RigidLive;
use egui::{Color32, Pos2, Stroke};

/// Exaggeration of the lateral motion (q and the track's lateral coordinate) in the drawing.
pub const LATERAL_EXAGGERATION: f32 = 1.0;

/// Draws the view into `size`; its rect.
pub fn rigid_top_view_ui(
    ui: &mut egui::Ui,
    r: &RigidLive,
    track_m: &[[f64; 2]],
    size: egui::Vec2,
) -> egui::Rect {
    let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
    let p = ui.painter_at(rect);
    p.rect_filled(rect, 4.0, Color32::from_rgb(24, 28, 34));
    let l = r.caster_m.abs().max(1e-3);
    // the scene: from 4 l behind the king pin to 0.6 l ahead, the arm's length l across
    let (x0, x1) = (-4.0 * l, 0.6 * l);
    let scale = (rect.width() as f64 / (x1 - x0)).min(rect.height() as f64 / (1.6 * l));
    let centre = rect.center();
    let to_screen = |x: f64, y: f64| -> Pos2 {
        let sx = rect.right() as f64 - (x1 - x) * scale;
        // y (lateral, to the left of the direction of travel) upwards on the screen
        Pos2::new(
            sx as f32,
            centre.y - (y * scale) as f32 * LATERAL_EXAGGERATION,
        )
    };
    // the king pin's mean path and the ground's grid, moving with the towing speed
    let grid = Stroke::new(1.0, Color32::from_rgb(60, 66, 76));
    p.line_segment([to_screen(x0, 0.0), to_screen(x1, 0.0)], grid);
    let spacing = 0.5 * l;
    let shift = (r.speed_m_per_s * r.t_s()).rem_euclid(spacing);
    let mut x = x1 - shift;
    while x > x0 {
        p.line_segment([to_screen(x, -0.7 * l), to_screen(x, 0.7 * l)], grid);
        x -= spacing;
    }
    // the contact point's track
    let pts: Vec<Pos2> = track_m
        .iter()
        .filter(|q| q[0] >= x0)
        .map(|q| to_screen(q[0], q[1]))
        .collect();
    if pts.len() >= 2 {
        p.add(egui::Shape::line(
            pts,
            Stroke::new(2.0, Color32::from_rgb(80, 190, 255)),
        ));
    }
    // the caster: king pin at (0, q), the wheel's contact point at −l (cos ψ, sin ψ)
    let (s, c) = (libm::sin(r.psi_rad()), libm::cos(r.psi_rad()));
    let q = r.q_m();
    let pin = to_screen(0.0, q);
    let wheel = to_screen(-l * c, q - l * s);
    p.line_segment(
        [pin, wheel],
        Stroke::new(4.0, Color32::from_rgb(220, 220, 220)),
    );
    p.circle_filled(pin, 5.0, Color32::from_rgb(255, 200, 60));
    // the wheel: a rectangle 0.5 l long, 0.12 l wide along the caster
    let half = [0.25 * l, 0.06 * l];
    let corner = |a: f64, b: f64| {
        let (x, y) = (-l * c + a * c - b * s, q - l * s + a * s + b * c);
        to_screen(x, y)
    };
    let wheel_shape = vec![
        corner(-half[0], -half[1]),
        corner(half[0], -half[1]),
        corner(half[0], half[1]),
        corner(-half[0], half[1]),
    ];
    p.add(egui::Shape::convex_polygon(
        wheel_shape,
        Color32::from_rgb(40, 40, 44),
        Stroke::new(2.0, Color32::from_rgb(200, 200, 200)),
    ));
    p.circle_filled(wheel, 3.5, Color32::from_rgb(255, 60, 40));
    p.text(
        rect.left_top() + egui::vec2(8.0, 6.0),
        egui::Align2::LEFT_TOP,
        format!(
            "from above: ψ = {:+.3} rad, q = {:+.1} mm\nv = {:.2} m/s, l = {:.0} mm\nblue: the contact point's track",
            r.psi_rad(),
            1e3 * q,
            r.speed_m_per_s,
            1e3 * r.caster_m
        ),
        egui::FontId::proportional(12.0),
        Color32::from_rgb(220, 220, 220),
    );
    rect
}
