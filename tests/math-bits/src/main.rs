//! Prints `bits name` for every result of `bits::all()`.

mod bits;

fn main() {
    for (name, b) in bits::all() {
        println!("{b:016x} {name}");
    }
}
