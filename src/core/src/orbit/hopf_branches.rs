//! Every branch of periodic orbits born at a Hopf point of a family's equilibrium in one
//! parameter over a window (the bifurcation diagrams of seed sec. 3.4 and, for the tyre, the
//! pure-rolling diagram behind Fig 5.23c), computed a slice at a time: first the Hopf search
//! ([`find_hopf_points`]), then each branch's two small start orbits ([`branch_from_hopf`]), then
//! its continuation points, one corrector evaluation per [`HopfBranches::step`]. Generic over [`Family`]: the rigid wheel's
//! diagram ([`super::branches_job::BranchesJob`]) and the tyre's ([`super::tyre_cycles::branches`], the
//! page's pure-rolling branches) both run it, so a page can spread either over its frames.

use super::BranchSettings;
use super::branch::{Advance, Branch, BranchEnd};
use super::field::Family;
use super::hopf::{HopfPoint, branch_from_hopf, find_hopf_points};

/// Where the job is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Stage {
    /// The Hopf points are not searched yet.
    Search,
    /// Start the branch of Hopf point i.
    Start(usize),
    /// Continue branch i (of `branches`); then the next Hopf point's start.
    Run(usize, usize),
    /// All done.
    Done,
}

/// The branches from the Hopf points of `param` over the settings' window, stepped.
pub struct HopfBranches<F: Family> {
    f: F,
    eq: Vec<f64>,
    settings: BranchSettings,
    eps: f64,
    samples: usize,
    stage: Stage,
    hopf: Vec<HopfPoint>,
    branches: Vec<Branch<F>>,
    notes: Vec<String>,
    joined: Vec<f64>,
    joined_ix: Vec<usize>,
    units_done: usize,
}

impl<F: Family> HopfBranches<F> {
    /// The job for `f`'s equilibrium `eq` in `settings.param` over `settings.range`: the Hopf
    /// points from `samples` values of the parameter, each branch started from orbits of
    /// amplitude `eps` and 2`eps` (state units) and run under `settings` (its point bound and
    /// window end it).
    pub fn new(f: F, eq: Vec<f64>, settings: BranchSettings, eps: f64, samples: usize) -> Self {
        HopfBranches {
            f,
            eq,
            settings,
            eps,
            samples,
            stage: Stage::Search,
            hopf: Vec::new(),
            branches: Vec::new(),
            notes: Vec::new(),
            joined: Vec::new(),
            joined_ix: Vec::new(),
            units_done: 0,
        }
    }

    /// One slice of work (the search, one branch start, or one shooting residual of a
    /// continuation step: [`Branch::advance`]); false once everything is done.
    pub fn step(&mut self) -> bool {
        let p = self.settings.param;
        match self.stage {
            Stage::Done => return false,
            Stage::Search => {
                match find_hopf_points(&self.f, &self.eq, p, self.settings.range, self.samples) {
                    Ok(hs) => self.hopf = hs,
                    Err(e) => self.notes.push(format!("Hopf points: {e}")),
                }
                self.stage = self.after(0);
            }
            Stage::Start(i) => {
                let h = self.hopf[i].clone();
                match branch_from_hopf(&self.f, &self.eq, &h, self.eps, self.settings.clone()) {
                    Ok(b) => {
                        self.branches.push(b);
                        self.stage = Stage::Run(self.branches.len() - 1, i);
                    }
                    Err(e) => {
                        self.notes.push(format!(
                            "the branch at the Hopf point {} = {:.6} could not be started: {e}",
                            self.f.param_names().get(p).copied().unwrap_or("?"),
                            h.value
                        ));
                        self.stage = self.after(self.next_start(i + 1));
                    }
                }
            }
            Stage::Run(b, i) => {
                let more = match self.branches[b].advance() {
                    // a corrector evaluation: no unit of work is complete
                    Advance::Working => return true,
                    Advance::Point => true,
                    Advance::Ended => false,
                };
                // a later Hopf point reached: the branch ends there, and that point is done
                let met = (i + 1..self.hopf.len())
                    .find(|&j| !self.joined_ix.contains(&j) && self.reaches(b, j));
                if let Some(j) = met {
                    let value = self.hopf[j].value;
                    self.branches[b].end = Some(BranchEnd::Equilibrium { value });
                    self.joined_ix.push(j);
                    self.joined.push(value);
                }
                if !more || met.is_some() {
                    self.stage = self.after(self.next_start(i + 1));
                }
            }
        }
        self.units_done += 1;
        self.stage != Stage::Done
    }

    /// Whether the newest point of branch `b` is coming back to the equilibrium at Hopf point
    /// `i`: its orbits shrink (below a quarter of the branch's largest), and the square-root law
    /// A² ∝ |p − p_H| through its last two points puts the Hopf point at that value to 1e-3 of
    /// the window. The branch born there is this one, from its other end.
    fn reaches(&self, b: usize, i: usize) -> bool {
        let br = &self.branches[b];
        let Some(h) = self.hopf.get(i) else {
            return false;
        };
        let [.., q0, q1] = br.points.as_slice() else {
            return false;
        };
        let norm2 = |a: &[f64]| a.iter().map(|x| x * x).sum::<f64>();
        let (a0, a1) = (norm2(&q0.amplitude), norm2(&q1.amplitude));
        let most = br
            .points
            .iter()
            .map(|q| norm2(&q.amplitude))
            .fold(0.0, f64::max);
        let p = self.settings.param;
        let (p0, p1) = (q0.params[p], q1.params[p]);
        if !(a1 < a0 && a1 <= most / 16.0) {
            return false;
        }
        let at_zero = p1 - a1 * (p1 - p0) / (a1 - a0);
        let tol = 1e-3 * (self.settings.range.1 - self.settings.range.0).abs();
        (at_zero - h.value).abs() <= tol
    }

    /// The first Hopf point from `i` on that no branch has reached.
    fn next_start(&self, mut i: usize) -> usize {
        while self.joined_ix.contains(&i) {
            i += 1;
        }
        i
    }

    /// The stage that starts Hopf point `i`, or the end.
    fn after(&self, i: usize) -> Stage {
        if i < self.hopf.len() {
            Stage::Start(i)
        } else {
            Stage::Done
        }
    }

    /// Runs to the end: the branches and the notes of what could not be done.
    pub fn run(mut self) -> (Vec<Branch<F>>, Vec<String>) {
        while self.step() {}
        (self.branches, self.notes)
    }

    /// Whether everything is done.
    pub fn done(&self) -> bool {
        self.stage == Stage::Done
    }

    /// The Hopf points found (empty before the search).
    pub fn hopf_points(&self) -> &[HopfPoint] {
        &self.hopf
    }

    /// The Hopf points not started because an earlier branch came back to the equilibrium there
    /// (their branch is that one, from its other end).
    pub fn joined(&self) -> &[f64] {
        &self.joined
    }

    /// The branches so far.
    pub fn branches(&self) -> &[Branch<F>] {
        &self.branches
    }

    /// What failed on the way (the rest was kept).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// (units done, a bound on those left), a unit being the search, a branch start or a point:
    /// the search, then per Hopf point its start and at most `max_points` points.
    pub fn progress(&self) -> (usize, usize) {
        let per = self.settings.max_points + 1;
        let left = match self.stage {
            Stage::Done => 0,
            Stage::Search => 1,
            Stage::Start(i) => (self.hopf.len() - i) * per,
            Stage::Run(b, i) => {
                let here = per.saturating_sub(self.branches[b].points.len() + 1);
                here + (self.hopf.len() - i - 1) * per
            }
        };
        (self.units_done, left)
    }

    /// Takes the results out (the job ends).
    pub fn take(&mut self) -> (Vec<Branch<F>>, Vec<String>) {
        self.stage = Stage::Done;
        (
            std::mem::take(&mut self.branches),
            std::mem::take(&mut self.notes),
        )
    }
}
