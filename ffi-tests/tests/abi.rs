//! The layout of every public struct of `include/demcontact.h` (size,
//! alignment, and offset and size of each field, f64 and f32 variants) is
//! the committed baseline `abi/baseline.txt`, measured by a C program that
//! includes the header and compiled by the C compiler users have.
//!
//! A layout change breaks every program compiled against the old header, so
//! it must be deliberate: a version bump (docs/ABI.md: the minor version
//! while the major is 0, the major version from 1.0 on), a CHANGELOG.md
//! entry, and a new baseline. The test fails on any difference from the
//! baseline and says which of those steps is missing. To record the new
//! layout:
//!
//! `DC_BLESS=1 cargo test -p ffi-tests --test abi`
//!
//! then commit `abi/baseline.txt` (its diff is the ABI change to review).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A struct of the header: its C name and field names, in order.
#[derive(Debug, PartialEq)]
struct Struct {
    name: String,
    fields: Vec<String>,
}

/// Removes `/* ... */` and `// ...` comments.
fn strip_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix("/*") {
            let end = after.find("*/").expect("unterminated comment");
            rest = &after[end + 2..];
        } else if rest.starts_with("//") {
            rest = rest.find('\n').map_or("", |e| &rest[e..]);
        } else {
            let c = rest.chars().next().unwrap();
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

/// Every `typedef struct NAME { ... } NAME;` of the header, with its fields.
fn structs(header: &str) -> Vec<Struct> {
    let text = strip_comments(header);
    let mut found = Vec::new();
    let mut rest = text.as_str();
    while let Some(at) = rest.find("typedef struct ") {
        rest = &rest[at + "typedef struct ".len()..];
        let open = rest.find('{').expect("struct body");
        let name = rest[..open].trim().to_string();
        let close = rest.find('}').expect("end of struct body");
        let body = &rest[open + 1..close];
        let fields = body
            .split(';')
            .map(str::trim)
            .filter(|d| !d.is_empty())
            .map(|decl| {
                // The field name: the last identifier before any `[N]`.
                let decl = decl.split('[').next().unwrap();
                let name = decl
                    .rsplit(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                    .find(|s| !s.is_empty())
                    .expect("field name");
                name.to_string()
            })
            .collect();
        found.push(Struct { name, fields });
        rest = &rest[close..];
    }
    found
}

/// The C program that prints the layout of `structs`.
fn layout_program(structs: &[Struct]) -> String {
    let mut c = String::from(
        "#include <stddef.h>\n#include <stdio.h>\n#include \"demcontact.h\"\n\n\
         /* Alignment in C99: the offset of a member after a char. */\n\
         #define DC_ALIGNOF(T) offsetof(struct { char c; T t; }, t)\n\
         #define DC_FIELD(S, F) printf(\"  %s offset %u size %u\\n\", #F, \
         (unsigned)offsetof(S, F), (unsigned)sizeof(((S *)0)->F))\n\n\
         int main(void) {\n\
         \x20   printf(\"data model: pointer %u, size_t %u, enum dc_status %u\\n\",\n\
         \x20          (unsigned)sizeof(void *), (unsigned)sizeof(size_t),\n\
         \x20          (unsigned)sizeof(enum dc_status));\n",
    );
    for s in structs {
        writeln!(
            c,
            "    printf(\"struct {0} size %u align %u\\n\", (unsigned)sizeof({0}), \
             (unsigned)DC_ALIGNOF({0}));",
            s.name
        )
        .unwrap();
        for f in &s.fields {
            writeln!(c, "    DC_FIELD({}, {f});", s.name).unwrap();
        }
    }
    c.push_str("    return 0;\n}\n");
    c
}

/// Compiles and runs the layout program; its output.
fn measure(dir: &Path, program: &str) -> String {
    let src = dir.join("abi_layout.c");
    let exe = dir.join("abi_layout");
    std::fs::write(&src, program).unwrap();
    let cc = std::env::var_os("CC").unwrap_or_else(|| "cc".into());
    let out = Command::new(&cc)
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-I"])
        .arg(root().join("include"))
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .output()
        .unwrap_or_else(|e| panic!("the C compiler {cc:?} is needed for the ABI check: {e}"));
    assert!(
        out.status.success(),
        "compiling the layout program failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(&exe).output().expect("run the layout program");
    assert!(run.status.success(), "the layout program failed");
    String::from_utf8(run.stdout).unwrap()
}

const HEADER: &str = "# ABI baseline of include/demcontact.h: size and alignment of every public\n\
# struct, offset and size of each of its fields (bytes), as the C compiler\n\
# lays them out. Checked by ffi-tests/tests/abi.rs; after a deliberate change\n\
# (policy: docs/ABI.md) regenerate with\n\
#   DC_BLESS=1 cargo test -p ffi-tests --test abi\n";

/// `major.minor.patch` as numbers.
fn parse_version(v: &str) -> [u64; 3] {
    let parts: Vec<u64> = v
        .split('.')
        .map(|p| p.parse().expect("numeric version"))
        .collect();
    parts.try_into().expect("major.minor.patch")
}

/// The smallest version after `released` allowed to change the layout.
fn next_breaking(released: [u64; 3]) -> [u64; 3] {
    match released {
        [0, minor, _] => [0, minor + 1, 0],
        [major, _, _] => [major + 1, 0, 0],
    }
}

/// The baseline's version and layout lines.
fn split_baseline(text: &str) -> (String, String) {
    let mut version = String::new();
    let mut layout = String::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        match line.strip_prefix("version ") {
            Some(v) => version = v.trim().to_string(),
            None => {
                layout.push_str(line);
                layout.push('\n');
            }
        }
    }
    (version, layout)
}

/// The first line where `a` and `b` differ, shown from both, with the
/// struct it belongs to.
fn first_difference(a: &str, b: &str) -> String {
    let (mut la, mut lb) = (a.lines(), b.lines());
    let mut within = "";
    loop {
        match (la.next(), lb.next()) {
            (Some(x), Some(y)) if x == y => {
                if x.starts_with("struct ") {
                    within = x;
                }
            }
            (x, y) => {
                return format!(
                    "  in:       {}\n  baseline: {}\n  header:   {}",
                    if within.is_empty() { "(top)" } else { within },
                    x.unwrap_or("(end)"),
                    y.unwrap_or("(end)")
                )
            }
        }
    }
}

#[test]
fn struct_layout_matches_the_baseline() {
    let root = root();
    let header = std::fs::read_to_string(root.join("include/demcontact.h")).unwrap();
    let structs = structs(&header);
    assert!(
        structs.len() >= 40 && structs.iter().any(|s| s.name == "dc_forces_f32"),
        "the header parser found only {} structs",
        structs.len()
    );
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("abi");
    std::fs::create_dir_all(&dir).unwrap();
    let layout = measure(&dir, &layout_program(&structs));
    let version = env!("CARGO_PKG_VERSION");
    let path = root.join("abi").join("baseline.txt");
    if std::env::var_os("DC_BLESS").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, format!("{HEADER}version {version}\n{layout}")).unwrap();
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    let (base_version, base_layout) = split_baseline(&committed);
    assert!(
        !base_version.is_empty(),
        "abi/baseline.txt is missing or has no version line: create it with \
         `DC_BLESS=1 cargo test -p ffi-tests --test abi`"
    );
    if layout == base_layout {
        return;
    }
    let diff = first_difference(&base_layout, &layout);
    let needed = next_breaking(parse_version(&base_version));
    let now = parse_version(version);
    if now < needed {
        panic!(
            "the layout of a public struct changed but the version is {version} and the \
             baseline was recorded at {base_version}: a layout change needs version \
             {}.{}.{} or later once {base_version} is released (docs/ABI.md). First \
             difference:\n{diff}\nBump the workspace version (Cargo.toml, DC_VERSION_* in \
             capi/src/lib.rs), add a CHANGELOG.md entry, then record the layout with \
             `DC_BLESS=1 cargo test -p ffi-tests --test abi`. If {base_version} is not \
             released yet, record the layout without a bump and list the change under \
             {base_version} in CHANGELOG.md.",
            needed[0], needed[1], needed[2]
        );
    }
    panic!(
        "the layout of a public struct changed (version {version}, baseline at \
         {base_version}). First difference:\n{diff}\nRecord it with \
         `DC_BLESS=1 cargo test -p ffi-tests --test abi` and list it in CHANGELOG.md."
    );
}

/// The parser sees fields behind comments and arrays, and the comparison
/// flags a moved field: a check that could not fail would be worthless.
#[test]
fn parser_and_comparison_catch_a_change() {
    let header = "/** doc */\ntypedef struct dc_a {\n  /** x; not a field */\n  double x;\n  \
                  uint64_t words[DC_N]; // trailing\n  const struct dc_b *p;\n} dc_a;\n";
    assert_eq!(
        structs(header),
        [Struct {
            name: "dc_a".into(),
            fields: vec!["x".into(), "words".into(), "p".into()],
        }]
    );
    let base = "struct dc_a size 16 align 8\n  x offset 0 size 8\n";
    let moved = "struct dc_a size 16 align 8\n  x offset 8 size 8\n";
    let diff = first_difference(base, moved);
    assert!(diff.contains("header:     x offset 8") && diff.contains("in:       struct dc_a"));
    assert_eq!(next_breaking([0, 2, 0]), [0, 3, 0]);
    assert_eq!(next_breaking([1, 4, 2]), [2, 0, 0]);
    assert!(parse_version("0.2.1") < next_breaking([0, 2, 0]));
}
