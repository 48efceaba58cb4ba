#!/usr/bin/env python3
"""Writes config/hands/dlr_hit2_fingertip.json: a synthetic DLR/HIT II fingertip point cloud.

The real cloud (a scan of the fingertip) is not public. This one models the distal pad as a
cylinder of radius 8 mm parallel to the distal link axis (the z axis of the fingertip frame, the
last DH frame of config/hands/dlr_hit2.yaml), 16 mm long, half-way round on the closing side
(the side the fingertip moves towards under positive flexion: +x of the fingertip frame, see
below), with nodes every 0.5 mm of arc and of length. The Tekscan 4 x 4 active region (3.8 mm
pitch) is wrapped on it: column i at arc (i - 1.5) * pitch from the pad centre line, row j at
2 mm + j * pitch from the pad's end. The pad is placed so that the centre of the active region
is the hand model's contact centroid `tip` (the fingertip frame's origin): the point the planner
puts on the object is the point the tactile array sees at its centre. The corner nodes are the
cloud nodes nearest the wrapped corner sensels (0,0), (3,0), (3,3), (0,3).
Run from the repository root: python3 scripts/make_fingertip_cloud.py
"""
import json
import math

RADIUS = 0.008
LENGTH = 0.016
STEP = 0.0005
PITCH = 0.0038
TIP_GAP = 0.002
# Closing direction in the fingertip frame: at q = 0 the fingertip moves along +z of the finger
# base under positive flexion, and with the appendix-A DH rows the base z axis is the fingertip
# frame's +x axis (RotX(-pi/2) RotZ(pi) after the -pi/2 offset of row 3).
PAD = (1.0, 0.0, 0.0)
SIDE = (0.0, 1.0, 0.0)


# The pad's offset in the fingertip frame: the centre of the active region (arc 0, 2 mm + 1.5
# pitches from the pad's end) at the origin, the contact centroid `tip` of the hand model.
CENTRE_ALONG = TIP_GAP + 1.5 * PITCH


def surface(arc, along):
    phi = arc / RADIUS
    return [round(RADIUS * ((math.cos(phi) - 1.0) * PAD[k] + math.sin(phi) * SIDE[k])
                  + (CENTRE_ALONG - along if k == 2 else 0.0), 7)
            for k in range(3)]


nodes = []
n_arc = int(round(math.pi / 2 * RADIUS / STEP))
for a in range(-n_arc, n_arc + 1):
    for z in range(int(round(LENGTH / STEP)) + 1):
        nodes.append(surface(a * STEP, z * STEP))


def nearest(p):
    return min(range(len(nodes)), key=lambda n: sum((nodes[n][k] - p[k]) ** 2 for k in range(3)))


corners_ij = [(0, 0), (3, 0), (3, 3), (0, 3)]
corner_nodes = [nearest(surface((i - 1.5) * PITCH, TIP_GAP + j * PITCH)) for i, j in corners_ij]
doc = {
    "description": __doc__.strip().splitlines()[0] + " " + " ".join(__doc__.strip().splitlines()[2:-1]),
    "frame": "fingertip frame (last DH frame), m",
    "pad_radius": RADIUS, "sensel_pitch": PITCH, "tip_gap": TIP_GAP,
    "pad_axis": [-RADIUS, 0.0], "region_centre_along": CENTRE_ALONG,
    "corner_sensels": [list(c) for c in corners_ij],
    "corner_array": [[i * PITCH, j * PITCH] for i, j in corners_ij],
    "corner_nodes": corner_nodes,
    "nodes": nodes,
}
with open("config/hands/dlr_hit2_fingertip.json", "w") as f:
    json.dump(doc, f, separators=(",", ":"))
    f.write("\n")
print(len(nodes), "nodes, corners", corner_nodes)
