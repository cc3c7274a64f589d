//! `capi-gen`: the generator of the C ABI's exports file (`capi/src/exports/`): the
//! `extern "C"` entry points of both precisions and the methods of the
//! `CPrecision` trait that call them, written from ONE generic body per
//! entry point.
//!
//! A generic body is a function of a C ABI module marked
//! `#[doc(alias = "dc_NAME")]`, generic over `T: CPrecision`:
//!
//! ```text
//! /// Docs of dc_NAME (become the header's comment of `dc_NAME`).
//! ///
//! /// # Safety
//! /// `out` is NULL or valid for writes.
//! // f32 twin: Optional first paragraph of the `_f32` twin's comment,
//! // f32 twin: replacing "Single-precision twin of `dc_NAME`.".
//! #[doc(alias = "dc_NAME")]
//! pub(crate) unsafe fn name<T: CPrecision>(x: T, out: *mut T) -> Status {
//! ```
//!
//! For each one the generator writes `dc_NAME` (with `T` = `f64`) and
//! `dc_NAME_f32` (`T` = `f32`), each calling the body; an associated type
//! `T::X` in the signature becomes the type `impl CPrecision for f64` (or
//! `f32`) gives it in `precision.rs`. The exports appear in the order of the
//! module declarations (a file's bodies before those of its submodules), the
//! order of the header. The names of the types in the signatures are
//! resolved through the `use` declarations (or the definitions) of the
//! body's file.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One generic body.
#[derive(Debug)]
struct Entry {
    /// Rust path of the body's module below the C ABI root (`calibration::linear`).
    module: Vec<String>,
    /// Name of the generic body.
    body: String,
    /// C name of the double-precision export.
    c_name: String,
    /// Doc comment lines (`///...`).
    doc: Vec<String>,
    /// First paragraph of the twin's doc comment (without `/// `), if given.
    twin_note: Vec<String>,
    /// Whether the body is an `unsafe fn`.
    is_unsafe: bool,
    /// Parameters: name and type (with `T`).
    params: Vec<(String, String)>,
    /// Return type.
    ret: String,
    /// Type names of the body's file: name -> absolute Rust path.
    scope: BTreeMap<String, String>,
}

/// Where the C ABI's sources are and how Rust code names their root.
#[derive(Clone, Debug)]
pub struct Layout {
    /// Directory holding the root module file and the family files.
    pub dir: PathBuf,
    /// File name of the root module in `dir` (`mod.rs` or `lib.rs`).
    pub root_file: String,
    /// Rust path of the root module (`crate::capi` or `crate`).
    pub root_path: String,
}

impl Layout {
    /// The layout of the workspace at `root`: the C ABI crate `capi/` when
    /// it exists, the kernel's module `src/capi` otherwise.
    pub fn of_workspace(root: &Path) -> Layout {
        let crate_dir = root.join("capi").join("src");
        if crate_dir.join("lib.rs").exists() {
            Layout {
                dir: crate_dir,
                root_file: "lib.rs".into(),
                root_path: "crate".into(),
            }
        } else {
            Layout {
                dir: root.join("src").join("capi"),
                root_file: "mod.rs".into(),
                root_path: "crate::capi".into(),
            }
        }
    }

    /// The directory of the generated files.
    pub fn exports_dir(&self) -> PathBuf {
        self.dir.join("exports")
    }
}

/// Reads a file or fails with its name.
fn read(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The modules declared (`mod x;`, `pub mod x;`, `pub(crate) mod x;`) at the
/// top level of `src`, in order.
fn declared_modules(src: &str) -> Vec<String> {
    src.lines()
        .filter_map(|l| {
            let l = l
                .strip_prefix("pub ")
                .or(l.strip_prefix("pub(crate) "))
                .unwrap_or(l);
            let name = l.strip_prefix("mod ")?.strip_suffix(';')?;
            Some(name.trim().to_string())
        })
        .collect()
}

/// Joins `use` statements and expands their braces: (name, full path) for
/// every imported name (`self` imports the module's own name, `as` renames).
fn imports(src: &str, module_path: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let mut stmt = String::new();
    let mut inside = false;
    for line in src.lines() {
        let t = line.trim();
        if !inside {
            let rest = t
                .strip_prefix("pub(crate) use ")
                .or_else(|| t.strip_prefix("pub(super) use "))
                .or_else(|| t.strip_prefix("pub use "))
                .or_else(|| t.strip_prefix("use "));
            match rest {
                Some(r) if !line.starts_with(' ') => {
                    stmt = r.to_string();
                    inside = true;
                }
                _ => continue,
            }
        } else {
            stmt.push(' ');
            stmt.push_str(t);
        }
        if stmt.ends_with(';') {
            inside = false;
            let s = stmt
                .trim_end_matches(';')
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ");
            let s = s
                .replace(" as ", "\u{1}")
                .replace(' ', "")
                .replace('\u{1}', " as ");
            expand(&s, "", module_path, &mut out);
        }
    }
    out
}

/// Expands one use tree `s` under `prefix` into `out`.
fn expand(s: &str, prefix: &str, module_path: &str, out: &mut BTreeMap<String, String>) {
    if let Some(open) = s.find('{') {
        let head = &s[..open];
        let body = &s[open + 1..s.len() - 1];
        let mut depth = 0;
        let mut start = 0;
        let bytes: Vec<char> = body.chars().collect();
        let mut parts = Vec::new();
        for (k, c) in bytes.iter().enumerate() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    parts.push(bytes[start..k].iter().collect::<String>());
                    start = k + 1;
                }
                _ => {}
            }
        }
        parts.push(bytes[start..].iter().collect::<String>());
        for p in parts.iter().filter(|p| !p.is_empty()) {
            expand(p, &format!("{prefix}{head}"), module_path, out);
        }
        return;
    }
    let full = format!("{prefix}{s}");
    let (path, alias) = match full.split_once(" as ") {
        Some((p, a)) => (p.to_string(), Some(a.to_string())),
        None => (full.clone(), None),
    };
    let path = path.trim_end_matches("::self").to_string();
    let name = alias.unwrap_or_else(|| path.rsplit("::").next().unwrap_or("").to_string());
    out.insert(name, absolute(&path, module_path));
}

/// `path` (possibly starting with `super::` or `self::`) made absolute from
/// the module `module_path`.
fn absolute(path: &str, module_path: &str) -> String {
    let mut base: Vec<&str> = module_path.split("::").collect();
    let mut rest = path;
    loop {
        if let Some(r) = rest.strip_prefix("super::") {
            base.pop();
            rest = r;
        } else if let Some(r) = rest.strip_prefix("self::") {
            rest = r;
        } else {
            break;
        }
    }
    if rest.starts_with("crate::") || rest.starts_with("core::") || rest.starts_with("std::") {
        rest.to_string()
    } else if rest
        .split("::")
        .next()
        .is_some_and(|c| c.chars().next().is_some_and(char::is_uppercase))
    {
        // A name defined in this module (`Self`-less local type).
        format!("{}::{rest}", base.join("::"))
    } else {
        // An extern crate or a child module.
        match rest.split("::").next() {
            Some("demcontact") => rest.to_string(),
            _ => format!("{}::{rest}", base.join("::")),
        }
    }
}

/// Types, constants and type aliases defined at the top level of `src`.
fn definitions(src: &str, module_path: &str, out: &mut BTreeMap<String, String>) {
    for line in src.lines() {
        for kw in [
            "pub struct ",
            "pub(crate) struct ",
            "pub type ",
            "pub(crate) type ",
            "pub enum ",
        ] {
            if let Some(r) = line.strip_prefix(kw) {
                let name: String = r
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                out.insert(name.clone(), format!("{module_path}::{name}"));
            }
        }
    }
}

/// Splits `s` at top-level commas.
fn split_top(s: &str) -> Vec<String> {
    let mut parts = Vec::new();
    let mut depth = 0i32;
    let mut cur = String::new();
    for c in s.chars() {
        match c {
            '<' | '(' | '[' => depth += 1,
            '>' | ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(cur.trim().to_string());
                cur.clear();
                continue;
            }
            _ => {}
        }
        cur.push(c);
    }
    if !cur.trim().is_empty() {
        parts.push(cur.trim().to_string());
    }
    parts
}

/// Parses the bodies of one file.
fn parse_file(
    src: &str,
    module: &[String],
    root_path: &str,
    entries: &mut Vec<Entry>,
) -> Result<(), String> {
    let module_path = if module.is_empty() {
        root_path.to_string()
    } else {
        format!("{root_path}::{}", module.join("::"))
    };
    let mut scope = imports(src, &module_path);
    definitions(src, &module_path, &mut scope);
    let lines: Vec<&str> = src.lines().collect();
    for (k, line) in lines.iter().enumerate() {
        let Some(rest) = line.trim().strip_prefix("#[doc(alias = \"") else {
            continue;
        };
        let c_name = rest.trim_end_matches("\")]").to_string();
        // Upwards: twin notes, other attributes, then the doc comment.
        let mut j = k;
        let mut twin_note = Vec::new();
        let mut doc = Vec::new();
        while j > 0 {
            j -= 1;
            let t = lines[j].trim();
            if let Some(n) = t.strip_prefix("// f32 twin: ") {
                twin_note.insert(0, n.to_string());
            } else if t.starts_with("///") {
                doc.insert(0, t.to_string());
            } else if t.starts_with("#[") || (t.starts_with("//") && doc.is_empty()) {
                continue;
            } else {
                break;
            }
        }
        // Downwards: the signature up to the body's brace.
        let mut sig = String::new();
        let mut m = k + 1;
        while m < lines.len() {
            let t = lines[m].trim();
            m += 1;
            if t.starts_with("#[") && sig.is_empty() {
                continue;
            }
            sig.push_str(t);
            sig.push(' ');
            if t.ends_with('{') {
                break;
            }
        }
        let sig = sig.trim().trim_end_matches('{').trim().to_string();
        let fn_at = sig
            .find("fn ")
            .ok_or(format!("{c_name}: no fn after the alias"))?;
        let is_unsafe = sig[..fn_at].contains("unsafe");
        let after = &sig[fn_at + 3..];
        let name_end = after
            .find(['<', '('])
            .ok_or(format!("{c_name}: bad signature"))?;
        let body = after[..name_end].trim().to_string();
        let open = after.find('(').unwrap();
        let mut depth = 0;
        let mut close = open;
        for (i, c) in after[open..].char_indices() {
            match c {
                '(' => depth += 1,
                ')' => {
                    depth -= 1;
                    if depth == 0 {
                        close = open + i;
                        break;
                    }
                }
                _ => {}
            }
        }
        let params = split_top(&after[open + 1..close])
            .into_iter()
            .map(|p| {
                let (n, t) = p
                    .split_once(':')
                    .ok_or(format!("{c_name}: parameter {p}"))?;
                Ok((n.trim().to_string(), t.trim().to_string()))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let ret = after[close + 1..]
            .trim()
            .strip_prefix("->")
            .ok_or(format!("{c_name}: no return type"))?
            .trim()
            .to_string();
        if ret.contains("where") {
            return Err(format!("{c_name}: a where clause is not supported"));
        }
        entries.push(Entry {
            module: module.to_vec(),
            body,
            c_name,
            doc,
            twin_note,
            is_unsafe,
            params,
            ret,
            scope: scope.clone(),
        });
    }
    Ok(())
}

/// Walks the module tree from `file` (module `module`).
fn walk(
    layout: &Layout,
    file: &Path,
    module: &[String],
    entries: &mut Vec<Entry>,
) -> Result<(), String> {
    let src = read(file)?;
    parse_file(&src, module, &layout.root_path, entries)?;
    let dir = if module.is_empty() || file.file_name().is_some_and(|n| n == "mod.rs") {
        file.parent().unwrap().to_path_buf()
    } else {
        file.with_extension("")
    };
    for m in declared_modules(&src) {
        if module.is_empty() && m == "exports" {
            continue;
        }
        let one = dir.join(format!("{m}.rs"));
        let sub = if one.exists() {
            one
        } else {
            dir.join(&m).join("mod.rs")
        };
        let mut path = module.to_vec();
        path.push(m);
        walk(layout, &sub, &path, entries)?;
    }
    Ok(())
}

/// The associated types of `impl CPrecision for {ty}` in `src`.
fn associated(src: &str, ty: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let head = format!("impl CPrecision for {ty} {{");
    let mut inside = false;
    for line in src.lines() {
        if line.trim() == head {
            inside = true;
        } else if inside && line.starts_with('}') {
            break;
        } else if inside {
            if let Some(r) = line.trim().strip_prefix("type ") {
                if let Some((n, t)) = r.trim_end_matches(';').split_once('=') {
                    out.insert(n.trim().to_string(), t.trim().to_string());
                }
            }
        }
    }
    out
}

/// Rewrites the identifiers of `ty`: `T::X` by `assoc(X)`, `T` by `t`.
fn substitute(ty: &str, t: &str, assoc: &dyn Fn(&str) -> String) -> String {
    let chars: Vec<char> = ty.chars().collect();
    let mut out = String::new();
    let mut k = 0;
    while k < chars.len() {
        let c = chars[k];
        if c.is_alphabetic() || c == '_' {
            let start = k;
            while k < chars.len() && (chars[k].is_alphanumeric() || chars[k] == '_') {
                k += 1;
            }
            let word: String = chars[start..k].iter().collect();
            let prev_colon = start >= 2 && chars[start - 1] == ':' && chars[start - 2] == ':';
            if word == "T" && !prev_colon {
                if chars.get(k) == Some(&':') && chars.get(k + 1) == Some(&':') {
                    let s = k + 2;
                    let mut e = s;
                    while e < chars.len() && (chars[e].is_alphanumeric() || chars[e] == '_') {
                        e += 1;
                    }
                    let name: String = chars[s..e].iter().collect();
                    out.push_str(&assoc(&name));
                    k = e;
                } else {
                    out.push_str(t);
                }
            } else {
                out.push_str(&word);
            }
        } else {
            out.push(c);
            k += 1;
        }
    }
    out
}

/// The identifiers starting with an upper-case letter in `ty`.
fn type_names(ty: &str) -> Vec<String> {
    ty.split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| w.chars().next().is_some_and(char::is_uppercase) || w.starts_with("dc_"))
        .map(str::to_string)
        .collect()
}

/// The generated files (name in the exports directory, text not yet
/// formatted by rustfmt) for the C ABI in `layout`: `mod.rs`, `methods.rs`
/// (the methods of `CPrecision`) and one file of exports per module holding
/// generic bodies.
pub fn generate(layout: &Layout) -> Result<Vec<(String, String)>, String> {
    let root = layout.dir.join(&layout.root_file);
    let mut entries = Vec::new();
    walk(layout, &root, &[], &mut entries)?;
    let precision_file = layout.dir.join("precision.rs");
    let precision_src = read(&precision_file)?;
    let precision_path = format!("{}::precision", layout.root_path);
    let mut precision_scope = imports(&precision_src, &precision_path);
    definitions(&precision_src, &precision_path, &mut precision_scope);
    let assoc = [
        ("f64", associated(&precision_src, "f64")),
        ("f32", associated(&precision_src, "f32")),
    ];
    let root_path = &layout.root_path;
    let banner = "// GENERATED by `DC_BLESS=1 cargo test -p capi-gen` (capi-gen/src/lib.rs)\n\
                  // from the generic bodies; do not edit.\n\n";
    let mut files = Vec::new();
    // The exports, one file per module holding bodies, in tree order.
    let mut modules: Vec<Vec<String>> = Vec::new();
    for e in &entries {
        if !modules.contains(&e.module) {
            modules.push(e.module.clone());
        }
    }
    for module in &modules {
        let mut o = String::from(banner);
        let _ = writeln!(
            o,
            "//! The `extern \"C\"` exports of the bodies in `{root_path}::{}`.\n",
            module.join("::")
        );
        let mut uses = BTreeMap::new();
        let mut items = String::new();
        for e in entries.iter().filter(|e| e.module == *module) {
            let body_path = format!("{root_path}::{}::{}", e.module.join("::"), e.body);
            for (t, map) in &assoc {
                let resolve = |name: &str| -> String {
                    map.get(name)
                        .cloned()
                        .unwrap_or_else(|| format!("MISSING_{name}"))
                };
                let sig_params: Vec<String> = e
                    .params
                    .iter()
                    .map(|(n, ty)| format!("{n}: {}", substitute(ty, t, &resolve)))
                    .collect();
                let ret = substitute(&e.ret, t, &resolve);
                for ty in sig_params
                    .iter()
                    .map(|p| p.split_once(':').unwrap().1)
                    .chain([ret.as_str()])
                {
                    for name in type_names(ty) {
                        if name == "Status" || name.starts_with("MISSING_") {
                            continue;
                        }
                        let path = e
                            .scope
                            .get(&name)
                            .or_else(|| precision_scope.get(&name))
                            .ok_or(format!("{}: type `{name}` not found", e.c_name))?;
                        uses.insert(name, path.clone());
                    }
                }
                let (name, doc) = if *t == "f64" {
                    (e.c_name.clone(), e.doc.clone())
                } else {
                    let mut d: Vec<String> = if e.twin_note.is_empty() {
                        vec![format!("/// Single-precision twin of `{}`.", e.c_name)]
                    } else {
                        e.twin_note.iter().map(|l| format!("/// {l}")).collect()
                    };
                    if let Some(s) = e.doc.iter().position(|l| l == "/// # Safety") {
                        d.push("///".into());
                        d.extend(e.doc[s..].iter().cloned());
                    }
                    (format!("{}_f32", e.c_name), d)
                };
                for l in &doc {
                    let _ = writeln!(items, "{l}");
                }
                let unsafety = if e.is_unsafe { "unsafe " } else { "" };
                let args: Vec<&str> = e.params.iter().map(|(n, _)| n.as_str()).collect();
                let _ = writeln!(items, "#[unsafe(no_mangle)]");
                let _ = writeln!(
                    items,
                    "pub {unsafety}extern \"C\" fn {name}({}) -> {ret} {{",
                    sig_params.join(", ")
                );
                let call = format!("{body_path}::<{t}>({})", args.join(", "));
                if e.is_unsafe {
                    let _ = writeln!(
                        items,
                        "// SAFETY: the # Safety section of this function is the body's, \
                         so the caller gives the body the guarantees it needs."
                    );
                    let _ = writeln!(items, "unsafe {{ {call} }}");
                } else {
                    let _ = writeln!(items, "{call}");
                }
                let _ = writeln!(items, "}}\n");
            }
        }
        for (name, path) in &uses {
            if path.rsplit("::").next() == Some(name.as_str()) {
                let _ = writeln!(o, "use {path};");
            } else {
                let _ = writeln!(o, "use {path} as {name};");
            }
        }
        let _ = writeln!(o, "use {root_path}::Status;\n");
        o.push_str(&items);
        files.push((format!("{}.rs", module.join("_")), o));
    }
    // mod.rs: the files in order, then one re-export module per family.
    let mut m = String::from(banner);
    m.push_str(
        "//! The `extern \"C\"` entry points of `include/demcontact.h` in both\n\
         //! precisions, each calling its one generic body (the function marked\n\
         //! `#[doc(alias = \"dc_...\")]` in the family modules), and the methods of\n\
         //! `CPrecision` that call them ([`methods`]). The files are in the order of\n\
         //! the families, which is the order of the header.\n\n",
    );
    // A family whose bodies are all in its own file is one module of
    // exports; one split into files gets a module per file and a family
    // module re-exporting them.
    let single = |m: &Vec<String>| m.len() == 1;
    for module in &modules {
        // Each declaration after a blank line, so that rustfmt keeps the order.
        let _ = writeln!(m, "\n/// Exports of `{root_path}::{}`.", module.join("::"));
        if single(module) {
            let _ = writeln!(m, "pub mod {};", module[0]);
        } else {
            if modules.iter().any(|x| single(x) && x[0] == module[0]) {
                return Err(format!(
                    "family `{}` has bodies in its own file and in submodules: move them",
                    module[0]
                ));
            }
            let _ = writeln!(m, "mod {};", module.join("_"));
        }
    }
    m.push_str("\nmod methods;\npub(crate) use methods::entry_points;\n");
    for module in &modules {
        let _ = writeln!(m, "pub(crate) mod methods_{};", module.join("_"));
    }
    m.push('\n');
    let mut families: Vec<&str> = Vec::new();
    for module in modules.iter().filter(|x| !single(x)) {
        if !families.contains(&module[0].as_str()) {
            families.push(&module[0]);
        }
    }
    for fam in &families {
        let _ = writeln!(m, "/// The exports of `{root_path}::{fam}`.");
        let _ = writeln!(m, "pub mod {fam} {{");
        for module in modules.iter().filter(|x| x[0] == *fam) {
            let _ = writeln!(m, "pub use super::{}::*;", module.join("_"));
        }
        m.push_str("}\n");
    }
    files.insert(0, ("mod.rs".to_string(), m));
    // The methods of `CPrecision` (types by their full paths: the macro
    // expands in `precision.rs`).
    let this = |name: &str| format!("Self::{name}");
    let qualify = |ty: &str, e: &Entry| -> String {
        let mut out = String::new();
        let mut word = String::new();
        let flush = |word: &mut String, out: &mut String| {
            let prev_path = out.ends_with("::");
            match e.scope.get(word.as_str()) {
                Some(p) if !prev_path && word != "Self" => out.push_str(p),
                _ if word == "Status" && !prev_path => {
                    out.push_str(&format!("{root_path}::Status"))
                }
                _ => out.push_str(word),
            }
            word.clear();
        };
        for c in ty.chars() {
            if c.is_alphanumeric() || c == '_' {
                word.push(c);
            } else {
                flush(&mut word, &mut out);
                out.push(c);
            }
        }
        flush(&mut word, &mut out);
        out
    };
    // One file of methods per family (a file per family keeps each short),
    // and `methods.rs` with the macro expanding all of them.
    let mut all = String::from(banner);
    all.push_str("//! The methods of `CPrecision`, one per entry point.\n\n");
    let _ = writeln!(
        all,
        "/// The methods of `CPrecision`: `declare` in the trait, `f64` and `f32`\n\
         /// in its implementations (one macro per family).\n\
         macro_rules! entry_points {{\n($arm:tt) => {{"
    );
    for module in &modules {
        let fam = module.join("_");
        let fam_path = module.join("::");
        let _ = writeln!(
            all,
            "{root_path}::exports::methods_{fam}::entry_points_{fam}!($arm);"
        );
        let mut o = String::from(banner);
        let _ = writeln!(
            o,
            "//! The methods of `CPrecision` for `{root_path}::{fam_path}`.\n"
        );
        let _ = writeln!(
            o,
            "/// The methods of `CPrecision` for `{root_path}::{fam_path}`."
        );
        let _ = writeln!(o, "macro_rules! entry_points_{fam} {{");
        for (arm, t) in [("declare", ""), ("f64", "f64"), ("f32", "f32")] {
            let _ = writeln!(o, "({arm}) => {{");
            for e in entries.iter().filter(|e| e.module == *module) {
                let params: Vec<String> = e
                    .params
                    .iter()
                    .map(|(n, ty)| format!("{n}: {}", qualify(&substitute(ty, "Self", &this), e)))
                    .collect();
                let ret = qualify(&substitute(&e.ret, "Self", &this), e);
                let unsafety = if e.is_unsafe { "unsafe " } else { "" };
                let head = format!("{unsafety}fn {}({}) -> {ret}", e.c_name, params.join(", "));
                if arm == "declare" {
                    let _ = writeln!(
                        o,
                        "/// Calls `{0}` (`Self` = `f64`) or `{0}_f32` (`Self` = `f32`).",
                        e.c_name
                    );
                    if let Some(s) = e.doc.iter().position(|l| l == "/// # Safety") {
                        let _ = writeln!(o, "///");
                        for l in &e.doc[s..] {
                            let _ = writeln!(o, "{l}");
                        }
                    }
                    if e.params.len() > 7 {
                        let _ = writeln!(o, "#[allow(clippy::too_many_arguments)]");
                    }
                    let _ = writeln!(o, "{head};");
                } else {
                    let suffix = if t == "f32" { "_f32" } else { "" };
                    let args: Vec<&str> = e.params.iter().map(|(n, _)| n.as_str()).collect();
                    let call = format!(
                        "{root_path}::exports::{}::{}{suffix}({})",
                        e.module[0],
                        e.c_name,
                        args.join(", ")
                    );
                    if e.params.len() > 7 {
                        let _ = writeln!(o, "#[allow(clippy::too_many_arguments)]");
                    }
                    let _ = writeln!(o, "#[inline]\n{head} {{");
                    if e.is_unsafe {
                        let _ = writeln!(
                            o,
                            "// SAFETY: the # Safety section of this method is the export's."
                        );
                        let _ = writeln!(o, "unsafe {{ {call} }}");
                    } else {
                        let _ = writeln!(o, "{call}");
                    }
                    let _ = writeln!(o, "}}");
                }
            }
            o.push_str("};\n");
        }
        let _ = writeln!(o, "}}\npub(crate) use entry_points_{fam};");
        files.push((format!("methods_{fam}.rs"), o));
    }
    all.push_str("};\n}\npub(crate) use entry_points;\n");
    files.push(("methods.rs".to_string(), all));
    for (name, text) in &files {
        if text.contains("MISSING_") {
            return Err(format!(
                "{name}: an associated type is missing in the impls of CPrecision:\n{}",
                text.lines()
                    .filter(|l| l.contains("MISSING_"))
                    .collect::<Vec<_>>()
                    .join("\n")
            ));
        }
    }
    Ok(files)
}

/// [`generate`], each file formatted by `rustfmt` (edition 2021) as
/// `cargo fmt` would.
pub fn generate_formatted(layout: &Layout) -> Result<Vec<(String, String)>, String> {
    generate(layout)?
        .into_iter()
        .map(|(name, text)| Ok((name, rustfmt(&text)?)))
        .collect()
}

/// `text` formatted by `rustfmt`.
fn rustfmt(text: &str) -> Result<String, String> {
    use std::io::Write as _;
    use std::process::{Command, Stdio};
    let mut child = Command::new("rustfmt")
        .args(["--edition", "2021", "--emit", "stdout"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("rustfmt: {e}"))?;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(text.as_bytes())
        .map_err(|e| format!("rustfmt stdin: {e}"))?;
    let out = child
        .wait_with_output()
        .map_err(|e| format!("rustfmt: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "rustfmt failed on a generated file:\n{}\n{text}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    String::from_utf8(out.stdout).map_err(|e| format!("rustfmt output: {e}"))
}
