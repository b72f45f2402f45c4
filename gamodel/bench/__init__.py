"""Benchmarks (tools, not runtime): ``python -m gamodel.bench.codegen [--quick]``."""
