"""Notebook 04's self-checks: one leg in URDF and the joints' genes by name; right answers pass,
the usual mistakes are named, fallbacks pick the reference."""

import re
from pathlib import Path

import nbformat
import numpy as np
import pytest

from quadlib.body.morphology import PAPER_BODY, PAPER_INDEX_OF_URDF_JOINT
from quadlib.course.selfcheck import nb04

NOTEBOOK = Path(__file__).resolve().parent.parent / "notebooks" / "04-quadruped-3d.ipynb"


def problems(capsys) -> list[str]:
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def edited(old, new, count=-1):
    """The library's leg text with one edit: a typical mistake."""
    return lambda body, leg, *writers: nb04.library_leg_urdf(body, leg).replace(old, new, count)


def rounded(body, leg, *writers):
    """A leg whose numbers are rounded (-0.105, not -0.10500000000000001): close enough for the check."""
    return re.sub(r"-?\d+\.\d{6,}", lambda m: f"{float(m.group()):.3f}", nb04.library_leg_urdf(body, leg))


# -- one leg in URDF -------------------------------------------------------------------------------------
def test_the_librarys_own_leg_passes():
    assert nb04.check_leg_urdf(lambda body, leg, *writers: nb04.library_leg_urdf(body, leg)) is True


def test_a_leg_with_rounded_numbers_and_no_visual_passes():
    def no_visual(body, leg, *writers):
        return re.sub(r"    <visual>.*?</visual>\n", "", rounded(body, leg), flags=re.S)

    assert '-0.105"' in rounded(PAPER_BODY, "RF") and nb04.check_leg_urdf(no_visual) is True


@pytest.mark.parametrize("mistake, said", [
    (edited('<axis xyz="0 1 0"/>', '<axis xyz="1 0 0"/>'), "axis"),
    (edited('<mass value="0.2"/>', '<mass value="2.0"/>'), "mass"),
    (edited('type="continuous"', 'type="fixed"'), "fixed joint"),
    (edited('<origin xyz="0.0 0.0 0.0"/>', '<origin xyz="0.13 -0.08 0.0"/>'), "joint origin"),
    (edited('<capsule length="0.05"', '<capsule length="0.09"'), "capsule"),
])
def test_a_wrong_number_or_type_is_named_with_where_it_comes_from(capsys, mistake, said):
    assert nb04.check_leg_urdf(mistake) is False
    first = problems(capsys)[0]
    assert said in first and "comes from" in first


def test_numbers_typed_in_for_the_paper_body_fail_on_a_body_with_other_numbers(capsys):
    assert nb04.check_leg_urdf(lambda body, leg, *writers: nb04.library_leg_urdf(PAPER_BODY, leg)) is False
    assert problems(capsys)[0].startswith("a body with other numbers")


def test_a_limit_on_a_joint_is_named(capsys):
    limit = '\n    <limit lower="-1" upper="1" effort="5" velocity="1"/>'
    limited = edited('type="continuous">', 'type="revolute">' + limit)
    assert nb04.check_leg_urdf(limited) is False
    assert "limits" in problems(capsys)[0]


def test_broken_xml_is_named_as_such(capsys):
    assert nb04.check_leg_urdf(edited("</link>", "</lnk>", 1)) is False
    assert "not well-formed XML" in problems(capsys)[0]


def test_wrong_names_are_listed(capsys):
    assert nb04.check_leg_urdf(edited("-hip", "-shoulder")) is False
    assert "two joints named" in problems(capsys)[0]


def test_a_joint_with_the_wrong_parent_is_named(capsys):
    assert nb04.check_leg_urdf(edited('<parent link="torso"/>', '<parent link="RF-dist"/>')) is False
    assert "must join parent torso" in problems(capsys)[0]


def test_a_missing_contact_block_is_named(capsys):
    def no_contact(body, leg, *writers):
        return re.sub(r"    <contact>.*?</contact>\n", "", nb04.library_leg_urdf(body, leg), flags=re.S)

    assert nb04.check_leg_urdf(no_contact) is False
    assert "<contact> block" in problems(capsys)[0]


def test_a_missing_inertia_element_is_named_before_pybullet_sees_it(capsys):
    no_inertia = edited('      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>\n', "")
    assert nb04.check_leg_urdf(no_inertia) is False
    assert "inertial> <inertia" in problems(capsys)[0]


def test_returning_nothing_asks_for_the_return(capsys):
    assert nb04.check_leg_urdf(lambda body, leg, *writers: None) is False
    assert "return" in problems(capsys)[0]


def test_the_librarys_leg_text_is_the_files_own():
    text = nb04.library_leg_urdf(PAPER_BODY, "LH")
    assert text in PAPER_BODY.to_urdf() and text.count("<link ") == 2 and text.count("<joint ") == 2


def test_what_pybullet_reads_from_the_library_leg_is_the_bodys_numbers():
    hip, knee = nb04.loaded_leg(nb04._robot(PAPER_BODY, nb04.library_leg_urdf(PAPER_BODY, "RF")))
    assert (hip["joint"], hip["mass"], knee["capsule"].tolist()) == ("RF-hip", 0.2, [0.02, 0.02])
    assert hip["collision origin"].tolist() == [0.13, -0.08, PAPER_BODY.prox_center_z]


def test_the_reference_leg_built_from_the_reference_link_and_joint_passes():
    assert nb04.check_leg_urdf(nb04.reference_leg_urdf) is True


def test_a_leg_with_its_hip_at_the_corner_fails_though_its_parts_are_right(capsys):
    def hip_at_corner(body, leg, link_urdf, joint_urdf):
        text = nb04.reference_leg_urdf(body, leg, link_urdf, joint_urdf)
        x, y = body.leg_xy(leg)
        return text.replace('<origin xyz="0 0 0"/>', f'<origin xyz="{x} {y} 0"/>', 1)

    assert nb04.check_leg_urdf(hip_at_corner) is False
    assert "joint origin" in problems(capsys)[0]


# -- one link, one joint ---------------------------------------------------------------------------------
def link_edited(old, new):
    return lambda *args: nb04.reference_link_urdf(*args).replace(old, new)


def test_the_reference_link_passes():
    assert nb04.check_link_urdf(nb04.reference_link_urdf) is True


def test_a_link_with_its_mass_at_the_capsule_centre_fails_as_quirk_3(capsys):
    def centred(body, name, mass, length, radius, origin):
        xyz = " ".join(str(v) for v in origin)
        return nb04.reference_link_urdf(body, name, mass, length, radius, origin).replace(
            "<inertial>\n", f'<inertial>\n      <origin xyz="{xyz}"/>\n')

    assert nb04.check_link_urdf(centred) is False
    assert "quirk 3" in problems(capsys)[0]


@pytest.mark.parametrize("wrong, said", [
    (lambda body, name, mass, length, radius, origin: nb04.reference_link_urdf(body, name, mass, radius, length,
                                                                               origin), "capsule"),
    (lambda body, name, mass, length, radius, origin: nb04.reference_link_urdf(body, name, 0.2, length, radius,
                                                                               origin), "mass"),
    (lambda body, name, mass, length, radius, origin: nb04.reference_link_urdf(body, name, mass, length, radius,
                                                                               (0, 0, 0)), "collision origin"),
])
def test_a_link_taking_a_number_from_the_wrong_place_is_named(capsys, wrong, said):
    assert nb04.check_link_urdf(wrong) is False
    assert said in problems(capsys)[0]


def test_a_link_without_the_contact_block_fails(capsys):
    def no_contact(*args):
        return re.sub(r"    <contact>.*?</contact>\n", "", nb04.reference_link_urdf(*args), flags=re.S)
    assert nb04.check_link_urdf(no_contact) is False
    assert "contact" in problems(capsys)[0]


def test_the_reference_joint_passes():
    assert nb04.check_joint_urdf(nb04.reference_joint_urdf) is True


@pytest.mark.parametrize("wrong, said", [
    (lambda *args: nb04.reference_joint_urdf(*args).replace('"0 1 0"', '"1 0 0"'), "axis"),
    (lambda *args: nb04.reference_joint_urdf(*args).replace("continuous", "fixed"), "fixed"),
    (lambda name, parent, child, origin: nb04.reference_joint_urdf(name, parent, child, (0, 0, 0)), "joint origin"),
    (lambda name, parent, child, origin: nb04.reference_joint_urdf(name, child, parent, origin), "joins parent"),
])
def test_a_wrong_joint_is_named(capsys, wrong, said):
    assert nb04.check_joint_urdf(wrong) is False
    assert said in problems(capsys)[0]


def test_a_passing_leg_is_built_from_the_students_passing_parts():
    calls = []

    def link(*args):
        calls.append("link")
        return nb04.reference_link_urdf(*args)

    writer = nb04.use_leg_urdf(nb04.reference_leg_urdf, link, lambda *args: None)
    calls.clear()
    assert writer(PAPER_BODY, "RF") == nb04.reference_leg_urdf(PAPER_BODY, "RF", nb04.reference_link_urdf,
                                                               nb04.reference_joint_urdf)
    assert calls == ["link", "link"]


# -- the joints' genes by name ------------------------------------------------------------------------------
def test_the_reference_mapping_is_the_librarys_for_the_files_order():
    genes = nb04.reference_genes_of_joints(nb04.FILE_JOINTS)
    assert [(g[0] - 2) // 3 for g in genes] == list(PAPER_INDEX_OF_URDF_JOINT)


def test_the_reference_mapping_passes_its_check():
    assert nb04.check_genes_of_joints(nb04.reference_genes_of_joints) is True


@pytest.mark.parametrize("k", range(4))
def test_each_listed_mapping_mistake_is_named(capsys, k):
    message, mistaken = nb04._genes_mistakes()[k]
    assert nb04.check_genes_of_joints(mistaken) is False
    assert problems(capsys)[0] == message


def test_the_librarys_fixed_table_fails_for_another_file_order(capsys):
    def fixed(names):
        return [[2 + 3 * k, 3 + 3 * k, 4 + 3 * k] for k in PAPER_INDEX_OF_URDF_JOINT]

    assert nb04.check_genes_of_joints(fixed) is False
    assert "find each joint from its name" in problems(capsys)[0]


def test_a_mapping_that_returns_the_wrong_shape_is_told_what_to_return(capsys):
    assert nb04.check_genes_of_joints(lambda names: [2 + 3 * j for j in range(len(names))]) is False
    assert "list of 8 triplets" in problems(capsys)[0]


def test_the_other_file_order_is_a_real_reordering():
    assert nb04.OTHER_ORDER != nb04.FILE_JOINTS and sorted(nb04.OTHER_ORDER) == sorted(nb04.FILE_JOINTS)


# -- fallbacks and the notebook ------------------------------------------------------------------------------
@pytest.mark.parametrize("use, reference", [
    (lambda fn: nb04.use_leg_urdf(fn, nb04.reference_link_urdf, nb04.reference_joint_urdf), nb04.library_leg_urdf),
    (nb04.use_link_urdf, nb04.reference_link_urdf), (nb04.use_joint_urdf, nb04.reference_joint_urdf),
    (nb04.use_genes_of_joints, nb04.reference_genes_of_joints)])
def test_an_unfinished_stub_falls_back_to_the_reference_and_says_so(capsys, use, reference):
    def stub(*args):
        ...

    assert use(stub) is reference
    assert "use the reference implementation" in capsys.readouterr().out


def test_a_passing_mapping_is_the_one_the_notebook_goes_on_with():
    def mine(names):
        return nb04.reference_genes_of_joints(names)

    assert nb04.use_genes_of_joints(mine) is mine


def test_the_notebook_never_names_what_solves_its_exercises():
    cells = nbformat.read(NOTEBOOK, as_version=4).cells
    named = {(i, name) for i, cell in enumerate(cells) for name in nb04.SOLVED_BY
             if re.search(rf"\b{name}\b", cell.source)}
    assert not named, f"cells name what the exercises solve: {sorted(named)}"


def test_the_other_body_differs_where_a_leg_takes_its_numbers():
    other = nb04.OTHER_BODY
    assert other.leg_xy("RF") != PAPER_BODY.leg_xy("RF") and other.prox_mass != PAPER_BODY.prox_mass
    assert np.isfinite(other.prox_center_z)


def test_the_librarys_legs_settle_at_the_height_of_the_3d_worlds_body():
    from quadlib.worlds._pybullet import p
    from quadlib.worlds.world3d import World3D

    with World3D(PAPER_BODY) as world:
        z = p.getBasePositionAndOrientation(world.body, physicsClientId=world.client)[0][2]
    assert nb04.settled_height(nb04.library_leg_urdf) == z
