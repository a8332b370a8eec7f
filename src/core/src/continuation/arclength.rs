//! Pseudo-arclength continuation (Keller): from a point u on F(u) = 0 with unit tangent t, predict
//! u + h t, correct by Newton on [F(u); t·(u − u_pred)] = 0, take the new tangent as the null
//! vector of F's Jacobian. Unknowns are scaled (z = u / scale) so that one step length fits
//! quantities of different units. One accepted point per [`Arclength::step`], so a caller can
//! spread a branch over frames and stop whenever it likes; [`Arclength::step_slice`] goes finer,
//! one evaluation of F at a time (one shooting residual of an orbit branch).

use super::newton::NewtonRun;
use super::{EvalError, NewtonSettings, SolveError, null_vector};
use nalgebra::{DMatrix, DVector};

/// A curve F(u) = 0 with F: ℝ^{m+1} → ℝ^m.
pub trait Curve {
    /// F(u) and its m × (m+1) Jacobian.
    fn eval(&mut self, u: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError>;
    /// Called with every accepted point (the start included), e.g. to keep data of it.
    fn accept(&mut self, _u: &DVector<f64>) {}
}

/// Step control.
#[derive(Clone, Debug, PartialEq)]
pub struct ArclengthSettings {
    /// First step [scaled arclength].
    pub h_start: f64,
    /// Smallest step before giving up.
    pub h_min: f64,
    /// Largest step.
    pub h_max: f64,
    /// Step growth after a corrector that needed at most `fast_iterations`.
    pub grow: f64,
    /// See `grow`.
    pub fast_iterations: usize,
    /// The corrector.
    pub newton: NewtonSettings,
    /// Scale of each unknown (z = u / scale); empty: all 1.
    pub scale: Vec<f64>,
    /// A step is retried shorter when the corrector moved farther than this times the step…
    pub max_correction: f64,
    /// …or the tangent turned by more than the angle with this cosine.
    pub min_tangent_cos: f64,
}

impl Default for ArclengthSettings {
    fn default() -> Self {
        ArclengthSettings {
            h_start: 0.01,
            h_min: 1e-6,
            h_max: 0.05,
            grow: 1.3,
            fast_iterations: 3,
            newton: NewtonSettings {
                max_iterations: 8,
                tol: 1e-10,
                damped: false,
            },
            scale: Vec::new(),
            max_correction: 1.0,
            min_tangent_cos: 0.9,
        }
    }
}

/// What an accepted step took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepInfo {
    /// Corrector iterations.
    pub iterations: usize,
    /// Step length taken [scaled arclength].
    pub h: f64,
}

/// A continuation in progress.
#[derive(Clone, Debug)]
pub struct Arclength<C: Curve> {
    curve: C,
    z: DVector<f64>,
    t: DVector<f64>,
    scale: DVector<f64>,
    h: f64,
    s: ArclengthSettings,
    /// The step under way in [`Arclength::step_slice`], if one is.
    attempt: Option<Attempt>,
}

/// A step being tried: its length, the predicted point and the corrector from it.
#[derive(Clone, Debug)]
struct Attempt {
    h: f64,
    pred: DVector<f64>,
    run: NewtonRun,
}

impl<C: Curve> Arclength<C> {
    /// Starts at `u0` (on the curve, or close: it is corrected at fixed `direction` component)
    /// heading along `direction` (in u's units; only its sense relative to the tangent matters).
    pub fn new(
        mut curve: C,
        u0: DVector<f64>,
        direction: &DVector<f64>,
        s: ArclengthSettings,
    ) -> Result<Self, SolveError> {
        let n = u0.len();
        let scale = if s.scale.is_empty() {
            DVector::from_element(n, 1.0)
        } else if s.scale.len() == n && s.scale.iter().all(|x| x.is_finite() && *x > 0.0) {
            DVector::from_column_slice(&s.scale)
        } else {
            return Err(SolveError::BadStart(format!(
                "scale {:?} for {n} unknowns",
                s.scale
            )));
        };
        if direction.len() != n || u0.iter().any(|x| !x.is_finite()) {
            return Err(SolveError::BadStart(format!(
                "start of {n} unknowns, direction of {}",
                direction.len()
            )));
        }
        let dz = direction.component_div(&scale);
        let (_, j) = curve.eval(&u0)?;
        let js = scale_columns(&j, &scale);
        let t = null_vector(&js, &dz).ok_or(SolveError::Singular)?;
        curve.accept(&u0);
        let z = u0.component_div(&scale);
        let h = s.h_start.clamp(s.h_min, s.h_max);
        Ok(Arclength {
            curve,
            z,
            t,
            scale,
            h,
            s,
            attempt: None,
        })
    }

    /// The current point u.
    pub fn point(&self) -> DVector<f64> {
        self.z.component_mul(&self.scale)
    }

    /// The current unit tangent in scaled unknowns.
    pub fn tangent_scaled(&self) -> &DVector<f64> {
        &self.t
    }

    /// The current tangent in u's units (du/ds).
    pub fn tangent(&self) -> DVector<f64> {
        self.t.component_mul(&self.scale)
    }

    /// The next step length.
    pub fn step_length(&self) -> f64 {
        self.h
    }

    /// Sets the next step length (clamped to the settings' range); a step under way is dropped.
    pub fn set_step_length(&mut self, h: f64) {
        self.h = h.clamp(self.s.h_min, self.s.h_max);
        self.attempt = None;
    }

    /// Turns the direction of travel round (the tangent's sign); a step under way is dropped.
    pub fn reverse(&mut self) {
        self.t = -&self.t;
        self.attempt = None;
    }

    /// The curve.
    pub fn curve(&self) -> &C {
        &self.curve
    }

    /// The curve, mutably.
    pub fn curve_mut(&mut self) -> &mut C {
        &mut self.curve
    }

    /// One accepted step: predictor, corrector, new tangent. Halves the step on failure until
    /// it falls below `h_min`. The same as [`Self::step_slice`] called until it has a point.
    pub fn step(&mut self) -> Result<StepInfo, SolveError> {
        loop {
            if let Some(info) = self.step_slice()? {
                return Ok(info);
            }
        }
    }

    /// A slice of a step: one evaluation of F (the predictor, a corrector iteration or a
    /// backtracking trial). `Some` once a point is accepted, `None` while the step goes on (a
    /// refused attempt is retried at half the length); the error of [`Self::step`] when the step
    /// falls below `h_min`.
    pub fn step_slice(&mut self) -> Result<Option<StepInfo>, SolveError> {
        let attempt = match self.attempt.take() {
            Some(a) => Ok(a),
            None => {
                let pred = &self.z + &self.t * self.h;
                NewtonRun::new(pred.clone(), &self.s.newton).map(|run| Attempt {
                    h: self.h,
                    pred,
                    run,
                })
            }
        };
        match attempt.and_then(|a| self.advance(a)) {
            Ok(Some(info)) => {
                if info.iterations <= self.s.fast_iterations {
                    self.h = (self.h * self.s.grow).min(self.s.h_max);
                }
                Ok(Some(info))
            }
            Ok(None) => Ok(None),
            Err(e) => {
                self.h *= 0.5;
                if self.h < self.s.h_min {
                    return Err(SolveError::StepTooSmall {
                        h: self.h,
                        last: Box::new(e),
                    });
                }
                Ok(None)
            }
        }
    }

    /// One corrector evaluation of `attempt`; at its convergence the new tangent and the checks
    /// that refuse a corrector that wandered off.
    fn advance(&mut self, mut attempt: Attempt) -> Result<Option<StepInfo>, SolveError> {
        let m = self.z.len() - 1;
        let (t, scale, pred) = (&self.t, &self.scale, &attempt.pred);
        let curve = &mut self.curve;
        let solved = attempt.run.advance(&mut |z: &DVector<f64>| {
            let u = z.component_mul(scale);
            let (f, j) = curve.eval(&u)?;
            let mut g = DVector::zeros(m + 1);
            g.rows_mut(0, m).copy_from(&f);
            g[m] = (z - pred).dot(t);
            let mut jg = DMatrix::zeros(m + 1, m + 1);
            jg.view_mut((0, 0), (m, m + 1))
                .copy_from(&scale_columns(&j, scale));
            jg.row_mut(m).copy_from(&t.transpose());
            Ok((g, jg))
        })?;
        let Some(solved) = solved else {
            self.attempt = Some(attempt);
            return Ok(None);
        };
        let h = attempt.h;
        let jf = solved.jacobian.rows(0, m).into_owned();
        let tn = null_vector(&jf, &self.t).ok_or(SolveError::Singular)?;
        // a corrector that wandered off (to a neighbouring branch near a fold) or a tangent that
        // turned sharply: retry with a shorter step
        let moved = (&solved.x - &attempt.pred).norm();
        let turn = tn.dot(&self.t);
        if moved > self.s.max_correction * h || turn < self.s.min_tangent_cos {
            return Err(SolveError::NoConvergence {
                iterations: solved.iterations,
                step_norm: moved,
                residual_norm: solved.residual.norm(),
            });
        }
        self.z = solved.x;
        self.t = tn;
        let u = self.point();
        self.curve.accept(&u);
        Ok(Some(StepInfo {
            iterations: solved.iterations,
            h,
        }))
    }
}

fn scale_columns(j: &DMatrix<f64>, scale: &DVector<f64>) -> DMatrix<f64> {
    let mut js = j.clone();
    for (c, s) in scale.iter().enumerate() {
        js.column_mut(c).scale_mut(*s);
    }
    js
}
