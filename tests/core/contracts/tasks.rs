//! The worker pool's tasks (issue 20): a chart's rows and a chart's sense points sent as JSON
//! messages and worked on elsewhere come back equal, bit for bit, to what one thread computes; a
//! message that is not a task gets a typed error back, never a panic.

use crate::common::charts::*;
use shimmy_core::job::{JobError, Task, TaskOutput};
use shimmy_core::model::ModelKind;
use shimmy_core::stability::chart::StabilityChart;
use shimmy_core::stability::plane::DimensionalPlane;
use shimmy_wire::{reply_of_json, run_json, task_json};

/// Every band of `chart` through the JSON round trip of a worker message, put back in.
fn through_messages(mut chart: StabilityChart, rows_per_band: usize) -> StabilityChart {
    let mut bands = Vec::new();
    while let Some(b) = chart.next_band(rows_per_band) {
        bands.push(b);
    }
    // answered out of order, as a pool may
    for band in bands.into_iter().rev() {
        let reply = run_json(&task_json(&Task::ChartBand(band)));
        match reply_of_json(&reply) {
            Ok(TaskOutput::ChartBand(out)) => chart.put_band(out),
            Ok(other) => panic!("not a band: {other:?}"),
            Err(e) => panic!("a band failed: {e}"),
        }
    }
    assert!(chart.is_complete());
    chart
}

#[test]
fn a_chart_counted_in_bands_through_messages_equals_the_one_thread_chart() {
    // an irregular window (axis values with long decimal expansions) and band sizes that do not
    // divide the rows
    let s = spec(
        ModelKind::String,
        0.013,
        (0.0123, 0.4567),
        (0.0, 5.4321),
        37,
    );
    let single = StabilityChart::new(&s).unwrap().compute_all();
    for rows in [1, 5, 37] {
        let pooled = through_messages(StabilityChart::new(&s).unwrap(), rows);
        assert_eq!(pooled.unstable, single.unstable, "bands of {rows} rows");
    }
    let rig = DimensionalPlane::rig(3.17);
    let chart = || StabilityChart::new_dimensional(rig, (0.05, 4.0), (0.0, 0.3), 23, 19).unwrap();
    let single = chart().compute_all();
    assert_eq!(through_messages(chart(), 4).unstable, single.unstable);
}

#[test]
fn a_message_that_is_not_a_task_gets_a_typed_error() {
    for bad in ["", "{}", "nonsense", "{\"ChartBand\":{\"v_axis\":[1]}}"] {
        match reply_of_json(&run_json(bad)) {
            Err(JobError::BadInput(why)) => assert!(why.starts_with("not a task"), "{why}"),
            other => panic!("{bad:?} gave {other:?}"),
        }
    }
    // a well-formed band of absurd size or with NaN coordinates is refused by its check
    let s = spec(ModelKind::String, 0.02, (0.0, 0.5), (0.0, 6.0), 4);
    let mut c = StabilityChart::new(&s).unwrap();
    let mut band = c.next_band(4).unwrap();
    band.v_axis = vec![0.1; 5000];
    assert!(matches!(
        Task::ChartBand(band.clone()).run(),
        Err(JobError::BadInput(_))
    ));
    band.v_axis = vec![f64::NAN; 4];
    let json = task_json(&Task::ChartBand(band));
    assert!(matches!(
        reply_of_json(&run_json(&json)),
        Err(JobError::BadInput(_))
    ));
}

/// Sense points of the string tyre's chart (ζ = 0.01, Σ = 2, mesh 20) through task messages:
/// the same Hopf points, senses and l₁ to the bit as [`SenseTarget::sense`] here, an error as its
/// sentence.
#[test]
fn sense_points_through_messages_equal_the_one_thread_senses() {
    use shimmy_core::job::{SenseMark, SensePointTask, SenseTarget};
    use shimmy_core::model::ModelParams;
    use shimmy_core::orbit::chart_sense::ChartSenseSpec;
    let base = ModelParams {
        zeta: 0.01,
        sigma: 2.0,
        ..ModelParams::new(ModelKind::String)
    };
    let target = SenseTarget::Chart(ChartSenseSpec {
        mesh: 20,
        check_orbit: false,
        ..ChartSenseSpec::new(base, (0.01, 0.5), (0.0, 6.0), 3)
    });
    let mut marks = target.marks().unwrap();
    // and one mark far off its curve: no Hopf point near it
    let mut off = marks[0].clone();
    off.v *= 3.0;
    marks.push(off);
    let mut sensed = 0;
    for mark in &marks {
        let mut here = mark.clone();
        let here_err = target.sense(&mut here).err();
        let task = Task::Sense(SensePointTask {
            target,
            mark: SenseMark::of(mark),
        });
        let Ok(TaskOutput::Sense(r)) = reply_of_json(&run_json(&task_json(&task))) else {
            panic!("no sense result");
        };
        let mut there = mark.clone();
        r.apply(&mut there);
        assert_eq!(
            there.hopf_value.map(f64::to_bits),
            here.hopf_value.map(f64::to_bits)
        );
        assert_eq!(there.sense, here.sense);
        assert_eq!(
            there.summary.as_ref().map(|s| s.l1.to_bits()),
            here.summary.as_ref().map(|s| s.l1.to_bits())
        );
        assert_eq!(there.summary, here.summary);
        assert_eq!(
            there.error.map(|e| e.to_string()),
            here_err.map(|e| e.to_string())
        );
        sensed += usize::from(here.sense.is_some());
    }
    assert!(sensed >= 2, "{sensed} of {} points sensed", marks.len());
}

/// What follows the senses, through messages: the Bautin points between the sensed points of
/// the string's chart (ζ = 0.01, Σ = 2, where both senses occur) and one sensed point's branch to
/// its folds come back from their tasks equal, bit for bit, to the searches run to their end here
/// ([`bautin_points`], [`BranchScan`] stepped and finished), the points having crossed as their
/// marks and senses.
#[test]
fn the_bautin_search_and_a_zone_branch_through_messages_equal_the_ones_run_here() {
    use shimmy_core::job::{
        BautinTask, SenseMark, SensePointTask, SenseTarget, SensedMark, ZoneBranchTask,
    };
    use shimmy_core::model::ModelParams;
    use shimmy_core::orbit::bautin::bautin_points;
    use shimmy_core::orbit::chart_sense::{ChartSenseSpec, chart_senses};
    let base = ModelParams {
        zeta: 0.01,
        sigma: 2.0,
        ..ModelParams::new(ModelKind::String)
    };
    let spec = ChartSenseSpec {
        mesh: 20,
        check_orbit: false,
        ..ChartSenseSpec::new(base, (0.01, 0.5), (0.0, 6.0), 12)
    };
    let target = SenseTarget::Chart(spec);
    let here = chart_senses(&spec).unwrap();
    let points: Vec<SensedMark> = here
        .iter()
        .map(|p| {
            let task = Task::Sense(SensePointTask {
                target,
                mark: SenseMark::of(p),
            });
            let Ok(TaskOutput::Sense(result)) = reply_of_json(&run_json(&task_json(&task))) else {
                panic!("no sense result");
            };
            SensedMark {
                mark: SenseMark::of(p),
                result,
            }
        })
        .collect();
    let (found_here, _) = bautin_points(&spec, &here).unwrap();
    let task = Task::Bautin(BautinTask {
        target,
        points: points.clone(),
    });
    let Ok(TaskOutput::Bautin(found)) = reply_of_json(&run_json(&task_json(&task))) else {
        panic!("no Bautin result");
    };
    assert!(!found_here.is_empty(), "both senses: a Bautin point");
    assert_eq!(found, found_here);
    for (a, b) in found.iter().zip(&found_here) {
        assert_eq!(
            [a.v.to_bits(), a.l.to_bits()],
            [b.v.to_bits(), b.l.to_bits()]
        );
        assert_eq!(
            a.l1_bracket.map(f64::to_bits),
            b.l1_bracket.map(f64::to_bits)
        );
    }
    // a subcritical point's branch
    let k = here
        .iter()
        .position(|p| p.sense == Some(shimmy_core::orbit::criticality::Sense::Subcritical))
        .expect("a subcritical point");
    let mut scan = target.branch_at(&here[k]).unwrap();
    while scan.step() {}
    let mark_here = scan.finish();
    let task = Task::ZoneBranch(ZoneBranchTask {
        target,
        point: points[k].clone(),
    });
    let Ok(TaskOutput::ZoneBranch(Some(z))) = reply_of_json(&run_json(&task_json(&task))) else {
        panic!("no zone branch");
    };
    assert_eq!(z.error, None);
    let mark = z.branch.expect("a branch");
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let pairs = |v: &[(f64, f64)]| v.iter().flat_map(|&(a, b)| [a, b]).collect::<Vec<_>>();
    assert_eq!(bits(&mark.folds), bits(&mark_here.folds));
    assert_eq!(
        bits(&pairs(&mark.stable_cycles)),
        bits(&pairs(&mark_here.stable_cycles))
    );
    assert_eq!(
        bits(&pairs(&mark.bistable)),
        bits(&pairs(&mark_here.bistable))
    );
    assert_eq!(mark.orbits.len(), mark_here.orbits.len());
    for (a, b) in mark.orbits.iter().zip(&mark_here.orbits) {
        assert_eq!(
            (a.value.to_bits(), a.amplitude_psi_rad.to_bits(), a.stable),
            (b.value.to_bits(), b.amplitude_psi_rad.to_bits(), b.stable)
        );
    }
    assert_eq!(mark.end.to_string(), mark_here.end.to_string());
    assert!(
        mark.orbits.len() > 2,
        "the branch has {} orbits ({})",
        mark.orbits.len(),
        mark.end
    );
    // a mark off the chart's mesh range is a typed error, not a hang
    let mut bad = target;
    if let SenseTarget::Chart(s) = &mut bad {
        s.mesh = 5;
    }
    let task = Task::ZoneBranch(ZoneBranchTask {
        target: bad,
        point: points[k].clone(),
    });
    assert!(matches!(
        reply_of_json(&run_json(&task_json(&task))),
        Err(JobError::BadInput(why)) if why.contains("mesh")
    ));
}

/// A chart's boundary lines through messages: the rig chart's 150 crossing rows (Fig 5.10's
/// window at J_A+ = 3.17) in 10 bands, answered last band first and joined in row order, equal
/// the rows scanned one after the other ([`DimensionalPlane::crossings`]) bit for bit; the
/// string's (V, L) curves of Fig 4.10 from their task equal the ones traced here; a band outside
/// its window's rows is a typed error.
#[test]
fn a_charts_boundaries_and_crossing_rows_through_messages_equal_the_ones_traced_here() {
    use shimmy_core::job::CrossingRowsTask;
    use shimmy_core::model::ModelParams;
    use shimmy_core::stability::boundary::{BoundarySpec, boundaries};
    let plane = DimensionalPlane::rig(3.17);
    let (v, l) = ((0.05, 1.5), (0.0, 0.3));
    let here = plane.crossings(v, l, 150);
    let band = |from: usize, to: usize| {
        Task::CrossingRows(CrossingRowsTask {
            plane,
            v_range_m_per_s: v,
            l_range_m: l,
            rows: 150,
            from,
            to,
        })
    };
    let mut bands: Vec<_> = (0..150)
        .step_by(15)
        .rev()
        .map(
            |from| match reply_of_json(&run_json(&task_json(&band(from, from + 15)))) {
                Ok(TaskOutput::CrossingRows(xs)) => (from, xs),
                other => panic!("not a band's crossings: {other:?}"),
            },
        )
        .collect();
    bands.sort_by_key(|(from, _)| *from);
    let there: Vec<_> = bands.into_iter().flat_map(|(_, xs)| xs).collect();
    assert!(here.len() > 150, "{} crossings", here.len());
    assert_eq!(there, here);
    let bits = |xs: &[shimmy_core::stability::plane::PlaneCrossing]| {
        xs.iter()
            .map(|c| (c.speed_m_per_s.to_bits(), c.caster_m.to_bits()))
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&there), bits(&here));
    let base = ModelParams {
        zeta: 0.01,
        sigma: 2.0,
        ..ModelParams::new(ModelKind::String)
    };
    let spec = BoundarySpec::new(base, (0.0, 1.0), (0.0, 6.0));
    let Ok(TaskOutput::Boundaries(Some(b))) =
        reply_of_json(&run_json(&task_json(&Task::Boundaries(spec))))
    else {
        panic!("no boundaries");
    };
    assert_eq!(Some(b), boundaries(&spec).ok());
    for (from, to) in [(140, 151), (20, 20)] {
        assert!(matches!(
            reply_of_json(&run_json(&task_json(&band(from, to)))),
            Err(JobError::BadInput(why)) if why.contains("rows")
        ));
    }
}

/// A root locus in bands through messages: the rig's belt-speed locus at l = 0.03 m (Fig 5.15's
/// row, J_A+ = 0) in 8 bands of 5 points, answered last band first and joined in order, equals
/// the locus run to its end here point by point, bit for bit; a band past the locus's points is a
/// typed error.
#[test]
fn a_root_locus_in_bands_through_messages_equals_the_locus_run_here() {
    use shimmy_core::job::LocusBandTask;
    use shimmy_core::stability::Region;
    use shimmy_core::stability::locus::{LocusLine, RootLocus};
    let line = LocusLine::PlaneSpeed {
        plane: DimensionalPlane::rig(0.0),
        caster_m: 0.03,
    };
    let region = Region {
        im_max: 20.0,
        ..Region::default()
    };
    let mut here = RootLocus::new(line, 0.05, 1.5, 40, 4, region).up_to_frequency_ratio(2.0);
    let spec = here.clone();
    while here.step().is_some() {}
    let mut bands: Vec<_> = (0..40)
        .step_by(5)
        .rev()
        .map(|first| {
            let task = Task::LocusBand(LocusBandTask::of(&spec, first, first + 5));
            match reply_of_json(&run_json(&task_json(&task))) {
                Ok(TaskOutput::LocusBand(b)) => (first, b),
                other => panic!("not a locus band: {other:?}"),
            }
        })
        .collect();
    bands.sort_by_key(|(first, _)| *first);
    let points: Vec<_> = bands.iter().flat_map(|(_, b)| b.points.clone()).collect();
    let failed = bands.iter().map(|(_, b)| b.failed.len()).sum::<usize>();
    assert!(here.points.len() >= 35, "{} points", here.points.len());
    assert_eq!(
        (points.len(), failed),
        (here.points.len(), here.failed.len())
    );
    assert_eq!(points, here.points);
    for (a, b) in points.iter().zip(&here.points) {
        let bits = |p: &shimmy_core::stability::locus::LocusPoint| {
            p.roots
                .iter()
                .map(|r| (r.re.to_bits(), r.im.to_bits(), r.f_over_fn.to_bits()))
                .collect::<Vec<_>>()
        };
        assert_eq!((a.x.to_bits(), bits(a)), (b.x.to_bits(), bits(b)));
    }
    let task = Task::LocusBand(LocusBandTask::of(&spec, 38, 41));
    assert!(matches!(
        reply_of_json(&run_json(&task_json(&task))),
        Err(JobError::BadInput(why)) if why.contains("locus points")
    ));
}
