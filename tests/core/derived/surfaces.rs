//! The boundary surfaces in (V, L, p) (Figs 4.5, 5.8) against independent computations: every
//! vertex a root on the imaginary axis (Newton on D(λ) itself), the sections midway between two
//! computed slices against the 2-D boundary traced at that p, the ζ = 0 edge against the
//! asymptotes V_cr = 1/(2jπ) (4.53), the saddle-node surface against its closed form (4.48), the
//! rig's intersection curves (from the meshes) against the rig chart's row crossings (the
//! resultant scan of `DimensionalPlane::row_crossings`), and the job stepped with its reports
//! against the computation in one go.

use shimmy_core::job::{Task, TaskOutput};
use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::boundary::{BoundaryKind, boundaries};
use shimmy_core::stability::spectrum::newton;
use shimmy_core::stability::surface::{SurfaceSpec, Surfaces, ThirdParam, surfaces};
use shimmy_core::stability::{C64, char_fn};
use shimmy_wire::{JsonTaskRun, reply_of_json, task_json};
use std::sync::OnceLock;

/// Fig 4.5's stack: the brush tyre, V 0–0.3, L 0–5, ζ 0–0.1, 41 slices.
fn fig_4_5() -> &'static (SurfaceSpec, Surfaces) {
    static S: OnceLock<(SurfaceSpec, Surfaces)> = OnceLock::new();
    S.get_or_init(|| {
        let spec = SurfaceSpec::fig_4_5();
        (spec.clone(), surfaces(spec).expect("Fig 4.5"))
    })
}

/// Fig 5.8's stack: the steer model at the rig's Σ, K, B, with the four J_A+ of the figure.
fn fig_5_8() -> &'static (SurfaceSpec, Surfaces) {
    static S: OnceLock<(SurfaceSpec, Surfaces)> = OnceLock::new();
    S.get_or_init(|| {
        let spec = SurfaceSpec::fig_5_8(&[0.0, 0.25, 1.0, 3.0]);
        (spec.clone(), surfaces(spec).expect("Fig 5.8"))
    })
}

#[test]
fn every_vertex_has_a_characteristic_root_on_the_imaginary_axis() {
    for (spec, s) in [fig_4_5(), fig_5_8()] {
        let mut worst: f64 = 0.0;
        let mut n = 0;
        for m in &s.meshes {
            for (x, &w) in m.vertices.iter().zip(&m.omega) {
                let p = spec.params_at(x[2]).at(x[0], x[1]);
                let d = char_fn(&p).expect("a vertex inside the model's domain");
                // Newton on D(λ) from the vertex's iω: the root it lands on is on the axis
                let root = newton(&d, C64::new(0.0, w))
                    .unwrap_or_else(|| panic!("no root near iω at {x:?}, ω = {w}"));
                assert!(
                    (root.im - w).abs() <= 1e-6 * (1.0 + w),
                    "{x:?}: root {root:?} is not the vertex's ω = {w}"
                );
                worst = worst.max(root.re.abs());
                n += 1;
            }
        }
        println!(
            "{} vertices of the {} stack: worst |Re λ| = {worst:.2e}",
            n,
            spec.base.kind.name()
        );
        assert!(n > 1000, "{n} vertices");
        assert!(
            worst < 1e-8,
            "a vertex's root lies {worst:e} off the imaginary axis"
        );
    }
}

/// Between slices k and k+1 the mesh's triangles cross p_mid on their edges from slice k to
/// slice k+1; the edge's midpoint is the mesh's interpolated boundary there. Each lies within its
/// triangle's longest edge (the local mesh spacing, scaled to the unit window) of the Hopf curves
/// traced afresh at p_mid by row scans, a slice the stack never computed; in most places much
/// closer.
#[test]
fn sections_midway_between_slices_lie_within_the_mesh_spacing_of_the_traced_boundary() {
    for (spec, s) in [fig_4_5(), fig_5_8()] {
        let (v0, v1) = spec.v_range;
        let (l0, l1) = spec.l_range;
        let sc = |v: f64, l: f64| ((v - v0) / (v1 - v0), (l - l0) / (l1 - l0));
        let mesh = s.mesh(BoundaryKind::Hopf).expect("a Hopf mesh");
        let (mut worst, mut worst_ratio, mut points, mut close) = (0.0f64, 0.0f64, 0usize, 0usize);
        for k in 0..spec.slices - 1 {
            let (pa, pb) = (spec.value(k), spec.value(k + 1));
            let pm = 0.5 * (pa + pb);
            let traced: Vec<Vec<(f64, f64)>> = boundaries(&spec.boundary_spec(pm, 32))
                .expect("the mid slice")
                .curves
                .iter()
                .filter(|c| c.kind == BoundaryKind::Hopf)
                .map(|c| c.points.iter().map(|q| sc(q.v, q.l)).collect())
                .collect();
            let dist = |x: (f64, f64)| {
                traced
                    .iter()
                    .flat_map(|c| c.windows(2))
                    .map(|w| seg_dist(x, w[0], w[1]))
                    .fold(f64::INFINITY, f64::min)
            };
            for t in &mesh.triangles {
                let x: Vec<[f64; 3]> = t.iter().map(|&i| mesh.vertices[i as usize]).collect();
                let xy: Vec<(f64, f64)> = x.iter().map(|q| sc(q[0], q[1])).collect();
                let spacing = (0..3)
                    .map(|i| {
                        let (a, b) = (xy[i], xy[(i + 1) % 3]);
                        ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
                    })
                    .fold(0.0, f64::max);
                for (i, j) in [(0, 1), (1, 2), (2, 0)] {
                    if !((x[i][2] == pa && x[j][2] == pb) || (x[i][2] == pb && x[j][2] == pa)) {
                        continue;
                    }
                    let mid = ((xy[i].0 + xy[j].0) / 2.0, (xy[i].1 + xy[j].1) / 2.0);
                    let d = dist(mid);
                    worst = worst.max(d);
                    worst_ratio = worst_ratio.max(d / spacing);
                    points += 1;
                    if d < 1e-3 {
                        close += 1;
                    }
                }
            }
        }
        println!(
            "{} stack: {points} section points at the {} mid slices, worst distance {worst:.4} \
             (scaled), worst distance / spacing {worst_ratio:.3}, {:.1}% within 1e-3",
            spec.base.kind.name(),
            spec.slices - 1,
            100.0 * close as f64 / points as f64
        );
        assert!(points > 1000);
        assert!(
            worst_ratio <= 1.0,
            "a section point lies {worst_ratio} spacings off"
        );
        assert!(close as f64 > 0.9 * points as f64);
    }
}

fn seg_dist(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((a.0 + t * dx - p.0).powi(2) + (a.1 + t * dy - p.1).powi(2)).sqrt()
}

/// The ζ = 0 face of the brush's surfaces: for L → ∞ (4.51) becomes (4.52), satisfied by
/// ω = 2jπ only, so the Hopf surfaces' edges at ζ = 0 approach V_cr = 1/(2jπ) (4.53) from both
/// sides, with Vω → 1. At L = 400 each of j = 1, 2, 3 is bracketed by two curve ends within 2.5 %
/// of V_cr, ω within 3 % of 2jπ, and the brackets are narrower than at L = 100.
#[test]
fn at_zeta_0_the_brush_surfaces_meet_the_asymptotes_4_53() {
    let pi = std::f64::consts::PI;
    let ends = |l_max: f64| {
        let mut spec = SurfaceSpec::new(
            ModelParams::new(ModelKind::Brush),
            ThirdParam::Zeta,
            (0.0, 0.01),
            3,
            (0.02, 0.3),
            (0.0, l_max),
        );
        spec.count_cells = (0, 0);
        let s = surfaces(spec).expect("the stack");
        let mesh = s.mesh(BoundaryKind::Hopf).expect("Hopf");
        // the vertices of the ζ = 0 face on the window's top edge
        mesh.vertices
            .iter()
            .zip(&mesh.omega)
            .filter(|(x, _)| x[2] == 0.0 && x[1] >= l_max * (1.0 - 1e-12))
            .map(|(x, &w)| (x[0], w))
            .collect::<Vec<_>>()
    };
    let (at_100, at_400) = (ends(100.0), ends(400.0));
    for j in 1..=3 {
        let v_cr = 1.0 / (2.0 * j as f64 * pi);
        let bracket = |e: &[(f64, f64)]| {
            let below = e
                .iter()
                .filter(|(v, _)| *v < v_cr && *v > 0.9 * v_cr)
                .map(|q| q.0)
                .fold(0.0, f64::max);
            let above = e
                .iter()
                .filter(|(v, _)| *v > v_cr && *v < 1.1 * v_cr)
                .map(|q| q.0)
                .fold(f64::INFINITY, f64::min);
            (below, above)
        };
        let (lo, hi) = bracket(&at_400);
        println!("j = {j}: V_cr = {v_cr:.5} between {lo:.5} and {hi:.5} at L = 400");
        assert!(
            lo > 0.975 * v_cr && hi < 1.025 * v_cr,
            "j = {j}: ({lo}, {hi})"
        );
        for (v, w) in at_400.iter().filter(|(v, _)| *v == lo || *v == hi) {
            assert!((w / (2.0 * j as f64 * pi) - 1.0).abs() < 0.03, "ω = {w}");
            assert!((v * w - 1.0).abs() < 0.02, "Vω = {}", v * w);
        }
        let (lo1, hi1) = bracket(&at_100);
        assert!(
            hi - lo < 0.6 * (hi1 - lo1),
            "j = {j}: {} vs {}",
            hi - lo,
            hi1 - lo1
        );
    }
}

/// The brush's saddle-node surface: D(0) = 0 gives L_SN = −1/(3(1 + 4ζV)) (4.48) at every ζ.
#[test]
fn the_brush_saddle_node_surface_is_the_closed_form_4_48() {
    let mut spec = SurfaceSpec::new(
        ModelParams::new(ModelKind::Brush),
        ThirdParam::Zeta,
        (0.0, 0.1),
        5,
        (0.0, 0.6),
        (-1.0, 1.0),
    );
    spec.count_cells = (0, 0);
    let s = surfaces(spec).expect("the stack");
    let sn = s.mesh(BoundaryKind::SaddleNode).expect("saddle-node mesh");
    assert!(sn.vertices.len() > 50 && sn.triangles.len() > 50);
    for (x, &w) in sn.vertices.iter().zip(&sn.omega) {
        let l_sn = -1.0 / (3.0 * (1.0 + 4.0 * x[2] * x[0]));
        assert!((x[1] - l_sn).abs() < 1e-9, "{x:?} vs L_SN = {l_sn}");
        assert_eq!(w, 0.0);
    }
}

/// Fig 5.8 → Fig 5.9: each point of the rig's intersection curves, found by contouring
/// ζ − ζ_rig(L) on the boundary mesh and correcting along the rig row, is a crossing of that row
/// of the rig's (v, l) chart as the resultant scan finds it (within 1e-6 m/s), or, where the scan
/// finds none, a root of D on the imaginary axis all the same (Newton on D(λ): the scan steps ω by
/// 0.03 and misses a row that meets a curve twice within one step, where the curve runs along the
/// row at an almost constant ω; at most 2 % of the points). On rows every 5 mm the curves cross
/// the row where the scan's Hopf crossings are (90 % of them within 0.01 m/s: the small islands
/// the mesh resolves coarsely may be missed).
#[test]
fn the_rigs_intersection_curves_are_the_rig_charts_row_crossings() {
    let (spec, s) = fig_5_8();
    let rig = spec.rig.as_ref().expect("the rig");
    let a = rig.rig.half_contact_m;
    let (mut worst, mut points, mut unscanned, mut found, mut listed) = (0.0f64, 0, 0, 0, 0);
    assert_eq!(s.parameter_surfaces.len(), 4);
    for ps in &s.parameter_surfaces {
        let plane = rig.plane(ps.extra_inertia_kgm2);
        assert!(
            !ps.intersections.is_empty(),
            "J_A+ = {}",
            ps.extra_inertia_kgm2
        );
        for c in ps.intersections.iter().flatten() {
            let unit = plane.params_at(1.0, c.caster_m).expect("the row");
            assert!((c.zeta - unit.zeta).abs() < 1e-15 && (c.l - c.caster_m / a).abs() < 1e-12);
            assert!((c.v - c.speed_m_per_s * unit.v).abs() < 1e-12 * (1.0 + c.v));
            points += 1;
            let row = plane
                .row_crossings(c.caster_m, rig.speed_range_m_per_s)
                .expect("the row");
            let d = row
                .iter()
                .filter(|x| x.kind == c.kind)
                .map(|x| (x.speed_m_per_s - c.speed_m_per_s).abs())
                .fold(f64::INFINITY, f64::min);
            if d.is_finite() && d < 1e-3 {
                assert!(
                    d < 1e-6,
                    "J_A+ = {}: ({} m/s, {} m) is {d} m/s from the row's crossing",
                    ps.extra_inertia_kgm2,
                    c.speed_m_per_s,
                    c.caster_m
                );
                worst = worst.max(d);
            } else {
                let dfn = char_fn(&unit.at(c.v, c.l)).expect("the point");
                let root = newton(&dfn, C64::new(0.0, c.omega)).expect("a root");
                assert!(
                    root.re.abs() < 1e-10 && (root.im - c.omega).abs() < 1e-8,
                    "({} m/s, {} m): no crossing of the row, and {root:?} is off the axis",
                    c.speed_m_per_s,
                    c.caster_m
                );
                unscanned += 1;
            }
        }
        for r in 1..60 {
            let l = 0.005 * r as f64;
            let lb = l / a;
            let v_per = plane.params_at(1.0, l).map_or(0.0, |p| p.v);
            let mesh_v: Vec<f64> = ps
                .intersections
                .iter()
                .flat_map(|c| c.windows(2))
                .filter(|w| (w[0].l - lb) * (w[1].l - lb) <= 0.0 && w[0].l != w[1].l)
                .map(|w| {
                    let t = (lb - w[0].l) / (w[1].l - w[0].l);
                    w[0].speed_m_per_s + t * (w[1].speed_m_per_s - w[0].speed_m_per_s)
                })
                .collect();
            for x in plane
                .row_crossings(l, rig.speed_range_m_per_s)
                .expect("the row")
                .iter()
                .filter(|x| x.kind == BoundaryKind::Hopf && x.speed_m_per_s * v_per >= 1e-4)
            {
                listed += 1;
                if mesh_v.iter().any(|v| (v - x.speed_m_per_s).abs() < 0.01) {
                    found += 1;
                }
            }
        }
    }
    println!(
        "{points} intersection points: worst distance to the row crossings {worst:.2e} m/s, \
         {unscanned} on the axis where the scan lists none; {found} of {listed} row crossings on \
         59 rows found by the curves"
    );
    assert!(points > 300);
    assert!(
        unscanned as f64 <= 0.02 * points as f64,
        "{unscanned} of {points}"
    );
    assert!(found as f64 >= 0.9 * listed as f64, "{found} of {listed}");
}

/// The surfaces' task stepped as a page worker steps it, every report through JSON and put
/// together again, equal bit for bit to the stack computed in one go.
#[test]
fn the_surface_task_reported_step_by_step_equals_the_stack_in_one_go() {
    let mut spec = SurfaceSpec::fig_5_8(&[1.0]);
    spec.slices = 9;
    let whole = surfaces(spec.clone()).expect("the stack");
    let mut run = JsonTaskRun::new(&task_json(&Task::Surface(Box::new(spec.clone()))));
    let mut got = Surfaces::empty(ThirdParam::Zeta);
    let mut reports = 0;
    loop {
        let more = run.step();
        match reply_of_json(&run.reply()) {
            Ok(TaskOutput::Surface(u)) => got.apply(*u),
            other => panic!("not a surface update: {other:?}"),
        }
        reports += 1;
        if !more {
            break;
        }
    }
    assert_eq!(reports, spec.slices + 1);
    assert_eq!(got, whole);
}
