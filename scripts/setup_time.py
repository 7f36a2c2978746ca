#!/usr/bin/env python3
"""Setup time of fmpy's simulate_fmu: the median wall time of a one-step run (0.01 s), which is
almost all extraction, loading and instantiation, and of fmpy.extract alone.

Several FMUs are timed in alternation (run k of every FMU before run k+1 of any), so that a
machine whose speed drifts affects them alike: compare a build before and after a change with
    scripts/setup_time.py old.fmu target/fmu/FlexPlate.fmu
Usage: setup_time.py [--runs 20] [FMU...]   (default: target/fmu/FlexPlate.fmu)
"""

import argparse
import os
import shutil
import statistics
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = os.environ.get("CARGO_TARGET_DIR") or os.path.join(ROOT, "target")


def one_step(fmu):
    from fmpy import simulate_fmu
    t0 = time.perf_counter()
    simulate_fmu(fmu, stop_time=0.01, output_interval=0.01)
    return time.perf_counter() - t0


def extract_only(fmu):
    from fmpy import extract
    t0 = time.perf_counter()
    d = extract(fmu)
    dt = time.perf_counter() - t0
    shutil.rmtree(d, ignore_errors=True)
    return dt


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("fmus", nargs="*", default=[os.path.join(TARGET, "fmu", "FlexPlate.fmu")])
    a = ap.parse_args()
    for f in a.fmus:
        one_step(f)  # warm the page cache and fmpy's imports
    times = {f: ([], []) for f in a.fmus}
    for _ in range(a.runs):
        for f in a.fmus:
            times[f][0].append(one_step(f))
            times[f][1].append(extract_only(f))
    for f, (sim, ext) in times.items():
        print(f"{f}: {os.path.getsize(f) / 1e6:.2f} MB; one-step simulate_fmu median "
              f"{1e3 * statistics.median(sim):.1f} ms (min {1e3 * min(sim):.1f}), of which "
              f"extract {1e3 * statistics.median(ext):.1f} ms, over {a.runs} runs")


if __name__ == "__main__":
    main()
