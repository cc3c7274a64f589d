//! Helpers a DEM user needs around the laws, before and after a run:
//!
//! - [`voigt`]: contact stiffnesses for a target bulk response and back
//!   (Voigt micro-macro relations, TriaxialVoigt);
//! - [`timestep`]: stable time steps for each law (Persson2013 sec. 3.2 and
//!   the stability of the explicit integrators);
//! - [`restitution`]: restitution of a head-on impact for the normal laws
//!   and the inverse maps to their dissipation parameters;
//! - [`compression`]: Heckel and Kawakita analysis of a compression curve
//!   (Persson2013 Eqs. 11-13);
//! - [`adhesion`]: pull-off force and separation of the adhesive laws, and
//!   the Tabor parameter (JKR or DMT).
//!
//! `docs/CALIBRATION.md` describes them together, with their domains and
//! what each assumes.
pub mod adhesion;
pub mod compression;
pub mod restitution;
pub mod timestep;
pub mod voigt;
