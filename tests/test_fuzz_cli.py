"""Fuzzing ``quadlib simulate FILE``: whatever the file holds, exit 0 or exit 2 with one line, never a traceback."""

import json

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from quadlib.cli.main import main
from quadlib.gait import JOINT_NAMES, N_GENES, load_gait

FAST = settings(max_examples=40, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])

scalars = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(), st.text(max_size=8))
json_values = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=6),
                                                            st.dictionaries(st.text(max_size=8), inner, max_size=5)),
                           max_leaves=30)
worlds = st.fixed_dictionaries({"world": st.one_of(st.sampled_from(["2d", "3d", "sphere", "4d"]), scalars),
                                "steps": st.one_of(st.integers(-5, 300), scalars)},
                               optional={"fitness": st.one_of(st.sampled_from(["euclidean", "speed"]), scalars),
                                         "morphology": json_values, "options": json_values, "extra": scalars})
file_contents = st.one_of(
    json_values,
    st.lists(st.one_of(st.floats(), st.integers(-3, 3), st.none()), min_size=N_GENES, max_size=N_GENES),
    st.fixed_dictionaries({"frequency": scalars, "force": scalars,
                           "joints": st.dictionaries(st.sampled_from(JOINT_NAMES), json_values, max_size=8)}),
    st.fixed_dictionaries({"best_genome": st.one_of(st.just(load_gait("trot").to_vector()), json_values),
                           "best_fitness": scalars, "config": st.one_of(json_values, st.fixed_dictionaries(
                               {"world": st.one_of(worlds, json_values)}))}),
)


def simulate_exits_cleanly(path, capsys) -> None:
    status = main(["simulate", str(path), "--steps", "200", "--json"])
    out, err = capsys.readouterr()
    if status == 0:
        assert set(json.loads(out)) == {"final_position", "fitness", "fell"}
    else:
        assert status == 2 and "Traceback" not in err and len(err.strip().splitlines()) == 1


@FAST
@given(st.binary(max_size=300))
def test_any_bytes_in_the_file_exit_0_or_2_with_one_line(tmp_path_factory, capsys, content):
    path = tmp_path_factory.mktemp("fuzz") / "in.json"
    path.write_bytes(content)
    simulate_exits_cleanly(path, capsys)


@FAST
@given(file_contents)
def test_any_json_in_the_file_exits_0_or_2_with_one_line(tmp_path_factory, capsys, data):
    path = tmp_path_factory.mktemp("fuzz") / "in.json"
    path.write_text(json.dumps(data))
    simulate_exits_cleanly(path, capsys)
