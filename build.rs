//! Renders the model descriptions of both models from their variable tables
//! (`src/variables/flexplate.rs`, `src/variables/flexspacecraft.rs`, types in
//! `src/variables/types.rs`) into `modelDescription/<model>/{fmi2,fmi3}/modelDescription.xml`
//! (`flexplate/`, `flexspacecraft/`), and fails the build when a committed copy differs from the rendered one.
//! Set `FLEXPLATE_UPDATE_MODEL_DESCRIPTION=1` to rewrite them, then commit them.
//!
//! Each GUID is a 128-bit FNV-1a hash of its description rendered with an empty guid, so it
//! changes exactly when the description does. They reach the crate as `FLEXPLATE_GUID`,
//! `FLEXPLATE_FMI3_TOKEN`, `FLEXSPACECRAFT_GUID` and `FLEXSPACECRAFT_FMI3_TOKEN`.
//! Value references are the row indices of a table; ModelStructure indices are row + 1.

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use std::io;
use std::path::Path;

#[allow(dead_code)]
mod table {
    include!("src/variables/types.rs");
    pub mod flexplate {
        include!("src/variables/flexplate.rs");
    }
    pub mod flexspacecraft {
        include!("src/variables/flexspacecraft.rs");
    }
}
use table::{Causality, Dependence, ModelTable, VarType, Variable};

#[allow(dead_code)]
mod capabilities {
    include!("src/fmi3/capabilities.rs");
}

#[path = "build/fmi3.rs"]
mod fmi3;

/// Each model: its table, its committed FMI 2 and FMI 3 descriptions and the environment
/// variables that carry their GUID and instantiationToken into the crate.
const MODELS: &[(&ModelTable, &str, &str, &str, &str)] = &[
    (
        &table::flexplate::MODEL,
        "modelDescription/flexplate/fmi2/modelDescription.xml",
        "modelDescription/flexplate/fmi3/modelDescription.xml",
        "FLEXPLATE_GUID",
        "FLEXPLATE_FMI3_TOKEN",
    ),
    (
        &table::flexspacecraft::MODEL,
        "modelDescription/flexspacecraft/fmi2/modelDescription.xml",
        "modelDescription/flexspacecraft/fmi3/modelDescription.xml",
        "FLEXSPACECRAFT_GUID",
        "FLEXSPACECRAFT_FMI3_TOKEN",
    ),
];
/// Shared with the runtime (`src/fmi3/mod.rs`): what the FMI 3 description declares.
const CAPABILITIES: &str = "src/fmi3/capabilities.rs";
const UPDATE_ENV: &str = "FLEXPLATE_UPDATE_MODEL_DESCRIPTION";

/// Log categories; the runtime (`src/slave/log.rs`) uses these names.
const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "state changes and other events (verbose)"),
    (
        "logStatusWarning",
        "messages of calls returning fmi2Warning",
    ),
    (
        "logStatusDiscard",
        "messages of calls returning fmi2Discard",
    ),
    (
        "logStatusError",
        "messages of calls returning fmi2Error (always logged)",
    ),
    (
        "logStatusFatal",
        "messages of calls returning fmi2Fatal (always logged)",
    ),
    ("logAll", "all of the above"),
];

/// SI base-unit exponents [kg, m, s, A, K, mol, cd, rad] of every unit the table may use.
fn base_unit(unit: &str) -> [i32; 8] {
    match unit {
        "1" => [0, 0, 0, 0, 0, 0, 0, 0],
        "m" => [0, 1, 0, 0, 0, 0, 0, 0],
        "rad" => [0, 0, 0, 0, 0, 0, 0, 1],
        "s" => [0, 0, 1, 0, 0, 0, 0, 0],
        "1/s" => [0, 0, -1, 0, 0, 0, 0, 0],
        "rad/s" => [0, 0, -1, 0, 0, 0, 0, 1],
        "rad/s2" => [0, 0, -2, 0, 0, 0, 0, 1],
        "m/s2" => [0, 1, -2, 0, 0, 0, 0, 0],
        "Pa" => [1, -1, -2, 0, 0, 0, 0, 0],
        "kg/m2" => [1, -2, 0, 0, 0, 0, 0, 0],
        "N" => [1, 1, -2, 0, 0, 0, 0, 0],
        "N.m" => [1, 2, -2, 0, 0, 0, 0, 0],
        "J" => [1, 2, -2, 0, 0, 0, 0, 0],
        "kg" => [1, 0, 0, 0, 0, 0, 0, 0],
        "kg.m2" => [1, 2, 0, 0, 0, 0, 0, 0],
        "m/s" => [0, 1, -1, 0, 0, 0, 0, 0],
        "N.s" => [1, 1, -1, 0, 0, 0, 0, 0],
        "N.m.s" => [1, 2, -1, 0, 0, 0, 0, 0],
        "N/m" => [1, 0, -2, 0, 0, 0, 0, 0],
        "N.m/m" => [1, 1, -2, 0, 0, 0, 0, 0],
        other => panic!(
            "build.rs: unit \"{other}\" of the variable table has no definition; add it to base_unit()"
        ),
    }
}
const BASE_UNIT_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src/variables");
    println!("cargo:rerun-if-changed={CAPABILITIES}");
    println!("cargo:rerun-if-changed=build/fmi3.rs");
    println!("cargo:rerun-if-env-changed={UPDATE_ENV}");

    let version = std::env::var("CARGO_PKG_VERSION").unwrap_or_default();
    let mut stale: Vec<String> = Vec::new();
    for &(t, committed, committed3, guid_env, token_env) in MODELS {
        println!("cargo:rerun-if-changed={committed}");
        println!("cargo:rerun-if-changed={committed3}");
        let guid = guid_of(&render(t, "", &version));
        let xml = render(t, &guid, &version);
        println!("cargo:rustc-env={guid_env}={guid}");
        // The FMI 3 instantiationToken plays the GUID's role, derived the same way from the
        // FMI 3 description rendered with an empty token.
        let token = guid_of(&fmi3::render(t, "", &version));
        let xml3 = fmi3::render(t, &token, &version);
        println!("cargo:rustc-env={token_env}={token}");
        stale.extend(
            [(committed, &xml, &guid), (committed3, &xml3, &token)]
                .into_iter()
                .filter_map(|(file, xml, id)| check_or_update(file, xml, id)),
        );
    }
    if stale.is_empty() {
        return;
    }
    for what in &stale {
        eprintln!("error: {what}.");
    }
    eprintln!(
        "The model descriptions are generated from the variable tables and committed. Rewrite them with\n\
         \n    {UPDATE_ENV}=1 cargo build\n\n\
         review the diff (`git diff modelDescription/`) and commit it."
    );
    std::process::exit(1);
}

/// Compares the committed `file` with `xml`; rewrites it when asked to. `Some(reason)` when it
/// is stale and was not rewritten.
fn check_or_update(file: &str, xml: &str, id: &str) -> Option<String> {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR");
    let path = Path::new(&manifest).join(file);
    let committed = std::fs::read_to_string(&path).ok();
    if committed.as_deref() == Some(xml) {
        return None;
    }
    if std::env::var(UPDATE_ENV).is_ok_and(|v| v == "1") {
        std::fs::create_dir_all(path.parent().expect("parent")).expect("create modelDescription/");
        std::fs::write(&path, xml).expect("write modelDescription.xml");
        println!("cargo:warning=rewrote {file} ({id}); commit it");
        return None;
    }
    let what = if committed.is_some() {
        "differs from the one rendered from src/variables/"
    } else {
        "is missing"
    };
    Some(format!("{file} {what}"))
}

/// 128-bit FNV-1a of the text, formatted as a braced UUID.
fn guid_of(text: &str) -> String {
    let mut h: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    for &b in text.as_bytes() {
        h ^= b as u128;
        h = h.wrapping_mul(0x0000_0000_0100_0000_0000_0000_0000_013b);
    }
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// A number as the XML writes it: Rust's shortest round-trip form.
fn num(v: f64) -> String {
    if v == v.trunc() && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

/// The rows matching `pred`, space-separated, numbered from `base`: FMI 2's 1-based
/// ModelVariables indices (base 1), FMI 3's value references (base 0).
fn rows(t: &ModelTable, base: usize, pred: impl Fn(&Variable) -> bool) -> String {
    t.variables
        .iter()
        .enumerate()
        .filter(|(_, v)| pred(v))
        .map(|(i, _)| (i + base).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// 1-based ModelVariables indices (space-separated) of the rows matching `pred`.
fn indices(t: &ModelTable, pred: impl Fn(&Variable) -> bool) -> String {
    rows(t, 1, pred)
}

/// The outputs with their row (value reference).
fn outputs(t: &ModelTable) -> Vec<(usize, &'static Variable)> {
    t.variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .collect()
}

/// (causality, variability, initial) of a row, the same in both descriptions: inputs are
/// continuous without `initial` (it defaults to "exact" with a start value), parameters are
/// set before the end of initialization only ("fixed", none is tunable), outputs are
/// calculated.
fn kind_of(v: &Variable) -> (&'static str, &'static str, Option<&'static str>) {
    match v.causality {
        Causality::Input => ("input", "continuous", None),
        Causality::Parameter => ("parameter", "fixed", Some("exact")),
        Causality::Output => ("output", "continuous", Some("calculated")),
    }
}

/// Only Real variables can be continuous: every non-Real row must be a parameter.
fn check_type(v: &Variable) {
    if v.ty != VarType::Real && v.causality != Causality::Parameter {
        panic!(
            "build.rs: non-Real {} \"{}\" is not supported",
            kind_of(v).0,
            v.name
        );
    }
}

/// `min`/`max` of Real and Integer rows (Boolean and Enumeration have none).
fn push_bounds(v: &Variable, attrs: &mut Attrs) {
    if matches!(v.ty, VarType::Real | VarType::Integer) {
        if let Some(min) = v.min {
            attrs.push(("min", num(min)));
        }
        if let Some(max) = v.max {
            attrs.push(("max", num(max)));
        }
    }
}

/// The `start` attribute of a row that has one (inputs and parameters), in its type's form.
fn push_start(v: &Variable, attrs: &mut Attrs) {
    if v.causality != Causality::Output {
        let start = match v.ty {
            VarType::Boolean => (v.start != 0.0).to_string(),
            VarType::Integer | VarType::Enumeration(..) => format!("{}", v.start as i64),
            VarType::Real => num(v.start),
        };
        attrs.push(("start", start));
    }
}

/// How an output depends on the knowns; every output must be classified in its table.
fn dependence(t: &ModelTable, v: &Variable) -> Dependence {
    t.dependence_of(v.name).unwrap_or_else(|| {
        panic!(
            "build.rs: output \"{}\" of {} is not classified; add it to its table's DEPENDENCE",
            v.name, t.model_identifier
        )
    })
}

type Attrs<'a> = Vec<(&'a str, String)>;

fn empty(w: &mut Writer<Vec<u8>>, name: &str, attrs: &Attrs) -> io::Result<()> {
    let mut e = w.create_element(name);
    for (k, v) in attrs {
        e = e.with_attribute((*k, v.as_str()));
    }
    e.write_empty().map(|_| ())
}

fn nested(
    w: &mut Writer<Vec<u8>>,
    name: &str,
    attrs: &Attrs,
    inner: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>,
) -> io::Result<()> {
    let mut e = w.create_element(name);
    for (k, v) in attrs {
        e = e.with_attribute((*k, v.as_str()));
    }
    e.write_inner_content(inner).map(|_| ())
}

/// A whole document: the XML declaration, what `body` writes, a final newline.
fn document(body: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .and_then(|()| body(&mut w))
        .expect("writing to a Vec cannot fail");
    let mut xml = String::from_utf8(w.into_inner()).expect("UTF-8");
    xml.push('\n');
    xml
}

/// The attributes of `<fmiModelDescription>`; `identity` is FMI 2's guid or FMI 3's
/// instantiationToken.
fn root_attributes(
    t: &ModelTable,
    fmi_version: &str,
    identity: (&'static str, &str),
    version: &str,
) -> Attrs<'static> {
    vec![
        ("fmiVersion", fmi_version.into()),
        ("modelName", t.model_identifier.into()),
        (identity.0, identity.1.into()),
        ("description", t.description.into()),
        ("author", "FlexPlate developers".into()),
        ("version", version.into()),
        ("license", "MIT OR Apache-2.0".into()),
        ("generationTool", "flexplate build.rs (quick-xml)".into()),
        ("variableNamingConvention", "flat".into()),
    ]
}

/// `<LogCategories>`, each description through `describe` (FMI 3 renames the statuses).
fn log_categories(w: &mut Writer<Vec<u8>>, describe: impl Fn(&str) -> String) -> io::Result<()> {
    nested(w, "LogCategories", &vec![], |w| {
        for (name, description) in LOG_CATEGORIES {
            empty(
                w,
                "Category",
                &vec![
                    ("name", name.to_string()),
                    ("description", describe(description)),
                ],
            )?;
        }
        Ok(())
    })
}

fn default_experiment(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    empty(
        w,
        "DefaultExperiment",
        &vec![
            ("startTime", "0".into()),
            ("stopTime", "10".into()),
            ("stepSize", "0.01".into()),
        ],
    )
}

/// `<UnitDefinitions>`: the units of `first`, then every other unit of the table in row
/// order, then those of `last` not yet defined (FMI 3's array variables).
fn unit_definitions(
    t: &ModelTable,
    w: &mut Writer<Vec<u8>>,
    first: &[&'static str],
    last: &[&'static str],
) -> io::Result<()> {
    let mut units: Vec<&str> = first.to_vec();
    let table = t.variables.iter().map(|v| v.unit);
    for unit in table.chain(last.iter().copied()) {
        if !unit.is_empty() && !units.contains(&unit) {
            units.push(unit);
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

/// The enumeration types of the table, each once: (name, items).
type Enumeration = (&'static str, &'static [(&'static str, &'static str)]);

fn enumerations(t: &ModelTable) -> Vec<Enumeration> {
    let mut enums: Vec<Enumeration> = Vec::new();
    for v in t.variables {
        if let VarType::Enumeration(name, items) = v.ty
            && !enums.iter().any(|(n, _)| *n == name)
        {
            enums.push((name, items));
        }
    }
    enums
}

/// The `<Item>`s of an enumeration, numbered from 1.
fn enumeration_items(w: &mut Writer<Vec<u8>>, items: &[(&str, &str)]) -> io::Result<()> {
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
}

fn render(t: &ModelTable, guid: &str, version: &str) -> String {
    document(|w| {
        let root = root_attributes(t, "2.0", ("guid", guid), version);
        nested(w, "fmiModelDescription", &root, |w| {
            cosimulation(t, w)?;
            unit_definitions(t, w, &[], &[])?;
            type_definitions(t, w)?;
            log_categories(w, str::to_string)?;
            default_experiment(w)?;
            model_variables(t, w)?;
            model_structure(t, w)
        })
    })
}

fn cosimulation(t: &ModelTable, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let tr = || "true".to_string();
    let f = || "false".to_string();
    let attrs: Attrs = vec![
        ("modelIdentifier", t.model_identifier.into()),
        ("needsExecutionTool", f()),
        ("canHandleVariableCommunicationStepSize", tr()),
        // fmi2SetRealInputDerivatives, order 1: inputs are ramped linearly over a step.
        ("canInterpolateInputs", tr()),
        ("maxOutputDerivativeOrder", "0".into()),
        ("canRunAsynchronuously", f()),
        ("canBeInstantiatedOnlyOncePerProcess", f()),
        ("canNotUseMemoryManagementFunctions", tr()),
        ("canGetAndSetFMUstate", tr()),
        ("canSerializeFMUstate", tr()),
        // FlexPlate: exact partial derivatives of the outputs with respect to the inputs.
        (
            "providesDirectionalDerivative",
            t.provides_directional_derivatives.to_string(),
        ),
    ];
    empty(w, "CoSimulation", &attrs)
}

fn type_definitions(t: &ModelTable, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    nested(w, "TypeDefinitions", &vec![], |w| {
        for (name, items) in enumerations(t) {
            nested(w, "SimpleType", &vec![("name", name.to_string())], |w| {
                nested(w, "Enumeration", &vec![], |w| enumeration_items(w, items))
            })?;
        }
        Ok(())
    })
}

fn model_variables(t: &ModelTable, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    nested(w, "ModelVariables", &vec![], |w| {
        for (vr, v) in t.variables.iter().enumerate() {
            check_type(v);
            let (causality, variability, initial) = kind_of(v);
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
            let mut ty_attrs: Attrs = Vec::new();
            let ty = match v.ty {
                VarType::Real => {
                    if !v.unit.is_empty() {
                        ty_attrs.push(("unit", v.unit.to_string()));
                    }
                    "Real"
                }
                VarType::Integer => "Integer",
                VarType::Boolean => "Boolean",
                VarType::Enumeration(name, _) => {
                    ty_attrs.push(("declaredType", name.to_string()));
                    "Enumeration"
                }
            };
            push_bounds(v, &mut ty_attrs);
            push_start(v, &mut ty_attrs);
            nested(w, "ScalarVariable", &attrs, |w| empty(w, ty, &ty_attrs))?;
        }
        Ok(())
    })
}

fn model_structure(t: &ModelTable, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let outputs = outputs(t);
    // Outputs list the inputs a feedthrough output depends on; InitialUnknowns the knowns at
    // initialization: the inputs it feeds through from and the parameters (initial="exact":
    // the rigid-body part of the root loads depends on the geometry and density, the elastic
    // part on the discretization). Deflections and strain energy depend on neither (they
    // start at zero).
    let unknowns = |w: &mut Writer<Vec<u8>>, element: &str, at_init: bool| {
        nested(w, element, &vec![], |w| {
            for (i, v) in &outputs {
                let d = dependence(t, v);
                let deps = indices(t, |known| {
                    if at_init {
                        d.on_known_at_init(known)
                    } else {
                        d.on_input(known)
                    }
                });
                empty(
                    w,
                    "Unknown",
                    &vec![("index", (i + 1).to_string()), ("dependencies", deps)],
                )?;
            }
            Ok(())
        })
    };
    nested(w, "ModelStructure", &vec![], |w| {
        unknowns(w, "Outputs", false)?;
        unknowns(w, "InitialUnknowns", true)
    })
}
