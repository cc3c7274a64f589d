//! The Fortran 2003 module `fortran/demcontact.f90` in use, with gfortran
//! (a required peer: every test here fails when it is missing).
//!
//! - the module compiles as Fortran 2003 (`-std=f2003 -pedantic -Wall
//!   -Wextra -Werror`);
//! - `c_sizeof` of every derived type of the module (and of the status
//!   kind) equals the C `sizeof` of the type of the same name, and the
//!   offset (from `c_loc`) and size of every member its C `offsetof` and
//!   `sizeof`, printed by a
//!   C program that includes `include/demcontact.h`;
//! - the example host `fortran/examples/two_spheres.f90`, linked against
//!   `libdemcontact.a`, reproduces Hertz theory: the static force at a
//!   given overlap (sign and magnitude), the duration and largest overlap
//!   of an elastic collision and its restitution of 1, the restitution the
//!   damped model was prepared for, and a batch call identical to the
//!   pair-by-pair calls.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn work() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fortran");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn gfortran() -> String {
    std::env::var("FC").unwrap_or_else(|_| "gfortran".into())
}

fn library() -> &'static str {
    let lib = env!("DC_LIBDEMCONTACT_A");
    assert!(
        !lib.is_empty(),
        "build.rs did not build libdemcontact.a (DC_BLESS was set)"
    );
    lib
}

fn run(mut cmd: Command, what: &str) -> String {
    let out = cmd.output().unwrap_or_else(|e| {
        panic!("{what}: cannot run {cmd:?}: {e} (gfortran and cc are required peers)")
    });
    assert!(
        out.status.success(),
        "{what} failed: {cmd:?}\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

/// Compiles the module once (as Fortran 2003); returns the directory of
/// `demcontact.mod` and `demcontact.o`.
fn module() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = work().join("module");
        std::fs::create_dir_all(&dir).unwrap();
        let mut cmd = Command::new(gfortran());
        cmd.args([
            "-std=f2003",
            "-pedantic",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-c",
        ])
        .arg(root().join("fortran").join("demcontact.f90"))
        .arg("-J")
        .arg(&dir)
        .arg("-o")
        .arg(dir.join("demcontact.o"));
        run(cmd, "compiling fortran/demcontact.f90 as Fortran 2003");
        dir
    })
}

/// Compiles and links a Fortran program against the module and the library.
fn fortran_program(src: &Path, std: &str, exe: &Path) {
    let dir = module();
    let mut cmd = Command::new(gfortran());
    cmd.arg(format!("-std={std}"))
        .args(["-pedantic", "-Wall", "-Wextra", "-Werror", "-I"])
        .arg(dir)
        .arg(src)
        .arg(dir.join("demcontact.o"))
        .arg(library())
        .args(["-lpthread", "-ldl", "-lm", "-o"])
        .arg(exe);
    run(cmd, &format!("compiling {}", src.display()));
}

#[test]
fn fortran_module_compiles_as_f2003() {
    assert!(module().join("demcontact.mod").exists());
}

/// `name value` lines.
fn table(text: &str) -> BTreeMap<String, u64> {
    text.lines()
        .map(|l| {
            let (k, v) = l.split_once(' ').expect("name value");
            (k.to_string(), v.trim().parse().expect("a size"))
        })
        .collect()
}

/// The derived types of the module and their members, in order.
fn module_types(module_text: &str) -> Vec<(String, Vec<(String, bool)>)> {
    let mut types = Vec::new();
    let mut current: Option<(String, Vec<(String, bool)>)> = None;
    for line in module_text.lines().map(str::trim) {
        if let Some(name) = line.strip_prefix("type, bind(C), public :: ") {
            current = Some((name.to_string(), Vec::new()));
        } else if line.starts_with("end type ") {
            types.push(current.take().expect("end type without type"));
        } else if let Some((_, members)) = current.as_mut() {
            if let Some((_, decl)) = line.split_once(" :: ") {
                // `name` or `name(extent)`: an array member.
                let name = decl.split('(').next().unwrap().to_string();
                members.push((name, decl.contains('(')));
            }
        }
    }
    types
}

#[test]
fn fortran_type_layouts_equal_c_layouts() {
    let module_text = std::fs::read_to_string(root().join("fortran").join("demcontact.f90"))
        .expect("read fortran/demcontact.f90");
    let types = module_types(&module_text);
    let header = std::fs::read_to_string(root().join("include").join("demcontact.h")).unwrap();
    let structs = header
        .lines()
        .filter(|l| l.starts_with("typedef struct "))
        .count();
    assert_eq!(
        types.len(),
        structs,
        "the module has a derived type for each struct of the header"
    );
    assert!(
        types.iter().all(|(_, m)| !m.is_empty()),
        "a type without members"
    );

    // Fortran 2008 for c_sizeof; the module itself is Fortran 2003. Each
    // line: `type size` (c_sizeof), `type.member offset` (the distance of
    // the member's c_loc from the variable's) or `type.member:size` (so a
    // member of the wrong kind hidden by padding is caught too).
    let mut f = String::from(
        "program layouts\n  use, intrinsic :: iso_c_binding, only: c_int, c_intptr_t, c_loc, c_sizeof\n  \
         use demcontact\n  implicit none\n  integer(c_int) :: status\n",
    );
    for (k, (t, _)) in types.iter().enumerate() {
        f.push_str(&format!("  type({t}), target :: v{k}\n"));
    }
    f.push_str("  status = 0\n  write (*, '(a, 1x, i0)') 'dc_status', c_sizeof(status)\n");
    for (k, (t, members)) in types.iter().enumerate() {
        f.push_str(&format!(
            "  write (*, '(a, 1x, i0)') '{t}', c_sizeof(v{k})\n"
        ));
        for (m, array) in members {
            let first = if *array { "(1)" } else { "" };
            f.push_str(&format!(
                "  write (*, '(a, 1x, i0)') '{t}.{m}', &\n      \
                 transfer(c_loc(v{k}%{m}{first}), 0_c_intptr_t) - transfer(c_loc(v{k}), 0_c_intptr_t)\n"
            ));
            f.push_str(&format!(
                "  write (*, '(a, 1x, i0)') '{t}.{m}:size', c_sizeof(v{k}%{m})\n"
            ));
        }
    }
    f.push_str("end program layouts\n");
    let dir = work();
    let f_src = dir.join("layouts.f90");
    std::fs::write(&f_src, f).unwrap();
    let f_exe = dir.join("layouts_fortran");
    fortran_program(&f_src, "f2008", &f_exe);

    let mut c = String::from(
        "#include <stddef.h>\n#include <stdio.h>\n#include \"demcontact.h\"\nint main(void) {\n  \
         printf(\"dc_status %lu\\n\", (unsigned long)sizeof(dc_status));\n",
    );
    for (t, members) in &types {
        c.push_str(&format!(
            "  printf(\"{t} %lu\\n\", (unsigned long)sizeof({t}));\n"
        ));
        for (m, _) in members {
            c.push_str(&format!(
                "  printf(\"{t}.{m} %lu\\n\", (unsigned long)offsetof({t}, {m}));\n"
            ));
            c.push_str(&format!(
                "  printf(\"{t}.{m}:size %lu\\n\", (unsigned long)sizeof(((const {t} *)0)->{m}));\n"
            ));
        }
    }
    c.push_str("  return 0;\n}\n");
    let c_src = dir.join("layouts.c");
    std::fs::write(&c_src, c).unwrap();
    let c_exe = dir.join("layouts_c");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let mut cmd = Command::new(cc);
    cmd.args(["-std=c89", "-pedantic", "-Wall", "-Wextra", "-Werror", "-I"])
        .arg(root().join("include"))
        .arg(&c_src)
        .arg("-o")
        .arg(&c_exe);
    run(cmd, "compiling layouts.c");

    let fortran = table(&run(Command::new(&f_exe), "layouts (Fortran)"));
    let c = table(&run(Command::new(&c_exe), "layouts (C)"));
    let members: usize = types.iter().map(|(_, m)| m.len()).sum();
    assert_eq!(c.len(), 1 + types.len() + 2 * members);
    for (name, value) in &c {
        if !name.contains('.') {
            assert!(*value > 0, "{name}: size 0");
        }
        assert_eq!(
            fortran.get(name),
            Some(value),
            "{name}: the Fortran layout (c_sizeof / offset) differs from the C one"
        );
    }
    assert_eq!(fortran, c);
    println!(
        "{} types, {members} members: sizes, offsets and member sizes equal",
        types.len()
    );
}

/// Lines of the example's output, by keyword.
fn example_output() -> BTreeMap<String, Vec<Vec<f64>>> {
    let dir = work();
    let exe = dir.join("two_spheres");
    fortran_program(
        &root()
            .join("fortran")
            .join("examples")
            .join("two_spheres.f90"),
        "f2003",
        &exe,
    );
    let text = run(Command::new(&exe), "fortran/examples/two_spheres.f90");
    println!("{text}");
    let mut rows: BTreeMap<String, Vec<Vec<f64>>> = BTreeMap::new();
    for line in text.lines() {
        let mut words = line.split_whitespace();
        let key = words.next().unwrap().to_string();
        let values = words.map(|w| w.parse().expect("a number")).collect();
        rows.entry(key).or_default().push(values);
    }
    rows
}

fn close(got: f64, want: f64, rel: f64, what: &str) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{what}: {got:e}, expected {want:e} within {rel:e} (relative error {:e})",
        (got - want) / want
    );
}

/// Hertz force `(4/3) E* sqrt(R*) delta^(3/2)` (Johnson 1985, Contact
/// Mechanics, Eq. 4.23 with `a^2 = R* delta`).
fn hertz(e: f64, r: f64, delta: f64) -> f64 {
    4.0 / 3.0 * e * r.sqrt() * delta.powf(1.5)
}

/// `int_0^1 dx / sqrt(1 - x^(5/2))` by Simpson's rule after `x = 1 - u^2`
/// (smooth integrand): the duration of an elastic Hertz impact is
/// `2 delta_max / v` times it (Johnson 1985, Sec. 11.4).
fn duration_integral() -> f64 {
    let g = |u: f64| {
        if u == 0.0 {
            2.0 / 2.5f64.sqrt()
        } else {
            2.0 * u / (1.0 - (1.0 - u * u).powf(2.5)).sqrt()
        }
    };
    let n = 20_000;
    let h = 1.0 / n as f64;
    let mut s = g(0.0) + g(1.0);
    for k in 1..n {
        s += g(k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[test]
fn fortran_two_sphere_example_matches_hertz_theory() {
    let rows = example_output();
    let one = |k: &str| -> &Vec<f64> {
        let r = rows.get(k).unwrap_or_else(|| panic!("no {k} line"));
        assert_eq!(r.len(), 1, "one {k} line");
        &r[0]
    };
    let inputs = one("inputs");
    let (e_star, r_star, m_star, v) = (inputs[0], inputs[1], inputs[2], inputs[3]);

    // Static: the force on i (left of j) points away from j (-x), with the
    // Hertz magnitude; the signed normal force is its opposite (repulsive).
    let s = one("static");
    let f = hertz(e_star, r_star, s[0]);
    assert!(
        s[1] < 0.0,
        "force on the left sphere is {} (must be < 0)",
        s[1]
    );
    close(-s[1], f, 1e-12, "static force");
    assert_eq!((s[2], s[3]), (0.0, 0.0), "static force off the axis");
    close(s[4], f, 1e-12, "static normal force");

    // Elastic collision: energy balance (1/2) m* v^2 = (8/15) E* sqrt(R*)
    // delta_max^(5/2) and the duration integral.
    let delta_max = (15.0 * m_star * v * v / (16.0 * e_star * r_star.sqrt())).powf(0.4);
    let t_c = 2.0 * delta_max / v * duration_integral();
    let el = one("elastic");
    close(el[0], 1.0, 1e-6, "elastic restitution");
    close(el[1], t_c, 1e-5, "elastic contact duration");
    close(el[2], delta_max, 1e-5, "elastic largest overlap");

    // Damped: the restitution the model was prepared for.
    let d = one("damped");
    close(d[1], d[0], 1e-3, "damped restitution");
    assert!(
        d[3] > 0.0 && d[3] < el[2],
        "damped largest overlap {}",
        d[3]
    );

    // Batch: identical to one call per pair, and Hertz at each overlap.
    let batch = rows.get("batch").expect("batch lines");
    assert_eq!(batch.len(), 4);
    for (k, b) in batch.iter().enumerate() {
        assert_eq!(b[0], (k + 1) as f64, "pair number");
        assert_eq!(
            b[2].to_bits(),
            b[3].to_bits(),
            "pair {}: batch != single",
            k + 1
        );
        close(-b[2], hertz(e_star, r_star, b[1]), 1e-12, "batch force");
    }
}
