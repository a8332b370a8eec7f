//! The speed sweep of Fig 5.23c–d for the page: [`SweepJob`] (up sweep, down sweep, the basin-edge
//! bisections) stepped a slice at a time under the frame budget, its result refreshed after each
//! advance, restarted when the settings change, and cancellable. The linear Hopf speeds of the
//! row (the linearly unstable interval of Fig 5.23b) come from the exact crossings of the rig's
//! row at l ([`DimensionalPlane::row_crossings`]).

use crate::app::state::tyre_sweep_state::TyreSweepSettings;
use crate::sim::sweep::{SweepJob, SweepResult};
use crate::stability::boundary::BoundaryKind;
use crate::stability::plane::DimensionalPlane;
use web_time::{Duration, Instant};

/// Progressive sweep for one setting.
pub struct TyreSweepJob {
    settings: Option<TyreSweepSettings>,
    job: Option<SweepJob>,
    /// What has been found so far.
    pub result: SweepResult,
    /// The speed intervals where straight rolling is linearly unstable [m/s] (between the row's
    /// Hopf crossings), ascending.
    pub unstable_intervals: Vec<(f64, f64)>,
    /// Why the sweep cannot run, for a notice.
    pub error: Option<String>,
    /// The user cancelled it.
    pub cancelled: bool,
    /// Bumped on every (re)start.
    pub restarts: u64,
    /// Time spent in the job's steps [s].
    pub busy_s: f64,
    /// Steps taken.
    pub steps: u64,
    /// Longest single step [s].
    pub max_step_s: f64,
    started: Instant,
    /// Wall time from the (re)start to the end of the sweep [s].
    pub finished_after_s: Option<f64>,
}

impl Default for TyreSweepJob {
    fn default() -> Self {
        TyreSweepJob {
            settings: None,
            job: None,
            result: SweepResult::default(),
            unstable_intervals: Vec::new(),
            error: None,
            cancelled: false,
            restarts: 0,
            busy_s: 0.0,
            steps: 0,
            max_step_s: 0.0,
            started: Instant::now(),
            finished_after_s: None,
        }
    }
}

/// The intervals of v in `range` where the rig's straight rolling at (l, J_A+) is linearly
/// unstable: the exact crossings of the row, each changing the unstable count.
pub fn unstable_intervals(
    s: &TyreSweepSettings,
    range: (f64, f64),
) -> Result<Vec<(f64, f64)>, String> {
    let plane = DimensionalPlane::rig(s.extra_inertia_kgm2);
    let crossings = plane
        .row_crossings(s.caster_m, range)
        .map_err(|e| e.to_string())?;
    // the count at the range's start, then its changes
    let p = plane
        .params_at(range.0, s.caster_m)
        .map_err(|e| e.to_string())?;
    let mut count = crate::stability::chart::count_at(&p, p.v, p.l)
        .map(|n| n as i32)
        .ok_or("no exact count at the sweep's first speed")?;
    let mut out = Vec::new();
    let mut open = (count > 0).then_some(range.0);
    for c in crossings
        .iter()
        .filter(|c| matches!(c.kind, BoundaryKind::Hopf | BoundaryKind::SaddleNode))
    {
        count += c.delta_unstable;
        match (open, count > 0) {
            (None, true) => open = Some(c.speed_m_per_s),
            (Some(a), false) => {
                out.push((a, c.speed_m_per_s));
                open = None;
            }
            _ => {}
        }
    }
    if let Some(a) = open {
        out.push((a, range.1));
    }
    Ok(out)
}

impl TyreSweepJob {
    /// Restarts the sweep for `s` unless it already runs (or ran, or was cancelled) for it.
    pub fn sync(&mut self, s: &TyreSweepSettings) {
        if self.settings.as_ref() != Some(s) {
            self.restart(s);
        }
    }

    /// Starts the sweep for `s` afresh (also after a cancel).
    pub fn restart(&mut self, s: &TyreSweepSettings) {
        self.settings = Some(*s);
        self.result = SweepResult::default();
        self.unstable_intervals.clear();
        self.cancelled = false;
        self.busy_s = 0.0;
        self.steps = 0;
        self.max_step_s = 0.0;
        self.started = Instant::now();
        self.finished_after_s = None;
        self.restarts += 1;
        let started = s.spec().and_then(|spec| {
            let job = SweepJob::new(&spec).map_err(|e| e.to_string())?;
            let margin = 0.05 * (s.to_m_per_s - s.from_m_per_s);
            let intervals = unstable_intervals(
                s,
                ((s.from_m_per_s - margin).max(0.01), s.to_m_per_s + margin),
            )?;
            Ok((job, intervals))
        });
        match started {
            Ok((job, intervals)) => {
                self.result = job.result();
                self.job = Some(job);
                self.unstable_intervals = intervals;
                self.error = None;
            }
            Err(e) => {
                self.job = None;
                self.error = Some(format!("Sweep: {e}"));
            }
        }
    }

    /// Stops the sweep where it is (what was found is kept).
    pub fn cancel(&mut self) {
        if self.pending() {
            self.job = None;
            self.cancelled = true;
        }
    }

    /// The settings swept.
    pub fn settings(&self) -> Option<&TyreSweepSettings> {
        self.settings.as_ref()
    }

    /// Whether work remains.
    pub fn pending(&self) -> bool {
        self.job.is_some() && self.finished_after_s.is_none()
    }

    /// Steps the sweep while `budget` is not spent (a step, ≈ 1 s of simulated time, once begun
    /// runs to its end); true while work remains.
    pub fn advance(&mut self, budget: Duration) -> bool {
        if !self.pending() {
            return false;
        }
        let Some(job) = self.job.as_mut() else {
            return false;
        };
        let start = Instant::now();
        let mut going = true;
        // the work bound: a budget of at most a second holds at most this many 1 s slices
        for _ in 0..10_000 {
            if start.elapsed() >= budget {
                break;
            }
            let t = Instant::now();
            going = job.step();
            self.steps += 1;
            self.max_step_s = self.max_step_s.max(t.elapsed().as_secs_f64());
            if !going {
                break;
            }
        }
        self.busy_s += start.elapsed().as_secs_f64();
        self.result = job.result();
        if !going {
            self.finished_after_s = Some(self.started.elapsed().as_secs_f64());
        }
        going
    }

    /// Runs the rest of the sweep now (tests without a window), a slice at a time.
    pub fn run_to_end(&mut self) {
        while self.advance(Duration::from_secs(1)) {}
    }

    /// (units done, units in all): the speeds of both sweep directions and the bisections.
    pub fn progress(&self) -> (usize, usize) {
        let Some(s) = self.settings else {
            return (0, 0);
        };
        let edges = if s.unstable_branch {
            self.result
                .linear
                .iter()
                .filter(|(_, st)| *st == Some(true))
                .count()
        } else {
            0
        };
        let done = self.result.points.len() + self.result.unstable.len() + self.result.notes.len();
        (done, 2 * s.speeds + edges)
    }
}
