//! `shimmy surface`: the Hopf and saddle-node boundary surfaces of a model in (V, L, p) over a
//! third parameter p (Figs 4.5, 5.8), and with `--preset rig --JA-plus` the rig's parameter
//! surfaces and their intersections (Fig 5.8's thick curves, the boundaries of Fig 5.9).

use super::args::{CliError, Point, Window, finite};
use crate::output::common::PointParams;
use crate::output::surface::{ParameterSurfaceOut, SurfaceKind, SurfaceMeshOut, SurfaceOutput};
use crate::output::to_json;
use crate::stability::boundary::BoundaryKind;
use crate::stability::surface::{RigSurfaceSpec, SurfaceSpec, ThirdParam, surfaces};
use clap::Args;

/// Value parser of `--third`.
fn third(s: &str) -> Result<ThirdParam, String> {
    ThirdParam::parse(s.trim()).ok_or_else(|| {
        format!(
            "`{s}` is not a third parameter (possible values: {})",
            ThirdParam::ALL.map(|t| t.name()).join(", ")
        )
    })
}

/// Value parser of `--n`: any count (the core says which it takes).
fn count(s: &str) -> Result<usize, String> {
    s.trim()
        .parse::<usize>()
        .map_err(|_| "must be a non-negative integer".into())
}

/// `shimmy surface`.
#[derive(Args, Debug)]
pub struct SurfaceArgs {
    #[command(flatten)]
    pub point: Point,
    #[command(flatten)]
    pub window: Window,
    /// The third axis: zeta, Sigma, K, B or kappa (one the model reads).
    #[arg(long, value_parser = third, default_value = "zeta")]
    pub third: ThirdParam,
    /// The third parameter's first slice (default 0 with --preset rig).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// Its last slice (default 0.1 with --preset rig).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// Slices n (2–201, both ends included).
    #[arg(long, value_parser = count, default_value_t = 41)]
    pub n: usize,
    /// The rig's added inertia J_A+ [kg m²] of (5.1) for a parameter surface (--preset rig;
    /// repeat it or give a comma list for several, e.g. 0,0.25,1,3).
    #[arg(long = "JA-plus", value_parser = finite, allow_hyphen_values = true, value_delimiter = ',')]
    pub ja_plus: Vec<f64>,
    /// Largest traced frequency ω (default 8π).
    #[arg(long = "omega-max", value_parser = finite, allow_hyphen_values = true)]
    pub omega_max: Option<f64>,
    /// Scan the rows for new curves every this many slices (1: every slice).
    #[arg(long = "reseed-every", value_parser = count, default_value_t = 4)]
    pub reseed_every: usize,
    /// Count cells per side of each slice for the regions' counts (0: none).
    #[arg(long = "count-cells", value_parser = count, default_value_t = 20)]
    pub count_cells: usize,
}

/// The spec of a command line.
pub fn spec_of(a: &SurfaceArgs) -> Result<SurfaceSpec, CliError> {
    a.point.refuse(
        &["V", "L"],
        "the window (--V-min … --L-max) and the slices set them",
    )?;
    a.point.refuse(
        &[a.third.name()],
        "it is the third axis, set by the slices (--from, --to, --n)",
    )?;
    let rig = a
        .point
        .preset
        .as_deref()
        .is_some_and(|p| p.eq_ignore_ascii_case("rig"));
    if !rig && !a.ja_plus.is_empty() {
        return Err(CliError(
            "--JA-plus belongs to the rig's parameter surfaces (--preset rig)".into(),
        ));
    }
    let (base, defaults) = if rig {
        if let Some(m) = a.point.model
            && crate::model::ModelKind::from(m) != crate::model::ModelKind::Steer
        {
            return Err(CliError(
                "--preset rig is the steer model (Table 5.4's k_t, b_t, (4.76)–(4.84)): leave out --model or give --model steer".into(),
            ));
        }
        a.point.refuse(
            &["zeta", "Sigma", "K", "B", "kappa", "chi"],
            "--preset rig takes Sigma, K, B from Table 5.4 and varies zeta",
        )?;
        let r = RigSurfaceSpec::fig_5_9(&a.ja_plus);
        (r.base(), Some(SurfaceSpec::fig_5_8(&a.ja_plus)))
    } else {
        (a.point.params(false)?, None)
    };
    let window = |given: Option<f64>, default: Option<f64>, name: &str| {
        given
            .or(default)
            .ok_or_else(|| CliError(format!("missing --{name}")))
    };
    let fig = defaults.as_ref();
    let tyre_default = |x: f64| (base.kind.is_tyre() || fig.is_some()).then_some(x);
    let v_range = (
        window(
            a.window.v_min,
            fig.map(|f| f.v_range.0).or(tyre_default(0.0)),
            "V-min",
        )?,
        window(
            a.window.v_max,
            fig.map(|f| f.v_range.1).or(tyre_default(0.3)),
            "V-max",
        )?,
    );
    let l_range = (
        window(
            a.window.l_min,
            fig.map(|f| f.l_range.0).or(tyre_default(0.0)),
            "L-min",
        )?,
        window(
            a.window.l_max,
            fig.map(|f| f.l_range.1).or(tyre_default(5.0)),
            "L-max",
        )?,
    );
    let range = (
        window(a.from, fig.map(|f| f.range.0), "from")?,
        window(a.to, fig.map(|f| f.range.1), "to")?,
    );
    let mut spec = SurfaceSpec::new(base, a.third, range, a.n, v_range, l_range);
    if let Some(w) = a.omega_max {
        spec.omega_max = w;
    }
    spec.reseed_every = a.reseed_every;
    spec.count_cells = (a.count_cells, a.count_cells);
    if rig && !a.ja_plus.is_empty() {
        spec.rig = defaults.and_then(|d| d.rig);
    }
    spec.validate().map_err(|e| CliError(e.to_string()))?;
    Ok(spec)
}

/// `shimmy surface`.
pub fn surface(a: &SurfaceArgs) -> Result<String, CliError> {
    let spec = spec_of(a)?;
    let s = surfaces(spec.clone()).map_err(|e| CliError(e.to_string()))?;
    let meshes = s
        .meshes
        .iter()
        .filter(|m| !m.vertices.is_empty())
        .map(|m| SurfaceMeshOut {
            kind: match m.kind {
                BoundaryKind::Hopf => SurfaceKind::Hopf,
                BoundaryKind::SaddleNode => SurfaceKind::SaddleNode,
            },
            vertices: m.vertices.clone(),
            omega: m.omega.clone(),
            triangles: m.triangles.clone(),
        })
        .collect();
    let point = |c: &crate::stability::surface::RigCrossing| [c.v, c.l, c.zeta];
    let parameter_surfaces: Option<Vec<ParameterSurfaceOut>> = spec.rig.as_ref().map(|_| {
        s.parameter_surfaces
            .iter()
            .map(|p| ParameterSurfaceOut {
                ja_plus: p.extra_inertia_kgm2,
                vertices: p.vertices.clone(),
                triangles: p.triangles.clone(),
                intersections: p
                    .intersections
                    .iter()
                    .map(|c| c.iter().map(point).collect())
                    .collect(),
                intersections_m: p
                    .intersections
                    .iter()
                    .map(|c| c.iter().map(|q| [q.speed_m_per_s, q.caster_m]).collect())
                    .collect(),
            })
            .collect()
    });
    let intersections = parameter_surfaces.as_ref().map(|ps| {
        ps.iter()
            .flat_map(|p| p.intersections.iter().cloned())
            .collect()
    });
    Ok(to_json(&SurfaceOutput {
        model: spec.base.kind.name(),
        params: PointParams::of(&spec.params_at(spec.range.0)),
        third: spec.third,
        slices: spec.slices,
        values: s.values,
        window: [
            spec.v_range.0,
            spec.v_range.1,
            spec.l_range.0,
            spec.l_range.1,
        ],
        omega_max: spec.omega_max,
        surfaces: meshes,
        regions: s.regions,
        parameter_surfaces,
        intersections,
        notes: s.notes,
    }))
}
