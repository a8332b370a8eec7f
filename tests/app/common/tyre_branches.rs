/// The factor a simulation's start carries on the orbit's state (from ψ̇ against the orbit's).
pub(crate) fn app_scale(psi_dot: f64, o: &shimmy::orbit::BranchPoint) -> f64 {
    psi_dot / o.x0[1]
}
