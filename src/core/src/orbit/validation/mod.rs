//! The validation table (issue 18's last item): every nonlinear number computed twice, by
//! independent methods, and the two compared —
//! - **sense** at Hopf points: the first Lyapunov coefficient l₁ (normal form, Taylor jets)
//!   against the side of the branch's check orbit (shooting at A_ψ ≈ 0.04 rad), and against
//!   fixed-step simulations (starts 10 % inside and outside the check orbit, and across the Hopf
//!   point: subcritical ⇒ both leave the orbit and the far side grows);
//! - **amplitude and frequency** of stable orbits: shooting (adaptive integrator, Newton) against
//!   the settled simulation (RK4 / RK3 at a fixed step), 1e-3 relative;
//! - the **leading Floquet multiplier** |μ| of a stable orbit: shooting's monodromy matrix
//!   against the per-period decay of a simulation started 2 % off the orbit, 5 %;
//! - **folds**: the branch's fold (continuation) against the edge of a down-sweep of simulations
//!   (each from the previous end state) where the shimmy dies, and the Hopf point against the
//!   up-sweep's edge where it appears (the hysteresis loop), one sweep step.
//!
//! Models: the rigid wheel (3.19) of Table 3.1 and the stretched-string tyre in pure rolling
//! (Table 4.2 rows A–K, the Table 5.4 rig's row of Fig 5.23). Sizes: [`Size::Small`] (CI: three
//! points per kind, the tyre at mesh 20) and [`Size::Full`] (≥ 10 points per model, mesh 100).

pub mod checks;
pub mod markdown;
pub mod sim;

pub use markdown::markdown;

use crate::continuation::EvalError;
use crate::continuation::NewtonSettings;
use crate::model::presets::Presets;
use crate::orbit::branch::BranchSettings;
use crate::orbit::criticality::criticality;
use crate::orbit::field::{Family, VectorField};
use crate::orbit::flow::FlowSettings;
use crate::orbit::hopf::{branch_from_hopf, find_hopf_points};
use crate::orbit::rigid::{RigidFamily, param as rparam};
use crate::orbit::shooting::ORBIT_NEWTON;
use crate::orbit::trolley::{EQUILIBRIUM, trolley};
use crate::orbit::tyre::{
    TyreFamily, branch_settings, equilibrium, long_branch_settings, param as tparam,
};
use crate::orbit::tyre_cycles::{SETTLED_ORBIT_NEWTON, rig_pure_rolling};
use crate::orbit::tyre_sense::tyre_criticality;
use crate::sim::tyre::TyreSimConfig;
use serde::Serialize;

/// What a row compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// The sense of a Hopf bifurcation (+1 subcritical, −1 supercritical, 0 undecided).
    Sense,
    /// A stable orbit's A_ψ [rad].
    Amplitude,
    /// A stable orbit's frequency [Hz].
    Frequency,
    /// A stable orbit's leading nontrivial |μ|.
    Floquet,
    /// A fold of cycles in the swept parameter.
    Fold,
    /// The Hopf point as the up-sweep's edge.
    HopfEdge,
}

impl Quantity {
    /// The table's name.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Sense => "sense",
            Quantity::Amplitude => "amplitude",
            Quantity::Frequency => "frequency",
            Quantity::Floquet => "floquet",
            Quantity::Fold => "fold",
            Quantity::HopfEdge => "hopf_edge",
        }
    }
}

/// One row of the table.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct Row {
    /// "rigid" or "tyre".
    pub model: String,
    /// The parameters of the point.
    pub point: String,
    /// What is compared.
    pub quantity: Quantity,
    /// The first method.
    pub method_a: String,
    /// Its value (`None`: not computed).
    pub value_a: Option<f64>,
    /// The second method.
    pub method_b: String,
    /// Its value.
    pub value_b: Option<f64>,
    /// The absolute tolerance of |a − b| (sense: equal and decided).
    pub tolerance: f64,
    /// Whether the two agree.
    pub agree: bool,
    /// What was measured, or why it failed.
    pub note: String,
}

impl Row {
    /// A comparison; agrees when |a − b| ≤ tolerance (a sense: equal and decided).
    pub fn new(
        model: &str,
        point: &str,
        quantity: Quantity,
        a: (&str, f64),
        b: (&str, f64),
        tolerance: f64,
        note: String,
    ) -> Row {
        let agree = if quantity == Quantity::Sense {
            a.1 == b.1 && a.1 != 0.0
        } else {
            a.1.is_finite() && b.1.is_finite() && (a.1 - b.1).abs() <= tolerance
        };
        Row {
            model: model.into(),
            point: point.into(),
            quantity,
            method_a: a.0.into(),
            value_a: Some(a.1),
            method_b: b.0.into(),
            value_b: Some(b.1),
            tolerance,
            agree,
            note,
        }
    }

    /// A comparison that could not be made (counts as a disagreement), `why` in the note.
    pub fn failed(
        model: &str,
        point: &str,
        quantity: Quantity,
        a: &str,
        b: &str,
        why: impl std::fmt::Display,
    ) -> Row {
        Row {
            model: model.into(),
            point: point.into(),
            quantity,
            method_a: a.into(),
            value_a: None,
            method_b: b.into(),
            value_b: None,
            tolerance: 0.0,
            agree: false,
            note: why.to_string(),
        }
    }
}

/// How much to compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Size {
    /// CI: three points per model and kind, the tyre at mesh 20.
    Small,
    /// The docs' table: ≥ 10 points per model, the tyre at mesh 100.
    Full,
}

/// The work of a size.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Plan {
    points: usize,
    mesh: usize,
    sense_periods: usize,
    tyre_folds: bool,
}

impl Size {
    fn plan(self) -> Plan {
        match self {
            Size::Small => Plan {
                points: 3,
                mesh: 20,
                sense_periods: 60,
                tyre_folds: false,
            },
            Size::Full => Plan {
                points: 10,
                mesh: 100,
                sense_periods: 200,
                tyre_folds: true,
            },
        }
    }
}

/// The table's stages, in order: each a model and a kind of check.
pub const STAGES: [&str; 6] = [
    "rigid senses",
    "rigid orbits",
    "rigid folds",
    "tyre senses",
    "tyre orbits",
    "tyre folds",
];

/// The whole table at `size`; `stage_done(name)` is called after each of [`STAGES`] (a caller
/// times them or shows progress).
pub fn run(size: Size, stage_done: &mut dyn FnMut(&str)) -> Result<Vec<Row>, EvalError> {
    let plan = size.plan();
    let mut rows = Vec::new();
    for (k, name) in STAGES.iter().enumerate() {
        let part = match k {
            0 => rigid_sense_rows(&plan)?,
            1 => rigid_orbit_rows(&plan)?,
            2 => rigid_fold_rows(&plan)?,
            3 => tyre_sense_rows(&plan)?,
            4 => tyre_orbit_rows(&plan)?,
            _ if plan.tyre_folds => rig_fold_rows(plan.mesh.min(40))?,
            _ => Vec::new(),
        };
        rows.extend(part);
        stage_done(name);
    }
    Ok(rows)
}

/// The search range of the rigid wheel's Hopf points in l [m].
const RIGID_L_RANGE_M: (f64, f64) = (0.001, 0.3);

/// The rigid wheel's Hopf points in l: their senses (both occur: ζ_cr of Fig 3.5 lies between
/// these dampings).
fn rigid_sense_rows(plan: &Plan) -> Result<Vec<Row>, EvalError> {
    let mut rows = Vec::new();
    let range = RIGID_L_RANGE_M;
    // sense: Hopf points in l, both senses (ζ_cr of Fig 3.5 lies between these dampings)
    let hopf_cases = [
        (3.0, 0.5),
        (3.0, 4.0),
        (1.0, 1.0),
        (2.0, 6.0),
        (5.0, 0.28),
        (2.0, 0.5),
        (3.0, 0.2),
        (4.0, 0.5),
        (2.0, 1.0),
        (5.0, 0.5),
        (1.5, 0.3),
        (6.0, 0.4),
        (3.0, 1.5),
        (2.5, 0.8),
    ];
    let mut n = 0;
    for (v, bl) in hopf_cases {
        if n >= plan.points {
            break;
        }
        let f = RigidFamily::new(trolley(v, 0.1, bl, 100.0))?;
        let Some(h) = find_hopf_points(&f, &EQUILIBRIUM, rparam::L, range, 300)?
            .into_iter()
            .next()
        else {
            continue;
        };
        let c = criticality(&f, &EQUILIBRIUM, &h, BranchSettings::new(rparam::L, range))
            .map_err(|e| EvalError(e.to_string()))?;
        let g = f.with_param(rparam::L, h.value)?;
        let point = format!("v={v} b_l={bl} k_l=100 l_H={:.5}", h.value);
        rows.extend(checks::sense_rows(
            &g,
            &c,
            "rigid",
            &point,
            plan.sense_periods,
        ));
        n += 1;
    }
    Ok(rows)
}

/// The rigid wheel's stable orbits (amplitude, frequency, |μ|), from the settled simulation
/// from ψ0 = 1 rad.
fn rigid_orbit_rows(plan: &Plan) -> Result<Vec<Row>, EvalError> {
    let mut rows = Vec::new();
    let orbit_cases = [
        (3.0, 0.1, 0.5, 200.0),
        (3.0, 0.05, 0.5, 100.0),
        (2.0, 0.05, 0.5, 100.0),
        (4.0, 0.05, 0.5, 100.0),
        (5.0, 0.05, 0.28, 100.0),
        (3.0, 0.03, 0.2, 100.0),
        (2.0, 0.1, 0.5, 200.0),
        (4.0, 0.1, 0.5, 200.0),
        (1.5, 0.03, 0.5, 100.0),
        (6.0, 0.08, 0.4, 100.0),
        (3.0, 0.02, 1.0, 100.0),
        (2.5, 0.04, 0.3, 100.0),
        (5.0, 0.1, 0.5, 200.0),
        (3.0, 0.15, 0.5, 300.0),
    ];
    let mut n = 0;
    for (v, l, bl, kl) in orbit_cases {
        if n >= plan.points {
            break;
        }
        let f = RigidFamily::new(trolley(v, l, bl, kl))?;
        let point = format!("v={v} l={l} b_l={bl} k_l={kl}");
        match checks::orbit_rows(
            &f,
            &[1.0, 0.0, 0.0],
            30.0,
            &[(FlowSettings::default(), ORBIT_NEWTON)],
            "rigid",
            &point,
        ) {
            Ok(Some(r)) => {
                rows.extend(r);
                n += 1;
            }
            Ok(None) => {}
            Err(e) => rows.push(Row::failed(
                "rigid",
                &point,
                Quantity::Amplitude,
                "shooting",
                "settled simulation",
                e,
            )),
        }
    }
    Ok(rows)
}

/// The rigid wheel's folds of cycles in l at b_l = 0.5 N s/m (Fig 3.8) against sweeps.
fn rigid_fold_rows(plan: &Plan) -> Result<Vec<Row>, EvalError> {
    let mut rows = Vec::new();
    let range = RIGID_L_RANGE_M;
    let mut n = 0;
    for v in [2.5, 2.0, 1.5, 3.0, 1.2, 2.8, 1.8, 3.5] {
        if n >= plan.points.div_ceil(2).max(3) {
            break;
        }
        let f = RigidFamily::new(trolley(v, 0.1, 0.5, 100.0))?;
        let Some(h) = find_hopf_points(&f, &EQUILIBRIUM, rparam::L, range, 300)?
            .into_iter()
            .next()
        else {
            continue;
        };
        let Ok(mut b) = branch_from_hopf(
            &f,
            &EQUILIBRIUM,
            &h,
            1e-3,
            BranchSettings::new(rparam::L, range),
        ) else {
            continue;
        };
        b.run();
        let Some((fold, start, amp, how)) = checks::extreme_fold(&h, &b) else {
            continue;
        };
        let point = format!("v={v} b_l=0.5 k_l=100 (Fig 3.8), in l");
        rows.extend(checks::fold_rows(
            &f,
            &EQUILIBRIUM,
            &h,
            fold,
            start,
            amp,
            &how,
            2e-4,
            120.0,
            "rigid",
            &point,
        ));
        n += 1;
    }
    Ok(rows)
}

/// The tyre's shooting from a settled simulation, as the census tries it
/// ([`crate::orbit::tyre_cycles`]): the default integrator with Newton to 1e-5 (the shot's
/// residual floor is ≈ 1e-6), then, where that stalls at the floor, the branches' tighter
/// integrator (rtol 1e-9) with more iterations.
fn tyre_shooting() -> Vec<(FlowSettings, NewtonSettings)> {
    let tight = branch_settings(tparam::V, (0.0, 1.0)).flow;
    vec![
        (FlowSettings::default(), SETTLED_ORBIT_NEWTON),
        (
            tight,
            NewtonSettings {
                max_iterations: 25,
                ..SETTLED_ORBIT_NEWTON
            },
        ),
    ]
}

/// The tyre's configurations: Table 4.2's points (string, pure rolling) and the rig's row.
fn tyre_configs(mesh: usize) -> Vec<(String, TyreSimConfig)> {
    let ps = Presets::get();
    let mut out = Vec::new();
    for name in ["A", "C", "E", "G", "D", "F", "H", "I", "J", "K", "B"] {
        if let Some(p) = ps.tyre(name) {
            out.push((
                format!(
                    "Table 4.2 {name} (v={}, l={})",
                    p.tyre.speed_m_per_s, p.tyre.caster_m
                ),
                TyreSimConfig {
                    mesh,
                    ..TyreSimConfig::new(p.tyre)
                },
            ));
        }
    }
    let rig = |v: f64| {
        (
            format!("rig l=0.3 J_A+=3.17 v={v}"),
            rig_pure_rolling(v, 0.3, 3.17, mesh),
        )
    };
    // the rig's row early (the CI size takes the first points that shimmy), more of it last
    for v in [0.5, 0.6, 0.7] {
        out.insert(out.len().min(4), rig(v));
    }
    for v in [0.45, 0.55, 0.65, 0.8] {
        out.push(rig(v));
    }
    out
}

/// The tyre's Hopf points in v of the configurations' distinct rows (l, J): their senses.
fn tyre_sense_rows(plan: &Plan) -> Result<Vec<Row>, EvalError> {
    let mut rows = Vec::new();
    let cfgs = tyre_configs(plan.mesh);
    // sense: the Hopf points in v of the distinct rows (l, J) of the configurations
    let mut n = 0;
    let mut seen: Vec<(f64, f64)> = Vec::new();
    'rows: for (name, cfg) in &cfgs {
        let key = (cfg.tyre.caster_m, cfg.tyre.inertia_kgm2);
        if seen.contains(&key) {
            continue;
        }
        seen.push(key);
        let v = cfg.tyre.speed_m_per_s;
        let range = (0.2 * v, 2.5 * v);
        let f = TyreFamily::new(cfg)?;
        let eq = equilibrium(f.mesh());
        for h in find_hopf_points(&f, &eq, tparam::V, range, 40)? {
            if n >= plan.points {
                break 'rows;
            }
            let point = format!("{name}: row l={}, v_H={:.5}", cfg.tyre.caster_m, h.value);
            match tyre_criticality(cfg, &h, range, true) {
                Ok((c, _)) => {
                    let g = f.with_param(tparam::V, h.value)?;
                    rows.extend(checks::sense_rows(
                        &g,
                        &c,
                        "tyre",
                        &point,
                        plan.sense_periods,
                    ));
                }
                Err(e) => rows.push(Row::failed(
                    "tyre",
                    &point,
                    Quantity::Sense,
                    "l1",
                    "branch",
                    e.to_string(),
                )),
            }
            n += 1;
        }
    }
    Ok(rows)
}

/// The tyre's stable orbits from the configurations' starts (sec. 4.8).
fn tyre_orbit_rows(plan: &Plan) -> Result<Vec<Row>, EvalError> {
    let mut rows = Vec::new();
    let cfgs = tyre_configs(plan.mesh);
    let mut n = 0;
    for (name, cfg) in &cfgs {
        if n >= plan.points {
            break;
        }
        let f = TyreFamily::new(cfg)?;
        let mut x = vec![cfg.psi0_rad, cfg.psi_dot0_rad_per_s];
        x.extend(std::iter::repeat_n(0.0, f.dim() - 2));
        match checks::orbit_rows(&f, &x, 24.0, &tyre_shooting(), "tyre", name) {
            Ok(Some(r)) => {
                // a point counts when its |μ| could be measured as well
                if r.iter().any(|q| q.quantity == Quantity::Floquet) {
                    n += 1;
                }
                rows.extend(r);
            }
            Ok(None) => {}
            Err(e) => rows.push(Row::failed(
                "tyre",
                name,
                Quantity::Amplitude,
                "shooting",
                "settled simulation",
                e,
            )),
        }
    }
    Ok(rows)
}

/// The rig's row of Fig 5.23 (l = 0.3 m, J_A+ = 3.17 kg m²) in v: its lowest fold against a
/// down-sweep, its lower Hopf point against an up-sweep.
fn rig_fold_rows(mesh: usize) -> Result<Vec<Row>, EvalError> {
    let cfg = rig_pure_rolling(0.3, 0.3, 3.17, mesh);
    let f = TyreFamily::new(&cfg)?;
    let eq = equilibrium(f.mesh());
    let range = (0.2, 0.9);
    let point = format!("rig l=0.3 J_A+=3.17 (Fig 5.23), in v, mesh {mesh}");
    let Some(h) = find_hopf_points(&f, &eq, tparam::V, range, 40)?
        .into_iter()
        .next()
    else {
        return Ok(vec![Row::failed(
            "tyre",
            &point,
            Quantity::Fold,
            "continuation",
            "sweep",
            "no Hopf point",
        )]);
    };
    let mut b = branch_from_hopf(
        &f,
        &eq,
        &h,
        0.02,
        long_branch_settings(tparam::V, range, 400),
    )
    .map_err(|e| EvalError(e.to_string()))?;
    b.run();
    let Some((fold, start, amp, how)) = checks::extreme_fold(&h, &b) else {
        return Ok(vec![Row::failed(
            "tyre",
            &point,
            Quantity::Fold,
            "continuation",
            "sweep",
            "no fold below the Hopf point",
        )]);
    };
    Ok(checks::fold_rows(
        &f, &eq, &h, fold, start, amp, &how, 0.005, 20.0, "tyre", &point,
    ))
}
