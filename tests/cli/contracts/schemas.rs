//! Each command's output against its JSON schema (`shimmy schema <command>`, from the output
//! types' `JsonSchema`), a check that a mutated output is rejected, and the "Output keys" of
//! docs/cli.md against the schemas (regenerate them with
//! `SHIMMY_BLESS_DOCS=1 cargo test -p shimmy-cli --test cli docs_list`).

#[path = "schemas/check.rs"]
mod check;

use crate::common::run;
use check::{check, output_keys};
use serde_json::{Value, json};
use shimmy_cli::output::{COMMANDS, schema_of};

/// A representative invocation of every output shape of every command with JSON output.
const INVOCATIONS: &[(&str, &str)] = &[
    (
        "roots",
        "roots --model string --V 0.3 --L 5 --zeta 0.01 --Sigma 2",
    ),
    (
        "roots",
        "roots --model rigid --V 2 --L 1 --zeta 0.1 --kappa 0.2 --chi 5.67",
    ),
    ("roots", "roots --model steer --preset S1"),
    (
        "crossings",
        "crossings --model string --L 2.5 --zeta 0.01 --V-min 0 --V-max 0.6",
    ),
    (
        "chart",
        "chart --model brush --zeta 0.02 --V-min 0 --V-max 0.6 --nV 7 --L-min -1 --L-max 4 --nL 5",
    ),
    (
        "chart",
        "chart --dimensional --preset rig --JA-plus 3.17 --v-min 0 --v-max 4 --l-min 0 --l-max 0.3 \
         --nV 6 --nL 4 --boundaries --rows 5",
    ),
    (
        "boundary",
        "boundary --model string --zeta 0.01 --V-min 0 --V-max 0.5 --L-min 0 --L-max 6",
    ),
    (
        "surface",
        "surface --model brush --from 0 --to 0.04 --n 3 --count-cells 4",
    ),
    (
        "surface",
        "surface --preset rig --JA-plus 3 --n 3 --count-cells 4",
    ),
    (
        "locus",
        "locus --model string --V 0.3 --zeta 0.01 --Sigma 2 --vary L --from 1 --to 5 --n 4",
    ),
    (
        "locus",
        "locus --rig 3.17 --l 0.14 --from 0.5 --to 0.65 --n 4 --roots 2",
    ),
    ("asymptote", "asymptote --model string --Sigma 2"),
    ("stationary", "stationary --preset K"),
    ("stationary", "stationary --preset A"),
    ("presets", "presets"),
    ("simulate", "simulate --model string --preset A --t-end 2"),
    ("simulate", "simulate --preset A --sliding --t-end 1"),
    (
        "simulate",
        "simulate --model rigid --preset B3.8 --psi0 1 --psi-dot0 0 --t-end 5",
    ),
    (
        "simulate",
        "simulate --model rigid --preset B3.8 --psi0 0.5 --psi-dot0 0 --t-end 3 --cubic",
    ),
    ("cycles", "cycles --model rigid --preset B3.8"),
    (
        "cycles",
        "cycles --preset B3.8 --continue v --from 1 --to 4 --n 100",
    ),
    ("cycles", "cycles --model string --preset A --mesh 12"),
    (
        "cycles",
        "cycles --model steer --preset rig --JA-plus 3.17 --l 0.3 --continue v --from 0.2 --to 0.9 \
         --mesh 20 --n 30",
    ),
    ("folds", "folds --model rigid --bl 0.5 --columns 8"),
    (
        "hopf",
        "hopf --V 8 --L 3 --zeta 0.05 --kappa 0.203 --chi 5.67",
    ),
    (
        "criticality",
        "criticality --model string --preset A --vary l --from 0.09 --to 0.12 --samples 6",
    ),
    (
        "criticality",
        "criticality --model string --zeta 0.1 --Sigma 2 --V-min 0.1 --V-max 0.5 --L-min 0 \
         --L-max 3 --points 3 --mesh 20",
    ),
    (
        "criticality",
        "criticality --rig 3.17 --V-min 0.2 --V-max 1.0 --L-min 0 --L-max 0.3 --points 3 --mesh 20",
    ),
    (
        "sweep",
        "sweep --preset rig --JA-plus 3.17 --l 0.3 --from 0.5 --to 0.6 --n 2 --sliding --mesh 20 \
         --max-time 4",
    ),
];

fn schema(command: &str) -> Value {
    schema_of(command)
        .unwrap_or_else(|| panic!("no schema for {command}"))
        .to_value()
}

#[test]
fn every_commands_output_matches_its_schema() {
    for (command, line) in INVOCATIONS {
        let out = run(line).unwrap_or_else(|e| panic!("{line}: {e}"));
        assert!(out.is_object(), "{line}: not JSON: {out}");
        let s = schema(command);
        if let Err(e) = check(&out, &s) {
            panic!("{line}: the output does not match `shimmy schema {command}`: {e}");
        }
    }
    // every command with a schema is exercised here (validate below: it runs for a minute)
    for (name, _) in COMMANDS {
        assert!(
            *name == "validate" || INVOCATIONS.iter().any(|(c, _)| c == name),
            "no representative invocation of `{name}`"
        );
    }
}

/// `validate --json` takes a minute: its output type, serialised as the command prints it, against
/// its schema (the rows are the core's `validation::Row`).
#[test]
fn the_validation_tables_json_matches_its_schema() {
    use shimmy_cli::output::validate::{Stage, ValidateOutput};
    use shimmy_core::orbit::validation::{Quantity, Row};
    let rows = vec![
        Row::new(
            "rigid",
            "v = 3 m/s",
            Quantity::Amplitude,
            ("shooting", 0.1),
            ("simulation", 0.1001),
            1e-3,
            "a note".into(),
        ),
        Row::new(
            "tyre",
            "A",
            Quantity::Sense,
            ("l1", 1.0),
            ("branch", f64::NAN),
            0.0,
            String::new(),
        ),
    ];
    let out = ValidateOutput {
        rows,
        stages: vec![Stage {
            stage: "rigid".into(),
            seconds: 1.5,
        }],
    };
    let text = shimmy_cli::output::to_json_pretty(&out).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    check(&v, &schema("validate")).unwrap();
}

/// What is changed, and how.
type Mutation = (&'static str, fn(&mut Value));

#[test]
fn a_mutated_output_is_rejected() {
    let s = schema("roots");
    let good = run("roots --model string --V 0.3 --L 5 --zeta 0.01 --Sigma 2").unwrap();
    check(&good, &s).unwrap();
    let mutations: Vec<Mutation> = vec![
        ("an undeclared key", |v| v["extra"] = json!(1)),
        ("a missing required key", |v| {
            v.as_object_mut().unwrap().remove("unstable");
        }),
        ("a string for a number", |v| {
            v["roots"][0]["re"] = json!("0.1")
        }),
        ("null for a number", |v| v["params"]["V"] = Value::Null),
        ("a fraction for a count", |v| v["unstable"] = json!(1.5)),
        ("a negative count", |v| v["unstable"] = json!(-1)),
        ("an undeclared nested key", |v| {
            v["params"]["kappa2"] = json!(0.2)
        }),
        ("an object for an array", |v| v["roots"] = json!({})),
    ];
    for (what, m) in mutations {
        let mut bad = good.clone();
        m(&mut bad);
        assert!(check(&bad, &s).is_err(), "{what} was accepted: {bad}");
    }
    // an untagged output: a variant's keys mixed with another's match neither
    let s = schema("simulate");
    let mut rigid =
        run("simulate --model rigid --preset B3.8 --psi0 0.02 --psi-dot0 0 --t-end 1").unwrap();
    check(&rigid, &s).unwrap();
    rigid["snapshot"] = json!({"x_m": [], "q_m": []});
    assert!(
        check(&rigid, &s).is_err(),
        "a tyre's key in the rigid wheel's output was accepted"
    );
}

#[test]
fn shimmy_schema_prints_each_commands_schema() {
    for (name, _) in COMMANDS {
        let printed = run(&format!("schema {name}")).unwrap();
        assert_eq!(printed, schema(name), "{name}");
        assert_eq!(
            printed["$schema"], "https://json-schema.org/draft/2020-12/schema",
            "{name}"
        );
    }
    let all = run("schema --all").unwrap();
    let names: Vec<&str> = all
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    let mut expected: Vec<&str> = COMMANDS.iter().map(|c| c.0).collect();
    expected.sort_unstable();
    assert_eq!(names, expected);
    for (bad, needle) in [
        ("schema", "name a command"),
        ("schema bench", "invalid value 'bench'"),
        ("schema nosuch", "a similar value exists: 'locus'"),
        ("schema roots --all", "cannot be used with '--all'"),
    ] {
        let e = run(bad).unwrap_err();
        assert!(e.contains(needle) && !e.contains('\n'), "{bad}: {e}");
    }
}

const DOCS_BEGIN: &str = "<!-- output keys of `shimmy schema ";
const DOCS_END: &str = "<!-- end of output keys -->";

/// The "Output keys" block of `command`, generated from its schema.
fn docs_block(command: &str) -> String {
    let mut s = format!(
        "{DOCS_BEGIN}{command}` (generated: SHIMMY_BLESS_DOCS=1 cargo test -p shimmy-cli --test cli docs_list) -->\n"
    );
    s.push_str("Output keys (`?`: may be absent or null; `[]`: array elements):\n\n");
    for (name, keys) in output_keys(&schema(command)) {
        let keys: Vec<String> = keys.iter().map(|k| format!("`{k}`")).collect();
        s.push_str(&format!("- {name}: {}\n", keys.join(", ")));
    }
    s.push('\n');
    s.push_str(DOCS_END);
    s
}

/// docs/cli.md lists, under each command, the output keys of its schema.
#[test]
fn docs_list_each_commands_output_keys() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/cli.md");
    let doc = std::fs::read_to_string(path).expect("docs/cli.md");
    let mut fresh = String::new();
    let mut rest = doc.as_str();
    let mut seen = Vec::new();
    while let Some(i) = rest.find(DOCS_BEGIN) {
        fresh.push_str(&rest[..i]);
        let after = &rest[i + DOCS_BEGIN.len()..];
        let command = &after[..after.find('`').expect("command name")];
        let end = rest[i..].find(DOCS_END).expect("end of the output keys") + i;
        fresh.push_str(&docs_block(command));
        seen.push(command.to_string());
        rest = &rest[end + DOCS_END.len()..];
    }
    fresh.push_str(rest);
    if std::env::var("SHIMMY_BLESS_DOCS").is_ok() {
        std::fs::write(path, &fresh).expect("write docs/cli.md");
        return;
    }
    for (name, _) in COMMANDS {
        assert!(
            seen.iter().any(|s| s == name),
            "docs/cli.md has no output keys of `{name}` (add `{DOCS_BEGIN}{name}` … {DOCS_END} \
             under its section and bless)"
        );
    }
    assert!(
        fresh == doc,
        "docs/cli.md's output keys differ from the schemas: \
         SHIMMY_BLESS_DOCS=1 cargo test -p shimmy-cli --test cli docs_list"
    );
}
