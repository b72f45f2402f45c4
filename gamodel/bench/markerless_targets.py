"""Issue 19's targets read off the markerless benchmark's rows (gamodel vs Pose2Sim's filtered
output, section by section): bone-length CV below Pose2Sim's by 10x, reprojection error no worse,
RMSE on the C3D-based truth <= 0.8x Pose2Sim's, and tracking with 2 cameras where Pose2Sim's
triangulation has gaps (more frames complete than Pose2Sim). A target with a method missing is
NOT MEASURED, never met."""

from __future__ import annotations

import math


def _get(rows, section: str, method: str, column: str):
    for r in rows:
        if r["section"] == section and r["item"] == method:
            v = r.get(column)
            return v if isinstance(v, (int, float)) and math.isfinite(v) else None
    return None


def _pair(rows, section, column):
    return _get(rows, section, "gamodel", column), _get(rows, section, "Pose2Sim", column)


def _line(name: str, section: str, g, p, ok) -> str:
    if g is None or p is None:
        return f"NOT MEASURED  {name} [{section}]: gamodel {g}, Pose2Sim {p}"
    return f"{'MET' if ok(g, p) else 'NOT MET':12s}  {name} [{section}]: gamodel {g:.4g}, Pose2Sim {p:.4g}"


def target_lines(rows: list) -> list[str]:
    sections = list(dict.fromkeys(r["section"] for r in rows))
    out = []
    for s in sections:
        g, p = _pair(rows, s, "bone CV %")
        out.append(_line("bone CV <= Pose2Sim / 10", s, g, p, lambda a, b: a <= b / 10))
        if "real" in s:
            g, p = _pair(rows, s, "reproj px")
            out.append(_line("reprojection px <= Pose2Sim", s, g, p, lambda a, b: a <= b))
        elif "4 cams" in s:
            g, p = _pair(rows, s, "RMSE mm")
            out.append(_line("RMSE <= 0.8 x Pose2Sim", s, g, p, lambda a, b: a <= 0.8 * b))
        elif "2 cams" in s:
            g, p = _pair(rows, s, "complete %")
            line = _line("2 cams: more frames complete than Pose2Sim (gaps)", s, g, p,
                         lambda a, b: a > b or a == b == 100.0)
            out.append(line + _rmse_note(rows, s))
    return out


def _rmse_note(rows, section: str) -> str:
    """How accurate the frames are that the completeness counts (not a target of its own)."""
    g, p = _pair(rows, section, "RMSE mm")
    if g is None or p is None:
        return ""
    return f" (RMSE mm: gamodel {g:.4g}, Pose2Sim {p:.4g})"
