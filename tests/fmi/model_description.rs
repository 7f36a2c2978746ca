//! The committed model descriptions (FMI 2.0 and 3.0,
//! `modelDescription/<model>/{fmi2,fmi3}/modelDescription.xml`) agree with the variable table
//! and the runtime.

use flexplate::fmi3::capabilities::TIME_VALUE_REFERENCE;
use flexplate::slave::log::{Category, LOG_ALL};
use flexplate::variables::flexplate::{
    ARRAYS, VARIABLES, array_value_reference, index_of, is_structural,
};
use flexplate::variables::{Causality, Dimension, VarType};
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use std::collections::BTreeSet;

const GUID: &str = flexplate::slave::flexplate::IDENTITY.guid;
const MODEL_IDENTIFIER: &str = flexplate::slave::flexplate::IDENTITY.model_identifier;

#[derive(Debug, Default)]
struct Element {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Element>,
}

impl Element {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn child(&self, name: &str) -> &Element {
        self.children
            .iter()
            .find(|c| c.name == name)
            .unwrap_or_else(|| panic!("<{}> has no <{name}>", self.name))
    }

    fn all(&self, name: &str) -> Vec<&Element> {
        self.children.iter().filter(|c| c.name == name).collect()
    }
}

fn element(e: &BytesStart) -> Element {
    Element {
        name: e.name().as_ref().to_string(),
        attrs: e
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                (
                    a.key.as_ref().to_string(),
                    a.normalized_value(XmlVersion::Implicit1_0)
                        .unwrap()
                        .into_owned(),
                )
            })
            .collect(),
        children: Vec::new(),
    }
}

/// The FMI 2.0 description.
fn parse() -> Element {
    parse_file("modelDescription/flexplate/fmi2/modelDescription.xml")
}

/// The FMI 3.0 description.
fn parse3() -> Element {
    parse_file("modelDescription/flexplate/fmi3/modelDescription.xml")
}

/// The root element of the committed file at `path` (relative to the crate).
fn parse_file(path: &str) -> Element {
    let path = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
    let xml = std::fs::read_to_string(path).unwrap();
    let mut reader = Reader::from_str(&xml);
    let mut stack = vec![Element::default()];
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) => stack.push(element(&e)),
            Event::Empty(e) => stack.last_mut().unwrap().children.push(element(&e)),
            Event::End(_) => {
                let done = stack.pop().unwrap();
                stack.last_mut().unwrap().children.push(done);
            }
            Event::Eof => break,
            _ => {}
        }
    }
    let mut doc = stack.pop().unwrap();
    assert_eq!(doc.children.len(), 1);
    doc.children.pop().unwrap()
}

fn indices(text: &str) -> Vec<usize> {
    text.split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect()
}

fn rows(pred: impl Fn(Causality) -> bool) -> Vec<usize> {
    (0..VARIABLES.len())
        .filter(|&i| pred(VARIABLES[i].causality))
        .map(|i| i + 1)
        .collect()
}

#[test]
fn header_and_capabilities() {
    let md = parse();
    assert_eq!(md.name, "fmiModelDescription");
    assert_eq!(md.attr("fmiVersion"), Some("2.0"));
    assert_eq!(md.attr("modelName"), Some("FlexPlate"));
    assert_eq!(md.attr("guid"), Some(GUID));
    assert_eq!(md.attr("version"), Some(env!("CARGO_PKG_VERSION")));
    assert_eq!(md.attr("license"), Some("MIT OR Apache-2.0"));
    assert_eq!(md.attr("variableNamingConvention"), Some("flat"));
    for key in ["author", "generationTool"] {
        assert!(md.attr(key).is_some_and(|v| !v.is_empty()), "{key}");
    }
    let guid = GUID.as_bytes();
    assert_eq!(guid.len(), 38);
    assert_eq!((guid[0], guid[37]), (b'{', b'}'));

    let cs = md.child("CoSimulation");
    assert_eq!(cs.attr("modelIdentifier"), Some(MODEL_IDENTIFIER));
    for key in [
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "canInterpolateInputs",
        "canNotUseMemoryManagementFunctions",
    ] {
        assert_eq!(cs.attr(key), Some("true"), "{key}");
    }
    assert_eq!(cs.attr("maxOutputDerivativeOrder"), Some("0"));
    assert_eq!(
        cs.attr("canBeInstantiatedOnlyOncePerProcess"),
        Some("false")
    );
    assert!(md.all("ModelExchange").is_empty());

    let de = md.child("DefaultExperiment");
    assert_eq!(de.attr("startTime"), Some("0"));
    assert_eq!(de.attr("stopTime"), Some("10"));
    assert_eq!(de.attr("stepSize"), Some("0.01"));

    // Every category the runtime logs under is declared.
    let declared: BTreeSet<&str> = md
        .child("LogCategories")
        .all("Category")
        .iter()
        .map(|c| c.attr("name").unwrap())
        .collect();
    for c in Category::ALL {
        assert!(declared.contains(c.name()), "{}", c.name());
    }
    assert!(declared.contains(LOG_ALL));
}

#[test]
fn every_variable_matches_the_table() {
    let md = parse();
    let units: BTreeSet<&str> = md
        .child("UnitDefinitions")
        .all("Unit")
        .iter()
        .map(|u| u.attr("name").unwrap())
        .collect();
    let vars = md.child("ModelVariables").all("ScalarVariable");
    assert_eq!(vars.len(), VARIABLES.len());
    for (row, (sv, v)) in vars.iter().zip(VARIABLES).enumerate() {
        let name = v.name;
        assert_eq!(sv.attr("name"), Some(name));
        assert_eq!(sv.attr("valueReference"), Some(row.to_string().as_str()));
        assert_eq!(sv.attr("description"), Some(v.description), "{name}");
        let (causality, variability, initial) = match v.causality {
            Causality::Input => ("input", "continuous", None),
            Causality::Parameter => ("parameter", "fixed", Some("exact")),
            Causality::Output => ("output", "continuous", Some("calculated")),
        };
        assert_eq!(sv.attr("causality"), Some(causality), "{name}");
        assert_eq!(sv.attr("variability"), Some(variability), "{name}");
        assert_eq!(sv.attr("initial"), initial, "{name}");
        assert_eq!(sv.children.len(), 1, "{name}");
        let ty = &sv.children[0];
        let expected_ty = match v.ty {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::Enumeration(..) => "Enumeration",
        };
        assert_eq!(ty.name, expected_ty, "{name}");
        let start = ty.attr("start");
        if v.causality == Causality::Output {
            assert_eq!(start, None, "{name}: outputs have no start");
        } else {
            let start = start.unwrap_or_else(|| panic!("{name} has no start"));
            let value = match v.ty {
                VarType::Boolean => match start {
                    "true" => 1.0,
                    "false" => 0.0,
                    other => panic!("{name}: start {other}"),
                },
                _ => start.parse::<f64>().unwrap(),
            };
            assert_eq!(value, v.start, "{name}");
        }
        match v.ty {
            VarType::Real if !v.unit.is_empty() => {
                assert_eq!(ty.attr("unit"), Some(v.unit), "{name}");
                assert!(
                    units.contains(v.unit),
                    "unit {} of {name} is defined",
                    v.unit
                );
            }
            VarType::Enumeration(declared, items) => {
                assert_eq!(ty.attr("declaredType"), Some(declared));
                let simple = md
                    .child("TypeDefinitions")
                    .all("SimpleType")
                    .into_iter()
                    .find(|t| t.attr("name") == Some(declared))
                    .expect("declared type");
                let xml_items = simple.child("Enumeration").all("Item");
                assert_eq!(xml_items.len(), items.len());
                for (k, (item, (n, _))) in xml_items.iter().zip(items).enumerate() {
                    assert_eq!(item.attr("name"), Some(*n));
                    assert_eq!(item.attr("value"), Some((k + 1).to_string().as_str()));
                }
            }
            _ => assert_eq!(ty.attr("unit"), None, "{name}"),
        }
        if !matches!(v.ty, VarType::Boolean | VarType::Enumeration(..)) {
            let bound = |key| ty.attr(key).map(|s| s.parse::<f64>().unwrap());
            assert_eq!(bound("min"), v.min, "{name}");
            assert_eq!(bound("max"), v.max, "{name}");
        }
    }
}

#[test]
fn model_structure_is_computed_from_the_table() {
    let md = parse();
    let ms = md.child("ModelStructure");
    let inputs = rows(|c| c == Causality::Input);
    let knowns_at_init = rows(|c| c != Causality::Output);
    let outputs = rows(|c| c == Causality::Output);
    let state_only = |i: usize| {
        let n = VARIABLES[i - 1].name;
        n.starts_with("tip_") || n == "strain_energy"
    };

    let listed: Vec<&Element> = ms.child("Outputs").all("Unknown");
    let idx: Vec<usize> = listed
        .iter()
        .map(|u| u.attr("index").unwrap().parse().unwrap())
        .collect();
    assert_eq!(idx, outputs, "every output, in order");
    for (u, &i) in listed.iter().zip(&idx) {
        assert_eq!(VARIABLES[i - 1].causality, Causality::Output);
        let deps = indices(u.attr("dependencies").expect("explicit dependencies"));
        let name = VARIABLES[i - 1].name;
        if state_only(i) {
            assert!(deps.is_empty(), "{name} does not feed through");
        } else {
            assert!(name.starts_with("root_"), "{name}");
            assert_eq!(deps, inputs, "{name} feeds through from every input");
        }
        assert!(u.attr("dependenciesKind").is_none());
    }

    // InitialUnknowns: exactly the outputs with initial="calculated" (all of them).
    let initial: Vec<&Element> = ms.child("InitialUnknowns").all("Unknown");
    let idx: Vec<usize> = initial
        .iter()
        .map(|u| u.attr("index").unwrap().parse().unwrap())
        .collect();
    assert_eq!(idx, outputs);
    for (u, &i) in initial.iter().zip(&idx) {
        let deps = indices(u.attr("dependencies").unwrap());
        if state_only(i) {
            assert!(deps.is_empty());
        } else {
            // The knowns of initialization: inputs and exact parameters.
            assert_eq!(deps, knowns_at_init);
        }
    }
    assert!(ms.all("Derivatives").is_empty());
}

#[test]
fn documentation_names_every_variable_and_category() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/packaging/documentation/index.html"
    );
    let html = std::fs::read_to_string(path).unwrap();
    for v in VARIABLES {
        assert!(
            html.contains(v.name),
            "documentation/index.html misses {}",
            v.name
        );
    }
    for c in Category::ALL {
        assert!(
            html.contains(c.name()),
            "documentation/index.html misses {}",
            c.name()
        );
    }
}

#[test]
fn documentation_states_the_parameter_defaults_of_the_table() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/packaging/documentation/index.html"
    );
    let html = std::fs::read_to_string(path).unwrap();
    for v in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let row = format!("<tr><td>{}</td><td>parameter</td>", v.name);
        let at = html
            .find(&row)
            .unwrap_or_else(|| panic!("documentation has no row for {}", v.name));
        // The default is the fourth cell of the row.
        let cells: Vec<&str> = html[at..]
            .split("<td>")
            .skip(1)
            .take(4)
            .map(|c| c.split("</td>").next().unwrap())
            .collect();
        let stated = match cells[3] {
            "true" => 1.0,
            "false" => 0.0,
            s => s
                .parse::<f64>()
                .unwrap_or_else(|_| panic!("{}: default '{s}' is not a number", v.name)),
        };
        assert_eq!(
            stated, v.start,
            "documentation/index.html states {} = {stated}, the table {}",
            v.name, v.start
        );
    }
}

// ---- FMI 3.0 -------------------------------------------------------------------------------

/// The `<ModelVariables>` child with value reference `vr`.
fn variable3(md: &Element, vr: u32) -> &Element {
    let vr = vr.to_string();
    let found: Vec<&Element> = md
        .child("ModelVariables")
        .children
        .iter()
        .filter(|v| v.attr("valueReference") == Some(vr.as_str()))
        .collect();
    assert_eq!(found.len(), 1, "value reference {vr}");
    found[0]
}

fn value_references(text: &str) -> Vec<u32> {
    text.split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect()
}

#[test]
fn fmi3_rows_keep_the_table_names_and_value_references() {
    let md = parse3();
    assert_eq!(md.attr("fmiVersion"), Some("3.0"));
    for (row, v) in VARIABLES.iter().enumerate() {
        let var = variable3(&md, row as u32);
        assert_eq!(var.attr("name"), Some(v.name));
        let expected = match v.ty {
            _ if is_structural(v.name) => "UInt64",
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
            VarType::Enumeration(..) => "Enumeration",
        };
        assert_eq!(var.name, expected, "{}", v.name);
    }
}

#[test]
fn fmi3_structural_parameters_are_uint64_with_the_table_bounds() {
    let md = parse3();
    let structural: Vec<&str> = VARIABLES
        .iter()
        .map(|v| v.name)
        .filter(|n| is_structural(n))
        .collect();
    assert_eq!(structural, ["n_elements_length", "n_elements_width"]);
    for name in structural {
        let row = index_of(name).unwrap();
        let v = &VARIABLES[row];
        let var = variable3(&md, row as u32);
        assert_eq!(var.name, "UInt64", "{name}");
        assert_eq!(var.attr("name"), Some(name));
        assert_eq!(var.attr("causality"), Some("structuralParameter"), "{name}");
        assert_eq!(var.attr("variability"), Some("fixed"), "{name}");
        // FMI 3.0: "exact" is the only initial of a fixed structural parameter.
        assert_eq!(var.attr("initial"), Some("exact"), "{name}");
        assert!(
            var.children.is_empty(),
            "{name}: a structural parameter has no <Dimension>"
        );
        let int = |key: &str| -> Option<u64> {
            var.attr(key)
                .map(|s| s.parse::<u64>().unwrap_or_else(|_| panic!("{name} {key}")))
        };
        let start = int("start").unwrap_or_else(|| panic!("{name} has no start"));
        assert!(
            start > 0,
            "{name}: a dimension's structural parameter starts > 0"
        );
        assert_eq!(start as f64, v.start, "{name}");
        assert_eq!(int("min").map(|m| m as f64), v.min, "{name}");
        assert_eq!(int("max").map(|m| m as f64), v.max, "{name}");
    }
}

#[test]
fn fmi3_declares_the_array_outputs_with_their_dimensions() {
    let md = parse3();
    let units: BTreeSet<&str> = md
        .child("UnitDefinitions")
        .all("Unit")
        .iter()
        .map(|u| u.attr("name").unwrap())
        .collect();
    let names: Vec<&str> = ARRAYS.iter().map(|a| a.name).collect();
    assert_eq!(names, ["deflection_u3", "root_edge_moment"]);
    assert_eq!(array_value_reference(0) as usize, VARIABLES.len());
    for (i, a) in ARRAYS.iter().enumerate() {
        let var = variable3(&md, array_value_reference(i));
        assert_eq!(var.name, "Float64");
        assert_eq!(var.attr("name"), Some(a.name));
        assert_eq!(var.attr("description"), Some(a.description));
        assert_eq!(var.attr("causality"), Some("output"));
        assert_eq!(var.attr("variability"), Some("continuous"));
        assert_eq!(var.attr("initial"), Some("calculated"));
        assert_eq!(var.attr("start"), None);
        assert_eq!(var.attr("unit"), Some(a.unit));
        assert!(units.contains(a.unit), "unit {} is defined", a.unit);
        let dims = var.all("Dimension");
        assert_eq!(dims.len(), var.children.len(), "only <Dimension> children");
        assert_eq!(dims.len(), a.dimensions.len());
        for (d, expected) in dims.iter().zip(a.dimensions) {
            match *expected {
                Dimension::Parameter(p) => {
                    let vr = index_of(p).unwrap() as u32;
                    assert_eq!(d.attrs.len(), 1);
                    assert_eq!(d.attr("valueReference"), Some(vr.to_string().as_str()));
                    let sized_by = variable3(&md, vr);
                    assert_eq!(sized_by.name, "UInt64", "{p}");
                    assert_eq!(sized_by.attr("causality"), Some("structuralParameter"));
                }
                Dimension::Fixed(n) => {
                    assert_eq!(d.attrs.len(), 1);
                    assert_eq!(d.attr("start"), Some(n.to_string().as_str()));
                }
            }
        }
    }
    // deflection_u3 spelled out: [n_elements_length][n_elements_width][4], unit m.
    let u3 = variable3(&md, array_value_reference(0));
    assert_eq!(u3.attr("unit"), Some("m"));
    let dims: Vec<(Option<&str>, Option<&str>)> = u3
        .all("Dimension")
        .iter()
        .map(|d| (d.attr("valueReference"), d.attr("start")))
        .collect();
    let (length, width) = (
        index_of("n_elements_length").unwrap().to_string(),
        index_of("n_elements_width").unwrap().to_string(),
    );
    assert_eq!(
        dims,
        [
            (Some(length.as_str()), None),
            (Some(width.as_str()), None),
            (None, Some("4"))
        ]
    );
    // root_edge_moment: [n_elements_width][2] (the two root corners of each root element).
    let moment = variable3(&md, array_value_reference(1));
    assert_eq!(moment.attr("unit"), Some("N.m/m"));
    let dims: Vec<(Option<&str>, Option<&str>)> = moment
        .all("Dimension")
        .iter()
        .map(|d| (d.attr("valueReference"), d.attr("start")))
        .collect();
    assert_eq!(dims, [(Some(width.as_str()), None), (None, Some("2"))]);
}

#[test]
fn fmi3_value_references_are_unique() {
    let md = parse3();
    let vrs: Vec<u32> = md
        .child("ModelVariables")
        .children
        .iter()
        .map(|v| v.attr("valueReference").unwrap().parse().unwrap())
        .collect();
    let unique: BTreeSet<u32> = vrs.iter().copied().collect();
    assert_eq!(
        unique.len(),
        vrs.len(),
        "a value reference is used twice: {vrs:?}"
    );
    assert_eq!(vrs.len(), VARIABLES.len() + ARRAYS.len() + 1);
    assert_eq!(TIME_VALUE_REFERENCE, 1_000_000);
    let time = variable3(&md, TIME_VALUE_REFERENCE);
    assert_eq!(time.attr("name"), Some("time"));
    assert_eq!(time.attr("causality"), Some("independent"));
}

#[test]
fn fmi3_model_structure_lists_the_array_and_only_knowns() {
    let md = parse3();
    let vars = &md.child("ModelVariables").children;
    let vr_of = |v: &Element| -> u32 { v.attr("valueReference").unwrap().parse().unwrap() };
    let with = |pred: &dyn Fn(&Element) -> bool| -> BTreeSet<u32> {
        vars.iter().filter(|v| pred(v)).map(vr_of).collect()
    };
    let outputs = with(&|v| v.attr("causality") == Some("output"));
    let inputs = with(&|v| v.attr("causality") == Some("input"));
    // Knowns at communication points (FMI 3.0 Model Structure): inputs, parameters
    // (causality="parameter"), the independent variable (this FMU exposes no states).
    let knowns_at_steps = with(&|v| {
        matches!(
            v.attr("causality"),
            Some("input" | "parameter" | "independent")
        )
    });
    // Knowns in Initialization Mode: inputs, variables with initial="exact" (the parameters,
    // structural ones included), the independent variable.
    let knowns_at_init = with(&|v| {
        matches!(v.attr("causality"), Some("input" | "independent"))
            || v.attr("initial") == Some("exact")
    });
    for name in ["n_elements_length", "n_elements_width"] {
        let vr = index_of(name).unwrap() as u32;
        assert!(
            knowns_at_init.contains(&vr),
            "{name} is known at initialization"
        );
    }
    let (u3, moment) = (array_value_reference(0), array_value_reference(1));
    assert!(outputs.contains(&u3) && outputs.contains(&moment));

    let ms = md.child("ModelStructure");
    for (element, knowns) in [
        ("Output", &knowns_at_steps),
        ("InitialUnknown", &knowns_at_init),
    ] {
        let listed = ms.all(element);
        let vrs: Vec<u32> = listed.iter().map(|u| vr_of(u)).collect();
        // Every output (all have initial="calculated"), once, in value-reference order.
        let expected: Vec<u32> = outputs.iter().copied().collect();
        assert_eq!(vrs, expected, "<{element}>s");
        for u in &listed {
            let vr = vr_of(u);
            let deps = value_references(u.attr("dependencies").expect("explicit dependencies"));
            for d in &deps {
                assert!(
                    knowns.contains(d),
                    "<{element} {vr}> depends on {d}, not a known"
                );
            }
            if vr == u3 {
                assert!(
                    deps.is_empty(),
                    "deflection_u3 is a function of the state alone"
                );
            } else if vr == moment {
                // The clamp's reactions read the acceleration: it feeds through.
                let expected = if element == "Output" {
                    inputs.clone()
                } else {
                    knowns_at_init.iter().copied().filter(|&k| k < u3).collect()
                };
                assert_eq!(deps.iter().copied().collect::<BTreeSet<_>>(), expected);
            } else if element == "Output" {
                assert!(deps.is_empty() || deps.iter().copied().collect::<BTreeSet<_>>() == inputs);
            }
        }
    }
}

#[test]
fn fmi2_has_no_array_and_no_structural_parameter() {
    let md = parse();
    let vars = md.child("ModelVariables").all("ScalarVariable");
    for a in ARRAYS {
        assert!(
            vars.iter().all(|v| v.attr("name") != Some(a.name)),
            "FMI 2.0 has no arrays: {}",
            a.name
        );
    }
    for name in ["n_elements_length", "n_elements_width"] {
        let v = vars.iter().find(|v| v.attr("name") == Some(name)).unwrap();
        assert_eq!(v.attr("causality"), Some("parameter"));
        assert_eq!(v.children[0].name, "Integer");
    }
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/flexplate/fmi2/modelDescription.xml"
    ))
    .unwrap();
    assert!(!xml.contains("deflection_u3"));
    assert!(!xml.contains("structuralParameter"));
    assert!(!xml.contains("Dimension"));
}

// ---- FlexSpacecraft ------------------------------------------------------------------------

const SPACECRAFT_GUID: &str = flexplate::slave::flexspacecraft::IDENTITY.guid;
const SPACECRAFT_INSTANTIATION_TOKEN: &str =
    flexplate::slave::flexspacecraft::IDENTITY.instantiation_token;
use flexplate::variables::{flexplate as plate_table, flexspacecraft};

/// The feedthrough, typed here independently of the table: the accelerations and the plates'
/// loads depend on all the inputs at the same instant, the angular momentum on the wheels'
/// momentum ([`SPACECRAFT_WHEEL_FEEDTHROUGH`]); nothing else does.
const SPACECRAFT_FEEDTHROUGH: [&str; 12] = [
    "domega_1",
    "domega_2",
    "domega_3",
    "accel_1",
    "accel_2",
    "accel_3",
    "plates_force_1",
    "plates_force_2",
    "plates_force_3",
    "plates_moment_1",
    "plates_moment_2",
    "plates_moment_3",
];

/// The outputs that depend at once on the wheels' momentum alone: the angular momentum, which
/// carries it.
const SPACECRAFT_WHEEL_FEEDTHROUGH: [&str; 3] = [
    "angular_momentum_1",
    "angular_momentum_2",
    "angular_momentum_3",
];

const SPACECRAFT_WHEELS: [&str; 3] = ["wheel_momentum_1", "wheel_momentum_2", "wheel_momentum_3"];

/// Whether a FlexSpacecraft output feeds through: the list above, and each plate's loads and
/// root stress and strain (the clamp's reactions read the plate's acceleration).
fn spacecraft_feeds_through(name: &str) -> bool {
    SPACECRAFT_FEEDTHROUGH.contains(&name)
        || [
            "plate_force_",
            "plate_moment_",
            "root_stress_max_",
            "root_strain_max_",
        ]
        .iter()
        .any(|prefix| name.starts_with(prefix))
}

/// Outputs that start at values fixed whatever the parameters (identity attitude, O at rest at
/// the origin).
const SPACECRAFT_FIXED_AT_START: [&str; 10] = [
    "attitude_q0",
    "attitude_q1",
    "attitude_q2",
    "attitude_q3",
    "position_1",
    "position_2",
    "position_3",
    "velocity_1",
    "velocity_2",
    "velocity_3",
];

#[test]
fn spacecraft_fmi2_description_is_its_table_with_exactly_the_feedthrough() {
    let md = parse_file("modelDescription/flexspacecraft/fmi2/modelDescription.xml");
    assert_eq!(md.attr("fmiVersion"), Some("2.0"));
    assert_eq!(md.attr("modelName"), Some("FlexSpacecraft"));
    assert_eq!(md.attr("guid"), Some(SPACECRAFT_GUID));
    assert_ne!(SPACECRAFT_GUID, GUID);
    let cs = md.child("CoSimulation");
    assert_eq!(cs.attr("modelIdentifier"), Some("FlexSpacecraft"));
    assert_eq!(cs.attr("providesDirectionalDerivative"), Some("true"));
    assert_eq!(cs.attr("canInterpolateInputs"), Some("true"));
    assert_eq!(cs.attr("canSerializeFMUstate"), Some("true"));

    let table = flexspacecraft::VARIABLES;
    let vars = md.child("ModelVariables").all("ScalarVariable");
    assert_eq!(vars.len(), table.len());
    let mut inputs = Vec::new();
    let mut wheels = Vec::new();
    let mut knowns_at_init = Vec::new();
    let mut wheels_at_init = Vec::new();
    let mut outputs = Vec::new();
    for (row, (sv, v)) in vars.iter().zip(table).enumerate() {
        assert_eq!(sv.attr("name"), Some(v.name));
        assert_eq!(sv.attr("valueReference"), Some(row.to_string().as_str()));
        let causality = match v.causality {
            Causality::Input => "input",
            Causality::Parameter => "parameter",
            Causality::Output => "output",
        };
        assert_eq!(sv.attr("causality"), Some(causality), "{}", v.name);
        match v.causality {
            Causality::Input => {
                inputs.push(row + 1);
                knowns_at_init.push(row + 1);
                if SPACECRAFT_WHEELS.contains(&v.name) {
                    wheels.push(row + 1);
                    wheels_at_init.push(row + 1);
                }
            }
            Causality::Parameter => {
                knowns_at_init.push(row + 1);
                wheels_at_init.push(row + 1);
            }
            Causality::Output => outputs.push((row + 1, v.name)),
        }
    }
    let names = |c: Causality| -> Vec<&str> {
        table
            .iter()
            .filter(|v| v.causality == c)
            .map(|v| v.name)
            .collect()
    };
    assert_eq!(
        names(Causality::Input),
        [
            "torque_1",
            "torque_2",
            "torque_3",
            "force_1",
            "force_2",
            "force_3",
            "wheel_momentum_1",
            "wheel_momentum_2",
            "wheel_momentum_3"
        ]
    );
    assert_eq!(outputs.len(), 78);

    let ms = md.child("ModelStructure");
    for (element, knowns, wheel_knowns) in [
        ("Outputs", &inputs, &wheels),
        ("InitialUnknowns", &knowns_at_init, &wheels_at_init),
    ] {
        let unknowns = ms.child(element).all("Unknown");
        let listed: Vec<usize> = unknowns
            .iter()
            .map(|u| u.attr("index").unwrap().parse().unwrap())
            .collect();
        let expected: Vec<usize> = outputs.iter().map(|o| o.0).collect();
        assert_eq!(listed, expected, "<{element}>");
        for (u, (_, name)) in unknowns.iter().zip(&outputs) {
            let deps = indices(u.attr("dependencies").unwrap());
            if spacecraft_feeds_through(name) {
                assert_eq!(&deps, knowns, "{element} {name}");
            } else if SPACECRAFT_WHEEL_FEEDTHROUGH.contains(name) {
                // The wheels' momentum (and at initialization every parameter).
                assert_eq!(&deps, wheel_knowns, "{element} {name}");
            } else {
                assert!(deps.is_empty(), "{element} {name}: {deps:?}");
            }
        }
    }
}

#[test]
fn spacecraft_fmi3_description_is_its_table_with_exactly_the_feedthrough() {
    let md = parse_file("modelDescription/flexspacecraft/fmi3/modelDescription.xml");
    assert_eq!(md.attr("fmiVersion"), Some("3.0"));
    assert_eq!(md.attr("modelName"), Some("FlexSpacecraft"));
    assert_eq!(
        md.attr("instantiationToken"),
        Some(SPACECRAFT_INSTANTIATION_TOKEN)
    );
    let cs = md.child("CoSimulation");
    assert_eq!(cs.attr("modelIdentifier"), Some("FlexSpacecraft"));
    assert_eq!(cs.attr("providesDirectionalDerivatives"), Some("true"));
    assert_eq!(cs.attr("providesAdjointDerivatives"), Some("true"));

    let table = flexspacecraft::VARIABLES;
    let vars = &md.child("ModelVariables").children;
    assert_eq!(vars[0].attr("name"), Some("time"));
    assert_eq!(vars.len(), table.len() + 1, "time and the rows; no arrays");
    let vr_text = |c: Causality| -> Vec<u32> {
        (0..table.len() as u32)
            .filter(|&r| table[r as usize].causality == c)
            .collect()
    };
    for (row, v) in table.iter().enumerate() {
        let e = variable3(&md, row as u32);
        assert_eq!(e.attr("name"), Some(v.name));
        let element = match v.ty {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
            VarType::Enumeration(..) => "Enumeration",
        };
        assert_eq!(e.name, element, "{}", v.name);
    }
    let inputs = vr_text(Causality::Input);
    let parameters = vr_text(Causality::Parameter);
    let mut knowns_at_init: Vec<u32> = inputs.iter().chain(&parameters).copied().collect();
    knowns_at_init.sort();
    let outputs = vr_text(Causality::Output);
    let wheels: Vec<u32> = SPACECRAFT_WHEELS
        .iter()
        .map(|n| flexspacecraft::index_of(n).unwrap() as u32)
        .collect();
    let mut wheels_at_init: Vec<u32> = wheels.iter().chain(&parameters).copied().collect();
    wheels_at_init.sort();
    let ms = md.child("ModelStructure");
    for element in ["Output", "InitialUnknown"] {
        let listed = ms.all(element);
        let vrs: Vec<u32> = listed
            .iter()
            .map(|u| u.attr("valueReference").unwrap().parse().unwrap())
            .collect();
        assert_eq!(vrs, outputs, "<{element}>");
        for (u, &vr) in listed.iter().zip(&outputs) {
            let name = table[vr as usize].name;
            let deps = value_references(u.attr("dependencies").unwrap());
            let feedthrough = spacecraft_feeds_through(name);
            let from_wheels = SPACECRAFT_WHEEL_FEEDTHROUGH.contains(&name);
            let expected: &[u32] = match element {
                "Output" if feedthrough => &inputs,
                "Output" if from_wheels => &wheels,
                "Output" => &[],
                _ if feedthrough => &knowns_at_init,
                _ if from_wheels => &wheels_at_init,
                _ if SPACECRAFT_FIXED_AT_START.contains(&name) => &[],
                // The start spin, deflections, momenta and energies follow omega_start.
                _ => &parameters,
            };
            assert_eq!(deps, expected, "<{element}> {name}");
        }
    }
}

#[test]
fn spacecraft_plate_parameters_are_flexplates() {
    for p in plate_table::PLATE_PARAMETERS {
        let row = flexspacecraft::index_of(p.name).expect("every plate parameter");
        let s = &flexspacecraft::VARIABLES[row];
        assert_eq!(
            (s.causality, s.ty, s.unit, s.start, s.min, s.max),
            (p.causality, p.ty, p.unit, p.start, p.min, p.max),
            "{}",
            p.name
        );
    }
    let hub = |name: &str| {
        let v = &flexspacecraft::VARIABLES[flexspacecraft::index_of(name).unwrap()];
        (v.ty, v.start, v.min, v.max)
    };
    assert_eq!(hub("hub_mass"), (VarType::Real, 50.0, Some(0.0), None));
    assert_eq!(hub("hub_inertia_22"), (VarType::Real, 5.0, Some(0.0), None));
    assert_eq!(hub("hub_inertia_13"), (VarType::Real, 0.0, None, None));
    assert_eq!(
        hub("n_plates"),
        (VarType::Integer, 2.0, Some(1.0), Some(4.0))
    );
    assert_eq!(hub("omega_start_2"), (VarType::Real, 0.0, None, None));
}
