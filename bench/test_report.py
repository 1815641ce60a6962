#!/usr/bin/env python3
"""Tests of bench/report.py on small hand-written Google Benchmark JSON documents.

Expected ratios are computed here from the figures written into the fake files
(ratio = baseline ns / rigid ns, ns = 1e9 / items_per_second of the median), not taken from
the script's output.
"""

import json
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report  # noqa: E402


def aggregate(name, ns_median, ns_mean=None, cv=0.01, target=None):
    """The median/mean/stddev aggregates Google Benchmark writes for one benchmark."""
    ns_mean = ns_median if ns_mean is None else ns_mean
    out = []
    for agg, ips in (("median", 1e9 / ns_median), ("mean", 1e9 / ns_mean),
                     ("stddev", cv * 1e9 / ns_mean)):
        e = {"name": f"{name}_{agg}", "run_name": name, "run_type": "aggregate",
             "aggregate_name": agg, "repetitions": 5, "real_time": 1000.0, "cpu_time": 1000.0,
             "time_unit": "ns", "items_per_second": ips}
        if target is not None:
            e["target"] = target if agg != "stddev" else 0.0
        out.append(e)
    return out


def document(benchmarks, build_type="debug"):
    return {"context": {"date": "2026-12-12T12:00:00+00:00", "host_name": "ci",
                        "num_cpus": 2, "mhz_per_cpu": 2100, "cpu_scaling_enabled": False,
                        "library_build_type": build_type, "load_avg": [0.5, 0.4, 0.3],
                        "caches": [{"type": "Data", "level": 1, "size": 32768}]},
            "benchmarks": benchmarks}


def table_row(text, kernel, base):
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) >= 7 and cells[0] == kernel and cells[2] == base:
            return cells
    raise AssertionError(f"no row for {kernel} vs {base} in\n{text}")


class ReportTest(unittest.TestCase):
    def setUp(self):
        self.benchmarks = (aggregate("so3/exp/rigid", 5.0, target=3.0)
                           + aggregate("so3/exp/eigen", 20.0)
                           + aggregate("so3f/exp/rigid", 4.0)
                           + aggregate("so3f/exp/eigen", 6.0)
                           + aggregate("so3/log/rigid", 10.0, cv=0.2, target=1.3)
                           + aggregate("so3/log/eigen", 11.0)
                           + aggregate("batch/so3_exp/rigid_batch", 2.0, target=3.0)
                           + aggregate("batch/so3_exp/eigen", 10.0)
                           + aggregate("se3/exp/rigid", 25.0)
                           + aggregate("loose_benchmark", 7.0)
                           + [{"name": "se3/log/rigid", "run_name": "se3/log/rigid",
                               "run_type": "iteration", "error_occurred": True,
                               "error_message": "boom"}])

    def test_ratios_targets_and_marks(self):
        text = report.report(document(self.benchmarks), "g++ -O3")
        row = table_row(text, "so3/exp", "eigen")
        self.assertEqual(row[1], "5.00")
        self.assertEqual(row[3], "20.00")
        self.assertEqual(row[4], f"{20.0 / 5.0:.2f}")
        self.assertEqual(row[5], "3.00")
        self.assertEqual(row[6], "ok")
        row = table_row(text, "so3/log", "eigen")
        self.assertEqual(row[4], f"{11.0 / 10.0:.2f}")
        self.assertEqual(row[6], "**below** ~")  # 1.1 < 1.3, and cv 0.2 > 0.1
        # Float group pairs by itself, without a target.
        row = table_row(text, "so3f/exp", "eigen")
        self.assertEqual(row[4], f"{6.0 / 4.0:.2f}")
        self.assertEqual(row[5], "")
        # An IMPL rigid_* is ours and named in the kernel column.
        row = table_row(text, "batch/so3_exp (rigid_batch)", "eigen")
        self.assertEqual(row[4], f"{10.0 / 2.0:.2f}")
        self.assertIn("4 comparison(s), 3 with a target, 1 below target.", text)
        self.assertIn("- so3/log vs eigen: 1.10 < 1.30 (below target)", text)
        self.assertIn("- so3/exp vs eigen: 4.00 >= 3.00\n", text)

    def test_target_per_baseline(self):
        # target 1.5 against eigen; the counter target_loop = 1.0 against the loop baseline.
        benchmarks = (aggregate("so3/compose_batch/rigid", 2.0, target=1.5)
                      + aggregate("so3/compose_batch/eigen", 2.5)
                      + aggregate("so3/compose_batch/loop", 1.9))
        for e in benchmarks[:3]:
            e["target_loop"] = 1.0 if e["aggregate_name"] != "stddev" else 0.0
        text = report.report(document(benchmarks), "g++ -O3")
        row = table_row(text, "so3/compose_batch", "eigen")
        self.assertEqual(row[4], f"{2.5 / 2.0:.2f}")
        self.assertEqual(row[5], "1.50")
        self.assertEqual(row[6], "**below**")  # 1.25 < 1.5
        row = table_row(text, "so3/compose_batch", "loop")
        self.assertEqual(row[4], f"{1.9 / 2.0:.2f}")
        self.assertEqual(row[5], "1.00")
        self.assertEqual(row[6], "**below**")  # 0.95 < 1.0
        benchmarks[6]["items_per_second"] = 1e9 / 2.1  # the loop's median: 2.1 ns
        row = table_row(report.report(document(benchmarks), ""), "so3/compose_batch", "loop")
        self.assertEqual(row[4], f"{2.1 / 2.0:.2f}")
        self.assertEqual(row[6], "ok")

    def test_header_unpaired_and_errors(self):
        text = report.report(document(self.benchmarks), "g++ -O3", cpuinfo=("Some CPU", 2))
        self.assertIn("Some CPU", text)
        self.assertIn("`g++ -O3`", text)
        self.assertIn("Library was built as DEBUG", text)
        self.assertIn("L1 Data 32 KiB", text)
        self.assertIn("- se3/exp/rigid: 25.00 ns/op", text)
        self.assertIn("- loose_benchmark: 7.00 ns/op", text)
        self.assertIn("- se3/log/rigid: boom", text)
        release = report.report(document(self.benchmarks, "release"), "")
        self.assertNotIn("DEBUG", release)

    def test_previous_column(self):
        old = (aggregate("so3/exp/rigid", 10.0, target=3.0) + aggregate("so3/exp/eigen", 20.0))
        text = report.report(document(self.benchmarks), "", previous=document(old))
        row = table_row(text, "so3/exp", "eigen")
        self.assertEqual(row[7], f"{20.0 / 10.0:.2f}")
        self.assertEqual(row[8], f"{100 * ((20.0 / 5.0) / (20.0 / 10.0) - 1):+.0f}%")
        self.assertEqual(table_row(text, "so3/log", "eigen")[7], "new")

    def test_plain_entries_without_aggregates(self):
        plain = [{"name": "so3/exp/rigid", "run_type": "iteration", "items_per_second": 1e9 / ns,
                  "target": 1.0} for ns in (4.0, 5.0, 100.0)]
        plain += [{"name": "so3/exp/eigen", "run_type": "iteration", "real_time": ns,
                   "time_unit": "us"} for ns in (0.01, 0.01)]
        text = report.report(document(plain), "")
        row = table_row(text, "so3/exp", "eigen")
        self.assertEqual(row[1], "5.00")  # median of 4, 5, 100
        self.assertEqual(row[3], "10.00")  # 0.01 us
        self.assertEqual(row[4], "2.00")

    def test_command_line_png_and_bad_input(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bench.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(document(self.benchmarks), f)
            out, png = os.path.join(d, "r.md"), os.path.join(d, "r.png")
            script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "report.py")
            subprocess.run([sys.executable, script, path, "--output", out, "--png", png,
                            "--previous", os.path.join(d, "missing.json")], check=True,
                           capture_output=True)
            with open(out, encoding="utf-8") as f:
                text = f.read()
            if os.path.exists(png):
                self.assertIn("Bar chart of the ratios: `r.png`.", text)
            else:
                self.assertIn("No bar chart: matplotlib is not available", text)
            # A truncated previous run (an interrupted one) costs only the before/after column.
            prev = os.path.join(d, "previous.json")
            with open(prev, "w", encoding="utf-8") as f:
                f.write(json.dumps(document(self.benchmarks))[:200])
            ok = subprocess.run([sys.executable, script, path, "--output", out, "--previous",
                                 prev], capture_output=True)
            self.assertEqual(ok.returncode, 0)
            self.assertIn(b"ignoring the previous run", ok.stderr)
            with open(out, encoding="utf-8") as f:
                self.assertNotIn("ratio before", f.read())
            with open(path, "w", encoding="utf-8") as f:
                f.write("{not json")
            bad = subprocess.run([sys.executable, script, path], capture_output=True)
            self.assertNotEqual(bad.returncode, 0)
            self.assertIn(b"not valid JSON", bad.stderr)


if __name__ == "__main__":
    unittest.main()
