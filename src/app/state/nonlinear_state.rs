//! What the rigid wheel's nonlinear mode depends on (seed ch. 3, the trolley of Table 3.1 with the
//! inferred k_l = 100 N/m): the operating point (v, l), the damping b_l, the parameter of the
//! bifurcation diagram and the initial amplitude ψ0 of the live trajectory.

use crate::orbit::rigid::param;
use serde::{Deserialize, Serialize};

/// The inferred lateral stiffness of the king-pin support [N/m] (docs/physics/nonlinear.md).
pub const KL_N_PER_M: f64 = 100.0;

/// The parameter the bifurcation diagram is continued in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum DiagramParam {
    /// Towing speed v [m/s].
    Speed,
    /// Caster length l [m].
    Caster,
    /// Lateral damping b_l [N s/m].
    Damping,
}

impl DiagramParam {
    /// All, in the order offered.
    pub const ALL: [DiagramParam; 3] = [Self::Speed, Self::Caster, Self::Damping];

    /// Name in links.
    pub fn name(self) -> &'static str {
        match self {
            Self::Speed => "v",
            Self::Caster => "l",
            Self::Damping => "bl",
        }
    }

    /// From a link's name.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == s)
    }

    /// Axis label with the unit.
    pub fn label(self) -> &'static str {
        match self {
            Self::Speed => "v [m/s]",
            Self::Caster => "l [m]",
            Self::Damping => "b_l [N s/m]",
        }
    }

    /// Index in the trolley family's parameters ([`param`]).
    pub fn index(self) -> usize {
        match self {
            Self::Speed => param::V,
            Self::Caster => param::L,
            Self::Damping => param::BL,
        }
    }

    /// The line of the diagram: Fig 3.8's window in v and l, the slider's range in b_l.
    pub fn range(self) -> (f64, f64) {
        match self {
            Self::Speed => NonlinearSettings::V_RANGE_M_PER_S,
            Self::Caster => NonlinearSettings::L_RANGE_M,
            Self::Damping => (0.0, NonlinearSettings::BL_MAX_NS_PER_M),
        }
    }
}

/// The nonlinear mode's settings (persisted, in the link).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NonlinearSettings {
    /// Towing speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// Lateral damping b_l [N s/m].
    pub bl_ns_per_m: f64,
    /// The bifurcation diagram's parameter.
    pub diagram: DiagramParam,
    /// Initial caster angle ψ0 of the live trajectory [rad] (β0 = q0 = 0).
    pub psi0_rad: f64,
}

impl Default for NonlinearSettings {
    /// Point B of Fig 3.8 (v = 3 m/s, l = 0.1 m, b_l = 0.5 N s/m), diagram in l, ψ0 = 0.5 rad.
    fn default() -> Self {
        NonlinearSettings {
            v_m_per_s: 3.0,
            l_m: 0.1,
            bl_ns_per_m: 0.5,
            diagram: DiagramParam::Caster,
            psi0_rad: 0.5,
        }
    }
}

impl NonlinearSettings {
    /// The operating point's v window (Fig 3.8) [m/s].
    pub const V_RANGE_M_PER_S: (f64, f64) = (0.05, 8.0);
    /// The operating point's l window (Fig 3.8) [m].
    pub const L_RANGE_M: (f64, f64) = (0.001, 0.1);
    /// Largest b_l of the slider [N s/m].
    pub const BL_MAX_NS_PER_M: f64 = 2.0;
    /// Largest |ψ0| [rad] (the model ends at π/2).
    pub const PSI0_MAX_RAD: f64 = 1.5;

    /// The accepted ranges, or what is out of them.
    pub fn check(&self) -> Result<(), String> {
        let within = |x: f64, (lo, hi): (f64, f64)| x.is_finite() && x >= lo && x <= hi;
        let mut bad = Vec::new();
        if !within(self.v_m_per_s, Self::V_RANGE_M_PER_S) {
            bad.push(format!("v = {} m/s (0.05–8)", self.v_m_per_s));
        }
        if !within(self.l_m, Self::L_RANGE_M) {
            bad.push(format!("l = {} m (0.001–0.1)", self.l_m));
        }
        if !within(self.bl_ns_per_m, (0.0, Self::BL_MAX_NS_PER_M)) {
            bad.push(format!("b_l = {} N s/m (0–2)", self.bl_ns_per_m));
        }
        if !within(self.psi0_rad, (-Self::PSI0_MAX_RAD, Self::PSI0_MAX_RAD)) {
            bad.push(format!("ψ0 = {} rad (−1.5–1.5)", self.psi0_rad));
        }
        if bad.is_empty() {
            Ok(())
        } else {
            Err(bad.join(", "))
        }
    }

    /// The trolley at this point.
    pub fn trolley(&self) -> crate::model::TrolleyDimensional {
        crate::orbit::trolley::trolley(self.v_m_per_s, self.l_m, self.bl_ns_per_m, KL_N_PER_M)
    }

    /// The value of the diagram's parameter at the operating point.
    pub fn diagram_value(&self) -> f64 {
        match self.diagram {
            DiagramParam::Speed => self.v_m_per_s,
            DiagramParam::Caster => self.l_m,
            DiagramParam::Damping => self.bl_ns_per_m,
        }
    }
}
