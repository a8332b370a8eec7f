//! The view's PNG export (`src/app/widgets/png_export.rs`).

use shimmy::app::widgets::png_export::*;

#[test]
fn a_two_by_one_image_round_trips_through_the_png_decoder() {
    let image = egui::ColorImage::new([2, 1], vec![egui::Color32::RED, egui::Color32::BLUE]);
    let bytes = encode_png(&image).unwrap();
    let dec = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = dec.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (2, 1));
    assert_eq!(&buf[..8], &[255, 0, 0, 255, 0, 0, 255, 255]);
}

/// A plot's PNG is the screenshot's pixels inside the plot's rect (points × pixels per point),
/// clipped to the image; a rect wholly off screen is an error, not a panic.
#[test]
fn a_plots_png_is_its_rect_cropped_from_the_screenshot() {
    let (w, h) = (8usize, 6usize);
    let pixels: Vec<egui::Color32> = (0..w * h)
        .map(|i| egui::Color32::from_rgb((i % w) as u8, (i / w) as u8, 0))
        .collect();
    let image = egui::ColorImage::new([w, h], pixels);
    let rect = egui::Rect::from_min_max(egui::pos2(1.0, 1.0), egui::pos2(3.0, 2.0));
    let c = crop(&image, rect, 2.0).unwrap();
    assert_eq!(c.size, [4, 2]);
    assert_eq!(c.pixels[0], egui::Color32::from_rgb(2, 2, 0));
    assert_eq!(c.pixels[7], egui::Color32::from_rgb(5, 3, 0));
    // half outside: clipped at the image's edge
    let edge = egui::Rect::from_min_max(egui::pos2(3.0, 2.0), egui::pos2(10.0, 10.0));
    assert_eq!(crop(&image, edge, 2.0).unwrap().size, [2, 2]);
    for off in [
        egui::Rect::from_min_max(egui::pos2(20.0, 20.0), egui::pos2(30.0, 30.0)),
        egui::Rect::NOTHING,
    ] {
        assert!(crop(&image, off, 1.0).is_err());
    }
}

/// The CSV tables: numbers read back as the same f64, non-finite cells empty, short rows padded.
#[test]
fn csv_cells_read_back_exactly() {
    use shimmy::app::export::csv_table::{CsvTable, num, opt};
    let mut t = CsvTable::new(&["a", "b", "c"]);
    let x = 0.1 + 0.2;
    t.push(vec![num(x), num(f64::NAN)]);
    t.push(vec![opt(None), opt(Some(-1e-300)), "s".into()]);
    let text = t.to_csv();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines, ["a,b,c", &format!("{x:?},,"), ",-1e-300,s"]);
    let back: f64 = lines[1].split(',').next().unwrap().parse().unwrap();
    assert_eq!(back.to_bits(), x.to_bits());
    assert_eq!(t.len(), 2);
}

/// A plot's SVG is drawn from its shapes in the rect's coordinates, each run of shapes in its clip
/// rect (clipped to the plot), colours as hex with their opacity.
#[test]
fn a_plots_svg_holds_its_shapes_in_the_plots_coordinates() {
    use egui::epaint::{ClippedShape, PathShape, Shape};
    use egui::{Color32, Rect, Stroke, pos2};
    use shimmy::app::export::svg::shapes_svg;
    let plot = Rect::from_min_max(pos2(100.0, 50.0), pos2(300.0, 150.0));
    let frame = Rect::from_min_max(pos2(120.0, 60.0), pos2(290.0, 140.0));
    let shapes = vec![
        ClippedShape {
            clip_rect: frame,
            transform_after_tessellation: Default::default(),
            shape: Shape::line_segment(
                [pos2(120.0, 60.0), pos2(290.0, 140.0)],
                Stroke::new(2.0, Color32::from_rgb(150, 20, 20)),
            ),
        },
        ClippedShape {
            clip_rect: frame,
            transform_after_tessellation: Default::default(),
            shape: Shape::circle_filled(
                pos2(200.0, 100.0),
                3.0,
                Color32::from_rgba_unmultiplied(0, 0, 255, 128),
            ),
        },
        ClippedShape {
            clip_rect: Rect::EVERYTHING,
            transform_after_tessellation: Default::default(),
            shape: Shape::Path(PathShape::line(
                vec![pos2(100.0, 150.0), pos2(300.0, 150.0)],
                Stroke::new(1.0, Color32::BLACK),
            )),
        },
    ];
    let svg = shapes_svg(&shapes, plot);
    assert!(
        svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
        "{svg}"
    );
    assert!(svg.contains(r#"width="200.0" height="100.0""#), "{svg}");
    assert!(svg.contains(r##"<line x1="20.00" y1="10.00" x2="190.00" y2="90.00" stroke-width="2.00" stroke="#961414"/>"##), "{svg}");
    assert!(
        svg.contains(r#"<circle cx="100.00" cy="50.00" r="3.00""#)
            && svg.contains(r#"fill-opacity="0.502""#),
        "{svg}"
    );
    assert!(
        svg.contains(r#"<polyline points="0.00,100.00 200.00,100.00 ""#),
        "{svg}"
    );
    // two clip rects: the frame's, and the whole plot's (the clip of everything cut to the plot)
    assert_eq!(svg.matches("<clipPath").count(), 2, "{svg}");
    assert!(
        svg.contains(r#"<rect x="20.00" y="10.00" width="170.00" height="80.00"/>"#),
        "{svg}"
    );
    assert_eq!(svg.matches("<g ").count(), svg.matches("</g>").count());
}
