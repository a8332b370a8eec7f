//! The page's fonts: egui's own Ubuntu-Light (text) and Hack (monospace), cut to the scripts the
//! explorer shows by `web/subset_fonts.sh` (Latin, Greek, punctuation, arrows, mathematical and
//! technical symbols: 0.32 MB of the .wasm's gzipped size down to 0.08 MB, issue 12), and egui's
//! icon font, in egui's default arrangement (Hack then Ubuntu-Light for monospace, Ubuntu-Light for
//! text, the icons last). The same definitions serve the native window, so both show the same
//! glyphs; tests/app_logic.rs checks every character of the crate's strings and the lessons
//! against them.

use egui::{FontData, FontDefinitions, FontFamily, FontTweak};
use std::sync::Arc;

const UBUNTU_LIGHT: &[u8] = include_bytes!("../../../assets/fonts/Ubuntu-Light.subset.ttf");
const HACK: &[u8] = include_bytes!("../../../assets/fonts/Hack-Regular.subset.ttf");
const EGUI_ICONS: &[u8] = include_bytes!("../../../assets/fonts/egui-icons.ttf");

/// The font definitions to install with `Context::set_fonts`.
pub fn definitions() -> FontDefinitions {
    let mut d = FontDefinitions::empty();
    d.font_data
        .insert("Hack".to_owned(), Arc::new(FontData::from_static(HACK)));
    d.font_data.insert(
        "Ubuntu-Light".to_owned(),
        Arc::new(FontData::from_static(UBUNTU_LIGHT)),
    );
    d.font_data.insert(
        "egui-icons".to_owned(),
        Arc::new(FontData::from_static(EGUI_ICONS).tweak(FontTweak {
            scale: 0.90,
            ..Default::default()
        })),
    );
    let names = |n: &[&str]| n.iter().map(|s| (*s).to_owned()).collect::<Vec<_>>();
    d.families.insert(
        FontFamily::Monospace,
        names(&["Hack", "Ubuntu-Light", "egui-icons"]),
    );
    d.families.insert(
        FontFamily::Proportional,
        names(&["Ubuntu-Light", "egui-icons"]),
    );
    d
}
