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
