//! The model a fuzz target drives: FlexPlate or FlexSpacecraft (the GUID / instantiationToken
//! picks it in the shared library). A target's crate root names one of these `model`
//! (`use models::flexspacecraft as model;`) and the shared modules (harness.rs,
//! fmi2_sequence.rs, fmi3_sequence.rs, fmi3_ops.rs, deserialize.rs) read everything
//! model-specific from `super::model`: the variable table, the identity, the parameters a state
//! carries, and how a "running" instance is driven.
#![allow(dead_code, unused_imports)]

pub mod flexplate {
    pub use flexplate::Params;
    pub use flexplate::variables::flexplate::MODEL as TABLE;
    /// The slave's model (the serialized state's payload type).
    pub type Model = flexplate::Plate;
    pub const NAME: &str = "FlexPlate";
    pub const GUID: &str = flexplate::slave::flexplate::IDENTITY.guid;
    pub const TOKEN: &str = flexplate::slave::flexplate::IDENTITY.instantiation_token;
    /// Whether the FMI 3 description has the array output deflection_u3 and its structural
    /// parameters n_elements_length and n_elements_width (UInt64).
    pub const HAS_ARRAY: bool = true;
    /// Real values that make a run move (a spin), set before initialization.
    pub const RUN_REALS: &[(&str, f64)] = &[("omega_2", 3.0)];
    /// An input whose first derivative ramps it (fmi2SetRealInputDerivatives), and its rate.
    pub const RAMP: (&str, f64) = ("omega_2", 8.0);
    /// Seeds' reads: a deflection, a feedthrough output, time, a rate.
    pub const READS: [&str; 4] = ["tip_u3", "root_force_1", "time", "omega_2"];
    /// Seeds' derivative knowns (inputs).
    pub const KNOWNS: [&str; 2] = ["omega_2", "omega_1"];
    /// The input seeds set in initialization mode.
    pub const SEED_INPUT: &str = "omega_2";

    /// The defaults with the mesh `[n_elements_length, n_elements_width]`.
    pub fn with_mesh(mesh: [i32; 2]) -> Params {
        Params {
            n_elements_length: mesh[0],
            n_elements_width: mesh[1],
            ..Params::default()
        }
    }
}

pub mod flexspacecraft {
    pub use flexplate::spacecraft::SpacecraftParams as Params;
    pub use flexplate::variables::flexspacecraft::MODEL as TABLE;
    pub type Model = flexplate::spacecraft::Spacecraft;
    pub const NAME: &str = "FlexSpacecraft";
    pub const GUID: &str = flexplate::slave::flexspacecraft::IDENTITY.guid;
    pub const TOKEN: &str = flexplate::slave::flexspacecraft::IDENTITY.instantiation_token;
    /// No array output, no structural parameter: the mesh is Int32 (FMI 3) like every other
    /// Integer parameter.
    pub const HAS_ARRAY: bool = false;
    /// A spin about a3 (a parameter: the plates start in their steady deflection), a torque
    /// about a2 off the spin axis (nutation, gyroscopic coupling) and a force along a1.
    pub const RUN_REALS: &[(&str, f64)] =
        &[("omega_start_3", 2.0), ("torque_2", 1.0), ("force_1", 5.0)];
    pub const RAMP: (&str, f64) = ("torque_1", 20.0);
    pub const READS: [&str; 4] = ["tip_u3_1", "plates_moment_3", "time", "omega_3"];
    pub const KNOWNS: [&str; 2] = ["torque_3", "force_1"];
    pub const SEED_INPUT: &str = "torque_3";

    /// The defaults with the mesh `[n_elements_length, n_elements_width]` on every plate.
    pub fn with_mesh(mesh: [i32; 2]) -> Params {
        let mut p = Params::default();
        p.plate.n_elements_length = mesh[0];
        p.plate.n_elements_width = mesh[1];
        p
    }
}
