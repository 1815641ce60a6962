#!/usr/bin/env python3
"""Turn a Google Benchmark JSON file into a Markdown table: rigid against its baselines.

Benchmarks are named GROUP/KERNEL/IMPL (e.g. so3/exp/rigid, so3/exp/eigen); anything after
IMPL (arguments such as /1024, /real_time) is kept as part of the kernel's name so that
rigid and its baseline pair up only when they ran with the same arguments. For each kernel
with a `rigid` entry and at least one other IMPL, one row per baseline gives

    ratio = baseline ns/op / rigid ns/op   (a throughput ratio: > 1 means rigid is faster)

and, when the rigid entry carries a user counter `target`, whether the ratio meets it.
Times come from the `median` aggregate of repetitions (or the median of the plain
entries when the file has no aggregates). ns/op is 1e9 / items_per_second when the
benchmark sets SetItemsProcessed, otherwise real_time converted to ns.

The script reports; it never gates: it exits 0 whatever the ratios, and non-zero only
when the input file is missing, unreadable or not a Google Benchmark JSON file.

Usage: report.py bench.json [--flags="g++ 12 -O3 ..."] [--output bench-report.md]
(write --flags=VALUE with '=' when VALUE starts with '-').
"""

import argparse
import datetime
import json
import statistics
import sys

RIGID = "rigid"
PREFERRED_BASELINE = "eigen"
NS_PER_UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def load(path):
    """Return the parsed JSON document, or raise SystemExit(2) with a message."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as e:
        sys.exit(f"report.py: cannot read {path}: {e.strerror}")
    except (ValueError, UnicodeDecodeError) as e:
        sys.exit(f"report.py: {path} is not valid JSON: {e}")
    if not isinstance(data, dict) or not isinstance(data.get("benchmarks"), list):
        sys.exit(f"report.py: {path} is not a Google Benchmark JSON file (no 'benchmarks' list)")
    return data


def ns_per_op(entry):
    """Nanoseconds per processed item, or per iteration when no items were counted."""
    ips = entry.get("items_per_second")
    if isinstance(ips, (int, float)) and ips > 0:
        return 1e9 / ips
    real_time = entry.get("real_time")
    if not isinstance(real_time, (int, float)):
        return None
    return real_time * NS_PER_UNIT.get(entry.get("time_unit", "ns"), 1.0)


def collect(benchmarks):
    """Map run name -> {"name", "ns": ns/op, "target": target or None}, using medians."""
    medians = {}
    plain = {}
    errors = {}
    for b in benchmarks:
        if not isinstance(b, dict):
            continue
        name = b.get("run_name") or b.get("name")
        if not name:
            continue
        if b.get("error_occurred"):
            errors[name] = b.get("error_message", "error")
            continue
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = b
        else:
            plain.setdefault(name, []).append(b)

    results = {}
    for name in list(medians) + [n for n in plain if n not in medians]:
        if name in medians:
            entry = medians[name]
            ns = ns_per_op(entry)
            target = entry.get("target")
        else:
            values = [v for v in (ns_per_op(e) for e in plain[name]) if v is not None]
            ns = statistics.median(values) if values else None
            targets = [e["target"] for e in plain[name] if "target" in e]
            target = statistics.median(targets) if targets else None
        if ns is None:
            continue
        if not isinstance(target, (int, float)) or target <= 0:
            target = None
        results[name] = {"name": name, "ns": ns, "target": target}
    return results, errors


def split_name(name):
    """GROUP/KERNEL/IMPL[/args...] -> ("GROUP/KERNEL[/args...]", IMPL), or None."""
    parts = name.split("/")
    if len(parts) < 3 or not all(parts[:3]):
        return None
    kernel = "/".join(parts[:2] + parts[3:])
    return kernel, parts[2]


def fmt_ns(ns):
    return f"{ns:.2f}" if ns < 1e5 else f"{ns:.4g}"


def header_lines(context, flags):
    lines = ["# rigid benchmark report", ""]
    host = context.get("host_name", "unknown host")
    cpus = context.get("num_cpus", "?")
    mhz = context.get("mhz_per_cpu", "?")
    scaling = context.get("cpu_scaling_enabled")
    scaling_text = {True: "enabled", False: "disabled"}.get(scaling, "unknown")
    build_type = context.get("library_build_type", "unknown")
    lines.append(f"- Machine: {host}, {cpus} CPUs at {mhz} MHz, CPU frequency scaling "
                 f"{scaling_text}")
    load_avg = context.get("load_avg")
    if isinstance(load_avg, list) and load_avg:
        lines.append("- Load average: " + ", ".join(f"{x:.2f}" for x in load_avg))
    lines.append(f"- Date: {context.get('date', 'unknown')} "
                 f"(report written {datetime.datetime.now().isoformat(timespec='seconds')})")
    if flags:
        lines.append(f"- Compiler and flags: `{flags}`")
    lines.append(f"- Google Benchmark library build type: {build_type}")
    if build_type == "debug":
        lines.append("  (Debian's libbenchmark is a DEBUG build; it does not affect the "
                     "measured code)")
    if scaling:
        lines.append("- CPU frequency scaling is on: expect noise in absolute times")
    lines.append("- ns/op from the median of repetitions; ratio = baseline ns/op / rigid ns/op "
                 "(> 1: rigid is faster)")
    lines.append("")
    return lines


def report(data, flags):
    results, errors = collect(data["benchmarks"])

    kernels = {}  # kernel -> {impl: result}
    others = []
    for name, result in results.items():
        split = split_name(name)
        if split is None:
            others.append(name)
            continue
        kernel, impl = split
        kernels.setdefault(kernel, {})[impl] = result

    rows = []
    unpaired = []
    below = 0
    with_target = 0
    for kernel in sorted(kernels):
        impls = kernels[kernel]
        baselines = sorted(i for i in impls if i != RIGID)
        if RIGID not in impls or not baselines:
            unpaired.extend(r["name"] for r in impls.values())
            continue
        if PREFERRED_BASELINE in baselines:
            baselines.remove(PREFERRED_BASELINE)
            baselines.insert(0, PREFERRED_BASELINE)
        mine = impls[RIGID]
        for base in baselines:
            ratio = impls[base]["ns"] / mine["ns"] if mine["ns"] > 0 else float("inf")
            target = mine["target"]
            status = ""
            if target is not None:
                with_target += 1
                if ratio < target:
                    status = "below target"
                    below += 1
                else:
                    status = "ok"
            rows.append(f"| {kernel} | {fmt_ns(mine['ns'])} | {base} | "
                        f"{fmt_ns(impls[base]['ns'])} | {ratio:.2f} | "
                        f"{'' if target is None else f'{target:.2f}'} | {status} |")

    lines = header_lines(data.get("context", {}), flags)
    if rows:
        lines.append("| kernel | rigid ns/op | baseline | baseline ns/op | ratio | target | status |")
        lines.append("| --- | ---: | --- | ---: | ---: | ---: | --- |")
        lines.extend(rows)
        lines.append("")
        summary = f"{len(rows)} comparison(s)"
        if with_target:
            summary += f", {with_target} with a target, {below} below target"
        lines.append(summary + ".")
    else:
        lines.append("No GROUP/KERNEL/rigid benchmark with a baseline was found.")

    if unpaired or others:
        lines.append("")
        lines.append("Benchmarks without a rigid/baseline pair:")
        lines.append("")
        for name in sorted(unpaired + others):
            lines.append(f"- {name}: {fmt_ns(results[name]['ns'])} ns/op")
    if errors:
        lines.append("")
        lines.append("Benchmarks that reported an error:")
        lines.append("")
        for name in sorted(errors):
            lines.append(f"- {name}: {errors[name]}")
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("json", help="output of --benchmark_out=FILE --benchmark_out_format=json")
    parser.add_argument("--flags", default="", help="compiler and flags, shown in the header")
    parser.add_argument("--output", help="write the report to this file instead of stdout")
    args = parser.parse_args(argv)

    text = report(load(args.json), args.flags)
    if args.output:
        try:
            with open(args.output, "w", encoding="utf-8") as f:
                f.write(text)
        except OSError as e:
            sys.exit(f"report.py: cannot write {args.output}: {e.strerror}")
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
