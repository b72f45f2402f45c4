"""The measurement function's printed parts: the projection kernels and the per-marker chain rule.

Both are symbolic like the model kernels and go through the same printers, so the C template
holds no arithmetic of its own and every operation count in a header is the printer's count.
"""

from __future__ import annotations

import symengine as se

from codegen import derive, projection


def chain_kernels(d: derive.Derivation) -> list:
    """Per marker k: H (2, N_STATE) = D (2, 3) @ J (3, N_STATE) with D = d pixels / dX (symbols
    ``D<i>``) and J the marker's Jacobian (symbols ``J<i>``). Entries of J that are exactly 0 or 1
    in the derivation are substituted, so their products are never printed."""
    n = d.n_state
    out = []
    for k in range(len(d.markers) // 3):
        items = [(r * n + j, _chain_entry(d, k, r, j)) for r in range(2) for j in range(n)]
        out.append(derive.kernel(f"chain_m{k}", items))
    return out


def _chain_entry(d: derive.Derivation, k: int, r: int, j: int):
    """H[r, j] of marker k: sum over a of D[r, a] * dX_a/dq_j (structural zeros and ones resolved)."""
    n, total = d.n_state, se.Integer(0)
    for a in range(3):
        e = d.dq[(3 * k + a) * n + j]
        if e != 0:
            total += se.Symbol(f"D{3 * r + a}") * (1 if e == 1 else se.Symbol(f"J{a * n + j}"))
    return total


def projection_kernels() -> list:
    """[project, project_jacobian] (codegen.projection), in the order they are printed."""
    ks = projection.kernels()
    return [ks["project"], ks["project_jacobian"]]


def measure_ops(ops_markers_jacobian: int, proj_ops: int, chain_ops: list, n_marker: int, n_cam: int) -> int:
    """Operations of gam_measure_all for ``n_cam`` cameras: the markers_jacobian kernel once, then
    per camera one projection with its Jacobian and one chain-rule product per marker."""
    return ops_markers_jacobian + n_cam * (n_marker * proj_ops + sum(chain_ops))
