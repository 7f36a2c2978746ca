//! FlexPlate: thin rectangular cantilever plates on a hub in large overall motion, with the
//! dynamic-stiffening effect (the first-order coupling model of Jiang & Li), as a Rust library
//! and as FMI 2.0 and FMI 3.0 Co-Simulation FMUs of two models:
//! - FlexPlate: one plate under a prescribed hub motion (angular velocity and acceleration,
//!   acceleration of the hub point in); tip deflections and the loads on the hub out.
//! - FlexSpacecraft: a free rigid hub carrying one to four such plates, driven by external
//!   torques and forces; attitude, rates, tips and the plates' loads out.
//!
//! A plate's equation of motion (plate frame, generalized coordinates q):
//!
//!   m q̈ + [c(ω) + C_R] q̇ + [K + Σ Q_ij M_ij + K_dyn(ω, dω, a0)] q = f(ω, dω, a0)
//!
//! with constant matrices (K, M_ij, Kd, load vectors) assembled once and combined with the
//! hub-motion coefficients every step.
//!
//! Layers, each using only those above it:
//! - [`linalg`]: the factorizations (dense, banded, envelope, sparse; their AVX2 builds), the
//!   sparsity pattern and vector products
//! - [`plate`]: the single-plate physics (parameters, discretizations, system, integrator,
//!   loads, modal and linear models) and the plate core both models are built on; [`Plate`]
//!   is FlexPlate's model
//! - [`spacecraft`]: FlexSpacecraft, hub and wings, on `plate`'s public API
//! - [`variables`]: one table of FMU variables per model (it also generates
//!   modelDescription.xml)
//! - [`slave`]: the version-neutral co-simulation slave (phases, values by value reference,
//!   FMU states, logging) over any model of its registry, no FMI or C type
//! - [`fmi2`], [`fmi3`]: the FMI 2.0 and FMI 3.0 Co-Simulation layers over the slave; with
//!   the C-ABI helpers they share (`abi`) they hold the only unsafe code, but for the AVX2
//!   kernels behind run-time detection in `linalg`, `plate::system` and
//!   `spacecraft::kinetics`, and the unchecked gather of `plate::system`'s sparse products
//!   (each column below the term's bound, checked once a product)
//! - [`groups`] (output groups computed when read), [`reference`] (published values the
//!   checks compare with), [`cli`] (the binaries' options), [`error`]

#![deny(unsafe_code)]
// Matrix code indexes several arrays with one index (Q[i][j] with M_ij, Z_i with α_i);
// iterator chains there would hide the formula, so the index loops stay.
#![allow(clippy::needless_range_loop)]

#[allow(unsafe_code)]
mod abi;
pub mod cli;
pub mod error;
pub mod fmi2;
pub mod fmi3;
pub mod groups;
pub mod linalg;
pub mod plate;
pub mod reference;
pub mod slave;
pub mod spacecraft;
pub mod variables;

pub use error::{Error, Result};
pub use plate::{Discretization, HubMotion, MaterialKind, Mount, Outputs, Params, Plate, Snapshot};
