/work/wt/core/tests/math-bits/target/debug/deps/math_bits-f678e620113597f9.d: src/main.rs src/bits.rs

/work/wt/core/tests/math-bits/target/debug/deps/libmath_bits-f678e620113597f9.rmeta: src/main.rs src/bits.rs

src/main.rs:
src/bits.rs:
