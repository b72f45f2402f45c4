"""The ``gamodel`` subcommands, one module each (``add_parser``, ``run``), dispatched by gamodel.cli.

May import anything in gamodel; codegen only in :mod:`.generate` (lazily).
"""
