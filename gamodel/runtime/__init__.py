"""Runtime: loading the generated measurement modules and running their kernels. Owns the loader
(:mod:`.loader`: packaged names, generated .py files, user YAML generated into the cache), the
array handling and the Python backend (:mod:`.backend`), and the cffi C backend (:mod:`.cbackend`).
The one place that chooses a backend and packs cameras for the kernels.

May import: gamodel.errors, gamodel.io, gamodel.kinematics (model files only), gamodel.vision.
Never sympy, symengine, jinja2 or codegen (a YAML that needs generating runs ``python -m codegen``
in a subprocess).
"""
