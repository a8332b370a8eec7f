//! The module structure, read from the source: no import cycle among the files of any crate, and
//! the numerical core's layers used only downwards (num < model < continuation < stability < sim
//! < orbit < job). The crates themselves (shimmy-core < shimmy-cli, shimmy-core < shimmy) are kept
//! apart by the compiler; this test keeps the files inside them apart.
//!
//! A file's references are the `crate::…`, `super::…` and `self::…` paths of its code (comments
//! and `#[cfg(test)]` modules left out), `use` groups expanded; each resolves to the deepest
//! module file it names. A module's own parent (its `mod.rs` or the crate root, which declare
//! and re-export it) and its own children are not edges: what counts is one file leaning on a
//! sibling or a cousin.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A crate's module files by module path (`orbit/branch.rs` → ["orbit", "branch"]).
fn modules(src: &Path, skip: &[&str]) -> BTreeMap<Vec<String>, PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(rd) = std::fs::read_dir(dir) else {
            return;
        };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    let mut files = Vec::new();
    walk(src, &mut files);
    let mut out = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(src).expect("under src");
        let mut parts: Vec<String> = rel
            .iter()
            .map(|s| s.to_string_lossy().trim_end_matches(".rs").to_string())
            .collect();
        if skip.iter().any(|s| parts[0] == *s) {
            continue;
        }
        if matches!(
            parts.last().map(String::as_str),
            Some("mod" | "lib" | "main")
        ) {
            parts.pop();
        }
        out.insert(parts, f);
    }
    out
}

/// The code of a file: comments and everything from the first `#[cfg(test)]` on left out.
fn code(text: &str) -> String {
    let text = text.split("#[cfg(test)]").next().unwrap_or("");
    text.lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every path of the code that starts at `crate`, `super` or `self`, `use` groups expanded.
fn paths(code: &str) -> Vec<Vec<String>> {
    let b = code.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if !code.is_char_boundary(i) {
            i += 1;
            continue;
        }
        let starts_word = i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        let rest = &code[i..];
        let head = ["crate::", "super::", "self::"]
            .into_iter()
            .find(|h| rest.starts_with(h));
        match head {
            Some(h) if starts_word => {
                let (p, used) = one_path(rest);
                out.extend(p);
                i += used.max(h.len());
            }
            _ => i += 1,
        }
    }
    out
}

/// The paths of one `a::b::{c, d::e}` expression at the start of `s`, and the bytes it spans.
fn one_path(s: &str) -> (Vec<Vec<String>>, usize) {
    let mut segs: Vec<String> = Vec::new();
    let mut cur = String::new();
    let b = s.as_bytes();
    let mut i = 0;
    while i < b.len() {
        let c = b[i] as char;
        if c.is_ascii_alphanumeric() || c == '_' {
            cur.push(c);
            i += 1;
        } else if s[i..].starts_with("::") {
            segs.push(std::mem::take(&mut cur));
            i += 2;
            if s[i..].starts_with('{') {
                // a group: split at top-level commas, expand each
                let mut depth = 0;
                let mut j = i;
                while j < b.len() {
                    match b[j] {
                        b'{' => depth += 1,
                        b'}' => {
                            depth -= 1;
                            if depth == 0 {
                                break;
                            }
                        }
                        _ => {}
                    }
                    j += 1;
                }
                let inner = &s[i + 1..j.min(s.len())];
                let mut out = Vec::new();
                let mut depth = 0;
                let mut start = 0;
                let ib = inner.as_bytes();
                for k in 0..=ib.len() {
                    let at_end = k == ib.len();
                    if !at_end {
                        match ib[k] {
                            b'{' => depth += 1,
                            b'}' => depth -= 1,
                            _ => {}
                        }
                    }
                    if at_end || (ib[k] == b',' && depth == 0) {
                        let item = inner[start..k].trim();
                        start = k + 1;
                        if item.is_empty() {
                            continue;
                        }
                        let (sub, _) = one_path(&format!("{item};"));
                        for p in sub {
                            let mut full = segs.clone();
                            full.extend(p);
                            out.push(full);
                        }
                    }
                }
                return (out, j + 1);
            }
        } else {
            break;
        }
    }
    if !cur.is_empty() {
        segs.push(cur);
    }
    (vec![segs], i)
}

/// The module file a path names from module `from`, if it names one of `mods`.
fn resolve(
    from: &[String],
    path: &[String],
    mods: &BTreeMap<Vec<String>, PathBuf>,
) -> Option<Vec<String>> {
    let mut base: Vec<String> = from.to_vec();
    let mut rest = path;
    match rest.first().map(String::as_str) {
        Some("crate") => {
            base.clear();
            rest = &rest[1..];
        }
        Some("self") => rest = &rest[1..],
        Some("super") => {
            // `super` of `a/b.rs` ([a, b]) is a; of `a/mod.rs` ([a]) the crate root
            while rest.first().map(String::as_str) == Some("super") {
                base.pop();
                rest = &rest[1..];
            }
        }
        _ => return None,
    }
    let mut full = base;
    let mut best = None;
    for s in rest {
        full.push(s.clone());
        if mods.contains_key(&full) {
            best = Some(full.clone());
        }
    }
    best
}

/// The file graph of one crate: module → modules it leans on.
fn graph(src: &Path, skip: &[&str]) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let mods = modules(src, skip);
    let mut g = BTreeMap::new();
    for (m, file) in &mods {
        let text = std::fs::read_to_string(file).expect("readable source");
        let mut to = BTreeSet::new();
        for p in paths(&code(&text)) {
            if let Some(t) = resolve(m, &p, &mods) {
                let ancestor = m.starts_with(&t);
                let child = t.starts_with(m);
                if !ancestor && !child {
                    to.insert(t);
                }
            }
        }
        g.insert(m.clone(), to);
    }
    g
}

/// The strongly connected components with more than one module (Tarjan).
fn cycles(g: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Vec<Vec<String>> {
    struct T<'a> {
        g: &'a BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        index: BTreeMap<&'a Vec<String>, usize>,
        low: BTreeMap<&'a Vec<String>, usize>,
        on: BTreeSet<&'a Vec<String>>,
        stack: Vec<&'a Vec<String>>,
        next: usize,
        out: Vec<Vec<String>>,
    }
    fn visit<'a>(t: &mut T<'a>, v: &'a Vec<String>) {
        t.index.insert(v, t.next);
        t.low.insert(v, t.next);
        t.next += 1;
        t.stack.push(v);
        t.on.insert(v);
        if let Some(ws) = t.g.get(v) {
            for w in ws {
                let Some((w, _)) = t.g.get_key_value(w) else {
                    continue;
                };
                if !t.index.contains_key(w) {
                    visit(t, w);
                    let lw = t.low[w];
                    let lv = t.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(lw);
                } else if t.on.contains(w) {
                    let iw = t.index[w];
                    let lv = t.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(iw);
                }
            }
        }
        if t.low[v] == t.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = t.stack.pop() {
                t.on.remove(w);
                comp.push(w.join("/"));
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                t.out.push(comp);
            }
        }
    }
    let mut t = T {
        g,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        on: BTreeSet::new(),
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in g.keys() {
        if !t.index.contains_key(v) {
            visit(&mut t, v);
        }
    }
    t.out
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The three crates: (name, source folder, top folders that belong to another crate).
fn crates() -> Vec<(&'static str, PathBuf, Vec<&'static str>)> {
    vec![
        ("shimmy-core", root().join("src/core/src"), vec![]),
        ("shimmy-cli", root().join("src/cli/src"), vec![]),
        ("shimmy (app)", root().join("src"), vec!["core", "cli"]),
    ]
}

#[test]
fn module_graph_has_no_cycle() {
    let mut found = Vec::new();
    for (name, src, skip) in crates() {
        let g = graph(&src, &skip);
        assert!(g.len() > 5, "{name}: {} modules read from {src:?}", g.len());
        for c in cycles(&g) {
            found.push(format!("{name}: {}", c.join(" ↔ ")));
        }
    }
    assert!(found.is_empty(), "import cycles:\n{}", found.join("\n"));
}

#[test]
fn module_graph_core_layers_point_down() {
    let order = [
        "num",
        "model",
        "continuation",
        "stability",
        "sim",
        "orbit",
        "job",
    ];
    let rank = |m: &[String]| {
        m.first()
            .and_then(|top| order.iter().position(|o| o == top))
    };
    let g = graph(&root().join("src/core/src"), &[]);
    let mut upward = Vec::new();
    for (m, to) in &g {
        let Some(rm) = rank(m) else { continue };
        for t in to {
            if let Some(rt) = rank(t)
                && rt > rm
            {
                upward.push(format!("{} → {}", m.join("/"), t.join("/")));
            }
        }
    }
    assert!(upward.is_empty(), "upward imports:\n{}", upward.join("\n"));
}

/// The app's rule, state ← jobs ← views: a file of `app/state/` leans on no other part of the app,
/// and a job (`*_job.rs`) on no view (`*_view.rs`), widget, lesson or the shell.
#[test]
fn module_graph_app_state_jobs_views_point_one_way() {
    let g = graph(&root().join("src"), &["core", "cli"]);
    let is = |m: &[String], folder: &str| m.len() >= 2 && m[0] == "app" && m[1] == folder;
    let is_job = |m: &[String]| m.last().is_some_and(|f| f.ends_with("_job"));
    let is_view = |m: &[String]| {
        m.last()
            .is_some_and(|f| f.ends_with("_view") || f.ends_with("_ui"))
            || ["widgets", "lessons", "explorer"].iter().any(|f| is(m, f))
    };
    let mut wrong = Vec::new();
    let mut state_files = 0;
    for (m, to) in &g {
        if is(m, "state") {
            state_files += 1;
        }
        for t in to {
            let app_part = t.len() >= 2 && t[0] == "app";
            if is(m, "state") && app_part && !is(t, "state") {
                wrong.push(format!("state → {}: {}", t.join("/"), m.join("/")));
            }
            if is_job(m) && is_view(t) {
                wrong.push(format!("job → view: {} → {}", m.join("/"), t.join("/")));
            }
        }
    }
    assert!(state_files >= 5, "app/state read: {state_files} files");
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// The reader finds what it must: a known edge and a known non-edge (so a parser that finds no
/// path at all cannot pass the tests above).
#[test]
fn module_graph_reader_sees_known_edges() {
    let g = graph(&root().join("src/core/src"), &[]);
    let from = |s: &str| g.get(&s.split('/').map(String::from).collect::<Vec<_>>());
    let key = |s: &str| s.split('/').map(String::from).collect::<Vec<_>>();
    // plane_sense leans on chart_sense (its Scan and SensePoint), not the other way round
    let ps = from("orbit/plane_sense").expect("orbit/plane_sense.rs");
    assert!(ps.contains(&key("orbit/chart_sense")), "{ps:?}");
    let cs = from("orbit/chart_sense").expect("orbit/chart_sense.rs");
    assert!(!cs.contains(&key("orbit/plane_sense")), "{cs:?}");
    // a `use` group is expanded: stability/plane uses super::count::count_at
    let pl = from("stability/plane").expect("stability/plane.rs");
    assert!(pl.contains(&key("stability/count")), "{pl:?}");
    let total: usize = g.values().map(BTreeSet::len).sum();
    assert!(total > 100, "{total} edges in the core");
}

/// The cycle finder finds a cycle when there is one (a synthetic graph a → b → c → a, d → a).
#[test]
fn module_graph_cycle_finder_finds_a_cycle() {
    let k = |s: &str| vec![s.to_string()];
    let mut g = BTreeMap::new();
    g.insert(k("a"), BTreeSet::from([k("b")]));
    g.insert(k("b"), BTreeSet::from([k("c")]));
    g.insert(k("c"), BTreeSet::from([k("a")]));
    g.insert(k("d"), BTreeSet::from([k("a")]));
    assert_eq!(cycles(&g), vec![vec!["a", "b", "c"]]);
    let (p, _) = one_path("crate::orbit::{chart_sense::{Scan, SensePoint}, hopf};");
    let joined: Vec<String> = p.iter().map(|s| s.join("::")).collect();
    assert_eq!(
        joined,
        [
            "crate::orbit::chart_sense::Scan",
            "crate::orbit::chart_sense::SensePoint",
            "crate::orbit::hopf"
        ]
    );
}
