"""Joint association hypotheses: the type every associator returns, and their probabilities."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["JointHypothesis", "softmax_hypotheses"]


@dataclass
class JointHypothesis:
    """One joint association of a frame.

    assign (M, N) int: detection index given to marker n in camera m, or -1 (missed / not seen);
    log_score: log-likelihood ratio of the hypothesis (up to a per-frame constant);
    prob: probability normalised over the hypotheses returned for the frame.
    """
    assign: np.ndarray
    log_score: float
    prob: float


def softmax_hypotheses(assigns, costs):
    """JointHypothesis list from assigns [(M, N)] and costs (n,) in increasing cost."""
    ls = [-float(c) for c in costs]
    if not ls:
        return []
    top = max(ls)
    w = [math.exp(x - top) for x in ls]
    total = sum(w)
    return [JointHypothesis(a, s, p / total) for a, s, p in zip(assigns, ls, w)]
