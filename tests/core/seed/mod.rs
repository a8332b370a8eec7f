//! **Seed facts**: numbers and statements the dissertation (the seed, `/work/shared/seed/`)
//! prints — ζ_cr = 0.117 and its estimate 0.132 at V = 8 (Fig 3.5), κ = 0.203 and χ = 5.67 of
//! Table 3.1, Table 4.2's points (round V, L, ζ and the stability the text describes), ψs = 0.718
//! rad at K (4.89), the 3.40 Hz stable cycle at Fig 3.8's point B, the isola born near b_l = 0.269
//! N s/m (Fig 3.7a), the asymptotes V = 1/(2jπ) (4.53) and 1/π, Table 5.4's Σ = 3.29 and B = 260,
//! Table 5.5's stabilities, Fig 4.17's ψ below 0.016 rad, the rig row's linearly unstable range
//! 0.44–0.75 m/s (Fig 5.23) — each within a tolerance justified by the digits printed or the
//! figure's reading precision. Every number called a seed value here occurs in the seed's text;
//! where a test also checks a derivation its doc comment says so.
//!
//! Run: `cargo test -p shimmy-core --test core seed::`.

mod charts;
mod linear;
mod normal_form;
mod orbit_trolley;
mod rig_plane;
mod sim_rigid;
mod sim_tyre;
mod surfaces;
mod sweep_fig_5_23;
