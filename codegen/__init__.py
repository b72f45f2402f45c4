"""Code generation: model YAML -> symbolic rotor chain -> printed Python and C (generated/).

Owns the derivation (:mod:`.derive`, :mod:`.projection`, :mod:`.measure`), the printers
(:mod:`.printers`), the templates and emission (:mod:`.emit`), generate-time C builds
(:mod:`.cbuild`) and the command line (:mod:`.cli`, ``python -m codegen``, ``gamodel generate``).
Needs the optional ``[codegen]`` packages (symengine, jinja2); nothing in the runtime imports it.

May import: gamodel.kinematics, gamodel.runtime, gamodel.io.
"""
