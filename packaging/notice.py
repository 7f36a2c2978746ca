#!/usr/bin/env python3
"""Writes NOTICE: the third-party crates the FlexPlate library links, with their licenses.

The list comes from cargo itself (`cargo tree`, normal dependencies without proc-macros, for
each platform the FMUs ship: what ends up in the binary), the license expressions from the
crates' manifests, the copyright lines and the non-standard license texts from the crates'
own license files in cargo's registry (`cargo metadata` gives their folders). Standard texts
(MIT, Apache-2.0) are not repeated: LICENSE-MIT and LICENSE-APACHE hold them. A crate offered
under MIT or Apache-2.0 is used under that license, so its texts of the alternatives (Zlib,
Unlicense) are left out; what it ships for code derived from other projects (faer's
COPYING.* files: Eigen, LAPACK, SuiteSparse) is kept in full.

    packaging/notice.py            print NOTICE
    packaging/notice.py --write    rewrite NOTICE at the repository's root
    packaging/notice.py --check    exit 1 if the committed NOTICE is not what it would write

Only the standard library; needs cargo and the lockfile (--locked: never a new resolution).
"""

import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NOTICE = os.path.join(ROOT, "NOTICE")
# The platforms the FMUs carry binaries for (packaging/build_fmu.sh).
TARGETS = {
    "x86_64-unknown-linux-gnu": "Linux x86-64",
    "x86_64-pc-windows-gnu": "Windows x86-64",
    "aarch64-unknown-linux-gnu": "Linux aarch64",
}
LICENSE_FILE = re.compile(r"^(LICEN[CS]E|COPYING|UNLICENSE|NOTICE)", re.IGNORECASE)


def cargo(*args):
    return subprocess.run(["cargo", *args], cwd=ROOT, check=True, capture_output=True,
                          text=True).stdout


def linked(target):
    """{(name, version): license expression} of the crates linked into the library on target."""
    out = cargo("tree", "--locked", "-p", "flexplate", "-e", "normal,no-proc-macro",
                "--target", target, "--prefix", "none", "--format", "{p}|{l}")
    crates = {}
    for line in out.splitlines():
        package, license_ = line.replace(" (*)", "").split("|")
        name, version = package.split()[:2]
        if name != "flexplate":
            crates[(name, version.lstrip("v"))] = license_
    return crates


def folders(targets):
    """{(name, version): the crate's source folder} from cargo metadata."""
    found = {}
    for target in targets:
        meta = json.loads(cargo("metadata", "--locked", "--format-version", "1",
                                "--filter-platform", target))
        for p in meta["packages"]:
            found[(p["name"], p["version"])] = os.path.dirname(p["manifest_path"])
    return found


def standard(text):
    """True for the MIT and Apache-2.0 texts that LICENSE-MIT and LICENSE-APACHE hold."""
    flat = " ".join(text.split())
    return ("Permission is hereby granted, free of charge" in flat
            or "Apache License Version 2.0, January 2004" in flat)


def needed(file_name, license_):
    """Whether a non-standard license file applies to the binary: the crate's own license when
    it offers neither MIT nor Apache-2.0, or a file for derived code (COPYING.<project>)."""
    if not re.search(r"\b(MIT|Apache-2\.0)\b", license_):
        return True
    return file_name.upper().startswith(("COPYING.", "NOTICE"))


def copyright_lines(text):
    lines = []
    for line in text.splitlines():
        s = line.strip()
        # "Copyright [yyyy] ..." is the Apache appendix's template, not a notice.
        if re.match(r"^(Copyright|\(c\)|©)\s*(\(c\)|©)?\s*\d", s, re.IGNORECASE):
            lines.append(s)
    return lines


def render():
    per_target = {t: linked(t) for t in TARGETS}
    crates = sorted(set().union(*per_target.values()))
    where = folders(TARGETS)
    out = [
        "FlexPlate",
        "Copyright (c) 2026 The FlexPlate developers",
        "Licensed under the MIT license (LICENSE-MIT) or the Apache License, Version 2.0",
        "(LICENSE-APACHE), at your option.",
        "",
        "The FlexPlate library (the binary in every FMU) links the Rust standard library",
        "(MIT OR Apache-2.0) and the crates below. Each is used under one of the licenses of",
        "its expression; the MIT and Apache-2.0 texts are those of LICENSE-MIT and",
        "LICENSE-APACHE, with the copyright lines given here. Other license texts a crate",
        "ships (for code it derives from other projects) follow in full at the end.",
        "This file is written by packaging/notice.py from cargo's lockfile.",
        "",
    ]
    extra = {}  # license text -> the crates that ship it
    for key in crates:
        name, version = key
        license_ = next(per_target[t][key] for t in TARGETS if key in per_target[t])
        only = [TARGETS[t] for t in TARGETS if key in per_target[t]]
        platforms = "" if len(only) == len(TARGETS) else f" (only {', '.join(only)})"
        out.append(f"{name} {version}: {license_}{platforms}")
        folder = where.get(key)
        files = sorted(f for f in os.listdir(folder) if LICENSE_FILE.match(f)) if folder else []
        seen = set()
        for f in files:
            with open(os.path.join(folder, f), encoding="utf-8", errors="replace") as fh:
                text = fh.read()
            for line in copyright_lines(text) if standard(text) else []:
                if line not in seen:
                    seen.add(line)
                    out.append(f"    {line}")
            if not standard(text) and needed(f, license_):
                extra.setdefault(text.strip(), []).append(f"{name} {version} ({f})")
    for text, users in extra.items():
        out += ["", "=" * 78, "Shipped by " + ", ".join(users) + ":", "", text]
    return "\n".join(out) + "\n"


def main():
    text = render()
    if "--write" in sys.argv[1:]:
        with open(NOTICE, "w", encoding="utf-8") as f:
            f.write(text)
    elif "--check" in sys.argv[1:]:
        with open(NOTICE, encoding="utf-8") as f:
            if f.read() != text:
                print("NOTICE is stale: run packaging/notice.py --write", file=sys.stderr)
                return 1
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
