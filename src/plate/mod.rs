//! One thin rectangular cantilever plate on a hub in large overall motion: its parameters, the
//! two discretizations and the reduced model, the constant matrices combined with the
//! hub-motion coefficients, the generalized-α integrator, the root loads, the modal and linear
//! models, and the plate core ([`plate_core::PlateCore`]) that FlexPlate's [`Plate`] and each of
//! FlexSpacecraft's wings are built on.

pub mod assumed_modes;
pub mod basis;
pub mod discrete;
pub mod fe_modes;
pub mod fem;
pub mod hub;
pub mod integrator;
pub mod linear_model;
pub mod loads;
pub mod modal;
pub mod modal_damping;
pub mod model;
pub mod mount;
pub mod params;
pub mod plate_core;
pub mod root_stress;
pub mod system;
pub mod tip_body;

pub use hub::HubMotion;
pub use model::{Outputs, Plate, Snapshot};
pub use mount::Mount;
pub use params::{Discretization, MaterialKind, Params};
