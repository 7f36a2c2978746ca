"""What a release needs besides the FMUs: its license and manifest fields, a NOTICE that is what
cargo says the library links, the linear-model tools' usage, scripts/test.sh without root, a
README for the first ten minutes and docs that stand on their own."""

import glob
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile
import tomllib

import pytest

from conftest import ROOT, cargo_bin

README_LIMIT = 12_000  # characters


def test_cargo_manifest_declares_license_description_and_rust_version():
    with open(os.path.join(ROOT, "Cargo.toml"), "rb") as f:
        package = tomllib.load(f)["package"]
    assert package["license"] == "MIT OR Apache-2.0"
    assert package["description"] and package["rust-version"]
    assert "repository" not in package  # none is published
    for name in ["LICENSE-MIT", "LICENSE-APACHE", "NOTICE"]:
        assert os.path.getsize(os.path.join(ROOT, name)) > 0


def test_notice_is_what_cargo_says_the_library_links():
    p = subprocess.run([sys.executable, os.path.join(ROOT, "packaging", "notice.py"), "--check"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    with open(os.path.join(ROOT, "NOTICE"), encoding="utf-8") as f:
        notice = f.read()
    for crate in ["faer", "nalgebra", "serde_json", "postcard", "libc"]:
        assert re.search(rf"^{crate} \d", notice, re.MULTILINE), crate
    # faer's texts for the code it ports (Eigen, LAPACK, SuiteSparse) are there in full.
    assert "COPYING.LAPACK.BSD" in notice and "Mozilla Public License" in notice


@pytest.mark.parametrize("tool", ["linearize", "linearize_spacecraft"])
def test_linear_model_tools_print_their_usage_and_write_nothing(tool):
    code, out, err = cargo_bin(tool, "--help")
    assert code == 0, err
    assert out.startswith(f"usage: {tool} ") and "--omega" in out
    assert "{" not in out and len(out) < 2000  # the usage, not a model


@pytest.mark.parametrize("tool", ["linearize", "linearize_spacecraft"])
def test_linear_model_tools_name_a_bad_option(tool):
    code, out, err = cargo_bin(tool, "--omgea", "1", "2", "3")
    assert code == 1 and out == ""
    assert "unknown option --omgea" in err and f"{tool} --help" in err


def run_test_sh(as_nobody, **env):
    """scripts/test.sh up to its first command, with a `cargo` on PATH that fails at once (so
    nothing is built): what the script says before it starts. As root, `as_nobody` runs it as
    uid/gid 65534 through setpriv (a developer's laptop without root)."""
    # /tmp (world-traversable, unlike a private TMPDIR) so that uid 65534 reaches the stub.
    stub = tempfile.mkdtemp(dir="/tmp" if os.stat("/tmp").st_mode & 0o001 else None)
    try:
        # A copy of the script in a folder anyone can read (the clone's may not be: CI's
        # folder, a home directory), beside the stub; it stops at the stub before using more.
        os.makedirs(os.path.join(stub, "scripts"))
        shutil.copy(os.path.join(ROOT, "scripts", "test.sh"), os.path.join(stub, "scripts"))
        for d in [stub, os.path.join(stub, "scripts")]:
            os.chmod(d, 0o755)
        cargo = os.path.join(stub, "cargo")
        with open(cargo, "w") as f:
            f.write("#!/bin/sh\necho \"stub cargo $*\" >&2\nexit 3\n")
        os.chmod(cargo, 0o755)
        environment = {"PATH": f"{stub}:/usr/bin:/bin", "HOME": stub, **env}
        command = ["bash", os.path.join(stub, "scripts", "test.sh")]
        if as_nobody and os.geteuid() == 0:
            command = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"] + command
        p = subprocess.run(command, capture_output=True, text=True, env=environment, cwd=stub,
                           timeout=60)
    finally:
        shutil.rmtree(stub)
    assert p.returncode == 3 and "stub cargo fmt" in p.stderr, (p.stdout, p.stderr)
    return p.stdout


SKIP = "test.sh: Windows route skipped (not root"


def test_test_sh_skips_the_windows_route_without_root_with_one_line():
    if os.geteuid() == 0 and not shutil.which("setpriv"):
        pytest.skip("running as root without setpriv to drop to an unprivileged user")
    out = run_test_sh(as_nobody=True)
    lines = [line for line in out.splitlines() if "Windows" in line]
    assert len(lines) == 1 and lines[0].startswith(SKIP), out
    assert "sudo scripts/test.sh" in lines[0]
    # Asked for Linux only, it says nothing about it.
    assert "Windows" not in run_test_sh(as_nobody=True, FLEXPLATE_WINDOWS="0")


def test_test_sh_runs_the_windows_route_as_root():
    if os.geteuid() != 0:
        pytest.skip("needs root (CI runs as root)")
    assert SKIP not in run_test_sh(as_nobody=False)


def test_readme_is_for_the_first_ten_minutes():
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    assert len(readme) <= README_LIMIT, len(readme)
    # Paths inside src/ move with the code; the README names docs and commands instead.
    assert not re.search(r"\bsrc/", readme)
    for snippet in ["FMU2Slave", "simulate_fmu", "FlexSpacecraft", "docs/BUILDING.md"]:
        assert snippet in readme, snippet
    for path in re.findall(r"\]\(([^)#]+)\)", readme):
        assert os.path.exists(os.path.join(ROOT, path)), path


def test_docs_stand_on_their_own():
    """No document points outside the repository, and every docs/ file a doc names exists."""
    docs = glob.glob(os.path.join(ROOT, "docs", "*.md")) + [os.path.join(ROOT, "README.md")]
    for path in docs:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        assert "../shared" not in text, path
        for name in re.findall(r"docs/([A-Z_]+\.md)", text):
            assert os.path.isfile(os.path.join(ROOT, "docs", name)), (path, name)


def test_scripts_are_executable():
    for name in ["packaging/notice.py", "packaging/icons.py", "packaging/reference.py",
                 "scripts/test.sh", "packaging/build_fmu.sh"]:
        assert os.stat(os.path.join(ROOT, name)).st_mode & stat.S_IXUSR, name


def test_the_mode_table_tells_symmetric_from_antisymmetric_and_fe_modes_keeps_the_poles(tmp_path):
    """examples/modes.py on linearize_spacecraft at rest (4×2 wings): the lowest flexible mode
    is the symmetric one, which torque_2 does not excite (force_3 does); the next is the
    antisymmetric one torque_2 → omega_2 shows. fe_modes has the same lowest poles."""
    sys.path.insert(0, os.path.join(ROOT, "examples"))
    import json
    import modes
    tables = {}
    for variant in ["fe", "fe_modes"]:
        path = tmp_path / f"{variant}.json"
        code, _, err = cargo_bin("linearize_spacecraft", "--omega", "0", "0", "0", "--mesh", "4",
                                 "2", "--discretization", variant, "--out", str(path))
        assert code == 0, err
        with open(path) as f:
            tables[variant] = modes.modes(json.load(f), 4)
    first, second = tables["fe"][:2]
    assert first["shape"] == "symmetric" and second["shape"] == "antisymmetric"
    assert first["relative"]["torque_2->omega_2"] < 1e-6
    assert first["relative"]["force_3->tip_u3_1"] == 1.0
    assert second["relative"]["torque_2->omega_2"] == 1.0
    for full, reduced in zip(tables["fe"], tables["fe_modes"]):
        assert reduced["shape"] == full["shape"]
        assert abs(reduced["frequency_rad_s"] / full["frequency_rad_s"] - 1) < 1e-6


def test_the_readme_snippets_run_and_print_what_they_say(fmu_path, spacecraft_fmu_path):
    """The README's two fmpy programs, as a newcomer pastes them (from the repository root)."""
    if os.path.dirname(fmu_path) != os.path.join(ROOT, "target", "fmu"):
        pytest.skip("the snippets name target/fmu/ (CARGO_TARGET_DIR is elsewhere)")
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        snippets = re.findall(r"```python\n(.*?)```", f.read(), re.DOTALL)
    assert len(snippets) == 2
    outputs = []
    for code in snippets:
        p = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                           text=True, timeout=300)
        assert p.returncode == 0, p.stderr
        outputs.append((p.stdout.split(), p.stdout + p.stderr))
    # FlexPlate: the peak tip deflection of the paper's Ω = 20 spin-up, and its 5 % warning.
    (plate, plate_log), (spacecraft, _) = outputs
    assert abs(float(plate[-1]) - 0.0522) < 5e-4
    assert "% of the length" in plate_log
    # FlexSpacecraft: the slew reached its 10°, the wing's tip back near rest.
    angle, tip = float(spacecraft[-2]), float(spacecraft[-1])
    assert abs(angle - 10.0) < 1e-3 and abs(tip) < 1e-5
