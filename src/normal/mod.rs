//! Normal contact laws: the force along the line of centres as a function of
//! the overlap, its rate and (for hysteretic laws) the contact's history.
//!
//! Every law is a prepared, validated value (constructor returning
//! `Result<_, Error>`) whose evaluation does no validation and never panics.
//! Every law implements [`crate::contact::NormalLaw`].
pub mod linear;
