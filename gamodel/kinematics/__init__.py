"""Kinematics: the model as data. Owns the YAML model format (:mod:`.parse`, the validating
loader), the model description (:mod:`.spec`: segments, joints, markers, parameters), numeric GA
rotors (:mod:`.algebra`, clifford), the rotor chain (:mod:`.chain`) that codegen lowers, and
the matching of a recording's marker labels to a model's markers (:mod:`.labels`).

May import: gamodel.errors, gamodel.io. Never sympy, symengine or jinja2 (codegen brings those).
"""
