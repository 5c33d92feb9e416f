//! The command-line reference of the user guide (`doc/src/cli.md`), generated
//! from the clap definitions themselves so that it cannot be retyped wrong:
//! `armc cli-reference` and `armc-experiments cli-reference` (hidden
//! subcommands) print it, `bash build-scripts/docs` writes it, and a test
//! checks that the committed page is what they print.

use std::fmt::Write;

use clap::Command;

/// The reference of `cmd` as Markdown: a section per command and visible
/// subcommand, with its long help as `--help` prints it (wrapped at 100
/// columns, whatever the terminal).
pub fn markdown(cmd: &Command) -> String {
    let mut cmd = cmd.clone().term_width(100).max_term_width(100);
    cmd.build();
    let mut out = String::new();
    section(&cmd, cmd.get_name(), 2, &mut out);
    out
}

fn section(cmd: &Command, path: &str, depth: usize, out: &mut String) {
    let help = cmd.clone().render_long_help().to_string();
    let _ = write!(
        out,
        "{} `{path}`\n\n```text\n{}\n```\n\n",
        "#".repeat(depth),
        help.trim_end()
    );
    for sub in cmd
        .get_subcommands()
        .filter(|s| !s.is_hide_set() && s.get_name() != "help")
    {
        section(sub, &format!("{path} {}", sub.get_name()), depth + 1, out);
    }
}
