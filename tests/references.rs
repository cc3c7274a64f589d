//! The project cites its sources by the keys of `docs/REFERENCES.md`: no
//! tracked file may name a source by an internal number or point into a
//! folder outside the repository, and every equation set a file points to
//! (`REFERENCES.md H`, ...) must exist there. `docs/tools/cite.py` rewrites
//! the old forms; this test fails until it has been run.

use std::path::Path;
use std::process::Command;

/// The tracked files (path relative to the repository root, contents) that
/// are UTF-8 text. Panics when git is not available: the check must not pass
/// without having looked.
fn tracked_texts() -> Vec<(String, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = Command::new("git")
        .arg("-C")
        .arg(root)
        .args(["ls-files", "-z"])
        .output()
        .expect("git must be installed to list the tracked files");
    assert!(out.status.success(), "git ls-files failed: {out:?}");
    let list = String::from_utf8(out.stdout).expect("file names are UTF-8");
    let files: Vec<(String, String)> = list
        .split('\0')
        .filter(|p| !p.is_empty())
        .filter_map(|p| {
            let bytes = std::fs::read(root.join(p)).ok()?;
            String::from_utf8(bytes).ok().map(|s| (p.to_owned(), s))
        })
        .collect();
    assert!(
        files.iter().any(|(p, _)| p == "src/lib.rs") && files.len() > 50,
        "the file list looks wrong: {} files",
        files.len()
    );
    files
}

#[test]
fn no_internal_source_names() {
    // Built from pieces so that this file does not match itself.
    let needles = [
        concat!("seed", " 00"),
        concat!("..", "/shared"),
        concat!("MODEL", ".md"),
    ];
    let mut hits = Vec::new();
    for (path, text) in tracked_texts() {
        if path == "docs/REFERENCES.md" {
            continue;
        }
        for (n, line) in text.lines().enumerate() {
            let lower = line.to_lowercase();
            if needles.iter().any(|n| lower.contains(&n.to_lowercase())) {
                hits.push(format!("{path}:{}: {}", n + 1, line.trim()));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "cite sources by the keys of docs/REFERENCES.md (run `python3 docs/tools/cite.py`):\n{}",
        hits.join("\n")
    );
}

/// The equation-set letters that follow the file name REFERENCES.md in `text`.
fn set_mentions(text: &str) -> Vec<String> {
    let mut sets = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("REFERENCES.md") {
        rest = &rest[i + "REFERENCES.md".len()..];
        let mut words = rest.split_whitespace();
        let mut word = words.next().unwrap_or("");
        if word == "section" {
            word = words.next().unwrap_or("");
        }
        let word = word.trim_end_matches(|c: char| !c.is_ascii_alphanumeric());
        let is_set = word == "Notation"
            || (!word.is_empty()
                && word.len() <= 2
                && word.chars().all(|c| c.is_ascii_uppercase()));
        // Only directly after the file name: a backtick or a comma ends it.
        if is_set && rest.starts_with(char::is_whitespace) {
            sets.push(word.to_owned());
        }
    }
    sets
}

#[test]
fn every_cited_equation_set_exists() {
    let files = tracked_texts();
    let refs = &files
        .iter()
        .find(|(p, _)| p == "docs/REFERENCES.md")
        .expect("docs/REFERENCES.md is tracked")
        .1;
    let mut cited = 0;
    let mut missing = Vec::new();
    for (path, text) in &files {
        for set in set_mentions(text) {
            cited += 1;
            let heading = if set == "Notation" {
                "### Notation".to_owned()
            } else {
                format!("### {set}. ")
            };
            if !refs.contains(&heading) {
                missing.push(format!("{path}: set {set}"));
            }
        }
    }
    assert!(cited > 20, "only {cited} equation-set citations found");
    assert!(
        missing.is_empty(),
        "sets cited but not in docs/REFERENCES.md:\n{}",
        missing.join("\n")
    );
}

#[test]
fn set_mentions_parses_the_forms_in_use() {
    assert_eq!(
        set_mentions(
            "(docs/REFERENCES.md TN): x; REFERENCES.md\nsection T. and `REFERENCES.md` sections"
        ),
        ["TN", "T"]
    );
    // Built from pieces so that the scan of this file does not see a set X.
    let unknown = concat!("REFERENCES", ".md Notation; REFERENCES", ".md X");
    assert_eq!(set_mentions(unknown), ["Notation", "X"]);
}
