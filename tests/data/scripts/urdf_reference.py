#!/usr/bin/env python3
"""Reference values for tests/real_arms.rs, computed independently of kinestat.

Writes tests/data/iiwa14.urdf and tests/data/xarm6.urdf from their manufacturers' published
standard Denavit-Hartenberg tables (URDF link i carries the joint-i axis; each joint origin is
the constant part Rot_z(theta0) Trans_z(d) Trans_x(a) Rot_x(alpha) of the previous row, and a
fixed `flange` joint the last row's), reads those and tests/data/panda.urdf (the joint origins
of Franka's franka_description) with its own small URDF reader, and writes
tests/data/real_arms.json: for each arm and configuration, the tip's position and rotation by
forward kinematics, and the base-frame Jacobian [v; omega] (reference point at the base
origin) by central differences of that forward kinematics.

Needs numpy only. Run from the repository root: python3 tests/data/scripts/urdf_reference.py
"""
import json
import math
import xml.etree.ElementTree as ET

import numpy as np

PI = math.pi

# KUKA LBR iiwa 14 R820, standard DH (d in m; the 0.126 m ends at the flange).
IIWA14 = [
    # theta0, d, a, alpha
    (0.0, 0.36, 0.0, -PI / 2),
    (0.0, 0.0, 0.0, PI / 2),
    (0.0, 0.42, 0.0, PI / 2),
    (0.0, 0.0, 0.0, -PI / 2),
    (0.0, 0.40, 0.0, -PI / 2),
    (0.0, 0.0, 0.0, PI / 2),
    (0.0, 0.126, 0.0, 0.0),
]
# UFACTORY xArm6, standard DH (the shoulder-elbow link with its offset angle).
XARM6 = [
    (0.0, 0.267, 0.0, -PI / 2),
    (-1.3849179, 0.0, 0.28948866, 0.0),
    (1.3849179, 0.0, 0.0775, -PI / 2),
    (0.0, 0.3425, 0.0, PI / 2),
    (0.0, 0.0, 0.076, -PI / 2),
    (0.0, 0.097, 0.0, 0.0),
]


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def homogeneous(r, p):
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = r, p
    return t


def rpy_matrix(rpy):
    """URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return rot_z(rpy[2]) @ rot_y(rpy[1]) @ rot_x(rpy[0])


def matrix_rpy(r):
    pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))
    if abs(math.cos(pitch)) > 1e-9:
        roll = math.atan2(r[2, 1], r[2, 2])
        yaw = math.atan2(r[1, 0], r[0, 0])
    else:
        roll, yaw = math.atan2(-r[1, 2], r[1, 1]), 0.0
    return roll, pitch, yaw


def dh_constant(row):
    theta0, d, a, alpha = row
    return (
        homogeneous(rot_z(theta0), [0, 0, 0])
        @ homogeneous(np.eye(3), [0, 0, d])
        @ homogeneous(np.eye(3), [a, 0, 0])
        @ homogeneous(rot_x(alpha), [0, 0, 0])
    )


def write_urdf(path, name, rows):
    lines = [f'<robot name="{name}">', '  <link name="base_link"/>']
    for i in range(1, len(rows) + 1):
        lines.append(f'  <link name="link{i}"/>')
    lines.append('  <link name="flange"/>')
    previous = np.eye(4)
    for i, row in enumerate(rows, start=1):
        xyz = previous[:3, 3]
        rpy = matrix_rpy(previous[:3, :3])
        parent = "base_link" if i == 1 else f"link{i - 1}"
        lines.append(
            f'  <joint name="joint{i}" type="revolute"><parent link="{parent}"/><child link="link{i}"/>'
            f'<origin xyz="{xyz[0]:.17g} {xyz[1]:.17g} {xyz[2]:.17g}" rpy="{rpy[0]:.17g} {rpy[1]:.17g} {rpy[2]:.17g}"/>'
            f'<axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3"/></joint>'
        )
        previous = dh_constant(row)
    xyz, rpy = previous[:3, 3], matrix_rpy(previous[:3, :3])
    lines.append(
        f'  <joint name="flange" type="fixed"><parent link="link{len(rows)}"/><child link="flange"/>'
        f'<origin xyz="{xyz[0]:.17g} {xyz[1]:.17g} {xyz[2]:.17g}" rpy="{rpy[0]:.17g} {rpy[1]:.17g} {rpy[2]:.17g}"/></joint>'
    )
    lines.append("</robot>")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def read_chain(path, base, tip):
    """The joints from base to tip: (type, origin 4x4, axis)."""
    root = ET.parse(path).getroot()
    by_child = {j.find("child").get("link"): j for j in root.findall("joint")}
    chain, link = [], tip
    while link != base:
        j = by_child[link]
        o = j.find("origin")
        xyz = [float(x) for x in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
        rpy = [float(x) for x in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
        a = j.find("axis")
        axis = np.array([float(x) for x in (a.get("xyz") if a is not None else "1 0 0").split()])
        chain.append((j.get("type"), homogeneous(rpy_matrix(rpy), xyz), axis / np.linalg.norm(axis)))
        link = j.find("parent").get("link")
    return chain[::-1]


def axis_angle(axis, angle):
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def forward(chain, q):
    t, k = np.eye(4), 0
    for kind, origin, axis in chain:
        t = t @ origin
        if kind in ("revolute", "continuous"):
            t = t @ homogeneous(axis_angle(axis, q[k]), [0, 0, 0])
            k += 1
        elif kind == "prismatic":
            t = t @ homogeneous(np.eye(3), axis * q[k])
            k += 1
    return t


def log_rotation(r):
    angle = math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))
    if angle < 1e-12:
        return np.zeros(3)
    w = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    return w * angle / (2 * math.sin(angle))


def jacobian(chain, q, h=1e-6):
    n = len(q)
    p = forward(chain, q)[:3, 3]
    columns = []
    for k in range(n):
        plus, minus = list(q), list(q)
        plus[k] += h
        minus[k] -= h
        tp, tm = forward(chain, plus), forward(chain, minus)
        p_dot = (tp[:3, 3] - tm[:3, 3]) / (2 * h)
        omega = log_rotation(tp[:3, :3] @ tm[:3, :3].T) / (2 * h)
        v = p_dot - np.cross(omega, p)  # the velocity of the point at the base origin
        columns.append(list(v) + list(omega))
    return [[columns[c][r] for c in range(n)] for r in range(6)]


ARMS = [
    ("panda", "tests/data/panda.urdf", "panda_link0", "panda_link8", 7),
    ("iiwa14", "tests/data/iiwa14.urdf", "base_link", "flange", 7),
    ("xarm6", "tests/data/xarm6.urdf", "base_link", "flange", 6),
]


def main():
    write_urdf("tests/data/iiwa14.urdf", "iiwa14", IIWA14)
    write_urdf("tests/data/xarm6.urdf", "xarm6", XARM6)
    out = {}
    for name, path, base, tip, n in ARMS:
        chain = read_chain(path, base, tip)
        cases = []
        for seed in range(3):
            q = [round(math.sin(1.7 * (k + 1) + 2.3 * seed) * 1.4, 6) for k in range(n)]
            t = forward(chain, q)
            cases.append(
                {
                    "q": q,
                    "tip_position": list(t[:3, 3]),
                    "tip_rotation": [list(row) for row in t[:3, :3]],
                    "jacobian": jacobian(chain, q),
                }
            )
        out[name] = {"file": path, "base": base, "tip": tip, "cases": cases}
    with open("tests/data/real_arms.json", "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
