//! Finite-element discretization: mesh, element routines (pure functions of the element
//! geometry) and the global assembly into a [`crate::plate::discrete::Discrete`].

pub mod assembly;
pub mod element;
pub mod mesh;

pub use assembly::assemble;
