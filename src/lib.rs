//! FlexPlate: a thin rectangular cantilever plate on a hub in large prescribed motion, with the
//! dynamic-stiffening effect (Jiang & Li's first-order coupling model), as a Rust library and an
//! FMI 2.0 Co-Simulation FMU.
//!
//! Equation of motion (body frame, generalized coordinates q):
//!
//!   m q̈ + [c(ω) + C_R] q̇ + [K + Σ Q_ij M_ij + K_dyn(ω, dω, a0)] q = f(ω, dω, a0)
//!
//! with constant matrices (K, M_ij, Kd, load vectors) assembled once and combined with the
//! hub-motion coefficients every step ([`hub`], [`system`]).
//!
//! Module map:
//! - [`variables`]: the FMU's variable table (drives modelDescription.xml too)
//! - [`params`]: parameters and validation; [`error`]: the error type
//! - [`hub`]: hub motion → coefficients; [`basis`]: integrands shared by both discretizations
//! - [`fem`]: mesh, ACM/bilinear element, assembly; [`modes`]: assumed modes; [`reduced`]: the
//!   FE plate projected on its modes (fe_modes)
//! - [`discrete`]: the discretized plate; [`system`]: the combined equation of motion
//! - [`solver`]: generalized-α integration over a sparse LU; [`loads`]: root loads; [`modal`]: frequencies
//! - [`mount`]: the plate's pose on the hub: inputs to the plate frame, loads back to the hub
//! - [`model`]: `Plate`, the co-simulation slave without FFI types; its exact output-by-input
//!   derivatives (`Plate::output_derivative`, fmi2GetDirectionalDerivative)
//! - [`groups`]: the groups of outputs a model computes together, computed only when read
//! - [`linear_model`]: A, B, C, D about a steady hub motion and the parts (LPV form) they are
//!   built from (`linearize` binary)
//! - [`reference`]: published values (SPEC §4) the checks compare with
//! - [`slave`]: the version-neutral co-simulation slave over `Plate` (phases, values by value
//!   reference, FMU states and their blob, the logging sink), no FMI or C type
//! - [`fmi2`], [`fmi3`]: the FMI 2.0 and FMI 3.0 Co-Simulation layers over it (state machine,
//!   types, statuses, wording); `fmi2::ffi`, `fmi3::ffi` and the C-ABI helpers they share
//!   (`abi`) hold the only unsafe code, but for the calls of the AVX2 builds of the banded and
//!   envelope solves in `solver::linear`, of the kinetics' merged products in
//!   `spacecraft::kinetics` and of the small blocks' column products in `system` (after
//!   run-time detection; the kinetics also load and store four lanes) and the unchecked
//!   gather of the sparse term products in `system` (each column below the term's bound,
//!   checked once a product)
//! - [`cli`]: command-line options of the binaries (`campbell`, `spinup`)

#![deny(unsafe_code)]
// Matrix code indexes several arrays with one index (Q[i][j] with M_ij, Z_i with α_i);
// iterator chains there would hide the formula, so the index loops stay.
#![allow(clippy::needless_range_loop)]

#[allow(unsafe_code)]
mod abi;
pub mod basis;
pub mod cli;
pub mod discrete;
pub mod error;
pub mod fem;
pub mod fmi2;
pub mod fmi3;
pub mod groups;
pub mod hub;
pub mod linear_model;
pub mod loads;
pub mod modal;
pub mod model;
pub mod modes;
pub mod mount;
pub mod params;
pub mod reduced;
pub mod reference;
pub mod slave;
pub mod solver;
pub mod spacecraft;
pub mod system;
pub mod variables;

pub use error::{Error, Result};
pub use hub::HubMotion;
pub use model::{Outputs, Plate, Snapshot};
pub use mount::Mount;
pub use params::{Discretization, Params};
