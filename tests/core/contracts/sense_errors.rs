//! The sense studies' typed errors (issue 19): a bad study or a point without a Hopf point says
//! which, as a value a caller can match, and in the same words as before in the CLI's JSON.

use shimmy_core::model::presets::Presets;
use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::orbit::chart_sense::{
    ChartSenseSpec, Scanned, SensePoint, chart_senses, sense_at, sense_marks,
};
use shimmy_core::orbit::plane_sense::{PlaneSenseSpec, plane_sense_at};
use shimmy_core::orbit::sense_error::SenseError;
use shimmy_core::stability::plane::DimensionalPlane;

fn string_chart(mesh: usize) -> ChartSenseSpec {
    let base = ModelParams {
        zeta: 0.01,
        sigma: 2.0,
        ..ModelParams::new(ModelKind::String)
    };
    ChartSenseSpec {
        mesh,
        ..ChartSenseSpec::new(base, (0.01, 0.5), (0.0, 6.0), 4)
    }
}

#[test]
fn a_study_out_of_range_is_a_spec_error_naming_what_it_got() {
    let rigid = ChartSenseSpec {
        base: ModelParams::new(ModelKind::Rigid),
        ..string_chart(40)
    };
    let coarse = string_chart(10);
    for (spec, got) in [
        (rigid, "Rigid, 4 points, mesh 40"),
        (coarse, "String, 4 points, mesh 10"),
    ] {
        let e = chart_senses(&spec).unwrap_err();
        match &e {
            SenseError::Spec { study, got: g, .. } => {
                assert_eq!(*study, "chart senses");
                assert!(g.starts_with(got), "{g}");
            }
            other => panic!("not a spec error: {other:?}"),
        }
        assert!(
            e.to_string()
                .starts_with("chart senses: need a tyre model, 1–400 points, mesh 20–400"),
            "{e}"
        );
    }
}

#[test]
fn the_trolley_has_no_contact_line_to_sense() {
    let spec = PlaneSenseSpec::new(
        DimensionalPlane::Trolley(Presets::get().trolley),
        (0.1, 5.0),
        (0.01, 0.5),
        4,
    );
    let mut pt = sense_marks(&string_chart(40)).unwrap().remove(0);
    assert_eq!(
        plane_sense_at(&spec, &mut pt),
        Err(SenseError::NoContactLine)
    );
}

/// A mark moved to three times its speed lies far from every Hopf point of the meshed contact
/// line: no Hopf point within ±3 %, at that mesh, and the JSON carries the sentence.
#[test]
fn a_point_off_the_boundary_has_no_hopf_point_near_it() {
    let spec = string_chart(20);
    let marks = sense_marks(&spec).unwrap();
    let mut pt: SensePoint = marks
        .into_iter()
        .find(|p| p.scanned == Scanned::V)
        .expect("a mark scanned along V");
    pt.v *= 3.0;
    let e = sense_at(&spec, &mut pt).unwrap_err();
    assert_eq!(e, SenseError::NoHopfNear { mesh: 20 });
    pt.error = Some(e);
    let json = serde_json::to_value(&pt).unwrap();
    assert_eq!(json["scanned"], "V");
    assert_eq!(
        json["error"],
        "no Hopf point of the mesh-20 contact line within ±3 % of the linear boundary"
    );
}
