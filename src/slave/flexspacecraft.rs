//! FlexSpacecraft as a [`Model`] of the slave: the free hub with its plates
//! ([`Spacecraft`]) under external loads, its slots (the six load inputs and the wheels'
//! momentum, the [`Param`] fields of [`SpacecraftParams`], FlexPlate's plate parameters among
//! them, the [`Output`]s), its snapshot and its exact directional derivatives.

use super::Fault;
use super::flexplate as plate;
use super::models::{Identity, Model};
use super::values::{self, build_slots, start_values};
use crate::error::Error;
use crate::groups::Groups;
use crate::plate::model::Plate;
use crate::spacecraft::{
    ExternalLoads, Spacecraft, SpacecraftOutputs, SpacecraftParams, SpacecraftSnapshot,
};
use crate::variables::flexspacecraft::{MODEL, VARIABLES};

/// FlexSpacecraft's identity in this build (build.rs renders the GUID and token into its
/// descriptions).
pub const IDENTITY: Identity = Identity {
    model_identifier: MODEL.model_identifier,
    guid: env!("FLEXSPACECRAFT_GUID"),
    instantiation_token: env!("FLEXSPACECRAFT_FMI3_TOKEN"),
};

/// A slot of FlexSpacecraft's table.
pub type Slot = values::Slot<Param, Output>;

/// A field of [`SpacecraftParams`]; tensor and vector components 0-based.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// A parameter of the plate (FlexPlate's, by the same name).
    Plate(plate::Param),
    HubMass,
    /// Entry (i, j), i <= j, of the symmetric hub inertia (setting it sets (j, i) too).
    HubInertia(usize, usize),
    NPlates,
    OmegaStart(usize),
}

/// A value of [`SpacecraftOutputs`]; components 0-based.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    Omega(usize),
    Domega(usize),
    Accel(usize),
    Attitude(usize),
    Position(usize),
    Velocity(usize),
    TipU3(usize),
    PlatesForce(usize),
    PlatesMoment(usize),
    AngularMomentum(usize),
    LinearMomentum(usize),
    KineticEnergy,
    StrainEnergy,
    TotalEnergy,
    /// Plate k's (0-based).
    TipU3CornerPos(usize),
    TipU3CornerNeg(usize),
    /// Plate k's, component i.
    PlateForce(usize, usize),
    PlateMoment(usize, usize),
    RootStressMax(usize),
    RootStrainMax(usize),
}

/// The inputs: torque, force, then the wheels' momentum ([`ExternalLoads::from_array`] order).
pub const INPUT_NAMES: [&str; 9] = ExternalLoads::NAMES;

const HUB_PARAMETERS: [(&str, Param); 11] = [
    ("hub_mass", Param::HubMass),
    ("hub_inertia_11", Param::HubInertia(0, 0)),
    ("hub_inertia_22", Param::HubInertia(1, 1)),
    ("hub_inertia_33", Param::HubInertia(2, 2)),
    ("hub_inertia_12", Param::HubInertia(0, 1)),
    ("hub_inertia_13", Param::HubInertia(0, 2)),
    ("hub_inertia_23", Param::HubInertia(1, 2)),
    ("n_plates", Param::NPlates),
    ("omega_start_1", Param::OmegaStart(0)),
    ("omega_start_2", Param::OmegaStart(1)),
    ("omega_start_3", Param::OmegaStart(2)),
];

const N_PARAMETERS: usize = HUB_PARAMETERS.len() + plate::PARAMETERS.len();

/// The hub's parameters, then FlexPlate's (wired to the plate's fields).
const fn parameters() -> [(&'static str, Param); N_PARAMETERS] {
    let mut out = [("", Param::HubMass); N_PARAMETERS];
    let mut i = 0;
    while i < HUB_PARAMETERS.len() {
        out[i] = HUB_PARAMETERS[i];
        i += 1;
    }
    let mut k = 0;
    while k < plate::PARAMETERS.len() {
        out[i + k] = (plate::PARAMETERS[k].0, Param::Plate(plate::PARAMETERS[k].1));
        k += 1;
    }
    out
}

const PARAMETERS: [(&str, Param); N_PARAMETERS] = parameters();

const OUTPUTS: [(&str, Output); 78] = [
    ("omega_1", Output::Omega(0)),
    ("omega_2", Output::Omega(1)),
    ("omega_3", Output::Omega(2)),
    ("domega_1", Output::Domega(0)),
    ("domega_2", Output::Domega(1)),
    ("domega_3", Output::Domega(2)),
    ("accel_1", Output::Accel(0)),
    ("accel_2", Output::Accel(1)),
    ("accel_3", Output::Accel(2)),
    ("attitude_q0", Output::Attitude(0)),
    ("attitude_q1", Output::Attitude(1)),
    ("attitude_q2", Output::Attitude(2)),
    ("attitude_q3", Output::Attitude(3)),
    ("position_1", Output::Position(0)),
    ("position_2", Output::Position(1)),
    ("position_3", Output::Position(2)),
    ("velocity_1", Output::Velocity(0)),
    ("velocity_2", Output::Velocity(1)),
    ("velocity_3", Output::Velocity(2)),
    ("tip_u3_1", Output::TipU3(0)),
    ("tip_u3_2", Output::TipU3(1)),
    ("tip_u3_3", Output::TipU3(2)),
    ("tip_u3_4", Output::TipU3(3)),
    ("plates_force_1", Output::PlatesForce(0)),
    ("plates_force_2", Output::PlatesForce(1)),
    ("plates_force_3", Output::PlatesForce(2)),
    ("plates_moment_1", Output::PlatesMoment(0)),
    ("plates_moment_2", Output::PlatesMoment(1)),
    ("plates_moment_3", Output::PlatesMoment(2)),
    ("angular_momentum_1", Output::AngularMomentum(0)),
    ("angular_momentum_2", Output::AngularMomentum(1)),
    ("angular_momentum_3", Output::AngularMomentum(2)),
    ("linear_momentum_1", Output::LinearMomentum(0)),
    ("linear_momentum_2", Output::LinearMomentum(1)),
    ("linear_momentum_3", Output::LinearMomentum(2)),
    ("kinetic_energy", Output::KineticEnergy),
    ("strain_energy", Output::StrainEnergy),
    ("total_energy", Output::TotalEnergy),
    ("tip_u3_corner_pos_1", Output::TipU3CornerPos(0)),
    ("tip_u3_corner_pos_2", Output::TipU3CornerPos(1)),
    ("tip_u3_corner_pos_3", Output::TipU3CornerPos(2)),
    ("tip_u3_corner_pos_4", Output::TipU3CornerPos(3)),
    ("tip_u3_corner_neg_1", Output::TipU3CornerNeg(0)),
    ("tip_u3_corner_neg_2", Output::TipU3CornerNeg(1)),
    ("tip_u3_corner_neg_3", Output::TipU3CornerNeg(2)),
    ("tip_u3_corner_neg_4", Output::TipU3CornerNeg(3)),
    ("plate_force_1_1", Output::PlateForce(0, 0)),
    ("plate_force_1_2", Output::PlateForce(0, 1)),
    ("plate_force_1_3", Output::PlateForce(0, 2)),
    ("plate_force_2_1", Output::PlateForce(1, 0)),
    ("plate_force_2_2", Output::PlateForce(1, 1)),
    ("plate_force_2_3", Output::PlateForce(1, 2)),
    ("plate_force_3_1", Output::PlateForce(2, 0)),
    ("plate_force_3_2", Output::PlateForce(2, 1)),
    ("plate_force_3_3", Output::PlateForce(2, 2)),
    ("plate_force_4_1", Output::PlateForce(3, 0)),
    ("plate_force_4_2", Output::PlateForce(3, 1)),
    ("plate_force_4_3", Output::PlateForce(3, 2)),
    ("plate_moment_1_1", Output::PlateMoment(0, 0)),
    ("plate_moment_1_2", Output::PlateMoment(0, 1)),
    ("plate_moment_1_3", Output::PlateMoment(0, 2)),
    ("plate_moment_2_1", Output::PlateMoment(1, 0)),
    ("plate_moment_2_2", Output::PlateMoment(1, 1)),
    ("plate_moment_2_3", Output::PlateMoment(1, 2)),
    ("plate_moment_3_1", Output::PlateMoment(2, 0)),
    ("plate_moment_3_2", Output::PlateMoment(2, 1)),
    ("plate_moment_3_3", Output::PlateMoment(2, 2)),
    ("plate_moment_4_1", Output::PlateMoment(3, 0)),
    ("plate_moment_4_2", Output::PlateMoment(3, 1)),
    ("plate_moment_4_3", Output::PlateMoment(3, 2)),
    ("root_stress_max_1", Output::RootStressMax(0)),
    ("root_stress_max_2", Output::RootStressMax(1)),
    ("root_stress_max_3", Output::RootStressMax(2)),
    ("root_stress_max_4", Output::RootStressMax(3)),
    ("root_strain_max_1", Output::RootStrainMax(0)),
    ("root_strain_max_2", Output::RootStrainMax(1)),
    ("root_strain_max_3", Output::RootStrainMax(2)),
    ("root_strain_max_4", Output::RootStrainMax(3)),
];

const ROWS: usize = VARIABLES.len();

/// The slot of every row (value reference), built at compile time.
pub const SLOTS: [Slot; ROWS] = build_slots(VARIABLES, &INPUT_NAMES, &PARAMETERS, &OUTPUTS);

/// The start values of the inputs, in [`INPUT_NAMES`] order.
pub const START_INPUTS: [f64; 9] = start_values(VARIABLES, &INPUT_NAMES);

impl Model for Spacecraft {
    type Params = SpacecraftParams;
    type Inputs = [f64; 9];
    type Snapshot = SpacecraftSnapshot;
    type Outputs = SpacecraftOutputs;
    type Param = Param;
    type Output = Output;

    const TABLE: &'static crate::variables::ModelTable = &MODEL;
    const SLOTS: &'static [Slot] = &SLOTS;
    const IDENTITY: Identity = IDENTITY;
    const MAGIC: &'static [u8; 8] = b"FLXSPCFT";
    const NOUN: &'static str = "spacecraft";

    fn validate(params: &SpacecraftParams) -> Result<(), Error> {
        params.validate()
    }

    fn try_new(params: &SpacecraftParams) -> Result<Self, Error> {
        Spacecraft::try_new(params)
    }

    fn params(&self) -> &SpacecraftParams {
        Spacecraft::params(self)
    }

    fn parameter(p: &SpacecraftParams, which: Param) -> f64 {
        match which {
            Param::Plate(which) => plate::parameter(&p.plate, which),
            Param::HubMass => p.hub_mass,
            Param::HubInertia(i, j) => p.hub_inertia[i][j],
            Param::NPlates => p.n_plates as f64,
            Param::OmegaStart(i) => p.omega_start[i],
        }
    }

    fn set_parameter(p: &mut SpacecraftParams, which: Param, value: f64) -> Result<(), Fault> {
        match which {
            Param::Plate(which) => plate::set_parameter(&mut p.plate, which, value)?,
            Param::HubMass => p.hub_mass = value,
            Param::HubInertia(i, j) => {
                p.hub_inertia[i][j] = value;
                p.hub_inertia[j][i] = value;
            }
            Param::NPlates => p.n_plates = value as i32,
            Param::OmegaStart(i) => p.omega_start[i] = value,
        }
        Ok(())
    }

    #[inline]
    fn output(o: &SpacecraftOutputs, which: Output) -> f64 {
        match which {
            Output::Omega(i) => o.omega[i],
            Output::Domega(i) => o.domega[i],
            Output::Accel(i) => o.accel[i],
            Output::Attitude(i) => o.quaternion[i],
            Output::Position(i) => o.position[i],
            Output::Velocity(i) => o.velocity[i],
            Output::TipU3(k) => o.tip_u3[k],
            Output::PlatesForce(i) => o.plates_force[i],
            Output::PlatesMoment(i) => o.plates_moment[i],
            Output::AngularMomentum(i) => o.angular_momentum[i],
            Output::LinearMomentum(i) => o.linear_momentum[i],
            Output::KineticEnergy => o.kinetic_energy,
            Output::StrainEnergy => o.strain_energy,
            Output::TotalEnergy => o.total_energy,
            Output::TipU3CornerPos(k) => o.tip_u3_corner_pos[k],
            Output::TipU3CornerNeg(k) => o.tip_u3_corner_neg[k],
            Output::PlateForce(k, i) => o.plate_force[k][i],
            Output::PlateMoment(k, i) => o.plate_moment[k][i],
            Output::RootStressMax(k) => o.root_stress_max[k],
            Output::RootStrainMax(k) => o.root_strain_max[k],
        }
    }

    #[inline]
    fn group(which: Output) -> Groups {
        type O = SpacecraftOutputs;
        match which {
            Output::Omega(_)
            | Output::Domega(_)
            | Output::Accel(_)
            | Output::Attitude(_)
            | Output::Position(_)
            | Output::Velocity(_) => O::MOTION,
            Output::TipU3(_) | Output::TipU3CornerPos(_) | Output::TipU3CornerNeg(_) => O::TIPS,
            Output::PlatesForce(_)
            | Output::PlatesMoment(_)
            | Output::PlateForce(..)
            | Output::PlateMoment(..) => O::PLATE_LOADS,
            Output::RootStressMax(_) | Output::RootStrainMax(_) => O::ROOT_STRESS,
            Output::AngularMomentum(_)
            | Output::LinearMomentum(_)
            | Output::KineticEnergy
            | Output::StrainEnergy
            | Output::TotalEnergy => O::MOMENTA,
        }
    }

    fn start_at(&mut self, t0: f64, inputs: &[f64; 9]) -> Result<(), Error> {
        Spacecraft::start_at(self, t0, ExternalLoads::from_array(inputs))
    }

    fn set_inputs(&mut self, inputs: &[f64; 9]) -> Result<(), Error> {
        self.set_loads(ExternalLoads::from_array(inputs))
    }

    fn set_rates(&mut self, rates: &[f64; 9]) -> Result<(), Error> {
        Spacecraft::set_rates(self, ExternalLoads::from_array(rates))
    }

    fn inputs(&self) -> [f64; 9] {
        self.loads().as_array()
    }

    fn do_step(&mut self, h: f64) -> Result<(), Error> {
        Spacecraft::do_step(self, h)
    }

    fn outputs_into(&self, groups: Groups, out: &mut SpacecraftOutputs) {
        Spacecraft::outputs_into(self, groups, out)
    }

    fn take_warnings(&mut self) -> Vec<String> {
        Spacecraft::take_warnings(self)
    }

    fn ready(&self, t0: f64) -> String {
        let n: usize = (0..self.n_plates()).map(|k| self.plate_system(k).n()).sum();
        format!(
            "spacecraft ready at t = {t0} s, {} plates, {n} generalized coordinates of the \
             plates and 6 of the hub",
            self.n_plates()
        )
    }

    fn snapshot(&self) -> SpacecraftSnapshot {
        Spacecraft::snapshot(self)
    }

    fn restore(&mut self, snap: &SpacecraftSnapshot) -> Result<(), Error> {
        Spacecraft::restore(self, snap)
    }

    fn snapshot_params(snap: &SpacecraftSnapshot) -> &SpacecraftParams {
        &snap.params
    }

    fn snapshot_rates(snap: &SpacecraftSnapshot) -> [f64; 9] {
        snap.rates.as_array()
    }

    fn fits(params: &SpacecraftParams, snap: &SpacecraftSnapshot) -> Result<(), String> {
        if params.validate().is_err() || snap.plates.len() != params.n_plates as usize {
            return Err(format!(
                "{} plate states do not fit its parameters",
                snap.plates.len()
            ));
        }
        for (k, (state, _)) in snap.plates.iter().enumerate() {
            let n = state.d.len();
            if !Plate::holds_coordinates(&params.plate_k(k), n) {
                return Err(format!(
                    "plate {} has {n} generalized coordinates, which do not fit its parameters",
                    k + 1
                ));
            }
        }
        Ok(())
    }

    fn output_derivative(&mut self, direction: &[f64; 9]) -> Result<SpacecraftOutputs, Fault> {
        Ok(Spacecraft::output_derivative(
            self,
            &ExternalLoads::from_array(direction),
        )?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::slave::access::lookup_in;

    #[test]
    fn every_variable_is_wired() {
        let p = SpacecraftParams::default();
        for (vr, v) in VARIABLES.iter().enumerate() {
            let (w, slot) = lookup_in::<Spacecraft>(vr as u32).unwrap();
            assert_eq!(w.name, v.name);
            match slot {
                values::Slot::Input(i) => {
                    assert_eq!(INPUT_NAMES[i], v.name);
                    assert_eq!(START_INPUTS[i], v.start);
                }
                values::Slot::Parameter(which) => {
                    let value = Spacecraft::parameter(&p, which);
                    assert_eq!(value, v.start, "{}", v.name);
                    let mut q = p.clone();
                    Spacecraft::set_parameter(&mut q, which, value).unwrap();
                    assert_eq!(q, p);
                }
                values::Slot::Output(_) => {}
            }
        }
        assert!(lookup_in::<Spacecraft>(VARIABLES.len() as u32).is_err());
        // The products of inertia stay symmetric.
        let mut q = p.clone();
        Spacecraft::set_parameter(&mut q, Param::HubInertia(0, 2), 0.5).unwrap();
        assert_eq!((q.hub_inertia[0][2], q.hub_inertia[2][0]), (0.5, 0.5));
    }
    /// Each output's group alone fills it, as the whole evaluation does (into outputs that
    /// are NaN everywhere else).
    #[test]
    fn each_output_is_computed_by_its_group() {
        let p = SpacecraftParams {
            plate: crate::plate::params::Params {
                n_elements_length: 4,
                n_elements_width: 2,
                ..Default::default()
            },
            omega_start: [0.0, 0.0, 1.0],
            ..Default::default()
        };
        let mut sc = Spacecraft::try_new(&p).unwrap();
        sc.set_loads(ExternalLoads::from_array(&[
            0.1, 2.0, 0.0, 1.0, 0.0, 0.5, 0.3, -0.2, 0.4,
        ]))
        .unwrap();
        sc.do_step(0.05).unwrap();
        let all = sc.outputs();
        let nan = SpacecraftOutputs {
            omega: [f64::NAN; 3],
            domega: [f64::NAN; 3],
            accel: [f64::NAN; 3],
            quaternion: [f64::NAN; 4],
            position: [f64::NAN; 3],
            velocity: [f64::NAN; 3],
            tip_u3: [f64::NAN; 4],
            plates_force: [f64::NAN; 3],
            plates_moment: [f64::NAN; 3],
            angular_momentum: [f64::NAN; 3],
            linear_momentum: [f64::NAN; 3],
            kinetic_energy: f64::NAN,
            strain_energy: f64::NAN,
            total_energy: f64::NAN,
            tip_u3_corner_pos: [f64::NAN; 4],
            tip_u3_corner_neg: [f64::NAN; 4],
            plate_force: [[f64::NAN; 3]; 4],
            plate_moment: [[f64::NAN; 3]; 4],
            root_stress_max: [f64::NAN; 4],
            root_strain_max: [f64::NAN; 4],
        };
        for (name, which) in OUTPUTS {
            let mut o = nan;
            sc.outputs_into(Spacecraft::group(which), &mut o);
            let (got, want) = (
                Spacecraft::output(&o, which),
                Spacecraft::output(&all, which),
            );
            assert_eq!(got.to_bits(), want.to_bits(), "{name}");
        }
    }

    /// Every output slot reads the field its name says (distinct values in every field, the
    /// expected one found from the name alone), so two swapped slots or a component off by
    /// one fail.
    #[test]
    fn every_output_slot_reads_the_field_its_name_says() {
        let v3 = |base: f64| [base + 1.0, base + 2.0, base + 3.0];
        let o = SpacecraftOutputs {
            omega: v3(0.0),
            domega: v3(10.0),
            accel: v3(20.0),
            quaternion: [30.0, 31.0, 32.0, 33.0],
            position: v3(40.0),
            velocity: v3(50.0),
            tip_u3: [61.0, 62.0, 63.0, 64.0],
            plates_force: v3(70.0),
            plates_moment: v3(80.0),
            angular_momentum: v3(90.0),
            linear_momentum: v3(100.0),
            kinetic_energy: 111.0,
            strain_energy: 112.0,
            total_energy: 113.0,
            tip_u3_corner_pos: [121.0, 122.0, 123.0, 124.0],
            tip_u3_corner_neg: [131.0, 132.0, 133.0, 134.0],
            plate_force: [v3(140.0), v3(150.0), v3(160.0), v3(170.0)],
            plate_moment: [v3(180.0), v3(190.0), v3(200.0), v3(210.0)],
            root_stress_max: [221.0, 222.0, 223.0, 224.0],
            root_strain_max: [231.0, 232.0, 233.0, 234.0],
        };
        let per_plate: [(&str, &[[f64; 3]; 4]); 2] = [
            ("plate_force_", &o.plate_force),
            ("plate_moment_", &o.plate_moment),
        ];
        let fields: [(&str, &[f64]); 15] = [
            ("omega_", &o.omega),
            ("domega_", &o.domega),
            ("accel_", &o.accel),
            ("position_", &o.position),
            ("velocity_", &o.velocity),
            ("tip_u3_", &o.tip_u3),
            ("plates_force_", &o.plates_force),
            ("plates_moment_", &o.plates_moment),
            ("angular_momentum_", &o.angular_momentum),
            ("linear_momentum_", &o.linear_momentum),
            ("attitude_q", &o.quaternion),
            ("tip_u3_corner_pos_", &o.tip_u3_corner_pos),
            ("tip_u3_corner_neg_", &o.tip_u3_corner_neg),
            ("root_stress_max_", &o.root_stress_max),
            ("root_strain_max_", &o.root_strain_max),
        ];
        let mut checked = 0;
        for (vr, v) in VARIABLES.iter().enumerate() {
            let (_, slot) = lookup_in::<Spacecraft>(vr as u32).unwrap();
            let values::Slot::Output(which) = slot else {
                continue;
            };
            let n = v.name;
            let plate = per_plate.iter().find_map(|(prefix, values)| {
                let (k, i) = n.strip_prefix(prefix)?.split_once('_')?;
                let (k, i): (usize, usize) = (k.parse().ok()?, i.parse().ok()?);
                Some(values[k - 1][i - 1])
            });
            let field = plate.or_else(|| {
                fields.iter().find_map(|(prefix, values)| {
                    let i: usize = n.strip_prefix(prefix)?.parse().ok()?;
                    // attitude_q0..q3 count from 0, the vectors from 1.
                    Some(values[if *prefix == "attitude_q" { i } else { i - 1 }])
                })
            });
            let expected = field.unwrap_or_else(|| match n {
                "kinetic_energy" => o.kinetic_energy,
                "strain_energy" => o.strain_energy,
                "total_energy" => o.total_energy,
                other => panic!("an output this test does not know: {other}"),
            });
            assert_eq!(Spacecraft::output(&o, which), expected, "{n}");
            checked += 1;
        }
        assert_eq!(checked, OUTPUTS.len());
    }
}
