"""Notebook 04's self-check: passes a right urdf_joint_genes, names the usual mistakes, never raises."""

from quadlib.body.morphology import PAPER_INDEX_OF_URDF_JOINT
from quadlib.course.selfcheck import nb04


def right(j):
    k = PAPER_INDEX_OF_URDF_JOINT[j]
    return [2 + 3 * k, 3 + 3 * k, 4 + 3 * k]


def problems(capsys) -> list[str]:
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def test_a_right_function_passes(capsys):
    assert nb04.check_urdf_joint_genes(right) is True
    assert "all 2 checks passed" in capsys.readouterr().out


def test_a_numpy_answer_passes():
    import numpy as np
    assert nb04.check_urdf_joint_genes(lambda j: np.array(right(j))) is True


def test_forgetting_the_mapping_is_named(capsys):
    assert nb04.check_urdf_joint_genes(lambda j: [2 + 3 * j, 3 + 3 * j, 4 + 3 * j]) is False
    assert problems(capsys)[0].startswith("you used the URDF index as if it were the paper's joint index")


def test_forgetting_frequency_and_force_is_named(capsys):
    nb04.check_urdf_joint_genes(lambda j: [g - 2 for g in right(j)])
    assert problems(capsys)[0].startswith("the first two genes are frequency and force")


def test_returning_the_joint_index_alone_asks_for_three_genes(capsys):
    nb04.check_urdf_joint_genes(lambda j: PAPER_INDEX_OF_URDF_JOINT[j])
    assert "three whole numbers" in problems(capsys)[0]


def test_a_crash_becomes_a_message(capsys):
    def crashing(j):
        raise IndexError("list index out of range")

    assert nb04.check_urdf_joint_genes(crashing) is False
    assert problems(capsys) == ["your code raised IndexError: list index out of range"]


def test_the_stub_is_told_to_write_code(capsys):
    def stub(j):
        raise NotImplementedError

    nb04.check_urdf_joint_genes(stub)
    assert "replace the stub" in problems(capsys)[0]


def test_passing_a_value_instead_of_a_function_is_explained(capsys):
    assert nb04.check_urdf_joint_genes([20, 21, 22]) is False
    assert "pass the function itself" in problems(capsys)[0]
