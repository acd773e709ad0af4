//! The interactive loop: rustyline with history in the user's data directory and
//! completion of commands, tools, their flags, tables and file names.

use std::cell::RefCell;
use std::io::Write;
use std::rc::Rc;

use rustyline::completion::{Completer, FilenameCompleter, Pair};
use rustyline::error::ReadlineError;
use rustyline::highlight::Highlighter;
use rustyline::hint::Hinter;
use rustyline::validate::Validator;
use rustyline::{CompletionType, Config, Context, Editor, Helper};

use super::{COMMANDS, Flow, NAME, Session, line, tools};
use crate::error::{Error, Result};

/// Completes the word under the cursor.
pub struct Completion {
    files: FilenameCompleter,
    tables: Rc<RefCell<Vec<String>>>,
}

impl Completion {
    /// Candidates for the word ending at `pos` of `text`: (start of the word, words).
    pub fn candidates(&self, text: &str, pos: usize) -> (usize, Vec<String>) {
        let before = &text[..pos];
        let start = before
            .rfind(|c: char| c.is_whitespace() || c == '|' || c == '=')
            .map_or(0, |i| i + 1);
        let word = &before[start..];
        let segments = line::split_unquoted(before, '|');
        let segment = segments.last().copied().unwrap_or_default();
        let first_segment = segments.len() == 1;
        // A binding `w = …` starts the first segment afresh.
        let segment = segment.rsplit_once('=').map_or(segment, |(_, r)| r);
        let earlier: Vec<&str> = segment[..segment.len() - word.len()]
            .split_whitespace()
            .collect();
        let tables = self.tables.borrow();
        let starting = |names: Vec<String>| -> Vec<String> {
            let mut v: Vec<String> = names.into_iter().filter(|n| n.starts_with(word)).collect();
            v.sort();
            v.dedup();
            v
        };
        if earlier.is_empty() {
            let mut names: Vec<String> = tools::all().iter().map(|t| t.name.to_string()).collect();
            if first_segment {
                names.extend(
                    COMMANDS
                        .iter()
                        .map(|c| c.0.to_string())
                        .filter(|c| c != "="),
                );
                names.extend(tables.iter().cloned());
            }
            return (start, starting(names));
        }
        let head = earlier[0];
        let tool = if head == "sweep" || head == ":time" {
            earlier.get(1).and_then(|t| tools::find(t))
        } else {
            tools::find(head)
        };
        // The tool's command and those of the subcommands named so far.
        let cmds: Vec<clap::Command> = tool.as_ref().map_or_else(Vec::new, |t| {
            let mut cmds = vec![(t.command)()];
            for w in &earlier {
                if let Some(sub) = cmds.last().and_then(|c| c.find_subcommand(w)).cloned() {
                    cmds.push(sub);
                }
            }
            cmds
        });
        // After a flag with a fixed set of values (`--method <TAB>`): those values.
        if let Some(flag) = earlier.last().and_then(|w| w.strip_prefix("--")) {
            let values: Vec<String> = cmds
                .iter()
                .flat_map(|c| c.get_arguments())
                .filter(|a| a.get_long() == Some(flag) && a.get_action().takes_values())
                .flat_map(|a| a.get_possible_values())
                .filter(|v| !v.is_hide_set())
                .map(|v| v.get_name().to_string())
                .collect();
            if !values.is_empty() {
                return (start, starting(values));
            }
        }
        if word.starts_with('-') {
            if tool.is_some() {
                let flags: Vec<String> = cmds
                    .iter()
                    .flat_map(|c| c.get_arguments().filter_map(|a| a.get_long()))
                    .map(|l| format!("--{l}"))
                    .chain(["--help".to_string()])
                    .collect();
                return (start, starting(flags));
            }
            return (start, Vec::new());
        }
        let mut names: Vec<String> = tables.clone();
        if let Some(t) = tool {
            names.extend(
                (t.command)()
                    .get_subcommands()
                    .map(|s| s.get_name().to_string()),
            );
        }
        let mut found = starting(names);
        if let Ok((_, files)) = self.files.complete_path(text, pos) {
            found.extend(files.into_iter().map(|p| p.replacement));
        }
        (start, found)
    }
}

impl Completer for Completion {
    type Candidate = Pair;

    fn complete(
        &self,
        line: &str,
        pos: usize,
        _ctx: &Context<'_>,
    ) -> rustyline::Result<(usize, Vec<Pair>)> {
        let (start, words) = self.candidates(line, pos);
        // File names replace from their own start; put everything at the word's start.
        let pairs = words
            .into_iter()
            .map(|w| Pair {
                display: w.clone(),
                replacement: w,
            })
            .collect();
        Ok((start, pairs))
    }
}

impl Hinter for Completion {
    type Hint = String;
}
impl Highlighter for Completion {}
impl Validator for Completion {}
impl Helper for Completion {}

/// The history file: `<data dir>/imukit/history.txt`.
fn history_path() -> Option<std::path::PathBuf> {
    let dir = dirs::data_dir()?.join("imukit");
    std::fs::create_dir_all(&dir).ok()?;
    Some(dir.join("history.txt"))
}

/// Runs the interactive loop until `quit` or Ctrl-D.
pub fn interactive(session: &mut Session, out: &mut dyn Write) -> Result<()> {
    let config = Config::builder()
        .completion_type(CompletionType::List)
        .auto_add_history(true)
        .build();
    let mut editor: Editor<Completion, rustyline::history::DefaultHistory> =
        Editor::with_config(config).map_err(|e| Error::input(format!("terminal: {e}")))?;
    let tables = Rc::new(RefCell::new(session.names()));
    editor.set_helper(Some(Completion {
        files: FilenameCompleter::new(),
        tables: Rc::clone(&tables),
    }));
    let history = history_path();
    if let Some(h) = &history {
        let _ = editor.load_history(h);
    }
    catch_ctrl_c();
    session.set_interactive(true);
    loop {
        match editor.readline(&format!("{NAME}> ")) {
            Ok(text) => {
                // Saved before it runs: a command that is interrupted stays in the history.
                if let Some(h) = &history {
                    let _ = editor.append_history(h);
                }
                crate::interrupt::clear();
                match session.execute(&text, out) {
                    Ok(Flow::Quit) => break,
                    Ok(Flow::Continue) => {}
                    Err(e) => crate::cli::note(NAME, &crate::cli::describe(&e)),
                }
                let _ = out.flush();
                *tables.borrow_mut() = session.names();
            }
            Err(ReadlineError::Interrupted) => continue,
            Err(ReadlineError::Eof) => break,
            Err(e) => return Err(Error::input(format!("terminal: {e}"))),
        }
    }
    Ok(())
}

/// While a command runs (the terminal is not in rustyline's raw mode, so Ctrl-C is a
/// signal), SIGINT asks it to stop instead of ending the session.
fn catch_ctrl_c() {
    extern "C" fn on_sigint(_: libc::c_int) {
        crate::interrupt::request();
    }
    #[cfg(unix)]
    // SAFETY: the handler only stores to an atomic, which is async-signal-safe.
    unsafe {
        libc::signal(libc::SIGINT, on_sigint as *const () as libc::sighandler_t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn completion(tables: &[&str]) -> Completion {
        Completion {
            files: FilenameCompleter::new(),
            tables: Rc::new(RefCell::new(tables.iter().map(|s| s.to_string()).collect())),
        }
    }

    #[test]
    fn completes_tools_flags_tables_and_subcommands() {
        let c = completion(&["square", "truth"]);
        let (s, w) = c.candidates("int", 3);
        assert_eq!((s, w), (0, vec!["integrate".to_string()]));
        let (_, w) = c.candidates("sq", 2);
        assert_eq!(w, ["square"]);
        let text = "w = square | est --mo";
        let (s, w) = c.candidates(text, text.len());
        assert_eq!(s, text.len() - 4);
        assert_eq!(w, ["--model"]);
        let text = "square | eval tr";
        assert!(
            c.candidates(text, text.len())
                .1
                .contains(&"truth".to_string())
        );
        let text = "sim sq";
        assert!(
            c.candidates(text, text.len())
                .1
                .contains(&"square".to_string())
        );
        let text = "sim square --si";
        assert!(
            c.candidates(text, text.len())
                .1
                .contains(&"--side".to_string())
        );
        let text = "sweep est --mod";
        assert_eq!(c.candidates(text, text.len()).1, ["--model"]);
        // A flag's values.
        let text = "square | integrate --method ";
        assert_eq!(
            c.candidates(text, text.len()).1,
            ["quadratic", "thesis", "trapezoid"]
        );
        let text = "square | est --model q";
        assert_eq!(c.candidates(text, text.len()).1, ["quad"]);
    }
}
