#!/usr/bin/env python3
"""Reference values for tests/dynamics_reference.rs, computed by Pinocchio, independently of
kinestat.

- PUMA 560: Corke's Robotics Toolbox model (mdl_puma560: standard DH, link masses, centres of
  mass and inertia tensors in the DH link frames; motor inertia and friction left out), built
  joint by joint in Pinocchio.
- Panda: example-robot-data's panda_description/urdf/panda.urdf (Franka's kinematics with
  identified inertial parameters), loaded by Pinocchio's URDF reader; the hand and fingers'
  inertials are removed and the finger joints locked, so the arm is links 1-7.
- UR5: example-robot-data's ur_description/urdf/ur5_robot.urdf (ROS-Industrial), loaded by
  Pinocchio's URDF reader. Its link frames are not the DH frames of kinestat's catalogue; the
  script finds the constant pose of each URDF link frame in its DH frame (checked constant
  over random configurations) and prints it, with the URDF's inertials, for the catalogue.

For each arm and a few configurations it writes, with gravity (0, 0, -9.81) m/s^2:
rnea(q, v, a), the gravity torques, crba M(q), and aba(q, v, tau) for a second torque.

Run from the repository root, in a virtual environment with the PyPI packages
`pin==4.1.0 example-robot-data==6.0.0 numpy`:

    python3 tests/data/scripts/dynamics_reference.py
"""
import json
import math
import os
import tempfile
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import sysconfig

# example-robot-data's wheel installs its robots under the cmeel prefix.
MODELS = os.path.join(sysconfig.get_paths()["purelib"], "cmeel.prefix/share/example-robot-data/robots")

PI = math.pi
GRAVITY = np.array([0.0, 0.0, -9.81])

# Corke, Robotics Toolbox for MATLAB, mdl_puma560.m: (d, a, alpha), mass, r (centre of mass in
# the link frame), I = (Ixx, Iyy, Izz, Ixy, Iyz, Ixz) about the centre of mass.
PUMA560 = [
    ((0.0, 0.0, PI / 2), 0.0, (0.0, 0.0, 0.0), (0.0, 0.35, 0.0, 0.0, 0.0, 0.0)),
    ((0.0, 0.4318, 0.0), 17.4, (-0.3638, 0.006, 0.2275), (0.13, 0.524, 0.539, 0.0, 0.0, 0.0)),
    ((0.15005, 0.0203, -PI / 2), 4.8, (-0.0203, -0.0141, 0.070), (0.066, 0.086, 0.0125, 0.0, 0.0, 0.0)),
    ((0.4318, 0.0, PI / 2), 0.82, (0.0, 0.019, 0.0), (1.8e-3, 1.3e-3, 1.8e-3, 0.0, 0.0, 0.0)),
    ((0.0, 0.0, -PI / 2), 0.34, (0.0, 0.0, 0.0), (0.3e-3, 0.4e-3, 0.3e-3, 0.0, 0.0, 0.0)),
    ((0.0, 0.0, 0.0), 0.09, (0.0, 0.0, 0.032), (0.15e-3, 0.15e-3, 0.04e-3, 0.0, 0.0, 0.0)),
]
# kinestat's catalogue UR5 (standard DH, ur_description's values): (d, a, alpha).
UR5_DH = [
    (0.089159, 0.0, PI / 2),
    (0.0, -0.425, 0.0),
    (0.0, -0.39225, 0.0),
    (0.10915, 0.0, PI / 2),
    (0.09465, 0.0, -PI / 2),
    (0.0823, 0.0, 0.0),
]


def dh(theta, d, a, alpha):
    """Standard DH: Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)."""
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    rot = np.array([[ct, -st * ca, st * sa], [st, ct * ca, -ct * sa], [0.0, sa, ca]])
    return pin.SE3(rot, np.array([a * ct, a * st, d]))


def tensor(i):
    ixx, iyy, izz, ixy, iyz, ixz = i
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def puma_model():
    model = pin.Model()
    parent = 0
    placement = pin.SE3.Identity()
    for k, ((d, a, alpha), mass, com, inertia) in enumerate(PUMA560):
        joint = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{k + 1}")
        link = dh(0.0, d, a, alpha)
        body = pin.Inertia(mass, np.array(com), tensor(inertia))
        model.appendBodyToJoint(joint, body, link)
        parent, placement = joint, link
    return model


def panda_model():
    path = os.path.join(MODELS, "panda_description/urdf/panda.urdf")
    tree = ET.parse(path)
    for link in tree.getroot().iter("link"):
        if link.get("name") in ("panda_hand", "panda_leftfinger", "panda_rightfinger", "panda_link8"):
            for inertial in link.findall("inertial"):
                link.remove(inertial)
    with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as f:
        tree.write(f, encoding="unicode")
    full = pin.buildModelFromUrdf(f.name)
    os.unlink(f.name)
    locked = [full.getJointId(n) for n in ("panda_finger_joint1", "panda_finger_joint2")]
    return pin.buildReducedModel(full, locked, pin.neutral(full))


def panda_hand_model():
    """The whole Panda of the same URDF, hand and fingers with their inertials, the finger
    joints locked at 0.02 m (half open): Pinocchio's reduced model, against which kinestat's
    folding of fixed and locked subtrees into link 7 is checked."""
    full = pin.buildModelFromUrdf(os.path.join(MODELS, "panda_description/urdf/panda.urdf"))
    q = pin.neutral(full)
    locked = []
    for name in ("panda_finger_joint1", "panda_finger_joint2"):
        joint = full.getJointId(name)
        q[full.idx_qs[joint]] = FINGER_OPENING
        locked.append(joint)
    return pin.buildReducedModel(full, locked, q)


# The finger opening of the Panda-with-hand reference, m.
FINGER_OPENING = 0.02


def ur5_model():
    return pin.buildModelFromUrdf(os.path.join(MODELS, "ur_description/urdf/ur5_robot.urdf"))


def ur5_frames_in_dh(model):
    """The pose of each URDF link frame (the child of joint k) in DH frame k, and the pose of
    the DH base in the URDF base, checked constant over random configurations."""
    data = model.createData()
    rng = np.random.default_rng(7)

    def dh_frames(q):
        out, t = [], pin.SE3.Identity()
        for (d, a, alpha), qk in zip(UR5_DH, q):
            t = t * dh(qk, d, a, alpha)
            out.append(t)
        return out

    # URDF base_link vs the DH base: try the turns about z that ur_description uses.
    for turn in (0.0, PI, PI / 2, -PI / 2):
        base = pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, turn), np.zeros(3))
        offsets = None
        ok = True
        for trial in range(6):
            q = np.zeros(6) if trial == 0 else rng.uniform(-PI, PI, 6)
            pin.forwardKinematics(model, data, q)
            frames = dh_frames(q)
            here = [(base * frames[k]).inverse() * data.oMi[k + 1] for k in range(6)]
            if offsets is None:
                offsets = here
            elif any(not np.allclose(a.homogeneous, b.homogeneous, atol=1e-9) for a, b in zip(offsets, here)):
                ok = False
                break
        if ok:
            return turn, offsets
    raise SystemExit("no constant relation between the UR5 URDF frames and the DH frames")


def cases(model, count, seed):
    data = model.createData()
    model.gravity = pin.Motion(np.concatenate([GRAVITY, np.zeros(3)]))
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        q = rng.uniform(-2.0, 2.0, model.nq)
        v = rng.uniform(-1.5, 1.5, model.nv)
        a = rng.uniform(-3.0, 3.0, model.nv)
        tau_in = rng.uniform(-20.0, 20.0, model.nv)
        out.append({
            "q": q.tolist(),
            "v": v.tolist(),
            "a": a.tolist(),
            "tau": pin.rnea(model, data, q, v, a).tolist(),
            "gravity": pin.computeGeneralizedGravity(model, data, q).tolist(),
            "inertia": pin.crba(model, data, q, pin.Convention.WORLD).tolist()
            if hasattr(pin, "Convention") else pin.crba(model, data, q).tolist(),
            "tau_in": tau_in.tolist(),
            "aba": pin.aba(model, data, q, v, tau_in).tolist(),
        })
    for case in out:
        m = np.array(case["inertia"])
        case["inertia"] = np.triu(m).T.__add__(np.triu(m, 1)).tolist()  # crba fills the upper triangle
    return out


def stripped(source, target, note):
    """The URDF without meshes (visual and collision elements), for the URDF reader's tests."""
    tree = ET.parse(source)
    root = tree.getroot()
    for link in root.iter("link"):
        for tag in ("visual", "collision"):
            for element in link.findall(tag):
                link.remove(element)
    for tag in ("transmission", "gazebo"):
        for element in root.findall(tag):
            root.remove(element)
    root.insert(0, ET.Comment(note))
    ET.indent(tree)
    tree.write(target, encoding="unicode")


def main():
    stripped(
        os.path.join(MODELS, "panda_description/urdf/panda.urdf"),
        "tests/data/panda_inertial.urdf",
        " example-robot-data 6.0.0, panda_description/urdf/panda.urdf (Apache-2.0), without "
        "its visual and collision elements: written by tests/data/scripts/dynamics_reference.py ",
    )
    stripped(
        os.path.join(MODELS, "ur_description/urdf/ur5_robot.urdf"),
        "tests/data/ur5_inertial.urdf",
        " example-robot-data 6.0.0, ur_description/urdf/ur5_robot.urdf (ROS-Industrial, BSD), "
        "without its visual and collision elements: written by tests/data/scripts/dynamics_reference.py ",
    )
    puma, panda, ur5 = puma_model(), panda_model(), ur5_model()
    turn, offsets = ur5_frames_in_dh(ur5)
    print(f"UR5: URDF base_link = DH base turned by {turn:+.6f} rad about z")
    for k, x in enumerate(offsets):
        rpy = pin.rpy.matrixToRpy(x.rotation)
        body = ur5.inertias[k + 1]
        print(f"  link {k + 1}: URDF frame in DH frame: xyz {np.round(x.translation, 9).tolist()} "
              f"rpy {np.round(rpy, 9).tolist()}; mass {body.mass}, com {body.lever.tolist()}, "
              f"I_c diag {np.diag(body.inertia).tolist()}")
    for k in range(1, panda.njoints):
        body = panda.inertias[k]
        print(f"Panda link {k}: mass {body.mass}, com {body.lever.tolist()}")
    out = {
        "source": "Pinocchio " + pin.__version__ + " (PyPI pin), example-robot-data URDFs; "
                  "tests/data/scripts/dynamics_reference.py",
        "gravity": GRAVITY.tolist(),
        "ur5_base_turn": turn,
        "arms": {
            "puma560": cases(puma, 4, 1),
            "panda": cases(panda, 4, 2),
            "ur5": cases(ur5, 4, 3),
            "panda_hand": cases(panda_hand_model(), 4, 4),
        },
        "finger_opening": FINGER_OPENING,
    }
    with open("tests/data/dynamics_reference.json", "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
