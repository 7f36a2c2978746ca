//! FlexPlate as a [`Model`] of the slave: the plate ([`Plate`]) under the hub motion, its
//! slots (the nine hub-motion inputs, the [`Param`] fields of [`Params`], the [`Output`]s of
//! the plate) and its snapshot.

use super::Fault;
use super::access::{array_of_in, lookup_in};
use super::models::{Identity, Model};
use super::values::{self, build_slots, start_values};
use crate::error::Error;
use crate::groups::Groups;
use crate::plate::hub::HubMotion;
use crate::plate::model::{Outputs, Plate, Snapshot};
use crate::plate::params::{Discretization, MaterialKind, Params};
use crate::variables::flexplate::{self, VARIABLES};
use crate::variables::{ArrayVariable, Variable};

/// FlexPlate's identity in this build (build.rs renders the GUID and token into its
/// descriptions).
pub const IDENTITY: Identity = Identity {
    model_identifier: flexplate::MODEL.model_identifier,
    guid: env!("FLEXPLATE_GUID"),
    instantiation_token: env!("FLEXPLATE_FMI3_TOKEN"),
};

/// A slot of FlexPlate's table.
pub type Slot = values::Slot<Param, Output>;

/// A field of [`Params`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    Length,
    Width,
    Thickness,
    YoungsModulus,
    PoissonRatio,
    Material,
    Modulus1,
    Modulus2,
    ShearModulus12,
    PoissonRatio12,
    ArealDensity,
    HubRadius,
    MountPosition1,
    MountPosition2,
    MountPosition3,
    MountYaw,
    MountPitch,
    MountRoll,
    NElementsLength,
    NElementsWidth,
    DynamicStiffening,
    Discretization,
    NModesLength,
    NModesWidth,
    NModes,
    RayleighAlpha,
    RayleighBeta,
    DampingRatio,
    DampingRatio1,
    DampingRatio2,
    DampingRatio3,
    MaxInternalStep,
    SpectralRadius,
    TipMass,
    TipInertia(usize),
    TipX,
    TipY,
}

/// A value of [`Outputs`]; components are 0-based (hub axes a1, a2, a3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    TipU3,
    TipU3CornerPos,
    TipU3CornerNeg,
    TipPosition(usize),
    RootForce(usize),
    RootMoment(usize),
    RootForceElastic(usize),
    RootMomentElastic(usize),
    StrainEnergy,
    RootEdgeMomentMax,
    RootEdgeForceMean,
    RootStrainMax,
    RootStressMax,
}

/// The inputs in `HubMotion::as_array` order.
pub const INPUT_NAMES: [&str; 9] = [
    "omega_1", "omega_2", "omega_3", "domega_1", "domega_2", "domega_3", "accel_1", "accel_2",
    "accel_3",
];

pub const PARAMETERS: [(&str, Param); 39] = [
    ("length", Param::Length),
    ("width", Param::Width),
    ("thickness", Param::Thickness),
    ("youngs_modulus", Param::YoungsModulus),
    ("poisson_ratio", Param::PoissonRatio),
    ("material", Param::Material),
    ("modulus_1", Param::Modulus1),
    ("modulus_2", Param::Modulus2),
    ("shear_modulus_12", Param::ShearModulus12),
    ("poisson_ratio_12", Param::PoissonRatio12),
    ("areal_density", Param::ArealDensity),
    ("hub_radius", Param::HubRadius),
    ("mount_position_1", Param::MountPosition1),
    ("mount_position_2", Param::MountPosition2),
    ("mount_position_3", Param::MountPosition3),
    ("mount_yaw", Param::MountYaw),
    ("mount_pitch", Param::MountPitch),
    ("mount_roll", Param::MountRoll),
    ("n_elements_length", Param::NElementsLength),
    ("n_elements_width", Param::NElementsWidth),
    ("dynamic_stiffening", Param::DynamicStiffening),
    ("discretization", Param::Discretization),
    ("n_modes_length", Param::NModesLength),
    ("n_modes_width", Param::NModesWidth),
    ("n_modes", Param::NModes),
    ("rayleigh_alpha", Param::RayleighAlpha),
    ("rayleigh_beta", Param::RayleighBeta),
    ("damping_ratio", Param::DampingRatio),
    ("damping_ratio_1", Param::DampingRatio1),
    ("damping_ratio_2", Param::DampingRatio2),
    ("damping_ratio_3", Param::DampingRatio3),
    ("max_internal_step", Param::MaxInternalStep),
    ("spectral_radius", Param::SpectralRadius),
    ("tip_mass", Param::TipMass),
    ("tip_inertia_1", Param::TipInertia(0)),
    ("tip_inertia_2", Param::TipInertia(1)),
    ("tip_inertia_3", Param::TipInertia(2)),
    ("tip_x", Param::TipX),
    ("tip_y", Param::TipY),
];

pub const OUTPUTS: [(&str, Output); 23] = [
    ("tip_u3", Output::TipU3),
    ("tip_u3_corner_pos", Output::TipU3CornerPos),
    ("tip_u3_corner_neg", Output::TipU3CornerNeg),
    ("tip_position_1", Output::TipPosition(0)),
    ("tip_position_2", Output::TipPosition(1)),
    ("tip_position_3", Output::TipPosition(2)),
    ("root_force_1", Output::RootForce(0)),
    ("root_force_2", Output::RootForce(1)),
    ("root_force_3", Output::RootForce(2)),
    ("root_moment_1", Output::RootMoment(0)),
    ("root_moment_2", Output::RootMoment(1)),
    ("root_moment_3", Output::RootMoment(2)),
    ("root_force_elastic_1", Output::RootForceElastic(0)),
    ("root_force_elastic_2", Output::RootForceElastic(1)),
    ("root_force_elastic_3", Output::RootForceElastic(2)),
    ("root_moment_elastic_1", Output::RootMomentElastic(0)),
    ("root_moment_elastic_2", Output::RootMomentElastic(1)),
    ("root_moment_elastic_3", Output::RootMomentElastic(2)),
    ("strain_energy", Output::StrainEnergy),
    ("root_edge_moment_max", Output::RootEdgeMomentMax),
    ("root_edge_force_mean", Output::RootEdgeForceMean),
    ("root_strain_max", Output::RootStrainMax),
    ("root_stress_max", Output::RootStressMax),
];

const ROWS: usize = VARIABLES.len();

/// The slot of every row (value reference), built at compile time.
pub const SLOTS: [Slot; ROWS] = build_slots(VARIABLES, &INPUT_NAMES, &PARAMETERS, &OUTPUTS);

/// The start values of the inputs, in [`Slot::Input`](values::Slot::Input) order.
pub const START_INPUTS: [f64; 9] = start_values(VARIABLES, &INPUT_NAMES);

/// A parameter's value as f64 (Boolean 0/1, Enumeration 1-based).
pub fn parameter(p: &Params, which: Param) -> f64 {
    match which {
        Param::Length => p.length,
        Param::Width => p.width,
        Param::Thickness => p.thickness,
        Param::YoungsModulus => p.youngs_modulus,
        Param::PoissonRatio => p.poisson_ratio,
        Param::Material => p.material.index() as f64,
        Param::Modulus1 => p.modulus_1,
        Param::Modulus2 => p.modulus_2,
        Param::ShearModulus12 => p.shear_modulus_12,
        Param::PoissonRatio12 => p.poisson_ratio_12,
        Param::ArealDensity => p.areal_density,
        Param::HubRadius => p.hub_radius,
        Param::MountPosition1 => p.mount_position_1,
        Param::MountPosition2 => p.mount_position_2,
        Param::MountPosition3 => p.mount_position_3,
        Param::MountYaw => p.mount_yaw,
        Param::MountPitch => p.mount_pitch,
        Param::MountRoll => p.mount_roll,
        Param::NElementsLength => p.n_elements_length as f64,
        Param::NElementsWidth => p.n_elements_width as f64,
        Param::DynamicStiffening => p.dynamic_stiffening as i32 as f64,
        Param::Discretization => p.discretization.index() as f64,
        Param::NModesLength => p.n_modes_length as f64,
        Param::NModesWidth => p.n_modes_width as f64,
        Param::NModes => p.n_modes as f64,
        Param::RayleighAlpha => p.rayleigh_alpha,
        Param::RayleighBeta => p.rayleigh_beta,
        Param::DampingRatio => p.damping_ratio,
        Param::DampingRatio1 => p.damping_ratio_1,
        Param::DampingRatio2 => p.damping_ratio_2,
        Param::DampingRatio3 => p.damping_ratio_3,
        Param::MaxInternalStep => p.max_internal_step,
        Param::SpectralRadius => p.spectral_radius,
        Param::TipMass => p.tip_mass,
        Param::TipInertia(k) => p.tip_inertia()[k],
        Param::TipX => p.tip_x,
        Param::TipY => p.tip_y,
    }
}

/// `parsed`, an enumeration parameter's variant from its index, or the error naming the
/// parameter `name` with its `valid` indices.
fn choice<T>(parsed: Option<T>, name: &'static str, value: f64, valid: &str) -> Result<T, Fault> {
    parsed.ok_or_else(|| {
        Fault::from(Error::InvalidParameter {
            name,
            value,
            valid: valid.into(),
        })
    })
}

/// Stores `value` (already checked for its access type and finiteness) into the parameter.
pub fn set_parameter(p: &mut Params, which: Param, value: f64) -> Result<(), Fault> {
    let int = value as i32;
    match which {
        Param::Length => p.length = value,
        Param::Width => p.width = value,
        Param::Thickness => p.thickness = value,
        Param::YoungsModulus => p.youngs_modulus = value,
        Param::PoissonRatio => p.poisson_ratio = value,
        Param::Material => {
            p.material = choice(
                MaterialKind::from_index(int),
                "material",
                value,
                "1 (isotropic) or 2 (orthotropic)",
            )?
        }
        Param::Modulus1 => p.modulus_1 = value,
        Param::Modulus2 => p.modulus_2 = value,
        Param::ShearModulus12 => p.shear_modulus_12 = value,
        Param::PoissonRatio12 => p.poisson_ratio_12 = value,
        Param::ArealDensity => p.areal_density = value,
        Param::HubRadius => p.hub_radius = value,
        Param::MountPosition1 => p.mount_position_1 = value,
        Param::MountPosition2 => p.mount_position_2 = value,
        Param::MountPosition3 => p.mount_position_3 = value,
        Param::MountYaw => p.mount_yaw = value,
        Param::MountPitch => p.mount_pitch = value,
        Param::MountRoll => p.mount_roll = value,
        Param::NElementsLength => p.n_elements_length = int,
        Param::NElementsWidth => p.n_elements_width = int,
        Param::DynamicStiffening => p.dynamic_stiffening = value != 0.0,
        Param::Discretization => {
            p.discretization = choice(
                Discretization::from_index(int),
                "discretization",
                value,
                "1 (finite_elements), 2 (assumed_modes) or 3 (fe_modes)",
            )?
        }
        Param::NModesLength => p.n_modes_length = int,
        Param::NModesWidth => p.n_modes_width = int,
        Param::NModes => p.n_modes = int,
        Param::RayleighAlpha => p.rayleigh_alpha = value,
        Param::RayleighBeta => p.rayleigh_beta = value,
        Param::DampingRatio => p.damping_ratio = value,
        Param::DampingRatio1 => p.damping_ratio_1 = value,
        Param::DampingRatio2 => p.damping_ratio_2 = value,
        Param::DampingRatio3 => p.damping_ratio_3 = value,
        Param::MaxInternalStep => p.max_internal_step = value,
        Param::SpectralRadius => p.spectral_radius = value,
        Param::TipMass => p.tip_mass = value,
        Param::TipInertia(0) => p.tip_inertia_1 = value,
        Param::TipInertia(1) => p.tip_inertia_2 = value,
        Param::TipInertia(_) => p.tip_inertia_3 = value,
        Param::TipX => p.tip_x = value,
        Param::TipY => p.tip_y = value,
    }
    Ok(())
}

/// The group of outputs `which` is computed in.
#[inline]
pub fn group(which: Output) -> Groups {
    match which {
        Output::TipU3 | Output::TipU3CornerPos | Output::TipU3CornerNeg => Outputs::TIPS,
        Output::TipPosition(_) => Outputs::TIP_POSITION,
        Output::RootForce(_)
        | Output::RootMoment(_)
        | Output::RootForceElastic(_)
        | Output::RootMomentElastic(_) => Outputs::ROOT_LOADS,
        Output::StrainEnergy => Outputs::STRAIN_ENERGY,
        Output::RootEdgeMomentMax
        | Output::RootEdgeForceMean
        | Output::RootStrainMax
        | Output::RootStressMax => Outputs::ROOT_STRESS,
    }
}

/// One output of `o` (the plate's outputs, or their derivatives along a direction).
#[inline]
pub fn output(o: &Outputs, which: Output) -> f64 {
    match which {
        Output::TipU3 => o.tip_u3,
        Output::TipU3CornerPos => o.tip_u3_corner_pos,
        Output::TipU3CornerNeg => o.tip_u3_corner_neg,
        Output::TipPosition(i) => o.tip_position[i],
        Output::RootForce(i) => o.root.force[i],
        Output::RootMoment(i) => o.root.moment[i],
        Output::RootForceElastic(i) => o.root.force[i] - o.root.force_rigid[i],
        Output::RootMomentElastic(i) => o.root.moment[i] - o.root.moment_rigid[i],
        Output::StrainEnergy => o.strain_energy,
        Output::RootEdgeMomentMax => o.root_stress.edge_moment_max,
        Output::RootEdgeForceMean => o.root_stress.edge_force_mean,
        Output::RootStrainMax => o.root_stress.strain_max,
        Output::RootStressMax => o.root_stress.stress_max,
    }
}

/// The variable and slot of a value reference of FlexPlate ([`lookup_in`]).
#[inline]
pub fn lookup(vr: u32) -> Result<(&'static Variable, Slot), Fault> {
    lookup_in::<Plate>(vr)
}

/// FlexPlate's array output of a value reference ([`array_of_in`]).
pub fn array_of(vr: u32) -> Option<(usize, &'static ArrayVariable)> {
    array_of_in::<Plate>(vr)
}

impl Model for Plate {
    type Params = Params;
    type Inputs = [f64; 9];
    type Snapshot = Snapshot;
    type Outputs = Outputs;
    type Param = Param;
    type Output = Output;

    const TABLE: &'static crate::variables::ModelTable = &flexplate::MODEL;
    const SLOTS: &'static [Slot] = &SLOTS;
    const IDENTITY: Identity = IDENTITY;
    const MAGIC: &'static [u8; 8] = b"FLXPLATE";
    const NOUN: &'static str = "plate";

    fn validate(params: &Params) -> Result<(), Error> {
        params.validate()
    }

    fn try_new(params: &Params) -> Result<Self, Error> {
        Plate::try_new(params)
    }

    fn params(&self) -> &Params {
        Plate::params(self)
    }

    fn parameter(params: &Params, which: Param) -> f64 {
        parameter(params, which)
    }

    fn set_parameter(params: &mut Params, which: Param, value: f64) -> Result<(), Fault> {
        set_parameter(params, which, value)
    }

    #[inline]
    fn output(outputs: &Outputs, which: Output) -> f64 {
        output(outputs, which)
    }

    #[inline]
    fn group(which: Output) -> Groups {
        group(which)
    }

    fn start_at(&mut self, t0: f64, inputs: &[f64; 9]) -> Result<(), Error> {
        Plate::start_at(self, t0, HubMotion::from_array(inputs))
    }

    fn set_inputs(&mut self, inputs: &[f64; 9]) -> Result<(), Error> {
        self.set_hub(HubMotion::from_array(inputs))
    }

    fn set_rates(&mut self, rates: &[f64; 9]) -> Result<(), Error> {
        Plate::set_rates(self, HubMotion::from_array(rates))
    }

    fn inputs(&self) -> [f64; 9] {
        self.hub().as_array()
    }

    fn do_step(&mut self, h: f64) -> Result<(), Error> {
        Plate::do_step(self, h)
    }

    fn outputs_into(&self, groups: Groups, out: &mut Outputs) {
        Plate::outputs_into(self, groups, out)
    }

    fn take_warnings(&mut self) -> Vec<String> {
        Plate::take_warnings(self)
    }

    fn ready(&self, t0: f64) -> String {
        format!(
            "plate ready at t = {t0} s, {} generalized coordinates",
            self.system().n()
        )
    }

    fn snapshot(&self) -> Snapshot {
        Plate::snapshot(self)
    }

    fn restore(&mut self, snap: &Snapshot) -> Result<(), Error> {
        Plate::restore(self, snap)
    }

    fn snapshot_params(snap: &Snapshot) -> &Params {
        &snap.params
    }

    fn snapshot_rates(snap: &Snapshot) -> [f64; 9] {
        snap.rates.as_array()
    }

    fn fits(params: &Params, snap: &Snapshot) -> Result<(), String> {
        let n = snap.state.d.len();
        if Plate::holds_coordinates(params, n) {
            Ok(())
        } else {
            Err(format!(
                "{n} generalized coordinates do not fit its parameters"
            ))
        }
    }

    fn output_derivative(&mut self, direction: &[f64; 9]) -> Result<Outputs, Fault> {
        Ok(Plate::output_derivative(
            self,
            &HubMotion::from_array(direction),
        )?)
    }

    fn array_into(&mut self, index: usize, out: &mut Vec<f64>) {
        match flexplate::ARRAYS[index].name {
            "deflection_u3" => self.corner_deflections_into(out),
            "root_edge_moment" => self.root_edge_moment_into(out),
            other => unreachable!("array output {other} is not wired in slave::flexplate"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::slave::access::array_dimensions;
    use crate::variables::Dimension;
    use crate::variables::flexplate::{ARRAYS, array_value_reference, index_of};

    #[test]
    fn every_variable_is_wired() {
        let p = Params::default();
        let mut o = Outputs::default();
        o.root.force = [1.0, 2.0, 3.0];
        o.root.force_rigid = [0.5, 0.25, 0.125];
        for (vr, v) in VARIABLES.iter().enumerate() {
            let (w, slot) = lookup(vr as u32).unwrap();
            assert_eq!(w.name, v.name);
            match slot {
                Slot::Input(i) => {
                    assert_eq!(INPUT_NAMES[i], v.name);
                    assert_eq!(START_INPUTS[i], v.start);
                }
                Slot::Parameter(which) => {
                    let value = parameter(&p, which);
                    assert_eq!(value, v.start, "{}", v.name);
                    let mut q = p.clone();
                    set_parameter(&mut q, which, value).unwrap();
                    assert_eq!(q, p);
                }
                Slot::Output(which) => {
                    let value = output(&o, which);
                    if let Some(i) = v.name.strip_prefix("root_force_elastic_") {
                        let i: usize = i.parse().unwrap();
                        assert_eq!(value, o.root.force_elastic()[i - 1], "{}", v.name);
                    }
                }
            }
        }
        assert!(lookup(VARIABLES.len() as u32).is_err());
        assert!(lookup(u32::MAX).is_err());
    }

    /// Every output slot reads the field its name says: an output with a distinct value in
    /// every field, and the expected value found from the variable's name alone (not from
    /// OUTPUTS or `output`), so two swapped slots or a component off by one fail.
    #[test]
    fn every_output_slot_reads_the_field_its_name_says() {
        let mut o = Outputs {
            tip_u3: 1.0,
            tip_u3_corner_pos: 2.0,
            tip_u3_corner_neg: 3.0,
            tip_position: [4.0, 5.0, 6.0],
            strain_energy: 7.0,
            root_stress: crate::plate::root_stress::RootStress {
                edge_moment_max: 31.0,
                edge_force_mean: 32.0,
                strain_max: 33.0,
                stress_max: 34.0,
            },
            ..Default::default()
        };
        o.root.force = [11.0, 12.0, 13.0];
        o.root.moment = [21.0, 22.0, 23.0];
        o.root.force_rigid = [0.5, 0.25, 0.125];
        o.root.moment_rigid = [0.0625, 0.03125, 0.015625];
        let component = |name: &str, prefix: &str| -> Option<usize> {
            name.strip_prefix(prefix)
                .map(|i| i.parse::<usize>().expect("a component 1-3") - 1)
        };
        let mut checked = 0;
        for (vr, v) in VARIABLES.iter().enumerate() {
            let (_, slot) = lookup(vr as u32).unwrap();
            let Slot::Output(which) = slot else { continue };
            let n = v.name;
            let expected = if let Some(i) = component(n, "root_force_elastic_") {
                o.root.force[i] - o.root.force_rigid[i]
            } else if let Some(i) = component(n, "root_moment_elastic_") {
                o.root.moment[i] - o.root.moment_rigid[i]
            } else if let Some(i) = component(n, "root_force_") {
                o.root.force[i]
            } else if let Some(i) = component(n, "root_moment_") {
                o.root.moment[i]
            } else if let Some(i) = component(n, "tip_position_") {
                o.tip_position[i]
            } else {
                match n {
                    "tip_u3" => o.tip_u3,
                    "tip_u3_corner_pos" => o.tip_u3_corner_pos,
                    "tip_u3_corner_neg" => o.tip_u3_corner_neg,
                    "strain_energy" => o.strain_energy,
                    "root_edge_moment_max" => o.root_stress.edge_moment_max,
                    "root_edge_force_mean" => o.root_stress.edge_force_mean,
                    "root_strain_max" => o.root_stress.strain_max,
                    "root_stress_max" => o.root_stress.stress_max,
                    other => panic!("an output this test does not know: {other}"),
                }
            };
            assert_eq!(output(&o, which), expected, "{n}");
            checked += 1;
        }
        assert_eq!(checked, OUTPUTS.len());
    }

    /// Each output's group alone fills it, as the whole evaluation does (into outputs that
    /// are NaN everywhere else): a group missing a field, or an output put in a group that
    /// does not compute it, fails.
    #[test]
    fn each_output_is_computed_by_its_group() {
        let mut plate = Plate::try_new(&Params::default()).unwrap();
        plate.start_at(0.0, HubMotion::spin(1, 3.0)).unwrap();
        plate.set_rates(HubMotion::spin(1, 2.0)).unwrap();
        plate.do_step(0.05).unwrap();
        let all = plate.outputs();
        let nan = Outputs {
            tip_u3: f64::NAN,
            tip_u3_corner_pos: f64::NAN,
            tip_u3_corner_neg: f64::NAN,
            tip_position: [f64::NAN; 3],
            root: crate::plate::loads::RootLoads {
                force: [f64::NAN; 3],
                moment: [f64::NAN; 3],
                force_rigid: [f64::NAN; 3],
                moment_rigid: [f64::NAN; 3],
            },
            strain_energy: f64::NAN,
            root_stress: crate::plate::root_stress::RootStress {
                edge_moment_max: f64::NAN,
                edge_force_mean: f64::NAN,
                strain_max: f64::NAN,
                stress_max: f64::NAN,
            },
        };
        for (name, which) in OUTPUTS {
            let mut o = nan;
            plate.outputs_into(group(which), &mut o);
            let (got, want) = (output(&o, which), output(&all, which));
            assert!(want != 0.0, "{name}: the state should make it non-zero");
            assert_eq!(got.to_bits(), want.to_bits(), "{name}");
        }
    }

    /// Every Dimension names a parameter (so `array_dimensions` never fails), and the corner
    /// array has 4 values per element.
    #[test]
    fn arrays_are_sized_by_parameters() {
        for a in ARRAYS {
            for d in a.dimensions {
                if let Dimension::Parameter(name) = d {
                    let row = index_of(name).expect("a row of the table");
                    assert!(matches!(SLOTS[row], Slot::Parameter(_)), "{name}");
                }
            }
        }
        let p = Params {
            n_elements_length: 6,
            n_elements_width: 2,
            ..Default::default()
        };
        let (index, a) = array_of(array_value_reference(0)).unwrap();
        assert_eq!((index, a.name), (0, "deflection_u3"));
        assert_eq!(array_dimensions::<Plate>(&p, a), [6, 2, 4]);
        let (index, a) = array_of(array_value_reference(1)).unwrap();
        assert_eq!((index, a.name), (1, "root_edge_moment"));
        assert_eq!(array_dimensions::<Plate>(&p, a), [2, 2]);
        assert!(array_of(array_value_reference(ARRAYS.len())).is_none());
        assert!(array_of(0).is_none());
    }
}
