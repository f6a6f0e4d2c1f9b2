#!/usr/bin/env python3
"""Writes the fuzz corpus seeds in gltf/ and obj/ (run it here: python3 make_seeds.py).

Copies of the small test files in tests/data/gltf, plus hand-made edge cases: each a
small file that reaches one part of the importers (data URIs, GLB chunks, sparse and
normalized accessors, cameras, hierarchies, materials and .mtl files, OBJ index forms).
The fuzz targets write each input as model.gltf / model.glb / model.obj in a folder of
their own, so seeds name no other file; fuzz_obj writes what follows a line "#MTL"
as model.mtl."""
import base64
import json
import pathlib
import shutil
import struct

HERE = pathlib.Path(__file__).resolve().parent
DATA = HERE.parent / "data" / "gltf"


def data_uri(raw: bytes, mime="application/octet-stream") -> str:
    return f"data:{mime};base64," + base64.b64encode(raw).decode()


def floats(*v):
    return struct.pack(f"<{len(v)}f", *v)


def triangle_doc(extra_buffer=b"", **changes):
    """One triangle (positions, ushort indices) with a material; `changes` are merged."""
    raw = floats(0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3H", 0, 1, 2) + b"\0\0" + extra_buffer
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "tri", "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [{"name": "m", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.2, 1]}}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6},
        ],
        "buffers": [{"byteLength": len(raw), "uri": data_uri(raw)}],
    }
    doc.update(changes)
    return doc, raw


def glb(doc, binary: bytes) -> bytes:
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


# A 2 x 2 RGBA PNG (red, green, blue, white), written out so no image library is needed.
def tiny_png() -> bytes:
    import zlib

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    rows = b"\0\xff\0\0\xff\0\xff\0\xff" + b"\0\0\0\xff\xff\xff\xff\xff\xff"
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 2, 2, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def gltf_seeds(out: pathlib.Path):
    for name in ["cube.glb", "tetrahedron.glb", "hierarchy.gltf", "quantized.gltf", "sparse.gltf",
                 "strided.gltf", "strips_and_fans.gltf"]:
        shutil.copy(DATA / name, out / name)
    # cube.gltf with its .bin as a data URI: the fuzz target's folder holds no other file.
    cube = json.loads((DATA / "cube.gltf").read_text())
    cube["buffers"][0]["uri"] = data_uri((DATA / "cube_0.bin").read_bytes())
    write_json(out / "cube_embedded.gltf", cube)

    doc, raw = triangle_doc()
    write_json(out / "triangle.gltf", doc)
    # The same in a GLB: the buffer is the BIN chunk (no uri).
    del doc["buffers"][0]["uri"]
    (out / "triangle.glb").write_bytes(glb(doc, raw))

    # Texture coordinates, a sampler and a PNG as a data URI.
    uv = floats(0, 0, 1, 0, 0, 1)
    doc, raw = triangle_doc(extra_buffer=uv)
    doc["accessors"].append({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"})
    doc["bufferViews"].append({"buffer": 0, "byteOffset": 44, "byteLength": 24})
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2
    doc["images"] = [{"uri": data_uri(tiny_png(), "image/png")}]
    doc["samplers"] = [{"magFilter": 9728, "minFilter": 9987, "wrapS": 33071, "wrapT": 33648}]
    doc["textures"] = [{"source": 0, "sampler": 0}]
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    write_json(out / "textured.gltf", doc)
    # The image in a buffer view of the GLB's BIN chunk.
    png = tiny_png()
    raw += b"\0" * (-len(raw) % 4)
    doc["bufferViews"].append({"buffer": 0, "byteOffset": len(raw), "byteLength": len(png)})
    doc["images"] = [{"bufferView": 3, "mimeType": "image/png"}]
    raw += png
    doc["buffers"] = [{"byteLength": len(raw)}]
    (out / "textured.glb").write_bytes(glb(doc, raw))

    # Vertex colours: normalized unsigned short RGBA.
    colours = struct.pack("<12H", 65535, 0, 0, 65535, 0, 65535, 0, 65535, 0, 0, 65535, 65535)
    doc, raw = triangle_doc(extra_buffer=colours)
    doc["accessors"].append({"bufferView": 2, "componentType": 5123, "normalized": True, "count": 3, "type": "VEC4"})
    doc["bufferViews"].append({"buffer": 0, "byteOffset": 44, "byteLength": 24})
    doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 2
    write_json(out / "vertex_colours.gltf", doc)

    # Cameras: orthographic, and perspective without zfar (infinite), on a matrix node.
    doc, _ = triangle_doc(
        cameras=[{"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 2, "znear": 0.1, "zfar": 10}},
                 {"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.05, "aspectRatio": 1.5}}],
        nodes=[{"name": "tri", "mesh": 0, "children": [1, 2]},
               {"camera": 0, "translation": [0, 0, 5], "rotation": [0, 0, 0, 1], "scale": [1, 1, 1]},
               {"camera": 1, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1]}])
    write_json(out / "cameras.gltf", doc)

    # A chain of 64 nodes, each a child of the one before, the last drawing the triangle.
    nodes = [{"children": [i + 1], "translation": [0.1, 0, 0]} for i in range(63)] + [{"mesh": 0}]
    doc, _ = triangle_doc(nodes=nodes)
    write_json(out / "deep_chain.gltf", doc)

    # No scenes: every node without a parent is drawn (two roots, the same mesh twice).
    doc, _ = triangle_doc(nodes=[{"children": [1]}, {"mesh": 0}, {"mesh": 0, "scale": [2, 2, 2]}])
    del doc["scene"], doc["scenes"]
    write_json(out / "no_scene.gltf", doc)

    # Refused: a node that is its own child, a node with two parents, an index past the
    # end, a required extension.
    doc, _ = triangle_doc(nodes=[{"mesh": 0, "children": [0]}])
    write_json(out / "cycle.gltf", doc)
    doc, _ = triangle_doc(nodes=[{"children": [2]}, {"children": [2]}, {"mesh": 0}],
                          scenes=[{"nodes": [0, 1]}])
    write_json(out / "two_parents.gltf", doc)
    doc, _ = triangle_doc()
    doc["accessors"][1]["count"] = 4
    write_json(out / "indices_past_end.gltf", doc)
    doc, _ = triangle_doc(extensionsUsed=["KHR_draco_mesh_compression"],
                          extensionsRequired=["KHR_draco_mesh_compression"])
    write_json(out / "required_extension.gltf", doc)
    # A GLB header whose length claims more than the file holds.
    doc, raw = triangle_doc()
    del doc["buffers"][0]["uri"]
    damaged = bytearray(glb(doc, raw))
    damaged[8:12] = struct.pack("<I", 1 << 30)
    (out / "glb_length_too_large.glb").write_bytes(bytes(damaged))


OBJ_SEEDS = {
    "quad_uv_normals.obj": "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                           "f 1/1/1 2/2/1 3/3/1 4/4/1\n",
    "negative_indices.obj": "v 0 0 0\nv 0 0 -1\nv 0 1 0\nf -3 -2 -1\nv 1 1 1\nf -4/-1 -3 -1\n",
    "ngon_concave.obj": "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 0.5 0\nv 0 2 0\nv -1 1 0\nf 1 2 3 4 5 6\n",
    "vertex_colours.obj": "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n",
    "lines_points_groups.obj": "o thing\ng a b\ns 1\nv 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\np 1\nf 1 2 3\ns off\n",
    "crlf_continuation.obj": "v 0 0 0\r\nv 1 \\\n0 0\r\nv 0 1 0\r\nf 1 2 3\r\n",
    "odd_numbers.obj": "v nan inf -inf\nv 1e40 -1e-45 0x10\nv 1 2\nv 0 0 1\nf 1 2 3\nf 2 3 4\nf 1 2 9\nf 1/ /2 3//\n",
    "zero_index.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
    "materials.obj": "mtllib model.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                     "usemtl red\nf 1/1 2/2 3/3\nusemtl missing\nf 2 4 3\nusemtl shiny\nf 1 2 4\n"
                     "#MTL\nnewmtl red\nKa 0.1 0 0\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 32\nd 0.5\nillum 2\n"
                     "newmtl shiny\nKd 0.2 0.2 1\nNs 1000\nmap_Kd -s 2 2 1 model.obj\nmap_Bump model.mtl\n",
    "empty.obj": "",
}


def obj_seeds(out: pathlib.Path):
    for name in ["cube.obj", "tetrahedron.obj"]:
        shutil.copy(DATA / name, out / name)
    for name, text in OBJ_SEEDS.items():
        (out / name).write_bytes(text.encode())


def write_json(path: pathlib.Path, doc):
    path.write_text(json.dumps(doc, indent=1) + "\n")


if __name__ == "__main__":
    for folder, make in (("gltf", gltf_seeds), ("obj", obj_seeds)):
        (HERE / folder).mkdir(exist_ok=True)
        make(HERE / folder)
