"""Benchmarks of issue 5 (`make bench` -> results/bench.md); see bench/runner.py."""
