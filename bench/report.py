#!/usr/bin/env python3
"""Turn a Google Benchmark JSON file into a Markdown report: rigid against its baselines.

Benchmarks are named GROUP/KERNEL/IMPL (so3/exp/rigid, so3/exp/eigen; float groups end in
`f`: so3f/exp/rigid). Anything after IMPL (arguments such as /1024, /real_time) is kept as
part of the kernel's name so that rigid and its baseline pair up only when they ran with the
same arguments. An IMPL named `rigid` or starting with `rigid_` is ours; every other IMPL of
the same GROUP/KERNEL is a baseline. For each pair the table gives

    ratio = baseline ns/op / rigid ns/op   (a throughput ratio: > 1 means rigid is faster)

and, when the rigid entry carries a user counter `target`, whether the ratio meets it. A
counter `target_BASE` (e.g. `target_loop`) is the target against the baseline IMPL BASE
alone, in place of `target` for that row: a batch kernel's target against Eigen's loop and
its target of 1.0 against rigid's own scalar loop (`loop`) are different requirements.
Times come from the `median` aggregate of repetitions (or the median of the plain entries
when the file has no aggregates). ns/op is 1e9 / items_per_second when the benchmark sets
SetItemsProcessed, otherwise real_time converted to ns.

With --previous OLD.json the table adds the ratio of the previous run and the change. With
--png FILE it draws the ratios as a bar chart with the targets marked, when matplotlib can
be imported (Agg backend); otherwise the report says so.

The script reports; it never gates: it exits 0 whatever the ratios, and non-zero only when
the input file is missing, unreadable or not a Google Benchmark JSON file.

Usage: report.py bench.json [--flags="g++ 12 -O3 ..."] [--output bench-report.md]
                 [--previous bench-previous.json] [--png bench-ratios.png]
(write --flags=VALUE with '=' when VALUE starts with '-'). Standard library only.
"""

import argparse
import datetime
import json
import os
import statistics
import sys

RIGID = "rigid"
PREFERRED_BASELINE = "eigen"
NS_PER_UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
# Coefficient of variation (stddev / mean across repetitions) above which a row is flagged.
NOISY_CV = 0.10


class BadInput(Exception):
    """An input file that cannot be read or is not Google Benchmark's JSON."""


def parse(path):
    """Return the parsed JSON document, or raise BadInput with a message."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as e:
        raise BadInput(f"cannot read {path}: {e.strerror}") from e
    except (ValueError, UnicodeDecodeError) as e:
        raise BadInput(f"{path} is not valid JSON: {e}") from e
    if not isinstance(data, dict) or not isinstance(data.get("benchmarks"), list):
        raise BadInput(f"{path} is not a Google Benchmark JSON file (no 'benchmarks' list)")
    return data


def load(path):
    """Return the parsed JSON document, or raise SystemExit with a message."""
    try:
        return parse(path)
    except BadInput as e:
        sys.exit(f"report.py: {e}")


def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def ns_per_op(entry):
    """Nanoseconds per processed item, or per iteration when no items were counted."""
    ips = entry.get("items_per_second")
    if is_number(ips) and ips > 0:
        return 1e9 / ips
    real_time = entry.get("real_time")
    if not is_number(real_time):
        return None
    return real_time * NS_PER_UNIT.get(entry.get("time_unit", "ns"), 1.0)


def collect(benchmarks):
    """Map run name -> {"name", "ns", "target", "targets", "cv"} using medians (targets: the
    `target_BASE` counters by BASE), and name -> error."""
    aggregates = {}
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
            aggregates.setdefault(name, {})[b.get("aggregate_name")] = b
        else:
            plain.setdefault(name, []).append(b)

    results = {}
    for name in list(aggregates) + [n for n in plain if n not in aggregates]:
        cv = None
        if name in aggregates and "median" in aggregates[name]:
            agg = aggregates[name]
            entry = agg["median"]
            ns = ns_per_op(entry)
            target = entry.get("target")
            per_base = base_targets([entry])
            mean, stddev = agg.get("mean"), agg.get("stddev")
            if mean and stddev:
                # stddev over mean of items_per_second (or of real_time when no items).
                key = "items_per_second" if is_number(mean.get("items_per_second")) else "real_time"
                m, s = mean.get(key), stddev.get(key)
                if is_number(m) and is_number(s) and m > 0:
                    cv = s / m
        elif name in plain:
            values = [v for v in (ns_per_op(e) for e in plain[name]) if v is not None]
            ns = statistics.median(values) if values else None
            targets = [e["target"] for e in plain[name] if is_number(e.get("target"))]
            target = statistics.median(targets) if targets else None
            per_base = base_targets(plain[name])
            if len(values) > 1 and statistics.mean(values) > 0:
                cv = statistics.stdev(values) / statistics.mean(values)
        else:
            continue
        if ns is None:
            continue
        if not is_number(target) or target <= 0:
            target = None
        results[name] = {"name": name, "ns": ns, "target": target, "targets": per_base,
                         "cv": cv}
    return results, errors


def base_targets(entries):
    """The positive `target_BASE` counters of a benchmark's entries as {BASE: median}."""
    values = {}
    for e in entries:
        for key, value in e.items():
            if key.startswith("target_") and len(key) > 7 and is_number(value) and value > 0:
                values.setdefault(key[7:], []).append(value)
    return {base: statistics.median(v) for base, v in values.items()}


def split_name(name):
    """GROUP/KERNEL/IMPL[/args...] -> ("GROUP/KERNEL[/args...]", IMPL), or None."""
    parts = name.split("/")
    if len(parts) < 3 or not all(parts[:3]):
        return None
    kernel = "/".join(parts[:2] + parts[3:])
    return kernel, parts[2]


def is_rigid(impl):
    return impl == RIGID or impl.startswith(RIGID + "_")


def pairs(results):
    """Rows {kernel, impl, base, mine, theirs, ratio, target} and the unpaired names."""
    kernels = {}
    unpaired = []
    for name, result in results.items():
        split = split_name(name)
        if split is None:
            unpaired.append(name)
            continue
        kernel, impl = split
        kernels.setdefault(kernel, {})[impl] = result
    rows = []
    for kernel in sorted(kernels):
        impls = kernels[kernel]
        mine = sorted(i for i in impls if is_rigid(i))
        baselines = sorted(i for i in impls if not is_rigid(i))
        if not mine or not baselines:
            unpaired.extend(r["name"] for r in impls.values())
            continue
        if PREFERRED_BASELINE in baselines:
            baselines.remove(PREFERRED_BASELINE)
            baselines.insert(0, PREFERRED_BASELINE)
        for impl in mine:
            for base in baselines:
                m, b = impls[impl], impls[base]
                ratio = b["ns"] / m["ns"] if m["ns"] > 0 else float("inf")
                cvs = [c for c in (m["cv"], b["cv"]) if c is not None]
                rows.append({
                    "kernel": kernel if impl == RIGID else f"{kernel} ({impl})",
                    "key": (kernel, impl, base),
                    "base": base,
                    "mine": m["ns"],
                    "theirs": b["ns"],
                    "ratio": ratio,
                    "target": m["targets"].get(base, m["target"]),
                    "cv": max(cvs) if cvs else None,
                })
    return rows, unpaired


def fmt_ns(ns):
    return f"{ns:.2f}" if ns < 1e5 else f"{ns:.4g}"


def cpu_model():
    """The CPU model and the number of logical CPUs from /proc/cpuinfo (Linux), or None."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError:
        return None
    models = [line.split(":", 1)[1].strip() for line in text.splitlines()
              if line.lower().startswith("model name") and ":" in line]
    if not models:
        return None
    return models[0], len(models)


def header_lines(context, flags, cpuinfo):
    lines = ["# rigid benchmark report", ""]
    host = context.get("host_name", "unknown host")
    cpus = context.get("num_cpus", "?")
    mhz = context.get("mhz_per_cpu", "?")
    scaling = context.get("cpu_scaling_enabled")
    scaling_text = {True: "enabled", False: "disabled"}.get(scaling, "unknown")
    model = f"{cpuinfo[0]} ({cpuinfo[1]} logical CPUs in /proc/cpuinfo), " if cpuinfo else ""
    lines.append(f"- Machine: {model}host {host}, {cpus} CPUs at {mhz} MHz (Google Benchmark), "
                 f"CPU frequency scaling {scaling_text}")
    caches = context.get("caches")
    if isinstance(caches, list) and caches:
        parts = []
        for c in caches:
            if isinstance(c, dict) and is_number(c.get("size")):
                parts.append(f"L{c.get('level', '?')} {c.get('type', '')} "
                             f"{c['size'] // 1024} KiB".replace("  ", " "))
        if parts:
            lines.append("- Caches: " + ", ".join(parts))
    load_avg = context.get("load_avg")
    if isinstance(load_avg, list) and load_avg:
        lines.append("- Load average at the start: "
                     + ", ".join(f"{x:.2f}" for x in load_avg if is_number(x)))
    lines.append(f"- Date of the run: {context.get('date', 'unknown')} "
                 f"(report written {datetime.datetime.now().isoformat(timespec='seconds')})")
    if flags:
        lines.append(f"- Compiler and flags: `{flags}`")
    if context.get("executable"):
        lines.append(f"- Executable: `{context['executable']}`")
    build_type = context.get("library_build_type", "unknown")
    lines.append(f"- Google Benchmark library build type: {build_type}")
    if build_type == "debug":
        lines.append("  - ***WARNING*** Library was built as DEBUG (Debian's libbenchmark is). "
                     "The measured kernels and the timing loop (inline in benchmark.h) are "
                     "compiled with the flags above; only the library's bookkeeping is unoptimised")
    if scaling:
        lines.append("  - ***WARNING*** CPU scaling is enabled: expect noise in absolute times; "
                     "each ratio compares two kernels of the same run")
    lines.append("- ns/op: median of the repetitions, per item (batches of 1024); "
                 "ratio = baseline ns/op / rigid ns/op (> 1: rigid is faster)")
    lines.append("- Targets are minimum ratios (set on the double entries; float groups end "
                 "in `f`); **below** marks a ratio under its target, ~ a row whose "
                 f"repetitions vary by more than {NOISY_CV:.0%} (stddev/mean)")
    lines.append("")
    return lines


def status_of(row):
    target = row["target"]
    if target is None:
        mark = ""
    elif row["ratio"] < target:
        mark = "**below**"
    else:
        mark = "ok"
    if row["cv"] is not None and row["cv"] > NOISY_CV:
        mark = (mark + " ~").strip()
    return mark


def table_lines(rows, previous_rows):
    head = "| kernel | rigid ns/op | baseline | baseline ns/op | ratio | target | status |"
    rule = "| --- | ---: | --- | ---: | ---: | ---: | --- |"
    if previous_rows is not None:
        head += " ratio before | change |"
        rule += " ---: | ---: |"
        before = {r["key"]: r["ratio"] for r in previous_rows}
    lines = [head, rule]
    for r in rows:
        target = "" if r["target"] is None else f"{r['target']:.2f}"
        line = (f"| {r['kernel']} | {fmt_ns(r['mine'])} | {r['base']} | {fmt_ns(r['theirs'])} | "
                f"{r['ratio']:.2f} | {target} | {status_of(r)} |")
        if previous_rows is not None:
            old = before.get(r["key"])
            if old is None or old <= 0:
                line += " new | |"
            else:
                line += f" {old:.2f} | {100.0 * (r['ratio'] / old - 1.0):+.0f}% |"
        lines.append(line)
    return lines


def plot(rows, path):
    """Horizontal bars of the ratios (log scale) with the targets marked; None or a reason."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker
    except Exception as e:  # ImportError, or a broken installation
        return f"matplotlib is not available ({type(e).__name__}: {e})"
    if not rows:
        return "no rows to plot"
    labels = [f"{r['kernel']} vs {r['base']}" for r in rows]
    ratios = [r["ratio"] for r in rows]
    colors = ["tab:red" if r["target"] is not None and r["ratio"] < r["target"]
              else "tab:blue" for r in rows]
    height = max(4.0, 0.18 * len(rows) + 1.5)
    fig, ax = plt.subplots(figsize=(10, height))
    y = list(range(len(rows)))
    ax.barh(y, ratios, color=colors, height=0.7)
    targets = [(i, r["target"]) for i, r in enumerate(rows) if r["target"] is not None]
    if targets:
        ax.scatter([t for _, t in targets], [i for i, _ in targets], marker="|", s=120,
                   color="black", zorder=3, label="target")
        ax.legend(loc="lower right")
    ax.axvline(1.0, color="gray", linewidth=0.8)
    ax.set_xscale("log")
    ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_yticks(y)
    ax.set_yticklabels(labels, fontsize=6)
    ax.set_ylim(len(rows) - 0.5, -0.5)  # first row on top, no empty margins
    ax.set_xlabel("throughput ratio baseline ns / rigid ns (> 1: rigid faster; red: below target)")
    ax.set_title("rigid vs baselines")
    fig.tight_layout()
    try:
        fig.savefig(path, dpi=100)
    except OSError as e:
        return f"cannot write {path}: {e.strerror}"
    finally:
        plt.close(fig)
    return None


def report(data, flags, previous=None, png=None, cpuinfo=None):
    results, errors = collect(data["benchmarks"])
    rows, unpaired = pairs(results)
    previous_rows = None
    if previous is not None:
        previous_rows, _ = pairs(collect(previous["benchmarks"])[0])

    lines = header_lines(data.get("context", {}), flags, cpuinfo)
    if rows:
        lines.extend(table_lines(rows, previous_rows))
        lines.append("")
        targeted = [r for r in rows if r["target"] is not None]
        below = [r for r in targeted if r["ratio"] < r["target"]]
        summary = f"{len(rows)} comparison(s)"
        if targeted:
            summary += f", {len(targeted)} with a target, {len(below)} below target"
        lines.append(summary + ".")
        if targeted:
            lines.append("")
            lines.append("Every ratio against its target:")
            lines.append("")
            lines.extend(f"- {r['kernel']} vs {r['base']}: {r['ratio']:.2f} "
                         f"{'>=' if r['ratio'] >= r['target'] else '<'} {r['target']:.2f}"
                         f"{'' if r['ratio'] >= r['target'] else ' (below target)'}"
                         for r in targeted)
    else:
        lines.append("No GROUP/KERNEL/rigid benchmark with a baseline was found.")

    if png:
        reason = plot(rows, png)
        lines.append("")
        if reason is None:
            lines.append(f"Bar chart of the ratios: `{os.path.basename(png)}`.")
        else:
            lines.append(f"No bar chart: {reason}.")

    if unpaired:
        lines.append("")
        lines.append("Benchmarks without a rigid/baseline pair:")
        lines.append("")
        for name in sorted(unpaired):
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
    parser.add_argument("--previous", help="an earlier JSON file: adds a before/after column")
    parser.add_argument("--png", help="write a bar chart of the ratios here (needs matplotlib)")
    args = parser.parse_args(argv)

    data = load(args.json)
    previous = None
    if args.previous:
        # Only context: a run that was interrupted leaves a truncated JSON, which the next run
        # keeps as its previous one; that must not cost the report.
        if os.path.exists(args.previous):
            try:
                previous = parse(args.previous)
            except BadInput as e:
                print(f"report.py: ignoring the previous run: {e}; no before/after column",
                      file=sys.stderr)
        else:
            print(f"report.py: no previous file {args.previous}; no before/after column",
                  file=sys.stderr)
    text = report(data, args.flags, previous, args.png, cpu_model())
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
