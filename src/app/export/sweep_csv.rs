//! Fig 5.23c's data as one long table: the sweep's two directions, the basin edge (unstable
//! orbits bisected from the sweep), the pure-rolling branches and the sliding branch, each row
//! named by its `series`, with the stability and the folds of the branches.

use super::csv_table::{CsvTable, num, opt};
use crate::orbit::branch_curve::BranchCurve;
use crate::orbit::sliding_branch::SlidingBranchResult;
use crate::orbit::{BranchEvent, tyre::param};
use crate::sim::sweep::{Direction, SweepResult};

/// The columns of [`sweep_table`] and [`branches_table`].
pub const SWEEP_HEADER: [&str; 8] = [
    "series",
    "v_m_per_s",
    "amplitude_psi_rad",
    "frequency_hz",
    "mean_sliding_power_w",
    "stable",
    "fold",
    "mesh",
];

/// The whole diagram: every sweep point, every basin-edge point, and the branches drawn with it.
pub fn sweep_table(
    sweep: &SweepResult,
    branches: Option<(&[BranchCurve], usize)>,
    sliding: Option<&SlidingBranchResult>,
) -> CsvTable {
    let mut t = CsvTable::new(&SWEEP_HEADER);
    for p in &sweep.points {
        let series = match p.direction {
            Direction::Up => "sweep_up",
            Direction::Down => "sweep_down",
        };
        t.push(vec![
            series.into(),
            num(p.v_m_per_s),
            num(p.amplitude_psi_rad),
            opt(p.frequency_hz),
            num(p.mean_sliding_power_w),
            String::new(),
            String::new(),
            String::new(),
        ]);
    }
    for e in &sweep.unstable {
        t.push(vec![
            "basin_edge".into(),
            num(e.v_m_per_s),
            num(e.amplitude_psi_rad),
            String::new(),
            String::new(),
            "false".into(),
        ]);
    }
    if let Some((curves, mesh)) = branches {
        pure_rolling_rows(&mut t, curves, mesh);
    }
    if let Some(s) = sliding {
        sliding_rows(&mut t, s);
    }
    t
}

/// The pure-rolling branches alone (their own plot beside a sliding sweep).
pub fn branches_table(curves: &[BranchCurve], mesh: usize) -> CsvTable {
    let mut t = CsvTable::new(&SWEEP_HEADER);
    pure_rolling_rows(&mut t, curves, mesh);
    t
}

/// Branch k's points as series `pure_rolling_<k>`: fold `true` on the point a fold follows.
fn pure_rolling_rows(t: &mut CsvTable, curves: &[BranchCurve], mesh: usize) {
    for (k, c) in curves.iter().enumerate() {
        for (i, p) in c.points.iter().enumerate() {
            t.push(vec![
                format!("pure_rolling_{k}"),
                opt(p.params.get(param::V).copied()),
                opt(p.amplitude.first().copied()),
                num(1.0 / p.period_s),
                String::new(),
                p.stable.to_string(),
                fold_after(c, i).to_string(),
                mesh.to_string(),
            ]);
        }
    }
}

/// The sliding branch's points (series `sliding`) and its folds (series `sliding_fold`).
fn sliding_rows(t: &mut CsvTable, s: &SlidingBranchResult) {
    for p in &s.points {
        t.push(vec![
            "sliding".into(),
            num(p.v_m_per_s),
            num(p.amplitude_psi_rad),
            num(p.frequency_hz),
            num(p.mean_sliding_power_w),
            p.stable.to_string(),
            "false".into(),
        ]);
    }
    for f in &s.folds {
        t.push(vec![
            "sliding_fold".into(),
            num(f.v_m_per_s),
            num(f.amplitude_psi_rad),
            String::new(),
            String::new(),
            String::new(),
            "true".into(),
        ]);
    }
}

/// Whether a fold of the branch lies just after its point `i`.
pub fn fold_after(c: &BranchCurve, i: usize) -> bool {
    c.events
        .iter()
        .any(|e| matches!(e, BranchEvent::Fold { after, .. } if *after == i))
}
