#!/usr/bin/env python3
"""Writes the URDF files in this folder from the published numbers (see README.md).

Run from this folder: `python3 generate_urdf.py`. The output is committed; rerun after changing a number.
"""
import math

HP = math.pi / 2


def urdf(name, joints, comment):
    """joints: (name, type, parent, child, xyz, rpy, axis, lower, upper, velocity)."""
    links = []
    for j in joints:
        for link in (j[2], j[3]):
            if link not in links:
                links.append(link)
    out = ['<?xml version="1.0"?>', f"<!-- {comment} -->", f'<robot name="{name}">']
    out += [f'  <link name="{link}"/>' for link in links]
    for (jn, jt, parent, child, xyz, rpy, axis, lo, hi, vel) in joints:
        out.append(f'  <joint name="{jn}" type="{jt}">')
        out.append(f'    <parent link="{parent}"/>')
        out.append(f'    <child link="{child}"/>')
        out.append(f'    <origin xyz="{" ".join(repr(v) for v in xyz)}" rpy="{" ".join(repr(v) for v in rpy)}"/>')
        if jt != "fixed":
            out.append(f'    <axis xyz="{" ".join(str(v) for v in axis)}"/>')
            out.append(f'    <limit lower="{lo!r}" upper="{hi!r}" effort="0" velocity="{vel!r}"/>')
        out.append("  </joint>")
    out.append("</robot>")
    with open(name + ".urdf", "w") as f:
        f.write("\n".join(out) + "\n")


def abb(name, origins, limits_rad, speeds_deg, comment):
    """ABB six-axis arms in the ROS-Industrial layout: axes z, y, y, x, y, x; tool0 turned by +90° about y."""
    axes = [(0, 0, 1), (0, 1, 0), (0, 1, 0), (1, 0, 0), (0, 1, 0), (1, 0, 0)]
    joints = []
    for i in range(6):
        lo, hi = limits_rad[i]
        joints.append((f"joint_{i + 1}", "revolute", "base_link" if i == 0 else f"link_{i}", f"link_{i + 1}",
                       origins[i], (0, 0, 0), axes[i], round(lo, 6), round(hi, 6), round(math.radians(speeds_deg[i]), 6)))
    joints.append(("joint_6-tool0", "fixed", "link_6", "tool0", (0, 0, 0), (0, HP, 0), None, 0, 0, 0))
    urdf(name, joints, comment)


def deg(pairs):
    return [(math.radians(a), math.radians(b)) for a, b in pairs]


abb("irb120", [(0, 0, 0), (0, 0, 0.29), (0, 0, 0.27), (0, 0, 0.07), (0.302, 0, 0), (0.072, 0, 0)],
    deg([(-165, 165), (-110, 110), (-110, 70), (-160, 160), (-120, 120), (-400, 400)]), [250, 250, 250, 320, 320, 420],
    "ABB IRB 120-3/0.58, written for rapidvc from the published dimensions and limits (see robots/README.md).")
abb("irb140", [(0, 0, 0), (0.07, 0, 0.352), (0, 0, 0.36), (0, 0, 0), (0.38, 0, 0), (0.065, 0, 0)],
    deg([(-180, 180), (-90, 110), (-230, 50), (-200, 200), (-120, 120), (-400, 400)]), [200, 200, 260, 360, 360, 450],
    "ABB IRB 140, written for rapidvc from the published dimensions and limits (see robots/README.md).")
abb("irb2400", [(0, 0, 0), (0.1, 0, 0.615), (0, 0, 0.705), (0.258, 0, 0.135), (0.497, 0, 0), (0.085, 0, 0)],
    [(-3.1416, 3.1416), (-1.7453, 1.9199), (-1.0472, 1.1345), (-3.49, 3.49), (-2.0944, 2.0944), (-6.9813, 6.9813)],
    [150, 150, 150, 360, 360, 450],
    "ABB IRB 2400-10, written for rapidvc from the published dimensions and limits (see robots/README.md).")

r = lambda a: round(math.radians(a), 6)
urdf("irb910sc", [
    ("joint_1", "revolute", "base_link", "link_1", (0, 0, 0), (0, 0, 0), (0, 0, 1), r(-140), r(140), r(415)),
    ("joint_2", "revolute", "link_1", "link_2", (0.4, 0, 0), (0, 0, 0), (0, 0, 1), r(-150), r(150), r(658)),
    ("joint_3", "prismatic", "link_2", "link_3", (0.25, 0, 0), (0, 0, 0), (0, 0, 1), -0.18, 0.0, 1.1),
    ("joint_4", "revolute", "link_3", "link_4", (0, 0, 0.1915), (0, 0, 0), (0, 0, 1), r(-400), r(400), r(2400)),
    ("joint_4-tool0", "fixed", "link_4", "tool0", (0, 0, 0), (math.pi, 0, 0), None, 0, 0, 0),
], "ABB IRB 910SC-3/0.65 SCARA, written for rapidvc; arm lengths and strokes published, flange height an estimate (see robots/README.md).")

# UR5 from its standard DH table: joint i+1 sits at Tz(d_i)·Tx(a_i)·Rx(alpha_i) of joint i.
a = [0, -0.425, -0.39225, 0, 0, 0]
d = [0.089159, 0, 0, 0.10915, 0.09465, 0.0823]
alpha = [HP, 0, 0, HP, -HP, 0]
joints, prev = [], ((0, 0, 0), (0, 0, 0))
for i in range(6):
    joints.append((f"joint_{i + 1}", "revolute", "base_link" if i == 0 else f"link_{i}", f"link_{i + 1}", prev[0], prev[1],
                   (0, 0, 1), round(-2 * math.pi, 6), round(2 * math.pi, 6), r(180)))
    prev = ((a[i], 0, d[i]), (alpha[i], 0, 0))
joints.append(("joint_6-tool0", "fixed", "link_6", "tool0", prev[0], prev[1], None, 0, 0, 0))
urdf("ur5", joints, "Universal Robots UR5, written for rapidvc from the published standard DH table (see robots/README.md).")

# Panda from its modified DH table (a_{i-1}, d_i, alpha_{i-1}): joint i sits at Tz(d_{i-1})·Tx(a_{i-1})·Rx(alpha_{i-1}).
mdh = [(0, 0.333, 0), (0, 0, -HP), (0, 0.316, HP), (0.0825, 0, HP), (-0.0825, 0.384, -HP), (0, 0, HP), (0.088, 0, HP)]
limits = [(-2.8973, 2.8973), (-1.7628, 1.7628), (-2.8973, 2.8973), (-3.0718, -0.0698), (-2.8973, 2.8973), (-0.0175, 3.7525), (-2.8973, 2.8973)]
speeds = [2.175] * 4 + [2.61] * 3
joints, d_prev = [], 0.0
for i in range(7):
    ai, di, ali = mdh[i]
    joints.append((f"joint_{i + 1}", "revolute", "base_link" if i == 0 else f"link_{i}", f"link_{i + 1}", (ai, 0, d_prev), (ali, 0, 0),
                   (0, 0, 1), limits[i][0], limits[i][1], speeds[i]))
    d_prev = di
joints.append(("joint_7-flange", "fixed", "link_7", "flange", (0, 0, d_prev + 0.107), (0, 0, 0), None, 0, 0, 0))
urdf("panda", joints, "Franka Emika Panda geometry, written for rapidvc from the published modified DH table (see robots/README.md).")
