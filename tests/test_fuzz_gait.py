"""Fuzzing the gait loader: whatever JSON or bytes it is given, a Gait or a GaitError/ResultError, never a traceback."""

import json

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from quadlib.errors import GaitError, ResultError
from quadlib.gait import GENE_NAMES, JOINT_NAMES, N_GENES, Gait, gait_from_data, load_gait, load_gait_file, resolve_gait

FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
TROT = load_gait("trot")

scalars = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(), st.text(max_size=8))
json_values = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=6),
                                                            st.dictionaries(st.text(max_size=8), inner, max_size=5)),
                           max_leaves=30)
near_gaits = st.one_of(
    st.lists(st.one_of(st.floats(), st.integers(), st.booleans(), st.none(), st.text(max_size=3)),
             min_size=N_GENES - 1, max_size=N_GENES + 1),
    st.fixed_dictionaries({"frequency": scalars, "force": scalars,
                           "joints": st.dictionaries(st.sampled_from(JOINT_NAMES + ("XX",)), json_values, max_size=9)}),
    st.fixed_dictionaries({"best_genome": json_values, "name": json_values}),
    st.fixed_dictionaries({"genes": json_values}),
)


def is_a_valid_gait(gait) -> bool:
    genes = gait.genes
    return genes.shape == (N_GENES,) and np.isfinite(genes).all() and genes[0] >= 0 and genes[1] >= 0


@FAST
@given(st.one_of(json_values, near_gaits))
def test_parsed_json_gives_a_valid_gait_or_a_gait_error(data):
    try:
        gait = gait_from_data(data)
    except GaitError as exc:
        assert str(exc) and "\n" not in str(exc)
    else:
        assert is_a_valid_gait(gait)


@FAST
@given(st.integers(0, N_GENES - 1), st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers()))
def test_one_changed_gene_is_a_gait_or_an_error_naming_that_gene(index, value):
    genes = TROT.to_vector()
    genes[index] = value
    try:
        gait = Gait(genes)
    except GaitError as exc:
        assert f"gene {index} ({GENE_NAMES[index]})" in str(exc)
    else:
        assert gait.genes[index] == float(value) and is_a_valid_gait(gait)


@FAST
@given(st.binary(max_size=200))
def test_any_bytes_in_a_gait_file_give_a_gait_or_a_named_error(tmp_path_factory, content):
    path = tmp_path_factory.mktemp("fuzz") / "g.json"
    path.write_bytes(content)
    try:
        load_gait_file(path)
    except (GaitError, ResultError) as exc:
        assert "g.json" in str(exc)


@FAST
@given(st.one_of(json_values, near_gaits))
def test_any_json_in_a_gait_file_gives_a_gait_or_a_named_error(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("fuzz") / "g.json"
    path.write_text(json.dumps(data))
    try:
        gait = load_gait_file(path)
    except (GaitError, ResultError) as exc:
        assert "g.json" in str(exc)
    else:
        assert is_a_valid_gait(gait)


@FAST
@given(st.text(max_size=300))
def test_any_cli_gait_argument_resolves_or_raises_a_named_error(text):
    try:
        gait = resolve_gait(text)
    except (GaitError, ResultError) as exc:
        assert str(exc)
    else:
        assert is_a_valid_gait(gait)

