//! What the tyre's speed-sweep panel depends on (issue 10; the seed's Fig 5.23, sec. 5.3.5): the
//! rig of Table 5.4 at one caster length l with added inertia J_A+ (5.1), the speed range and
//! count, sliding with the rig's friction (F_z = 180 N, µs = 1.5, µd = 1.0) or pure rolling, and
//! whether the unstable branch is bisected. Persisted and in the link (`sweep`, `swl`, `swja`,
//! `swfrom`, `swto`, `swn`, `swslide`, `swedge`).

use crate::model::ModelKind;
use crate::model::presets::Presets;
use crate::sim::sweep::SweepSpec;
use crate::sim::tyre::{Friction, TyreSimConfig};
use serde::{Deserialize, Serialize};

/// The sweep's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TyreSweepSettings {
    /// Caster length l [m].
    pub caster_m: f64,
    /// The rig's added yaw inertia J_A+ [kg m²] of (5.1).
    pub extra_inertia_kgm2: f64,
    /// Lowest speed [m/s].
    pub from_m_per_s: f64,
    /// Highest speed [m/s].
    pub to_m_per_s: f64,
    /// Speeds, equally spaced including both ends.
    pub speeds: usize,
    /// Partial sliding with the rig's friction (sec. 5.3.2) on.
    pub sliding: bool,
    /// Bisect for the unstable branch (the basin edge) at each linearly stable speed.
    pub unstable_branch: bool,
}

impl Default for TyreSweepSettings {
    /// Fig 5.23: l = 0.300 m, J_A+ = 3.17 kg m², 0.2–0.9 m/s in 15 speeds, sliding, with the
    /// unstable branch.
    fn default() -> Self {
        TyreSweepSettings {
            caster_m: 0.3,
            extra_inertia_kgm2: 3.17,
            from_m_per_s: 0.2,
            to_m_per_s: 0.9,
            speeds: 15,
            sliding: true,
            unstable_branch: true,
        }
    }
}

impl TyreSweepSettings {
    /// The rig's caster lengths offered [m] (Table 5.4's rig, Figs 5.9–5.10).
    pub const L_RANGE_M: (f64, f64) = (0.005, 0.36);
    /// The belt's speeds offered [m/s].
    pub const V_RANGE_M_PER_S: (f64, f64) = (0.05, 5.0);
    /// Most speeds of the page's sweep (each up to 60 s simulated, twice).
    pub const MAX_SPEEDS: usize = 60;
    /// Mesh intervals of the contact line (the seed's 100).
    pub const MESH: usize = 100;

    /// The accepted ranges, or what is out of them.
    pub fn check(&self) -> Result<(), String> {
        let within = |x: f64, (lo, hi): (f64, f64)| x.is_finite() && x >= lo && x <= hi;
        let mut bad = Vec::new();
        if !within(self.caster_m, Self::L_RANGE_M) {
            bad.push(format!("l = {} m (0.005–0.36)", self.caster_m));
        }
        if !within(
            self.extra_inertia_kgm2,
            (
                0.0,
                crate::app::state::rig_chart::RigChart::MAX_EXTRA_INERTIA_KGM2,
            ),
        ) {
            bad.push(format!("J_A+ = {} kg m² (0–10)", self.extra_inertia_kgm2));
        }
        let (v0, v1) = Self::V_RANGE_M_PER_S;
        if !within(self.from_m_per_s, (v0, v1))
            || !within(self.to_m_per_s, (v0, v1))
            || self.to_m_per_s <= self.from_m_per_s
        {
            bad.push(format!(
                "speeds {}–{} m/s (0.05 ≤ from < to ≤ 5)",
                self.from_m_per_s, self.to_m_per_s
            ));
        }
        if !(2..=Self::MAX_SPEEDS).contains(&self.speeds) {
            bad.push(format!(
                "n = {} speeds (2–{})",
                self.speeds,
                Self::MAX_SPEEDS
            ));
        }
        if bad.is_empty() {
            Ok(())
        } else {
            Err(bad.join(", "))
        }
    }

    /// The sweep these settings describe: the rig's tyre (Table 5.4, J_A(l) of (5.1)) at the first
    /// speed, ψ̇(0) = −0.1 rad/s as in the seed's ch. 5 runs, mesh 100, the rig's friction with
    /// the seed's split integration, settling as [`crate::sim::sweep::SettleSettings::default`].
    pub fn spec(&self) -> Result<SweepSpec, String> {
        self.check()?;
        let t = Presets::get()
            .rig
            .tyre(self.from_m_per_s, self.caster_m, self.extra_inertia_kgm2);
        let base = TyreSimConfig {
            friction: self.sliding.then(Friction::rig),
            psi_dot0_rad_per_s: -0.1,
            mesh: Self::MESH,
            ..TyreSimConfig::new(t)
        };
        let mut spec = SweepSpec::new(
            base,
            ModelKind::Steer,
            (self.from_m_per_s, self.to_m_per_s),
            self.speeds,
        );
        spec.bisect = self.unstable_branch;
        spec.validate().map_err(|e| e.to_string())?;
        Ok(spec)
    }
}

/// Whether the branches are drawn and at which mesh (persisted; the link's `swbr`, `swbm`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TyreBranchSettings {
    /// Draw the pure-rolling orbit branches in the sweep's amplitude diagram.
    pub on: bool,
    /// Mesh intervals of the contact line ([`Self::MESHES`]).
    pub mesh: usize,
}

impl Default for TyreBranchSettings {
    fn default() -> Self {
        TyreBranchSettings {
            on: true,
            mesh: Self::DEFAULT_MESH,
        }
    }
}

impl TyreBranchSettings {
    /// The meshes offered: 20 and 40 (quick previews) and 100, where the row's folds are
    /// converged to ~1e-3 m/s (Newton–Picard shooting, issue 21: the Fig 5.23 row natively in
    /// ≈ 1, 3 and 9 s on one thread).
    pub const MESHES: [usize; 3] = [20, 40, 100];
    /// The mesh by default.
    pub const DEFAULT_MESH: usize = 100;
    /// Most points per branch (followed to A_ψ = 1 rad by [`long_branch_settings`]).
    pub const MAX_POINTS: usize = 400;

    /// The mesh if it is one offered, or what is wrong.
    pub fn check(&self) -> Result<(), String> {
        if Self::MESHES.contains(&self.mesh) {
            Ok(())
        } else {
            Err(format!("orbit mesh {} (20, 40 or 100)", self.mesh))
        }
    }
}
