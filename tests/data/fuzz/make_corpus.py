#!/usr/bin/env python3
"""Writes the hostile inputs of issue #39 as fuzz seeds (tests/data/fuzz/gltf, tests/data/fuzz/hdr): each case the
second hostile round found, as a small file. scripts/fuzz.sh seeds fuzz_gltf and fuzz_hdr with them, and
tests/unit/asset/fuzz_corpus_test.cpp replays each through the importer, expecting its message.
Run from the project root: python3 tests/data/fuzz/make_corpus.py"""
import base64, copy, json, os, struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)))
GLTF, HDR = os.path.join(OUT, "gltf"), os.path.join(OUT, "hdr")

POSITIONS = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
INDICES = struct.pack("<4H", 0, 1, 2, 0)


def uri(data):
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode()


def triangle(extra=b""):
    """One triangle (44 bytes of positions and indices), `extra` appended to its buffer from byte 44."""
    data = POSITIONS + INDICES + extra
    return {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "buffers": [{"byteLength": len(data), "uri": uri(data)}],
    }


def animated(times, values, path="translation", interpolation="LINEAR", width=3):
    """The triangle moved by one channel: key times and values (floats) after the triangle's bytes."""
    extra = struct.pack("<%df" % len(times), *times) + struct.pack("<%df" % len(values), *values)
    d = triangle(extra)
    d["bufferViews"] += [{"buffer": 0, "byteOffset": 44, "byteLength": 4 * len(times)},
                         {"buffer": 0, "byteOffset": 44 + 4 * len(times), "byteLength": 4 * len(values)}]
    d["accessors"] += [{"bufferView": 2, "componentType": 5126, "count": len(times), "type": "SCALAR"},
                       {"bufferView": 3, "componentType": 5126, "count": len(values) // width, "type": {3: "VEC3", 4: "VEC4"}[width]}]
    d["animations"] = [{"channels": [{"sampler": 0, "target": {"node": 0, "path": path}}],
                        "samplers": [{"input": 2, "output": 3, "interpolation": interpolation}]}]
    return d


def textured(image):
    d = triangle()
    d["materials"] = [{"name": "skin", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    d["meshes"][0]["primitives"][0]["material"] = 0
    d["textures"] = [{"source": 0}]
    d["images"] = [image]
    return d


def write(name, document, text=None):
    with open(os.path.join(GLTF, name), "w" if text is None or isinstance(text, str) else "wb") as f:
        f.write(text if text is not None else json.dumps(document, indent=1))


def main():
    os.makedirs(GLTF, exist_ok=True)
    os.makedirs(HDR, exist_ok=True)
    d = textured({"uri": "t.png"})
    d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {"KHR_texture_transform": {"offset": [1]}}
    d["extensionsUsed"] = ["KHR_texture_transform"]
    write("case01_texture_transform_offset_of_one_number.gltf", d)

    # A valid skin without inverseBindMatrices (identity): Assimp crashed on it.
    d = triangle(struct.pack("<12B", 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0) + struct.pack("<12f", 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0))
    d["nodes"] = [{"mesh": 0, "skin": 0}, {"name": "joint"}]
    d["scenes"][0]["nodes"] = [0, 1]
    d["skins"] = [{"joints": [1]}]
    d["bufferViews"] += [{"buffer": 0, "byteOffset": 44, "byteLength": 12}, {"buffer": 0, "byteOffset": 56, "byteLength": 48}]
    d["accessors"] += [{"bufferView": 2, "componentType": 5121, "count": 3, "type": "VEC4"},
                       {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC4"}]
    d["meshes"][0]["primitives"][0]["attributes"].update({"JOINTS_0": 2, "WEIGHTS_0": 3})
    write("case02_skin_without_inverse_bind_matrices.gltf", d)

    d = triangle()
    d["nodes"] = [{"children": [i + 1]} for i in range(1001)] + [{"mesh": 0}]
    write("case03_node_chain_1002_deep.gltf", d)

    write("case04_cubicspline_with_one_value_per_key.gltf", animated([0, 1], [0, 0, 0, 1, 0, 0], interpolation="CUBICSPLINE"))

    d = triangle()
    d["buffers"].append({"byteLength": 5 * 1024 ** 3, "uri": "huge.bin"})
    write("case08_buffer_of_5_gib.gltf", d)

    d = triangle()
    d["buffers"].append({"byteLength": 4, "uri": "..\\secret.bin"})
    write("case10_backslash_uri_out_of_the_folder.gltf", d)

    # Sparse substitution writing index 7 into a 3-vertex triangle.
    d = triangle(struct.pack("<2H", 2, 7))
    d["bufferViews"] += [{"buffer": 0, "byteOffset": 44, "byteLength": 2}, {"buffer": 0, "byteOffset": 46, "byteLength": 2}]
    d["accessors"][1]["sparse"] = {"count": 1, "indices": {"bufferView": 2, "componentType": 5123}, "values": {"bufferView": 3}}
    write("case11_sparse_index_out_of_range.gltf", d)

    d = triangle()
    d["buffers"][0]["uri"] = d["buffers"][0]["uri"][:50] + "!!" + d["buffers"][0]["uri"][50:]
    write("case11_base64_with_junk.gltf", d)

    text = json.dumps(triangle()).replace('"scene": 0,', '"scene": 0, "scene": 1,')
    write("case11_duplicate_keys.gltf", None, text)

    d = triangle()
    d["nodes"].append({"scale": [0, 0, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})
    d["scenes"][0]["nodes"] = [0, 1]
    d["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": 3}]}}
    d["extensionsUsed"] = ["KHR_lights_punctual"]
    write("case12_directional_light_on_a_zero_scale_node.gltf", d)

    write("case13_nan_translation_key.gltf", animated([0, 1], [0, 0, 0, float("nan"), 0, 0]))

    d = triangle()
    d["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 0}}})
    d["scenes"][0]["nodes"] = [0, 1]
    d["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "spot", "intensity": -5, "color": [1, -1, 0],
                                                           "spot": {"innerConeAngle": -1, "outerConeAngle": 0.5}}]}}
    d["extensionsUsed"] = ["KHR_lights_punctual"]
    write("case17_negative_light.gltf", d)

    d = triangle()
    d["nodes"][0]["matrix"] = [1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    write("case19_shear_matrix.gltf", d)
    d = triangle()
    d["nodes"][0]["rotation"] = [0, 0, 0, 0]
    write("case19_zero_rotation.gltf", d)
    d = triangle()
    d["asset"]["minVersion"] = "3.0"
    write("case19_min_version_3.gltf", d)
    d = textured({"uri": "t.png"})
    d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 5
    write("case19_texture_index_into_nothing.gltf", d)
    write("case19_nan_key_time.gltf", animated([0, float("nan")], [0, 0, 0, 1, 0, 0]))

    write("case20_missing_texture.gltf", textured({"uri": "missing.png"}))

    write("case22_byte_order_mark.gltf", None, "\ufeff" + json.dumps(triangle()))
    d = triangle()
    d["meshes"][0]["primitives"][0]["mode"] = 5
    d["accessors"][1]["count"] = 1
    write("case22_strip_of_one_index.gltf", d)
    write("case22_key_times_decreasing.gltf", animated([0, 2, 1], [0, 0, 0, 1, 0, 0, 2, 0, 0]))
    d = triangle()
    d["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 10, "zfar": 1}}]
    d["nodes"].append({"camera": 0})
    d["scenes"][0]["nodes"] = [0, 1]
    write("case22_zfar_before_znear.gltf", d)
    # Session 20's fuzz_gltf find: the default scene has no nodes while another has them (Assimp 5.2 crashed on it).
    d = triangle()
    d["scenes"] = [{}, {"name": "full", "nodes": [0]}]
    write("case36_default_scene_without_nodes.gltf", d)
    # A .glb whose JSON chunk is not padded to 4 bytes, the binary chunk straight after it.
    d = triangle()
    del d["buffers"][0]["uri"]
    body = json.dumps(d).encode()
    while len(body) % 4 != 1:
        body += b" "
    binary = POSITIONS + INDICES
    glb = b"glTF" + struct.pack("<II", 2, 12 + 8 + len(body) + 8 + len(binary)) + struct.pack("<I", len(body)) + b"JSON" + body
    glb += struct.pack("<I", len(binary)) + b"BIN\0" + binary
    write("case22_glb_json_chunk_unpadded.glb", None, glb)

    # Radiance files: run-length and flat scanlines mixed (valid; stb_image misread it), and two broken ones.
    def rle(row):
        out = bytes([2, 2, len(row) >> 8, len(row) & 255])
        for c in range(4):
            out += bytes([128 + len(row), row[0][c]])  # one run of the whole scanline (widths up to 127)
        return out
    header = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 16\n"
    grey = [(128, 128, 128, 129)] * 16
    mixed = header + rle(grey) + bytes(sum(grey, ())) + rle(grey) + bytes(sum(grey, ()))
    for name, data in [("case14_flat_and_run_length_scanlines_mixed.hdr", mixed), ("truncated_scanline.hdr", mixed[:-10]),
                       ("run_past_the_scanline.hdr", header + bytes([2, 2, 0, 16, 128 + 20, 1]) + bytes(60))]:
        with open(os.path.join(HDR, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
