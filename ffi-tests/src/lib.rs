//! Support crate of the C/C++/Fortran test harness; the tests are in
//! `tests/`. It holds what the header tests share: the C89 fix applied to
//! cbindgen's output, the scans of the header for unprefixed names and for
//! Rust documentation syntax, and the generator of the Fortran 2003 module
//! `fortran/demcontact.f90` from the generated header ([`fortran`]).

use std::collections::BTreeSet;

pub mod fortran;

/// Drops the comma cbindgen writes after the last enumerator of every enum:
/// C89 and C++98 (pedantic) reject it.
///
/// An enum body starts at a line `typedef enum NAME {` or `enum NAME {` and
/// ends at the next line starting with `}`; comment lines (starting with
/// `/*`, `*`) are not enumerators.
pub fn c89_enums(header: &str) -> String {
    let mut lines: Vec<String> = header.lines().map(str::to_string).collect();
    let mut last: Option<usize> = None;
    let mut inside = false;
    for k in 0..lines.len() {
        let t = lines[k].trim();
        if !inside {
            inside = (t.starts_with("typedef enum ") || t.starts_with("enum ")) && t.ends_with('{');
            last = None;
            continue;
        }
        if t.starts_with('}') {
            if let Some(l) = last {
                let line = &mut lines[l];
                line.truncate(line.trim_end().len() - 1);
            }
            inside = false;
        } else if !(t.starts_with("/*") || t.starts_with('*')) && t.ends_with(',') {
            last = Some(k);
        }
    }
    let mut out = lines.join("\n");
    if header.ends_with('\n') {
        out.push('\n');
    }
    out
}

/// The header's text as a C compiler reads it, without its comments (each
/// replaced by a space), its preprocessor lines and its `#ifdef __cplusplus`
/// blocks (which hold no `#if` of their own).
pub fn code_only(header: &str) -> String {
    let mut out = String::new();
    let mut rest = header;
    while let Some(start) = rest.find("/*") {
        out.push_str(&rest[..start]);
        out.push(' ');
        let end = rest[start + 2..].find("*/").expect("unterminated comment") + start + 4;
        rest = &rest[end..];
    }
    out.push_str(rest);
    let mut cplusplus = false;
    let mut code = Vec::new();
    for line in out.lines() {
        let t = line.trim();
        if t.starts_with("#ifdef __cplusplus") {
            cplusplus = true;
        } else if cplusplus && t.starts_with("#endif") {
            cplusplus = false;
        } else if !cplusplus && !t.starts_with('#') {
            code.push(line);
        }
    }
    code.join("\n")
}

fn tokens(code: &str) -> Vec<String> {
    let mut toks = Vec::new();
    let mut chars = code.chars().peekable();
    while let Some(&c) = chars.peek() {
        if c.is_alphanumeric() || c == '_' {
            let mut word = String::new();
            while let Some(&d) = chars.peek() {
                if d.is_alphanumeric() || d == '_' {
                    word.push(d);
                    chars.next();
                } else {
                    break;
                }
            }
            toks.push(word);
        } else if c == '"' {
            chars.next();
            for d in chars.by_ref() {
                if d == '"' {
                    break;
                }
            }
            toks.push("\"\"".into());
        } else {
            chars.next();
            if !c.is_whitespace() {
                toks.push(c.to_string());
            }
        }
    }
    toks
}

/// The names a header declares at file scope, outside its macros: struct,
/// union and enum tags, typedef names, enumerators and functions (not
/// struct members or parameter names, which have their own scopes).
pub fn file_scope_names(header: &str) -> BTreeSet<String> {
    let toks = tokens(&code_only(header));
    let ident = |t: &str| t.starts_with(|c: char| c.is_alphabetic() || c == '_');
    let mut names = BTreeSet::new();
    let (mut braces, mut parens) = (0usize, 0usize);
    // Brace depth of the enum body being read, and whether the next
    // identifier is an enumerator.
    let mut enum_depth: Option<usize> = None;
    let mut want_enumerator = false;
    let mut pending_enum = false;
    for (k, t) in toks.iter().enumerate() {
        let next = toks.get(k + 1).map(String::as_str).unwrap_or("");
        match t.as_str() {
            "{" => {
                braces += 1;
                if pending_enum {
                    enum_depth = Some(braces);
                    want_enumerator = true;
                    pending_enum = false;
                }
            }
            "}" => {
                if enum_depth == Some(braces) {
                    enum_depth = None;
                }
                braces -= 1;
            }
            "(" => parens += 1,
            ")" => parens -= 1,
            "," if enum_depth == Some(braces) => want_enumerator = true,
            "struct" | "union" | "enum" => {
                if ident(next) {
                    names.insert(next.to_string());
                }
                if t == "enum" {
                    pending_enum = true;
                }
            }
            _ if ident(t) => {
                if want_enumerator && enum_depth == Some(braces) {
                    names.insert(t.clone());
                    want_enumerator = false;
                } else if braces == 0 && parens == 0 && (next == ";" || next == "(") {
                    // A typedef name, a global, or a function.
                    names.insert(t.clone());
                }
            }
            _ => {}
        }
        if t == ";" {
            pending_enum = false;
        }
    }
    names
}

/// Every place in the header's comments that carries Rust documentation
/// syntax a C reader cannot follow: intra-doc links (`` [`Foo`] ``,
/// `[Foo]`, `[Foo::bar]`), Markdown links (`[text](url)`) and Rust paths
/// (`crate::`, `self::`, `super::`). One line of report per finding.
pub fn rust_doc_syntax(header: &str) -> Vec<String> {
    let mut found = Vec::new();
    let mut rest = header;
    while let Some(start) = rest.find("/*") {
        let end = rest[start..]
            .find("*/")
            .map_or(rest.len(), |e| start + e + 2);
        let comment = &rest[start..end];
        for line in comment.lines() {
            let mut why = Vec::new();
            if line.contains("[`") && line.contains("`]") {
                why.push("intra-doc link [`...`]");
            }
            if line.contains("](") {
                why.push("Markdown link [..](..)");
            }
            for p in ["crate::", "self::", "super::"] {
                if line.contains(p) {
                    why.push("Rust path");
                }
            }
            if bare_link(line) {
                why.push("intra-doc link [Name]");
            }
            if !why.is_empty() {
                found.push(format!("{}: {}", why.join(", "), line.trim()));
            }
        }
        rest = &rest[end..];
    }
    found
}

/// `[Name]` or `[path::Name]` not glued to a preceding word (so `a[k]`
/// and `opaque[DC_WORDS]` are not links).
fn bare_link(line: &str) -> bool {
    let b = line.as_bytes();
    for (k, &c) in b.iter().enumerate() {
        if c != b'[' {
            continue;
        }
        if k > 0 && (b[k - 1].is_ascii_alphanumeric() || matches!(b[k - 1], b'_' | b']' | b'`')) {
            continue;
        }
        let Some(len) = line[k + 1..].find(']') else {
            continue;
        };
        let inner = &line[k + 1..k + 1 + len];
        let path = inner.starts_with(|c: char| c.is_ascii_alphabetic())
            && inner
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == ':');
        // `[x]` alone is an index or a one-letter set, not a link.
        if path && inner.len() > 1 {
            return true;
        }
    }
    false
}
