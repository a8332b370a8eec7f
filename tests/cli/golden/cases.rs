//! Shared by tests/cli/pins/golden.rs (native, through tests/cli/common) and tests/cli/wasm_core.rs
//! (browser): a fixed set of core computations whose results are stored in tests/cli/golden/core.json.
#![allow(dead_code)]

use serde::{Deserialize, Serialize};
use shimmy_core::model::presets::Presets;
use shimmy_core::model::{ModelKind, ModelParams, stationary};
use shimmy_core::sim::rigid::RigidSim;
use shimmy_core::sim::tyre::{ContactModel, Friction, SlidingMethod, TyreSim, TyreSimConfig};
use shimmy_core::stability::chart::{ChartSpec, StabilityChart};
use shimmy_core::stability::crossings::row_crossings;
use shimmy_core::stability::plane::DimensionalPlane;
use shimmy_core::stability::rigid::{self, Rigid};
use shimmy_core::stability::{Region, spectrum};

/// The golden results.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Golden {
    /// Unstable counts of a 24×24 chart per model.
    pub charts: Vec<Vec<Vec<Option<u16>>>>,
    /// Rightmost roots (re, im) of Table 4.2's points A–K.
    pub roots: Vec<Vec<(f64, f64)>>,
    /// Crossings (V, ω) along L = 2.5 (string, ζ = 0.01).
    pub crossings: Vec<(f64, f64)>,
    /// The rig's (v, l) chart (J_A+ = 3.17, Fig 5.10b window, 24×24) and its crossings
    /// (v [m/s], f/f_n) along l = 0.04 m.
    pub rig_chart: Vec<Vec<Option<u16>>>,
    pub rig_crossings: Vec<(f64, f64)>,
    /// ζ_cr at V = 8 (trolley) and ψs at K.
    pub zeta_cr: f64,
    pub psi_s: f64,
    /// Bits of short nonlinear runs (ψ every 0.1 s, then the final ψ̇ and q on the nodes): native and
    /// wasm must agree exactly (sin/cos/exp from `libm`).
    pub sims: Vec<Vec<u64>>,
    /// Bits of the stable periodic orbit at point B of Fig 3.8 (period and x0) by shooting from a
    /// fixed guess: the orbit layer gives the same bits in wasm (the integrator's step control uses
    /// `libm::pow`, not the platform's `powf`).
    #[serde(default)]
    pub orbit_b: Vec<u64>,
    /// Bits of the tyre's pure-rolling branch on the Fig 5.23 row (rig, l = 0.3 m, J_A+ = 3.17,
    /// mesh 20) to its first fold: each point's v and A_ψ, then the fold's estimate. A long
    /// continuation (Newton on the shooting system, Floquet multipliers) gives the same bits in
    /// wasm.
    #[serde(default)]
    pub tyre_branch: Vec<u64>,
    /// Bits of the sliding branch on the same row (mesh 100, the rig's friction): the start at
    /// 0.5 m/s and three points each way, v and A_ψ. Shooting through the simulation is noisy (the
    /// map's jumps), so a last-bit difference (std's `hypot`, once) moves the whole path: native
    /// and wasm must agree exactly.
    #[serde(default)]
    pub sliding_branch: Vec<u64>,
    /// A small stack of boundary surfaces (the brush, V 0.1–0.3, L 0–2, ζ 0–0.04 in 3 slices,
    /// 4 × 4 count cells), then the rig's intersection curves at J_A+ = 3 (3 slices of Fig 5.8):
    /// the structure (every triangle's indices, the regions' counts, the rig stack's vertex count)
    /// identical in wasm, and the numbers (every vertex (V, L, ζ) and ω, the intersection points
    /// (V, L, ζ, ω)) equal to 1e-10 like the crossings (D is evaluated with the platform's exp,
    /// sin and cos, as for the charts: its last bits may differ).
    #[serde(default)]
    pub surface: Vec<u64>,
    /// The numbers of the surface case.
    #[serde(default)]
    pub surface_values: Vec<f64>,
}

/// [`Golden::surface`] and [`Golden::surface_values`].
fn surface() -> (Vec<u64>, Vec<f64>) {
    use shimmy_core::stability::surface::{SurfaceSpec, ThirdParam, surfaces};
    let mut spec = SurfaceSpec::new(
        ModelParams::new(ModelKind::Brush),
        ThirdParam::Zeta,
        (0.0, 0.04),
        3,
        (0.1, 0.3),
        (0.0, 2.0),
    );
    spec.count_cells = (4, 4);
    let mut rig = SurfaceSpec::fig_5_8(&[3.0]);
    rig.slices = 3;
    rig.count_cells = (0, 0);
    let (mut ints, mut values) = (Vec::new(), Vec::new());
    for (k, spec) in [spec, rig].into_iter().enumerate() {
        let s = surfaces(spec).expect("the surfaces");
        // the rig's stack by its vertex count and its intersections (its mesh is large)
        if k == 1 {
            ints.push(s.meshes.iter().map(|m| m.vertices.len() as u64).sum());
        }
        for m in s.meshes.iter().filter(|_| k == 0) {
            for (x, w) in m.vertices.iter().zip(&m.omega) {
                values.extend(x);
                values.push(*w);
            }
            ints.extend(m.triangles.iter().flatten().map(|&i| u64::from(i)));
        }
        ints.extend(s.regions.iter().map(|r| u64::from(r.unstable)));
        for p in &s.parameter_surfaces {
            for c in p.intersections.iter().flatten() {
                values.extend([c.v, c.l, c.zeta, c.omega]);
            }
        }
    }
    (ints, values)
}

/// The start and three points each way of the Fig 5.23 row's sliding branch.
fn sliding_branch() -> Vec<u64> {
    use shimmy_core::orbit::sliding_branch::{SlidingBranch, fig_5_23_spec};
    let mut b = SlidingBranch::new(fig_5_23_spec(3)).expect("the row");
    let r = b.run().expect("the branch");
    r.points
        .iter()
        .flat_map(|p| [p.v_m_per_s.to_bits(), p.amplitude_psi_rad.to_bits()])
        .collect()
}

/// The first 70 points of the Fig 5.23 row's branch in pure rolling (mesh 20): past its first
/// fold (0.4707 m/s, after point 65).
fn tyre_branch() -> Vec<u64> {
    use shimmy_core::orbit::BranchEvent;
    use shimmy_core::orbit::tyre::{long_branch_settings, param};
    use shimmy_core::orbit::tyre_cycles::{hopf_branches, rig_pure_rolling};
    let cfg = rig_pure_rolling(0.2, 0.3, 3.17, 20);
    let job = hopf_branches(&cfg, long_branch_settings(param::V, (0.2, 0.9), 70)).expect("the rig");
    let (bs, _) = job.run();
    let b = bs.first().expect("a branch");
    let mut bits: Vec<u64> = b
        .points
        .iter()
        .flat_map(|p| [p.params[param::V].to_bits(), p.amplitude[0].to_bits()])
        .collect();
    bits.extend(b.events.iter().filter_map(|e| match e {
        BranchEvent::Fold { value, .. } => Some(value.to_bits()),
        _ => None,
    }));
    bits
}

/// The stable orbit at point B (v = 3 m/s, l = 0.1 m, b_l = 0.5 N s/m) from a fixed guess.
fn orbit_b() -> Vec<u64> {
    use shimmy_core::orbit::FlowSettings;
    use shimmy_core::orbit::rigid::RigidFamily;
    use shimmy_core::orbit::shooting::{Section, solve_orbit_on};
    use shimmy_core::orbit::trolley::trolley;
    let f = RigidFamily::new(trolley(3.0, 0.1, 0.5, 100.0)).expect("point B");
    let o = solve_orbit_on(
        &f,
        &[0.0, 88.5, -0.34],
        0.2946,
        &Section { k: 0, value: 0.0 },
        &FlowSettings::default(),
        &shimmy_core::orbit::shooting::ORBIT_NEWTON,
    )
    .expect("the stable orbit");
    let mut bits = vec![o.period_s.to_bits()];
    bits.extend(o.x0.iter().map(|x| x.to_bits()));
    bits
}

fn chart(kind: ModelKind, v: (f64, f64), l: (f64, f64)) -> Vec<Vec<Option<u16>>> {
    empty_chart(kind, v, l).compute_all().unstable
}

fn empty_chart(kind: ModelKind, v: (f64, f64), l: (f64, f64)) -> StabilityChart {
    let base = ModelParams {
        zeta: 0.02,
        ..ModelParams::new(kind)
    };
    StabilityChart::new(&ChartSpec {
        base,
        v_range: v,
        l_range: l,
        n_v: 24,
        n_l: 24,
    })
    .expect("spec")
}

/// The golden charts counted as the worker pool counts them (issue 20): bands of 5 rows sent as
/// JSON task messages, worked on, their replies read back and put in, last band first.
#[allow(dead_code)] // used by the browser's run (wasm_core.rs)
pub fn charts_through_task_messages() -> Vec<Vec<Vec<Option<u16>>>> {
    use shimmy_core::job::{Task, TaskOutput};
    use shimmy_wire::{reply_of_json, run_json, task_json};
    CHART_WINDOWS
        .iter()
        .map(|&(kind, v, l)| {
            let mut c = empty_chart(kind, v, l);
            let mut bands = Vec::new();
            while let Some(b) = c.next_band(5) {
                bands.push(b);
            }
            for b in bands.into_iter().rev() {
                if let Ok(TaskOutput::ChartBand(out)) =
                    reply_of_json(&run_json(&task_json(&Task::ChartBand(b))))
                {
                    c.put_band(out);
                }
            }
            c.unstable
        })
        .collect()
}

/// A golden chart's model, V window and L window.
type ChartWindow = (ModelKind, (f64, f64), (f64, f64));

/// The golden charts' models and windows.
const CHART_WINDOWS: [ChartWindow; 4] = [
    (ModelKind::Rigid, (0.0, 25.0), (0.0, 5.0)),
    (ModelKind::Brush, (0.0, 0.6), (-1.0, 4.0)),
    (ModelKind::String, (0.0, 0.5), (0.0, 6.0)),
    (ModelKind::Steer, (0.0, 0.5), (0.0, 6.0)),
];

fn tyre_bits(cfg: TyreSimConfig, t_end: f64) -> Vec<u64> {
    let mut sim = TyreSim::new(cfg).expect("config");
    let mut bits = Vec::new();
    let mut next = 0.0;
    while sim.t() < t_end {
        sim.step();
        if sim.t() >= next {
            bits.push(sim.psi_rad().to_bits());
            next += 0.1;
        }
    }
    bits.push(sim.psi_dot_rad_per_s().to_bits());
    bits.extend(sim.deformation_m().iter().map(|q| q.to_bits()));
    bits
}

/// Short runs of each nonlinear engine.
fn sims() -> Vec<Vec<u64>> {
    let ps = Presets::get();
    let tyre = |n: &str| TyreSimConfig::new(ps.tyre(n).expect("preset").tyre);
    let mut rigid = RigidSim::new(
        shimmy_core::model::TrolleyDimensional {
            speed_m_per_s: 3.0,
            caster_m: 0.1,
            lateral_damping_ns_per_m: 0.5,
            wheel_jy_kgm2: ps.trolley_jwy_chi_consistent_kgm2,
            ..ps.trolley
        },
        [1.0, 0.0, 0.0],
        1e-4,
    )
    .expect("rigid");
    rigid.run_until(0.5, |_, _| {});
    vec![
        tyre_bits(tyre("A"), 2.0),
        tyre_bits(
            TyreSimConfig {
                friction: Some(Friction::fig_4_17()),
                ..tyre("A")
            },
            1.0,
        ),
        tyre_bits(
            TyreSimConfig {
                friction: Some(Friction {
                    method: SlidingMethod::Coupled,
                    ..Friction::rig()
                }),
                ..tyre("S3")
            },
            1.0,
        ),
        tyre_bits(
            TyreSimConfig {
                contact: ContactModel::Brush,
                ..tyre("I")
            },
            0.5,
        ),
        rigid.state.iter().map(|x| x.to_bits()).collect(),
    ]
}

/// Computes everything on this target.
pub fn compute() -> Golden {
    let charts = CHART_WINDOWS
        .iter()
        .map(|&(kind, v, l)| chart(kind, v, l))
        .collect();
    let roots = Presets::get()
        .table_4_2
        .iter()
        .map(|t| {
            let p = t.tyre.to_params(ModelKind::String).expect("preset");
            spectrum(&p, Region::default())
                .expect("spectrum")
                .roots
                .iter()
                .take(4)
                .map(|r| (r.re, r.im))
                .collect()
        })
        .collect();
    let p = ModelParams {
        zeta: 0.01,
        l: 2.5,
        ..ModelParams::new(ModelKind::String)
    };
    let crossings = row_crossings(&p.at(0.01, 2.5), 0.01, 0.6)
        .expect("row")
        .iter()
        .map(|c| (c.v, c.omega))
        .collect();
    let zeta_cr = rigid::zeta_cr(8.0, 0.203, 5.67, 0.01, 0.2).expect("ζ_cr");
    let psi_s = stationary::psi_s(&Presets::get().tyre("K").expect("K").tyre).expect("ψs");
    let plane = DimensionalPlane::rig(3.17);
    let rig_chart = StabilityChart::new_dimensional(plane, (0.0, 4.0), (0.0, 0.3), 24, 24)
        .expect("rig chart")
        .compute_all()
        .unstable;
    let rig_crossings = plane
        .row_crossings(0.04, (0.0, 1.0))
        .expect("rig row")
        .iter()
        .map(|c| (c.speed_m_per_s, c.frequency_ratio))
        .collect();
    let (surface, surface_values) = surface();
    Golden {
        charts,
        roots,
        crossings,
        rig_chart,
        rig_crossings,
        zeta_cr,
        psi_s,
        sims: sims(),
        orbit_b: orbit_b(),
        tyre_branch: tyre_branch(),
        sliding_branch: sliding_branch(),
        surface,
        surface_values,
    }
}

/// Counts identical; floating-point results equal to 1e-10 (relative).
pub fn assert_same(a: &Golden, b: &Golden) {
    assert_eq!(a.charts, b.charts, "chart counts differ");
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-10 * (1.0 + x.abs().max(y.abs()));
    assert_eq!(a.roots.len(), b.roots.len());
    for (ra, rb) in a.roots.iter().zip(&b.roots) {
        assert_eq!(ra.len(), rb.len());
        for (x, y) in ra.iter().zip(rb) {
            assert!(close(x.0, y.0) && close(x.1, y.1), "root {x:?} vs {y:?}");
        }
    }
    assert_eq!(a.crossings.len(), b.crossings.len());
    for (x, y) in a.crossings.iter().zip(&b.crossings) {
        assert!(
            close(x.0, y.0) && close(x.1, y.1),
            "crossing {x:?} vs {y:?}"
        );
    }
    assert_eq!(a.rig_chart, b.rig_chart, "rig chart counts differ");
    assert_eq!(a.rig_crossings.len(), b.rig_crossings.len());
    for (x, y) in a.rig_crossings.iter().zip(&b.rig_crossings) {
        assert!(
            close(x.0, y.0) && close(x.1, y.1),
            "rig crossing {x:?} vs {y:?}"
        );
    }
    assert!(close(a.zeta_cr, b.zeta_cr) && close(a.psi_s, b.psi_s));
    assert_eq!(a.sims.len(), b.sims.len());
    for (k, (x, y)) in a.sims.iter().zip(&b.sims).enumerate() {
        assert_eq!(x, y, "simulation {k} differs in its bits");
    }
    assert_eq!(a.orbit_b, b.orbit_b, "point B's orbit differs in its bits");
    assert_eq!(
        a.tyre_branch, b.tyre_branch,
        "the tyre row's branch differs in its bits"
    );
    assert_eq!(
        a.sliding_branch, b.sliding_branch,
        "the tyre row's sliding branch differs in its bits"
    );
    assert_eq!(
        a.surface, b.surface,
        "the boundary surfaces' structure differs"
    );
    assert_eq!(a.surface_values.len(), b.surface_values.len());
    for (x, y) in a.surface_values.iter().zip(&b.surface_values) {
        assert!(close(*x, *y), "a surface's number {x} vs {y}");
    }
}

/// A few of the seed's statements (run natively as `seed::statements`; tests/core/seed_linear.rs
/// asserts them in more detail).
pub fn seed_statements() {
    let z = rigid::zeta_cr(8.0, 0.203, 5.67, 0.01, 0.2).expect("ζ_cr");
    assert!((z - 0.117).abs() < 0.001, "ζ_cr = {z}");
    let est = Rigid {
        v: 8.0,
        zeta: 0.1,
        kappa: 0.203,
        chi: 5.67,
    }
    .zeta_cr_est();
    assert!((est - 0.132).abs() < 5e-4);
    let psi = stationary::psi_s(&Presets::get().tyre("K").expect("K").tyre).expect("ψs");
    assert!((psi - 0.718).abs() < 5e-4, "ψs = {psi}");
    let count = |n: &str| {
        let p = Presets::get()
            .tyre(n)
            .expect("preset")
            .tyre
            .to_params(ModelKind::String)
            .expect("params");
        spectrum(&p, Region::default()).expect("spectrum").unstable
    };
    assert!(count("A") > 0);
    assert_eq!(count("B"), 0);
    assert_eq!(count("J"), 0);
    assert_eq!(count("K") % 2, 1);
}
