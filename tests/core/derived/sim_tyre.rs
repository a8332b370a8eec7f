//! The tyre's simulation (4.20)/(4.5) by a second route: the linear roots' frequencies and rates in
//! the motion, mesh and step convergence, the energy balance.

use crate::common::sim_tyre::*;
use shimmy_core::model::ModelKind;
use shimmy_core::model::presets::Presets;
use shimmy_core::sim::spectrum::Spectrum;
use shimmy_core::sim::trace::record;
use shimmy_core::sim::tyre::{Friction, SlidingMethod, TyreSim, TyreSimConfig};
use shimmy_core::stability::{Region, spectrum};

/// Both Hopf frequencies f = ω v/(4πa) of the linear roots near the double-Hopf point show in the
/// decaying motion at F.
#[test]
fn point_f_shows_both_hopf_frequencies() {
    let preset = Presets::get().tyre("F").unwrap().tyre;
    let p = preset.to_params(ModelKind::String).unwrap();
    let roots = spectrum(&p, Region::default()).unwrap().roots;
    let hz =
        |im: f64| im * preset.speed_m_per_s / (4.0 * std::f64::consts::PI * preset.half_contact_m);
    let mut lin: Vec<f64> = roots
        .iter()
        .filter(|r| r.re > -0.5 && r.im > 0.0)
        .map(|r| hz(r.im))
        .collect();
    lin.sort_by(f64::total_cmp);
    assert!(lin.len() >= 2, "{roots:?}");
    let (_, tr) = run(config("F"), 32.0);
    let dt = tr.t_s[1] - tr.t_s[0];
    let spec = Spectrum::of(&tr.psi_rad[..tr.len() / 2], dt);
    let peaks = spec.peaks_hz(0.02);
    for f in &lin[..2] {
        assert!(
            peaks.iter().any(|p| (p - f).abs() < 0.12 * f),
            "linear {f} Hz not among peaks {peaks:?}"
        );
    }
}

/// 100, 200 and 400 intervals agree on the settled cycle at A.
#[test]
fn mesh_convergence_at_point_a() {
    let mut res = Vec::new();
    for mesh in [100, 200, 400] {
        let (_, tr) = run(
            TyreSimConfig {
                mesh,
                ..config("A")
            },
            24.0,
        );
        let s = tr.summary().unwrap();
        res.push((
            s.amplitude_rad,
            s.frequency_hz.unwrap(),
            s.max_deformation_m,
        ));
    }
    let fine = res[2];
    for r in &res[..2] {
        assert!((r.0 - fine.0).abs() < 2e-4 * fine.0, "{res:?}");
        assert!((r.1 - fine.1).abs() < 1e-4 * fine.1, "{res:?}");
        assert!((r.2 - fine.2).abs() < 2e-3 * fine.2, "{res:?}");
    }
}

/// Small motions grow or decay at the rate and frequency of the rightmost characteristic root:
/// λ v/(2a) in SI (the DDE's time unit is the delay 2a/v).
#[test]
fn small_motions_follow_the_rightmost_root() {
    for name in ["C", "D", "B"] {
        let preset = Presets::get().tyre(name).unwrap().tyre;
        let p = preset.to_params(ModelKind::String).unwrap();
        let roots = spectrum(&p, Region::default()).unwrap().roots;
        let top = roots.iter().max_by(|a, b| a.re.total_cmp(&b.re)).unwrap();
        let scale = preset.speed_m_per_s / (2.0 * preset.half_contact_m);
        let (rate, omega) = (top.re * scale, top.im.abs() * scale);
        let cfg = TyreSimConfig {
            psi_dot0_rad_per_s: -1e-4,
            dt_s: 5e-4,
            ..config(name)
        };
        let mut sim = TyreSim::new(cfg).unwrap();
        let (_, tr) = record(&mut sim, 12.0, 1);
        // Peaks of |ψ| after the first 4 s (the other roots have died out).
        let mut peaks = Vec::new();
        for k in 1..tr.len() - 1 {
            let (a, b, c) = (tr.psi_rad[k - 1], tr.psi_rad[k], tr.psi_rad[k + 1]);
            if tr.t_s[k] > 4.0 && b > a && b >= c && b > 0.0 {
                peaks.push((tr.t_s[k], b));
            }
        }
        let (first, last) = (peaks[0], peaks[peaks.len() - 1]);
        let sim_rate = (last.1 / first.1).ln() / (last.0 - first.0);
        let sim_omega = 2.0 * std::f64::consts::PI * (peaks.len() - 1) as f64 / (last.0 - first.0);
        assert!(
            (sim_rate - rate).abs() < 0.02 * omega,
            "{name}: rate {sim_rate} vs {rate}"
        );
        assert!(
            (sim_omega - omega).abs() < 0.005 * omega,
            "{name}: ω {sim_omega} vs {omega}"
        );
    }
}

/// The coupled sliding integration converges in the step (the reference for the split's error).
#[test]
fn coupled_sliding_converges_in_the_step() {
    let period = |dt_s: f64| {
        let preset = Presets::get().tyre("S3").unwrap().tyre;
        let cfg = TyreSimConfig {
            friction: Some(Friction {
                method: SlidingMethod::Coupled,
                ..Friction::rig()
            }),
            psi_dot0_rad_per_s: -0.1,
            dt_s,
            ..TyreSimConfig::new(preset)
        };
        let (_, tr) = run(cfg, 16.0);
        1.0 / tr.summary().unwrap().frequency_hz.unwrap()
    };
    let (coarse, fine) = (period(1e-3), period(2e-4));
    assert!(
        (coarse - fine).abs() < 0.02 * fine,
        "{coarse} s vs {fine} s"
    );
}

#[test]
fn energy_balance_of_the_caster_closes() {
    let mut sim = TyreSim::new(config("A")).unwrap();
    let (_, _) = record(&mut sim, 8.0, 5);
    let scale = 0.5 * sim.line().inertia * 4.0; // ½J_Aψ̇(0)²
    assert!(
        sim.caster_energy_residual_j().abs() < 1e-2 * scale,
        "{}",
        sim.caster_energy_residual_j()
    );
}
