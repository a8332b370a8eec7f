//! The root locus of the operating point's caster length (Figs 5.15–5.17): the core's
//! [`RootLocus`] advanced a point at a time under a per-frame budget, restarted only when what it
//! depends on changes (the chart's parameters or window, the caster length), not when the
//! operating point's speed moves (that only moves the view's marker).

use crate::app::state::explorer_state::{ChartKey, ExplorerState};
use crate::stability::Region;
use crate::stability::locus::{LocusLine, RootLocus};
use web_time::{Duration, Instant};

/// Points along the speed axis.
pub const LOCUS_POINTS: usize = 80;
/// Roots kept per point (the seed's figures follow two or three).
pub const LOCUS_ROOTS: usize = 4;

/// Highest ω/ω_n searched (the seed's modal figures show f/f_n ≤ 1).
pub const LOCUS_F_OVER_FN_MAX: f64 = 2.0;

/// Largest |Im λ| searched: the CLI's 60 costs one point ≈ 20–100 ms in the page at the smallest
/// speeds (a 300-row generator); 20 keeps a point to a few ms and still holds f/f_n < 2 for
/// V > 0.1 (f/f_n = V Im λ), f/f_n < 1 for V > 0.05.
pub const LOCUS_IM_MAX: f64 = 20.0;

/// What a locus depends on: its line and its speed range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocusKey {
    /// The line (the rig's belt speed at l, or V at L).
    pub line: LocusLine,
    /// Speed range (m/s on the rig, V otherwise).
    pub range: (f64, f64),
}

impl LocusKey {
    /// The key of the state's chart at its operating point's caster length.
    pub fn of(state: &ExplorerState) -> LocusKey {
        let (line, w) = match state.chart_key() {
            ChartKey::Rig(r) => (
                LocusLine::PlaneSpeed {
                    plane: r.plane(),
                    caster_m: state.point_m().1,
                },
                r.v_m_per_s,
            ),
            ChartKey::Dimensionless(_, w) => (
                LocusLine::Speed {
                    // V runs: the key does not depend on it
                    base: state.params.at(1.0, state.params.l),
                },
                w.v,
            ),
        };
        // V = 0 is no point of the models: start a step in
        let step = (w.1 - w.0) / LOCUS_POINTS as f64;
        LocusKey {
            line,
            range: (w.0.max(0.0) + step, w.1),
        }
    }
}

/// The locus and the time it took.
pub struct LocusJob {
    key: LocusKey,
    /// The points so far.
    pub locus: RootLocus,
    /// Bumped when a point is added.
    pub generation: u64,
    /// Main-thread time spent on it so far [s].
    pub busy_s: f64,
    /// The longest single call of [`LocusJob::advance`] [s] (the budget plus at most one point).
    pub longest_slice_s: f64,
}

impl LocusJob {
    /// A job for the key (no point computed yet).
    pub fn new(key: LocusKey) -> Self {
        let locus = RootLocus::new(
            key.line,
            key.range.0,
            key.range.1,
            LOCUS_POINTS,
            LOCUS_ROOTS,
            Region {
                im_max: LOCUS_IM_MAX,
                ..Region::default()
            },
        )
        .up_to_frequency_ratio(LOCUS_F_OVER_FN_MAX);
        LocusJob {
            key,
            locus,
            generation: 0,
            busy_s: 0.0,
            longest_slice_s: 0.0,
        }
    }

    /// The key it computes.
    pub fn key(&self) -> &LocusKey {
        &self.key
    }

    /// Restarts the job if the state's key differs from its own; true if it did.
    pub fn sync(&mut self, state: &ExplorerState) -> bool {
        let key = LocusKey::of(state);
        if key != self.key {
            *self = LocusJob::new(key);
            true
        } else {
            false
        }
    }

    /// Computes points while less than `budget` has been spent this call (a point is not split:
    /// one takes ≈ 1–10 ms); returns true while points remain.
    pub fn advance(&mut self, budget: Duration) -> bool {
        let start = Instant::now();
        while !self.locus.is_complete() && start.elapsed() < budget {
            let _ = self.locus.step();
            self.generation += 1;
        }
        let spent = start.elapsed().as_secs_f64();
        self.busy_s += spent;
        self.longest_slice_s = self.longest_slice_s.max(spent);
        !self.locus.is_complete()
    }
}
