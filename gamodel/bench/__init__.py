"""Benchmarks (tools, not runtime), run by ``gamodel bench`` or ``python -m gamodel.bench.<name>``.

May import anything in gamodel, and codegen.
"""
