//! **Seed facts** through the app's jobs: numbers and statements the dissertation prints — the
//! 3.40 Hz stable orbit at Fig 3.8's point B and the unstable one inside it, Fig 5.23's linearly
//! unstable range ≈ 0.44–0.75 m/s and its small stable branch, the root loci of Figs 5.15 and
//! 5.17 — within the printed digits or the figure's reading precision.
//!
//! Run: `cargo test -p shimmy --test app seed::`.

mod locus;
mod nonlinear;
mod tyre_nonlinear;
