//! D-subdivision boundary curves: every traced point solves D = 0, the saddle-node lines are the
//! closed forms (4.48), (4.73), (4.84), and double-Hopf points carry two imaginary pairs.

use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::boundary::{BoundaryKind, BoundarySpec, boundaries};
use shimmy_core::stability::{C64, char_fn};

fn base(kind: ModelKind, zeta: f64) -> ModelParams {
    ModelParams {
        zeta,
        sigma: 2.0,
        k: 2.0,
        b: 4.0,
        ..ModelParams::new(kind)
    }
}

#[test]
fn every_boundary_point_is_a_root_on_the_imaginary_axis() {
    for (kind, v, l) in [
        (ModelKind::String, (0.0, 0.5), (0.0, 6.0)),
        (ModelKind::Brush, (0.0, 0.6), (-1.0, 4.0)),
        (ModelKind::Rigid, (0.0, 25.0), (0.0, 5.0)),
    ] {
        let p = base(kind, 0.02);
        let b = boundaries(&BoundarySpec::new(p, v, l)).unwrap();
        assert!(!b.curves.is_empty(), "{kind}");
        for c in &b.curves {
            for pt in &c.points {
                let d = char_fn(&p.at(pt.v, pt.l)).unwrap();
                let scale =
                    d.p.iter().fold(1.0f64, |s, x| s.max(x.abs())) * (1.0 + pt.omega.powi(3));
                assert!(
                    d.eval(C64::new(0.0, pt.omega)).norm() < 1e-7 * scale,
                    "{kind} {:?} at {pt:?}",
                    c.kind
                );
                if c.kind == BoundaryKind::SaddleNode {
                    assert_eq!(pt.omega, 0.0);
                }
            }
        }
    }
}

#[test]
fn saddle_node_lines_are_the_closed_forms() {
    // string (4.73): L_SN = 4ζV − (Σ²+Σ+1/3)/(Σ+1)²; brush (4.48): L_SN = −1/(3(1+4ζV))
    let zeta = 0.05;
    let string = boundaries(&BoundarySpec::new(
        base(ModelKind::String, zeta),
        (0.0, 1.0),
        (-1.0, 1.0),
    ))
    .unwrap();
    let brush = boundaries(&BoundarySpec::new(
        base(ModelKind::Brush, zeta),
        (0.0, 1.0),
        (-1.0, 1.0),
    ))
    .unwrap();
    let sg: f64 = 2.0;
    for (b, f) in [
        (
            &string,
            Box::new(move |v: f64| 4.0 * zeta * v - (sg * sg + sg + 1.0 / 3.0) / (sg + 1.0).powi(2))
                as Box<dyn Fn(f64) -> f64>,
        ),
        (
            &brush,
            Box::new(move |v: f64| -1.0 / (3.0 * (1.0 + 4.0 * zeta * v))),
        ),
    ] {
        let sn: Vec<_> = b
            .curves
            .iter()
            .filter(|c| c.kind == BoundaryKind::SaddleNode)
            .collect();
        assert!(!sn.is_empty());
        let n: usize = sn.iter().map(|c| c.points.len()).sum();
        assert!(n > 20);
        for c in sn {
            for pt in &c.points {
                assert!(
                    (pt.l - f(pt.v)).abs() < 1e-8,
                    "SN point {pt:?} vs {}",
                    f(pt.v)
                );
            }
        }
    }
}

#[test]
fn rigid_hopf_boundary_is_l_cr_with_the_hopf_frequency() {
    let p = base(ModelKind::Rigid, 0.1);
    let b = boundaries(&BoundarySpec::new(p, (0.0, 25.0), (0.0, 5.0))).unwrap();
    let hopf: Vec<_> = b
        .curves
        .iter()
        .filter(|c| c.kind == BoundaryKind::Hopf)
        .flat_map(|c| c.points.iter())
        .collect();
    assert!(hopf.len() > 50);
    for pt in hopf {
        let r = shimmy_core::stability::rigid::Rigid {
            v: pt.v,
            zeta: 0.1,
            kappa: p.kappa,
            chi: p.chi,
        };
        assert!((pt.l - r.l_cr()).abs() < 1e-7, "{pt:?}");
        assert!((pt.omega - r.hopf_omega().unwrap()).abs() < 1e-7);
    }
}

/// Each double-Hopf point has two imaginary pairs that solve D = 0; also the seed's statement
/// that the most relevant one lies in 0.2 < L < 0.5, 1/(4π) < V < 3/(4π) (sec. 4.6).
#[test]
fn double_hopf_points_have_two_imaginary_pairs() {
    // Fig 4.8/4.10: the stretched string with Σ = 2, ζ = 0.01 has double-Hopf points at small L
    let p = base(ModelKind::String, 0.01);
    let b = boundaries(&BoundarySpec::new(p, (0.0, 0.5), (0.0, 6.0))).unwrap();
    assert!(!b.double_hopf.is_empty(), "no double-Hopf point found");
    for dh in &b.double_hopf {
        let d = char_fn(&p.at(dh.v, dh.l)).unwrap();
        for w in [dh.omega1, dh.omega2] {
            assert!(d.eval(C64::new(0.0, w)).norm() < 1e-8, "{dh:?}");
        }
        assert!(dh.omega2 > dh.omega1);
    }
    // the seed locates the most relevant one in 0.2 < L < 0.5, 1/(4π) < V < 3/(4π) (sec. 4.6)
    let pi = std::f64::consts::PI;
    assert!(
        b.double_hopf
            .iter()
            .any(|d| d.l > 0.2 && d.l < 0.5 && d.v > 1.0 / (4.0 * pi) && d.v < 3.0 / (4.0 * pi)),
        "{:?}",
        b.double_hopf
    );
}
