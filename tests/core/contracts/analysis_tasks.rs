//! The nonlinear analyses as worker tasks (issue 20): the tyre's orbit branches streamed as
//! JSON updates while they run add up to the branches one thread computes, bit for bit (the
//! Floquet multipliers too); the fold chart of Fig 3.8 with each stage's parts through messages,
//! in reverse order (as a pool may finish them), equals the chart computed on one thread; a sweep's
//! directions run as chains of chunks through messages, each from the one before's end state, equal
//! the sweep computed on one thread (for any chunk size); a sweep point of a diverged speed (NaN amplitude) crosses a message as NaN;
//! bad inputs get a typed error back.

use shimmy_core::job::{JobError, SweepLegTask, SweepPartTask, Task, TaskOutput, TyreBranchesTask};
use shimmy_core::orbit::branch_curve::{BranchCurve, BranchCurves};
use shimmy_core::orbit::fold_chart::{
    FoldChartJob, FoldChartPlan, FoldChartSpec, FoldPart, FoldPartTask, FoldStage,
};
use shimmy_core::orbit::tyre::{long_branch_settings, param};
use shimmy_core::orbit::tyre_cycles::{hopf_branches, rig_pure_rolling};
use shimmy_core::sim::sweep::{
    Direction, LegCarry, SweepJob, SweepPart, SweepPiece, SweepPoint, SweepResult, SweepSpec,
};
use shimmy_wire::{JsonTaskRun, reply_of_json, run_json, task_json};

/// The Fig 5.23 row (l = 0.3 m, J_A+ = 3.17 kg m²) at a coarse mesh, 40 points per branch.
fn row_task() -> TyreBranchesTask {
    TyreBranchesTask {
        config: rig_pure_rolling(0.2, 0.3, 3.17, 8),
        range_m_per_s: (0.2, 0.9),
        max_points: 40,
    }
}

#[test]
fn branches_streamed_as_updates_add_up_to_the_branches_computed_here() {
    let t = row_task();
    let settings = long_branch_settings(param::V, t.range_m_per_s, t.max_points);
    let (direct, _) = hopf_branches(&t.config, settings).expect("a job").run();
    let direct: Vec<BranchCurve> = direct.iter().map(BranchCurve::from).collect();
    assert!(!direct.is_empty() && direct[0].points.len() > 10);
    assert!(direct[0].points.iter().all(|p| !p.multipliers.is_empty()));
    // stepped as a worker steps it, an update read back from JSON every few steps
    let mut run = JsonTaskRun::new(&task_json(&Task::TyreBranches(t)));
    let mut curves = BranchCurves::default();
    let (mut steps, mut updates) = (0usize, 0usize);
    loop {
        let going = run.step();
        steps += 1;
        if steps.is_multiple_of(7) || !going {
            match reply_of_json(&run.reply()) {
                Ok(TaskOutput::TyreBranches(u)) => curves.apply(u),
                other => panic!("not branches: {other:?}"),
            }
            updates += 1;
        }
        if !going {
            break;
        }
        assert!(steps < 1_000_000);
    }
    eprintln!(
        "{steps} steps, {updates} updates, {} points",
        curves.points()
    );
    assert!(updates > 5);
    assert_eq!(curves.curves.len(), direct.len());
    for (k, (a, b)) in curves.curves.iter().zip(&direct).enumerate() {
        assert_eq!(a.points.len(), b.points.len(), "branch {k}'s points");
        for (i, (p, q)) in a.points.iter().zip(&b.points).enumerate() {
            assert!(
                p == q,
                "branch {k}, point {i}: {:?} vs {:?}; {} vs {} multipliers",
                p.params,
                q.params,
                p.multipliers.len(),
                q.multipliers.len()
            );
        }
        assert_eq!((&a.events, &a.end), (&b.events, &b.end), "branch {k}");
    }
    assert_eq!(curves.hopf_values.len(), 2, "{:?}", curves.hopf_values);
}

#[test]
fn the_fold_chart_through_messages_equals_the_chart_computed_here() {
    use shimmy_core::orbit::rigid::param;
    let spec = FoldChartSpec {
        columns: 12,
        seed_columns: 4,
        ..FoldChartSpec::fig_3_8(0.5)
    };
    let here = FoldChartJob::new(spec).expect("a job").run();
    assert!(!here.hopf.is_empty() && !here.folds.is_empty() && !here.bistable.is_empty());
    let mut plan = FoldChartPlan::new(spec, (param::V, param::L));
    let mut stages = Vec::new();
    while plan.stage() != FoldStage::Done {
        stages.push(plan.stage());
        let parts = plan.parts();
        // the parts run last first, each through a message; joined in the parts' order
        let mut outputs: Vec<_> = parts
            .into_iter()
            .enumerate()
            .rev()
            .map(|(k, part)| {
                let task = Task::FoldPart(FoldPartTask { spec, part });
                match reply_of_json(&run_json(&task_json(&task))) {
                    Ok(TaskOutput::FoldPart(o)) => (k, o),
                    other => panic!("not a fold chart part: {other:?}"),
                }
            })
            .collect();
        outputs.sort_by_key(|(k, _)| *k);
        plan.finish_stage(outputs.into_iter().map(|(_, o)| o).collect());
    }
    assert_eq!(
        stages,
        [FoldStage::Seeds, FoldStage::Trace, FoldStage::Region]
    );
    assert_eq!(plan.chart(), &here);
}

/// A 6-speed sweep of the Fig 5.23 row (l = 0.3 m, J_A+ = 3.17 kg m²) at mesh 20, with its
/// bisections: cycles, decays and the hand-overs between them.
fn row_sweep() -> SweepSpec {
    SweepSpec::new(
        rig_pure_rolling(0.3, 0.3, 3.17, 20),
        shimmy_core::model::ModelKind::Steer,
        (0.3, 0.8),
        6,
    )
}

/// Runs `direction` of `spec` as a chain of chunks of `size` speeds, each a task through JSON
/// messages started from the one before's hand-over; the direction's points.
fn chained(spec: &SweepSpec, direction: Direction, size: usize) -> Vec<SweepPoint> {
    let (mut points, mut carry, mut from) = (Vec::new(), None::<LegCarry>, 0);
    while from < spec.n {
        let to = (from + size).min(spec.n);
        let task = Task::SweepLeg(SweepLegTask {
            spec: spec.clone(),
            direction,
            from,
            to,
            carry: carry.take(),
        });
        match reply_of_json(&run_json(&task_json(&task))) {
            Ok(TaskOutput::SweepLeg(piece)) => {
                assert!(piece.done && piece.points.len() == to - from, "{piece:?}");
                points.extend(piece.points);
                carry = piece.carry;
            }
            other => panic!("chunk {from}..{to}: {other:?}"),
        }
        from = to;
    }
    points
}

#[test]
fn a_sweep_run_in_chained_chunks_through_messages_equals_the_sweep_computed_here() {
    let spec = row_sweep();
    let job = SweepJob::new(&spec).expect("a sweep");
    let linear = job.linear().to_vec();
    let parts = job.parts().to_vec();
    // (compared as Debug text: floats printed exactly, NaN equal to NaN)
    let here = format!("{:?}", job.run());
    for size in [1, 2, 4] {
        let pieces: Vec<SweepPiece> = parts
            .iter()
            .map(|&part| match part {
                SweepPart::Up => SweepPiece::Leg(chained(&spec, Direction::Up, size)),
                SweepPart::Down => SweepPiece::Leg(chained(&spec, Direction::Down, size)),
                SweepPart::Edge(_) => {
                    let t = Task::SweepPart(SweepPartTask {
                        spec: spec.clone(),
                        part,
                    });
                    match reply_of_json(&run_json(&task_json(&t))) {
                        Ok(TaskOutput::SweepPiece(p)) => p,
                        other => panic!("{part:?}: {other:?}"),
                    }
                }
            })
            .collect();
        let pooled = SweepResult::assemble(linear.clone(), &pieces);
        assert!(
            pooled.points.iter().any(|p| p.outcome == "cycle")
                && pooled.points.iter().any(|p| p.outcome == "decayed"),
            "the row has cycles and decays: {:?}",
            pooled.points
        );
        assert_eq!(format!("{pooled:?}"), here, "chunks of {size}");
    }
}

#[test]
fn a_diverged_sweep_speed_crosses_a_message_as_nan() {
    let p = SweepPoint {
        v_m_per_s: 0.5,
        l_m: 0.3,
        direction: Direction::Down,
        amplitude_psi_rad: f64::NAN,
        frequency_hz: None,
        mean_sliding_power_w: f64::INFINITY,
        settled: false,
        outcome: "diverged",
        note: Some("|ψ| reached π/2".into()),
        simulated_s: 3.25,
    };
    let json = serde_json::to_string(&p).expect("written");
    let back: SweepPoint = serde_json::from_str(&json).expect("read back");
    assert!(back.amplitude_psi_rad.is_nan() && back.mean_sliding_power_w == f64::INFINITY);
    assert_eq!((back.outcome, back.simulated_s), ("diverged", 3.25));
    assert!(serde_json::from_str::<SweepPoint>(&json.replace("diverged", "exploded")).is_err());
}

#[test]
fn bad_analysis_inputs_get_a_typed_error() {
    let bad = |t: Task| match reply_of_json(&run_json(&task_json(&t))) {
        Err(JobError::BadInput(why)) => why,
        other => panic!("{t:?} gave {other:?}"),
    };
    let mut t = row_task();
    t.config.mesh = 5000;
    assert!(bad(Task::TyreBranches(t)).contains("mesh"));
    let mut t = row_task();
    t.range_m_per_s = (0.9, 0.2);
    assert!(bad(Task::TyreBranches(t)).contains("range"));
    // NaN has no JSON form: the message carries null, which is not a task
    let mut t = row_task();
    t.range_m_per_s = (f64::NAN, 0.9);
    assert!(bad(Task::TyreBranches(t)).starts_with("not a task"));
    let mut t = row_task();
    t.max_points = 0;
    assert!(bad(Task::TyreBranches(t)).contains("points"));
    let mut t = row_task();
    t.config.friction = Some(shimmy_core::sim::tyre::Friction::rig());
    assert!(bad(Task::TyreBranches(t)).contains("pure rolling"));
    let spec = shimmy_core::sim::sweep::SweepSpec::new(
        rig_pure_rolling(0.3, 0.3, 3.17, 20),
        shimmy_core::model::ModelKind::Steer,
        (0.3, 0.8),
        6,
    );
    let why = bad(Task::SweepPart(SweepPartTask {
        spec: spec.clone(),
        part: SweepPart::Edge(2.0),
    }));
    assert!(why.contains("outside"), "{why}");
    let mut s = spec;
    s.n = 10_000;
    assert!(
        bad(Task::SweepPart(SweepPartTask {
            spec: s,
            part: SweepPart::Up
        }))
        .contains("speeds")
    );
    let chunk = |from: usize, to: usize, carry: Option<LegCarry>| {
        Task::SweepLeg(SweepLegTask {
            spec: row_sweep(),
            direction: Direction::Up,
            from,
            to,
            carry,
        })
    };
    for (from, to) in [(0, 7), (3, 3), (5, 2)] {
        let why = bad(chunk(from, to, None));
        assert!(why.contains("outside"), "{from}..{to}: {why}");
    }
    let short = LegCarry {
        psi_rad: 0.1,
        psi_dot_rad_per_s: 0.0,
        q_m: vec![0.0; 5],
        decayed: false,
    };
    let why = bad(chunk(1, 2, Some(short)));
    assert!(why.contains("21 node values"), "{why}");
    let fold = |spec: FoldChartSpec, part: FoldPart| Task::FoldPart(FoldPartTask { spec, part });
    let fig = FoldChartSpec::fig_3_8(0.5);
    let backwards = FoldChartSpec {
        v_m_per_s: (8.0, 0.05),
        ..fig
    };
    let why = bad(fold(backwards, FoldPart::Seed { column: 0 }));
    assert!(why.contains("fold chart window"), "{why}");
    for part in [
        FoldPart::Seed { column: 4 },
        FoldPart::Hopf { from: 3, to: 41 },
        FoldPart::Region {
            from: 0,
            to: 5,
            cuts: vec![Vec::new(); 4],
        },
        FoldPart::Trace {
            points: vec![shimmy_core::orbit::fold::FoldPoint {
                params: vec![1.0, 0.05],
                period_s: 1.0,
                x0: vec![0.0; 4],
            }],
        },
    ] {
        let why = bad(fold(fig, part.clone()));
        assert!(why.contains("does not fit"), "{part:?}: {why}");
    }
}

/// The rigid wheel's diagram at Fig 3.8's point B (v = 3 m/s, l = 0.1 m, b_l = 0.5 N s/m, in v
/// over 0.05–8 m/s) streamed as JSON updates adds up to the branches and orbits computed here.
#[test]
fn the_rigid_diagram_streamed_adds_up_to_the_one_computed_here() {
    use shimmy_core::job::RigidBranchesTask;
    use shimmy_core::orbit::branches_job::BranchesJob;
    use shimmy_core::orbit::rigid::param;
    use shimmy_core::orbit::trolley::trolley;
    let t = trolley(3.0, 0.1, 0.5, 100.0);
    let mut direct = BranchesJob::new(t, param::V, 0.05, 8.0, 120).expect("a job");
    while direct.step() {}
    let want: Vec<BranchCurve> = direct.branches().iter().map(BranchCurve::from).collect();
    let task = Task::RigidBranches(RigidBranchesTask {
        trolley: t,
        param: param::V,
        range: (0.05, 8.0),
        max_points: 120,
    });
    let mut run = JsonTaskRun::new(&task_json(&task));
    let mut curves = BranchCurves::default();
    let mut cycles = None;
    let mut steps = 0usize;
    loop {
        let going = run.step();
        steps += 1;
        if steps.is_multiple_of(5) || !going {
            match reply_of_json(&run.reply()) {
                Ok(TaskOutput::RigidBranches(u)) => {
                    curves.apply(u.branches);
                    cycles = cycles.or(u.cycles);
                }
                other => panic!("not the diagram: {other:?}"),
            }
        }
        if !going {
            break;
        }
        assert!(steps < 1_000_000);
    }
    assert!(!want.is_empty());
    assert_eq!(curves.curves, want);
    let cycles = cycles.expect("the orbits at the point, with the last report");
    assert_eq!(cycles, direct.cycles_here());
    assert!(cycles.iter().any(|(_, r)| r.stable), "{cycles:?}");
}
