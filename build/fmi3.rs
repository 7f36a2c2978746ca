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
use super::{Attrs, BASE_UNIT_NAMES, LOG_CATEGORIES, base_unit, empty, feeds_through, nested, num};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use std::io;

/// Value references (space-separated) of the rows matching `pred`.
fn value_references(pred: impl Fn(&Variable) -> bool) -> String {
    VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| pred(v))
        .map(|(vr, _)| vr.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

pub fn render(token: &str, version: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_description(&mut w, token, version).expect("writing to a Vec cannot fail");
    let mut xml = String::from_utf8(w.into_inner()).expect("UTF-8");
    xml.push('\n');
    xml
}

fn write_description(w: &mut Writer<Vec<u8>>, token: &str, version: &str) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let root: Attrs = vec![
        ("fmiVersion", "3.0".into()),
        ("modelName", "FlexPlate".into()),
        ("instantiationToken", token.into()),
        (
            "description",
            "Thin rectangular cantilever plate clamped to a hub in large prescribed motion, with \
             dynamic stiffening (Jiang & Li first-order coupling model)"
                .into(),
        ),
        ("author", "FlexPlate developers".into()),
        ("version", version.into()),
        ("license", "MIT".into()),
        ("generationTool", "flexplate build.rs (quick-xml)".into()),
        ("variableNamingConvention", "flat".into()),
    ];
    nested(w, "fmiModelDescription", &root, |w| {
        cosimulation(w)?;
        unit_definitions(w)?;
        type_definitions(w)?;
        nested(w, "LogCategories", &vec![], |w| {
            for (name, description) in LOG_CATEGORIES {
                empty(
                    w,
                    "Category",
                    &vec![
                        ("name", name.to_string()),
                        ("description", description.replace("fmi2", "fmi3")),
                    ],
                )?;
            }
            Ok(())
        })?;
        empty(
            w,
            "DefaultExperiment",
            &vec![
                ("startTime", "0".into()),
                ("stopTime", "10".into()),
                ("stepSize", "0.01".into()),
            ],
        )?;
        model_variables(w)?;
        model_structure(w)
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

fn unit_definitions(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    // "s" first: the unit of the independent variable.
    let mut units: Vec<&str> = vec!["s"];
    for v in VARIABLES {
        if !v.unit.is_empty() && !units.contains(&v.unit) {
            units.push(v.unit);
        }
    }
    nested(w, "UnitDefinitions", &vec![], |w| {
        for unit in units {
            let exps = base_unit(unit);
            nested(w, "Unit", &vec![("name", unit.to_string())], |w| {
                let attrs: Attrs = BASE_UNIT_NAMES
                    .iter()
                    .zip(exps)
                    .filter(|(_, e)| *e != 0)
                    .map(|(n, e)| (*n, e.to_string()))
                    .collect();
                empty(w, "BaseUnit", &attrs)
            })?;
        }
        Ok(())
    })
}

fn type_definitions(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let mut enums: Vec<(&str, &[(&str, &str)])> = Vec::new();
    for v in VARIABLES {
        if let VarType::Enumeration(name, items) = v.ty
            && !enums.iter().any(|(n, _)| *n == name)
        {
            enums.push((name, items));
        }
    }
    nested(w, "TypeDefinitions", &vec![], |w| {
        for (name, items) in enums {
            nested(
                w,
                "EnumerationType",
                &vec![("name", name.to_string())],
                |w| {
                    for (i, (item, description)) in items.iter().enumerate() {
                        empty(
                            w,
                            "Item",
                            &vec![
                                ("name", item.to_string()),
                                ("value", (i + 1).to_string()),
                                ("description", description.to_string()),
                            ],
                        )?;
                    }
                    Ok(())
                },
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
            let (causality, variability, initial) = match v.causality {
                // Inputs: initial defaults to "exact" with a start value.
                Causality::Input => ("input", "continuous", None),
                // Set before fmi3ExitInitializationMode only: "fixed" (none is tunable).
                Causality::Parameter => ("parameter", "fixed", Some("exact")),
                Causality::Output => ("output", "continuous", Some("calculated")),
            };
            if v.ty != VarType::Real && v.causality != Causality::Parameter {
                panic!(
                    "build.rs: non-Real {causality} \"{}\" is not supported",
                    v.name
                );
            }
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
            if matches!(v.ty, VarType::Real | VarType::Integer) {
                if let Some(min) = v.min {
                    attrs.push(("min", num(min)));
                }
                if let Some(max) = v.max {
                    attrs.push(("max", num(max)));
                }
            }
            if v.causality != Causality::Output {
                let start = match v.ty {
                    VarType::Boolean => (v.start != 0.0).to_string(),
                    VarType::Integer | VarType::Enumeration(..) => format!("{}", v.start as i64),
                    VarType::Real => num(v.start),
                };
                attrs.push(("start", start));
            }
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
    let outputs: Vec<(usize, &Variable)> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .collect();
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
