//! Double-Hopf points: where two Hopf curves of the D-subdivision cross (two frequencies at
//! once), found between neighbouring curve segments and refined by Newton.

use super::*;

/// Intersections of Hopf curves at different frequencies, refined by Newton on
/// D(iω1; V, L) = D(iω2; V, L) = 0.
pub(super) fn double_hopf_points(pb: &Problem<'_>, curves: &[BoundaryCurve]) -> Vec<DoubleHopf> {
    let segs: Vec<(BoundaryPoint, BoundaryPoint)> = curves
        .iter()
        .filter(|c| c.kind == BoundaryKind::Hopf)
        .flat_map(|c| c.points.windows(2).map(|w| (w[0], w[1])))
        .filter(|(a, b)| pb.inside(a.v, a.l) && pb.inside(b.v, b.l))
        .collect();
    // bucket the segments on a grid of the window
    let nb = 64usize;
    let cell = |p: &BoundaryPoint| {
        let x =
            (((p.v - pb.spec.v_range.0) / pb.dv) * nb as f64).clamp(0.0, nb as f64 - 1.0) as usize;
        let y =
            (((p.l - pb.spec.l_range.0) / pb.dl) * nb as f64).clamp(0.0, nb as f64 - 1.0) as usize;
        (x, y)
    };
    let mut buckets: Vec<Vec<usize>> = vec![Vec::new(); nb * nb];
    for (k, (a, b)) in segs.iter().enumerate() {
        let (ax, ay) = cell(a);
        let (bx, by) = cell(b);
        for x in ax.min(bx)..=ax.max(bx) {
            for y in ay.min(by)..=ay.max(by) {
                buckets[y * nb + x].push(k);
            }
        }
    }
    let mut out: Vec<DoubleHopf> = Vec::new();
    for bucket in &buckets {
        for (ii, &i) in bucket.iter().enumerate() {
            for &j in &bucket[ii + 1..] {
                let (a, b) = segs[i];
                let (c, d) = segs[j];
                let Some((s, t)) = intersect(pb, &a, &b, &c, &d) else {
                    continue;
                };
                let w1 = a.omega + s * (b.omega - a.omega);
                let w2 = c.omega + t * (d.omega - c.omega);
                if (w1 - w2).abs() < 1e-3 * w1.max(w2) {
                    continue;
                }
                let v = a.v + s * (b.v - a.v);
                let l = a.l + s * (b.l - a.l);
                if let Some(dh) = refine_double_hopf(pb, v, l, w1, w2)
                    && !out.iter().any(|o| {
                        ((o.v - dh.v) / pb.dv).abs() < 1e-6 && ((o.l - dh.l) / pb.dl).abs() < 1e-6
                    })
                {
                    out.push(dh);
                }
            }
        }
    }
    out.sort_by(|x, y| x.v.total_cmp(&y.v));
    out
}

fn intersect(
    pb: &Problem<'_>,
    a: &BoundaryPoint,
    b: &BoundaryPoint,
    c: &BoundaryPoint,
    d: &BoundaryPoint,
) -> Option<(f64, f64)> {
    let p = |q: &BoundaryPoint| (q.v / pb.dv, q.l / pb.dl);
    let (a, b, c, d) = (p(a), p(b), p(c), p(d));
    let r = (b.0 - a.0, b.1 - a.1);
    let s = (d.0 - c.0, d.1 - c.1);
    let den = r.0 * s.1 - r.1 * s.0;
    if den.abs() < 1e-18 {
        return None;
    }
    let qp = (c.0 - a.0, c.1 - a.1);
    let t = (qp.0 * s.1 - qp.1 * s.0) / den;
    let u = (qp.0 * r.1 - qp.1 * r.0) / den;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u)).then_some((t, u))
}

fn refine_double_hopf(
    pb: &Problem<'_>,
    mut v: f64,
    mut l: f64,
    mut w1: f64,
    mut w2: f64,
) -> Option<DoubleHopf> {
    for _ in 0..30 {
        let (d1, dv1, dl1, dw1, s1) = pb.d(v, l, w1);
        let (d2, dv2, dl2, dw2, s2) = pb.d(v, l, w2);
        let f = nalgebra::Vector4::new(d1.re / s1, d1.im / s1, d2.re / s2, d2.im / s2);
        #[rustfmt::skip]
        let j = nalgebra::Matrix4::new(
            dv1.re / s1, dl1.re / s1, dw1.re / s1, 0.0,
            dv1.im / s1, dl1.im / s1, dw1.im / s1, 0.0,
            dv2.re / s2, dl2.re / s2, 0.0, dw2.re / s2,
            dv2.im / s2, dl2.im / s2, 0.0, dw2.im / s2,
        );
        let dx = j.lu().solve(&f)?;
        v -= dx[0];
        l -= dx[1];
        w1 -= dx[2];
        w2 -= dx[3];
        if dx.norm() < 1e-12 * (1.0 + v.abs() + l.abs() + w1.abs() + w2.abs()) {
            let (lo, hi) = if w1 < w2 { (w1, w2) } else { (w2, w1) };
            return (pb.inside(v, l) && lo > 0.0 && (hi - lo) > 1e-6 * hi).then_some(DoubleHopf {
                v,
                l,
                omega1: lo,
                omega2: hi,
            });
        }
    }
    None
}
