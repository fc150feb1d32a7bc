"""Benchmarks of the FMU and the harness (`make bench` -> results/bench.md,
bench/history.csv, docs/performance.md); see bench/runner.py."""
