use shimmy_core::model::presets::Presets;
use shimmy_core::sim::Status;
use shimmy_core::sim::trace::{Trace, record};
use shimmy_core::sim::tyre::{TyreSim, TyreSimConfig};

/// The Table 4.2 point's simulation set-up (sec. 4.8).
pub(crate) fn config(name: &str) -> TyreSimConfig {
    TyreSimConfig::new(Presets::get().tyre(name).expect("preset").tyre)
}

pub(crate) fn run(cfg: TyreSimConfig, t_end: f64) -> (Status, Trace) {
    let mut sim = TyreSim::new(cfg).expect("valid");
    record(&mut sim, t_end, 5)
}

/// Largest |ψ| over samples [from, to) as fractions of the run.
pub(crate) fn max_abs(tr: &Trace, from: f64, to: f64) -> f64 {
    let n = tr.len() as f64;
    tr.psi_rad[(from * n) as usize..(to * n) as usize]
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()))
}

pub(crate) fn assert_running(s: &Status) {
    assert!(
        matches!(s, Status::Running | Status::Settled { .. }),
        "{s:?}"
    );
}
