//! The `shimmy` command-line interface: scripted sweeps over the numerical core, JSON (or CSV)
//! on stdout. [`run`] is the whole tool minus process I/O, so it is tested in-process.
//!
//! The flags are clap derive structs: adding a command is one [`Command`] variant, one `Args`
//! struct (its flags, documented, typed), one output type in [`output`] (`Serialize` and
//! `JsonSchema`, listed in [`output::COMMANDS`]) and one function
//! `fn(&XArgs) -> Result<String, CliError>`, dispatched in [`Command::run`].

// the core's layers under their own names, so `crate::orbit::…` reads as in the core
use shimmy_core::{job, model, orbit, sim, stability};

pub mod args;
pub mod bench;
pub mod commands;
pub mod locus;
pub mod orbit_args;
pub mod orbits;
pub mod output;
pub mod schema;
pub mod simulate;
pub mod sliding_orbits;
pub mod surface;
pub mod sweep;
pub mod tyre_args;
pub mod tyre_orbits;
pub mod validate;

pub use args::CliError;
use clap::{Parser, Subcommand};

/// shimmy — linear stability and nonlinear motion of towed wheels (Takács 2010).
#[derive(Parser, Debug)]
#[command(
    name = "shimmy",
    arg_required_else_help = true,
    after_help = "Parameters are dimensionless (--V --L --zeta --Sigma --K --B for the tyres, --kappa \
--chi for the rigid wheel), or a --preset A..K | M1..M4 | S1..S4 | Q (dimensional points of Tables \
4.2, 5.5) that the flags then override. JSON on stdout; `shimmy <command> --help` for a command's flags."
)]
struct Cli {
    /// Print JSON (the default; kept for old scripts).
    #[arg(long, global = true)]
    json: bool,
    #[command(subcommand)]
    command: Command,
}

/// The commands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Characteristic roots (Im ≥ 0) and the exact unstable count.
    Roots(commands::RootsArgs),
    /// The V where the unstable count changes along a row of fixed L.
    Crossings(commands::CrossingsArgs),
    /// Unstable count per grid cell of a (V, L) window, or a dimensional (v, l) chart.
    Chart(commands::ChartArgs),
    /// Hopf and saddle-node curves and double-Hopf points of a (V, L) window.
    Boundary(commands::BoundaryArgs),
    /// Hopf and saddle-node boundary surfaces in (V, L, p) over a third parameter (Figs 4.5, 5.8).
    Surface(surface::SurfaceArgs),
    /// The rightmost roots along a line of one parameter, or the rig's roots against v (Figs 5.15–5.17).
    Locus(locus::LocusArgs),
    /// The large-L Hopf asymptote V_cr (Fig 4.9, eq 4.53).
    Asymptote(commands::AsymptoteArgs),
    /// The non-trivial stationary caster angle ψs (4.88)–(4.89).
    Stationary(commands::StationaryArgs),
    /// The seed's parameter points with their dimensionless values.
    Presets(commands::PresetsArgs),
    /// Nonlinear motion: the rigid wheel (3.19)/(3.23) or the caster with an elastic tyre (4.20).
    Simulate(simulate::SimulateArgs),
    /// Periodic orbits of the rigid wheel at a point, or their branches with --continue (Figs 3.6–3.10).
    Cycles(orbit_args::CyclesArgs),
    /// Fold curves of cycles, the Hopf boundary's sense and the bistable region in (v, l) (Fig 3.8).
    Folds(orbits::FoldsArgs),
    /// The Hopf bifurcation's Δ, sense, ζ_cr and amplitude estimate (3.34)–(3.41).
    Hopf(orbits::HopfArgs),
    /// Hopf points of the tyre (string|steer) along v or l with their sense, decided by the computed branch.
    Criticality(tyre_orbits::CriticalityArgs),
    /// Speed or caster-length sweeps of the tyre simulation up and down, with the basin edge (Fig 5.23c).
    Sweep(sweep::SweepArgs),
    /// The validation table: every nonlinear number by two independent methods (fails on a disagreement).
    Validate(validate::ValidateArgs),
    /// Timings of charts, boundaries, roots and simulations.
    Bench(bench::BenchArgs),
    /// The JSON schema of a command's output (or of every command's with --all).
    Schema(schema::SchemaArgs),
}

impl Command {
    /// Runs the command; `now_ms` is the clock of `shimmy bench`.
    pub fn run(&self, now_ms: &dyn Fn() -> f64) -> Result<String, CliError> {
        match self {
            Command::Roots(a) => commands::roots(a),
            Command::Crossings(a) => commands::crossings(a),
            Command::Chart(a) => commands::chart(a),
            Command::Boundary(a) => commands::boundary(a),
            Command::Surface(a) => surface::surface(a),
            Command::Locus(a) => locus::locus(a),
            Command::Asymptote(a) => commands::asymptote(a),
            Command::Stationary(a) => commands::stationary(a),
            Command::Presets(a) => commands::presets(a),
            Command::Simulate(a) => simulate::simulate(a),
            Command::Cycles(a) => orbits::cycles(a),
            Command::Folds(a) => orbits::folds(a),
            Command::Hopf(a) => orbits::hopf(a),
            Command::Criticality(a) => tyre_orbits::criticality(a),
            Command::Sweep(a) => sweep::sweep(a),
            Command::Validate(a) => validate::validate(a, false, now_ms),
            Command::Bench(a) => {
                let reps = if a.quick { 1 } else { 3 };
                let figs = if a.surfaces {
                    bench::surface_figures(now_ms, reps)
                } else if a.shooting {
                    bench::shooting_figures(now_ms, reps)
                } else if a.orbits {
                    let mut f = bench::orbit_figures(now_ms, reps);
                    f.extend(bench::shooting_figures(now_ms, reps));
                    f
                } else {
                    bench::run(now_ms, a.quick)
                };
                Ok(bench::format(&figs, "1 thread"))
            }
            Command::Schema(a) => schema::schema(a),
        }
    }
}

/// The command line's definition (clap's `Command`: every subcommand, flag and help text), for
/// the tests and the generated reference in docs/cli.md.
pub fn command_line() -> clap::Command {
    <Cli as clap::CommandFactory>::command()
}

/// Runs one command line (without the program name); returns what to print (`--help` and a bare
/// `shimmy` return the help text). `now_ms` is the clock of `shimmy bench` (milliseconds, any origin).
pub fn run(argv: &[String], now_ms: &dyn Fn() -> f64) -> Result<String, CliError> {
    let full = std::iter::once("shimmy".to_string()).chain(argv.iter().cloned());
    match Cli::try_parse_from(full) {
        Ok(cli) => match &cli.command {
            Command::Validate(a) => validate::validate(a, cli.json, now_ms),
            c => c.run(now_ms),
        },
        Err(e) => match e.kind() {
            clap::error::ErrorKind::DisplayHelp
            | clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            | clap::error::ErrorKind::DisplayVersion => Ok(e.to_string()),
            _ => Err(one_line(&e)),
        },
    }
}

/// clap's message in one line: the error (its continuation lines joined), its tips, and where to
/// look (`shimmy <command> --help`).
fn one_line(e: &clap::Error) -> CliError {
    let text = e.to_string();
    let mut error: Vec<&str> = Vec::new();
    let mut tips: Vec<&str> = Vec::new();
    let mut usage = None;
    let mut in_error = true;
    for line in text.lines().map(str::trim) {
        if line.is_empty() {
            in_error = false;
        } else if let Some(u) = line.strip_prefix("Usage: ") {
            // "shimmy roots [OPTIONS]" → "shimmy roots"
            let words: Vec<&str> = u
                .split_whitespace()
                .take_while(|w| !w.starts_with('[') && !w.starts_with('<') && !w.starts_with('-'))
                .collect();
            usage = Some(words.join(" "));
        } else if line.starts_with("tip:") {
            tips.push(line);
        } else if in_error {
            error.push(line.strip_prefix("error: ").unwrap_or(line));
        }
    }
    let mut msg = error.join(" ");
    for t in tips {
        msg.push_str("; ");
        msg.push_str(t);
    }
    if let Some(u) = usage {
        msg.push_str(&format!(" (see `{u} --help`)"));
    }
    CliError(msg)
}
