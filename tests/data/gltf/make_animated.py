#!/usr/bin/env python3
"""Writes animated.gltf (see README.md): two boxes whose nodes glTF animations move, with
keys the tests know in closed form. Run from this folder: python3 make_animated.py"""
import base64
import json
import math
import struct


def floats(*values):
    return struct.pack("<%df" % len(values), *values)


class Buffer:
    def __init__(self):
        self.data = b""
        self.views = []
        self.accessors = []

    def accessor(self, values, kind, count, **extra):
        self.data += b"\0" * (-len(self.data) % 4)
        data = floats(*values)
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(data)})
        self.data += data
        a = {"bufferView": len(self.views) - 1, "componentType": 5126, "count": count, "type": kind}
        a.update(extra)
        self.accessors.append(a)
        return len(self.accessors) - 1


def box(buf):
    """A unit cube centred at the origin, one normal per face (24 vertices)."""
    positions, normals, indices = [], [], []
    for axis in range(3):
        for sign in (1, -1):
            n = [0, 0, 0]
            n[axis] = sign
            u, v = [(axis + 1) % 3, (axis + 2) % 3]
            base = len(positions) // 3
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = 0.5 * sign
                p[u], p[v] = 0.5 * a * sign, 0.5 * b
                positions += p
                normals += n
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    pos = buf.accessor(positions, "VEC3", 24, min=[-0.5] * 3, max=[0.5] * 3)
    nor = buf.accessor(normals, "VEC3", 24)
    buf.data += b"\0" * (-len(buf.data) % 4)
    idx_bytes = struct.pack("<36H", *indices)
    buf.views.append({"buffer": 0, "byteOffset": len(buf.data), "byteLength": len(idx_bytes)})
    buf.data += idx_bytes
    buf.accessors.append({"bufferView": len(buf.views) - 1, "componentType": 5123, "count": 36, "type": "SCALAR"})
    return {"name": "Box", "primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor},
                                            "indices": len(buf.accessors) - 1, "material": 0}]}


def y_rotation(degrees):
    h = math.radians(degrees) / 2
    return [0.0, math.sin(h), 0.0, math.cos(h)]


def main():
    buf = Buffer()
    mesh = box(buf)
    # "Spin": node 0 turns about y, LINEAR (slerp) 0 -> 90 -> 180 degrees at t = 0, 1, 2,
    # and steps to x = 1 at t = 1 (STEP translation).
    times3 = buf.accessor([0, 1, 2], "SCALAR", 3, min=[0], max=[2])
    turns = buf.accessor(y_rotation(0) + y_rotation(90) + y_rotation(180), "VEC4", 3)
    times2 = buf.accessor([0, 1], "SCALAR", 2, min=[0], max=[1])
    steps = buf.accessor([0, 0, 0, 1, 0, 0], "VEC3", 2)
    # "Bounce": node 1's translation, CUBICSPLINE from (2, 0, 0) to (2, 1, 0) over 0..2 s
    # with out-tangent (0, 2, 0) at the first key and in-tangent (0, -1, 0) at the last.
    times_b = buf.accessor([0, 2], "SCALAR", 2, min=[0], max=[2])
    cubic = buf.accessor([0, 0, 0, 2, 0, 0, 0, 2, 0,
                          0, -1, 0, 2, 1, 0, 0, 0, 0], "VEC3", 6)
    doc = {
        "asset": {"version": "2.0", "generator": "vkphong tests/data/gltf/make_animated.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "Spinner", "mesh": 0},
                  {"name": "Bouncer", "mesh": 0, "translation": [2, 0, 0], "scale": [0.5, 0.5, 0.5]}],
        "meshes": [mesh],
        "materials": [{"name": "Clay", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.3, 1],
                                                                 "metallicFactor": 0}}],
        "animations": [
            {"name": "Spin", "samplers": [{"input": times3, "output": turns},
                                          {"input": times2, "output": steps, "interpolation": "STEP"}],
             "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}},
                          {"sampler": 1, "target": {"node": 0, "path": "translation"}}]},
            {"name": "Bounce", "samplers": [{"input": times_b, "output": cubic, "interpolation": "CUBICSPLINE"}],
             "channels": [{"sampler": 0, "target": {"node": 1, "path": "translation"}}]},
        ],
        "buffers": [{"byteLength": len(buf.data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(buf.data).decode()}],
        "bufferViews": buf.views,
        "accessors": buf.accessors,
    }
    with open("animated.gltf", "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
