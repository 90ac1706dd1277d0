#!/usr/bin/env python3
"""Turns Google Benchmark JSON and Tacit run reports into figures.jsonl lines.

Benchmarks publish each figure as a user counter whose name contains a dot
("pf.update_us"); the unit is the name's last '_' part that is a unit.
"""
import json
import sys

UNITS = {"us", "ns", "ms", "s", "cm", "deg", "m", "x", "ratio", "hz", "mb", "kb"}


def unit_of(name):
    """The last unit-like '_' part of the name: pf.error_cm_mean -> cm."""
    if name.endswith("factor"):
        return "x"
    parts = name.lower().replace(".", "_").split("_")
    for part in reversed(parts):
        if part in UNITS:
            return part
    return ""


def from_benchmark(path):
    with open(path) as f:
        data = json.load(f)
    for b in data.get("benchmarks", []):
        if b.get("run_type") == "aggregate":
            continue
        for key, value in b.items():
            if "." in key and isinstance(value, (int, float)):
                yield {"name": key, "value": value, "unit": unit_of(key),
                       "source": b.get("name", "")}


def main(argv):
    for path in argv[1:]:
        for fig in from_benchmark(path):
            print(json.dumps(fig))


if __name__ == "__main__":
    main(sys.argv)
