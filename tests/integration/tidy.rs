//! The house rules of the source tree, as a test (rust-analyzer's `tidy` is the model): each
//! rule a function over the workspace's Rust files that names every offending file:line, run
//! over the tree, and each shown to catch a violation planted in a file of its own.
//!
//! - every file opens with a `//!` paragraph (generated code opens with its `@generated` line);
//! - a command module (`pub mod NAME` of src/cli.rs) uses no other command module: what two
//!   commands share is a study or an option group;
//! - the binary's layers call downwards only: the command line, then the HTML page, then the
//!   studies, then the parts they share (a study never uses the command line, nor a part a
//!   study);
//! - the factor between km/h and m/s, 3.6, is written only in runtime/src/units.rs;
//! - faer and pulp are named only in runtime/src/linalg/kernels.rs, which restores the vector
//!   state after each of their calls (benchmarks time faer itself as a baseline);
//! - `Failure` is defined only in src/failure.rs;
//! - no two types of the runtime share a name, and no two files of the binary do, but for a
//!   command and its study (src/cli/NAME.rs and src/study/NAME.rs);
//! - no `todo!`, `unimplemented!` or `dbg!` is left in the code.
//!
//! Comments and string literals are not code: the rules read the code with them blanked.

use std::path::{Path, PathBuf};

/// One Rust file of the tree: its path from the workspace root, its text, and its code (the
/// text with comments and string and character literals blanked, line for line).
struct Source {
    path: String,
    text: String,
    code: String,
}

impl Source {
    fn new(path: &str, text: &str) -> Source {
        Source {
            path: path.to_string(),
            text: text.to_string(),
            code: code_of(text),
        }
    }

    /// `path:line: what` for the line of byte `offset` of the code.
    fn at(&self, offset: usize, what: &str) -> String {
        let line = self.code[..offset].matches('\n').count() + 1;
        format!("{}:{line}: {what}", self.path)
    }
}

/// `text` with every comment, string literal and character literal replaced by spaces (line
/// ends kept), so that what remains is code.
fn code_of(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let blank = |out: &mut String, s: &[u8]| {
        for &b in s {
            out.push(if b == b'\n' { '\n' } else { ' ' });
        }
    };
    let mut i = 0;
    while i < bytes.len() {
        let rest = &bytes[i..];
        if rest.starts_with(b"//") {
            let end = rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len());
            blank(&mut out, &rest[..end]);
            i += end;
        } else if rest.starts_with(b"/*") {
            let (mut depth, mut j) = (0, 0);
            while j < rest.len() {
                if rest[j..].starts_with(b"/*") {
                    depth += 1;
                    j += 2;
                } else if rest[j..].starts_with(b"*/") {
                    depth -= 1;
                    j += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    j += 1;
                }
            }
            blank(&mut out, &rest[..j]);
            i += j;
        } else if let Some(len) = raw_string(rest) {
            blank(&mut out, &rest[..len]);
            i += len;
        } else if rest[0] == b'"' {
            let mut j = 1;
            while j < rest.len() && rest[j] != b'"' {
                j += if rest[j] == b'\\' { 2 } else { 1 };
            }
            let end = (j + 1).min(rest.len());
            blank(&mut out, &rest[..end]);
            i += end;
        } else if let Some(len) = char_literal(&text[i..]) {
            blank(&mut out, &rest[..len]);
            i += len;
        } else {
            // Whole characters, so that the output stays valid text.
            let c = text[i..].chars().next().unwrap_or(' ');
            out.push(c);
            i += c.len_utf8();
        }
    }
    out
}

/// The length of the raw string literal `r"…"`, `r#"…"#`, `br"…"` at the start of `s`, if one.
fn raw_string(s: &[u8]) -> Option<usize> {
    let start = if s.starts_with(b"br") {
        2
    } else if s.starts_with(b"r") {
        1
    } else {
        return None;
    };
    let hashes = s[start..].iter().take_while(|&&b| b == b'#').count();
    if s.get(start + hashes) != Some(&b'"') {
        return None;
    }
    let close: Vec<u8> = std::iter::once(b'"')
        .chain(std::iter::repeat_n(b'#', hashes))
        .collect();
    let body = start + hashes + 1;
    let end = s[body..]
        .windows(close.len())
        .position(|w| w == close.as_slice())?;
    Some(body + end + close.len())
}

/// The length in bytes of the character literal at the start of `s` (`'a'`, `'\n'`,
/// `'\''`, `'\u{1F}'`), or `None` for anything else, a lifetime (`'a`) among them.
fn char_literal(s: &str) -> Option<usize> {
    let mut chars = s.char_indices();
    if chars.next()?.1 != '\'' {
        return None;
    }
    let (_, first) = chars.next()?;
    if first == '\\' {
        // An escape: its first character, then up to the closing quote.
        chars.next()?;
        return chars.find(|&(_, c)| c == '\'').map(|(at, _)| at + 1);
    }
    let (at, c) = chars.next()?;
    (c == '\'').then_some(at + 1)
}

/// Whether `code[at..]` starts a word: no identifier character before it.
fn starts_word(code: &str, at: usize) -> bool {
    code[..at]
        .chars()
        .next_back()
        .is_none_or(|c| !(c.is_alphanumeric() || c == '_'))
}

/// The offsets in `code` of `word` as a whole word.
fn words(code: &str, word: &str) -> Vec<usize> {
    code.match_indices(word)
        .map(|(i, _)| i)
        .filter(|&i| {
            let end = i + word.len();
            starts_word(code, i)
                && code[end..]
                    .chars()
                    .next()
                    .is_none_or(|c| !(c.is_alphanumeric() || c == '_'))
        })
        .collect()
}

fn opens_with_a_doc_paragraph(files: &[Source]) -> Vec<String> {
    files
        .iter()
        .filter(|f| {
            let first = f.text.lines().next().unwrap_or("");
            !(first.starts_with("//!") || first.starts_with("// @generated"))
        })
        .map(|f| {
            format!(
                "{}:1: the file does not open with a `//!` paragraph",
                f.path
            )
        })
        .collect()
}

/// The command modules: the `pub mod NAME;` of src/cli.rs.
fn commands(files: &[Source]) -> Vec<String> {
    let Some(cli) = files.iter().find(|f| f.path == "src/cli.rs") else {
        return Vec::new();
    };
    cli.code
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub mod "))
        .map(|m| m.trim_end_matches(';').trim().to_string())
        .collect()
}

fn no_command_uses_another(files: &[Source]) -> Vec<String> {
    let commands = commands(files);
    let mut found = Vec::new();
    for f in files {
        let Some(own) = f
            .path
            .strip_prefix("src/cli/")
            .and_then(|p| p.strip_suffix(".rs"))
        else {
            continue;
        };
        if !commands.iter().any(|c| c == own) {
            continue;
        }
        // A glob of the command line's modules takes every command.
        for (at, _) in f.code.match_indices("super::*") {
            found.push(f.at(
                at,
                &format!("the command `{own}` uses every command (`super::*`)"),
            ));
        }
        // Every path from `super::` or `crate::cli::`, with the names of a `{…}` group.
        for prefix in ["super::", "crate::cli::"] {
            for (at, _) in f.code.match_indices(prefix) {
                let rest = &f.code[at + prefix.len()..];
                let names: Vec<&str> = match rest.strip_prefix('{') {
                    Some(group) => group
                        .split('}')
                        .next()
                        .unwrap_or("")
                        .split(',')
                        .map(|n| n.trim().split("::").next().unwrap_or("").trim())
                        .collect(),
                    None => vec![
                        rest.split(|c: char| !(c.is_alphanumeric() || c == '_'))
                            .next()
                            .unwrap_or(""),
                    ],
                };
                for name in names {
                    if name != own && commands.iter().any(|c| c == name) {
                        found.push(f.at(
                            at,
                            &format!("the command `{own}` uses the command `{name}`"),
                        ));
                    }
                }
            }
        }
    }
    found
}

/// The code of `f` that is not a test: a file of a tests/ folder or a `tests.rs` module has
/// none, a file of a crate none from its `#[cfg(test)] mod …` on (a crate's test module closes
/// its file; test values are computed independently, on purpose). A `#[cfg(test)]` on another
/// item (a helper function) cuts nothing.
fn production(f: &Source) -> &str {
    if f.path.starts_with("tests/") || f.path.contains("/tests/") || f.path.ends_with("/tests.rs") {
        return "";
    }
    let module = f.code.match_indices("#[cfg(test)]").find(|&(at, mark)| {
        let rest = f.code[at + mark.len()..].trim_start();
        rest.starts_with("mod ") || rest.starts_with("pub(crate) mod ")
    });
    match module {
        Some((end, _)) => &f.code[..end],
        None => &f.code,
    }
}

/// The layer of a file of the binary, from the top (the command line, 0) down: the HTML page
/// (1), the studies (2) and the parts they all use (3); `None` for the files above them all.
fn layer(path: &str) -> Option<usize> {
    if !path.starts_with("src/") || ["src/main.rs", "src/lib.rs"].contains(&path) {
        return None;
    }
    [("src/cli", 0), ("src/page", 1), ("src/study", 2)]
        .iter()
        .find(|(prefix, _)| path.starts_with(prefix))
        .map(|&(_, layer)| layer)
        .or(Some(3))
}

fn layers_call_downwards(files: &[Source]) -> Vec<String> {
    let above = ["crate::cli", "crate::page", "crate::study"];
    let mut found = Vec::new();
    for f in files {
        let Some(own) = layer(&f.path) else {
            continue;
        };
        for (higher, path) in above.iter().enumerate().take(own) {
            for at in words(&f.code, path) {
                found.push(f.at(
                    at,
                    &format!("`{path}` is a layer above this one (layer {higher} over {own})"),
                ));
            }
        }
    }
    found
}

fn km_per_hour_only_in_units(files: &[Source]) -> Vec<String> {
    let mut found = Vec::new();
    for f in files.iter().filter(|f| f.path != "runtime/src/units.rs") {
        let code = production(f);
        for (at, _) in code.match_indices("3.6") {
            let before = code[..at].chars().next_back();
            let after = code[at + 3..].chars().next();
            let number_before = before.is_some_and(|c| c.is_ascii_digit() || c == '.');
            let number_after = after.is_some_and(|c| c.is_ascii_digit() || c == '.' || c == 'e');
            if !number_before && !number_after {
                found.push(f.at(at, "3.6 converts km/h: use runtime::units::{kmh, from_kmh}"));
            }
        }
    }
    found
}

fn faer_only_in_kernels(files: &[Source]) -> Vec<String> {
    let mut found = Vec::new();
    for f in files
        .iter()
        .filter(|f| f.path != "runtime/src/linalg/kernels.rs" && !f.path.starts_with("benches/"))
    {
        for name in ["faer", "pulp"] {
            for at in words(&f.code, name) {
                found.push(f.at(
                    at,
                    &format!("{name} is reached only through runtime/src/linalg/kernels.rs"),
                ));
            }
        }
    }
    found
}

/// The offsets of the item definitions `struct NAME`, `enum NAME`, `type NAME` in `code` (at the
/// start of a line, after its visibility: not a trait's associated type), with the names.
fn type_definitions(code: &str) -> Vec<(usize, &str)> {
    let mut found = Vec::new();
    for keyword in ["struct", "enum", "type"] {
        for at in words(code, keyword) {
            let line = &code[code[..at].rfind('\n').map_or(0, |i| i + 1)..at];
            if !["", "pub ", "pub(crate) ", "pub(super) "].contains(&line) {
                continue;
            }
            let rest = code[at + keyword.len()..].trim_start();
            let name = rest
                .split(|c: char| !(c.is_alphanumeric() || c == '_'))
                .next()
                .unwrap_or("");
            if name.chars().next().is_some_and(char::is_uppercase) {
                found.push((at, name));
            }
        }
    }
    found
}

fn failure_in_its_own_module(files: &[Source]) -> Vec<String> {
    let mut found = Vec::new();
    for f in files.iter().filter(|f| f.path != "src/failure.rs") {
        for (at, name) in type_definitions(&f.code) {
            if name == "Failure" {
                found.push(f.at(at, "`Failure` is defined in src/failure.rs alone"));
            }
        }
    }
    found
}

fn names_do_not_collide(files: &[Source]) -> Vec<String> {
    let mut found = Vec::new();
    // The runtime's types, outside tests: one meaning per name.
    let mut seen: Vec<(&str, String)> = Vec::new();
    for f in files.iter().filter(|f| f.path.starts_with("runtime/src/")) {
        for (at, name) in type_definitions(production(f)) {
            match seen.iter().find(|(n, _)| *n == name) {
                Some((_, first)) => found.push(f.at(
                    at,
                    &format!("the type `{name}` is defined already at {first}"),
                )),
                None => seen.push((name, f.at(at, "").trim_end_matches(": ").to_string())),
            }
        }
    }
    // The binary's files (src/ but the library's: lib.rs and its modules): one meaning per
    // name, a command and its study paired.
    let library: Vec<String> = files
        .iter()
        .find(|f| f.path == "src/lib.rs")
        .map(|lib| {
            lib.code
                .lines()
                .filter_map(|l| l.trim().strip_prefix("pub mod "))
                .map(|m| format!("src/{}.rs", m.trim_end_matches(';').trim()))
                .chain(["src/lib.rs".to_string()])
                .collect()
        })
        .unwrap_or_default();
    let mut stems: Vec<(String, &str)> = Vec::new();
    for f in files
        .iter()
        .filter(|f| f.path.starts_with("src/") && !library.contains(&f.path))
    {
        let stem = Path::new(&f.path)
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("")
            .to_string();
        let paired = |a: &str, b: &str| {
            let pair = [format!("src/cli/{stem}.rs"), format!("src/study/{stem}.rs")];
            pair.contains(&a.to_string()) && pair.contains(&b.to_string())
        };
        match stems.iter().find(|(s, _)| *s == stem) {
            Some((_, first)) if !paired(first, &f.path) => found.push(format!(
                "{}:1: a file named {stem}.rs is there already: {first}",
                f.path
            )),
            _ => stems.push((stem, &f.path)),
        }
    }
    found
}

fn nothing_left_undone(files: &[Source]) -> Vec<String> {
    let mut found = Vec::new();
    for f in files.iter().filter(|f| !f.path.ends_with("tidy.rs")) {
        for mark in ["todo!", "unimplemented!", "dbg!"] {
            for (at, _) in f.code.match_indices(mark) {
                if starts_word(&f.code, at) {
                    found.push(f.at(at, &format!("`{mark}` left in the code")));
                }
            }
        }
    }
    found
}

/// A rule: the offences it finds in the files, each `path:line: what`.
type Rule = fn(&[Source]) -> Vec<String>;

/// Every rule, by name.
const RULES: [(&str, Rule); 8] = [
    ("a `//!` paragraph first", opens_with_a_doc_paragraph),
    ("no command uses another", no_command_uses_another),
    ("layers call downwards", layers_call_downwards),
    ("km/h only in units", km_per_hour_only_in_units),
    ("faer only in kernels", faer_only_in_kernels),
    ("Failure in its own module", failure_in_its_own_module),
    ("no colliding names", names_do_not_collide),
    ("nothing left undone", nothing_left_undone),
];

/// The Rust files of the workspace that people write: the crates' sources, build.rs, the tests
/// and benchmarks; not generated/ (the generator's) nor target/.
fn tree() -> Vec<Source> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut pending: Vec<PathBuf> = [
        "src",
        "runtime/src",
        "codegen/src",
        "codegen/tests",
        "model-dsl/src",
        "model-dsl/tests",
        "model-dsl/abi/src",
        "tests",
        "benches",
        "build.rs",
    ]
    .iter()
    .map(|p| root.join(p))
    .collect();
    let mut files = Vec::new();
    while let Some(path) = pending.pop() {
        if path.is_dir() {
            for entry in std::fs::read_dir(&path).unwrap() {
                pending.push(entry.unwrap().path());
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).unwrap();
            let relative = path.strip_prefix(&root).unwrap().display().to_string();
            files.push(Source::new(&relative, &text));
        }
    }
    files.sort_by(|a, b| a.path.cmp(&b.path));
    files
}

#[test]
fn the_tree_keeps_the_house_rules() {
    let files = tree();
    assert!(files.len() > 100, "{} files", files.len());
    let broken: Vec<String> = RULES
        .iter()
        .flat_map(|(rule, check)| {
            check(&files)
                .into_iter()
                .map(move |v| format!("{v} ({rule})"))
        })
        .collect();
    assert!(broken.is_empty(), "\n{}", broken.join("\n"));
}

/// A tree of a few files that keeps every rule, for the planted violations.
fn clean() -> Vec<Source> {
    vec![
        Source::new(
            "src/cli.rs",
            "//! The commands.\n\nmod args;\npub mod ride;\npub mod modes;\n",
        ),
        Source::new(
            "src/cli/ride.rs",
            "//! ride.\n\nuse super::args::ModelArgs;\nuse crate::study::ride;\n// super::modes in a comment\nconst S: &str = \"super::modes\";\n",
        ),
        Source::new(
            "src/study/ride.rs",
            "//! The ride study.\n\npub struct RideReport;\n",
        ),
        Source::new("src/failure.rs", "//! Failures.\n\npub enum Failure {}\n"),
        Source::new(
            "runtime/src/units.rs",
            "//! Units.\n\nconst KMH_PER_M_S: f64 = 3.6;\n",
        ),
        Source::new(
            "runtime/src/ride.rs",
            "//! Ride.\n\n// faer's eigenvalues\nconst A: f64 = 13.6 + 3.65 + 3.6e3;\nfn f<'a>(x: &'a str) -> char { 'x' }\npub struct Ride;\n#[cfg(test)]\nmod tests { struct Ride; }\n",
        ),
        Source::new(
            "runtime/src/linalg/kernels.rs",
            "//! Kernels.\n\nuse faer::Mat;\n",
        ),
        Source::new("benches/train.rs", "//! A bench.\n\nuse faer::Mat;\n"),
    ]
}

/// `clean()` with `path` holding `text`.
fn planted(path: &str, text: &str) -> Vec<Source> {
    let mut files: Vec<Source> = clean().into_iter().filter(|f| f.path != path).collect();
    files.push(Source::new(path, text));
    files
}

#[test]
fn each_rule_catches_a_planted_violation() {
    for (rule, check) in RULES {
        assert!(check(&clean()).is_empty(), "{rule}: {:?}", check(&clean()));
    }
    let cases: [(usize, &str, &str, &str); 12] = [
        (0, "src/parts.rs", "use std::fmt;\n", "src/parts.rs:1:"),
        (
            1,
            "src/cli/ride.rs",
            "//! ride.\n\nuse super::{args, modes::Args};\n",
            "src/cli/ride.rs:3: the command `ride` uses the command `modes`",
        ),
        (
            1,
            "src/cli/ride.rs",
            "//! ride.\n\nfn f() { crate::cli::modes::run() }\n",
            "src/cli/ride.rs:3: the command `ride` uses the command `modes`",
        ),
        (
            3,
            "src/study/ride.rs",
            "//! The ride study.\n\nfn kmh(v: f64) -> f64 {\n    v * 3.6\n}\n",
            "src/study/ride.rs:4: 3.6 converts km/h",
        ),
        (
            4,
            "runtime/src/modes.rs",
            "//! Modes.\n\nuse faer::linalg::solvers::Eigen;\n",
            "runtime/src/modes.rs:3: faer is reached only through",
        ),
        (
            5,
            "src/cli/args.rs",
            "//! Options.\n\npub enum Failure { Usage }\n",
            "src/cli/args.rs:3: `Failure` is defined in src/failure.rs alone",
        ),
        (
            6,
            "runtime/src/optimise.rs",
            "//! Optimise.\n\npub struct Ride {}\n",
            "runtime/src/optimise.rs:3: the type `Ride` is defined already at runtime/src/ride.rs:6",
        ),
        (
            7,
            "src/study/ride.rs",
            "//! The ride study.\n\nfn f() { todo!() }\n",
            "src/study/ride.rs:3: `todo!` left in the code",
        ),
        (
            3,
            "runtime/src/modes.rs",
            "//! Modes.\n\n#[cfg(test)]\nfn helper() {}\n\nconst KMH: f64 = 3.6;\n",
            "runtime/src/modes.rs:6: 3.6 converts km/h",
        ),
        (
            1,
            "src/cli/ride.rs",
            "//! ride.\n\nuse super::*;\n",
            "src/cli/ride.rs:3: the command `ride` uses every command",
        ),
        (
            2,
            "src/study/ride.rs",
            "//! The ride study.\n\nuse crate::cli::args::ModelArgs;\n",
            "src/study/ride.rs:3: `crate::cli` is a layer above this one",
        ),
        (
            2,
            "src/parts.rs",
            "//! Parts.\n\nuse crate::study::ride::RideReport;\n",
            "src/parts.rs:3: `crate::study` is a layer above this one",
        ),
    ];
    for (rule, path, text, expected) in cases {
        let (name, check) = RULES[rule];
        let found = check(&planted(path, text));
        assert!(
            found.iter().any(|v| v.starts_with(expected)),
            "{name}: {found:?} does not hold `{expected}`"
        );
    }
    // Two files of one name in the binary that are not a command and its study.
    let mut files = clean();
    files.push(Source::new("src/page/ride.rs", "//! Another ride.\n"));
    let found = names_do_not_collide(&files);
    assert!(
        found.iter().any(
            |v| v.starts_with("src/study/ride.rs:1: a file named ride.rs")
                || v.starts_with("src/page/ride.rs:1: a file named ride.rs")
        ),
        "{found:?}"
    );
}
