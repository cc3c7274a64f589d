//! Support crate of the C/C++ test harness; the tests are in `tests/`.
