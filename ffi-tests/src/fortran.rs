//! Generator of the Fortran 2003 module `fortran/demcontact.f90` from the
//! generated C header `include/demcontact.h`.
//!
//! The header is cbindgen output with the settings of `cbindgen.toml`, so
//! its shape is regular: `#define NAME VALUE` constants, `typedef enum` and
//! `typedef struct` definitions with one member per line, and one
//! declaration per function on a single line (`[fn] args = "horizontal"`),
//! each item preceded by its `/** ... */` comment. [`module`] reads exactly
//! that shape and refuses anything else (a new construct in the header must
//! be taught to the generator rather than silently dropped).
//!
//! Mapping (ISO C binding of Fortran 2003, `iso_c_binding`):
//!
//! - every `#define` constant and enumerator is a `parameter` of kind
//!   `c_int` (or `c_int64_t` beyond its range, `c_double` for a real);
//! - every struct is a `bind(C)` derived type of the same name and members;
//!   `uint32_t`/`uint64_t` map to `integer(c_int32_t)`/`integer(c_int64_t)`
//!   (Fortran has no unsigned integers: same bits, values above `huge()`
//!   read as negative), `size_t` to `integer(c_size_t)`, pointer members to
//!   `type(c_ptr)` (set them with `c_loc` of a `target` array), fixed
//!   arrays to arrays of the same extent;
//! - every function is an interface `bind(C, name="...")`: scalars by
//!   `value`; a pointer parameter is an assumed-size array `(*)` when its
//!   own `size_t` count follows it (`x, x_len`, `x, n_x`, `faces, capacity`:
//!   any name but `n`) or when it follows the `size_t n` count of a batch
//!   and is not a `size_t *` output, otherwise a scalar passed by
//!   reference (`intent(in)` when `const`); `enum dc_status` results are
//!   `integer(c_int)`, `const char *` results `type(c_ptr)`.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write;

/// A C type as it appears in the header: base name (`double`,
/// `struct dc_vec3`, `enum dc_status`...), `const` and pointer depth.
#[derive(Debug, Clone)]
struct CType {
    base: String,
    is_const: bool,
    pointers: usize,
}

#[derive(Debug)]
struct Member {
    ty: CType,
    name: String,
    dim: Option<String>,
    doc: Vec<String>,
}

#[derive(Debug)]
enum Item {
    Const {
        name: String,
        value: String,
        doc: Vec<String>,
    },
    Enum {
        name: String,
        variants: Vec<(String, String, Vec<String>)>,
        doc: Vec<String>,
    },
    Struct {
        name: String,
        members: Vec<Member>,
        doc: Vec<String>,
    },
    Func {
        ret: CType,
        name: String,
        params: Vec<(CType, String)>,
        doc: Vec<String>,
    },
}

/// The Fortran 2003 module for `header` (the text of the generated
/// `include/demcontact.h`), or what in the header it cannot map.
pub fn module(header: &str) -> Result<String, String> {
    let items = parse(header)?;
    check_names(&items)?;
    let mut kinds = BTreeSet::new();
    let mut body = String::new();

    // Constants and enumerators.
    for item in &items {
        match item {
            Item::Const { name, value, doc } => {
                comment(&mut body, "  ", doc);
                let (kind, literal) = constant(value)?;
                kinds.insert(kind);
                writeln!(
                    body,
                    "  {kind_decl}, parameter, public :: {name} = {literal}",
                    kind_decl = decl_of_kind(kind)
                )
                .unwrap();
            }
            Item::Enum {
                name,
                variants,
                doc,
            } => {
                writeln!(
                    body,
                    "  ! enum {name} (an integer(c_int) in the interfaces):"
                )
                .unwrap();
                comment(&mut body, "  ", doc);
                kinds.insert("c_int");
                for (v, value, vdoc) in variants {
                    comment(&mut body, "  ", vdoc);
                    let (kind, literal) = constant(value)?;
                    if kind != "c_int" {
                        return Err(format!("enumerator {v} = {value} is not a C int"));
                    }
                    writeln!(
                        body,
                        "  integer(c_int), parameter, public :: {v} = {literal}"
                    )
                    .unwrap();
                }
            }
            _ => {}
        }
    }
    body.push('\n');

    // Derived types.
    for item in &items {
        if let Item::Struct { name, members, doc } = item {
            comment(&mut body, "  ", doc);
            writeln!(body, "  type, bind(C), public :: {name}").unwrap();
            for m in members {
                comment(&mut body, "    ", &m.doc);
                let ty = member_type(&m.ty, &mut kinds)?;
                let dim = match &m.dim {
                    Some(d) => format!("({d})"),
                    None => String::new(),
                };
                writeln!(body, "    {ty} :: {}{dim}", m.name).unwrap();
            }
            writeln!(body, "  end type {name}").unwrap();
            body.push('\n');
        }
    }

    // Interfaces.
    let funcs: Vec<&Item> = items
        .iter()
        .filter(|i| matches!(i, Item::Func { .. }))
        .collect();
    for f in &funcs {
        if let Item::Func { name, .. } = f {
            writeln!(body, "  public :: {name}").unwrap();
        }
    }
    body.push('\n');
    body.push_str("  interface\n");
    for (k, f) in funcs.iter().enumerate() {
        let Item::Func {
            ret,
            name,
            params,
            doc,
        } = f
        else {
            unreachable!()
        };
        if k > 0 {
            body.push('\n');
        }
        comment(&mut body, "    ", doc);
        let result = result_type(ret, &mut kinds)?;
        let unit = if result.is_some() {
            "function"
        } else {
            "subroutine"
        };
        let names: Vec<String> = params.iter().map(|(_, n)| n.clone()).collect();
        let mut head = vec![format!("{unit} {name}(")];
        for (k, n) in names.iter().enumerate() {
            let sep = if k + 1 < names.len() { "," } else { "" };
            head.push(format!("{n}{sep}"));
        }
        let last = head.pop().unwrap();
        head.push(format!("{last})"));
        head.push(format!("bind(C, name=\"{name}\")"));
        wrap(&mut body, "    ", &head);
        body.push_str("      import\n      implicit none\n");
        let count_n = params
            .iter()
            .position(|(t, n)| n == "n" && t.pointers == 0 && t.base == "size_t");
        for (k, (ty, pname)) in params.iter().enumerate() {
            let next_is_count = params
                .get(k + 1)
                .is_some_and(|(t, n)| t.pointers == 0 && t.base == "size_t" && n != "n");
            let batch = count_n.is_some_and(|n| k > n) && ty.base != "size_t";
            let decl = param_decl(ty, next_is_count || batch, &mut kinds)?;
            writeln!(body, "      {decl} :: {pname}").unwrap();
        }
        if let Some(r) = result {
            writeln!(body, "      {r} :: {name}").unwrap();
        }
        writeln!(body, "    end {unit} {name}").unwrap();
    }
    body.push_str("  end interface\n");

    let mut out = String::new();
    out.push_str(PREAMBLE);
    out.push_str("module demcontact\n");
    let kinds: Vec<&str> = kinds.into_iter().collect();
    let mut uses = vec!["use, intrinsic :: iso_c_binding, only:".to_string()];
    for (k, kind) in kinds.iter().enumerate() {
        let sep = if k + 1 < kinds.len() { "," } else { "" };
        uses.push(format!("{kind}{sep}"));
    }
    wrap(&mut out, "  ", &uses);
    out.push_str("  implicit none\n  private\n\n");
    out.push_str(&body);
    out.push_str("end module demcontact\n");
    Ok(out)
}

const PREAMBLE: &str = "\
! demcontact: Fortran 2003 interface (iso_c_binding) to the C ABI of the
! contact-law kernel, include/demcontact.h.
!
! Generated from include/demcontact.h by ffi-tests/src/fortran.rs; do not
! edit. Regenerate: DC_BLESS=1 cargo test -p ffi-tests --test header
!
! Same names as the C header. Constants and enumerators are parameters;
! structs are bind(C) derived types; functions are bind(C) interfaces
! (status results are integer(c_int), compare with DC_STATUS_OK).
! C uint32_t/uint64_t members and arguments are integer(c_int32_t) /
! integer(c_int64_t) (same bits; Fortran has no unsigned integers).
! Pointer members are type(c_ptr): point them with c_loc at target arrays.
! Pointer arguments are assumed-size arrays (*) where C takes a count with
! them, otherwise scalars passed by reference; where C accepts NULL for an
! output, pass a variable (a reference is never NULL). Units, domains,
! status codes and sources: the comments below and docs/C_API.md.
!
! Link with the C library: gfortran host.f90 demcontact.f90 -ldemcontact
! (the static library also needs -lpthread -ldl -lm).

";

fn decl_of_kind(kind: &str) -> String {
    match kind {
        "c_double" | "c_float" => format!("real({kind})"),
        _ => format!("integer({kind})"),
    }
}

/// Kind and Fortran literal of a constant's C value.
fn constant(value: &str) -> Result<(&'static str, String), String> {
    if let Ok(v) = value.parse::<i64>() {
        return Ok(if i32::try_from(v).is_ok() {
            ("c_int", v.to_string())
        } else {
            ("c_int64_t", format!("{v}_c_int64_t"))
        });
    }
    let real = value
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+'));
    if real && value.parse::<f64>().is_ok_and(f64::is_finite) {
        return Ok(("c_double", format!("{value}_c_double")));
    }
    Err(format!("constant value {value:?} is not a plain literal"))
}

/// Fortran type of a non-pointer C base type.
fn scalar(base: &str, kinds: &mut BTreeSet<&'static str>) -> Result<String, String> {
    let kind: &'static str = match base {
        "double" => "c_double",
        "float" => "c_float",
        "int" | "enum dc_status" => "c_int",
        "int8_t" | "uint8_t" => "c_int8_t",
        "int16_t" | "uint16_t" => "c_int16_t",
        "int32_t" | "uint32_t" => "c_int32_t",
        "int64_t" | "uint64_t" => "c_int64_t",
        "size_t" => "c_size_t",
        _ => {
            if let Some(s) = base.strip_prefix("struct ") {
                return Ok(format!("type({s})"));
            }
            return Err(format!("no Fortran mapping for the C type {base:?}"));
        }
    };
    kinds.insert(kind);
    Ok(decl_of_kind(kind))
}

fn member_type(ty: &CType, kinds: &mut BTreeSet<&'static str>) -> Result<String, String> {
    if ty.pointers > 0 {
        kinds.insert("c_ptr");
        return Ok("type(c_ptr)".into());
    }
    scalar(&ty.base, kinds)
}

fn result_type(ty: &CType, kinds: &mut BTreeSet<&'static str>) -> Result<Option<String>, String> {
    match (ty.base.as_str(), ty.pointers) {
        ("void", 0) => Ok(None),
        (_, 0) => scalar(&ty.base, kinds).map(Some),
        ("char", 1) => {
            kinds.insert("c_ptr");
            Ok(Some("type(c_ptr)".into()))
        }
        _ => Err(format!("no Fortran mapping for a result of type {ty:?}")),
    }
}

fn param_decl(
    ty: &CType,
    array: bool,
    kinds: &mut BTreeSet<&'static str>,
) -> Result<String, String> {
    match (ty.base.as_str(), ty.pointers) {
        ("void", 1) => {
            kinds.insert("c_ptr");
            Ok("type(c_ptr), value".into())
        }
        ("char", 1) if ty.is_const => {
            kinds.insert("c_char");
            Ok("character(kind=c_char), intent(in), dimension(*)".into())
        }
        (base, 0) => Ok(format!("{}, value", scalar(base, kinds)?)),
        (base, 1) => {
            let mut d = scalar(base, kinds)?;
            if ty.is_const {
                d.push_str(", intent(in)");
            }
            if array {
                d.push_str(", dimension(*)");
            }
            Ok(d)
        }
        _ => Err(format!("no Fortran mapping for a parameter of type {ty:?}")),
    }
}

/// Writes `doc` as Fortran comment lines.
fn comment(out: &mut String, indent: &str, doc: &[String]) {
    for line in doc {
        if line.is_empty() {
            writeln!(out, "{indent}!").unwrap();
        } else {
            writeln!(out, "{indent}! {line}").unwrap();
        }
    }
}

/// Writes `pieces` separated by spaces, continued with `&` before column 100.
fn wrap(out: &mut String, indent: &str, pieces: &[String]) {
    let mut line = String::from(indent);
    for (k, p) in pieces.iter().enumerate() {
        let glue = k > 0 && !line.ends_with('(');
        if line.len() + p.len() + 3 > 100 && !line.trim().is_empty() {
            line.push_str(" &");
            writeln!(out, "{line}").unwrap();
            line = format!("{indent}    {p}");
            continue;
        }
        if glue {
            line.push(' ');
        }
        line.push_str(p);
    }
    writeln!(out, "{line}").unwrap();
}

/// Every Fortran name is case-insensitive and at most 63 characters long,
/// and a bare `import` makes every module name visible in each interface.
fn check_names(items: &[Item]) -> Result<(), String> {
    let mut global: BTreeMap<String, String> = BTreeMap::new();
    let mut add = |n: &str| -> Result<(), String> {
        if n.len() > 63 {
            return Err(format!(
                "{n} is longer than the 63 characters of Fortran 2003"
            ));
        }
        if let Some(old) = global.insert(n.to_ascii_lowercase(), n.to_string()) {
            return Err(format!("{n} and {old} are one name in Fortran"));
        }
        Ok(())
    };
    for item in items {
        match item {
            Item::Const { name, .. } | Item::Struct { name, .. } | Item::Func { name, .. } => {
                add(name)?
            }
            Item::Enum { variants, .. } => {
                for (v, _, _) in variants {
                    add(v)?;
                }
            }
        }
    }
    for item in items {
        if let Item::Func { name, params, .. } = item {
            let mut local = BTreeSet::new();
            for (_, p) in params {
                let l = p.to_ascii_lowercase();
                if global.contains_key(&l) || l.starts_with("c_") || !local.insert(l) {
                    return Err(format!("parameter {p} of {name} clashes with another name"));
                }
            }
        }
    }
    Ok(())
}

fn parse_type(text: &str) -> Result<CType, String> {
    let mut t = text.trim();
    let is_const = t.starts_with("const ");
    if is_const {
        t = t["const ".len()..].trim();
    }
    let pointers = t.matches('*').count();
    let base = t.trim_end_matches(['*', ' ']).trim().to_string();
    if base.contains('*') || base.split_whitespace().any(|w| w == "const") || base.is_empty() {
        return Err(format!("unsupported C type {text:?}"));
    }
    Ok(CType {
        base,
        is_const,
        pointers,
    })
}

/// Splits `TYPE NAME` (the name is the last identifier).
fn split_decl(decl: &str) -> Result<(CType, String), String> {
    let decl = decl.trim();
    let at = decl
        .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .ok_or_else(|| format!("no type in {decl:?}"))?;
    let name = decl[at + 1..].to_string();
    if name.is_empty() || name.starts_with(|c: char| c.is_ascii_digit()) {
        return Err(format!("no name in {decl:?}"));
    }
    Ok((parse_type(&decl[..at + 1])?, name))
}

/// Doc comment lines of a `/** ... */` block.
fn doc_lines(block: &[&str]) -> Vec<String> {
    let mut doc = Vec::new();
    for line in block {
        let mut l = line.trim();
        for p in ["/**", "/*"] {
            if let Some(r) = l.strip_prefix(p) {
                l = r;
                break;
            }
        }
        if let Some(r) = l.strip_suffix("*/") {
            l = r;
        }
        let l = l.trim_end();
        let l = l.strip_prefix("* ").unwrap_or(l);
        let l = if l.trim() == "*" { "" } else { l.trim_start() };
        doc.push(l.to_string());
    }
    while doc.first().is_some_and(String::is_empty) {
        doc.remove(0);
    }
    while doc.last().is_some_and(String::is_empty) {
        doc.pop();
    }
    doc
}

fn parse(header: &str) -> Result<Vec<Item>, String> {
    let lines: Vec<&str> = header.lines().collect();
    let mut items = Vec::new();
    let mut doc: Vec<String> = Vec::new();
    let mut cplusplus = false;
    let mut k = 0;
    // Reads a comment starting at line `k`; returns its lines and the next line.
    let read_comment = |k: usize| -> (Vec<String>, usize) {
        let mut end = k;
        while !lines[end].contains("*/") {
            end += 1;
        }
        (doc_lines(&lines[k..=end]), end + 1)
    };
    let err = |k: usize, what: &str| format!("header line {}: {what}: {:?}", k + 1, lines[k]);
    while k < lines.len() {
        let t = lines[k].trim();
        if t.is_empty() {
            k += 1;
            continue;
        }
        if t.starts_with("/*") {
            let (d, next) = read_comment(k);
            doc = d;
            k = next;
            continue;
        }
        if cplusplus {
            if t.starts_with("#endif") {
                cplusplus = false;
            }
            k += 1;
            continue;
        }
        if t.starts_with("#ifdef __cplusplus") {
            cplusplus = true;
        } else if let Some(rest) = t.strip_prefix("#define ") {
            let mut parts = rest.splitn(2, ' ');
            let name = parts.next().unwrap().to_string();
            match parts.next().map(str::trim) {
                // The include guard.
                None => {}
                Some(value) => items.push(Item::Const {
                    name,
                    value: value.to_string(),
                    doc: std::mem::take(&mut doc),
                }),
            }
        } else if t.starts_with("#ifndef ") || t.starts_with("#include ") || t.starts_with("#endif")
        {
            // Guard and system headers.
        } else if let Some(rest) = t.strip_prefix("typedef enum ") {
            let name = rest.trim_end_matches(['{', ' ']).to_string();
            let mut variants = Vec::new();
            let mut vdoc = Vec::new();
            k += 1;
            loop {
                let v = lines[k].trim();
                if v.starts_with("/*") {
                    let (d, next) = read_comment(k);
                    vdoc = d;
                    k = next;
                    continue;
                }
                if v.starts_with('}') {
                    if v != format!("}} {name};") {
                        return Err(err(k, "unexpected end of enum"));
                    }
                    break;
                }
                let v = v.trim_end_matches(',');
                let (n, value) = v
                    .split_once(" = ")
                    .ok_or_else(|| err(k, "enumerator without a value"))?;
                variants.push((n.to_string(), value.to_string(), std::mem::take(&mut vdoc)));
                k += 1;
            }
            items.push(Item::Enum {
                name,
                variants,
                doc: std::mem::take(&mut doc),
            });
        } else if let Some(rest) = t.strip_prefix("typedef struct ") {
            let name = rest.trim_end_matches(['{', ' ']).to_string();
            if !rest.ends_with('{') {
                return Err(err(k, "not a struct definition"));
            }
            let mut members = Vec::new();
            let mut mdoc = Vec::new();
            k += 1;
            loop {
                let m = lines[k].trim();
                if m.starts_with("/*") {
                    let (d, next) = read_comment(k);
                    mdoc = d;
                    k = next;
                    continue;
                }
                if m.starts_with('}') {
                    if m != format!("}} {name};") {
                        return Err(err(k, "unexpected end of struct"));
                    }
                    break;
                }
                let m = m
                    .strip_suffix(';')
                    .ok_or_else(|| err(k, "member without ';'"))?;
                let (decl, dim) = match m.split_once('[') {
                    Some((d, rest)) => {
                        let dim = rest
                            .strip_suffix(']')
                            .filter(|d| !d.contains('['))
                            .ok_or_else(|| err(k, "unsupported array member"))?;
                        (d, Some(dim.to_string()))
                    }
                    None => (m, None),
                };
                let (ty, mname) = split_decl(decl).map_err(|e| err(k, &e))?;
                members.push(Member {
                    ty,
                    name: mname,
                    dim,
                    doc: std::mem::take(&mut mdoc),
                });
                k += 1;
            }
            items.push(Item::Struct {
                name,
                members,
                doc: std::mem::take(&mut doc),
            });
        } else if t.ends_with(");") && t.contains('(') {
            let open = t.find('(').unwrap();
            let (ret, name) = split_decl(&t[..open]).map_err(|e| err(k, &e))?;
            let args = &t[open + 1..t.len() - 2];
            let mut params = Vec::new();
            if args.trim() != "void" {
                for a in args.split(',') {
                    params.push(split_decl(a).map_err(|e| err(k, &e))?);
                }
            }
            items.push(Item::Func {
                ret,
                name,
                params,
                doc: std::mem::take(&mut doc),
            });
        } else {
            return Err(err(k, "not a construct the Fortran generator knows"));
        }
        k += 1;
    }
    Ok(items)
}
