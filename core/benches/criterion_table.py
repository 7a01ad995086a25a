#!/usr/bin/env python3
"""Prints criterion's estimates of one or more groups as the Markdown tables of BENCHMARKS.md.

Reads <criterion home>/<group>/**/new/{estimates,sample}.json (criterion home: $CRITERION_HOME,
else $CARGO_TARGET_DIR/criterion, else target/criterion under the workspace root). For each
benchmark: the median (criterion's point estimate of the median of the per-sample means) with
its 95 % bootstrap interval, the median absolute deviation, and the fastest sample (the least
disturbed figure on a loaded machine). Ratios against a baseline id are taken from medians of
the same run.

Usage: criterion_table.py GROUP [--baseline ID] [GROUP ...]
"""
import json
import os
import pathlib
import re
import sys


def natural(s: str):
    """Sort key: digit runs compare as numbers (foaic_sections/2 before /10)."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", s)]


def home() -> pathlib.Path:
    if "CRITERION_HOME" in os.environ:
        return pathlib.Path(os.environ["CRITERION_HOME"])
    if "CARGO_TARGET_DIR" in os.environ:
        return pathlib.Path(os.environ["CARGO_TARGET_DIR"]) / "criterion"
    return pathlib.Path(__file__).resolve().parents[2] / "target" / "criterion"


def rows(group: str):
    base = home() / group
    for est in sorted(base.glob("**/new/estimates.json")):
        bench = json.loads((est.parent / "benchmark.json").read_text())
        e = json.loads(est.read_text())
        s = json.loads((est.parent / "sample.json").read_text())
        fastest = min(t / i for t, i in zip(s["times"], s["iters"]))
        m = e["median"]
        yield {
            "id": bench.get("value_str") or bench.get("function_id") or est.parts[-3],
            "function": bench.get("function_id"),
            "full": bench["full_id"],
            "median": m["point_estimate"],
            "lo": m["confidence_interval"]["lower_bound"],
            "hi": m["confidence_interval"]["upper_bound"],
            "mad": e["median_abs_dev"]["point_estimate"],
            "fastest": fastest,
        }


def fmt(ns: float) -> str:
    if ns >= 1e9:
        return f"{ns / 1e9:.3g} s"
    if ns >= 1e6:
        return f"{ns / 1e6:.3g} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.3g} µs"
    return f"{ns:.3g} ns"


def main(argv):
    groups, baseline = [], None
    it = iter(argv)
    for a in it:
        if a == "--baseline":
            baseline = next(it)
        else:
            groups.append(a)
    for g in groups:
        rs = sorted(rows(g), key=lambda r: natural(r["full"]))
        if not rs:
            print(f"(no estimates for group {g} under {home()})")
            continue
        ref = next((r["median"] for r in rs if r["full"].endswith("/" + baseline)), None) if baseline else None
        print(f"\n### {g}\n")
        head = "| benchmark | median | 95 % CI of median | MAD | fastest sample |"
        sep = "|---|---:|---:|---:|---:|"
        if ref:
            head += f" median / {baseline} |"
            sep += "---:|"
        print(head)
        print(sep)
        for r in rs:
            line = (f"| {r['full']} | {fmt(r['median'])} | {fmt(r['lo'])} – {fmt(r['hi'])} "
                    f"| {fmt(r['mad'])} | {fmt(r['fastest'])} |")
            if ref:
                line += f" {r['median'] / ref:.2f} |"
            print(line)


if __name__ == "__main__":
    main(sys.argv[1:])
