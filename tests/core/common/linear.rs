use shimmy_core::model::presets::Presets;
use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::{char_fn, unstable_count};

pub(crate) fn tyre(
    kind: ModelKind,
    v: f64,
    l: f64,
    zeta: f64,
    sigma: f64,
    k: f64,
    b: f64,
) -> ModelParams {
    ModelParams {
        v,
        l,
        zeta,
        sigma,
        k,
        b,
        ..ModelParams::new(kind)
    }
}

pub(crate) fn count(p: &ModelParams) -> usize {
    unstable_count(&char_fn(p).expect("valid")).expect("count")
}

pub(crate) fn table_point(name: &str) -> ModelParams {
    Presets::get()
        .tyre(name)
        .unwrap()
        .tyre
        .to_params(ModelKind::String)
        .unwrap()
}
