//! The continuation layer's sliced stepping (`NewtonRun`, `Arclength::step_slice`): one evaluation
//! of F per slice, and the same numbers as the whole steps. Independent checks: the unit circle
//! x² + y² = 1 (every point on it, the arclength between points) and Newton's method on
//! x² = 2, y = x³ (√2, 2√2).

use nalgebra::{DMatrix, DVector};
use shimmy_core::continuation::{
    Arclength, ArclengthSettings, Curve, EvalError, NewtonRun, NewtonSettings, newton,
};

/// F(x, y) = x² + y² − 1, counting its evaluations.
#[derive(Clone, Debug, Default)]
struct Circle {
    evals: usize,
}

impl Curve for Circle {
    fn eval(&mut self, u: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError> {
        self.evals += 1;
        let f = DVector::from_element(1, u[0] * u[0] + u[1] * u[1] - 1.0);
        let j = DMatrix::from_row_slice(1, 2, &[2.0 * u[0], 2.0 * u[1]]);
        Ok((f, j))
    }
}

fn circle() -> Arclength<Circle> {
    let s = ArclengthSettings {
        h_start: 0.05,
        h_max: 0.2,
        ..ArclengthSettings::default()
    };
    Arclength::new(
        Circle::default(),
        DVector::from_column_slice(&[1.0, 0.0]),
        &DVector::from_column_slice(&[0.0, 1.0]),
        s,
    )
    .expect("start on the circle")
}

#[test]
fn sliced_steps_give_the_whole_steps_points_bit_for_bit_one_evaluation_per_slice() {
    let mut whole = circle();
    let mut sliced = circle();
    let mut slices = 0;
    for k in 0..40 {
        let a = whole.step().expect("whole step");
        let before = sliced.curve().evals;
        let b = loop {
            slices += 1;
            let evals = sliced.curve().evals;
            let out = sliced.step_slice().expect("slice");
            assert_eq!(sliced.curve().evals, evals + 1, "one evaluation per slice");
            if let Some(info) = out {
                break info;
            }
        };
        assert_eq!(a, b, "step {k}");
        assert_eq!(whole.point(), sliced.point(), "point {k}");
        assert!(
            sliced.curve().evals - before >= 2,
            "a point takes a prediction and a correction"
        );
        let p = sliced.point();
        assert!((p[0].hypot(p[1]) - 1.0).abs() < 1e-9, "on the circle: {p}");
    }
    assert_eq!(whole.curve().evals, sliced.curve().evals);
    assert!(slices > 80, "{slices} slices for 40 points");
}

#[test]
fn each_step_turns_the_circle_by_asin_h() {
    // the corrector keeps the point on the line through the prediction z + h t normal to the
    // tangent t: on the unit circle that is the point at angle asin h from the last one
    let mut c = circle();
    let mut last = c.point();
    let mut angle = 0.0;
    for _ in 0..60 {
        let info = c.step().expect("step");
        let p = c.point();
        let d = (last[0] * p[1] - last[1] * p[0]).atan2(last[0] * p[0] + last[1] * p[1]);
        assert!(
            (d - info.h.asin()).abs() < 1e-9,
            "step {}: turned {d}, asin h = {}",
            info.h,
            info.h.asin()
        );
        angle += d;
        last = p;
    }
    // and it goes on round (60 steps growing to 0.2: more than one turn)
    assert!(angle > 2.0 * std::f64::consts::PI, "turned {angle} rad");
}

#[test]
fn a_newton_run_advanced_by_hand_is_newton_evaluation_for_evaluation() {
    // F(x, y) = (x² − 2, y − x³): the root (√2, 2√2)
    let f =
        |evals: &mut usize, x: &DVector<f64>| -> Result<(DVector<f64>, DMatrix<f64>), EvalError> {
            *evals += 1;
            Ok((
                DVector::from_column_slice(&[x[0] * x[0] - 2.0, x[1] - x[0].powi(3)]),
                DMatrix::from_row_slice(2, 2, &[2.0 * x[0], 0.0, -3.0 * x[0] * x[0], 1.0]),
            ))
        };
    let s = NewtonSettings::default();
    let x0 = DVector::from_column_slice(&[1.0, 1.0]);
    let mut n_whole = 0;
    let whole = newton(|x| f(&mut n_whole, x), x0.clone(), &s).expect("converges");
    let mut n_run = 0;
    let mut run = NewtonRun::new(x0, &s).expect("finite start");
    let mut calls = 0;
    let solved = loop {
        calls += 1;
        if let Some(done) = run.advance(&mut |x| f(&mut n_run, x)).expect("converges") {
            break done;
        }
    };
    assert_eq!(solved, whole);
    assert_eq!(n_run, n_whole);
    assert_eq!(calls, n_run, "one evaluation per advance");
    assert!(
        (solved.x[0] - 2f64.sqrt()).abs() < 1e-12
            && (solved.x[1] - 2.0 * 2f64.sqrt()).abs() < 1e-12
    );
    // an ended run says so instead of evaluating again
    assert!(run.advance(&mut |x| f(&mut n_run, x)).is_err());
    assert_eq!(n_run, n_whole);
    // a non-finite start is refused before any evaluation
    assert!(NewtonRun::new(DVector::from_column_slice(&[f64::NAN, 0.0]), &s).is_err());
}
