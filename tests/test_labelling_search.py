"""The start-up's compiled labelling search returns what the Python reference returns, node for
node: the same labellings in the same order, under the node budget and past it, with ties."""

import numpy as np
import pytest

from gamodel.track.startup import labelling, search_c


def _problem(rng, N, P, density, integer_costs):
    ok = rng.random((N, N, P, P)) < density
    ok = ok & ok.transpose(1, 0, 3, 2)  # a pair is feasible both ways, as compatibility gives
    E = rng.integers(0, 4, (N, N, P, P)).astype(float) if integer_costs else \
        rng.exponential(2.0, (N, N, P, P))
    return ok, E + E.transpose(1, 0, 3, 2)


def _compiled():
    if search_c._lib() is None:
        pytest.skip("no C compiler: the start-up uses the Python search")


@pytest.mark.parametrize("seed", range(8))
def test_compiled_search_equals_the_python_reference(seed):
    _compiled()
    rng = np.random.default_rng(seed)
    N, P = int(rng.integers(3, 9)), int(rng.integers(3, 12))
    ok, E = _problem(rng, N, P, rng.uniform(0.3, 0.9), integer_costs=seed % 2 == 0)
    args = (int(rng.integers(1, N + 1)), int(rng.integers(1, 15)), float(rng.uniform(0.5, 6)),
            int(rng.choice([50, 500, 100000])))
    ref = labelling.labellings_py(ok, E, *args)
    got = labelling.labellings(ok, E, *args)
    assert got.shape == ref.shape and np.array_equal(got, ref)


def test_compiled_search_on_a_model_frame_with_clutter_equals_the_reference():
    _compiled()
    from gamodel.fitting import fit
    from gamodel.runtime import loader
    m = loader.load("two_legs")
    rng = np.random.default_rng(3)
    X = m.markers(fit.random_poses(m, 1, rng)[0], m.DEFAULT_PARAMS)
    X = np.vstack([X[1:], X[0] + rng.normal(0, 0.3, (5, 3))])  # one marker lost, 5 clutter
    b = labelling.pair_bounds(m, m.DEFAULT_PARAMS, 0.05, 0.02, 400)
    ok, E = labelling.compatibility(b, X), labelling.excess_cost(b, X)
    for nodes in (300, 100000):
        ref = labelling.labellings_py(ok, E, 4, 12, 4.0, nodes)
        assert len(ref) and np.array_equal(labelling.labellings(ok, E, 4, 12, 4.0, nodes), ref)


def test_without_a_compiler_the_python_search_runs(monkeypatch):
    rng = np.random.default_rng(0)
    ok, E = _problem(rng, 5, 6, 0.7, False)
    monkeypatch.setattr(search_c, "_LIB", [None])
    assert search_c.search(ok, E, [0, 1, 2, 3, 4], 2, 5, 4.0, 1000) is None
    assert np.array_equal(labelling.labellings(ok, E, 2, 5), labelling.labellings_py(ok, E, 2, 5))
