"""Fuzzing the gait loader: whatever JSON or bytes it is given, a Gait or a GaitError/ResultError, never a traceback.

A parse that succeeds must give the gait the data describes: its 26 numbers in the file format's order and
its name, not merely some valid gait.
"""

import json

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from quadlib.errors import GaitError, ResultError
from quadlib.gait import (GENE_NAMES, JOINT_NAMES, N_GENES, TRIPLET_FIELDS, Gait, gait_from_data, load_gait,
                          load_gait_file, resolve_gait)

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
# genomes that parse (about half: a negative force or frequency is refused), in each of the file's forms
genomes = st.lists(st.floats(-1e6, 1e6), min_size=N_GENES, max_size=N_GENES)
gait_files = st.one_of(
    genomes,
    genomes.map(lambda genes: {"genes": genes, "name": "fuzzed"}),
    genomes.map(lambda genes: {"best_genome": genes}),
    genomes.map(lambda genes: {"frequency": genes[0], "force": genes[1],
                               "joints": {joint: dict(zip(TRIPLET_FIELDS, genes[2 + 3 * j: 5 + 3 * j]))
                                          for j, joint in enumerate(JOINT_NAMES)}}),
)
TROT_FILE = json.dumps(TROT.to_vector()).encode()
# the Trot's file with a few bytes replaced somewhere: mostly broken, sometimes another gait
edited_trot_files = st.builds(lambda at, cut, insert: TROT_FILE[:at] + insert + TROT_FILE[at + cut:],
                              st.integers(0, len(TROT_FILE)), st.integers(0, 3), st.binary(max_size=3))


def is_a_valid_gait(gait) -> bool:
    genes = gait.genes
    return genes.shape == (N_GENES,) and np.isfinite(genes).all() and genes[0] >= 0 and genes[1] >= 0


def numbers_in(data) -> list:
    """The 26 numbers a gait file holds, read as its format defines: a list, 'genes', 'best_genome' or named joints."""
    if isinstance(data, list):
        return data
    if "genes" in data:
        return data["genes"]
    if "best_genome" in data:
        return data["best_genome"]
    return [data["frequency"], data["force"]] + [data["joints"][joint][field]
                                                 for joint in JOINT_NAMES for field in TRIPLET_FIELDS]


def is_the_gait_of(gait, data) -> bool:
    """A valid gait holding exactly the numbers and the name that ``data`` gives."""
    name = data.get("name") if isinstance(data, dict) else None
    return is_a_valid_gait(gait) and gait.to_vector() == [float(v) for v in numbers_in(data)] and gait.name == name


@FAST
@given(st.one_of(json_values, near_gaits, gait_files))
def test_parsed_json_gives_the_gait_it_describes_or_a_gait_error(data):
    try:
        gait = gait_from_data(data)
    except GaitError as exc:
        assert str(exc) and "\n" not in str(exc)
    else:
        assert is_the_gait_of(gait, data)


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
@given(st.one_of(st.binary(max_size=200), edited_trot_files))
def test_any_bytes_in_a_gait_file_give_the_gait_they_hold_or_a_named_error(tmp_path_factory, content):
    path = tmp_path_factory.mktemp("fuzz") / "g.json"
    path.write_bytes(content)
    try:
        gait = load_gait_file(path)
    except (GaitError, ResultError) as exc:
        assert "g.json" in str(exc)
    else:
        assert is_the_gait_of(gait, json.loads(content))


@FAST
@given(st.one_of(json_values, near_gaits, gait_files))
def test_any_json_in_a_gait_file_gives_the_gait_it_describes_or_a_named_error(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("fuzz") / "g.json"
    path.write_text(json.dumps(data))
    try:
        gait = load_gait_file(path)
    except (GaitError, ResultError) as exc:
        assert "g.json" in str(exc)
    else:
        assert is_the_gait_of(gait, json.loads(json.dumps(data)))


@FAST
@given(st.text(max_size=300))
def test_any_cli_gait_argument_resolves_or_raises_a_named_error(text):
    try:
        gait = resolve_gait(text)
    except (GaitError, ResultError) as exc:
        assert str(exc)
    else:
        assert is_a_valid_gait(gait)

