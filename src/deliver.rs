//! The one way a report is delivered. Every command's result is a [`Report`]: a `Serialize`
//! struct whose JSON is `--json`, whose `Display` is the text report, both reading the same
//! fields, and whose [`Report::files`] are what `--out DIR` writes. Before anything goes out a
//! report is checked to hold only figures that exist ([`finite`]); then its files are written
//! (never over a file the command read) and its JSON or its text printed.

mod finite;

use std::fmt;
use std::path::Path;

use anyhow::Context;
use serde::Serialize;

use crate::failure::Failure;

/// What a command delivers: JSON (`--json`), text (`Display`) and files (`--out DIR`), all from
/// the same fields.
pub trait Report: Serialize + fmt::Display {
    /// The files `--out DIR` writes.
    fn files(&self) -> Result<Vec<File>, Failure> {
        Ok(Vec::new())
    }
}

/// One file of `--out DIR`.
pub struct File {
    pub name: String,
    pub contents: Vec<u8>,
}

impl File {
    pub fn new(name: impl Into<String>, contents: impl Into<Vec<u8>>) -> File {
        File {
            name: name.into(),
            contents: contents.into(),
        }
    }
}

/// A CSV writer into memory with `\n` line ends.
pub fn csv_writer() -> csv::Writer<Vec<u8>> {
    csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new())
}

/// The file `name` of the CSV written into `writer`.
pub fn csv_file(name: &str, writer: csv::Writer<Vec<u8>>) -> Result<File, Failure> {
    let bytes = writer
        .into_inner()
        .map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    Ok(File::new(name, bytes))
}

/// Where a report goes.
pub struct Destination<'a> {
    /// The folder of its files, which [`prepare`] has made.
    pub out: Option<&'a Path>,
    /// JSON instead of the text.
    pub json: bool,
    /// The files the command read, which its files must not overwrite.
    pub inputs: Vec<&'a Path>,
    /// Notes printed after the text (how the command line was read).
    pub notes: Vec<String>,
}

/// Creates the output folder, if any, and checks that a file can be written there: before any
/// work, so that a long run does not end on a folder it cannot write.
pub fn prepare(out: Option<&Path>) -> Result<(), Failure> {
    let Some(dir) = out else {
        return Ok(());
    };
    let unwritable = |e: std::io::Error| Failure::Usage(format!("--out {}: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(unwritable)?;
    let probe = dir.join(".railride-write-test");
    std::fs::write(&probe, b"").map_err(unwritable)?;
    std::fs::remove_file(&probe).map_err(unwritable)?;
    Ok(())
}

/// Whether two paths name one file: the same path once links are resolved, or, on Unix, the
/// same inode of the same device (a hard link under another name is the input all the same).
fn same_file(a: &Path, b: &Path) -> bool {
    if matches!((a.canonicalize(), b.canonicalize()), (Ok(a), Ok(b)) if a == b) {
        return true;
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(a), Ok(b)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return a.dev() == b.dev() && a.ino() == b.ino();
        }
    }
    false
}

/// Checks `report` ([`finite`]), writes its files into the folder and prints its JSON or its
/// text with the notes.
pub fn deliver(report: &impl Report, to: &Destination<'_>) -> Result<(), Failure> {
    // The text and the files hold what the JSON holds: a figure that does not exist stops them
    // all, before anything is written, as it stops the JSON.
    finite(report)?;
    if let Some(dir) = to.out {
        let files = report.files()?;
        for file in &files {
            let target = dir.join(&file.name);
            if let Some(input) = to.inputs.iter().find(|i| same_file(i, &target)) {
                return Err(Failure::Usage(format!(
                    "--out {}: {} would overwrite the input {}; write elsewhere",
                    dir.display(),
                    file.name,
                    input.display()
                )));
            }
        }
        for file in files {
            let path = dir.join(&file.name);
            std::fs::write(&path, &file.contents)
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
    }
    if to.json {
        let text = serde_json::to_string_pretty(report).context("cannot write JSON")?;
        return emit(format!("{text}\n"));
    }
    emit(report)?;
    for note in &to.notes {
        emit(format!("note: {note}\n"))?;
    }
    if let Some(dir) = to.out {
        emit(format!("\nwrote {}\n", dir.display()))?;
    }
    Ok(())
}

/// Refuses a report that holds a figure that does not exist, naming where: every key of
/// railride's JSON holds a value, so a `null`, a NaN or an infinity must not reach a script, a
/// text or a file as if it did.
pub fn finite(report: &impl Serialize) -> Result<(), Failure> {
    finite::check(report)
        .map_err(|e| Failure::Run(anyhow::anyhow!("the result has {e}; nothing was written")))
}

/// Writes `text` to standard output; a closed pipe (`railride ride | head`) ends the output
/// quietly instead of failing.
pub fn emit(text: impl fmt::Display) -> Result<(), Failure> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match write!(out, "{text}").and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure::Run(anyhow::anyhow!(
            "cannot write the output: {e}"
        ))),
        _ => Ok(()),
    }
}
