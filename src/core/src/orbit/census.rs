//! Every periodic orbit at one parameter point, found two ways (seed sec. 3.4 found them with
//! AUTO97 from the Hopf point; the isola of Fig 3.7a is not connected to it):
//! 1. the branch born at each Hopf point of a chosen parameter, continued across the window, and
//!    each of its crossings of the point refined by Newton;
//! 2. simulations from large initial states, whose settled cycles (attractors) are refined by
//!    Newton and then continued in the same parameter, so that an isola's unstable half is found
//!    too.
//!
//! Orbits found twice are kept once.

use super::branch::{Branch, BranchPoint, BranchSettings};
use super::field::Family;
use super::flow::{FlowSettings, integrate};
use super::hopf::{branch_from_hopf, find_hopf_points};
use super::shooting::{Orbit, Section, orbit_samples, solve_orbit, solve_orbit_on};
use crate::continuation::{EvalError, NewtonSettings};

/// How an orbit was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Found {
    /// On the branch born at a Hopf point.
    HopfBranch,
    /// As the settled motion of a simulation.
    Simulation,
    /// On the branch continued from a simulated cycle.
    SimulatedBranch,
}

/// One orbit at the point.
#[derive(Clone, Debug, PartialEq)]
pub struct Cycle {
    /// The orbit.
    pub orbit: Orbit,
    /// max |x_i − x_eq,i| over it.
    pub amplitude: Vec<f64>,
    /// How it was found.
    pub found: Found,
}

/// What to search.
#[derive(Clone, Debug, PartialEq)]
pub struct CensusSettings {
    /// The parameter the branches are continued in.
    pub param: usize,
    /// Its window.
    pub range: (f64, f64),
    /// Samples of the window when looking for Hopf points.
    pub hopf_samples: usize,
    /// Initial states of the simulations.
    pub starts: Vec<Vec<f64>>,
    /// Simulated time bound per start [s].
    pub t_max_s: f64,
    /// Branch point bound.
    pub max_points: usize,
    /// Integrator.
    pub flow: FlowSettings,
}

/// Newton on the crossings of a branch with a parameter value ([`crossings`]): damped, 12
/// iterations, corrections to 1e-8.
pub const CROSSING_NEWTON: NewtonSettings = NewtonSettings {
    max_iterations: 12,
    tol: 1e-8,
    damped: true,
};

/// Where the branch crosses parameter value `p`: Newton from the interpolated orbit.
pub fn crossings<F: Family>(
    f: &F,
    pts: &[BranchPoint],
    param: usize,
    p: f64,
    flow: &FlowSettings,
) -> Vec<Orbit> {
    crossings_with(f, pts, param, p, flow, &CROSSING_NEWTON)
}

/// [`crossings`] with Newton's settings given (the tyre's shots have a residual floor of ≈ 1e-6,
/// so its crossings are refined to a looser tolerance).
pub fn crossings_with<F: Family>(
    f: &F,
    pts: &[BranchPoint],
    param: usize,
    p: f64,
    flow: &FlowSettings,
    newton: &NewtonSettings,
) -> Vec<Orbit> {
    let mut out = Vec::new();
    for w in pts.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let (pa, pb) = (a.params[param], b.params[param]);
        if (pa - p) * (pb - p) > 0.0 || pa == pb {
            continue;
        }
        let t = (p - pa) / (pb - pa);
        let x0: Vec<f64> =
            a.x0.iter()
                .zip(&b.x0)
                .map(|(x, y)| x + t * (y - x))
                .collect();
        let per = a.period_s + t * (b.period_s - a.period_s);
        if let Ok(o) = solve_orbit(f, &x0, per, flow, newton) {
            out.push(o);
        }
    }
    out
}

/// The section the simulations' crossings lie on: component 0 through the equilibrium's value (a
/// plane across the flow at the crossing would be near-tangent to a sharp orbit there).
pub fn crossing_section(eq: &[f64]) -> Section {
    Section {
        k: 0,
        value: eq.first().copied().unwrap_or(0.0),
    }
}

/// The settled cycle of a simulation from `x0`: the state at an upward crossing of component 0
/// through `eq[0]` once consecutive crossings repeat (period and state to 1e-4), or `None` if
/// the motion decays, leaves the domain or does not settle within `t_max_s`.
pub fn settle<F: Family>(
    f: &F,
    eq: &[f64],
    x0: &[f64],
    t_max_s: f64,
    flow: &FlowSettings,
) -> Option<(Vec<f64>, f64)> {
    match crossing_guess(f, eq, x0, t_max_s, flow) {
        Some((x, p, true)) => Some((x, p)),
        _ => None,
    }
}

/// A start for Newton from a simulation from `x0`: its last upward crossing of component 0
/// through `eq[0]` and the period before it, whether or not consecutive crossings repeat to
/// [`settle`]'s 1e-4 (`None` if the motion decays or leaves the domain). Newton decides whether
/// an orbit is there: a sharp orbit's crossing state, linearly interpolated between the
/// integrator's steps, carries an error above that 1e-4 (the rigid wheel's cycle at B3.8,
/// k_l = 200 N/m crosses ψ = 0 at ψ̇ ≈ 207 rad/s), so [`settle`] alone would miss it.
pub fn cycle_guess<F: Family>(
    f: &F,
    eq: &[f64],
    x0: &[f64],
    t_max_s: f64,
    flow: &FlowSettings,
) -> Option<(Vec<f64>, f64)> {
    crossing_guess(f, eq, x0, t_max_s, flow).map(|(x, p, _)| (x, p))
}

/// The last upward crossing of component 0 through `eq[0]` of a simulation from `x0` and the
/// time since the one before, once they repeat (then `true`) or at `t_max_s`; `None` if the
/// motion decays or leaves the domain first.
pub fn crossing_guess<F: Family>(
    f: &F,
    eq: &[f64],
    x0: &[f64],
    t_max_s: f64,
    flow: &FlowSettings,
) -> Option<(Vec<f64>, f64, bool)> {
    let n = f.dim();
    let sc = f.state_scale();
    let mut prev: Option<(f64, Vec<f64>)> = None;
    let mut last: Option<(f64, Vec<f64>)> = None;
    let mut found: Option<(Vec<f64>, f64, bool)> = None;
    let mut decayed = false;
    let mut lastx = x0.to_vec();
    let mut lastt = 0.0;
    let _ = integrate(f, x0, t_max_s, &[], &[], flow, |t, x| {
        let d = (0..n)
            .map(|i| ((x[i] - eq[i]) / sc[i]).abs())
            .fold(0.0, f64::max);
        if t > 0.0 && lastx[0] - eq[0] < 0.0 && x[0] - eq[0] >= 0.0 {
            // linear interpolation to the crossing
            let s = (eq[0] - lastx[0]) / (x[0] - lastx[0]);
            let tc = lastt + s * (t - lastt);
            let xc: Vec<f64> = (0..n).map(|i| lastx[i] + s * (x[i] - lastx[i])).collect();
            if let (Some((t1, _)), Some((t2, x2))) = (&prev, &last) {
                let (p1, p2) = (t2 - t1, tc - t2);
                let dx = (0..n)
                    .map(|i| ((xc[i] - x2[i]) / sc[i]).abs())
                    .fold(0.0, f64::max);
                if (p2 - p1).abs() < 1e-4 * p2 && dx < 1e-4 {
                    found = Some((xc.clone(), p2, true));
                    return false;
                }
                found = Some((xc.clone(), p2, false));
            }
            prev = last.take();
            last = Some((tc, xc));
        }
        lastx.copy_from_slice(x);
        lastt = t;
        // decayed to the equilibrium
        decayed = t > 0.2 * t_max_s && d < 1e-6;
        !decayed
    });
    if decayed { None } else { found }
}

/// A [`Cycle`] of an orbit found some way (its amplitudes measured).
pub fn cycle_of<F: Family>(f: &F, o: Orbit) -> Result<Cycle, EvalError> {
    let samples = orbit_samples(f, &o.x0, o.period_s, 4, &FlowSettings::default())?;
    let n = o.x0.len();
    let mut amp = vec![0.0f64; n];
    for (_, x) in &samples {
        for i in 0..n {
            amp[i] = amp[i].max(x[i].abs());
        }
    }
    Ok(Cycle {
        orbit: o,
        amplitude: amp,
        found: Found::HopfBranch,
    })
}

/// The same orbit, whatever point on it x0 is: equal periods and amplitudes.
fn same(a: &Cycle, period_s: f64, amp: &[f64]) -> bool {
    (a.orbit.period_s - period_s).abs() < 1e-4 * period_s
        && a.amplitude
            .iter()
            .zip(amp)
            .all(|(x, y)| (x - y).abs() <= 1e-3 * x.abs().max(y.abs()))
}

/// Every periodic orbit of `f` at its current parameters, as described in the module docs, and
/// the branches computed on the way (each with its end).
pub fn cycles_at<F: Family>(
    f: &F,
    eq: &[f64],
    s: &CensusSettings,
) -> Result<(Vec<Cycle>, Vec<Branch<F>>), EvalError> {
    let p = f.param(s.param);
    let mut found: Vec<Cycle> = Vec::new();
    let mut branches: Vec<Branch<F>> = Vec::new();
    let add = |found: &mut Vec<Cycle>, o: Orbit, how: Found| -> Result<(), EvalError> {
        let samples = orbit_samples(f, &o.x0, o.period_s, 4, &s.flow)?;
        let mut amp = vec![0.0f64; eq.len()];
        for (_, x) in &samples {
            for i in 0..eq.len() {
                amp[i] = amp[i].max((x[i] - eq[i]).abs());
            }
        }
        if !found.iter().any(|c| same(c, o.period_s, &amp)) {
            found.push(Cycle {
                orbit: o,
                amplitude: amp,
                found: how,
            });
        }
        Ok(())
    };
    let mut bs = BranchSettings::new(s.param, s.range);
    bs.max_points = s.max_points;
    bs.flow = s.flow;
    for h in find_hopf_points(f, eq, s.param, s.range, s.hopf_samples)? {
        if let Ok(mut b) = branch_from_hopf(f, eq, &h, 0.01, bs.clone()) {
            b.run();
            for o in crossings(f, &b.points, s.param, p, &s.flow) {
                add(&mut found, o, Found::HopfBranch)?;
            }
            branches.push(b);
        }
    }
    for x0 in &s.starts {
        let Some((xc, per)) = cycle_guess(f, eq, x0, s.t_max_s, &s.flow) else {
            continue;
        };
        let Ok(o) = solve_orbit_on(
            f,
            &xc,
            per,
            &crossing_section(eq),
            &s.flow,
            &NewtonSettings {
                max_iterations: 12,
                tol: 1e-8,
                damped: true,
            },
        ) else {
            continue;
        };
        let known = found.len();
        add(&mut found, o.clone(), Found::Simulation)?;
        if found.len() == known {
            continue; // an attractor already found: its branch is known too
        }
        // its branch both ways: the unstable partner of an isola
        for sense in [1.0, -1.0] {
            if let Ok(mut b) = Branch::from_orbit(f.clone(), &o, eq.to_vec(), sense, bs.clone()) {
                b.run();
                for c in crossings(f, &b.points, s.param, p, &s.flow) {
                    add(&mut found, c, Found::SimulatedBranch)?;
                }
                branches.push(b);
            }
        }
    }
    found.sort_by(|a, b| a.amplitude[0].total_cmp(&b.amplitude[0]));
    Ok((found, branches))
}
