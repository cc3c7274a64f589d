//! Normal contact laws: the force along the line of centres as a function of
//! the overlap, its rate and (for hysteretic laws) the contact's history.
//!
//! Every law is a prepared, validated value (constructor returning
//! `Result<_, Error>`) whose evaluation does no validation and never panics.
//! Every law implements [`crate::contact::NormalLaw`]. The laws use the math
//! modules (`real`, `vector`, `error`, `geometry`) and the law traits only;
//! the calibration around them (restitution, impact durations, time steps)
//! builds on them in `calibration`.
//!
//! - [`linear`]: linear spring-dashpot.
//! - [`damping`]: the normal dashpot models of LAMMPS, for the linear and
//!   Hertz laws.
//! - [`hertz`]: Hertz, with its damping forms (their restitution maps are in
//!   `calibration::restitution`).
//! - [`thornton_ning`]: truncated Hertz for elastic-perfectly plastic
//!   spheres, with a maximal plastic overlap.
//! - [`host`]: a normal force given by the host, with the linear law's
//!   dashpot on a stiffness the host gives.
//! - [`adhesive`]: the adhesive elastic laws JKR (with its hysteresis) and
//!   DMT.

pub mod adhesive;
pub mod damping;
pub mod hertz;
pub mod host;
pub mod linear;
pub mod thornton_ning;
