"""The gait model: layout, names, units, validation, serialisation."""

import json
import math

import numpy as np
import pytest

from quadlib.gait import (GENE_NAMES, JOINT_NAMES, N_GENES, Gait, GaitError, gene_index, hz, load_gait,
                          load_gait_file, rad_per_step, resolve_gait)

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
    with pytest.raises(GaitError, match="no such gait file"):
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
