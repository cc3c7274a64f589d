//! Helpers a DEM user needs around the laws: time-step estimates.
pub mod timestep;
