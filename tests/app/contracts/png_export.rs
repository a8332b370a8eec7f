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
