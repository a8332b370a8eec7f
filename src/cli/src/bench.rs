//! `shimmy bench`: the timings, with a caller-supplied clock so that the same code runs
//! natively (std `Instant`) and in the browser (`performance.now()`, see tests/wasm_bench.rs).

use crate::model::{ModelKind, ModelParams};
use crate::stability::boundary::{BoundarySpec, boundaries};
use crate::stability::chart::{ChartSpec, StabilityChart};
use crate::stability::plane::DimensionalPlane;
use crate::stability::{Region, spectrum};

/// `shimmy bench`.
#[derive(clap::Args, Debug)]
pub struct BenchArgs {
    /// One repetition per figure instead of the best of 3.
    #[arg(long)]
    pub quick: bool,
    /// Only the periodic orbits' figures (chapter 3 and the tyre's orbits and branches).
    #[arg(long)]
    pub orbits: bool,
    /// Only the tyre's shooting figures (one orbit at mesh 100 and 400, the Fig 5.23 row's
    /// branch at mesh 20 and 100, pure rolling, and at mesh 100 with sliding).
    #[arg(long)]
    pub shooting: bool,
    /// Only the boundary surfaces' figures (Fig 4.5, and Fig 5.8 with four J_A+ surfaces).
    #[arg(long)]
    pub surfaces: bool,
}

/// One measured figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// What was measured.
    pub name: String,
    /// Milliseconds per run (best of the repetitions).
    pub ms: f64,
    /// A rate derived from it, if any (e.g. cells/s).
    pub rate: Option<(f64, &'static str)>,
}

/// The stretched string with ζ = 0.02, Σ = 2 (the benchmark point).
pub fn bench_params() -> ModelParams {
    ModelParams {
        zeta: 0.02,
        sigma: 2.0,
        ..ModelParams::new(ModelKind::String)
    }
}

fn best_of(reps: usize, now_ms: &dyn Fn() -> f64, mut f: impl FnMut() -> usize) -> (f64, usize) {
    let mut best = f64::INFINITY;
    let mut units = 0;
    for _ in 0..reps {
        let t0 = now_ms();
        units = f();
        best = best.min(now_ms() - t0);
    }
    (best, units)
}

/// The linear theory's and the simulations' figures; `quick` uses fewer repetitions.
pub fn run_linear(now_ms: &dyn Fn() -> f64, quick: bool) -> Vec<Figure> {
    let base = bench_params();
    let reps = if quick { 1 } else { 3 };
    let mut figs = Vec::new();
    for n in [100usize, 400] {
        let spec = ChartSpec {
            base,
            v_range: (0.0, 0.5),
            l_range: (0.0, 6.0),
            n_v: n,
            n_l: n,
        };
        let (ms, cells) = best_of(reps, now_ms, || {
            StabilityChart::new(&spec)
                .map(|c| c.compute_all().unstable.len() * n)
                .unwrap_or(0)
        });
        figs.push(Figure {
            name: format!("chart {n}x{n} exact counts (string ζ=0.02 Σ=2, V∈(0,0.5], L∈[0,6])"),
            ms,
            rate: Some((cells as f64 / ms * 1e3, "cells/s")),
        });
    }
    // the rig's (v, l) chart of Fig 5.10(b): every cell converted through J_A(l) (5.1) first
    let plane = DimensionalPlane::rig(3.17);
    let (ms, cells) = best_of(reps, now_ms, || {
        StabilityChart::new_dimensional(plane, (0.0, 4.0), (0.0, 0.3), 100, 100)
            .map(|c| c.compute_all().unstable.len() * 100)
            .unwrap_or(0)
    });
    figs.push(Figure {
        name: "rig chart 100x100 in (v, l), J_A+ = 3.17 (Fig 5.10b)".into(),
        ms,
        rate: Some((cells as f64 / ms * 1e3, "cells/s")),
    });
    let (ms, n) = best_of(reps, now_ms, || {
        plane.crossings((0.0, 4.0), (0.0, 0.3), 150).len()
    });
    figs.push(Figure {
        name: "rig chart crossings, 150 rows".into(),
        ms,
        rate: Some((n as f64, "crossings")),
    });
    let bspec = BoundarySpec::new(base, (0.0, 0.5), (0.0, 6.0));
    let (ms, n) = best_of(reps, now_ms, || {
        boundaries(&bspec)
            .map(|b| b.curves.iter().map(|c| c.points.len()).sum())
            .unwrap_or(0)
    });
    figs.push(Figure {
        name: "boundary curves ω ∈ (0, 8π] (same window)".into(),
        ms,
        rate: Some((n as f64, "points")),
    });
    let pts: Vec<ModelParams> = (0..20)
        .map(|k| base.at(0.05 + 0.02 * k as f64, 0.3 + 0.25 * k as f64))
        .collect();
    let (ms, nroots) = best_of(reps, now_ms, || {
        pts.iter()
            .filter_map(|p| spectrum(p, Region::default()).ok())
            .map(|s| s.roots.len())
            .sum()
    });
    figs.push(Figure {
        name: "roots in Re>−1, |Im|<60 (20 points)".into(),
        ms,
        rate: Some((nroots as f64 / ms * 1e3, "roots/s")),
    });
    figs.extend(simulation_figures(now_ms, reps));
    figs
}

/// The 15-speed sweep of Fig 5.23c's setting with sliding (rig, l = 0.3 m, J_A+ = 3.17 kg m²,
/// v = 0.2–0.9 m/s, up and down, mesh 100, no bisection).
fn bench_sweep_spec() -> crate::sim::sweep::SweepSpec {
    use crate::model::ModelKind;
    use crate::sim::sweep::SweepSpec;
    use crate::sim::tyre::{Friction, TyreSimConfig};
    let t = crate::model::presets::Presets::get()
        .rig
        .tyre(0.2, 0.3, 3.17);
    let base = TyreSimConfig {
        friction: Some(Friction::rig()),
        psi_dot0_rad_per_s: -0.1,
        ..TyreSimConfig::new(t)
    };
    let mut spec = SweepSpec::new(base, ModelKind::Steer, (0.2, 0.9), 15);
    spec.bisect = false;
    spec
}

/// The sweep of [`bench_sweep_spec`] stepped on one thread as the page without workers does;
/// once (it takes seconds). The rate is the simulated seconds.
pub fn sweep_figure(now_ms: &dyn Fn() -> f64) -> Figure {
    use crate::sim::sweep::SweepJob;
    let spec = bench_sweep_spec();
    let (ms, simulated) = best_of(1, now_ms, || match SweepJob::new(&spec) {
        Ok(mut job) => {
            while job.step() {}
            job.result()
                .points
                .iter()
                .map(|p| p.simulated_s)
                .sum::<f64>() as usize
        }
        Err(_) => 0,
    });
    Figure {
        name: "sweep 15 speeds up + down with sliding, Fig 5.23c setting, one thread".into(),
        ms,
        rate: Some((simulated as f64, "s simulated")),
    }
}

/// The same sweep's two parts (up, down) as the worker pool's tasks on two threads (issue 20);
/// none where there is one core (as in the page, whose pool the end-to-end run measures).
pub fn pooled_sweep_figure(now_ms: &dyn Fn() -> f64) -> Option<Figure> {
    use crate::job::{SweepPartTask, Task, TaskOutput, run_on_threads};
    use crate::sim::sweep::{SweepPart, SweepPiece};
    if std::thread::available_parallelism().map_or(1, |n| n.get()) < 2 {
        return None;
    }
    let spec = bench_sweep_spec();
    let (ms, simulated) = best_of(1, now_ms, || {
        let tasks = [SweepPart::Up, SweepPart::Down]
            .map(|part| {
                Task::SweepPart(SweepPartTask {
                    spec: spec.clone(),
                    part,
                })
            })
            .to_vec();
        run_on_threads(tasks, 2)
            .into_iter()
            .flatten()
            .map(|o| match o {
                TaskOutput::SweepPiece(SweepPiece::Leg(points)) => {
                    points.iter().map(|p| p.simulated_s).sum::<f64>()
                }
                _ => 0.0,
            })
            .sum::<f64>() as usize
    });
    Some(Figure {
        name: "sweep 15 speeds up + down with sliding, its two parts as pool tasks, 2 threads"
            .into(),
        ms,
        rate: Some((simulated as f64, "s simulated")),
    })
}

/// The 400² chart counted in 16-row bands as the worker pool counts them (issue 20), and Fig 3.8's
/// fold chart in its stages' parts, on 1, 2 and all threads (natively: in the page the bench has one thread; its pool is measured by the
/// end-to-end run).
pub fn pooled_figures(now_ms: &dyn Fn() -> f64, reps: usize) -> Vec<Figure> {
    use crate::job::{Task, run_on_threads};
    let threads = threads_list();
    let spec = ChartSpec {
        base: bench_params(),
        v_range: (0.0, 0.5),
        l_range: (0.0, 6.0),
        n_v: 400,
        n_l: 400,
    };
    let mut figs = Vec::new();
    for t in threads {
        let (ms, cells) = best_of(reps, now_ms, || {
            let Ok(mut chart) = StabilityChart::new(&spec) else {
                return 0;
            };
            let mut tasks = Vec::new();
            while let Some(b) = chart.next_band(16) {
                tasks.push(Task::ChartBand(b));
            }
            for out in run_on_threads(tasks, t).into_iter().flatten() {
                if let Some(o) = out.chart_band() {
                    chart.put_band(o);
                }
            }
            chart.rows_done() * 400
        });
        figs.push(Figure {
            name: format!(
                "chart 400x400 in 16-row tasks, {t} thread{}",
                if t == 1 { "" } else { "s" }
            ),
            ms,
            rate: Some((cells as f64 / ms * 1e3, "cells/s")),
        });
    }
    for t in threads_list() {
        let (ms, n) = best_of(reps, now_ms, || {
            crate::job::fold_chart_on_threads(
                crate::orbit::fold_chart::FoldChartSpec::fig_3_8(0.5),
                t,
            )
            .map_or(0, |c| c.folds.iter().map(|f| f.points.len()).sum())
        });
        figs.push(Figure {
            name: format!(
                "Fig 3.8 whole chart, b_l = 0.5, its stages' parts on {t} thread{}",
                if t == 1 { "" } else { "s" }
            ),
            ms,
            rate: Some((n as f64, "fold points")),
        });
    }
    figs.extend(pooled_locus_figures(now_ms, reps));
    figs
}

/// The page's root locus (the rig at J_A+ = 0, l = 0.03 m: Fig 5.15's row; 80 points, 4 roots,
/// |Im λ| < 20 up to f/f_n = 2) in the page's 8 bands of 10 points, on 1, 2 and all threads.
fn pooled_locus_figures(now_ms: &dyn Fn() -> f64, reps: usize) -> Vec<Figure> {
    use crate::job::{LocusBandTask, Task, TaskOutput, run_on_threads};
    use crate::stability::Region;
    use crate::stability::locus::{LocusLine, RootLocus};
    use crate::stability::plane::DimensionalPlane;
    let line = LocusLine::PlaneSpeed {
        plane: DimensionalPlane::rig(0.0),
        caster_m: 0.03,
    };
    let region = Region {
        im_max: 20.0,
        ..Region::default()
    };
    let locus = RootLocus::new(line, 0.05, 1.5, 80, 4, region).up_to_frequency_ratio(2.0);
    threads_list()
        .into_iter()
        .map(|t| {
            let (ms, n) = best_of(reps, now_ms, || {
                let tasks = (0..80)
                    .step_by(10)
                    .map(|first| Task::LocusBand(LocusBandTask::of(&locus, first, first + 10)))
                    .collect();
                run_on_threads(tasks, t)
                    .into_iter()
                    .flatten()
                    .map(|o| match o {
                        TaskOutput::LocusBand(b) => b.points.len(),
                        _ => 0,
                    })
                    .sum::<usize>()
            });
            Figure {
                name: format!(
                    "root locus, rig l = 0.03 m, 80 points in 10-point tasks, {t} thread{}",
                    if t == 1 { "" } else { "s" }
                ),
                ms,
                rate: Some((n as f64 / ms * 1e3, "points/s")),
            }
        })
        .collect()
}

/// 1, 2 and all threads (fewer where the machine has fewer).
fn threads_list() -> Vec<usize> {
    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut threads = vec![1, 2, all];
    threads.dedup();
    threads
}

/// Everything: [`run_linear`], the pooled chart, the periodic orbits' figures and the sweep with
/// sliding.
pub fn run(now_ms: &dyn Fn() -> f64, quick: bool) -> Vec<Figure> {
    let mut figs = run_linear(now_ms, quick);
    figs.extend(pooled_figures(now_ms, if quick { 1 } else { 3 }));
    figs.extend(orbit_figures(now_ms, if quick { 1 } else { 3 }));
    figs.extend(shooting_figures(now_ms, if quick { 1 } else { 3 }));
    figs.extend(surface_figures(now_ms, if quick { 1 } else { 3 }));
    figs.push(sweep_figure(now_ms));
    figs.extend(pooled_sweep_figure(now_ms));
    figs
}

/// The rigid wheel's periodic orbits (ch. 3): a 200-point branch from the Hopf point (v = 5 m/s,
/// b_l = 0.2 N s/m, continued in l), all orbits at point B, and the whole Fig 3.8 chart.
pub fn orbit_figures(now_ms: &dyn Fn() -> f64, reps: usize) -> Vec<Figure> {
    use crate::orbit::branches_job::BranchesJob;
    use crate::orbit::fold_chart::{FoldChartJob, FoldChartSpec};
    use crate::orbit::rigid::{RigidFamily, param};
    use crate::orbit::trolley::{EQUILIBRIUM, trolley};
    use crate::orbit::{BranchSettings, branch_from_hopf, find_hopf_points};
    let mut figs = Vec::new();
    let (ms, n) = best_of(reps, now_ms, || {
        let Ok(f) = RigidFamily::new(trolley(5.0, 0.05, 0.2, 100.0)) else {
            return 0;
        };
        let Ok(hs) = find_hopf_points(&f, &EQUILIBRIUM, param::L, (0.005, 3.0), 60) else {
            return 0;
        };
        let mut s = BranchSettings::new(param::L, (0.005, 3.0));
        s.max_points = 200;
        match hs
            .first()
            .map(|h| branch_from_hopf(&f, &EQUILIBRIUM, h, 0.01, s))
        {
            Some(Ok(mut b)) => {
                b.run();
                b.points.len()
            }
            _ => 0,
        }
    });
    figs.push(Figure {
        name: "rigid-wheel branch from the Hopf point, v = 5 m/s, b_l = 0.2, in l".into(),
        ms,
        rate: Some((n as f64, "points")),
    });
    let (ms, n) = best_of(reps, now_ms, || {
        BranchesJob::new(trolley(3.0, 0.1, 0.5, 100.0), param::L, 0.001, 0.3, 600)
            .map(|mut j| {
                while j.step() {}
                j.cycles_here().len()
            })
            .unwrap_or(0)
    });
    figs.push(Figure {
        name: "all periodic orbits at point B (branches in l + simulations)".into(),
        ms,
        rate: Some((n as f64, "orbits")),
    });
    // the fold curves (Hopf boundary, seed branches, refined folds, traced curves), then the
    // whole chart (with the bistable region's columns, classified by simulation)
    let mut folds_ms = f64::INFINITY;
    let (ms, n) = best_of(reps, now_ms, || {
        let t0 = now_ms();
        let Ok(mut j) = FoldChartJob::new(FoldChartSpec::fig_3_8(0.5)) else {
            return 0;
        };
        while !j.folds_done() && j.step() {}
        folds_ms = folds_ms.min(now_ms() - t0);
        let n = j.chart().folds.iter().map(|f| f.points.len()).sum();
        while j.step() {}
        n
    });
    figs.push(Figure {
        name: "Fig 3.8 fold curves (Hopf boundary, seed branches, folds traced), b_l = 0.5".into(),
        ms: folds_ms,
        rate: Some((n as f64, "fold points")),
    });
    figs.push(Figure {
        name: "Fig 3.8 whole chart (the above and the bistable region), b_l = 0.5".into(),
        ms,
        rate: Some((FoldChartSpec::fig_3_8(0.5).columns as f64, "region columns")),
    });
    figs.push(sense_figure(now_ms, false));
    figs.push(sense_figure(now_ms, true));
    figs
}

/// The senses of 10 points of a string tyre chart's Hopf curves (ζ = 0.01, Σ = 2, V 0.3–0.6,
/// L 2–5.5, the upper island's edge with its Bautin point), mesh 40, one after the other: l₁ at
/// mesh 40 and 80 per point (the page's step), and with `check_orbit` also the branch's orbit at
/// A_ψ ≈ 0.04 rad (the CLI's); the rate is the time per point.
fn sense_figure(now_ms: &dyn Fn() -> f64, check_orbit: bool) -> Figure {
    use crate::orbit::chart_sense::{ChartSenseSpec, sense_at, sense_marks};
    let base = ModelParams {
        zeta: 0.01,
        sigma: 2.0,
        ..ModelParams::new(ModelKind::String)
    };
    let spec = ChartSenseSpec {
        mesh: 40,
        check_orbit,
        ..ChartSenseSpec::new(base, (0.3, 0.6), (2.0, 5.5), 10)
    };
    let (ms, n) = best_of(1, now_ms, || {
        let Ok(mut pts) = sense_marks(&spec) else {
            return 0;
        };
        let mut n = 0;
        for p in pts.iter_mut() {
            if sense_at(&spec, p).is_ok() && p.sense.is_some() {
                n += 1;
            }
        }
        n
    });
    Figure {
        name: format!(
            "tyre chart senses, 10 points, mesh 40, one thread: l1 at 40 and 80{}",
            if check_orbit {
                " + the branch's check orbit (the CLI's)"
            } else {
                " (the page's step)"
            }
        ),
        ms,
        rate: Some((n as f64, "points")),
    }
}

/// The orbit branches of the Fig 5.23 row (issues 10, 21): the rig's contact line at `mesh`,
/// l = 0.3 m, J_A+ = 3.17 kg m², pure rolling, v over 0.2–0.9 m/s, [`HopfBranches`] run to its end
/// (one branch through five folds from the lower Hopf speed to the upper); once. Newton–Picard
/// shooting on frozen steps (`orbit::dominant`): ≈ 1 s at mesh 20, 9 s at mesh 100 natively.
///
/// [`HopfBranches`]: crate::orbit::hopf_branches::HopfBranches
fn tyre_row_figure(now_ms: &dyn Fn() -> f64, mesh: usize) -> Figure {
    let (ms, n) = best_of(1, now_ms, || match tyre_row_job(mesh) {
        Ok(job) => job.run().0.iter().map(|b| b.points.len()).sum(),
        Err(_) => 0,
    });
    tyre_row_result(mesh, ms, n)
}

/// The stepped job of [`tyre_row_figure`] (the browser's bench steps it and lets the page
/// breathe between steps: the whole branch at mesh 100 blocks it for longer than its test
/// runner waits).
pub fn tyre_row_job(
    mesh: usize,
) -> Result<crate::orbit::hopf_branches::HopfBranches<crate::orbit::tyre::TyreFamily>, String> {
    use crate::orbit::tyre::{long_branch_settings, param};
    use crate::orbit::tyre_cycles::{hopf_branches, rig_pure_rolling};
    let cfg = rig_pure_rolling(0.2, 0.3, 3.17, mesh);
    hopf_branches(&cfg, long_branch_settings(param::V, (0.2, 0.9), 400)).map_err(|e| e.0)
}

/// The figure of [`tyre_row_figure`] from its time and its points.
pub fn tyre_row_result(mesh: usize, ms: f64, points: usize) -> Figure {
    Figure {
        name: format!("tyre orbit branches of the Fig 5.23 row, pure rolling, mesh {mesh}"),
        ms,
        rate: Some((points as f64, "points")),
    }
}

/// One tyre orbit at `mesh` (issues 10, 21): Newton–Picard shooting on frozen steps at Table 4.2
/// point A from the simulation's state after 24 s (the simulation is not timed); the rate is the
/// orbits solved (1 or 0).
pub fn tyre_orbit_figure(now_ms: &dyn Fn() -> f64, reps: usize, mesh: usize) -> Figure {
    use crate::orbit::tyre::TyreFamily;
    use crate::orbit::tyre_cycles::{SETTLED_ORBIT_NEWTON, simulated_start};
    use crate::orbit::{FlowSettings, solve_orbit};
    let name =
        format!("one tyre orbit at mesh {mesh} (point A, shooting from the simulated state)");
    let cfg =
        crate::model::presets::Presets::get()
            .tyre("A")
            .map(|p| crate::sim::tyre::TyreSimConfig {
                mesh,
                ..crate::sim::tyre::TyreSimConfig::new(p.tyre)
            });
    let start = cfg
        .as_ref()
        .and_then(|c| Some((TyreFamily::new(c).ok()?, simulated_start(c, 24.0).ok()??)));
    let Some((f, (x0, period))) = start else {
        return Figure {
            name,
            ms: f64::NAN,
            rate: None,
        };
    };
    let (ms, ok) = best_of(reps, now_ms, || {
        usize::from(
            solve_orbit(
                &f,
                &x0,
                period,
                &FlowSettings::default(),
                &SETTLED_ORBIT_NEWTON,
            )
            .is_ok(),
        )
    });
    Figure {
        name,
        ms,
        rate: Some((ok as f64, "orbits")),
    }
}

/// Issue 21's figures: one tyre orbit at mesh 100 and 400, the Fig 5.23 row's branch at mesh 20
/// and 100 (the page's meshes), and the row's sliding branch at mesh 100.
pub fn shooting_figures(now_ms: &dyn Fn() -> f64, reps: usize) -> Vec<Figure> {
    vec![
        tyre_orbit_figure(now_ms, reps, 100),
        tyre_orbit_figure(now_ms, reps, 400),
        tyre_row_figure(now_ms, 20),
        tyre_row_figure(now_ms, 100),
        sliding_row_figure(now_ms),
    ]
}

/// The sliding branch of the Fig 5.23 row (issue 21): the rig at l = 0.3 m, J_A+ = 3.17 kg m²,
/// the rig's friction (split), mesh 100, from the cycle settled at 0.5 m/s over 0.2–0.9 m/s
/// (`orbit::sliding_branch`; the 40 s settling run included); once.
fn sliding_row_figure(now_ms: &dyn Fn() -> f64) -> Figure {
    let (ms, n) = best_of(1, now_ms, || match sliding_row_branch() {
        Ok(mut b) => b.run().map_or(0, |r| r.points.len()),
        Err(_) => 0,
    });
    sliding_row_result(ms, n)
}

/// The stepped branch of [`sliding_row_figure`] (the browser's bench steps it).
pub fn sliding_row_branch() -> Result<crate::orbit::sliding_branch::SlidingBranch, String> {
    use crate::orbit::sliding_branch::{SlidingBranch, fig_5_23_spec};
    SlidingBranch::new(fig_5_23_spec(200)).map_err(|e| e.0)
}

/// The figure of [`sliding_row_figure`] from its time and its points.
pub fn sliding_row_result(ms: f64, points: usize) -> Figure {
    Figure {
        name: "tyre orbit branch of the Fig 5.23 row, sliding, mesh 100".into(),
        ms,
        rate: Some((points as f64, "points")),
    }
}

/// The boundary surfaces of Fig 4.5 (the brush tyre, V 0–0.3, L 0–5, ζ 0–0.1, 41 slices) and of
/// Fig 5.8 (the steer model at the rig's Σ, K, B, V 0–8, L 0–8, ζ 0–0.1, 41 slices, with the four
/// J_A+ = 0, 0.25, 1, 3 kg m² parameter surfaces and their intersections), each with its slices'
/// 20 × 20 count cells and regions; the rate is the vertices.
pub fn surface_figures(now_ms: &dyn Fn() -> f64, reps: usize) -> Vec<Figure> {
    [SurfaceFigure::Fig45, SurfaceFigure::Fig58]
        .into_iter()
        .map(|f| {
            let (ms, n) = best_of(reps, now_ms, || match surface_job(f) {
                Ok(b) => surface_vertices(&b.run()),
                Err(_) => 0,
            });
            surface_result(f, ms, n)
        })
        .collect()
}

/// The two surface figures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SurfaceFigure {
    /// Fig 4.5.
    Fig45,
    /// Fig 5.8 with four J_A+.
    Fig58,
}

/// The stepped computation of a surface figure (the browser's bench steps it).
pub fn surface_job(f: SurfaceFigure) -> Result<crate::stability::surface::SurfaceBuilder, String> {
    use crate::stability::surface::{SurfaceBuilder, SurfaceSpec};
    let spec = match f {
        SurfaceFigure::Fig45 => SurfaceSpec::fig_4_5(),
        SurfaceFigure::Fig58 => SurfaceSpec::fig_5_8(&[0.0, 0.25, 1.0, 3.0]),
    };
    SurfaceBuilder::new(spec).map_err(|e| e.to_string())
}

/// The vertices of every mesh.
pub fn surface_vertices(s: &crate::stability::surface::Surfaces) -> usize {
    s.meshes.iter().map(|m| m.vertices.len()).sum()
}

/// The figure of a surface computation from its time and its vertices.
pub fn surface_result(f: SurfaceFigure, ms: f64, vertices: usize) -> Figure {
    Figure {
        name: match f {
            SurfaceFigure::Fig45 => {
                "surfaces Fig 4.5: brush, V 0–0.3, L 0–5, ζ 0–0.1, 41 slices (+ counts)".into()
            }
            SurfaceFigure::Fig58 => {
                "surfaces Fig 5.8: rig's steer model, ζ 0–0.1, 41 slices, 4 J_A+ surfaces".into()
            }
        },
        ms,
        rate: Some((vertices as f64, "vertices")),
    }
}

/// Simulated seconds per wall second of the string model at Table 4.2 point A from the seed's kick
/// (4 s at 100 mesh intervals, 1 s at 400: short enough that the browser stays responsive), pure
/// rolling and with sliding (Fig 4.17's friction, split and coupled).
fn simulation_figures(now_ms: &dyn Fn() -> f64, reps: usize) -> Vec<Figure> {
    use crate::model::presets::Presets;
    use crate::sim::tyre::{Friction, SlidingMethod, TyreSim, TyreSimConfig};
    let Some(a) = Presets::get().tyre("A") else {
        return Vec::new();
    };
    let mut figs = Vec::new();
    let cases: [(&str, Option<SlidingMethod>); 3] = [
        ("pure rolling", None),
        ("sliding, split", Some(SlidingMethod::Split)),
        ("sliding, coupled", Some(SlidingMethod::Coupled)),
    ];
    for (label, method) in cases {
        for (mesh, t_sim) in [(100usize, 4.0), (400, 1.0)] {
            let cfg = TyreSimConfig {
                mesh,
                friction: method.map(|m| Friction {
                    method: m,
                    ..Friction::fig_4_17()
                }),
                ..TyreSimConfig::new(a.tyre)
            };
            let (ms, steps) = best_of(reps, now_ms, || match TyreSim::new(cfg) {
                Ok(mut sim) => {
                    sim.advance(t_sim, || true);
                    sim.step_counts().1 as usize
                }
                Err(_) => 0,
            });
            figs.push(Figure {
                name: format!(
                    "simulate string A {t_sim} s, {label}, mesh {mesh} ({steps} sub-steps)"
                ),
                ms,
                rate: Some((t_sim / (ms * 1e-3), "× real time")),
            });
        }
    }
    figs
}

/// Formats the figures as a table.
pub fn format(figs: &[Figure], label: &str) -> String {
    let mut s = format!("shimmy bench ({label})\n");
    for f in figs {
        let rate = f
            .rate
            .map_or(String::new(), |(r, u)| format!("  ({r:.0} {u})"));
        s.push_str(&format!("{:>10.2} ms  {}{}\n", f.ms, f.name, rate));
    }
    s
}
