//! The checks, generic over a simulated [`Family`]: each returns rows comparing two independent
//! methods for one nonlinear number.

use super::sim::{Simulated, ValidationError, advance, decay_ratio, peaks_from, periods, settled};
use super::{Quantity, Row};
use crate::continuation::NewtonSettings;
use crate::orbit::branch::{Branch, BranchEvent, BranchPoint};
use crate::orbit::criticality::{Criticality, Sense};
use crate::orbit::field::Family;
use crate::orbit::flow::FlowSettings;
use crate::orbit::fold::refine_fold;
use crate::orbit::hopf::HopfPoint;
use crate::orbit::shooting::{Orbit, orbit_samples, solve_orbit};

/// +1 subcritical, −1 supercritical, 0 undecided.
fn sense_value(s: Sense) -> f64 {
    match s {
        Sense::Subcritical => 1.0,
        Sense::Supercritical => -1.0,
        Sense::Undecided => 0.0,
    }
}

/// The trend of a run's peaks: +1 growing, −1 decaying, 0 within `noise` (after `skip` periods).
fn trend(peaks: &[f64], skip: usize, noise: f64) -> i32 {
    if peaks.len() < skip + 2 {
        // it stopped oscillating: decayed
        return -1;
    }
    let d = peaks[peaks.len() - 1] - peaks[skip];
    if d > noise {
        1
    } else if d < -noise {
        -1
    } else {
        0
    }
}

/// The sense rows of one Hopf point: l₁ against the check orbit's side, and l₁ against
/// simulations (at the check orbit's parameter from 10 % inside and outside it; at the mirror
/// parameter on the other side of the Hopf point from the check orbit's state).
pub fn sense_rows<F: Simulated>(
    f: &F,
    c: &Criticality,
    model: &str,
    point: &str,
    max_periods: usize,
) -> Vec<Row> {
    let h = &c.hopf;
    let l1 = sense_value(c.sense);
    let mut rows = Vec::new();
    let l1_note = format!(
        "l1 = {:.4e} ± {:.1e} at {} = {:.6}",
        c.normal_form.l1,
        c.l1_error,
        f.param_names()[h.param],
        h.value
    );
    let check = match &c.check {
        Ok(k) => k,
        Err(e) => {
            rows.push(Row::failed(
                model,
                point,
                Quantity::Sense,
                "l1 (normal form)",
                "branch check orbit side",
                format!("{l1_note}; the check orbit failed: {e}"),
            ));
            return rows;
        }
    };
    let side = sense_value(check.sense);
    rows.push(Row::new(
        model,
        point,
        Quantity::Sense,
        ("l1 (normal form)", l1),
        ("branch check orbit side", side),
        0.0,
        format!(
            "{l1_note}; orbit A_psi = {:.4} rad at offset {:.3e}",
            check.orbit.amplitude[0], check.offset
        ),
    ));
    rows.push(sim_sense_row(f, c, l1, &l1_note, model, point, max_periods));
    rows
}

fn sim_sense_row<F: Simulated>(
    f: &F,
    c: &Criticality,
    l1: f64,
    l1_note: &str,
    model: &str,
    point: &str,
    max_periods: usize,
) -> Row {
    let methods = ("l1 (normal form)", "simulations both sides");
    let Ok(check) = &c.check else {
        return Row::failed(
            model,
            point,
            Quantity::Sense,
            methods.0,
            methods.1,
            "no check orbit",
        );
    };
    let h = &c.hopf;
    let a = check.orbit.amplitude[0];
    let x0 = &check.orbit.x0;
    let run = || -> Result<(i32, i32, i32), ValidationError> {
        let g = f.with_param(h.param, h.value + check.offset)?;
        let o = f.with_param(h.param, h.value - check.offset)?;
        let scaled = |s: f64| -> Vec<f64> { x0.iter().map(|v| v * s).collect() };
        let t_max = check.orbit.period_s * (max_periods as f64 + 2.0);
        let noise = 1e-4 * a;
        let inside = trend(&peaks_from(&g, &scaled(0.9), max_periods, t_max)?, 1, noise);
        let outside = trend(&peaks_from(&g, &scaled(1.1), max_periods, t_max)?, 1, noise);
        let other = trend(&peaks_from(&o, x0, max_periods, t_max)?, 1, noise);
        Ok((inside, outside, other))
    };
    match run() {
        Ok((i, o, m)) => {
            let s = match (i, o, m) {
                (-1, 1, 1) => Sense::Subcritical,
                (1, -1, -1) => Sense::Supercritical,
                _ => Sense::Undecided,
            };
            let word = |t: i32| match t {
                1 => "grows",
                -1 => "decays",
                _ => "flat",
            };
            Row::new(
                model,
                point,
                Quantity::Sense,
                (methods.0, l1),
                (methods.1, sense_value(s)),
                0.0,
                format!(
                    "{l1_note}; at the check orbit (A_psi {a:.4}) 0.9x {}, 1.1x {}; across the Hopf point {}",
                    word(i),
                    word(o),
                    word(m)
                ),
            )
        }
        Err(e) => Row::failed(model, point, Quantity::Sense, methods.0, methods.1, e),
    }
}

/// A stable orbit found twice: the settled simulation from `x_start` (after `t_settle_s`) and
/// shooting started from it (each of `tries`' integrator and Newton in turn until one
/// converges); rows for its amplitude, frequency and leading multiplier (against
/// the decay of a simulation started off it). `Ok(None)`: the simulation does not oscillate or
/// has not settled (a drift above 1e-4 of the peak per period).
pub fn orbit_rows<F: Simulated>(
    f: &F,
    x_start: &[f64],
    t_settle_s: f64,
    tries: &[(FlowSettings, NewtonSettings)],
    model: &str,
    point: &str,
) -> Result<Option<Vec<Row>>, ValidationError> {
    let mut sim = f.simulator(x_start)?;
    // a run that leaves the model's domain (|ψ| → π/2) has no orbit to compare: skipped
    let Ok(mut s) = settled(sim.as_mut(), t_settle_s, 6) else {
        return Ok(None);
    };
    // a slow approach: settle longer (bounded)
    for _ in 0..3 {
        match &s {
            Some(m) if m.drift.abs() > 2e-5 => {
                let Ok(again) = settled(sim.as_mut(), t_settle_s, 6) else {
                    return Ok(None);
                };
                s = again;
            }
            _ => break,
        }
    }
    let Some(m) = s else { return Ok(None) };
    // still drifting by more than 1e-4 of its peak per period after the settling: a transient
    // (a slow decay to the straight rolling, as at Table 4.2's point B), no orbit to compare
    if m.drift.abs() > 1e-4 {
        return Ok(None);
    }
    let mut errors = Vec::new();
    let mut solved = None;
    for (flow, newton) in tries {
        match solve_orbit(f, &m.start.0, m.start.1, flow, newton) {
            Ok(o) => {
                solved = Some((o, flow));
                break;
            }
            Err(e) => errors.push(e),
        }
    }
    let Some((o, flow)) = solved else {
        return Err(ValidationError::NoOrbit(errors));
    };
    let samples = orbit_samples(f, &o.x0, o.period_s, 8, flow)?;
    // each component's amplitude (half its range) over the orbit; ψ's as max |ψ|
    let mut lo = vec![f64::INFINITY; f.dim()];
    let mut hi = vec![f64::NEG_INFINITY; f.dim()];
    for (_, x) in &samples {
        for (k, v) in x.iter().enumerate() {
            lo[k] = lo[k].min(*v);
            hi[k] = hi[k].max(*v);
        }
    }
    let amplitudes: Vec<f64> = lo.iter().zip(&hi).map(|(l, h)| 0.5 * (h - l)).collect();
    let a_orb = samples
        .iter()
        .fold(0.0f64, |acc, (_, x)| acc.max(x[0].abs()));
    let f_orb = 1.0 / o.period_s;
    let note = format!(
        "simulated {:.0} s, last-period drift {:.1e}; orbit {}",
        m.t_s,
        m.drift,
        if o.stable() { "stable" } else { "UNSTABLE" }
    );
    let mut rows = vec![
        Row::new(
            model,
            point,
            Quantity::Amplitude,
            ("shooting A_psi [rad]", a_orb),
            ("settled simulation", m.amplitude_psi_rad),
            1e-3 * a_orb,
            note.clone(),
        ),
        Row::new(
            model,
            point,
            Quantity::Frequency,
            ("shooting 1/T [Hz]", f_orb),
            ("settled simulation", m.frequency_hz),
            1e-3 * f_orb,
            note,
        ),
    ];
    if o.stable() {
        match floquet_row(f, &o, &amplitudes, model, point) {
            Ok(r) => rows.push(r),
            Err(why) => {
                for r in &mut rows {
                    r.note.push_str(&format!("; no Floquet row: {why}"));
                }
            }
        }
    }
    Ok(Some(rows))
}

/// The leading nontrivial |μ| of a stable orbit against the per-period decay of the peak's
/// changes in a simulation started off it: along the multiplier's eigenvector of the
/// monodromy matrix when μ is real (so the other modes, some of them nearly as slow in the
/// tyre, do not blend into the decay), else 2 % outside the orbit. `Err` (why) when the decay
/// is too fast to measure (below the simulation's noise within three periods).
fn floquet_row<F: Simulated>(
    f: &F,
    o: &Orbit,
    amplitudes: &[f64],
    model: &str,
    point: &str,
) -> Result<Row, ValidationError> {
    let a = amplitudes.first().copied().unwrap_or(0.0);
    let mu = o
        .nontrivial_multipliers()
        .into_iter()
        .max_by(|p, q| p.norm().total_cmp(&q.norm()));
    let methods = ("shooting |mu|max", "perturbed simulation decay");
    let Some(mu) = mu else {
        return Ok(Row::failed(
            model,
            point,
            Quantity::Floquet,
            methods.0,
            methods.1,
            "no multipliers",
        ));
    };
    let r = mu.norm();
    // periods for the change to fall by 1e-4, bounded
    let n = ((1e-4f64).ln() / r.clamp(1e-3, 0.999).ln()).ceil() as usize;
    let n = n.clamp(8, 400) + 2;
    let real = mu.im.abs() <= 1e-9;
    let along = if real {
        real_eigenvector(&o.monodromy.matrix(), mu.re)
    } else {
        None
    };
    let (x, how): (Vec<f64>, &str) = match &along {
        // no component moved by more than 2 % of its amplitude on the orbit
        Some(v) => {
            let worst = v
                .iter()
                .zip(amplitudes)
                .map(|(d, amp)| d.abs() / amp.max(1e-6 * a))
                .fold(0.0f64, f64::max);
            let scale = 0.02 / worst.max(1e-12);
            (
                o.x0.iter().zip(v).map(|(x, d)| x + scale * d).collect(),
                "started along its eigenvector",
            )
        }
        None => (
            o.x0.iter().map(|v| v * 1.02).collect(),
            "started 2 % outside",
        ),
    };
    let res = peaks_from(f, &x, n, o.period_s * (n as f64 + 2.0));
    let kind = if !real {
        "complex pair"
    } else if mu.re < 0.0 {
        "real < 0"
    } else {
        "real > 0"
    };
    match res.map(|p| decay_ratio(&p, 1, decay_floor(&p, a))) {
        Ok(Some((est, used))) => Ok(Row::new(
            model,
            point,
            Quantity::Floquet,
            (methods.0, r),
            (methods.1, est),
            // 5 % of the decay per period 1 − |μ| (5 % of |μ| itself would not tell a weakly
            // stable orbit from an unstable one)
            0.05 * (1.0 - r).abs(),
            format!(
                "mu = {:.4}{:+.4}i ({kind}); {how}, {used} periods of decay",
                mu.re, mu.im
            ),
        )),
        Ok(None) => Err(ValidationError::DecayTooFast { mu_abs: r }),
        Err(e) => Ok(Row::failed(
            model,
            point,
            Quantity::Floquet,
            methods.0,
            methods.1,
            e.to_string(),
        )),
    }
}

/// The level below which a run's peak changes are the simulation's noise (the peak between
/// fixed steps, the tyre's transport): 20 × the median |change| over the run's last quarter
/// (where the decay has long reached it), and at least 1e-9 of the amplitude `a`.
fn decay_floor(peaks: &[f64], a: f64) -> f64 {
    let mut tail: Vec<f64> = peaks
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .skip(3 * peaks.len().saturating_sub(1) / 4)
        .collect();
    tail.sort_by(f64::total_cmp);
    let median = tail.get(tail.len() / 2).copied().unwrap_or(0.0);
    (20.0 * median).max(1e-12 + 1e-9 * a)
}

/// The eigenvector of `m` for its real eigenvalue `mu`, by inverse iteration with a shift just
/// beside `mu`, scaled to max-norm 1; `None` if the solve fails or does not settle.
fn real_eigenvector(m: &nalgebra::DMatrix<f64>, mu: f64) -> Option<Vec<f64>> {
    let n = m.nrows();
    let shift = mu + 1e-7 * mu.abs().max(1e-3);
    let lu = (m - nalgebra::DMatrix::identity(n, n) * shift).lu();
    let mut v = nalgebra::DVector::from_element(n, 1.0 / (n as f64).sqrt());
    for _ in 0..4 {
        let w = lu.solve(&v)?;
        let norm = w.amax();
        if !norm.is_finite() || norm == 0.0 {
            return None;
        }
        v = w / norm;
    }
    // it settled when m v = mu v to well within the multipliers' spacing
    let res = (m * &v - &v * mu).amax();
    (res < 1e-6 * m.amax().max(1.0)).then(|| v.iter().copied().collect())
}

/// The extreme fold of branch `b` from Hopf point `h` (the one furthest into the side where the
/// equilibrium is stable), refined by the fold system where it converges (else the branch's
/// quadratic estimate, said in the note), and the stable orbit beyond it nearest the fold in
/// the parameter, with the amplitude at the fold.
pub fn extreme_fold<'a, F: Family>(
    h: &HopfPoint,
    b: &'a Branch<F>,
) -> Option<(f64, &'a BranchPoint, f64, String)> {
    let stable_dir = -h.re_dlambda_dp.signum();
    let (event, after, value) = b
        .events
        .iter()
        .filter_map(|e| match e {
            BranchEvent::Fold { after, value } => Some((e, *after, *value)),
            _ => None,
        })
        .max_by(|a, c| ((a.2 - h.value) * stable_dir).total_cmp(&((c.2 - h.value) * stable_dir)))?;
    if (value - h.value) * stable_dir <= 0.0 {
        return None; // no fold on the stable side: no hysteresis loop
    }
    let fold_amp = b.points.get(after).map(|p| p.amplitude[0])?;
    // the stable orbit beyond the fold nearest it: the down-sweep from there is short
    let start = b.points[after + 1..]
        .iter()
        .filter(|p| p.stable)
        .min_by(|a, c| {
            (a.params[h.param] - value)
                .abs()
                .total_cmp(&(c.params[h.param] - value).abs())
        })?;
    let (fold, how) = match refine_fold(b, event) {
        Ok(fp) if (fp.params[h.param] - value).abs() < 0.05 * value.abs().max(1e-3) => (
            fp.params[h.param],
            format!("fold refined (branch estimate {value:.6})"),
        ),
        Ok(_) | Err(_) => (value, "fold: the branch's quadratic estimate".to_string()),
    };
    Some((fold, start, fold_amp, how))
}

/// Quasi-static sweeps in `h.param`: down from the stable orbit `start` through the fold at
/// `fold` (each simulation from the previous one's end state, `t_step_s` each) to where the
/// shimmy dies, and up from straight rolling (a 1e-3 rad start, renewed while it is smaller; from
/// beyond the fold, or 15 steps before the Hopf point in a wider loop) to where it appears; the edges against the fold and the Hopf point, tolerance one `step`.
#[allow(clippy::too_many_arguments)]
pub fn fold_rows<F: Simulated>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    fold: f64,
    start: &BranchPoint,
    fold_amp: f64,
    fold_note: &str,
    step: f64,
    t_step_s: f64,
    model: &str,
    point: &str,
) -> Vec<Row> {
    let p = h.param;
    let name = f.param_names()[p];
    let dir = (fold - start.params[p]).signum();
    let down = || -> Result<Option<(f64, f64)>, ValidationError> {
        let mut x = start.x0.clone();
        let kmax = ((fold - start.params[p]).abs() / step).ceil() as usize + 6;
        let mut last_alive = start.params[p];
        for k in 1..=kmax {
            let pk = start.params[p] + dir * step * k as f64;
            let g = f.with_param(p, pk)?;
            let mut sim = g.simulator(&x)?;
            advance(sim.as_mut(), t_step_s)?;
            let ps = periods(sim.as_mut(), 2, 20.0)?;
            x = sim.state();
            // on the stable branch the amplitude stays above the fold's; below it, past the fold
            let alive = ps.last().is_some_and(|q| q.peak > fold_amp);
            if !alive {
                return Ok(Some((last_alive, pk)));
            }
            last_alive = pk;
        }
        Ok(None)
    };
    let up = || -> Result<Option<(f64, f64)>, ValidationError> {
        // from beyond the fold, or 15 steps before the Hopf point if the loop is wider (the
        // equilibrium stays attracting small starts across the whole loop; the edge is the point)
        let loop_steps = ((fold - h.value).abs() / step).ceil() + 2.0;
        let p0 = h.value + dir * step * loop_steps.min(15.0);
        let kmax = ((h.value - p0).abs() / step).ceil() as usize + 6;
        let mut last_quiet = p0;
        let kick = |n: usize| -> Vec<f64> {
            let mut v = eq.to_vec();
            v[0] += 1e-3;
            v.truncate(n);
            v
        };
        let mut x = kick(eq.len());
        for k in 0..=kmax {
            let pk = p0 - dir * step * k as f64;
            let g = f.with_param(p, pk)?;
            if x[0].abs().max(x[1].abs() * 1e-2) < 1e-3 {
                x = kick(eq.len());
            }
            let mut sim = g.simulator(&x)?;
            let ps = periods(sim.as_mut(), 1_000_000, t_step_s)?;
            x = sim.state();
            let peaks: Vec<f64> = ps.iter().map(|q| q.peak).collect();
            // the second half of the run: the kick's fast modes have gone
            if trend(&peaks, peaks.len() / 2, 1e-9) > 0 {
                return Ok(Some((last_quiet, pk)));
            }
            last_quiet = pk;
        }
        Ok(None)
    };
    let mut rows = Vec::new();
    match down() {
        Ok(Some((alive, dead))) => rows.push(Row::new(
            model,
            point,
            Quantity::Fold,
            ("continuation fold", fold),
            ("down-sweep: shimmy dies", 0.5 * (alive + dead)),
            step,
            format!("{name}: alive at {alive:.5}, dead at {dead:.5} (step {step}, {t_step_s} s each); {fold_note}"),
        )),
        Ok(None) => rows.push(Row::failed(model, point, Quantity::Fold, "continuation fold", "down-sweep", format!("the shimmy did not die past the fold {fold:.4}"))),
        Err(e) => rows.push(Row::failed(model, point, Quantity::Fold, "continuation fold", "down-sweep", e)),
    }
    match up() {
        Ok(Some((quiet, grows))) => rows.push(Row::new(
            model,
            point,
            Quantity::HopfEdge,
            ("Hopf point (eigenvalues)", h.value),
            ("up-sweep: shimmy appears", 0.5 * (quiet + grows)),
            step,
            format!("{name}: decays at {quiet:.5}, grows at {grows:.5}; the hysteresis loop is [{fold:.5}, {:.5}]", h.value),
        )),
        Ok(None) => rows.push(Row::failed(model, point, Quantity::HopfEdge, "Hopf point", "up-sweep", "no growth met")),
        Err(e) => rows.push(Row::failed(model, point, Quantity::HopfEdge, "Hopf point", "up-sweep", e)),
    }
    rows
}
