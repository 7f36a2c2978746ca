//! The FMI 3.0 model description, rendered from the same variable table as the FMI 2.0 one
//! (`modelDescription/fmi3/modelDescription.xml`). Same names and value references; the
//! differences are FMI 3's: typed elements (Float64, Int32, Boolean, Enumeration), an
//! `<EnumerationType>`, the independent variable `time` (FMI 3 requires exactly one),
//! `<ModelStructure>` entries addressed by value reference, and the `<CoSimulation>` attributes
//! of FMI 3 (only those implemented; the capabilities come from `src/fmi3/capabilities.rs`).

use super::capabilities::{
    PARAMETER_ONLY_AT_INIT_PREFIX, PROVIDES_ADJOINT_DERIVATIVES, PROVIDES_DIRECTIONAL_DERIVATIVES,
    TIME_VALUE_REFERENCE,
};
use super::table::{Causality, VARIABLES, VarType, Variable};
use super::{
    Attrs, check_type, default_experiment, document, empty, enumeration_items, enumerations,
    feeds_through, kind_of, log_categories, nested, outputs, push_bounds, push_start,
    root_attributes, rows, unit_definitions,
};
use quick_xml::Writer;
use std::io;

/// Value references (space-separated) of the rows matching `pred`.
fn value_references(pred: impl Fn(&Variable) -> bool) -> String {
    rows(0, pred)
}

pub fn render(token: &str, version: &str) -> String {
    document(|w| {
        let root = root_attributes("3.0", ("instantiationToken", token), version);
        nested(w, "fmiModelDescription", &root, |w| {
            cosimulation(w)?;
            // "s" first: the unit of the independent variable.
            unit_definitions(w, &["s"])?;
            type_definitions(w)?;
            log_categories(w, |description| description.replace("fmi2", "fmi3"))?;
            default_experiment(w)?;
            model_variables(w)?;
            model_structure(w)
        })
    })
}

fn cosimulation(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let b = |v: bool| v.to_string();
    let attrs: Attrs = vec![
        ("modelIdentifier", "FlexPlate".into()),
        ("needsExecutionTool", b(false)),
        ("canBeInstantiatedOnlyOncePerProcess", b(false)),
        ("canGetAndSetFMUState", b(true)),
        ("canSerializeFMUState", b(true)),
        (
            "providesDirectionalDerivatives",
            b(PROVIDES_DIRECTIONAL_DERIVATIVES),
        ),
        (
            "providesAdjointDerivatives",
            b(PROVIDES_ADJOINT_DERIVATIVES),
        ),
        ("canHandleVariableCommunicationStepSize", b(true)),
        ("maxOutputDerivativeOrder", "0".into()),
        // No Event Mode: fmi3DoStep never asks for event handling.
        ("hasEventMode", b(false)),
    ];
    empty(w, "CoSimulation", &attrs)
}

fn type_definitions(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    nested(w, "TypeDefinitions", &vec![], |w| {
        for (name, items) in enumerations() {
            nested(
                w,
                "EnumerationType",
                &vec![("name", name.to_string())],
                |w| enumeration_items(w, items),
            )?;
        }
        Ok(())
    })
}

fn model_variables(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    nested(w, "ModelVariables", &vec![], |w| {
        empty(
            w,
            "Float64",
            &vec![
                ("name", "time".into()),
                ("valueReference", TIME_VALUE_REFERENCE.to_string()),
                ("description", "simulation time".into()),
                ("causality", "independent".into()),
                ("variability", "continuous".into()),
                ("unit", "s".into()),
            ],
        )?;
        for (vr, v) in VARIABLES.iter().enumerate() {
            check_type(v);
            let (causality, variability, initial) = kind_of(v);
            let element = match v.ty {
                VarType::Real => "Float64",
                VarType::Integer => "Int32",
                VarType::Boolean => "Boolean",
                VarType::Enumeration(..) => "Enumeration",
            };
            let mut attrs: Attrs = vec![
                ("name", v.name.to_string()),
                ("valueReference", vr.to_string()),
                ("description", v.description.to_string()),
                ("causality", causality.to_string()),
                ("variability", variability.to_string()),
            ];
            if let Some(initial) = initial {
                attrs.push(("initial", initial.to_string()));
            }
            match v.ty {
                VarType::Real if !v.unit.is_empty() => attrs.push(("unit", v.unit.to_string())),
                VarType::Enumeration(name, _) => attrs.push(("declaredType", name.to_string())),
                _ => {}
            }
            push_bounds(v, &mut attrs);
            push_start(v, &mut attrs);
            empty(w, element, &attrs)?;
        }
        Ok(())
    })
}

fn model_structure(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let inputs = value_references(|v| v.causality == Causality::Input);
    let parameters = value_references(|v| v.causality == Causality::Parameter);
    // At initialization the knowns are the inputs and the parameters (initial="exact").
    let knowns_at_init =
        value_references(|v| matches!(v.causality, Causality::Input | Causality::Parameter));
    let outputs = outputs();
    nested(w, "ModelStructure", &vec![], |w| {
        // In Step Mode the feedthrough outputs depend on the inputs, the rest on the state.
        for (vr, v) in &outputs {
            let deps = if feeds_through(v) {
                inputs.as_str()
            } else {
                ""
            };
            empty(
                w,
                "Output",
                &vec![
                    ("valueReference", vr.to_string()),
                    ("dependencies", deps.to_string()),
                ],
            )?;
        }
        // At initialization the plate is at rest: deflections and strain energy are zero
        // whatever the knowns, the tip position is the geometry and the mount, and the root
        // loads depend on everything.
        for (vr, v) in &outputs {
            let deps = if feeds_through(v) {
                knowns_at_init.as_str()
            } else if v.name.starts_with(PARAMETER_ONLY_AT_INIT_PREFIX) {
                parameters.as_str()
            } else {
                ""
            };
            empty(
                w,
                "InitialUnknown",
                &vec![
                    ("valueReference", vr.to_string()),
                    ("dependencies", deps.to_string()),
                ],
            )?;
        }
        Ok(())
    })
}
