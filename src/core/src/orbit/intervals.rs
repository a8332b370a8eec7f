//! Intervals of a parameter: merging overlapping ones, and the runs of [lo, hi] where a
//! condition holds (found by sampling, each change bisected).

/// Sorted, overlapping intervals joined.
pub fn merge_intervals(mut iv: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    iv.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (a, b) in iv {
        match out.last_mut() {
            Some(last) if a <= last.1 => last.1 = last.1.max(b),
            _ => out.push((a, b)),
        }
    }
    out
}

/// The sub-intervals of [lo, hi] where `stable` holds: `samples` samples, each
/// change between neighbours bisected.
pub fn stable_runs(
    lo: f64,
    hi: f64,
    samples: usize,
    stable: &dyn Fn(f64) -> bool,
) -> Vec<(f64, f64)> {
    if hi <= lo {
        return Vec::new();
    }
    let n = samples.max(2);
    let xs: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    let st: Vec<bool> = xs.iter().map(|&x| stable(x)).collect();
    let tol = 1e-6 * (hi - lo);
    let edge = |mut a: f64, mut b: f64, sa: bool| {
        while b - a > tol {
            let m = 0.5 * (a + b);
            if stable(m) == sa {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    };
    let mut out = Vec::new();
    let mut start = st[0].then_some(lo);
    for i in 0..n {
        if st[i] != st[i + 1] {
            let x = edge(xs[i], xs[i + 1], st[i]);
            match start.take() {
                Some(s) => out.push((s, x)),
                None => start = Some(x),
            }
        }
    }
    if let Some(s) = start {
        out.push((s, hi));
    }
    // a run no wider than the bisection's tolerance is a touch at an end, not a zone
    out.retain(|(a, b)| b - a > 10.0 * tol);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The stable runs inside an interval are found to the bisection's tolerance.
    #[test]
    fn stable_runs_bisect_the_changes() {
        let r = stable_runs(0.0, 1.0, 48, &|x| (0.3..0.71).contains(&x));
        assert_eq!(r.len(), 1);
        assert!(
            (r[0].0 - 0.3).abs() < 1e-5 && (r[0].1 - 0.71).abs() < 1e-5,
            "{r:?}"
        );
        assert!(stable_runs(0.0, 1.0, 48, &|x| x == 0.0).is_empty());
    }
}
