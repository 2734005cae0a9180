"""The body: the paper's dimensions, its quirks, and the shipped URDF."""

from importlib import resources
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from quadlib.gait import GaitError
from quadlib.body.morphology import CONVENTIONAL_BODY, PAPER_BODY, PAPER_INDEX_OF_URDF_JOINT, URDF_LINKS, Morphology


def test_shipped_urdf_equals_what_the_code_generates():
    shipped = resources.files("quadlib.data").joinpath("quadruped.urdf").read_text()
    assert shipped == PAPER_BODY.to_urdf(), "regenerate data/quadruped.urdf from Morphology().to_urdf()"


def test_paper_body_has_the_paper_masses():
    assert PAPER_BODY.total_mass == pytest.approx(1.9)


def test_urdf_link_order_is_the_originals_fr_fl_hr_hl():
    links = [link.get("name") for link in ET.fromstring(PAPER_BODY.to_urdf()).findall("link")]
    assert links == ["torso"] + list(URDF_LINKS)
    assert URDF_LINKS[0] == "RF-prox" and URDF_LINKS[-1] == "LH-dist"


def test_joint_mapping_is_the_reference_models():
    assert PAPER_INDEX_OF_URDF_JOINT == (6, 7, 2, 3, 4, 5, 0, 1)


def _joint_origins(body):
    root = ET.fromstring(body.to_urdf())
    return {j.get("name"): np.array(j.find("origin").get("xyz").split(), float) for j in root.findall("joint")}


def test_paper_hips_sit_at_the_torso_centre():
    origins = _joint_origins(PAPER_BODY)
    for leg in ("LH", "LF", "RH", "RF"):
        assert np.array_equal(origins[f"{leg}-hip"], np.zeros(3))


def test_paper_knee_sits_at_the_proximal_capsule_centre():
    origins = _joint_origins(PAPER_BODY)
    np.testing.assert_allclose(origins["RF-knee"], [0.13, -0.08, -0.105])
    np.testing.assert_allclose(origins["LH-knee"], [-0.13, 0.08, -0.105])


def test_paper_links_have_no_inertial_origin_so_masses_sit_at_joint_frames():
    links = ET.fromstring(PAPER_BODY.to_urdf()).findall("link")
    assert len(links) == 9 and all(link.find("inertial/origin") is None for link in links)
    np.testing.assert_allclose(PAPER_BODY.mass_points("RF")[0], [0, 0, 0])
    np.testing.assert_allclose(PAPER_BODY.mass_points("RF")[1], [0.13, -0.08, -0.105])


def test_paper_distal_capsule_hangs_0_08_below_the_knee():
    root = ET.fromstring(PAPER_BODY.to_urdf())
    dist = next(link for link in root.findall("link") if link.get("name") == "LF-dist")
    assert dist.find("collision/origin").get("xyz") == "0.0 0.0 -0.08"


def test_conventional_hips_sit_at_the_leg_tops_with_masses_at_segment_centres():
    origins = _joint_origins(CONVENTIONAL_BODY)
    np.testing.assert_allclose(origins["LF-hip"], [0.13, 0.08, -0.06])
    prox, dist = CONVENTIONAL_BODY.segment_centers("LF")
    np.testing.assert_allclose(CONVENTIONAL_BODY.mass_points("LF")[0], prox)
    assert CONVENTIONAL_BODY.foot_depth == pytest.approx(0.22)
    assert PAPER_BODY.foot_depth == pytest.approx(0.215)


def test_all_joints_are_continuous_about_y():
    root = ET.fromstring(PAPER_BODY.to_urdf())
    joints = root.findall("joint")
    assert len(joints) == 8
    assert {j.get("type") for j in joints} == {"continuous"}
    assert {j.find("axis").get("xyz") for j in joints} == {"0 1 0"}


def test_urdf_numbers_are_written_as_the_original_wrote_them():
    """str() of the computed float: the last digit of -0.10500000000000001 changes every trajectory."""
    root = ET.fromstring(PAPER_BODY.to_urdf())
    prox = next(link for link in root.findall("link") if link.get("name") == "LH-prox")
    assert prox.find("collision/origin").get("xyz") == "-0.13 0.08 -0.10500000000000001"


def test_contact_block_keeps_the_originals_friction_and_inertia_scaling():
    links = ET.fromstring(PAPER_BODY.to_urdf()).findall("link")
    assert len(links) == 9  # the torso and 8 leg segments
    for link in links:
        assert link.find("contact/lateral_friction").get("value") == "1.0"
        assert link.find("contact/inertia_scaling").get("value") == "3.0"


def test_bad_morphology_names_the_field():
    with pytest.raises(GaitError, match="hip_mode"):
        Morphology(hip_mode="sideways")
    with pytest.raises(GaitError, match="prox_mass must be a positive number"):
        Morphology(prox_mass=-0.2)
