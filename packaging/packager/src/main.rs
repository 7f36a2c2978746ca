//! Writes `FlexPlate.fmu` (FMI 2.0) or `FlexPlate-fmi3.fmu` (FMI 3.0, by the `fmiVersion` of the
//! model description), or FlexSpacecraft's (the binary is named after the description's
//! `modelIdentifier`): a zip with forward-slash paths, deflated, with fixed timestamps (the same
//! inputs give the same bytes).
//!
//! ```text
//! modelDescription.xml
//! binaries/linux64/FlexPlate.so      (FMI 2; the cdylib, renamed from libflexplate.so)
//! binaries/x86_64-linux/FlexPlate.so (FMI 3; the same library, which exports both APIs)
//! documentation/index.html           (and any other file of the documentation folder)
//! ```
//!
//! Before writing, it checks that the library carries the GUID (FMI 2) or instantiationToken
//! (FMI 3) of the model description, so a stale binary can never be packaged with a newer
//! description.
//!
//! Usage: `flexplate-packager --library L --model-description M --documentation D --output O`

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The models the library exports (one cdylib, named after each in its FMU).
const MODEL_IDENTIFIERS: [&str; 2] = ["FlexPlate", "FlexSpacecraft"];

struct Args {
    library: PathBuf,
    model_description: PathBuf,
    documentation: PathBuf,
    output: PathBuf,
}

fn parse_args() -> Result<Args, String> {
    let mut library = None;
    let mut model_description = None;
    let mut documentation = None;
    let mut output = None;
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let slot = match flag.as_str() {
            "--library" => &mut library,
            "--model-description" => &mut model_description,
            "--documentation" => &mut documentation,
            "--output" => &mut output,
            other => return Err(format!("unknown argument {other}")),
        };
        *slot = Some(PathBuf::from(
            it.next().ok_or_else(|| format!("{flag} needs a value"))?,
        ));
    }
    let need = |v: Option<PathBuf>, name: &str| v.ok_or_else(|| format!("missing {name}"));
    Ok(Args {
        library: need(library, "--library")?,
        model_description: need(model_description, "--model-description")?,
        documentation: need(documentation, "--documentation")?,
        output: need(output, "--output")?,
    })
}

/// The value of `attribute="..."` in the model description.
fn attribute<'a>(xml: &'a str, attribute: &str) -> Result<&'a str, String> {
    let key = format!(" {attribute}=\"");
    let start = xml
        .find(&key)
        .ok_or(format!("modelDescription.xml has no {attribute} attribute"))?
        + key.len();
    let len = xml[start..]
        .find('"')
        .ok_or(format!("modelDescription.xml: unterminated {attribute}"))?;
    Ok(&xml[start..start + len])
}

/// The identity attribute and the binaries folder of the description's FMI version.
fn layout(xml: &str) -> Result<(&'static str, &'static str), String> {
    match attribute(xml, "fmiVersion")? {
        "2.0" => Ok(("guid", "linux64")),
        "3.0" => Ok(("instantiationToken", "x86_64-linux")),
        other => Err(format!("fmiVersion {other} is not packaged (2.0 or 3.0)")),
    }
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// Files under `dir`, as (path inside the FMU, bytes), sorted.
fn documentation(dir: &Path) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut files = Vec::new();
    let mut stack = vec![(dir.to_path_buf(), String::from("documentation"))];
    while let Some((path, name)) = stack.pop() {
        let entries =
            fs::read_dir(&path).map_err(|e| format!("cannot list {}: {e}", path.display()))?;
        for entry in entries {
            let entry = entry.map_err(|e| e.to_string())?;
            let child = format!("{name}/{}", entry.file_name().to_string_lossy());
            if entry.path().is_dir() {
                stack.push((entry.path(), child));
            } else {
                files.push((child, read(&entry.path())?));
            }
        }
    }
    files.sort();
    if !files.iter().any(|(n, _)| n == "documentation/index.html") {
        return Err(format!("{} has no index.html", dir.display()));
    }
    Ok(files)
}

fn package(args: &Args) -> Result<(), String> {
    let xml = read(&args.model_description)?;
    let xml_text = std::str::from_utf8(&xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let (id_attribute, platform) = layout(xml_text)?;
    let guid = attribute(xml_text, id_attribute)?;
    let model = attribute(xml_text, "modelIdentifier")?;
    if !MODEL_IDENTIFIERS.contains(&model) {
        return Err(format!(
            "modelDescription.xml declares modelIdentifier {model}, not one of {MODEL_IDENTIFIERS:?}"
        ));
    }
    let library = read(&args.library)?;
    if !library.windows(guid.len()).any(|w| w == guid.as_bytes()) {
        return Err(format!(
            "{} does not contain the {id_attribute} {guid} of {}: rebuild the library",
            args.library.display(),
            args.model_description.display()
        ));
    }

    let mut files = vec![
        ("modelDescription.xml".to_string(), xml.clone(), 0o644),
        (format!("binaries/{platform}/{model}.so"), library, 0o755),
    ];
    for (name, bytes) in documentation(&args.documentation)? {
        files.push((name, bytes, 0o644));
    }

    if let Some(dir) = args.output.parent() {
        fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let out = fs::File::create(&args.output)
        .map_err(|e| format!("cannot create {}: {e}", args.output.display()))?;
    let mut zip = ZipWriter::new(out);
    let zerr = |e: zip::result::ZipError| format!("writing {}: {e}", args.output.display());
    for (name, bytes, mode) in &files {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(*mode);
        zip.start_file(name.as_str(), options).map_err(zerr)?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(zerr)?;
    println!(
        "wrote {} ({id_attribute} {guid}): {}",
        args.output.display(),
        files
            .iter()
            .map(|(n, b, _)| format!("{n} ({} bytes)", b.len()))
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(())
}

fn main() -> ExitCode {
    match parse_args().and_then(|a| package(&a)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("flexplate-packager: {e}");
            ExitCode::FAILURE
        }
    }
}
