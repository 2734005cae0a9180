"""The gait model: layout, names, units, validation, serialisation."""

import json
import math

import numpy as np
import pytest

from quadlib.errors import ResultError
from quadlib.gait import (GENE_NAMES, JOINT_NAMES, N_GENES, Gait, GaitError, check_simulatable, gait_from_data,
                          gene_index, hz, load_gait, load_gait_file, rad_per_step, resolve_gait)

TROT = load_gait("trot")


def test_gene_layout_is_frequency_force_then_eight_triplets_in_paper_order():
    assert N_GENES == 26
    assert GENE_NAMES[:2] == ("frequency", "force")
    assert JOINT_NAMES == ("LH-prox", "LH-dist", "LF-prox", "LF-dist", "RH-prox", "RH-dist", "RF-prox", "RF-dist")
    assert GENE_NAMES[2:5] == ("LH-prox.max_angle", "LH-prox.offset", "LH-prox.phase")
    assert GENE_NAMES[-1] == "RF-dist.phase"


def test_named_joint_access_reads_the_right_triplet():
    genes = TROT.genes
    rf_dist = TROT.joint("RF-dist")
    assert (rf_dist.max_angle, rf_dist.offset, rf_dist.phase) == tuple(genes[23:26])
    assert TROT.joint("LH-prox").phase == genes[4]
    assert TROT.frequency == 0.12 and TROT.force == genes[1]


def test_wrong_length_names_the_expected_26_and_the_paper_boogie_hint():
    with pytest.raises(GaitError, match=r"26 genes, got 23 \(one joint triplet short"):
        Gait([0.04, 4] + [20, 0, 0] * 7)
    with pytest.raises(GaitError, match="26 genes, got 27"):
        Gait([0.0] * 27)


def test_non_finite_gene_is_named_by_index_and_name():
    genes = TROT.to_vector()
    genes[4] = float("nan")
    with pytest.raises(GaitError, match=r"gene 4 \(LH-prox.phase\) is not finite"):
        Gait(genes)
    genes[4] = float("inf")
    with pytest.raises(GaitError, match=r"gene 4 \(LH-prox.phase\)"):
        Gait(genes)


def test_non_numeric_gene_is_named():
    genes = TROT.to_vector()
    genes[7] = "fast"
    with pytest.raises(GaitError, match=r"gene 7 \(LH-dist.phase\) is not a number"):
        Gait(genes)


def test_nested_or_string_input_is_refused():
    with pytest.raises(GaitError, match="flat"):
        Gait(np.zeros((2, 13)))
    with pytest.raises(GaitError, match="list of 26 numbers"):
        Gait("trot")


def test_gait_is_immutable_and_with_gene_returns_a_changed_copy():
    with pytest.raises(ValueError):
        TROT.genes[0] = 1.0
    faster = TROT.with_gene("frequency", 0.2)
    assert faster.frequency == 0.2 and TROT.frequency == 0.12
    with pytest.raises(GaitError, match="out of range"):
        TROT.with_gene(26, 1.0)
    with pytest.raises(GaitError, match="unknown gene"):
        TROT.with_gene("LH-prox.speed", 1.0)


def test_targets_follow_the_paper_formula_in_radians():
    t = 37
    expected = [math.radians(o) + math.radians(a) * math.sin(TROT.frequency * t + math.radians(ph))
                for a, o, ph in TROT.triplets]
    np.testing.assert_allclose(TROT.targets(t), expected, rtol=0, atol=1e-15)


def test_targets_are_vectorised_over_step_arrays():
    t = np.arange(12).reshape(3, 4)
    out = TROT.targets(t)
    assert out.shape == (3, 4, 8)
    np.testing.assert_array_equal(out[2, 1], TROT.targets(9))


def test_boogie_moves_all_joints_in_phase():
    targets = load_gait("boogie").targets(np.arange(200))
    assert np.ptp(targets, axis=1).max() == 0.0


def test_frequency_units_convert_between_rad_per_step_and_hz():
    assert hz(0.12) == pytest.approx(4.5837, abs=1e-4)
    assert rad_per_step(hz(0.37)) == pytest.approx(0.37)


def test_json_round_trip_keeps_every_bit():
    again = Gait.from_json(TROT.to_json())
    assert again == TROT and again.name == "trot"
    assert Gait.from_json(json.dumps(TROT.to_vector())) == TROT


def test_gait_object_without_genes_is_read_by_joint_names():
    data = TROT.to_dict()
    del data["genes"]
    assert Gait.from_dict(data) == TROT
    del data["joints"]["RF-dist"]
    with pytest.raises(GaitError, match="lacks joint 'RF-dist'"):
        Gait.from_dict(data)


def test_broken_json_says_so():
    with pytest.raises(GaitError, match="broken JSON"):
        Gait.from_json("[0.1, 2")


def test_unknown_gait_name_lists_the_known_ones():
    with pytest.raises(GaitError, match="known gaits: boogie, pacing, trot, speed_boat"):
        load_gait("gallop")


def test_gait_names_are_forgiving_about_case_and_separators():
    assert load_gait("Speed Boat") == load_gait("speed_boat") == resolve_gait("speed-boat")


def test_gait_file_errors_name_the_file(tmp_path):
    with pytest.raises(ResultError, match="missing.json: no such gait file"):
        load_gait_file(tmp_path / "missing.json")
    bad = tmp_path / "short.json"
    bad.write_text("[1, 2, 3]")
    with pytest.raises(GaitError, match="short.json: a gait vector has 26 genes, got 3"):
        resolve_gait(str(bad))


def test_evolution_output_with_best_genome_is_a_gait_file(tmp_path):
    path = tmp_path / "run.json"
    path.write_text(json.dumps({"history": [], "best_genome": TROT.to_vector(), "config": {}}))
    assert resolve_gait(str(path)) == TROT


def test_from_parts_builds_the_same_vector():
    again = Gait.from_parts(TROT.frequency, TROT.force, TROT.max_angle, TROT.offset, TROT.phase)
    assert again == TROT
    assert gene_index("RF-dist.phase") == 25


def test_a_negative_force_is_never_a_gait():
    with pytest.raises(GaitError, match=r"gene 1 \(force\) is a motor torque limit in N\*m, >= 0; got -1.0"):
        TROT.with_gene("force", -1.0)


def test_a_negative_frequency_is_refused_with_its_positive_equivalent():
    with pytest.raises(GaitError, match=r"gene 0 \(frequency\) .* >= 0; got -0.12 .*180 - p"):
        TROT.with_gene("frequency", -0.12)


def test_force_zero_and_frequency_zero_are_still_gaits():
    assert TROT.with_gene("force", 0.0).force == 0.0
    assert TROT.with_gene("frequency", 0.0).frequency == 0.0


@pytest.mark.parametrize("gene, value, reason", [
    ("force", 0.0, r"gene 1 \(force\) is 0.0 N\*m: the motors exert no torque"),
    ("frequency", 0.0, r"gene 0 \(frequency\) is 0.0 rad/step: every joint holds one angle"),
])
def test_check_simulatable_refuses_a_gait_that_cannot_move_and_says_why(gene, value, reason):
    with pytest.raises(GaitError, match=reason):
        check_simulatable(TROT.with_gene(gene, value))


def test_check_simulatable_passes_a_paper_gait_through():
    assert check_simulatable(TROT) is TROT


@pytest.mark.parametrize("value", [True, "0.12", None, [1.0], {"a": 1}])
def test_a_gene_that_is_not_a_json_number_is_named(value):
    genes = TROT.to_vector()
    genes[0] = value
    with pytest.raises(GaitError, match=r"gene 0 \(frequency\) is not a number"):
        Gait(genes)


def test_a_number_too_large_for_a_float_is_named():
    genes = TROT.to_vector()
    genes[3] = 10 ** 400
    with pytest.raises(GaitError, match=r"gene 3 \(LH-prox.offset\) is not a number: 1000"):
        Gait(genes)


def test_a_name_that_is_not_text_is_refused():
    with pytest.raises(GaitError, match="a gait's name is text, got list"):
        gait_from_data({**TROT.to_dict(), "name": [1]})


def test_a_joint_that_is_not_an_object_is_named():
    data = TROT.to_dict()
    del data["genes"]
    data["joints"]["LF-dist"] = 5
    with pytest.raises(GaitError, match="joint 'LF-dist' is an object"):
        gait_from_data(data)


@pytest.mark.parametrize("data", [None, "trot", 3, 1.5, True])
def test_json_that_is_neither_a_list_nor_an_object_is_not_a_gait(data):
    with pytest.raises(GaitError, match="a gait is a list of 26 numbers or a gait object"):
        gait_from_data(data)


SAVED_OF_OTHER_KINDS = {
    "checkpoint": ({"format": "quadlib.evolution.checkpoint", "version": 1, "settings": {}, "state": {}},
                   "an evolution checkpoint"),
    "sweep": ({"gait": {}, "forces": [1], "frequencies": [0.1], "x": [[0]], "steps": 400}, "sweep2d"),
    "experiment": ({"experiment": "compare", "runs": [], "settings": {}}, "the experiment 'compare'"),
    "ga baseline": ({"settings": {}, "runs": [], "elapsed_s": 1}, "ga-baseline"),
    "sensitivity": ({"settings": {}, "reference": {}, "runs": []}, "sensitivity"),
    "gait library": ({"_about": "", "gaits": {"trot": {}}}, "a library of gaits"),
    "reproduce table": ({"trot": {"final_position": [0, 0, 0], "fitness": {}, "fell": False}}, "paper_gaits.json"),
}


@pytest.mark.parametrize("data, kind", SAVED_OF_OTHER_KINDS.values(), ids=SAVED_OF_OTHER_KINDS.keys())
def test_a_saved_file_of_another_kind_is_named_not_read_as_a_gait(data, kind):
    with pytest.raises(GaitError, match=f"this is .*{kind}.*, not a gait"):
        gait_from_data(data)


@pytest.mark.parametrize("content, problem", [
    (b"", "the file is empty"),
    (b"\xff\xfe\x00[", "not a text \\(UTF-8\\) gait file"),
    (b"[1, 2", "not valid JSON"),
])
def test_a_gait_file_that_is_not_json_text_is_a_result_error_naming_the_file(tmp_path, content, problem):
    path = tmp_path / "g.json"
    path.write_bytes(content)
    with pytest.raises(ResultError, match=f"g.json: {problem}"):
        load_gait_file(path)


@pytest.mark.parametrize("argument", ["a\0b.json", "x" * 5000, "x" * 5000 + ".json"])
def test_an_impossible_file_name_is_a_clear_error(argument):
    with pytest.raises((GaitError, ResultError)):
        resolve_gait(argument)


def test_every_shipped_evolution_result_loads_as_its_best_gait():
    from quadlib.io import shipped, shipped_names
    names = shipped_names("evolved")
    assert names
    for name in names:
        data = json.loads(shipped("evolved", f"{name}.json").read_text())
        assert gait_from_data(data).to_vector() == data["best_genome"]
