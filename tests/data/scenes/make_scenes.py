#!/usr/bin/env python3
"""Writes the tiny glTF test scenes in this folder and the fuzz corpus in tests/fuzz/corpus.

The files are committed; this script is how they were made, so that they can be remade or
changed without hand-editing base64 or binary. Run from anywhere:

    python3 tests/data/scenes/make_scenes.py

Expected values for the good scenes are worked out by hand in tests/unit/scene_loader_test.cpp.
"""

import base64
import json
import math
import struct
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent
CORPUS = HERE.parent.parent / "fuzz" / "corpus"

FLOAT, U8, U16, U32 = 5126, 5121, 5123, 5125


def png(width, height, rgba_rows):
    """An 8-bit RGBA PNG; rgba_rows is a list of rows of (r, g, b, a)."""

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    raw = b"".join(b"\x00" + b"".join(bytes(px) for px in row) for row in rgba_rows)
    return (b"\x89PNG\r\n\x1a\n" +
            chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


TINY_PNG = png(2, 2, [[(255, 0, 0, 255), (0, 255, 0, 128)],
                      [(0, 0, 255, 255), (128, 128, 128, 255)]])


def pad4(data, fill=b"\x00"):
    return data + fill * (-len(data) % 4)


class Buffer:
    """Accumulates binary data and the bufferViews/accessors that describe it."""

    def __init__(self):
        self.data = b""
        self.views = []
        self.accessors = []

    def add(self, fmt, values, component, kind, normalized=False, minmax=False):
        self.data = pad4(self.data)
        blob = b"".join(struct.pack("<" + fmt, *v) if isinstance(v, tuple) else
                        struct.pack("<" + fmt, v) for v in values)
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(blob)})
        accessor = {"bufferView": len(self.views) - 1, "componentType": component,
                    "count": len(values), "type": kind}
        if normalized:
            accessor["normalized"] = True
        if minmax:
            accessor["min"] = [min(v[i] for v in values) for i in range(3)]
            accessor["max"] = [max(v[i] for v in values) for i in range(3)]
        self.accessors.append(accessor)
        self.data += blob
        return len(self.accessors) - 1


FLOOR_POSITIONS = [(-1.0, 0.0, -1.0), (1.0, 0.0, -1.0), (1.0, 0.0, 1.0), (-1.0, 0.0, 1.0)]
FLOOR_INDICES = [0, 2, 1, 0, 3, 2]  # counter-clockwise seen from +Y


def floor_primitive(buf, material=None, index_format=("H", U16), uv_u16=False, normals=True):
    prim = {"attributes": {"POSITION": buf.add("fff", FLOOR_POSITIONS, FLOAT, "VEC3",
                                               minmax=True)}}
    if normals:
        prim["attributes"]["NORMAL"] = buf.add("fff", [(0.0, 1.0, 0.0)] * 4, FLOAT, "VEC3")
    if uv_u16:
        prim["attributes"]["TEXCOORD_0"] = buf.add(
            "HH", [(0, 0), (65535, 0), (65535, 65535), (0, 65535)], U16, "VEC2",
            normalized=True)
    else:
        prim["attributes"]["TEXCOORD_0"] = buf.add(
            "ff", [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)], FLOAT, "VEC2")
    prim["indices"] = buf.add(index_format[0], FLOOR_INDICES, index_format[1], "SCALAR")
    if material is not None:
        prim["material"] = material
    return prim


def data_uri(data):
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode()


def document(buf, uri, **rest):
    doc = {"asset": {"version": "2.0", "generator": "volshadow tests/data/scenes/make_scenes.py"}}
    doc.update(rest)
    doc["buffers"] = [{"byteLength": len(buf.data)}]
    if uri is not None:
        doc["buffers"][0]["uri"] = uri
    doc["bufferViews"] = buf.views
    doc["accessors"] = buf.accessors
    return doc


def point_hierarchy(uri_for):
    """Point light two levels deep under a rotated, scaled root; camera under the root; a
    mirrored triangle without normals or material beside it. uri_for(data) gives the buffer
    uri (None for a .glb)."""
    buf = Buffer()
    floor = floor_primitive(buf, material=0)
    triangle = {"attributes": {"POSITION": buf.add(
        "fff", [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)], FLOAT, "VEC3",
        minmax=True)}}
    s = math.sqrt(0.5)
    doc = document(
        buf, uri_for(buf.data),
        extensionsUsed=["KHR_lights_punctual", "VOLSHADOW_medium"],
        extensions={
            "KHR_lights_punctual": {"lights": [
                {"type": "point", "color": [1.0, 0.5, 0.25], "intensity": 10.0, "range": 5.0}]},
            "VOLSHADOW_medium": {"sigmaS": [0.1, 0.2, 0.3], "sigmaA": [0.01, 0.02, 0.03],
                                 "g": 0.3},
        },
        scene=0,
        scenes=[{"nodes": [0, 5]}],
        nodes=[
            {"name": "root", "translation": [1.0, 2.0, 3.0], "rotation": [0.0, s, 0.0, s],
             "scale": [2.0, 2.0, 2.0], "children": [1, 2, 4]},
            {"name": "camera", "translation": [0.0, 0.0, 5.0], "camera": 0},
            {"name": "lamp-arm", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1],
             "children": [3]},
            {"name": "lamp", "translation": [0.0, 0.0, 1.0],
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"name": "floor", "translation": [0.0, -1.0, 0.0], "mesh": 0},
            {"name": "mirrored-triangle", "translation": [5.0, 0.0, 0.0],
             "scale": [-1.0, 1.0, 1.0], "mesh": 1},
        ],
        cameras=[{"type": "perspective",
                  "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 50.0, "aspectRatio": 1.5}}],
        meshes=[{"name": "floor", "primitives": [floor]},
                {"name": "triangle", "primitives": [triangle]}],
        materials=[{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.4, 1.0]}}],
    )
    return doc, buf.data


def spot_projector():
    """Spot light aimed straight down with a projector texture; the floor uses the same image
    as its base colour. External .bin and .png."""
    buf = Buffer()
    floor = floor_primitive(buf, material=0)
    s = math.sqrt(0.5)
    doc = document(
        buf, "spot_projector.bin",
        extensionsUsed=["KHR_lights_punctual", "VOLSHADOW_light_texture"],
        extensions={"KHR_lights_punctual": {"lights": [
            {"type": "spot", "intensity": 20.0,
             "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.5}}]}},
        scenes=[{"nodes": [0, 1, 2]}],
        nodes=[
            {"name": "camera", "translation": [0.0, 2.0, 6.0], "camera": 0},
            {"name": "spot", "translation": [0.0, 4.0, 0.0], "rotation": [-s, 0.0, 0.0, s],
             "extensions": {"KHR_lights_punctual": {"light": 0},
                            "VOLSHADOW_light_texture": {"texture": 0}}},
            {"name": "floor", "mesh": 0},
        ],
        cameras=[{"type": "perspective",
                  "perspective": {"yfov": 0.7, "znear": 0.05, "zfar": 30.0}}],
        meshes=[{"primitives": [floor]}],
        materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        samplers=[{"magFilter": 9728, "minFilter": 9728}],
        textures=[{"source": 0, "sampler": 0}],
        images=[{"uri": "tiny_2x2.png", "name": "tiny"}],
    )
    return doc, buf.data


def directional():
    """Directional light, a floor with uint8 indices, normalized uint16 uvs and no normals."""
    buf = Buffer()
    floor = floor_primitive(buf, index_format=("B", U8), uv_u16=True, normals=False)
    doc = document(
        buf, None,
        extensionsUsed=["KHR_lights_punctual", "VOLSHADOW_medium"],
        extensions={
            "KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": 3.0}]},
            "VOLSHADOW_medium": {"sigmaS": [0.05, 0.05, 0.05]},
        },
        scenes=[{"nodes": [0, 1, 2]}],
        nodes=[
            {"name": "camera", "translation": [0.0, 3.0, 8.0],
             "rotation": [math.sin(-0.15), 0.0, 0.0, math.cos(-0.15)], "camera": 0},
            {"name": "sun", "rotation": [-0.5, 0.0, 0.0, math.sqrt(0.75)],
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"name": "floor", "scale": [4.0, 1.0, 4.0], "mesh": 0},
        ],
        cameras=[{"type": "perspective",
                  "perspective": {"yfov": 1.0, "znear": 0.1, "zfar": 100.0}}],
        meshes=[{"primitives": [floor]}],
    )
    doc["buffers"][0]["uri"] = data_uri(buf.data)
    return doc, buf.data


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def box_primitive(buf, material, half=0.5):
    """A closed cube of side 2 * half about the origin: 24 vertices (flat normals), faces
    counter-clockwise seen from outside."""
    positions, normals, indices = [], [], []
    for n, u in [((1, 0, 0), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1)), ((0, 1, 0), (0, 0, 1)),
                 ((0, -1, 0), (1, 0, 0)), ((0, 0, 1), (1, 0, 0)), ((0, 0, -1), (0, 1, 0))]:
        v = cross(n, u)  # u x v = n, so (-,-) (+,-) (+,+) (-,+) runs counter-clockwise
        base = len(positions)
        for su, sv in [(-1, -1), (1, -1), (1, 1), (-1, 1)]:
            positions.append(tuple(float(half * (n[i] + su * u[i] + sv * v[i]))
                                   for i in range(3)))
            normals.append(tuple(float(c) for c in n))
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return {"attributes": {"POSITION": buf.add("fff", positions, FLOAT, "VEC3", minmax=True),
                           "NORMAL": buf.add("fff", normals, FLOAT, "VEC3")},
            "indices": buf.add("H", indices, U16, "SCALAR"), "material": material}


def box_on_plane():
    """A Khronos-sample-style model: a unit box standing on a 6 x 6 plane, two materials, and
    neither a camera, a light nor a medium (what volshadow must frame and light itself).
    Bounds x, z in [-3, 3], y in [0, 1]."""
    buf = Buffer()
    plane = floor_primitive(buf, material=0)
    box = box_primitive(buf, material=1)
    doc = document(
        buf, None,
        scenes=[{"nodes": [0, 1]}],
        nodes=[{"name": "plane", "scale": [3.0, 1.0, 3.0], "mesh": 0},
               {"name": "box", "translation": [0.0, 0.5, 0.0], "mesh": 1}],
        meshes=[{"name": "plane", "primitives": [plane]}, {"name": "box", "primitives": [box]}],
        materials=[{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1.0],
                                             "metallicFactor": 0.0}},
                   {"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.3, 0.2, 1.0],
                                             "metallicFactor": 0.0}}],
    )
    doc["buffers"][0]["uri"] = data_uri(buf.data)
    return doc


def three_lights():
    """No camera; three lights whose traversal order differs from both their node order and
    their definition order: scenes[0].nodes = [2, 1, 0, 3] visits the spot (nodes[2],
    lights[1]), then the point light (nodes[1], lights[2]), then the sun (nodes[0],
    lights[0]); a floor 4 x 4."""
    buf = Buffer()
    floor = floor_primitive(buf)
    s = math.sqrt(0.5)
    doc = document(
        buf, None,
        extensionsUsed=["KHR_lights_punctual"],
        extensions={"KHR_lights_punctual": {"lights": [
            {"type": "directional", "intensity": 2.0},
            {"type": "spot", "intensity": 30.0, "spot": {"outerConeAngle": 0.6}},
            {"type": "point", "intensity": 12.0, "color": [1.0, 0.8, 0.6]}]}},
        scenes=[{"nodes": [2, 1, 0, 3]}],
        nodes=[
            {"name": "sun", "rotation": [-0.5, 0.0, 0.0, math.sqrt(0.75)],
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"name": "lamp", "translation": [1.0, 2.0, 0.0],
             "extensions": {"KHR_lights_punctual": {"light": 2}}},
            {"name": "spot", "translation": [0.0, 3.0, 0.0], "rotation": [-s, 0.0, 0.0, s],
             "extensions": {"KHR_lights_punctual": {"light": 1}}},
            {"name": "floor", "scale": [2.0, 1.0, 2.0], "mesh": 0},
        ],
        meshes=[{"primitives": [floor]}],
    )
    doc["buffers"][0]["uri"] = data_uri(buf.data)
    return doc


def glb(doc, bin_data):
    text = pad4(json.dumps(doc, separators=(",", ":")).encode(), b" ")
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    if bin_data:
        bin_data = pad4(bin_data)
        body += struct.pack("<II", len(bin_data), 0x004E4942) + bin_data
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def write_json(path, doc):
    path.write_text(json.dumps(doc, indent=1) + "\n")


def main():
    CORPUS.mkdir(parents=True, exist_ok=True)
    (HERE / "tiny_2x2.png").write_bytes(TINY_PNG)

    point, point_bin = point_hierarchy(data_uri)
    write_json(HERE / "point_hierarchy.gltf", point)
    glb_doc, _ = point_hierarchy(lambda data: None)
    point_glb = glb(glb_doc, point_bin)
    (HERE / "point_hierarchy.glb").write_bytes(point_glb)

    spot, spot_bin = spot_projector()
    write_json(HERE / "spot_projector.gltf", spot)
    (HERE / "spot_projector.bin").write_bytes(spot_bin)

    sun, _ = directional()
    write_json(HERE / "directional.gltf", sun)

    # Files as most glTF assets are: without a camera, without a light, or with several.
    write_json(HERE / "box_on_plane.gltf", box_on_plane())
    write_json(HERE / "three_lights.gltf", three_lights())

    # Bad scenes that tests load from disk (most refusals are made in the tests themselves).
    cycle = json.loads(json.dumps(point))
    cycle["nodes"][0]["children"] = [1, 4]  # lamp-arm -> lamp -> lamp-arm, one parent each
    cycle["nodes"][3]["children"] = [2]
    write_json(HERE / "bad_node_cycle.gltf", cycle)
    no_zfar = json.loads(json.dumps(point))
    del no_zfar["cameras"][0]["perspective"]["zfar"]
    write_json(HERE / "bad_no_zfar.gltf", no_zfar)
    escape = json.loads(json.dumps(spot))
    escape["buffers"][0]["uri"] = "../scenes/spot_projector.bin"
    write_json(HERE / "bad_uri_escape.gltf", escape)
    (HERE / "bad_truncated.glb").write_bytes(point_glb[:len(point_glb) - 40])

    # The fuzz corpus: the good scenes (with the files they refer to, since the fuzzer resolves
    # external URIs inside the corpus folder) and small broken ones.
    write_json(CORPUS / "point_hierarchy.gltf", point)
    (CORPUS / "point_hierarchy.glb").write_bytes(point_glb)
    write_json(CORPUS / "spot_projector.gltf", spot)
    (CORPUS / "spot_projector.bin").write_bytes(spot_bin)
    (CORPUS / "tiny_2x2.png").write_bytes(TINY_PNG)
    write_json(CORPUS / "directional.gltf", sun)
    write_json(CORPUS / "bad_node_cycle.gltf", cycle)
    (CORPUS / "bad_truncated.glb").write_bytes(point_glb[:len(point_glb) - 40])
    (CORPUS / "bad_malformed.gltf").write_text('{"asset": {"version": "2.0"}, "nodes": [')
    (CORPUS / "bad_deep.gltf").write_text(
        '{"asset": {"version": "2.0"}, "extras": ' + "[" * 200 + "]" * 200 + "}")
    huge = json.loads(json.dumps(point))
    huge["accessors"][0]["count"] = 2**62
    write_json(CORPUS / "bad_huge_count.gltf", huge)
    bomb = json.loads(json.dumps(spot))
    bomb_png = bytearray(TINY_PNG)
    bomb_png[16:24] = struct.pack(">II", 100000, 100000)  # header claims 1e10 pixels
    bomb["images"][0] = {"uri": "data:image/png;base64," + base64.b64encode(bomb_png).decode()}
    write_json(CORPUS / "bad_image_bomb.gltf", bomb)
    bad_index = json.loads(json.dumps(point))
    bad_index["bufferViews"][0]["byteLength"] = 4096
    write_json(CORPUS / "bad_buffer_view.gltf", bad_index)


if __name__ == "__main__":
    main()
