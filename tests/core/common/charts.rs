use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::chart::ChartSpec;

pub(crate) fn spec(
    kind: ModelKind,
    zeta: f64,
    v: (f64, f64),
    l: (f64, f64),
    n: usize,
) -> ChartSpec {
    let base = ModelParams {
        zeta,
        sigma: 2.0,
        k: 2.0,
        b: 4.0,
        ..ModelParams::new(kind)
    };
    ChartSpec {
        base,
        v_range: v,
        l_range: l,
        n_v: n,
        n_l: n,
    }
}
