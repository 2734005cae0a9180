"""Self-checks for notebook 04's exercises: one leg in URDF, and the joints' genes found by name.

- ``check_link_urdf(fn)``: ``fn(body, name, mass, length, radius, origin) -> str``, one leg link: its
  ``<contact>``, a mass at the link frame (no inertial ``<origin>``, quirk 3), a capsule at ``origin``.
  Loaded on quadlib's torso by a plain joint, PyBullet must read the reference link's numbers.
- ``check_joint_urdf(fn)``: ``fn(name, parent, child, origin) -> str``, one joint: continuous, about y,
  at ``origin`` in the parent's frame, no limits; PyBullet must read the reference joint's numbers.
- ``check_leg_urdf(fn)``: ``fn(body, leg, link_urdf, joint_urdf) -> str`` (the check passes the reference
  link and joint writers, so the leg is checked on its own), the URDF text of one leg of the paper's body
  (``Morphology`` in ``hip_mode="paper"``): its two links (``{leg}-prox``, ``{leg}-dist``) and two
  joints (``{leg}-hip``, ``{leg}-knee``). The check reads the XML, then loads the leg on quadlib's
  torso in a headless (DIRECT) PyBullet client, silenced, and compares what PyBullet made of it with
  the library's body: masses, capsule lengths and radii, where each collision shape and joint sits,
  joint types, axes and limits, and the ``<contact>`` numbers, for all four legs and a body with other
  numbers (so the numbers must come from ``body``).
- ``check_genes_of_joints(fn)``: ``fn(joint_names) -> list`` of the three gene indices (max_angle,
  offset, phase) driving each joint, found from the joint names PyBullet reports (``RF-hip`` ...),
  for the file's order and for a file that lists the legs in another order.

The library's URDF text is never changed here: the checks read it, they do not write bodies.
``SOLVED_BY`` names the library's own answers, which the notebook's cells never mention.
"""

from __future__ import annotations

import contextlib
import io
import os
import tempfile
import xml.etree.ElementTree as ET

import numpy as np

from quadlib.body.morphology import PAPER_BODY, PAPER_INDEX_OF_URDF_JOINT, URDF_LEG_ORDER, URDF_LINKS
from quadlib.course.selfcheck import check_function, yours_or_reference
from quadlib.gait import GENE_NAMES, JOINT_NAMES, LEGS

SOLVED_BY = ("to_urdf", "PAPER_INDEX_OF_URDF_JOINT", "URDF_LINKS", "reference_link_urdf", "reference_joint_urdf",
             "reference_leg_urdf", "reference_genes_of_joints")

# == one leg in URDF ====================================================================================
LEG = "leg_urdf"
OTHER_BODY = PAPER_BODY.replace(torso_length=0.4, prox_length=0.07, prox_mass=0.25, dist_radius=0.03, dist_mass=0.15)
TOLERANCE = 1e-6  # m, kg: the library writes str() of each computed float; close is right here


def library_urdf_lines(body) -> list[str]:
    return body.to_urdf().splitlines()


def library_leg_urdf(body, leg: str) -> str:
    """The library's URDF text of one leg: its two links and two joints, as the file has them."""
    lines = library_urdf_lines(body)
    start = lines.index(f'  <link name="{leg}-prox">')
    end = next(i for i in range(start, len(lines)) if lines[i] == f'  <joint name="{leg}-knee" type="continuous">')
    return "\n".join(lines[start:end + 6]) + "\n"


def library_torso_urdf(body) -> str:
    """The library's URDF text of the torso link."""
    lines = library_urdf_lines(body)
    return "\n".join(lines[2:lines.index("  </link>") + 1]) + "\n"


def _robot(body, leg_text: str) -> str:
    return f'<?xml version="1.0"?>\n<robot name="one-leg">\n{library_torso_urdf(body)}{leg_text}</robot>\n'


def _structure_problem(text: str, leg: str) -> str | None:
    """What is wrong with the leg's XML before PyBullet sees it (PyBullet's own errors are terse), or None."""
    try:
        root = ET.fromstring(f"<robot>{text}</robot>")
    except ET.ParseError as exc:
        return (f"your text is not well-formed XML ({exc}; line numbers count from your text's first line). "
                "Check that every tag is closed (<mass value=\"0.2\"/> or <link ...> ... </link>) and quoted.")
    links = {link.get("name"): link for link in root.findall("link")}
    joints = {joint.get("name"): joint for joint in root.findall("joint")}
    want_links, want_joints = [f"{leg}-prox", f"{leg}-dist"], [f"{leg}-hip", f"{leg}-knee"]
    if sorted(links) != sorted(want_links) or sorted(joints) != sorted(want_joints):
        return (f"the {leg} leg has two links named {want_links} and two joints named {want_joints}; your text has "
                f"links {sorted(map(str, links))} and joints {sorted(map(str, joints))}.")
    for name, link in links.items():
        for path in ("inertial/mass", "inertial/inertia", "collision/geometry/capsule", "collision/origin"):
            if link.find(path) is None:
                return f"link {name} needs <{path.replace('/', '> <')}> (see the torso's link above)."
    parents = {f"{leg}-hip": ("torso", f"{leg}-prox"), f"{leg}-knee": (f"{leg}-prox", f"{leg}-dist")}
    for name, joint in joints.items():
        for tag in ("parent", "child", "origin", "axis"):
            if joint.find(tag) is None:
                return f"joint {name} needs a <{tag} .../> element."
        got = (joint.find("parent").get("link"), joint.find("child").get("link"))
        if got != parents[name]:
            return (f"joint {name} must join parent {parents[name][0]} to child {parents[name][1]}; yours joins "
                    f"{got[0]} to {got[1]}.")
    return None


def _contact(text: str, leg: str) -> dict:
    root = ET.fromstring(f"<robot>{text}</robot>")
    out = {}
    for link in root.findall("link"):
        friction, scaling = link.find("contact/lateral_friction"), link.find("contact/inertia_scaling")
        out[link.get("name")] = (None if friction is None else float(friction.get("value")),
                                 None if scaling is None else float(scaling.get("value")))
    return out


_JOINT_TYPES = {0: "revolute (continuous)", 1: "prismatic", 2: "spherical", 3: "planar", 4: "fixed"}  # pybullet's


@contextlib.contextmanager
def _direct_client():
    """A headless PyBullet client, its C output silenced, disconnected at the end."""
    from quadlib.worlds._pybullet import p
    from quadlib.worlds._silence import silenced

    with silenced():
        client = p.connect(p.DIRECT)
    try:
        yield p, client
    finally:
        p.disconnect(physicsClientId=client)


@contextlib.contextmanager
def _urdf_in_direct_client(urdf_text: str):
    """A headless client (``_direct_client``) and the path of a temporary file holding ``urdf_text``."""
    fd, path = tempfile.mkstemp(suffix=".urdf", prefix="quadlib-course-")
    with os.fdopen(fd, "w") as handle:
        handle.write(urdf_text)
    try:
        with _direct_client() as (p, client):
            yield p, client, path
    finally:
        os.unlink(path)


def _joint_row(p, client, body, j) -> dict:
    info = p.getJointInfo(body, j, physicsClientId=client)
    shape = p.getCollisionShapeData(body, j, physicsClientId=client)
    return {
        "joint": info[1].decode(), "link": info[12].decode(), "type": _JOINT_TYPES.get(info[2], str(info[2])),
        "limits": (info[8], info[9]), "axis": np.array(info[13]), "parent": info[16],
        "joint origin": np.array(info[14]), "mass": p.getDynamicsInfo(body, j, physicsClientId=client)[0],
        "inertial origin": np.array(p.getDynamicsInfo(body, j, physicsClientId=client)[3]),
        "capsule": np.array(shape[0][3][:2]) if shape else np.zeros(2),
        "collision origin": np.array(shape[0][5]) if shape else np.zeros(3),
        "link position": np.array(p.getLinkState(body, j, computeForwardKinematics=True, physicsClientId=client)[4]),
    }


def loaded_leg(urdf_text: str) -> list[dict]:
    """What PyBullet makes of a URDF file (torso + one leg): per joint, its numbers, in file order."""
    from quadlib.worlds._silence import silenced

    with _urdf_in_direct_client(urdf_text) as (p, client, path):
        with silenced():
            body = p.loadURDF(path, physicsClientId=client)
        return [_joint_row(p, client, body, j) for j in range(p.getNumJoints(body, physicsClientId=client))]


_FIELD_HINTS = {
    "mass": "the link's <inertial><mass value=.../></inertial> (body.prox_mass, body.dist_mass, kg)",
    "capsule": "the <capsule length=... radius=.../> of its <collision> (body.prox_length / prox_radius or "
               "body.dist_length / dist_radius; length is the cylinder part only)",
    "collision origin": "the <origin xyz=.../> inside its <collision>: for the upper leg the capsule's centre, "
                        "(x, y, body.prox_center_z) with (x, y) = body.leg_xy(leg); for the lower leg "
                        "(0, 0, body.dist_center_offset)",
    "joint origin": "the joint's <origin xyz=.../>: the hip at the torso's centre, 0 0 0 (quirk 1); the knee at the "
                    "upper capsule's centre, the same xyz as that capsule's collision origin (quirk 2)",
    "axis": "the joint's <axis xyz=\"0 1 0\"/>: every leg swings fore and aft, about y",
    "type": "the joint's type: continuous (a revolute joint without limits), as the paper's file",
    "limits": "the joint's limits: a continuous joint has none (a <limit> element locks or bounds it)",
    "link position": "where the link's frame lands (its joint's origin, chained from the torso)",
    "inertial origin": "the <inertial> block: a <mass> and an <inertia>, no <origin>, so the mass sits at the "
                       "link frame (quirk 3)",
}


def _compare(mine: list[dict], ref: list[dict], body_label: str, leg: str) -> str | None:
    if len(mine) != len(ref):
        return f"PyBullet found {len(mine)} joints in your {leg} leg, expected {len(ref)}."
    for got, want in zip(mine, ref):
        if (got["joint"], got["link"]) != (want["joint"], want["link"]):
            return (f"in the file's order the joints must be {want['joint']} (child link {want['link']}) first: "
                    f"yours is {got['joint']} (child {got['link']}). Write the hip and its upper leg, then the knee.")
        if got["type"] != want["type"]:
            return (f"{body_label}, leg {leg}, {want['joint']}: PyBullet reads a {got['type']} joint, the library's "
                    f"body has a {want['type']} one. That comes from {_FIELD_HINTS['type']}.")
        for key in ("mass", "inertial origin", "capsule", "collision origin", "joint origin", "axis", "limits",
                    "link position"):
            a, b = np.atleast_1d(np.asarray(got[key], dtype=float)), np.atleast_1d(np.asarray(want[key], dtype=float))
            if a.shape != b.shape or not np.allclose(a, b, atol=TOLERANCE, rtol=0):
                return (f"{body_label}, leg {leg}, {want['joint']} / {want['link']}: PyBullet reads {key} "
                        f"{np.round(a, 6).tolist()}, the library's body has {np.round(b, 6).tolist()}. "
                        f"That number comes from {_FIELD_HINTS[key]}.")
    return None


def _leg_body(fn):
    def body(report):
        for body_numbers, label in ((PAPER_BODY, "the paper's body"), (OTHER_BODY, "a body with other numbers")):
            for leg in URDF_LEG_ORDER:
                text = fn(body_numbers, leg, reference_link_urdf, reference_joint_urdf)
                if text is None:
                    return report.fail("your function returned None: did you forget the `return`?")
                if not isinstance(text, str):
                    return report.fail(f"return the URDF text as one string; you returned a {type(text).__name__}.")
                problem = _structure_problem(text, leg)
                if problem:
                    return report.fail(f"{label}, leg {leg}: {problem}")
                contact = _contact(text, leg)
                wanted = (body_numbers.lateral_friction, body_numbers.inertia_scaling)
                wrong = [name for name, values in contact.items() if values != wanted]
                if wrong:
                    return report.fail(f"link {wrong[0]}: give it the paper's <contact> block, lateral_friction "
                                       f"{wanted[0]} and inertia_scaling {wanted[1]} (body.lateral_friction, "
                                       f"body.inertia_scaling), as the torso has; yours: {contact[wrong[0]]}.")
                try:
                    mine = loaded_leg(_robot(body_numbers, text))
                except Exception as exc:  # pybullet.error: PyBullet's parser refused the file
                    return report.fail(f"{label}, leg {leg}: PyBullet could not load your leg ({exc}). Look at the "
                                       "torso's link above for the elements a link needs.")
                problem = _compare(mine, loaded_leg(_robot(body_numbers, library_leg_urdf(body_numbers, leg))),
                                   label, leg)
                if problem:
                    return report.fail(problem)
        report.expect(True, "all four legs load in PyBullet with the library's masses, capsules, joint origins, "
                            "axes and (no) limits, on the paper's body and on one with other numbers.", "")
        report.expect(True, "the <contact> blocks carry the paper's friction and inertia scaling.", "")
    return body


def settled_height(leg_writer, body=PAPER_BODY, steps: int = 200) -> float:
    """Torso height (m) after a body made of quadlib's torso and ``leg_writer``'s four legs is dropped and settles.

    The paper's drop: torso at (0, 0, 0.5) m, gravity -10 m/s^2, ``steps`` steps of 1/240 s on a plane
    (docs/reference-model.md, "Simulation and control"). For the course's picture only: runs use World3D.
    """
    from quadlib.worlds._silence import silenced

    text = _robot(body, "".join(leg_writer(body, leg) for leg in URDF_LEG_ORDER)).replace("one-leg", "quadruped")
    with _urdf_in_direct_client(text) as (p, client, path):
        with silenced():
            p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client), physicsClientId=client)
            robot = p.loadURDF(path, [0, 0, 0.5], physicsClientId=client)
        p.setGravity(0, 0, -10, physicsClientId=client)
        for _ in range(steps):
            p.stepSimulation(physicsClientId=client)
        return float(p.getBasePositionAndOrientation(robot, physicsClientId=client)[0][2])


def check_leg_urdf(leg_urdf) -> bool:
    """Check the student's ``leg_urdf(body, leg, link_urdf, joint_urdf) -> str``; prints what passes or what to fix."""
    return check_function(LEG, leg_urdf, "leg_urdf(body, leg, link_urdf, joint_urdf)", _leg_body)


def use_leg_urdf(leg_urdf, link_urdf, joint_urdf):
    """The leg writer ``(body, leg) -> str`` the cells below use.

    The student's ``leg_urdf`` once it passes, built from their ``link_urdf`` and ``joint_urdf`` where each
    passes (else the reference part); the library's own text while the leg does not pass.
    """
    chosen = yours_or_reference(LEG, leg_urdf, None, check_leg_urdf)
    if chosen is None:
        return library_leg_urdf
    with contextlib.redirect_stdout(io.StringIO()):
        link = link_urdf if check_link_urdf(link_urdf) else reference_link_urdf
        joint = joint_urdf if check_joint_urdf(joint_urdf) else reference_joint_urdf
    return lambda body, leg: leg_urdf(body, leg, link, joint)


def reference_leg_urdf(body, leg: str, link_urdf, joint_urdf) -> str:
    """One leg from a link writer and a joint writer: upper link, hip, lower link, knee (the file's order)."""
    x, y = body.leg_xy(leg)
    knee = (x, y, body.prox_center_z)  # the upper capsule's centre: its collision origin and the knee (quirk 2)
    return (link_urdf(body, f"{leg}-prox", body.prox_mass, body.prox_length, body.prox_radius, knee)
            + joint_urdf(f"{leg}-hip", "torso", f"{leg}-prox", (0, 0, 0))
            + link_urdf(body, f"{leg}-dist", body.dist_mass, body.dist_length, body.dist_radius,
                        (0, 0, body.dist_center_offset))
            + joint_urdf(f"{leg}-knee", f"{leg}-prox", f"{leg}-dist", knee))


# == one link, one joint =================================================================================
LINK, JOINT = "link_urdf", "joint_urdf"
INERTIA = '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>'  # the paper's placeholders


def _xyz(origin) -> str:
    return " ".join(str(v) for v in origin)


def reference_link_urdf(body, name: str, mass: float, length: float, radius: float, origin) -> str:
    """A leg link: the body's <contact>, ``mass`` kg at the link frame, a capsule (m) centred at ``origin`` (m)."""
    capsule = f'<capsule length="{length}" radius="{radius}"/>'
    return (f'  <link name="{name}">\n    <contact>\n'
            f'      <lateral_friction value="{body.lateral_friction}"/>\n'
            f'      <inertia_scaling value="{body.inertia_scaling}"/>\n    </contact>\n'
            f'    <inertial>\n      <mass value="{mass}"/>\n      {INERTIA}\n    </inertial>\n'
            f'    <collision>\n      <origin xyz="{_xyz(origin)}"/>\n      <geometry>{capsule}</geometry>\n'
            f'    </collision>\n  </link>\n')


def reference_joint_urdf(name: str, parent: str, child: str, origin) -> str:
    """A continuous joint about y from ``parent`` to ``child``, at ``origin`` (m) in the parent's frame."""
    return (f'  <joint name="{name}" type="continuous">\n    <parent link="{parent}"/>\n'
            f'    <child link="{child}"/>\n    <origin xyz="{_xyz(origin)}"/>\n    <axis xyz="0 1 0"/>\n'
            f'  </joint>\n')


def _link_cases():
    """(what, body, name, mass, length, radius, origin): the paper's two links of RF and LH, other numbers."""
    cases = []
    for body, label in ((PAPER_BODY, "the paper's body"), (OTHER_BODY, "a body with other numbers")):
        for leg in ("RF", "LH"):
            x, y = body.leg_xy(leg)
            cases.append((f"{label}, {leg}-prox", body, f"{leg}-prox", body.prox_mass, body.prox_length,
                          body.prox_radius, (x, y, body.prox_center_z)))
            cases.append((f"{label}, {leg}-dist", body, f"{leg}-dist", body.dist_mass, body.dist_length,
                          body.dist_radius, (0.0, 0.0, body.dist_center_offset)))
    return cases


def _fixed_joint(child: str) -> str:
    return (f'  <joint name="hold" type="continuous">\n    <parent link="torso"/>\n    <child link="{child}"/>\n'
            f'    <origin xyz="0 0 0"/>\n    <axis xyz="0 1 0"/>\n  </joint>\n')


def _text_problem(text, what: str) -> str | None:
    if text is None:
        return "your function returned None: did you forget the `return`?"
    if not isinstance(text, str):
        return f"return the URDF text of the {what} as one string; you returned a {type(text).__name__}."
    try:
        ET.fromstring(f"<robot>{text}</robot>")
    except ET.ParseError as exc:
        return (f"your text is not well-formed XML ({exc}). Check that every tag is closed "
                "(<mass value=\"0.2\"/> or <link ...> ... </link>) and every value quoted.")
    return None


def _the_one_element(text, kind, name, shown):
    """(element, None) when ``text`` is exactly one <kind name=NAME> (a link or a joint), else (None, the problem)."""
    problem = _text_problem(text, kind)
    if problem:
        return None, problem
    other = "joint" if kind == "link" else "link"
    root = ET.fromstring(f"<robot>{text}</robot>")
    found = root.findall(kind)
    if [e.get("name") for e in found] != [name] or root.findall(other):
        return None, (f"{kind}_urdf writes one {shown} and nothing else; yours has {kind}s "
                      f"{[e.get('name') for e in found]} and {len(root.findall(other))} {other}s.")
    return found[0], None


def _link_body(fn):
    def body(report):
        for label, body_numbers, name, mass, length, radius, origin in _link_cases():
            text = fn(body_numbers, name, mass, length, radius, origin)
            link, problem = _the_one_element(text, "link", name, f"<link name=\"{name}\">")
            if problem:
                return report.fail(f"{label}: {problem}")
            links = [link]
            for path in ("contact/lateral_friction", "contact/inertia_scaling", "inertial/mass", "inertial/inertia",
                         "collision/geometry/capsule", "collision/origin"):
                if links[0].find(path) is None:
                    return report.fail(f"{label}: link_urdf's link needs <{path.replace('/', '> <')}> "
                                       "(see the torso's link).")
            if links[0].find("inertial/origin") is not None:
                return report.fail(f"{label}: {_FIELD_HINTS['inertial origin']}; yours has an <origin> in it.")
            contact = _contact(text, name)[name]
            wanted = (body_numbers.lateral_friction, body_numbers.inertia_scaling)
            if contact != wanted:
                return report.fail(f"{label}: the <contact> block is the torso's, lateral_friction {wanted[0]:.4g} "
                                   f"and inertia_scaling {wanted[1]:.4g} (body.lateral_friction, "
                                   f"body.inertia_scaling); yours: {contact}.")
            try:
                mine = loaded_leg(_robot(body_numbers, text + _fixed_joint(name)))
            except Exception as exc:  # pybullet.error: PyBullet's parser refused the file
                return report.fail(f"{label}: PyBullet could not load your link ({exc}).")
            ref = loaded_leg(_robot(body_numbers, reference_link_urdf(body_numbers, name, mass, length, radius,
                                                                      origin) + _fixed_joint(name)))
            for key in ("mass", "inertial origin", "capsule", "collision origin"):
                a, b = np.asarray(mine[0][key], dtype=float), np.asarray(ref[0][key], dtype=float)
                if a.shape != b.shape or not np.allclose(a, b, atol=TOLERANCE, rtol=0):
                    return report.fail(f"{label}: PyBullet reads your link's {key} as {_numbers(a)}, it should be "
                                       f"{_numbers(b)}. That comes from {_FIELD_HINTS[key]}.")
        report.expect(True, "PyBullet reads each link's mass (at the link frame), capsule and capsule centre from "
                            "your text, for the paper's links and for a body with other numbers.", "")
        report.expect(True, "every link carries the torso's <contact> block.", "")
    return body


def _numbers(values) -> str:
    return "(" + ", ".join(f"{float(v):.4g}" for v in np.atleast_1d(values)) + ")"


def check_link_urdf(link_urdf) -> bool:
    """Check the student's ``link_urdf(body, name, mass, length, radius, origin) -> str``."""
    return check_function(LINK, link_urdf, "link_urdf(body, name, mass, length, radius, origin)", _link_body)


def use_link_urdf(link_urdf):
    """The link writer the cells below use: the student's once it passes, else the reference."""
    return yours_or_reference(LINK, link_urdf, reference_link_urdf, check_link_urdf)


def _joint_cases():
    """(what, name, parent, child, origin): a hip and a knee of the paper's body, and a knee elsewhere."""
    x, y = PAPER_BODY.leg_xy("RF")
    return [("RF-hip", "RF-hip", "torso", "RF-prox", (0, 0, 0)),
            ("RF-knee", "RF-knee", "RF-prox", "RF-dist", (x, y, PAPER_BODY.prox_center_z)),
            ("a knee at (0.2, 0.1, -0.3)", "LH-knee", "LH-prox", "LH-dist", (0.2, 0.1, -0.3))]


def _joint_robot(name, parent, child, origin, joint_text) -> str:
    """Torso, the parent link (held at the torso if it is not the torso), the joint, the child link."""
    parts = ""
    if parent != "torso":
        parts += reference_link_urdf(PAPER_BODY, parent, 0.2, 0.05, 0.02, (0, 0, -0.1)) + _fixed_joint(parent)
    parts += joint_text + reference_link_urdf(PAPER_BODY, child, 0.2, 0.02, 0.02, (0, 0, -0.08))
    return _robot(PAPER_BODY, parts)


def _joint_body(fn):
    def body(report):
        for label, name, parent, child, origin in _joint_cases():
            text = fn(name, parent, child, origin)
            joint, problem = _the_one_element(text, "joint", name, f"<joint name=\"{name}\" ...>")
            if problem:
                return report.fail(f"{label}: {problem}")
            joints = [joint]
            for tag in ("parent", "child", "origin", "axis"):
                if joints[0].find(tag) is None:
                    return report.fail(f"{label}: joint_urdf's joint needs a <{tag} .../> element.")
            got = (joints[0].find("parent").get("link"), joints[0].find("child").get("link"))
            if got != (parent, child):
                return report.fail(f"{label}: the joint joins parent {parent} to child {child}; yours joins "
                                   f"{got[0]} to {got[1]}.")
            try:
                mine = loaded_leg(_joint_robot(name, parent, child, origin, text))[-1]
            except Exception as exc:  # pybullet.error
                return report.fail(f"{label}: PyBullet could not load your joint ({exc}).")
            ref = loaded_leg(_joint_robot(name, parent, child, origin,
                                          reference_joint_urdf(name, parent, child, origin)))[-1]
            if mine["type"] != ref["type"]:
                return report.fail(f"{label}: PyBullet reads a {mine['type']} joint; it should be {ref['type']}. "
                                   f"That comes from {_FIELD_HINTS['type']}.")
            for key in ("joint origin", "axis", "limits"):
                a, b = np.asarray(mine[key], dtype=float), np.asarray(ref[key], dtype=float)
                if not np.allclose(a, b, atol=TOLERANCE, rtol=0):
                    return report.fail(f"{label}: PyBullet reads your joint's {key} as {_numbers(a)}, it should be "
                                       f"{_numbers(b)}. That comes from {_FIELD_HINTS[key]}.")
        report.expect(True, "PyBullet reads a continuous joint about y, without limits, at the origin given, "
                            "joining the parent and child given, for a hip, a knee and a joint elsewhere.", "")
    return body


def check_joint_urdf(joint_urdf) -> bool:
    """Check the student's ``joint_urdf(name, parent, child, origin) -> str``."""
    return check_function(JOINT, joint_urdf, "joint_urdf(name, parent, child, origin)", _joint_body)


def use_joint_urdf(joint_urdf):
    """The joint writer the cells below use: the student's once it passes, else the reference."""
    return yours_or_reference(JOINT, joint_urdf, reference_joint_urdf, check_joint_urdf)


# == the joints' genes, by name =========================================================================
GENES = "genes_of_joints"
FILE_JOINTS = tuple(f"{leg}-{'hip' if segment == 'prox' else 'knee'}"
                    for leg, segment in (link.split("-") for link in URDF_LINKS))
OTHER_ORDER = tuple(f"{leg}-{part}" for leg in ("LH", "RH", "LF", "RF") for part in ("knee", "hip"))


def reference_genes_of_joints(joint_names) -> list[list[int]]:
    """For each joint name (``RF-hip`` ...), the gene indices [max_angle, offset, phase] that drive it."""
    genes = []
    for name in joint_names:
        leg, part = str(name).split("-")
        k = JOINT_NAMES.index(f"{leg}-{'prox' if part == 'hip' else 'dist'}")
        genes.append([2 + 3 * k, 3 + 3 * k, 4 + 3 * k])
    return genes


def _genes_mistakes():
    by_position = [[2 + 3 * j, 3 + 3 * j, 4 + 3 * j] for j in range(8)]
    return [
        ("you gave joint j the genes of paper joint j: the file's order is not the genes' order. Find each "
         "joint's paper index by its name: RF-hip is the RF leg's upper segment, JOINT_NAMES.index('RF-prox').",
         lambda names: by_position[:len(names)]),
        ("the triplets start after the first two genes (frequency and force): paper joint k's are genes "
         "2 + 3k, 3 + 3k, 4 + 3k.", lambda names: [[g - 2 for g in t] for t in reference_genes_of_joints(names)]),
        ("hip and knee are the other way round: the hip moves the upper segment (prox), the knee the lower one "
         "(dist).", lambda names: reference_genes_of_joints(
             [n.replace("hip", "x").replace("knee", "hip").replace("x", "knee") for n in names])),
        ("your answer is right for the file's order but not for the other: find each joint from its name, do not "
         "write the file's order into your function.", lambda names: reference_genes_of_joints(FILE_JOINTS)),
    ]


def _as_triplets(result, n: int):
    try:
        values = np.asarray(result, dtype=float)
    except (TypeError, ValueError):
        return None
    if values.shape != (n, 3) or not np.all(np.mod(values, 1) == 0):
        return None
    return values.astype(int).tolist()


def _genes_body(fn):
    def body(report):
        for names, label in ((FILE_JOINTS, "the paper's file"), (OTHER_ORDER, "a file with the legs in another order")):
            result = fn(list(names))
            got = _as_triplets(result, len(names))
            if got is None:
                return report.fail(f"for {label} ({len(names)} joint names) return a list of {len(names)} triplets "
                                   f"of gene indices, one [max_angle, offset, phase] per joint; you returned "
                                   f"{result!r}.")
            if got == reference_genes_of_joints(names):
                continue
            for message, mistaken in _genes_mistakes():
                if got == mistaken(list(names)):
                    return report.fail(message)
            j = next(j for j in range(len(names)) if got[j] != reference_genes_of_joints(names)[j])
            want = reference_genes_of_joints(names)[j]
            return report.fail(f"{label}: joint {j} ({names[j]}) is driven by genes {want} "
                               f"({', '.join(GENE_NAMES[g] for g in want)}); you gave {got[j]}.")
        k0 = PAPER_INDEX_OF_URDF_JOINT[0]
        report.expect(True, f"every joint of the paper's file gets its triplet (joint 0, {FILE_JOINTS[0]}, is paper "
                            f"joint {k0}: genes {reference_genes_of_joints(FILE_JOINTS)[0]}), the same as the "
                            "library's mapping.", "")
        report.expect(True, "it finds the joints by name: a file with the legs in another order maps right too.", "")
    return body


def check_genes_of_joints(genes_of_joints) -> bool:
    """Check the student's ``genes_of_joints(joint_names)``; prints what passes or what to fix."""
    return check_function(GENES, genes_of_joints, "genes_of_joints(joint_names)", _genes_body)


def use_genes_of_joints(genes_of_joints):
    """The mapping the cells below use: the student's once it passes, else the reference."""
    return yours_or_reference(GENES, genes_of_joints, reference_genes_of_joints, check_genes_of_joints)


assert sorted(FILE_JOINTS) == sorted(OTHER_ORDER) and {n.split("-")[0] for n in FILE_JOINTS} == set(LEGS)
