//! Writes `FlexPlate.fmu` (FMI 2.0) or `FlexPlate-fmi3.fmu` (FMI 3.0, by the `fmiVersion` of the
//! model description; the binaries are named after its `modelIdentifier`): a zip with forward-slash paths, deflated, with fixed timestamps (the same
//! inputs give the same bytes).
//!
//! ```text
//! modelDescription.xml
//! binaries/linux64/FlexPlate.so         (FMI 2; the cdylib, renamed from libflexplate.so)
//! binaries/x86_64-linux/FlexPlate.so    (FMI 3; the same library, which exports both APIs)
//! binaries/win64/FlexPlate.dll          (FMI 2, with a Windows library: packaging/cross.sh)
//! binaries/x86_64-windows/FlexPlate.dll (FMI 3, the same DLL)
//! documentation/index.html              (and any other file of the documentation folder)
//! ```
//!
//! and every file under each `--extra` folder at its path relative to that folder: the icon
//! (`model.png`, FMI 3 `terminalsAndIcons/icon.png`), `documentation/licenses/`, the reference
//! results under `extra/` (packaging/build_fmu.sh stages them). A path given twice is an error.
//!
//! `--library` may be given once per platform; the platform is read from the binary's own
//! header (ELF or PE, and its machine), never from its name, so a library cannot land in
//! another platform's folder. Before writing, it checks that each library carries the GUID
//! (FMI 2) or instantiationToken (FMI 3) of the model description, so a stale binary can never
//! be packaged with a newer description.
//!
//! Usage: `flexplate-packager --library L [--library L2 ..] --model-description M
//! --documentation D [--extra DIR ..] --output O`

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

struct Args {
    libraries: Vec<PathBuf>,
    extras: Vec<PathBuf>,
    model_description: PathBuf,
    documentation: PathBuf,
    output: PathBuf,
}

fn parse_args() -> Result<Args, String> {
    let mut libraries = Vec::new();
    let mut extras = Vec::new();
    let mut model_description = None;
    let mut documentation = None;
    let mut output = None;
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        if flag == "--library" {
            let value = it.next().ok_or("--library needs a value")?;
            libraries.push(PathBuf::from(value));
            continue;
        }
        if flag == "--extra" {
            extras.push(PathBuf::from(it.next().ok_or("--extra needs a folder")?));
            continue;
        }
        let slot = match flag.as_str() {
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
    if libraries.is_empty() {
        return Err("missing --library".into());
    }
    Ok(Args {
        libraries,
        extras,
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

/// The FMI version of the description: 2 or 3.
fn fmi_version(xml: &str) -> Result<u8, String> {
    match attribute(xml, "fmiVersion")? {
        "2.0" => Ok(2),
        "3.0" => Ok(3),
        other => Err(format!("fmiVersion {other} is not packaged (2.0 or 3.0)")),
    }
}

/// The FMI 2 folder (if FMI 2 has one), the FMI 3 folder and the file extension of a platform.
type Platform = (Option<&'static str>, &'static str, &'static str);

/// A shared library's platform, read from its header. FMI 2 names no aarch64 folder (fmpy's
/// FMI 2 reads `linux64` on any 64-bit Linux), so an aarch64 library goes into FMI 3 FMUs only.
fn platform(library: &[u8]) -> Result<Platform, String> {
    let u16_at = |i: usize| {
        library
            .get(i..i + 2)
            .map(|b| u16::from_le_bytes([b[0], b[1]]))
    };
    let u32_at = |i: usize| {
        library
            .get(i..i + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    if library.starts_with(b"\x7fELF") {
        return match (library.get(4), u16_at(18)) {
            (Some(2), Some(62)) => Ok((Some("linux64"), "x86_64-linux", "so")),
            (Some(2), Some(183)) => Ok((None, "aarch64-linux", "so")),
            _ => Err("an ELF library of an unsupported class or machine".into()),
        };
    }
    if library.starts_with(b"MZ") {
        let pe = u32_at(0x3c).ok_or("a truncated PE header")? as usize;
        if library.get(pe..pe + 4) == Some(b"PE\0\0") && u16_at(pe + 4) == Some(0x8664) {
            return Ok((Some("win64"), "x86_64-windows", "dll"));
        }
        return Err("a PE library of an unsupported machine (x86-64 only)".into());
    }
    Err("neither an ELF nor a PE library".into())
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// Files under `dir`, as (path inside the FMU: `prefix` and the path below `dir`, bytes),
/// sorted.
fn tree(dir: &Path, prefix: &str) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut files = Vec::new();
    let mut stack = vec![(dir.to_path_buf(), String::from(prefix))];
    while let Some((path, name)) = stack.pop() {
        let entries =
            fs::read_dir(&path).map_err(|e| format!("cannot list {}: {e}", path.display()))?;
        for entry in entries {
            let entry = entry.map_err(|e| e.to_string())?;
            let file = entry.file_name().to_string_lossy().into_owned();
            let child = if name.is_empty() {
                file
            } else {
                format!("{name}/{file}")
            };
            if entry.path().is_dir() {
                stack.push((entry.path(), child));
            } else {
                files.push((child, read(&entry.path())?));
            }
        }
    }
    files.sort();
    Ok(files)
}

fn documentation(dir: &Path) -> Result<Vec<(String, Vec<u8>)>, String> {
    let files = tree(dir, "documentation")?;
    if !files.iter().any(|(n, _)| n == "documentation/index.html") {
        return Err(format!("{} has no index.html", dir.display()));
    }
    Ok(files)
}

fn package(args: &Args) -> Result<(), String> {
    let xml = read(&args.model_description)?;
    let xml_text = std::str::from_utf8(&xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let version = fmi_version(xml_text)?;
    let id_attribute = if version == 2 {
        "guid"
    } else {
        "instantiationToken"
    };
    let guid = attribute(xml_text, id_attribute)?;
    // The binaries' name: FMI 2 and 3 both require it to be the CoSimulation modelIdentifier.
    let model_identifier = attribute(xml_text, "modelIdentifier")?;
    let mut files = vec![("modelDescription.xml".to_string(), xml.clone(), 0o644)];
    for path in &args.libraries {
        let library = read(path)?;
        let (fmi2, fmi3, extension) =
            platform(&library).map_err(|e| format!("{}: {e}", path.display()))?;
        if !library.windows(guid.len()).any(|w| w == guid.as_bytes()) {
            return Err(format!(
                "{} does not contain the {id_attribute} {guid} of {}: rebuild the library",
                path.display(),
                args.model_description.display()
            ));
        }
        let folder = match (version, fmi2) {
            (3, _) => fmi3,
            (_, Some(folder)) => folder,
            (_, None) => {
                return Err(format!(
                    "{}: FMI 2 has no binaries folder for {fmi3}",
                    path.display()
                ));
            }
        };
        let name = format!("binaries/{folder}/{model_identifier}.{extension}");
        if files.iter().any(|(n, _, _)| *n == name) {
            return Err(format!("two libraries for {name}"));
        }
        files.push((name, library, 0o755));
    }
    for (name, bytes) in documentation(&args.documentation)? {
        files.push((name, bytes, 0o644));
    }
    for dir in &args.extras {
        for (name, bytes) in tree(dir, "")? {
            if files.iter().any(|(n, _, _)| *n == name) {
                return Err(format!("{name} is given twice (in {})", dir.display()));
            }
            files.push((name, bytes, 0o644));
        }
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

#[cfg(test)]
mod tests {
    use super::{platform, tree};
    use std::fs;

    #[test]
    fn a_tree_keeps_its_paths_below_the_prefix() {
        let dir = std::env::temp_dir().join(format!("packager-tree-{}", std::process::id()));
        fs::create_dir_all(dir.join("extra/ls")).unwrap();
        fs::write(dir.join("model.png"), b"png").unwrap();
        fs::write(dir.join("extra/ls/manifest.xml"), b"xml").unwrap();
        let names = |prefix| -> Vec<String> {
            tree(&dir, prefix)
                .unwrap()
                .into_iter()
                .map(|(n, _)| n)
                .collect()
        };
        assert_eq!(names(""), ["extra/ls/manifest.xml", "model.png"]);
        assert_eq!(
            names("documentation"),
            [
                "documentation/extra/ls/manifest.xml",
                "documentation/model.png"
            ]
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    fn elf(class: u8, machine: u16) -> Vec<u8> {
        let mut b = b"\x7fELF".to_vec();
        b.resize(64, 0);
        b[4] = class;
        b[18..20].copy_from_slice(&machine.to_le_bytes());
        b
    }

    fn pe(machine: u16) -> Vec<u8> {
        let mut b = b"MZ".to_vec();
        b.resize(0x86, 0);
        b[0x3c..0x40].copy_from_slice(&0x80u32.to_le_bytes());
        b[0x80..0x84].copy_from_slice(b"PE\0\0");
        b[0x84..0x86].copy_from_slice(&machine.to_le_bytes());
        b
    }

    #[test]
    fn platform_comes_from_the_header() {
        assert_eq!(
            platform(&elf(2, 62)),
            Ok((Some("linux64"), "x86_64-linux", "so"))
        );
        assert_eq!(platform(&elf(2, 183)), Ok((None, "aarch64-linux", "so")));
        assert_eq!(
            platform(&pe(0x8664)),
            Ok((Some("win64"), "x86_64-windows", "dll"))
        );
        assert!(platform(&elf(1, 3)).is_err()); // 32-bit x86
        assert!(platform(&pe(0x14c)).is_err()); // win32
        assert!(platform(b"MZ").is_err()); // truncated
        assert!(platform(b"#!/bin/sh").is_err());
    }
}
