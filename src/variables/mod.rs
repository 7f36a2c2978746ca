//! The variable tables, one per model ([`flexplate`], [`flexspacecraft`]), over the generic
//! types and lookups of `types.rs` ([`ModelTable`], [`Variable`], [`ModelTable::index_of`],
//! ...); build.rs `include!`s the same files to render the model descriptions. A model's
//! table and its names are reached through its module (`variables::flexplate::VARIABLES`).

include!("types.rs");

pub mod flexplate;
pub mod flexspacecraft;

/// The integrator's default spectral radius ρ∞, the start of both models' `spectral_radius`
/// (FlexSpacecraft's plate rows are FlexPlate's).
pub use flexplate::SPECTRAL_RADIUS_DEFAULT;
