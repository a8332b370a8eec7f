//! The command line's definition (clap): consistent, a misspelt flag refused with a suggestion,
//! every subcommand with its own help.

use shimmy_cli::{command_line, run};

/// clap's own consistency checks of every command (unique ids, valid defaults, ...).
#[test]
fn the_command_line_definition_is_consistent() {
    command_line().debug_assert();
}

#[test]
fn a_misspelt_flag_is_rejected_with_a_suggestion() {
    let argv: Vec<String> = "roots --V 0.3 --L 5 --Zeta 0.5"
        .split(' ')
        .map(String::from)
        .collect();
    let e = run(&argv, &|| 0.0).unwrap_err().0;
    assert!(e.contains("'--Zeta'") && e.contains("'--zeta'"), "{e}");
    assert!(!e.contains('\n'), "{e}");
}

#[test]
fn every_command_has_its_own_help() {
    let mut seen = 0;
    for cmd in command_line().get_subcommands() {
        let name = cmd.get_name().to_string();
        if name == "help" {
            continue;
        }
        let out = run(&[name.clone(), "--help".into()], &|| 0.0).expect(&name);
        assert!(
            out.contains(&format!("Usage: shimmy {name}")),
            "{name}: {out}"
        );
        seen += 1;
    }
    assert!(seen >= 15, "{seen} subcommands");
}
