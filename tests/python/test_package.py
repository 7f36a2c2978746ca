"""The package itself: a lean FMU whose library carries no debug info and exports the FMI 2.0
Co-Simulation interface (packaging/build_fmu.sh), and with `--windows` the same for its DLL."""

import ctypes
import os
import struct
import zipfile

import pytest
from fmpy import supported_platforms

# What a master of one platform extracts: measured 1.96 MB for Windows (the DLL, built with one
# codegen unit, 1.88 MB compressed; the shared files 0.08 MB: reference results, licenses and
# NOTICE, documentation, icon) and 1.39 MB for Linux.
MAX_FMU_BYTES = 2_100_000
SO_PATH = "binaries/linux64/FlexPlate.so"
DLL_PATH = "binaries/win64/FlexPlate.dll"

# fmi2Functions.h: the functions common to both interfaces and the Co-Simulation ones.
FMI2_CS = """
    GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment
    EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean
    GetString SetReal SetInteger SetBoolean SetString GetFMUstate SetFMUstate FreeFMUstate
    SerializedFMUstateSize SerializeFMUstate DeSerializeFMUstate GetDirectionalDerivative
    SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep GetStatus GetRealStatus
    GetIntegerStatus GetBooleanStatus GetStringStatus
""".split()

# fmi3Functions.h (v3.0.2): all 75 functions (a Co-Simulation FMU exports the Model Exchange and
# Scheduled Execution ones too, refusing them: every symbol of the header must resolve).
FMI3_ALL = """
    GetVersion SetDebugLogging InstantiateModelExchange InstantiateCoSimulation
    InstantiateScheduledExecution FreeInstance EnterInitializationMode ExitInitializationMode
    EnterEventMode Terminate Reset GetFloat32 GetFloat64 GetInt8 GetUInt8 GetInt16 GetUInt16
    GetInt32 GetUInt32 GetInt64 GetUInt64 GetBoolean GetString GetBinary GetClock SetFloat32
    SetFloat64 SetInt8 SetUInt8 SetInt16 SetUInt16 SetInt32 SetUInt32 SetInt64 SetUInt64
    SetBoolean SetString SetBinary SetClock GetNumberOfVariableDependencies
    GetVariableDependencies GetFMUState SetFMUState FreeFMUState SerializedFMUStateSize
    SerializeFMUState DeserializeFMUState GetDirectionalDerivative GetAdjointDerivative
    EnterConfigurationMode ExitConfigurationMode GetIntervalDecimal GetIntervalFraction
    GetShiftDecimal GetShiftFraction SetIntervalDecimal SetIntervalFraction SetShiftDecimal
    SetShiftFraction EvaluateDiscreteStates UpdateDiscreteStates EnterContinuousTimeMode
    CompletedIntegratorStep SetTime SetContinuousStates GetContinuousStateDerivatives
    GetEventIndicators GetContinuousStates GetNominalsOfContinuousStates
    GetNumberOfEventIndicators GetNumberOfContinuousStates EnterStepMode GetOutputDerivatives
    DoStep ActivateModelPartition
""".split()


def elf(data):
    """(section name -> bytes, defined global dynamic symbols) of a little-endian ELF64 file."""
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "not an ELF64 LE file"
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    # Section header: name, type, flags, addr, offset, size, link, info, align, entsize.
    headers = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize) for i in range(shnum)]
    body = [data[h[4]:h[4] + h[5]] for h in headers]
    names = body[shstrndx]
    name = lambda off: names[off:names.index(b"\0", off)].decode()  # noqa: E731
    sections = {name(h[0]): b for h, b in zip(headers, body)}
    dynstr = sections[".dynstr"]
    exports = set()
    for off in range(0, len(sections[".dynsym"]), 24):
        st_name, st_info, _, st_shndx = struct.unpack_from("<IBBH", sections[".dynsym"], off)
        if st_shndx != 0 and st_info >> 4 in (1, 2):  # defined, GLOBAL or WEAK
            exports.add(dynstr[st_name:dynstr.index(b"\0", st_name)].decode())
    return sections, exports


def pe(data):
    """(section names, exported names, COFF symbol table offset) of a PE32+ file."""
    assert data[:2] == b"MZ", "not a PE file"
    pe_at, = struct.unpack_from("<I", data, 0x3C)
    assert data[pe_at:pe_at + 4] == b"PE\0\0"
    _, nsections, _, symtab, _, opt_size, _ = struct.unpack_from("<HHIIIHH", data, pe_at + 4)
    opt = pe_at + 24
    assert struct.unpack_from("<H", data, opt)[0] == 0x20B, "not PE32+"
    export_rva, _ = struct.unpack_from("<II", data, opt + 112)
    # Section header: name, virtual size, virtual address, raw size, raw offset, ...
    sections = [struct.unpack_from("<8sIIII", data, opt + opt_size + 40 * i) for i in range(nsections)]

    def offset(rva):
        for _, vsize, va, raw, ptr in sections:
            if va <= rva < va + max(vsize, raw):
                return rva - va + ptr
        raise AssertionError(f"RVA {rva:#x} in no section")

    def string(rva):
        at = offset(rva)
        return data[at:data.index(b"\0", at)].decode()

    names = [n.rstrip(b"\0").decode() for n, *_ in sections]
    # Export directory: flags, time, version, name, base, #functions, #names, the three tables.
    count, names_rva = struct.unpack_from("<I4xI", data, offset(export_rva) + 24)
    exports = {string(struct.unpack_from("<I", data, offset(names_rva) + 4 * i)[0])
               for i in range(count)}
    return names, exports, symtab


def packaged_library(fmu_path, path=SO_PATH):
    with zipfile.ZipFile(fmu_path) as z:
        return z.read(path)


def windows_library(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        if DLL_PATH not in z.namelist():
            pytest.skip("no Windows binary: packaging/build_fmu.sh --windows adds it")
        return z.read(DLL_PATH)


@pytest.mark.parametrize("name", ["FlexPlate.fmu", "FlexPlate-fmi3.fmu"])
def test_fmu_is_at_most_2_mb_per_platform(fmu_path, name):
    # The shared files plus one platform's binary: what a master of that platform extracts.
    path = os.path.join(os.path.dirname(fmu_path), name)
    with zipfile.ZipFile(path) as z:
        binaries = {}
        for info in z.infolist():
            if info.filename.startswith("binaries/"):
                binaries[info.filename.split("/")[1]] = info.compress_size
    assert binaries
    for platform, own in binaries.items():
        size = os.path.getsize(path) - sum(binaries.values()) + own
        assert size <= MAX_FMU_BYTES, f"{name} for {platform}: {size} bytes (bound {MAX_FMU_BYTES})"


def test_packaged_library_has_no_debug_info(fmu_path):
    sections, _ = elf(packaged_library(fmu_path))
    debug = [n for n in sections if n.startswith((".debug", ".zdebug")) or n == ".symtab"]
    assert not debug, f"the packaged library carries {debug}"
    # It names its separate debug file (written beside the FMU by build_fmu.sh).
    link = sections[".gnu_debuglink"]
    assert link[:link.index(b"\0")] == b"FlexPlate.so.debug"
    assert os.path.isfile(os.path.join(os.path.dirname(fmu_path), "FlexPlate.so.debug"))


def check_exports_and_fmi3_copy(fmu_path, exports, library, fmi3_path):
    """The FMI 2 CS functions exported, nothing but fmi2/fmi3 ones, and the FMI 3 FMU's copy
    at fmi3_path the same library."""
    missing = [f"fmi2{f}" for f in FMI2_CS if f"fmi2{f}" not in exports]
    assert not missing, f"not exported: {missing}"
    # One library serves both FMUs: the fmi3 functions (tests/python/test_fmi3.py) beside them.
    extra = sorted(s for s in exports if not s.startswith(("fmi2", "fmi3")))
    assert not extra, f"exports beyond the fmi2 and fmi3 functions: {extra}"
    fmi3 = os.path.join(os.path.dirname(fmu_path), "FlexPlate-fmi3.fmu")
    with zipfile.ZipFile(fmi3) as z:
        assert z.read(fmi3_path) == library


def test_exports_the_cs_interface_and_only_fmi_functions(fmu_path, unzipdir):
    _, exports = elf(packaged_library(fmu_path))
    check_exports_and_fmi3_copy(fmu_path, exports, packaged_library(fmu_path),
                                "binaries/x86_64-linux/FlexPlate.so")
    # And the dynamic loader resolves them from the extracted FMU.
    lib = ctypes.CDLL(os.path.join(unzipdir, SO_PATH))
    for f in FMI2_CS:
        getattr(lib, f"fmi2{f}")


def test_windows_library_is_stripped_and_exports_only_the_fmi_functions(fmu_path):
    sections, exports, symtab = pe(windows_library(fmu_path))
    # Long section names (/4 ...: .debug_info and the like) and the COFF symbol table go with -s.
    debug = [n for n in sections if n.startswith(("/", ".debug"))]
    assert not debug and symtab == 0, f"the DLL carries {debug}, symbol table at {symtab}"
    check_exports_and_fmi3_copy(fmu_path, exports, windows_library(fmu_path),
                                "binaries/x86_64-windows/FlexPlate.dll")


def test_fmpy_sees_linux_and_windows_binaries(fmu_path):
    windows_library(fmu_path)
    for name in ["FlexPlate.fmu", "FlexPlate-fmi3.fmu"]:
        platforms = supported_platforms(os.path.join(os.path.dirname(fmu_path), name))
        assert {"linux64", "win64"} <= set(platforms), f"{name}: {platforms}"


def test_fmi3_library_exports_every_function_of_the_header(fmu3_path):
    with zipfile.ZipFile(fmu3_path) as z:
        _, exports = elf(z.read("binaries/x86_64-linux/FlexPlate.so"))
    assert len(set(FMI3_ALL)) == 75
    missing = [f"fmi3{f}" for f in FMI3_ALL if f"fmi3{f}" not in exports]
    assert not missing, f"not exported: {missing}"
    extra = sorted(s for s in exports if s.startswith("fmi3") and s[4:] not in FMI3_ALL)
    assert not extra, f"fmi3 exports not in the header: {extra}"


# ---- what importers look for besides the binaries (packaging/build_fmu.sh) -----------------

ALL_FMUS = ["FlexPlate.fmu", "FlexPlate-fmi3.fmu", "FlexSpacecraft.fmu", "FlexSpacecraft-fmi3.fmu"]
LICENSES = ["LICENSE-MIT", "LICENSE-APACHE", "NOTICE"]


def png_size(data):
    """(width, height) of a PNG, after checking its signature and header chunk."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR", "not a PNG"
    return struct.unpack(">II", data[16:24])


@pytest.mark.parametrize("name", ALL_FMUS)
def test_every_fmu_carries_the_licenses_and_an_icon(fmu_path, name):
    path = os.path.join(os.path.dirname(fmu_path), name)
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    with zipfile.ZipFile(path) as z:
        for license_ in LICENSES:
            with open(os.path.join(root, license_), "rb") as f:
                assert z.read(f"documentation/licenses/{license_}") == f.read(), license_
        # FMI 2: model.png at the root (fmpy's GUI shows it); FMI 3: terminalsAndIcons/icon.png.
        icon = "terminalsAndIcons/icon.png" if "fmi3" in name else "model.png"
        assert png_size(z.read(icon)) == (128, 128)


@pytest.mark.parametrize("name", ALL_FMUS)
def test_validate_fmu_is_clean_with_the_extra_files(fmu_path, name):
    from fmpy.validation import validate_fmu
    assert validate_fmu(os.path.join(os.path.dirname(fmu_path), name)) == []


def test_the_icons_are_what_the_script_draws(fmu_path, tmp_path):
    import subprocess
    import sys
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    subprocess.run([sys.executable, os.path.join(root, "packaging", "icons.py"), str(tmp_path)],
                   check=True)
    for model in ["FlexPlate", "FlexSpacecraft"]:
        with zipfile.ZipFile(os.path.join(os.path.dirname(fmu_path), f"{model}.fmu")) as z:
            assert z.read("model.png") == (tmp_path / f"{model}.png").read_bytes()
