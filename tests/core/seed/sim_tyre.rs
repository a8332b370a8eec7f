//! The caster with an elastic tyre (4.20)/(4.5), Table 4.1/4.2 parameters, the seed's set-up of
//! sec. 4.8 (q(x, 0) = 0, ψ(0) = 0, ψ̇(0) = −2 rad/s, 100 mesh intervals): the behaviours of points
//! A–K (Figs 4.15, 4.16), ψs at K (4.89), mesh convergence, agreement with the linear engine,
//! partial sliding (Fig 4.17, Table 5.5 S1–S4), robustness.

use crate::common::sim_tyre::*;
use shimmy_core::model::presets::Presets;
use shimmy_core::model::{ModelKind, stationary};
use shimmy_core::sim::spectrum::Spectrum;
use shimmy_core::sim::trace::record;
use shimmy_core::sim::tyre::{Friction, SlidingMethod, TyreSim, TyreSimConfig};
use shimmy_core::sim::{Divergence, Status};
use shimmy_core::stability::{Region, spectrum};

#[test]
fn point_a_settles_on_a_periodic_motion_below_quarter_pi() {
    let (s, tr) = run(config("A"), 32.0);
    assert_running(&s);
    let sum = tr.summary().unwrap();
    assert!(
        sum.amplitude_rad > 0.4 && sum.amplitude_rad < std::f64::consts::FRAC_PI_4,
        "{sum:?}"
    );
    // Settled: the last two tenths have the same amplitude.
    let (a1, a2) = (max_abs(&tr, 0.8, 0.9), max_abs(&tr, 0.9, 1.0));
    assert!((a1 - a2).abs() < 0.01 * a2, "{a1} vs {a2}");
    // Deformation of the order of 100 mm (Fig 4.15 case A).
    assert!(
        sum.max_deformation_m > 0.08 && sum.max_deformation_m < 0.25,
        "{sum:?}"
    );
    // its frequency is this program's own figure (the seed prints none for A): tests/core/pins/sim_tyre.rs
}

#[test]
fn point_b_decays() {
    let (s, tr) = run(config("B"), 32.0);
    assert_running(&s);
    let (early, late) = (max_abs(&tr, 0.0, 0.25), max_abs(&tr, 0.75, 1.0));
    assert!(late < 0.2 * early, "{early} → {late}");
}

#[test]
fn points_c_and_d_one_grows_one_decays() {
    let (_, c) = run(config("C"), 32.0);
    let (_, d) = run(config("D"), 32.0);
    let (c0, c1) = (max_abs(&c, 0.0, 0.25), max_abs(&c, 0.75, 1.0));
    let (d0, d1) = (max_abs(&d, 0.0, 0.25), max_abs(&d, 0.75, 1.0));
    assert!(c1 < 0.2 * c0, "C: {c0} → {c1}");
    assert!(d1 > 1.5 * d0 && d1 > 20.0 * c1, "D: {d0} → {d1}");
}

#[test]
fn point_e_stops_on_a_near_vertical_contact_line() {
    let mut sim = TyreSim::new(config("E")).unwrap();
    let (s, tr) = record(&mut sim, 32.0, 5);
    match s {
        Status::Diverged { reason, t } => {
            assert!(
                matches!(reason, Divergence::NearVerticalContactLine { slope, .. } if slope > 20.0),
                "{reason:?}"
            );
            assert!(reason.to_string().contains("near-vertical"), "{reason}");
            assert!(t > 2.0 && t < 32.0, "t = {t}");
        }
        other => panic!("E should stop, got {other:?}"),
    }
    assert!(tr.psi_rad.iter().all(|x| x.is_finite()));
    assert!(sim.deformation_m().iter().all(|x| x.is_finite()));
    // Stepping on repeats the reason and changes nothing.
    let t = sim.t();
    assert!(matches!(sim.step(), Status::Diverged { .. }));
    assert_eq!(sim.t(), t);
}

/// G and H grow from the kick into large non-harmonic motions; where they reach ψ = ±π/2 the model
/// ends (the seed: "not valid physically"), and the run stops with that reason, never NaN.
#[test]
fn points_g_and_h_grow_into_large_motions() {
    for name in ["G", "H"] {
        let (s, tr) = run(config(name), 32.0);
        assert!(max_abs(&tr, 0.0, 1.0) > 1.0, "{name}");
        assert!(tr.psi_rad.iter().all(|x| x.is_finite()));
        if let Status::Diverged { reason, .. } = &s {
            assert!(
                matches!(reason, Divergence::TyreCasterAngle { psi_rad } if psi_rad.abs() >= 1.57),
                "{name}: {reason:?}"
            );
        }
        // Non-harmonic: the large motion has a strong third harmonic.
        let n = tr.len();
        let dt = tr.t_s[1] - tr.t_s[0];
        let spec = Spectrum::of(&tr.psi_rad[n / 2..], dt);
        let f0 = spec.dominant_hz().unwrap();
        let near = |f: f64| {
            spec.freq_hz
                .iter()
                .zip(&spec.amplitude)
                .filter(|(x, _)| (**x - f).abs() < 0.1 * f0)
                .fold(0.0f64, |m, (_, a)| m.max(*a))
        };
        assert!(near(3.0 * f0) > 0.02 * near(f0), "{name}: f0 = {f0}");
    }
}

/// The pushed tyre: I oscillates (at its rightmost root's frequency, a second method) and J
/// decays (Fig 4.16).
#[test]
fn pushed_tyre_i_oscillates_j_decays() {
    let (s, i) = run(config("I"), 8.0);
    assert_running(&s);
    let sum = i.summary().unwrap();
    assert!(
        sum.amplitude_rad > 0.3 && sum.amplitude_rad < std::f64::consts::FRAC_PI_2,
        "{sum:?}"
    );
    let f = sum.frequency_hz.expect("a frequency");
    let preset = Presets::get().tyre("I").unwrap().tyre;
    let p = preset.to_params(ModelKind::String).unwrap();
    let roots = spectrum(&p, Region::default()).unwrap().roots;
    let top = roots.iter().max_by(|a, b| a.re.total_cmp(&b.re)).unwrap();
    let f_lin = top.im.abs() * preset.speed_m_per_s
        / (2.0 * preset.half_contact_m)
        / (2.0 * std::f64::consts::PI);
    // the developed oscillation keeps the unstable root's frequency (0.944 against 0.950 Hz)
    assert!(
        (f - f_lin).abs() < 0.05 * f_lin,
        "I: {f} Hz vs the root's {f_lin} Hz"
    );
    let (_, j) = run(config("J"), 8.0);
    assert!(max_abs(&j, 0.75, 1.0) < 0.2 * max_abs(&j, 0.0, 0.25));
}

/// K diverges statically to ψs = 0.718 rad (4.89) with the straight contact line (4.86).
#[test]
fn point_k_settles_on_psi_s_with_a_straight_contact_line() {
    let preset = Presets::get().tyre("K").unwrap().tyre;
    let mut sim = TyreSim::new(config("K")).unwrap();
    let (s, _) = record(&mut sim, 8.0, 5);
    assert!(matches!(s, Status::Settled { .. }), "{s:?}");
    let psi_s = stationary::psi_s_closed_form(&preset).unwrap();
    assert!((psi_s - 0.718).abs() < 5e-4);
    assert!(
        (sim.psi_rad().abs() - psi_s).abs() < 1e-4,
        "{} vs {psi_s}",
        sim.psi_rad()
    );
    let line = sim.line();
    let tan = sim.psi_rad().tan();
    for (x, q) in line.x.iter().zip(sim.deformation_m()) {
        let qs = (preset.relaxation_m + preset.half_contact_m - x) * tan;
        assert!((q - qs).abs() < 1e-5, "x = {x}: {q} vs {qs}");
    }
    // (4.92) on the straight line: q″ = 0 and dq/dt = v sin ψs, so p = k q + b v sin ψs inside (the
    // last few nodes before L hold the discrete inflow condition's slight bend, which kσ²q″ magnifies)
    let p = sim.force_density_n_per_m();
    let damping = preset.damping_ns_per_m2 * preset.speed_m_per_s * sim.psi_rad().sin();
    let q = sim.deformation_m();
    for (i, (pi, qi)) in p.iter().zip(q).enumerate().take(line.n - 5).skip(2) {
        let want = preset.stiffness_n_per_m2 * qi + damping;
        assert!(
            (pi - want).abs() < 1e-4 * want.abs(),
            "node {i}: {pi} vs {want}"
        );
    }
}

/// Fig 4.17: point A with partial sliding (F_z = 200 N, µs = 1.0, µd = 0.7) keeps ψ below 0.016 rad
/// once settled, with the rear of the patch sliding and heat dissipated. The split and the coupled
/// integration agree.
#[test]
fn sliding_at_point_a_keeps_psi_below_fig_4_17_bound() {
    let mut out = Vec::new();
    for method in [SlidingMethod::Split, SlidingMethod::Coupled] {
        let cfg = TyreSimConfig {
            friction: Some(Friction {
                method,
                ..Friction::fig_4_17()
            }),
            ..config("A")
        };
        let mut sim = TyreSim::new(cfg).unwrap();
        let (s, tr) = record(&mut sim, 32.0, 5);
        assert_running(&s);
        let sum = tr.summary().unwrap();
        assert!(
            sum.amplitude_rad < 0.016 && sum.amplitude_rad > 0.005,
            "{method:?}: {sum:?}"
        );
        assert!(sum.mean_sliding_power_w > 0.0);
        assert!(sim.sliding(0), "the rear point R slides");
        out.push(sum);
    }
    let (a, b) = (out[0], out[1]);
    assert!(
        (a.amplitude_rad - b.amplitude_rad).abs() < 0.03 * a.amplitude_rad,
        "{a:?} {b:?}"
    );
    let (fa, fb) = (a.frequency_hz.unwrap(), b.frequency_hz.unwrap());
    assert!((fa - fb).abs() < 0.01 * fa, "{fa} {fb}");
}

/// Table 5.5 S1–S4 with the rig's friction (F_z = 180 N, µs = 1.5, µd = 1.0, ψ̇(0) = −0.1 rad/s):
/// each is linearly unstable and shimmies; the developed frequency lies at or below the linear Hopf
/// frequency (sliding softens it: "the basic frequency shifts to smaller values as the vibration
/// fully develops", sec. 5.3.2) and inside the spectrum axes of Figs 5.11–5.14; a_t inside the
/// time-history axes.
#[test]
fn rig_points_shimmy_with_sliding() {
    // (point, f-axis limit [Hz], a_t axis limit [m/s²]) read off Figs 5.11–5.14.
    let figs = [
        ("S1", 8.0, 10.0),
        ("S2", 20.0, 60.0),
        ("S3", 2.0, 10.0),
        ("S4", 10.0, 8.0),
    ];
    for (name, f_axis, at_max) in figs {
        let preset = Presets::get().tyre(name).unwrap().tyre;
        let cfg = TyreSimConfig {
            friction: Some(Friction::rig()),
            psi_dot0_rad_per_s: -0.1,
            ..TyreSimConfig::new(preset)
        };
        let (s, tr) = run(cfg, 16.0);
        assert_running(&s);
        let sum = tr.summary().unwrap();
        let p = preset.to_params(ModelKind::Steer).unwrap();
        let roots = spectrum(&p, Region::default()).unwrap().roots;
        let top = roots.iter().max_by(|a, b| a.re.total_cmp(&b.re)).unwrap();
        assert!(top.re > 0.0, "{name} is linearly unstable");
        let f_lin = top.im.abs() * preset.speed_m_per_s
            / (4.0 * std::f64::consts::PI * preset.half_contact_m);
        let f = sum.frequency_hz.unwrap();
        assert!(
            f > 0.55 * f_lin && f < 1.1 * f_lin,
            "{name}: {f} Hz vs linear {f_lin} Hz"
        );
        assert!(f < f_axis, "{name}: {f} Hz");
        assert!(sum.amplitude_rad > 0.02, "{name}: {sum:?}");
        assert!(
            sum.max_tangential_acceleration_m_per_s2 < at_max,
            "{name}: a_t = {}",
            sum.max_tangential_acceleration_m_per_s2
        );
    }
}

/// The seed's simulated quasi-periodic point (sec. 5.3.4, Figs 5.19–5.21: the rig at l = 0.010 m,
/// v = 0.43 m/s, J_A+ = 0, sliding, ψ̇(0) = −0.1 rad/s). The seed finds in the spectrum of a_t
/// f1 ≈ 0.23 f_n with its well isolated third harmonic f1,3, and f2 ≈ f_n. Here (f_n = 4.22 Hz
/// by (4.76)) the linear theory has one unstable pair, at ωV = 0.232 (f1), and the f2 mode damped
/// (Re λ = −0.37). The simulation's a_t spectrum over 10–50 s: f1 within 15 % of 0.23 f_n (the
/// developed vibration's is higher than the linear one) and a peak at 3 f1 (f1,3). Not asserted,
/// because it does not hold: no peak near f_n (the motion settles on a periodic cycle with odd
/// harmonics, README).
#[test]
fn quasi_periodic_point_q21_shows_f1_and_its_third_harmonic() {
    let preset = Presets::get().tyre("Q21").unwrap();
    assert_eq!(preset.source, "Figs 5.19-5.21");
    let t = preset.tyre;
    assert_eq!((t.speed_m_per_s, t.caster_m), (0.43, 0.01));
    let f_n = t.omega_n_rad_per_s(ModelKind::Steer) / (2.0 * std::f64::consts::PI);
    assert!((f_n - 4.22).abs() < 0.01, "f_n = {f_n}");
    let cfg = TyreSimConfig {
        friction: Some(Friction::rig()),
        psi_dot0_rad_per_s: -0.1,
        ..TyreSimConfig::new(t)
    };
    let (s, tr) = run(cfg, 50.0);
    assert_running(&s);
    let dt = tr.t_s[1] - tr.t_s[0];
    let from = tr.t_s.iter().position(|&x| x >= 10.0).unwrap();
    let at = tr.tangential_acceleration_m_per_s2();
    let sp = Spectrum::of(&at[from..], dt);
    let f1 = sp.dominant_hz().unwrap();
    assert!(
        (f1 / f_n - 0.23).abs() < 0.15 * 0.23,
        "f1 = {f1} Hz = {} f_n",
        f1 / f_n
    );
    let peaks = sp.peaks_hz(0.05);
    assert!(
        peaks.iter().any(|&f| (f / (3.0 * f1) - 1.0).abs() < 0.03),
        "no f1,3 near {} Hz: {peaks:?}",
        3.0 * f1
    );
}
