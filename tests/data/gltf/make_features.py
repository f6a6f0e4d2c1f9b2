#!/usr/bin/env python3
"""Writes the hand-made glTF files of this folder (see README.md): each a small
.gltf with its buffer as a data URI, built to exercise one accessor feature with
values the tests know in closed form. Run from this folder: python3 make_features.py"""
import base64
import json
import math
import struct
import zlib


def data_uri(data: bytes) -> str:
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode()


class Buffer:
    """One buffer; each view starts 4-byte aligned."""

    def __init__(self):
        self.data = b""
        self.views = []

    def view(self, data: bytes, stride=None) -> int:
        self.data += b"\0" * (-len(self.data) % 4)
        v = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(data)}
        if stride:
            v["byteStride"] = stride
        self.data += data
        self.views.append(v)
        return len(self.views) - 1


def document(buf, accessors, meshes, nodes, scenes, **extra):
    doc = {"asset": {"version": "2.0", "generator": "vkphong tests/data/gltf/make_features.py"},
           "buffers": [{"byteLength": len(buf.data), "uri": data_uri(buf.data)}],
           "bufferViews": buf.views, "accessors": accessors, "meshes": meshes,
           "nodes": nodes, "scenes": scenes, "scene": 0}
    doc.update(extra)
    return doc


def floats(*values):
    return struct.pack("<%df" % len(values), *values)


def strided():
    """A unit quad, positions and normals interleaved 32 bytes apart (8 of padding)."""
    buf = Buffer()
    quad = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    interleaved = b"".join(floats(*p, 0, 0, 1) + b"\xee" * 8 for p in quad)
    v = buf.view(interleaved, stride=32)
    i = buf.view(bytes([0, 1, 2, 0, 2, 3]))
    accessors = [
        {"bufferView": v, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": v, "byteOffset": 12, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": i, "componentType": 5121, "count": 6, "type": "SCALAR"},
    ]
    meshes = [{"name": "Quad", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}]
    return document(buf, accessors, meshes, [{"name": "quad", "mesh": 0}], [{"nodes": [0]}])


def sparse():
    """Mesh 0: vertex 3 moved from (5, 5, 5) to (1, 1, 0) by a sparse accessor.
    Mesh 1: positions with no buffer view (zeros), two of them set sparsely."""
    buf = Buffer()
    base = buf.view(floats(0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5))
    indices = buf.view(struct.pack("<6H", 0, 1, 2, 1, 3, 2))
    sparse_index = buf.view(struct.pack("<H", 3))
    sparse_value = buf.view(floats(1, 1, 0))
    zero_index = buf.view(bytes([1, 2]))
    zero_value = buf.view(floats(2, 0, 0, 0, 2, 0))
    accessors = [
        {"bufferView": base, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [0, 0, 0], "max": [1, 1, 0],
         "sparse": {"count": 1, "indices": {"bufferView": sparse_index, "componentType": 5123},
                    "values": {"bufferView": sparse_value}}},
        {"bufferView": indices, "componentType": 5123, "count": 6, "type": "SCALAR"},
        {"componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [2, 2, 0],
         "sparse": {"count": 2, "indices": {"bufferView": zero_index, "componentType": 5121},
                    "values": {"bufferView": zero_value}}},
    ]
    meshes = [{"name": "Moved", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]},
              {"name": "FromZeros", "primitives": [{"attributes": {"POSITION": 2}}]}]
    nodes = [{"name": "moved", "mesh": 0}, {"name": "zeros", "mesh": 1}]
    return document(buf, accessors, meshes, nodes, [{"nodes": [0, 1]}])


def quantized():
    """KHR_mesh_quantization. Mesh 0: normalized SHORT positions 8 bytes apart, one of
    them -32768 (-1, as -32767 is), normalized BYTE normals 4 bytes apart, UNSIGNED_BYTE
    indices. Mesh 1: UNSIGNED_BYTE positions, not normalized, under a node scale of 0.5."""
    buf = Buffer()
    p = buf.view(b"".join(struct.pack("<3hxx", *v) for v in
                          [(0, 0, 0), (32767, 0, 0), (0, 32767, 0), (-32768, 0, 0)]), stride=8)
    n = buf.view(b"".join(struct.pack("<3bx", 0, 0, 127) for _ in range(4)), stride=4)
    i = buf.view(bytes([0, 1, 2, 0, 2, 3]))
    u = buf.view(bytes([0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0]), stride=4)
    accessors = [
        {"bufferView": p, "componentType": 5122, "normalized": True, "count": 4, "type": "VEC3",
         "min": [-32768, 0, 0], "max": [32767, 32767, 0]},
        {"bufferView": n, "componentType": 5120, "normalized": True, "count": 4, "type": "VEC3"},
        {"bufferView": i, "componentType": 5121, "count": 6, "type": "SCALAR"},
        {"bufferView": u, "componentType": 5121, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [2, 2, 0]},
    ]
    meshes = [{"name": "Shorts", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]},
              {"name": "Bytes", "primitives": [{"attributes": {"POSITION": 3}}]}]
    nodes = [{"name": "shorts", "mesh": 0}, {"name": "bytes", "mesh": 1, "scale": [0.5, 0.5, 0.5]}]
    return document(buf, accessors, meshes, nodes, [{"nodes": [0, 1]}],
                    extensionsUsed=["KHR_mesh_quantization"], extensionsRequired=["KHR_mesh_quantization"])


def strips_and_fans():
    """Mesh 0: a TRIANGLE_STRIP quad. Mesh 1: a TRIANGLE_FAN around the origin (three
    triangles). Mesh 2 "Wire": a LINES and a POINTS primitive beside a TRIANGLES one.
    No normals anywhere: each triangle gets its flat normal."""
    buf = Buffer()
    strip = buf.view(floats(0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0))
    fan = buf.view(floats(0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0))
    accessors = [
        {"bufferView": strip, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": fan, "componentType": 5126, "count": 5, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
    ]
    meshes = [{"name": "Strip", "primitives": [{"attributes": {"POSITION": 0}, "mode": 5}]},
              {"name": "Fan", "primitives": [{"attributes": {"POSITION": 1}, "mode": 6}]},
              {"name": "Wire", "primitives": [{"attributes": {"POSITION": 0}, "mode": 1},
                                              {"attributes": {"POSITION": 0}, "mode": 0},
                                              {"attributes": {"POSITION": 0}, "mode": 4}]}]
    nodes = [{"name": "strip", "mesh": 0}, {"name": "fan", "mesh": 1}, {"name": "wire", "mesh": 2}]
    return document(buf, accessors, meshes, nodes, [{"nodes": [0, 1, 2]}])


def hierarchy():
    """Three levels of TRS and matrix edges, a camera, two materials and a second scene:
    the default scene (1) holds only "base" and what hangs below it."""
    buf = Buffer()
    tri = buf.view(floats(0, 0, 0, 1, 0, 0, 0, 1, 0))
    accessors = [{"bufferView": tri, "componentType": 5126, "count": 3, "type": "VEC3",
                  "min": [0, 0, 0], "max": [1, 1, 0]}]
    meshes = [{"name": "Triangle", "primitives": [{"attributes": {"POSITION": 0}, "material": 0}]},
              {"name": "Plain", "primitives": [{"attributes": {"POSITION": 0}}]}]
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    arm = [c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1]  # T(0, 1, 0) Rz(30), column-major
    h45 = math.sqrt(0.5)
    nodes = [
        {"name": "base", "translation": [1, 2, 3], "rotation": [0, h45, 0, h45], "scale": [2, 2, 2],
         "children": [1]},
        {"name": "arm", "matrix": arm, "mesh": 1, "children": [2, 3]},
        {"name": "hand", "translation": [0, 0.5, 0], "rotation": [math.sin(math.radians(22.5)), 0, 0,
                                                                  math.cos(math.radians(22.5))],
         "scale": [1, 0.5, 1], "mesh": 0},
        {"name": "eye", "translation": [0, 0, 5], "camera": 0},
        {"name": "other", "mesh": 0},
    ]
    materials = [{"name": "Gold", "doubleSided": True,
                  "pbrMetallicRoughness": {"baseColorFactor": [1, 0.8, 0.2, 1], "metallicFactor": 1,
                                           "roughnessFactor": 0.5},
                  "emissiveFactor": [0.1, 0.2, 0.3],
                  "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2}}}]
    cameras = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.05, "zfar": 50}}]
    doc = document(buf, accessors, meshes, nodes, [{"nodes": [0, 4]}, {"nodes": [0]}],
                   materials=materials, cameras=cameras,
                   extensionsUsed=["KHR_materials_emissive_strength"])
    doc["scene"] = 1
    return doc


def png(width, height, texels):
    """An 8-bit RGB PNG of `texels` ((r, g, b) tuples, top row first)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    rows = b"".join(b"\0" + bytes(c for t in texels[y * width:(y + 1) * width] for c in t) for y in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")


def image_uri(data: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(data).decode()


def quad_with(buf, extra_attributes, uvs):
    """Accessors of the square (-1, -1, 0)..(1, 1, 0) facing +z: positions, normals,
    TEXCOORD_0 `uvs` ((0, 0) at the top-left corner) and indices."""
    corners = [(-1, 1, 0), (1, 1, 0), (1, -1, 0), (-1, -1, 0)]  # TL, TR, BR, BL
    accessors = [
        {"bufferView": buf.view(floats(*sum(corners, ()))), "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [-1, -1, 0], "max": [1, 1, 0]},
        {"bufferView": buf.view(floats(*[0, 0, 1] * 4)), "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": buf.view(floats(*sum(uvs, ()))), "componentType": 5126, "count": 4, "type": "VEC2"},
        {"bufferView": buf.view(bytes([0, 3, 2, 0, 2, 1])), "componentType": 5121, "count": 6, "type": "SCALAR"},
    ]
    attributes = {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}
    attributes.update(extra_attributes)
    return accessors, attributes


# The 2x2 texels of textured_quad.gltf, top row first: mid-range values, where an sRGB
# decode (128 -> 0.2158) and a plain one (128 -> 0.502) differ most.
QUAD_TEXELS = [(255, 128, 64), (200, 100, 50), (30, 60, 90), (188, 188, 188)]


def textured_quad():
    """A face-on square with a 2x2 baseColorTexture (PNG, NEAREST filters), one texel per
    quarter, and baseColorFactor (0.8, 0.9, 1.0)."""
    buf = Buffer()
    accessors, attributes = quad_with(buf, {}, [(0, 0), (1, 0), (1, 1), (0, 1)])
    meshes = [{"name": "Quad", "primitives": [{"attributes": attributes, "indices": 3, "material": 0}]}]
    materials = [{"name": "Textured", "pbrMetallicRoughness": {
        "baseColorFactor": [0.8, 0.9, 1.0, 1.0], "baseColorTexture": {"index": 0},
        "metallicFactor": 0.0, "roughnessFactor": 1.0}}]
    return document(buf, accessors, meshes, [{"name": "quad", "mesh": 0}], [{"nodes": [0]}],
                    materials=materials, textures=[{"source": 0, "sampler": 0}],
                    samplers=[{"magFilter": 9728, "minFilter": 9728, "wrapS": 33071, "wrapT": 33071}],
                    images=[{"uri": image_uri(png(2, 2, QUAD_TEXELS))}])


def mipmapped_checker():
    """The square with a 64x64 checkerboard of single black and white texels repeated
    4 times across (REPEAT, LINEAR_MIPMAP_LINEAR): drawn small, its mip levels average
    it to grey (linear 0.5: the mipmaps of an sRGB image are made from linear values).
    The coordinates are shifted half a texel so that each pixel centre of a 4x4 image
    falls on a texel centre: level 0 alone would give pure black or white there."""
    buf = Buffer()
    h = 0.5 / 64
    accessors, attributes = quad_with(buf, {}, [(h, h), (4 + h, h), (4 + h, 4 + h), (h, 4 + h)])
    meshes = [{"name": "Checker", "primitives": [{"attributes": attributes, "indices": 3, "material": 0}]}]
    materials = [{"name": "Checker", "pbrMetallicRoughness": {
        "baseColorTexture": {"index": 0}, "metallicFactor": 0.0, "roughnessFactor": 1.0}}]
    texels = [(255, 255, 255) if (x + y) % 2 == 0 else (0, 0, 0) for y in range(64) for x in range(64)]
    return document(buf, accessors, meshes, [{"name": "checker", "mesh": 0}], [{"nodes": [0]}],
                    materials=materials, textures=[{"source": 0, "sampler": 0}],
                    samplers=[{"magFilter": 9729, "minFilter": 9987}],
                    images=[{"uri": image_uri(png(64, 64, texels))}])


def vertex_colors():
    """The square's two triangles apart, each with one COLOR_0 for its three vertices
    (normalized UNSIGNED_BYTE VEC4; alpha unused): (255, 128, 64) on the upper-left
    triangle, (51, 102, 153) on the lower-right. No material: the default one."""
    buf = Buffer()
    corners = [(-1, 1, 0), (-1, -1, 0), (1, 1, 0), (1, 1, 0), (-1, -1, 0), (1, -1, 0)]
    colors = [(255, 128, 64, 255)] * 3 + [(51, 102, 153, 0)] * 3
    accessors = [
        {"bufferView": buf.view(floats(*sum(corners, ()))), "componentType": 5126, "count": 6, "type": "VEC3",
         "min": [-1, -1, 0], "max": [1, 1, 0]},
        {"bufferView": buf.view(floats(*[0, 0, 1] * 6)), "componentType": 5126, "count": 6, "type": "VEC3"},
        {"bufferView": buf.view(bytes(sum(colors, ()))), "componentType": 5121, "normalized": True, "count": 6,
         "type": "VEC4"},
    ]
    meshes = [{"name": "Colored", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "COLOR_0": 2}}]}]
    return document(buf, accessors, meshes, [{"name": "colored", "mesh": 0}], [{"nodes": [0]}])


def lights():
    """KHR_lights_punctual: a directional light on a node turned by Rx(-90) (it shines
    down -y), a point light two levels down (translations (1, 2, 3) then (0, 0, 1): at
    (1, 2, 4)) with a range, and a spot at (0, 5, 0) turned by Rx(-90) (pointing down)
    with cones of 0.2 and 0.6 radians. Intensities are multiples of pi so that Ld (color
    * intensity / pi) comes out in round numbers. A triangle so the model draws."""
    buf = Buffer()
    tri = buf.view(floats(0, 0, 0, 1, 0, 0, 0, 1, 0))
    accessors = [{"bufferView": tri, "componentType": 5126, "count": 3, "type": "VEC3",
                  "min": [0, 0, 0], "max": [1, 1, 0]}]
    meshes = [{"name": "Triangle", "primitives": [{"attributes": {"POSITION": 0}}]}]
    h45 = math.sqrt(0.5)
    down = [-h45, 0, 0, h45]  # Rx(-90): -z (where a glTF light points) becomes -y
    def lamp(i):
        return {"KHR_lights_punctual": {"light": i}}
    nodes = [
        {"name": "sun", "rotation": down, "extensions": lamp(0)},
        {"name": "stand", "translation": [1, 2, 3], "children": [2]},
        {"name": "bulb", "translation": [0, 0, 1], "extensions": lamp(1), "mesh": 0},
        {"name": "spotlight", "translation": [0, 5, 0], "rotation": down, "extensions": lamp(2)},
    ]
    punctual = {"lights": [
        {"name": "Sun", "type": "directional", "color": [1, 0.5, 0.25], "intensity": math.pi},
        {"name": "Bulb", "type": "point", "intensity": 2 * math.pi, "range": 10},
        {"name": "Spot", "type": "spot", "color": [0.5, 1, 1], "intensity": 4 * math.pi,
         "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
    ]}
    return document(buf, accessors, meshes, nodes, [{"nodes": [0, 1, 3]}],
                    extensions={"KHR_lights_punctual": punctual}, extensionsUsed=["KHR_lights_punctual"])


def points_and_lines():
    """One mesh "Wire" of only points and lines over the unit square's corners (0, 0, 0),
    (1, 0, 0), (1, 1, 0), (0, 1, 0) in that order: POINTS with NORMAL (0, 0, 1), then
    LINES, LINE_LOOP and LINE_STRIP over the indices 0 1 2 3, without normals."""
    buf = Buffer()
    accessors = [
        {"bufferView": buf.view(floats(0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0)), "componentType": 5126, "count": 4,
         "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": buf.view(floats(*[0, 0, 1] * 4)), "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": buf.view(bytes([0, 1, 2, 3])), "componentType": 5121, "count": 4, "type": "SCALAR"},
    ]
    lines = [{"attributes": {"POSITION": 0}, "indices": 2, "mode": mode} for mode in (1, 2, 3)]
    meshes = [{"name": "Wire", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "mode": 0}] + lines}]
    return document(buf, accessors, meshes, [{"name": "wire", "mesh": 0}], [{"nodes": [0]}])


# The 2x2 texels of material_maps.gltf's one image, used as colour and as data.
MAP_TEXELS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (128, 128, 128)]


def material_maps():
    """The square with every glTF material map and per-vertex attribute vkphong reads.
    Vertices (TL, TR, BR, BL) carry COLOR_0 as float VEC4 (alpha 0.25 0.5 0.75 1),
    TANGENT (1, 0, 0, -1), TEXCOORD_1 = TEXCOORD_0 / 2. Material 0 "Maps": base colour
    (0.5, 0.6, 0.7, alpha 0.4) with image 0 as baseColorTexture (texture 0) and
    occlusionTexture (texture 0 again, strength 0.25: one image used as colour and as
    data), emissiveTexture (texture 1, image 0 with another sampler) with
    KHR_texture_transform (offset (0.5, 0.25), rotation pi/2, scale (2, 3), texCoord 1),
    emissiveFactor (1, 0.5, 0.25) times KHR_materials_emissive_strength 2, normalTexture
    (texture 2, image 1) scale 0.5, metallicRoughnessTexture (texture 2) at texCoord 1
    with metallic 0.3 and roughness 0.6; alphaMode MASK, alphaCutoff 0.3. Material 1
    "Glass" on a second primitive: BLEND. KHR_materials_clearcoat is used but not read."""
    buf = Buffer()
    uvs = [(0, 0), (1, 0), (1, 1), (0, 1)]
    accessors, attributes = quad_with(buf, {"COLOR_0": 4, "TANGENT": 5, "TEXCOORD_1": 6}, uvs)
    accessors += [
        {"bufferView": buf.view(floats(1, 0, 0, 0.25, 0, 1, 0, 0.5, 0, 0, 1, 0.75, 1, 1, 1, 1)), "componentType": 5126,
         "count": 4, "type": "VEC4"},
        {"bufferView": buf.view(floats(*[1, 0, 0, -1] * 4)), "componentType": 5126, "count": 4, "type": "VEC4"},
        {"bufferView": buf.view(floats(*sum(((u / 2, v / 2) for u, v in uvs), ()))), "componentType": 5126,
         "count": 4, "type": "VEC2"},
    ]
    meshes = [{"name": "Quad", "primitives": [{"attributes": attributes, "indices": 3, "material": 0},
                                              {"attributes": attributes, "indices": 3, "material": 1}]}]
    transform = {"KHR_texture_transform": {"offset": [0.5, 0.25], "rotation": math.pi / 2, "scale": [2, 3],
                                           "texCoord": 1}}
    materials = [
        {"name": "Maps",
         "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.6, 0.7, 0.4], "baseColorTexture": {"index": 0},
                                  "metallicFactor": 0.3, "roughnessFactor": 0.6,
                                  "metallicRoughnessTexture": {"index": 2, "texCoord": 1}},
         "occlusionTexture": {"index": 0, "strength": 0.25},
         "emissiveTexture": {"index": 1, "extensions": transform},
         "emissiveFactor": [1, 0.5, 0.25],
         "normalTexture": {"index": 2, "scale": 0.5},
         "alphaMode": "MASK", "alphaCutoff": 0.3,
         "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2},
                        "KHR_materials_clearcoat": {"clearcoatFactor": 1}}},
        {"name": "Glass", "alphaMode": "BLEND", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.5]}},
    ]
    flat = [(128, 128, 255)] * 4  # a normal map's "straight up"
    return document(buf, accessors, meshes, [{"name": "quad", "mesh": 0}], [{"nodes": [0]}],
                    materials=materials,
                    textures=[{"source": 0, "sampler": 0}, {"source": 0}, {"source": 1}],
                    samplers=[{"magFilter": 9728, "minFilter": 9728}],
                    images=[{"uri": image_uri(png(2, 2, MAP_TEXELS))}, {"uri": image_uri(png(2, 2, flat))}],
                    extensionsUsed=["KHR_texture_transform", "KHR_materials_emissive_strength",
                                    "KHR_materials_clearcoat"])


for name, make in [("strided", strided), ("sparse", sparse), ("quantized", quantized),
                   ("strips_and_fans", strips_and_fans), ("hierarchy", hierarchy),
                   ("textured_quad", textured_quad), ("mipmapped_checker", mipmapped_checker),
                   ("vertex_colors", vertex_colors), ("lights", lights), ("points_and_lines", points_and_lines),
                   ("material_maps", material_maps)]:
    with open(name + ".gltf", "w") as f:
        json.dump(make(), f, indent=1)
        f.write("\n")
