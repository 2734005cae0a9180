"""Self-check for notebook 04's exercise: which genes drive a URDF joint.

The student writes ``urdf_joint_genes(j)``: for the URDF joint index ``j`` (0..7, the
file's order FR-prox, FR-dist, FL-prox, FL-dist, HR-prox, HR-dist, HL-prox, HL-dist)
it returns the three gene indices (max_angle, offset, phase) of the triplet that
drives it. The check compares with ``PAPER_INDEX_OF_URDF_JOINT`` and names the
usual mistakes by trying each one.
"""

from __future__ import annotations

import numpy as np

from quadlib.gait import GENE_NAMES
from quadlib.body.morphology import PAPER_INDEX_OF_URDF_JOINT, URDF_LINKS
from quadlib.course.selfcheck import check_function

TITLE = "urdf_joint_genes"


def expected(j: int) -> list[int]:
    k = PAPER_INDEX_OF_URDF_JOINT[j]
    return [2 + 3 * k, 3 + 3 * k, 4 + 3 * k]


def _mistakes():
    mapping = PAPER_INDEX_OF_URDF_JOINT
    return [
        ("you used the URDF index as if it were the paper's joint index: the URDF lists FR (= RF) first, the "
         "paper LH first. Look the paper's joint up first: k = PAPER_INDEX_OF_URDF_JOINT[j].",
         lambda j: [2 + 3 * j, 3 + 3 * j, 4 + 3 * j]),
        ("the first two genes are frequency and force: joint k's triplet starts at gene 2 + 3 * k, not 3 * k.",
         lambda j: [3 * mapping[j], 3 * mapping[j] + 1, 3 * mapping[j] + 2]),
        ("two things: look the paper's joint up (k = PAPER_INDEX_OF_URDF_JOINT[j]), and skip the first two genes "
         "(frequency and force): the triplet is genes 2 + 3k, 3 + 3k, 4 + 3k.",
         lambda j: [3 * j, 3 * j + 1, 3 * j + 2]),
        ("the triplet is in the order max_angle, offset, phase: give the indices in that order.",
         lambda j: sorted(expected(j), reverse=True)),
    ]


def _as_indices(result):
    try:
        values = np.asarray(result, dtype=float)
    except (TypeError, ValueError):
        return None
    if values.shape != (3,) or not np.all(np.mod(values, 1) == 0):
        return None
    return [int(v) for v in values]


def _body(fn):
    def body(report):
        got = {j: fn(j) for j in range(8)}
        indices = {j: _as_indices(v) for j, v in got.items()}
        bad = [j for j, v in indices.items() if v is None]
        if bad:
            j = bad[0]
            return report.fail(f"for j = {j} your function returned {got[j]!r}: it should return three whole "
                               "numbers, the gene indices of max_angle, offset and phase.")
        report.expect(True, "it returns three gene indices for every URDF joint.", "")
        if all(indices[j] == expected(j) for j in range(8)):
            report.expect(True, "every URDF joint gets the genes of the paper's joint that drives it "
                                f"(j0 = {URDF_LINKS[0]} -> genes {expected(0)}: "
                                f"{', '.join(GENE_NAMES[g] for g in expected(0))}).", "")
            return
        for message, mistaken in _mistakes():
            if all(indices[j] == mistaken(j) for j in range(8)):
                return report.fail(message)
        j = next(j for j in range(8) if indices[j] != expected(j))
        report.fail(f"URDF joint {j} ({URDF_LINKS[j]}): expected genes {expected(j)} "
                    f"({', '.join(GENE_NAMES[g] for g in expected(j))}), got {indices[j]}.")
    return body


def check_urdf_joint_genes(urdf_joint_genes) -> bool:
    """Check the student's ``urdf_joint_genes``; prints what passes or what to fix, returns True if all pass."""
    return check_function(TITLE, urdf_joint_genes, "urdf_joint_genes(j)", _body)
