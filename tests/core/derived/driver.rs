//! The branch driver of `continuation` (`Leg`, `Tracer`) on the unit circle x² + y² = 1, whose
//! points and arclength are known: both ways from (1, 0) joined in order, clipped to a window
//! with the crossing point, closed when back at the start, stopped or marked by the event hook,
//! bounded in points, each end typed.

use nalgebra::{DMatrix, DVector};
use shimmy_core::continuation::{
    Arclength, ArclengthSettings, BranchProblem, ClosureTest, Curve, End, EvalError, Hook,
    LegSettings, LegState, Located, Progress, SolveError, Tracer, TwoWay,
};

#[derive(Clone, Debug)]
struct Circle;

impl Curve for Circle {
    fn eval(&mut self, u: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError> {
        let f = DVector::from_element(1, u[0] * u[0] + u[1] * u[1] - 1.0);
        Ok((f, DMatrix::from_row_slice(1, 2, &[2.0 * u[0], 2.0 * u[1]])))
    }
}

/// The circle from (1, 0), the first way upwards; optionally clipped to x > 0, marked where y
/// passes 0.5 upwards and stopped beyond y = `stop_above`.
#[derive(Debug)]
struct Problem {
    window_x_positive: bool,
    stop_above: f64,
    last: [f64; 2],
}

impl Problem {
    fn new(window_x_positive: bool, stop_above: f64) -> Self {
        Problem {
            window_x_positive,
            stop_above,
            last: [1.0, 0.0],
        }
    }
}

impl BranchProblem for Problem {
    type Curve = Circle;
    type Point = [f64; 2];
    type Mark = f64;
    type Stop = f64;

    fn locate(
        &mut self,
        st: &mut Arclength<Circle>,
        _points: &[[f64; 2]],
    ) -> Result<Located<[f64; 2], f64>, SolveError> {
        let u = st.point();
        let p = [u[0], u[1]];
        if self.window_x_positive && p[0] <= 0.0 {
            // the crossing of x = 0 on the circle, on the side the curve left by
            return Ok(Located::Outside {
                crossing: Some([0.0, p[1].signum()]),
                at: vec![p[0], p[1]],
            });
        }
        let moved = ((p[0] - self.last[0]).powi(2) + (p[1] - self.last[1]).powi(2)).sqrt();
        self.last = p;
        let to_start = ((p[0] - 1.0).powi(2) + p[1].powi(2)).sqrt();
        Ok(Located::Inside {
            point: p,
            progress: Some(Progress { moved, to_start }),
        })
    }

    fn event(
        &mut self,
        _st: &Arclength<Circle>,
        points: &[[f64; 2]],
        p: &[f64; 2],
    ) -> Hook<f64, f64> {
        let prev = points.last().copied().unwrap_or([1.0, 0.0]);
        Hook {
            mark: (prev[1] < 0.5 && p[1] >= 0.5).then_some(p[0]),
            stop: (p[1] > self.stop_above).then_some(p[1]),
        }
    }
}

impl TwoWay for Problem {
    fn start(&mut self, sense: f64) -> Result<Arclength<Circle>, SolveError> {
        self.last = [1.0, 0.0];
        let s = ArclengthSettings {
            h_start: 0.05,
            h_max: 0.1,
            ..ArclengthSettings::default()
        };
        Arclength::new(
            Circle,
            DVector::from_column_slice(&[1.0, 0.0]),
            &DVector::from_column_slice(&[0.0, sense]),
            s,
        )
    }
}

fn closure() -> ClosureTest {
    ClosureTest {
        after_travel: Some(1.0),
        min_points: 0,
        min_marks: 0,
        factor: 1.5,
        floor: 0.0,
    }
}

fn on_circle(points: &[[f64; 2]]) {
    for p in points {
        assert!((p[0].hypot(p[1]) - 1.0).abs() < 1e-9, "{p:?} on the circle");
    }
}

#[test]
fn a_closed_curve_ends_at_its_start_after_one_way() {
    let settings = LegSettings {
        max_points: 1000,
        closure: Some(closure()),
    };
    let t = Tracer::new(Problem::new(false, f64::INFINITY), [1.0, 0.0], settings).run();
    let c = t.curve();
    assert_eq!(c.ends.first, LegState::Ended(End::Closed));
    assert_eq!(
        c.ends.other,
        LegState::Pending,
        "the other way is not needed"
    );
    assert_eq!(c.points.first(), Some(&[1.0, 0.0]));
    assert_eq!(c.points.last(), Some(&[1.0, 0.0]));
    on_circle(&c.points);
    // counter-clockwise all round: the polar angle grows
    let angle: Vec<f64> = c.points[1..c.points.len() - 2]
        .iter()
        .map(|p| p[1].atan2(p[0]).rem_euclid(std::f64::consts::TAU))
        .collect();
    assert!(angle.windows(2).all(|w| w[1] > w[0]), "{angle:?}");
    assert_eq!(t.marks().len(), 1, "y = 0.5 passed once upwards");
}

#[test]
fn both_ways_clipped_to_the_window_join_in_order_with_the_crossings() {
    let settings = LegSettings {
        max_points: 1000,
        closure: Some(closure()),
    };
    let c = Tracer::new(Problem::new(true, f64::INFINITY), [1.0, 0.0], settings)
        .run()
        .curve();
    for e in [&c.ends.first, &c.ends.other] {
        assert!(
            matches!(e, LegState::Ended(End::LeftWindow { at }) if at[0] <= 0.0),
            "{e:?}"
        );
    }
    assert_eq!(
        c.points.first(),
        Some(&[0.0, -1.0]),
        "the other way's crossing first"
    );
    assert_eq!(
        c.points.last(),
        Some(&[0.0, 1.0]),
        "the first way's crossing last"
    );
    assert!(
        c.points.windows(2).all(|w| w[1][1] > w[0][1]),
        "y grows along the curve"
    );
    assert!(
        c.points.contains(&[1.0, 0.0]),
        "the start between the two ways"
    );
    on_circle(&c.points);
}

#[test]
fn the_event_hook_stops_a_way_and_the_point_bound_the_other() {
    let settings = LegSettings {
        max_points: 12,
        closure: None,
    };
    let t = Tracer::new(Problem::new(false, 0.6), [1.0, 0.0], settings).run();
    let c = t.curve();
    let LegState::Ended(End::Stopped(y)) = c.ends.first else {
        panic!("{:?}", c.ends.first);
    };
    assert!(
        y > 0.6 && c.points.last().is_some_and(|p| p[1] == y),
        "stopped at y = {y}, kept"
    );
    assert_eq!(c.ends.other, LegState::Ended(End::MaxPoints { points: 12 }));
    assert_eq!(
        c.points.iter().filter(|p| p[1] < 0.0).count(),
        12,
        "twelve points the other way"
    );
    assert_eq!(t.marks().len(), 1);
    on_circle(&c.points);
    assert_eq!(
        format!("{}", c.ends),
        format!("one way: {y}; the other: reached 12 points")
    );
}
