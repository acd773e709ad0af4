//! The tools the REPL runs in-process, through the same `Args` and `run` as the binaries.

use std::any::TypeId;
use std::io::{Read, Write};
use std::path::PathBuf;

use clap::CommandFactory;

use crate::cli::{Tool, run_on};
use crate::error::{Error, Result};

/// One tool: its short name (`est` for `imu-est`), its command and how to run it.
pub struct Entry {
    /// The name without the `imu-` prefix.
    pub name: &'static str,
    /// The clap command (help text, flags for completion, file arguments).
    pub command: fn() -> clap::Command,
    /// Parses `argv` (without the program name) and runs on `input` into `output`.
    pub run: fn(&[String], &mut dyn Read, &mut dyn Write) -> Result<()>,
}

/// Parses and runs tool `T`; `--help` writes the help text to `output`.
fn run_tool<T: Tool>(argv: &[String], input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let full = std::iter::once(T::NAME.to_string()).chain(argv.iter().cloned());
    match T::try_parse_from(full) {
        Ok(args) => run_on(&args, input, output),
        Err(e) => match e.kind() {
            clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion => output
                .write_all(e.to_string().as_bytes())
                .map_err(|e| Error::io("writing output", e)),
            _ => {
                // clap's message up to its first blank line, on one line.
                let text = e.to_string();
                let first: Vec<&str> = text
                    .lines()
                    .map(str::trim)
                    .skip_while(|l| l.is_empty())
                    .take_while(|l| !l.is_empty())
                    .collect();
                let mut msg = first.join(" ").trim_start_matches("error: ").to_string();
                // Keep clap's "did you mean" hint, which follows the first blank line.
                if let Some(tip) = text.lines().map(str::trim).find(|l| l.starts_with("tip: ")) {
                    msg.push_str(&format!(" ({tip})"));
                }
                Err(Error::usage(msg))
            }
        },
    }
}

macro_rules! entry {
    ($name:literal, $module:ident) => {
        Entry {
            name: $name,
            command: crate::cli::$module::Args::command,
            run: run_tool::<crate::cli::$module::Args>,
        }
    };
}

/// Every tool, in pipeline order.
pub fn all() -> Vec<Entry> {
    vec![
        entry!("capture", capture),
        entry!("sim", sim),
        entry!("noise", noise),
        entry!("calib", calib),
        entry!("svg", svg),
        entry!("est", est),
        entry!("detect", detect),
        entry!("attitude", attitude),
        entry!("integrate", integrate),
        entry!("eval", eval),
        entry!("fuse", fuse),
        entry!("design", design),
        entry!("collect", collect),
    ]
}

/// The tool called `name` (with or without the `imu-` prefix).
pub fn find(name: &str) -> Option<Entry> {
    let short = name.strip_prefix("imu-").unwrap_or(name);
    all().into_iter().find(|e| e.name == short)
}

/// True when argument `arg` of a command takes a file: a path-typed value or a value
/// name that says FILE.
fn takes_file(arg: &clap::Arg) -> bool {
    arg.get_value_parser().type_id() == TypeId::of::<PathBuf>()
        || arg
            .get_value_names()
            .is_some_and(|v| v.iter().any(|n| n.as_str().contains("FILE")))
}

/// For each token of a tool's arguments, whether it is in a file slot: the value of an
/// option that takes a file, or a positional file argument (subcommands followed).
pub fn file_slots(command: &clap::Command, argv: &[String]) -> Vec<bool> {
    let mut cmd = command.clone();
    // Options of the commands above a subcommand still apply (clap's global options).
    let mut above: Vec<clap::Command> = Vec::new();
    let mut out = vec![false; argv.len()];
    let mut positional = 0usize;
    let mut i = 0;
    while i < argv.len() {
        let tok = &argv[i];
        if let Some(sub) = cmd.find_subcommand(tok).cloned() {
            above.push(std::mem::replace(&mut cmd, sub));
            positional = 0;
            i += 1;
            continue;
        }
        let find = |pred: &dyn Fn(&clap::Arg) -> bool| {
            std::iter::once(&cmd)
                .chain(above.iter().rev())
                .find_map(|c| c.get_arguments().find(|a| pred(a)).cloned())
        };
        let option = if let Some(long) = tok.strip_prefix("--") {
            let name = long.split('=').next().unwrap_or(long);
            find(&|a| a.get_long() == Some(name))
        } else if tok.len() == 2 && tok.starts_with('-') {
            let c = tok.chars().nth(1);
            find(&|a| a.get_short() == c)
        } else {
            None
        };
        match option {
            Some(a) => {
                let takes_value = a.get_action().takes_values();
                if takes_value && !tok.contains('=') {
                    if i + 1 < argv.len() {
                        out[i + 1] = takes_file(&a);
                    }
                    i += 2;
                } else {
                    i += 1;
                }
            }
            None => {
                let pos: Vec<&clap::Arg> = cmd.get_positionals().collect();
                if let Some(a) = pos.get(positional.min(pos.len().saturating_sub(1))) {
                    out[i] = takes_file(a);
                    if !matches!(a.get_num_args(), Some(r) if r.max_values() > 1) {
                        positional += 1;
                    }
                }
                i += 1;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn file_slots_follow_options_positionals_and_subcommands() {
        let eval = find("eval").unwrap();
        assert_eq!(
            file_slots(&(eval.command)(), &strings(&["--align", "truth", "est"])),
            [false, true, true]
        );
        let est = find("imu-est").unwrap();
        assert_eq!(
            file_slots(&(est.command)(), &strings(&["--model", "quad", "-n", "5"])),
            [false, false, false, false]
        );
        let sim = find("sim").unwrap();
        assert_eq!(
            file_slots(
                &(sim.command)(),
                &strings(&["square", "--truth", "t", "--side", "1"])
            ),
            [false, false, true, false, false]
        );
        assert!(find("nothing").is_none());
    }
}
