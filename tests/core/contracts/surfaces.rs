//! The boundary surfaces' bad input: a typed [`SurfaceError`] from the core (and a bad-input
//! [`JobError`] from the task) for a third parameter the model lacks, a slice count out of
//! 2..=201, an empty or non-finite range, a rig spec on another model's space; and the update's
//! shape (what is new since the last report).

use shimmy_core::job::{JobError, Task, TaskRun};
use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::surface::{
    MAX_SLICES, SurfaceBuilder, SurfaceError, SurfaceSpec, ThirdParam,
};

fn spec(kind: ModelKind, third: ThirdParam) -> SurfaceSpec {
    SurfaceSpec::new(
        ModelParams::new(kind),
        third,
        (0.0, 0.1),
        5,
        (0.0, 0.3),
        (0.0, 5.0),
    )
}

#[test]
fn a_third_parameter_the_model_lacks_is_a_typed_error() {
    for (kind, third) in [
        (ModelKind::Brush, ThirdParam::K),
        (ModelKind::Brush, ThirdParam::Sigma),
        (ModelKind::Brush, ThirdParam::Kappa),
        (ModelKind::String, ThirdParam::Kappa),
        (ModelKind::String, ThirdParam::B),
        (ModelKind::Steer, ThirdParam::Kappa),
        (ModelKind::Rigid, ThirdParam::Sigma),
    ] {
        let e = spec(kind, third).validate().unwrap_err();
        assert_eq!(e, SurfaceError::NotAParameter { third, model: kind });
        let text = e.to_string();
        assert!(
            text.contains(third.name()) && !text.contains('\n'),
            "{text}"
        );
    }
    for (kind, third) in [
        (ModelKind::Brush, ThirdParam::Zeta),
        (ModelKind::String, ThirdParam::Sigma),
        (ModelKind::Steer, ThirdParam::K),
        (ModelKind::Steer, ThirdParam::B),
    ] {
        assert!(third.is_read_by(kind));
    }
}

#[test]
fn slice_counts_ranges_and_numbers_are_checked() {
    let base = spec(ModelKind::Brush, ThirdParam::Zeta);
    for n in [0, 1, MAX_SLICES + 1, 1_000_000] {
        let s = SurfaceSpec {
            slices: n,
            ..base.clone()
        };
        assert_eq!(
            s.validate(),
            Err(SurfaceError::Slices { n, max: MAX_SLICES })
        );
    }
    let empty = SurfaceSpec {
        range: (0.1, 0.1),
        ..base.clone()
    };
    assert!(matches!(
        empty.validate(),
        Err(SurfaceError::EmptyRange { name: "zeta", .. })
    ));
    let nan = SurfaceSpec {
        range: (f64::NAN, 0.1),
        ..base.clone()
    };
    assert!(matches!(
        nan.validate(),
        Err(SurfaceError::NotFinite { name: "zeta", .. })
    ));
    let window = SurfaceSpec {
        l_range: (5.0, 0.0),
        ..base.clone()
    };
    assert!(matches!(
        window.validate(),
        Err(SurfaceError::EmptyRange { name: "L", .. })
    ));
    // a ζ < 0 at the stack's start is outside the accepted ranges
    let negative = SurfaceSpec {
        range: (-0.1, 0.1),
        ..base.clone()
    };
    assert!(matches!(negative.validate(), Err(SurfaceError::Param(_))));
    assert!(base.validate().is_ok());
    // the rigid wheel's window may end at L = 0 ((3.23) is singular there, the traced curves
    // and the count cells never reach it)
    let rigid = SurfaceSpec {
        v_range: (0.0, 25.0),
        l_range: (0.0, 5.0),
        range: (0.0, 0.4),
        ..spec(ModelKind::Rigid, ThirdParam::Kappa)
    };
    assert!(rigid.validate().is_ok(), "{:?}", rigid.validate());
}

#[test]
fn the_rigs_surfaces_need_the_rigs_space() {
    let mut s = SurfaceSpec::fig_5_8(&[3.0]);
    assert!(s.validate().is_ok());
    s.third = ThirdParam::B;
    assert!(matches!(s.validate(), Err(SurfaceError::Rig(_))));
    let mut s = SurfaceSpec::fig_5_8(&[3.0]);
    s.base.sigma = 2.0;
    assert!(matches!(s.validate(), Err(SurfaceError::Rig(_))));
    let s = SurfaceSpec::fig_5_8(&[f64::NAN]);
    assert!(matches!(s.validate(), Err(SurfaceError::Rig(_))));
    let s = SurfaceSpec::fig_5_8(&[]);
    assert!(matches!(s.validate(), Err(SurfaceError::Rig(_))));
}

#[test]
fn the_task_refuses_bad_input_and_reports_what_is_new() {
    let bad = SurfaceSpec {
        slices: 0,
        ..spec(ModelKind::Brush, ThirdParam::Zeta)
    };
    match TaskRun::new(Task::Surface(Box::new(bad))) {
        Err(JobError::BadInput(why)) => assert!(why.contains("slices"), "{why}"),
        other => panic!("{:?}", other.map(|_| ())),
    }
    let mut b = SurfaceBuilder::new(spec(ModelKind::Brush, ThirdParam::Zeta)).expect("spec");
    assert!(b.step());
    let first = b.update();
    assert_eq!((first.slices_done, first.new_slices.len()), (1, 1));
    assert_eq!(first.values.len(), 5);
    assert!(!first.done && first.regions.is_empty());
    let again = b.update();
    assert!(again.new_slices.is_empty() && again.pieces.is_empty());
    assert!(b.step());
    let second = b.update();
    assert_eq!(second.new_slices[0].index, 1);
    assert!(second.pieces.iter().all(|p| p.first_vertex > 0));
    while b.step() {}
    let last = b.update();
    assert!(last.done && !last.regions.is_empty());
    assert_eq!(b.progress(), (6, 6));
}
