//! What the orbit studies (the (v, l) fold chart of [`super::fold_chart`], the branches through
//! a point of [`super::branches_job`]) need of a model family beyond [`Family`]: the equilibrium
//! the orbits surround, where the simulations that look for stable cycles start, the sense of
//! its Hopf bifurcation and how a cycle is reported. The rigid wheel is the one implementation
//! (`super::trolley`); the study code does not name it.

use super::census::Cycle;
use super::field::Family;

/// A model family the orbit studies run on.
pub trait StudyFamily: Family {
    /// How one cycle is reported (the CLI's and the page's row).
    type Report: Clone;

    /// The equilibrium the orbits surround (straight rolling).
    fn equilibrium(&self) -> Vec<f64>;

    /// Initial states of the simulations that look for stable cycles.
    fn simulation_starts(&self) -> Vec<Vec<f64>>;

    /// Whether the Hopf bifurcation at the family's parameters is subcritical (from the sign of
    /// its first Lyapunov coefficient); none where it is not known.
    fn hopf_subcritical(&self) -> Option<bool>;

    /// The report of a cycle.
    fn report(&self, c: &Cycle) -> Self::Report;
}
