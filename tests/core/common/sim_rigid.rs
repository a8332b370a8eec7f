use shimmy_core::model::TrolleyDimensional;
use shimmy_core::model::presets::Presets;
use shimmy_core::sim::Status;
use shimmy_core::sim::rigid::RigidSim;

pub(crate) fn point_b() -> TrolleyDimensional {
    let ps = Presets::get();
    TrolleyDimensional {
        speed_m_per_s: 3.0,
        caster_m: 0.1,
        lateral_damping_ns_per_m: 0.5,
        lateral_stiffness_n_per_m: 100.0,
        wheel_jy_kgm2: ps.trolley_jwy_chi_consistent_kgm2,
        ..ps.trolley
    }
}

pub(crate) fn settle(psi0: f64, t_end: f64) -> (Status, Vec<f64>, Vec<f64>) {
    let mut sim = RigidSim::new(point_b(), [psi0, 0.0, 0.0], 2e-4).unwrap();
    let (mut t, mut psi) = (Vec::new(), Vec::new());
    let s = sim.run_until(t_end, |tt, y| {
        t.push(tt);
        psi.push(y[0]);
    });
    (s, t, psi)
}
