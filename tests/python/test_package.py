"""The package itself: a lean FMU whose library carries no debug info and exports the FMI 2.0
Co-Simulation interface (packaging/build_fmu.sh)."""

import ctypes
import os
import struct
import zipfile

MAX_FMU_BYTES = 2_000_000
SO_PATH = "binaries/linux64/FlexPlate.so"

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


def packaged_library(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        return z.read(SO_PATH)


def test_fmu_is_at_most_2_mb(fmu_path):
    size = os.path.getsize(fmu_path)
    assert size <= MAX_FMU_BYTES, f"{fmu_path} is {size} bytes (bound {MAX_FMU_BYTES})"


def test_packaged_library_has_no_debug_info(fmu_path):
    sections, _ = elf(packaged_library(fmu_path))
    debug = [n for n in sections if n.startswith((".debug", ".zdebug")) or n == ".symtab"]
    assert not debug, f"the packaged library carries {debug}"
    # It names its separate debug file (written beside the FMU by build_fmu.sh).
    link = sections[".gnu_debuglink"]
    assert link[:link.index(b"\0")] == b"FlexPlate.so.debug"
    assert os.path.isfile(os.path.join(os.path.dirname(fmu_path), "FlexPlate.so.debug"))


def test_exports_the_cs_interface_and_only_fmi_functions(fmu_path, unzipdir):
    _, exports = elf(packaged_library(fmu_path))
    missing = [f"fmi2{f}" for f in FMI2_CS if f"fmi2{f}" not in exports]
    assert not missing, f"not exported: {missing}"
    # One library serves both FMUs: the fmi3 functions (tests/python/test_fmi3.py) beside them.
    extra = sorted(s for s in exports if not s.startswith(("fmi2", "fmi3")))
    assert not extra, f"exports beyond the fmi2 and fmi3 functions: {extra}"
    fmi3 = os.path.join(os.path.dirname(fmu_path), "FlexPlate-fmi3.fmu")
    with zipfile.ZipFile(fmi3) as z:
        assert z.read("binaries/x86_64-linux/FlexPlate.so") == packaged_library(fmu_path)
    # And the dynamic loader resolves them from the extracted FMU.
    lib = ctypes.CDLL(os.path.join(unzipdir, SO_PATH))
    for f in FMI2_CS:
        getattr(lib, f"fmi2{f}")


def test_fmi3_library_exports_every_function_of_the_header(fmu3_path):
    with zipfile.ZipFile(fmu3_path) as z:
        _, exports = elf(z.read("binaries/x86_64-linux/FlexPlate.so"))
    assert len(set(FMI3_ALL)) == 75
    missing = [f"fmi3{f}" for f in FMI3_ALL if f"fmi3{f}" not in exports]
    assert not missing, f"not exported: {missing}"
    extra = sorted(s for s in exports if s.startswith("fmi3") and s[4:] not in FMI3_ALL)
    assert not extra, f"fmi3 exports not in the header: {extra}"
