//! The variable tables, one per model ([`flexplate`], [`flexspacecraft`]), over the types of
//! `variables/types.rs`; build.rs `include!`s the same files to render the model descriptions.
//! FlexPlate's table is re-exported here (`variables::VARIABLES`, `index_of`, ...).

include!("variables/types.rs");

pub mod flexplate;
pub mod flexspacecraft;

pub use flexplate::{
    ARRAYS, DISCRETIZATION_ITEMS, SPECTRAL_RADIUS_DEFAULT, VARIABLES, array_value_reference,
    index_of, is_structural,
};
