//! No entry point of the C library can panic: a call-graph check on the
//! release machine code.
//!
//! Builds `libdemcontact.a` as shipped (release, `codegen-units = 1`) with
//! `panic = "abort"` into a target directory of its own, disassembles all
//! of it (the kernel, libm, core, std) with `objdump -dr`, builds the graph
//! of direct calls and tail jumps between functions (targets from the
//! relocations), and walks it from every exported `dc_*` function. The
//! test fails if any of them reaches a function whose symbol names a panic
//! (`core::panicking::*`, `panic_bounds_check`, `rust_begin_unwind`, ...)
//! or makes an indirect call whose target it cannot resolve. It prints the
//! chain of calls that leads there.
//!
//! Calls through a register are resolved by following the function's
//! control flow back to where the register was set: a load from the GOT, a
//! `lea` of a function (a function pointer chosen in Rust), a register
//! copy or conditional move of those, or a load of libm's run-time CPU
//! dispatch pointer (`select_once!`: any function of that module). Anything
//! else (a pointer from memory or from the caller) counts as unresolved.
//!
//! Why this and not the `no-panic` crate: `#[no_panic]` works by a link
//! error and must annotate each function in the kernel's sources (a
//! proc-macro dependency of the kernel itself); this check needs no change
//! to the kernel, covers every exported symbol, new families included,
//! without anyone remembering to annotate them, and looks at the code the C
//! user actually links. A per-contact entry point that is expected to be
//! panic-free but is missing from the library fails the test too (the
//! `HOT_PATHS` list), so a rename cannot hide one.
//!
//! Self-check: from a function of the library that reaches a panic through
//! two calls, the walk must find it, so a parser that sees no edges cannot
//! pass.

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Per-contact and per-particle entry points: each must be present and
/// reach no panic. (Every other `dc_*` function is checked too.)
const HOT_PATHS: &[&str] = &[
    "dc_contact_sphere_sphere",
    "dc_contact_sphere_wall",
    "dc_model_evaluate",
    "dc_model_evaluate_pair",
    "dc_model_evaluate_wall",
    "dc_model_evaluate_pairs",
    "dc_model_evaluate_walls",
    "dc_model_evaluate_indexed",
    "dc_model_evaluate_indexed_walls",
    "dc_ts_particle_pass",
    "dc_voronoi_cell_compute",
    "dc_voronoi_cell_compute_list",
    "dc_voronoi_volume_linear",
    "dc_ts_pair_force",
    "dc_ts_contact_distances",
];

/// Exported functions allowed to reach a panic (or an unresolved call),
/// with the reason. None of them is a per-contact or per-particle path.
/// Empty: the prepare-time root find of the Hertz restitution map
/// (`dc_model_prepare`, `dc_hertz_damping_fraction_from_restitution`),
/// listed here until its calls through a register loaded before the loop
/// were resolved (the loop's alignment padding had been taken for an
/// entry), is checked like every other entry point.
const ALLOWED: &[(&str, &str)] = &[];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Builds the release static library as shipped (the release profile sets
/// `panic = "abort"`).
fn build_library() -> PathBuf {
    let target = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("no-panic-target");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root())
        .args(["build", "--quiet", "--release", "-p", "demcontact-capi"])
        .arg("--target-dir")
        .arg(&target)
        .env_remove("RUSTC_WORKSPACE_WRAPPER")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .env_remove("RUSTFLAGS")
        .status()
        .expect("run cargo");
    assert!(status.success(), "release build of libdemcontact.a failed");
    let lib = target.join("release").join("libdemcontact.a");
    assert!(lib.exists(), "missing {}", lib.display());
    lib
}

/// Call graph of a disassembly: function -> (callees, has an indirect call).
struct Graph {
    calls: BTreeMap<String, BTreeSet<String>>,
    indirect: BTreeSet<String>,
}

/// The symbol inside `<...>` of an objdump operand, without `+0x..` or
/// `@plt`.
fn target_symbol(line: &str) -> Option<String> {
    let start = line.rfind('<')? + 1;
    let end = start + line[start..].find('>')?;
    let name = &line[start..end];
    let name = name.split('+').next()?;
    Some(name.trim_end_matches("@plt").to_string())
}

/// The type and symbol of a relocation line
/// ("\t\t\t20: R_X86_64_PLT32\tsym-0x4"): in an object file, a call's
/// target is its relocation. Section symbols (`.text.name`) stand for the
/// function of that section.
fn relocation(line: &str) -> Option<Reloc> {
    let at = line.find("R_X86_64_")?;
    let mut parts = line[at..].split('\t');
    let kind = parts.next()?.trim().to_string();
    let sym = parts.next()?.trim();
    let sym = sym.split(['+', '-']).next()?;
    let sym = sym.strip_prefix(".text.").unwrap_or(sym);
    Some(Reloc {
        kind,
        symbol: sym.trim_end_matches("@plt").to_string(),
    })
}

/// A relocation: its type (`R_X86_64_PLT32`, `..._GOTPCREL`, ...) and
/// symbol.
#[derive(Clone)]
struct Reloc {
    kind: String,
    symbol: String,
}

/// The 64-bit register an AT&T register operand (`%eax`, `%r9d`, ...)
/// belongs to.
fn register(op: &str) -> Option<&'static str> {
    const REGS: [(&str, &[&str]); 16] = [
        ("rax", &["rax", "eax", "ax", "al"]),
        ("rbx", &["rbx", "ebx", "bx", "bl"]),
        ("rcx", &["rcx", "ecx", "cx", "cl"]),
        ("rdx", &["rdx", "edx", "dx", "dl"]),
        ("rsi", &["rsi", "esi", "si", "sil"]),
        ("rdi", &["rdi", "edi", "di", "dil"]),
        ("rbp", &["rbp", "ebp", "bp", "bpl"]),
        ("rsp", &["rsp", "esp", "sp", "spl"]),
        ("r8", &["r8", "r8d", "r8w", "r8b"]),
        ("r9", &["r9", "r9d", "r9w", "r9b"]),
        ("r10", &["r10", "r10d", "r10w", "r10b"]),
        ("r11", &["r11", "r11d", "r11w", "r11b"]),
        ("r12", &["r12", "r12d", "r12w", "r12b"]),
        ("r13", &["r13", "r13d", "r13w", "r13b"]),
        ("r14", &["r14", "r14d", "r14w", "r14b"]),
        ("r15", &["r15", "r15d", "r15w", "r15b"]),
    ];
    let name = op.trim().strip_prefix('%')?;
    REGS.iter()
        .find(|(_, names)| names.contains(&name))
        .map(|(r, _)| *r)
}

/// What an instruction is, for the call graph.
enum Insn {
    /// `call`/`jmp` to a named address; `call` true for a call.
    Direct(Option<String>, bool),
    /// `call *X(%rip)` / `jmp *X(%rip)`: through a pointer in memory,
    /// named by the relocation (the GOT entry of a function).
    Memory(bool),
    /// `call *%reg` / `jmp *%reg`.
    Register(&'static str, bool),
    /// `mov X(%rip), %reg`: loads the pointer stored at the relocation's
    /// symbol (the GOT entry of a function, or a dispatch static).
    Load(&'static str),
    /// `lea X(%rip), %reg`: the address of the relocation's symbol.
    Address(&'static str),
    /// `mov %src, %dst` (`cond` false) or `cmovCC %src, %dst` (`cond`
    /// true: `dst` keeps its value or gets `src`'s).
    Copy(&'static str, &'static str, bool),
    /// Anything else; the register it writes, if any.
    Other(Option<&'static str>),
}

fn classify(insn: &str) -> Insn {
    let mut parts = insn.split_whitespace();
    let mnemonic = parts.next().unwrap_or("");
    let operands = parts.collect::<Vec<_>>().join(" ");
    let is_call = mnemonic.starts_with("call");
    if is_call || mnemonic.starts_with('j') {
        return match operands.strip_prefix('*') {
            Some(op) if op.contains("(%rip)") => Insn::Memory(is_call),
            Some(op) => match register(op) {
                Some(r) => Insn::Register(r, is_call),
                None => Insn::Memory(is_call),
            },
            None => Insn::Direct(target_symbol(insn), is_call),
        };
    }
    // AT&T: the destination is the last operand. (The `#` comment objdump
    // adds after rip-relative operands is cut off.)
    let operands = operands.split('#').next().unwrap_or("").trim();
    let dest = operands.rsplit(',').next().and_then(register);
    if mnemonic.starts_with("pop") {
        // Restores the caller's value at an exit; not a new pointer.
        return Insn::Other(None);
    }
    if let Some(r) = dest {
        let src = operands.split(',').next().unwrap_or("");
        if operands.starts_with("0x0(%rip)") {
            if mnemonic.starts_with("mov") {
                return Insn::Load(r);
            }
            if mnemonic.starts_with("lea") {
                return Insn::Address(r);
            }
        }
        if let Some(from) = register(src) {
            if mnemonic == "mov" || mnemonic == "movq" {
                return Insn::Copy(from, r, false);
            }
            if mnemonic.starts_with("cmov") {
                return Insn::Copy(from, r, true);
            }
        }
    }
    Insn::Other(dest)
}

/// A pointer a register may hold: one function, or any function of a
/// module (libm's run-time CPU dispatch: `select_once!` keeps a pointer in
/// a static `FUNC` that holds one of the functions of its module).
#[derive(Clone)]
enum Pointer {
    Function(String),
    AnyOf(String),
}

/// The module path of a libm dispatch static, as the run of mangled
/// identifiers (`<len><ident>...`) that every function of that module
/// contains: `4libm4math4arch3x863fma` for the static
/// `.data._ZN4libm4math4arch3x863fma3fma4FUNC17h...E` (legacy mangling),
/// `17compiler_builtins4math9libm_math4arch3x863fma` for compiler-builtins'
/// copy `_RNvNv...Cs<hash>_17compiler_builtins...3fma4FUNC.llvm.<n>` (v0
/// mangling). `None` for any other symbol.
fn dispatch_module(symbol: &str) -> Option<String> {
    let s = symbol.strip_prefix(".data.").unwrap_or(symbol);
    if !s.contains("libm") {
        return None;
    }
    let end = s.find("4FUNC")?;
    // Where the identifiers start: after `_ZN` (legacy) or after the crate
    // disambiguator `Cs<hash>_` (v0).
    let start = if s.starts_with("_ZN") {
        3
    } else {
        let cs = s.find("Cs")?;
        cs + s[cs..].find('_')? + 1
    };
    let mut segments = Vec::new();
    let mut rest = &s[start..end];
    while !rest.is_empty() {
        let digits = rest.chars().take_while(|c| c.is_ascii_digit()).count();
        let len: usize = rest[..digits].parse().ok()?;
        segments.push(rest.get(digits..digits + len)?);
        rest = &rest[digits + len..];
    }
    segments.pop()?; // the function holding the static
    if segments.is_empty() {
        return None;
    }
    Some(
        segments
            .iter()
            .map(|seg| format!("{}{seg}", seg.len()))
            .collect(),
    )
}

/// A function: its symbol and its instructions.
type Function = (String, Vec<Ins>);

/// Registers a call may overwrite (System V x86-64).
const CALLER_SAVED: [&str; 9] = ["rax", "rcx", "rdx", "rsi", "rdi", "r8", "r9", "r10", "r11"];

/// One instruction of a function: what it is, its relocation, and the
/// function-internal address a direct jump goes to.
struct Ins {
    addr: u64,
    insn: Insn,
    reloc: Option<Reloc>,
    jump_to: Option<u64>,
    falls_through: bool,
    /// An alignment no-op (`nop*`, `xchg %ax,%ax`, `data16`/`cs` prefixed
    /// `nopw`): what the assembler puts after an unconditional jump to
    /// align the next jump target. With no predecessor it is dead padding,
    /// not an entry.
    padding: bool,
}

/// The predecessors of each instruction (fall-through and direct jumps
/// inside the function).
fn predecessors(insns: &[Ins]) -> Vec<Vec<usize>> {
    let index: BTreeMap<u64, usize> = insns.iter().enumerate().map(|(i, x)| (x.addr, i)).collect();
    let mut preds = vec![Vec::new(); insns.len()];
    for (i, x) in insns.iter().enumerate() {
        if x.falls_through && i + 1 < insns.len() {
            preds[i + 1].push(i);
        }
        if let Some(t) = x.jump_to.and_then(|a| index.get(&a)) {
            preds[*t].push(i);
        }
    }
    preds
}

/// The pointers register `r` may hold when instruction `at` executes:
/// every path back through the function's control flow to the instruction
/// that last wrote `r`. A load from the GOT names a function; a load from a
/// libm dispatch static, any function of its module; `lea` of a symbol,
/// that symbol; a register copy, what the source held there (a conditional
/// move: either). Any other write, a call on the way that overwrites a
/// caller-saved `r`, or reaching the function's entry (a pointer from the
/// caller) on any path makes it unknown (`None`). Alignment padding with no
/// predecessor (after an unconditional jump) is dead code, not an entry:
/// the paths through it are none.
fn pointer_in(
    insns: &[Ins],
    preds: &[Vec<usize>],
    at: usize,
    r: &'static str,
) -> Option<Vec<Pointer>> {
    let mut found = Vec::new();
    // (instruction, register): look for the last write of the register
    // before the instruction executes.
    let mut seen = BTreeSet::new();
    let mut work = vec![(at, r)];
    while let Some((i, reg)) = work.pop() {
        if preds[i].is_empty() {
            if i > 0 && insns[i].padding {
                continue; // dead padding: no path runs through it
            }
            return None; // the entry: the register comes from the caller
        }
        for &p in &preds[i] {
            if !seen.insert((p, reg)) {
                continue;
            }
            let x = &insns[p];
            match &x.insn {
                Insn::Load(d) if *d == reg => {
                    let rel = x.reloc.as_ref()?;
                    if let Some(m) = dispatch_module(&rel.symbol) {
                        found.push(Pointer::AnyOf(m));
                    } else if rel.kind.contains("GOTPCREL") {
                        found.push(Pointer::Function(rel.symbol.clone()));
                    } else {
                        return None;
                    }
                }
                Insn::Address(d) if *d == reg => {
                    found.push(Pointer::Function(x.reloc.as_ref()?.symbol.clone()));
                }
                Insn::Copy(from, d, cond) if *d == reg => {
                    work.push((p, from));
                    if *cond {
                        work.push((p, reg));
                    }
                }
                Insn::Other(Some(d)) if *d == reg => return None,
                Insn::Direct(_, true) | Insn::Memory(true) | Insn::Register(_, true)
                    if CALLER_SAVED.contains(&reg) =>
                {
                    return None
                }
                _ => work.push((p, reg)),
            }
        }
    }
    Some(found)
}

/// The call graph of `objdump -dr` output of a static library: direct
/// calls and tail jumps between functions (targets from the relocations),
/// calls through the GOT, and calls through a register that the function
/// loaded from the GOT or from a libm dispatch static ([`pointer_in`]).
/// Any other call through a register is an unknown (indirect) call.
fn parse(disassembly: &str) -> Graph {
    // Functions and their instructions, each with its relocation.
    let mut functions: Vec<Function> = Vec::new();
    for line in disassembly.lines() {
        if let Some(rel) = relocation(line) {
            if let Some(last) = functions.last_mut().and_then(|f| f.1.last_mut()) {
                last.reloc = Some(rel);
            }
            continue;
        }
        if line.ends_with(">:") && !line.starts_with(' ') {
            // "0000000000012340 <symbol>:"
            functions.push((target_symbol(line).unwrap_or_default(), Vec::new()));
        } else if let (Some(f), Some(text)) = (functions.last_mut(), line.split('\t').nth(1)) {
            // "  1a2b:\tjne    1b3c <f+0x1b3c>"
            let hex = |t: &str| u64::from_str_radix(t.trim(), 16).ok();
            let Some(addr) = line.split(':').next().and_then(hex) else {
                continue;
            };
            let mnemonic = text.split_whitespace().next().unwrap_or("");
            let jump_to = if mnemonic.starts_with('j') {
                text.split_whitespace().nth(1).and_then(hex)
            } else {
                None
            };
            let falls_through =
                !matches!(mnemonic, "jmp" | "ret" | "ud2") && !mnemonic.starts_with("ret");
            let padding = mnemonic.starts_with("nop")
                || matches!(mnemonic, "data16" | "cs") && text.contains("nop")
                || text.split_whitespace().collect::<Vec<_>>() == ["xchg", "%ax,%ax"];
            f.1.push(Ins {
                addr,
                insn: classify(text),
                reloc: None,
                jump_to,
                falls_through,
                padding,
            });
        }
    }

    let mut calls: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut dispatch: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut indirect = BTreeSet::new();
    for (f, insns) in &functions {
        let edges = calls.entry(f.clone()).or_default();
        let preds = predecessors(insns);
        for (i, Ins { insn, reloc, .. }) in insns.iter().enumerate() {
            match insn {
                Insn::Direct(named, _) => {
                    let target = reloc.as_ref().map(|r| r.symbol.clone());
                    if let Some(c) = target.or_else(|| named.clone()) {
                        if &c != f {
                            edges.insert(c);
                        }
                    }
                }
                Insn::Memory(is_call) => match reloc {
                    // Through the GOT: the function the entry holds.
                    Some(r) if r.kind.contains("GOTPCREL") => {
                        edges.insert(r.symbol.clone());
                    }
                    _ => {
                        if *is_call {
                            indirect.insert(f.clone());
                        }
                    }
                },
                Insn::Register(r, is_call) => {
                    match pointer_in(insns, &preds, i, r) {
                        Some(pointers) => {
                            for p in pointers {
                                match p {
                                    Pointer::Function(c) => {
                                        edges.insert(c);
                                    }
                                    Pointer::AnyOf(m) => {
                                        dispatch.entry(f.clone()).or_default().insert(m);
                                    }
                                }
                            }
                        }
                        // An unknown `jmp *%reg` is a jump table inside the
                        // function; an unknown call is indirect.
                        None => {
                            if *is_call {
                                indirect.insert(f.clone());
                            }
                        }
                    }
                }
                _ => {}
            }
        }
    }
    // Dispatch edges: to every function of the module.
    let names: Vec<String> = calls.keys().cloned().collect();
    for (f, modules) in dispatch {
        for m in modules {
            for c in names.iter().filter(|c| c.contains(m.as_str()) && **c != f) {
                calls.entry(f.clone()).or_default().insert(c.clone());
            }
        }
    }
    Graph { calls, indirect }
}

fn is_panic(symbol: &str) -> bool {
    let s = symbol.to_ascii_lowercase();
    s.contains("panic") || s.contains("rust_begin_unwind") || s.contains("unwrap_failed")
}

/// Breadth-first walk from `root`: the chain of calls to the first
/// function that `bad` flags, if any.
fn find_path(g: &Graph, root: &str, bad: impl Fn(&str) -> bool) -> Option<Vec<String>> {
    let mut parent: BTreeMap<String, String> = BTreeMap::new();
    let mut seen = BTreeSet::from([root.to_string()]);
    let mut queue = VecDeque::from([root.to_string()]);
    while let Some(f) = queue.pop_front() {
        if bad(&f) {
            let mut path = vec![f.clone()];
            let mut at = f;
            while let Some(p) = parent.get(&at) {
                path.push(p.clone());
                at = p.clone();
            }
            path.reverse();
            return Some(path);
        }
        for c in g.calls.get(&f).into_iter().flatten() {
            if seen.insert(c.clone()) {
                parent.insert(c.clone(), f.clone());
                queue.push_back(c.clone());
            }
        }
    }
    None
}

/// The chain from `root` to a panic, or to a function making an indirect
/// call, if there is one.
fn offending_path(g: &Graph, root: &str) -> Option<Vec<String>> {
    find_path(g, root, is_panic).or_else(|| {
        find_path(g, root, |f| g.indirect.contains(f)).map(|mut p| {
            p.push("(indirect call)".into());
            p
        })
    })
}

fn disassemble(lib: &Path) -> String {
    let out = Command::new("objdump")
        .args(["-d", "-r", "--no-show-raw-insn", "-M", "att"])
        .arg(lib)
        .output()
        .expect("objdump is needed (binutils)");
    assert!(out.status.success(), "objdump failed");
    String::from_utf8(out.stdout).expect("objdump output is UTF-8")
}

// The disassembly is read as x86-64 ELF (AT&T syntax, System V calls).
#[cfg(all(target_os = "linux", target_arch = "x86_64"))]
#[test]
fn exported_functions_reach_no_panic() {
    let lib = build_library();
    let g = parse(&disassemble(&lib));

    // Self-check: some function of the library reaches a panic only
    // through another function (two call edges); the walk must find it.
    let direct = |f: &String| g.calls[f].iter().any(|c| is_panic(c));
    let two_deep = g
        .calls
        .iter()
        .find(|(f, callees)| {
            !is_panic(f)
                && !direct(f)
                && callees
                    .iter()
                    .any(|c| !is_panic(c) && g.calls.contains_key(c) && direct(c))
        })
        .map(|(f, _)| f.clone())
        .expect("the parsed call graph has a function two calls from a panic");
    assert!(
        find_path(&g, &two_deep, is_panic).is_some_and(|p| p.len() >= 3),
        "the call-graph walk does not find the panic behind {two_deep}"
    );

    let exported: Vec<&String> = g.calls.keys().filter(|k| k.starts_with("dc_")).collect();
    for hot in HOT_PATHS {
        for name in [hot.to_string(), format!("{hot}_f32")] {
            assert!(
                exported.iter().any(|e| **e == name),
                "hot path {name} is not in libdemcontact.a"
            );
        }
    }
    let mut failures = Vec::new();
    for f in &exported {
        if ALLOWED.iter().any(|(a, _)| a == f) {
            continue;
        }
        if let Some(path) = offending_path(&g, f) {
            failures.push(path.join("\n    -> "));
        }
    }
    assert!(
        failures.is_empty(),
        "entry points that can panic:\n  {}",
        failures.join("\n  ")
    );
    println!(
        "{} exported functions, {} functions in the call graph, none reaches a panic",
        exported.len(),
        g.calls.len()
    );
}
