//! The C ABI: the `extern "C"` entry points declared in
//! `include/demcontact.h`. Conventions in `docs/C_API.md`.
