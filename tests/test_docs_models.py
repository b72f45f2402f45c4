"""docs/models.md documents every YAML key the loader accepts, its example loads with the
documented state and parameter names, and its standard-model table and figures are current."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parents[1] / "docs"
TEXT = (DOCS / "models.md").read_text()


def yaml_example() -> str:
    return re.search(r"```yaml\n(.*?)```", TEXT, flags=re.S).group(1)


@pytest.mark.parametrize("group", ["_TOP_KEYS", "_ORIGIN_KEYS", "_DEFAULT_KEYS", "_SEGMENT_KEYS",
                                   "_JOINT_KEYS", "_MARKER_KEYS"])
def test_every_loader_key_is_documented(group):
    from gamodel.kinematics import parse as spec_parse
    missing = [k for k in getattr(spec_parse, group) if f"| `{k}` |" not in TEXT]
    assert not missing, f"docs/models.md has no table row for {group} {missing}"


def test_every_joint_type_is_documented():
    from gamodel.kinematics.spec import JOINT_DOF
    assert all(f"`{t}`" in TEXT for t in JOINT_DOF)


def test_example_loads_with_documented_names():
    from gamodel.kinematics.parse import parse_model
    model = parse_model(yaml_example().encode(), "docs/models.md")
    states = re.search(r"state vector is `(.*?)` and", TEXT, flags=re.S).group(1)
    params = re.search(r"parameter vector `(.*?)` \(see", TEXT, flags=re.S).group(1)
    assert list(model.state_names) == re.split(r",\s*", " ".join(states.split()))
    assert list(model.param_names) == re.split(r",\s*", " ".join(params.split()))


def test_example_typo_is_rejected_as_documented():
    from gamodel.errors import ModelError
    from gamodel.kinematics.parse import parse_model
    bad = yaml_example().replace("type: hinge", "type: balll")
    with pytest.raises(ModelError, match=r"joint.type must be one of ball, swing, hinge, fixed"):
        parse_model(bad.encode(), "arm.yaml")


def test_standard_model_table_and_figures():
    from gamodel.runtime.loader import load
    for name in ("leg", "two_legs", "two_arms", "full_body"):
        m = load(name)
        row = re.search(rf"^\| `{name}` \| (\d+) \| (\d+) \| (\d+) \|", TEXT, flags=re.M)
        assert row, name
        assert tuple(map(int, row.groups())) == (m.N_SEGMENT, m.N_MARKER, m.N_STATE)
        fig = DOCS / "figures" / f"model_{name}.png"
        assert f"(figures/model_{name}.png)" in TEXT and fig.stat().st_size > 20_000
