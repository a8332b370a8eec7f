//! A plot as SVG, drawn from the plot's own shapes: what egui_plot painted this frame inside the
//! plot's rect (lines, dashes, markers, fills, the axes' numbers and titles, the key) read back
//! from egui's paint list and written as SVG elements in the rect's coordinates (points).
//! Textures (the stability chart's cells) have no vector form and are left out.

use egui::epaint::{ClippedShape, ColorMode, Shape};
use egui::{Color32, Pos2, Rect};
use std::fmt::Write;

/// The SVG of the shapes of `layer` that lie in `rect` (their clip rect meets it).
pub fn plot_svg(ctx: &egui::Context, layer: egui::LayerId, rect: Rect) -> String {
    let shapes: Vec<ClippedShape> = ctx.graphics(|g| {
        g.get(layer)
            .map(|list| {
                list.all_entries()
                    .filter(|c| {
                        c.clip_rect.intersects(rect)
                            && rect.intersects(c.shape.visual_bounding_rect())
                    })
                    .cloned()
                    .collect()
            })
            .unwrap_or_default()
    });
    shapes_svg(&shapes, rect)
}

/// The SVG text of `shapes` seen through `rect`.
pub fn shapes_svg(shapes: &[ClippedShape], rect: Rect) -> String {
    let mut out = String::new();
    let _ = write!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.1}" height="{h:.1}" viewBox="0 0 {w:.1} {h:.1}" font-family="sans-serif"><rect width="100%" height="100%" fill="white"/>"#,
        w = rect.width(),
        h = rect.height()
    );
    let mut svg = Svg {
        out,
        origin: rect.min,
    };
    // one clip path per distinct clip rect, a group per run of shapes that share it
    let mut clips: Vec<Rect> = Vec::new();
    let mut open: Option<usize> = None;
    for c in shapes {
        let clip = c.clip_rect.intersect(rect);
        let k = match clips.iter().position(|r| *r == clip) {
            Some(k) => k,
            None => {
                let (x, y) = svg.p(clip.min);
                let _ = write!(
                    svg.out,
                    r#"<clipPath id="c{}"><rect x="{x:.2}" y="{y:.2}" width="{:.2}" height="{:.2}"/></clipPath>"#,
                    clips.len(),
                    clip.width().max(0.0),
                    clip.height().max(0.0)
                );
                clips.push(clip);
                clips.len() - 1
            }
        };
        if open != Some(k) {
            if open.is_some() {
                svg.out.push_str("</g>");
            }
            let _ = write!(svg.out, r#"<g clip-path="url(#c{k})">"#);
            open = Some(k);
        }
        svg.shape(&c.shape);
    }
    if open.is_some() {
        svg.out.push_str("</g>");
    }
    svg.out.push_str("</svg>\n");
    svg.out
}

struct Svg {
    out: String,
    origin: Pos2,
}

/// `fill="…"` or `stroke="…"` attributes of a colour (`none` where transparent).
fn paint(attr: &str, c: Color32) -> String {
    if c.a() == 0 {
        return format!(r#" {attr}="none""#);
    }
    let [r, g, b, a] = c.to_srgba_unmultiplied();
    let mut s = format!(r##" {attr}="#{r:02x}{g:02x}{b:02x}""##);
    if a < 255 {
        let _ = write!(s, r#" {attr}-opacity="{:.3}""#, f32::from(a) / 255.0);
    }
    s
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Svg {
    fn p(&self, p: Pos2) -> (f32, f32) {
        (p.x - self.origin.x, p.y - self.origin.y)
    }

    fn points(&self, pts: &[Pos2]) -> String {
        let mut s = String::new();
        for p in pts {
            let (x, y) = self.p(*p);
            let _ = write!(s, "{x:.2},{y:.2} ");
        }
        s
    }

    fn shape(&mut self, shape: &Shape) {
        match shape {
            Shape::Vec(v) => {
                for s in v {
                    self.shape(s);
                }
            }
            Shape::LineSegment { points, stroke } => {
                let (a, b) = (self.p(points[0]), self.p(points[1]));
                let _ = write!(
                    self.out,
                    r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke-width="{:.2}"{}/>"#,
                    a.0,
                    a.1,
                    b.0,
                    b.1,
                    stroke.width,
                    paint("stroke", stroke.color)
                );
            }
            Shape::Path(p) => {
                let stroke = match p.stroke.color {
                    ColorMode::Solid(c) if p.stroke.width > 0.0 => c,
                    _ => Color32::TRANSPARENT,
                };
                let tag = if p.closed { "polygon" } else { "polyline" };
                let fill = if p.closed {
                    p.fill
                } else {
                    Color32::TRANSPARENT
                };
                let _ = write!(
                    self.out,
                    r#"<{tag} points="{}" stroke-width="{:.2}" stroke-linejoin="round"{}{}/>"#,
                    self.points(&p.points),
                    p.stroke.width,
                    paint("fill", fill),
                    paint("stroke", stroke)
                );
            }
            Shape::Circle(c) => {
                let (x, y) = self.p(c.center);
                let _ = write!(
                    self.out,
                    r#"<circle cx="{x:.2}" cy="{y:.2}" r="{:.2}" stroke-width="{:.2}"{}{}/>"#,
                    c.radius,
                    c.stroke.width,
                    paint("fill", c.fill),
                    paint("stroke", c.stroke.color)
                );
            }
            Shape::Rect(r) => {
                let (x, y) = self.p(r.rect.min);
                let _ = write!(
                    self.out,
                    r#"<rect x="{x:.2}" y="{y:.2}" width="{:.2}" height="{:.2}" stroke-width="{:.2}"{}{}/>"#,
                    r.rect.width(),
                    r.rect.height(),
                    r.stroke.width,
                    paint("fill", r.fill),
                    paint("stroke", r.stroke.color)
                );
            }
            Shape::Text(t) => {
                let job = &t.galley.job;
                let (size, colour) = job.sections.first().map_or((12.0, t.fallback_color), |s| {
                    (s.format.font_id.size, s.format.color)
                });
                let colour = t
                    .override_text_color
                    .unwrap_or(if colour == Color32::PLACEHOLDER {
                        t.fallback_color
                    } else {
                        colour
                    });
                let (x, y) = self.p(t.pos);
                let rotate = if t.angle != 0.0 {
                    format!(
                        r#" transform="rotate({:.2} {x:.2} {y:.2})""#,
                        t.angle.to_degrees()
                    )
                } else {
                    String::new()
                };
                // each laid-out row at its own place (a label in a wrapped row starts inside it)
                for placed in &t.galley.rows {
                    let Some(first) = placed.row.glyphs.first() else {
                        continue;
                    };
                    let text: String = placed.row.glyphs.iter().map(|g| g.chr).collect();
                    let _ = write!(
                        self.out,
                        r#"<text x="{:.2}" y="{:.2}" font-size="{size:.1}"{}{rotate}>{}</text>"#,
                        x + placed.pos.x + first.pos.x,
                        y + placed.pos.y + first.pos.y,
                        paint("fill", colour),
                        escape(&text)
                    );
                }
            }
            Shape::Mesh(m) if m.texture_id == egui::TextureId::default() => {
                for tri in m.indices.chunks_exact(3) {
                    let v: Vec<_> = tri
                        .iter()
                        .filter_map(|&i| m.vertices.get(i as usize))
                        .collect();
                    if v.len() == 3 {
                        let pts: Vec<Pos2> = v.iter().map(|x| x.pos).collect();
                        let _ = write!(
                            self.out,
                            r#"<polygon points="{}"{}/>"#,
                            self.points(&pts),
                            paint("fill", v[0].color)
                        );
                    }
                }
            }
            _ => {}
        }
    }
}
