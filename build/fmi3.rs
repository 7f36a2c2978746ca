//! The FMI 3.0 model description, rendered from the same variable table as the FMI 2.0 one
//! (`modelDescription/<model>/fmi3/modelDescription.xml`). Same names and value references; the
//! differences are FMI 3's: typed elements (Float64, Int32, Boolean, Enumeration), an
//! `<EnumerationType>`, the independent variable `time` (FMI 3 requires exactly one),
//! `<ModelStructure>` entries addressed by value reference, and the `<CoSimulation>` attributes
//! of FMI 3 (only those implemented; the capabilities come from `src/fmi3/capabilities.rs`).
//!
//! Beyond FMI 2: the array variables of the table (`ARRAYS`, value references after the rows),
//! each with one `<Dimension>` per dimension, and the parameters that size them declared
//! structural parameters (FMI 3.0 §2.4.7.2 "Array variables and structural parameters": one
//! referenced by a `<Dimension>` is a `<UInt64>` with start > 0).

use super::capabilities::TIME_VALUE_REFERENCE;
use super::table::{
    ArrayVariable, Causality, Dependence, Dimension, ModelTable, VarType, Variable,
};
use super::{
    Attrs, check_type, default_experiment, dependence, document, empty, enumeration_items,
    enumerations, kind_of, log_categories, nested, outputs, push_bounds, push_start,
    root_attributes, rows, unit_definitions,
};
use quick_xml::Writer;
use std::io;

/// Value references (space-separated) of the rows matching `pred`.
fn value_references(t: &ModelTable, pred: impl Fn(&Variable) -> bool) -> String {
    rows(t, 0, pred)
}

pub fn render(t: &ModelTable, token: &str, version: &str) -> String {
    document(|w| {
        let root = root_attributes(t, "3.0", ("instantiationToken", token), version);
        nested(w, "fmiModelDescription", &root, |w| {
            cosimulation(t, w)?;
            // "s" first: the unit of the independent variable.
            let array_units: Vec<&'static str> = t.arrays.iter().map(|a| a.unit).collect();
            unit_definitions(t, w, &["s"], &array_units)?;
            type_definitions(t, w)?;
            log_categories(w, |description| description.replace("fmi2", "fmi3"))?;
            default_experiment(w)?;
            model_variables(t, w)?;
            model_structure(t, w)
        })
    })
}

fn cosimulation(t: &ModelTable, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let b = |v: bool| v.to_string();
    // The adjoint derivatives are built from the directional ones.
    let derivatives = t.provides_directional_derivatives;
    let attrs: Attrs = vec![
        ("modelIdentifier", t.model_identifier.into()),
        ("needsExecutionTool", b(false)),
        ("canBeInstantiatedOnlyOncePerProcess", b(false)),
        ("canGetAndSetFMUState", b(true)),
        ("canSerializeFMUState", b(true)),
        ("providesDirectionalDerivatives", b(derivatives)),
        ("providesAdjointDerivatives", b(derivatives)),
        ("canHandleVariableCommunicationStepSize", b(true)),
        ("maxOutputDerivativeOrder", "0".into()),
        // No Event Mode: fmi3DoStep never asks for event handling.
        ("hasEventMode", b(false)),
    ];
    empty(w, "CoSimulation", &attrs)
}

fn type_definitions(t: &ModelTable, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    nested(w, "TypeDefinitions", &vec![], |w| {
        for (name, items) in enumerations(t) {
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

fn model_variables(t: &ModelTable, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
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
        for (vr, v) in t.variables.iter().enumerate() {
            check_type(v);
            let (mut causality, variability, initial) = kind_of(v);
            let mut element = match v.ty {
                VarType::Real => "Float64",
                VarType::Integer => "Int32",
                VarType::Boolean => "Boolean",
                VarType::Enumeration(..) => "Enumeration",
            };
            if t.is_structural(v.name) {
                check_structural(v);
                // FMI 3.0 table of `initial`: fixed structural parameters allow only "exact"
                // (the default, written like the other parameters'); it also makes them knowns
                // of Initialization Mode.
                (causality, element) = ("structuralParameter", "UInt64");
            }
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
        for (i, a) in t.arrays.iter().enumerate() {
            array_variable(t, w, t.array_value_reference(i), a)?;
        }
        Ok(())
    })
}

/// A parameter that sizes an array must fit a `<UInt64>` structural parameter: an Integer
/// parameter with start > 0 (FMI 3.0 requires every initial dimension size positive) and
/// min >= 0.
fn check_structural(v: &Variable) {
    let ok = v.ty == VarType::Integer
        && v.causality == Causality::Parameter
        && v.start > 0.0
        && v.min.is_none_or(|m| m >= 0.0);
    if !ok {
        panic!(
            "build.rs: \"{}\" sizes an array, so it must be an Integer parameter with start > 0 \
             and min >= 0 (a UInt64 structural parameter in FMI 3)",
            v.name
        );
    }
}

/// An array output: a `<Float64>` with one `<Dimension>` per dimension, in order, either bound
/// to a structural parameter (by its value reference) or of fixed size.
fn array_variable(
    t: &ModelTable,
    w: &mut Writer<Vec<u8>>,
    vr: u32,
    a: &ArrayVariable,
) -> io::Result<()> {
    let mut attrs: Attrs = vec![
        ("name", a.name.to_string()),
        ("valueReference", vr.to_string()),
        ("description", a.description.to_string()),
        ("causality", "output".into()),
        ("variability", "continuous".into()),
        ("initial", "calculated".into()),
    ];
    if !a.unit.is_empty() {
        attrs.push(("unit", a.unit.to_string()));
    }
    nested(w, "Float64", &attrs, |w| {
        for d in a.dimensions {
            let attr = match *d {
                Dimension::Parameter(name) => {
                    let Some(row) = t.index_of(name) else {
                        panic!(
                            "build.rs: dimension \"{name}\" of array \"{}\" is not in the table",
                            a.name
                        )
                    };
                    ("valueReference", row.to_string())
                }
                Dimension::Fixed(0) => panic!(
                    "build.rs: array \"{}\" has a dimension of size 0 (FMI 3.0 requires every \
                     initial dimension size positive)",
                    a.name
                ),
                Dimension::Fixed(n) => ("start", n.to_string()),
            };
            empty(w, "Dimension", &vec![attr])?;
        }
        Ok(())
    })
}

fn model_structure(t: &ModelTable, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    // At initialization the knowns are the inputs and the variables with initial="exact"
    // (FMI 3.0 §2.4.8 Model Structure): every parameter of the table, the structural parameters
    // (n_elements_length/width, causality="structuralParameter", initial="exact") included, so
    // these lists keep them. (At communication points the knowns would be the parameters with
    // causality="parameter" only, but no Output lists a parameter.)
    let parameters = value_references(t, |v| v.causality == Causality::Parameter);
    let outputs = outputs(t);
    // The array outputs follow the rows' value references. Those the table lists as feeding
    // through depend on the inputs (at initialization on every known), the others are
    // functions of the displacement state alone and the plate starts at rest, so they depend on
    // no known in either list.
    let array_unknowns = |w: &mut Writer<Vec<u8>>, element: &str| -> io::Result<()> {
        for (i, a) in t.arrays.iter().enumerate() {
            let d = t.array_dependence(a);
            let deps = match d {
                Dependence::State | Dependence::StateParametersAtInit => String::new(),
                _ if element == "Output" => value_references(t, |known| d.on_input(known)),
                _ => value_references(t, |known| d.on_known_at_init(known)),
            };
            empty(
                w,
                element,
                &vec![
                    ("valueReference", t.array_value_reference(i).to_string()),
                    ("dependencies", deps.to_string()),
                ],
            )?;
        }
        Ok(())
    };
    nested(w, "ModelStructure", &vec![], |w| {
        // In Step Mode the feedthrough outputs depend on the inputs they feed through from,
        // the rest on the state.
        for (vr, v) in &outputs {
            let d = dependence(t, v);
            let deps = value_references(t, |known| d.on_input(known));
            empty(
                w,
                "Output",
                &vec![
                    ("valueReference", vr.to_string()),
                    ("dependencies", deps.to_string()),
                ],
            )?;
        }
        array_unknowns(w, "Output")?;
        // At initialization the plate is at rest: deflections and strain energy are zero
        // whatever the knowns, the tip position is the geometry and the mount, and the root
        // loads depend on everything (a feedthrough output: its inputs and every parameter).
        for (vr, v) in &outputs {
            let d = dependence(t, v);
            let deps = match d {
                Dependence::StateParametersAtInit => parameters.clone(),
                _ => value_references(t, |known| d.on_known_at_init(known)),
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
        array_unknowns(w, "InitialUnknown")
    })
}
