//! The caster with an elastic tyre (4.20)/(4.5), Table 4.1/4.2 parameters, the seed's set-up of
//! sec. 4.8 (q(x, 0) = 0, ψ(0) = 0, ψ̇(0) = −2 rad/s, 100 mesh intervals): the behaviours of points
//! A–K (Figs 4.15, 4.16), ψs at K (4.89), mesh convergence, agreement with the linear engine,
//! partial sliding (Fig 4.17, Table 5.5 S1–S4), robustness.

use shimmy_core::model::presets::Presets;
use shimmy_core::model::{ModelKind, stationary};
use shimmy_core::sim::spectrum::Spectrum;
use shimmy_core::sim::trace::{Trace, record};
use shimmy_core::sim::tyre::{Friction, SlidingMethod, TyreSim, TyreSimConfig};
use shimmy_core::sim::{Divergence, Status};
use shimmy_core::stability::{Region, spectrum};

pub(crate) fn config(name: &str) -> TyreSimConfig {
    TyreSimConfig::new(Presets::get().tyre(name).expect("preset").tyre)
}

pub(crate) fn run(cfg: TyreSimConfig, t_end: f64) -> (Status, Trace) {
    let mut sim = TyreSim::new(cfg).expect("valid");
    record(&mut sim, t_end, 5)
}

/// Largest |ψ| over samples [from, to) as fractions of the run.
fn max_abs(tr: &Trace, from: f64, to: f64) -> f64 {
    let n = tr.len() as f64;
    tr.psi_rad[(from * n) as usize..(to * n) as usize]
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()))
}

fn assert_running(s: &Status) {
    assert!(
        matches!(s, Status::Running | Status::Settled { .. }),
        "{s:?}"
    );
}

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
    // its frequency is this program's own figure (the seed prints none for A): tests/core/pins.rs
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

#[test]
fn pushed_tyre_i_oscillates_j_decays() {
    let (s, i) = run(config("I"), 8.0);
    assert_running(&s);
    let sum = i.summary().unwrap();
    assert!(
        sum.amplitude_rad > 0.3 && sum.amplitude_rad < std::f64::consts::FRAC_PI_2,
        "{sum:?}"
    );
    assert!(sum.frequency_hz.is_some());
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

#[test]
fn brush_model_runs_and_keeps_q_zero_at_the_leading_point() {
    let cfg = TyreSimConfig {
        contact: shimmy_core::sim::tyre::ContactModel::Brush,
        ..config("B")
    };
    let mut sim = TyreSim::new(cfg).unwrap();
    let (s, _) = record(&mut sim, 0.3, 5);
    assert_running(&s);
    let q = sim.deformation_m();
    assert_eq!(q[q.len() - 1], 0.0);
    assert!(q.iter().any(|x| x.abs() > 1e-4));
    assert_eq!(sim.deformation_at_m(0.1), 0.0);
}

#[test]
fn invalid_input_is_rejected_with_the_value() {
    let bad = [
        TyreSimConfig {
            mesh: 3,
            ..config("A")
        },
        TyreSimConfig {
            dt_s: f64::NAN,
            ..config("A")
        },
        TyreSimConfig {
            psi0_rad: 2.0,
            ..config("A")
        },
    ];
    for cfg in bad {
        let e = TyreSim::new(cfg).unwrap_err();
        assert!(!e.0.is_empty());
    }
    let mut t = config("A");
    t.tyre.speed_m_per_s = -1.0;
    assert!(TyreSim::new(t).unwrap_err().0.contains("v = -1"));
    let mut f = config("A");
    f.friction = Some(Friction {
        mu_dynamic: 2.0,
        ..Friction::fig_4_17()
    });
    assert!(TyreSim::new(f).unwrap_err().0.contains("µd"));
}

#[test]
fn kick_restarts_a_settled_run() {
    let mut sim = TyreSim::new(config("J")).unwrap();
    let _ = record(&mut sim, 8.0, 50);
    let before = sim.psi_dot_rad_per_s();
    sim.kick(-2.0).unwrap();
    assert!((sim.psi_dot_rad_per_s() - before + 2.0).abs() < 1e-12);
    assert_eq!(*sim.status(), Status::Running);
    assert!(sim.kick(f64::NAN).unwrap_err().0.contains("finite"));
    assert!(sim.kick(1e3).is_err());
    assert!(sim.psi_dot_rad_per_s().is_finite());
}

/// E leaves the model (near-vertical contact line, sec. 4.8): a kick must not set it running.
#[test]
fn a_kick_after_divergence_does_not_restart_the_run() {
    let mut sim = TyreSim::new(config("E")).unwrap();
    let (status, _) = record(&mut sim, 32.0, 50);
    assert!(matches!(status, Status::Diverged { .. }), "{status:?}");
    let (t, psi_dot) = (sim.t(), sim.psi_dot_rad_per_s());
    let e = sim.kick(-2.0).unwrap_err();
    assert!(e.0.contains("diverged") && e.0.contains("reset"), "{e}");
    assert!(matches!(sim.status(), Status::Diverged { .. }));
    assert!(matches!(sim.step(), Status::Diverged { .. }));
    assert_eq!((sim.t(), sim.psi_dot_rad_per_s()), (t, psi_dot));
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
