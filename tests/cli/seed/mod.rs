//! **Seed facts**: numbers and statements the dissertation (the seed, `/work/shared/seed/`)
//! prints — ψs = 0.718 rad at point K, ζ_cr = 0.117 and its estimate 0.132 at V = 8, the 3.40 Hz
//! stable orbit at Fig 3.8's point B, the stability of Table 4.2's and Table 5.5's points, the
//! asymptotes (4.53), the rig row's linearly unstable range 0.44–0.75 m/s — each within a
//! tolerance justified by the digits printed or the figure's reading precision. Every number
//! called a seed value here occurs in the seed's text.
//!
//! Run: `cargo test -p shimmy-cli --test cli seed::`.

mod commands;
mod orbits;
mod statements;
