use shimmy::app::state::tyre_sweep_state::TyreSweepSettings;

pub(crate) fn settings(from: f64, to: f64, n: usize) -> TyreSweepSettings {
    TyreSweepSettings {
        from_m_per_s: from,
        to_m_per_s: to,
        speeds: n,
        ..TyreSweepSettings::default()
    }
}
