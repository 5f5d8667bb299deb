#!/usr/bin/env python3
"""Writes the fuzz seed corpus (tests/fuzz/corpus/) from assets/: small,
self-contained files (external buffers and images inlined as data URIs, since
the fuzz target resolves no files). Run from the repository root; the output
is committed, so this only needs rerunning when the seeds should change."""
import base64, json, pathlib, shutil, struct

root = pathlib.Path(__file__).resolve().parents[2]
gltf_out = root / "tests/fuzz/corpus/gltf"
scene_out = root / "tests/fuzz/corpus/scene_file"

def inline(src: pathlib.Path, dst: pathlib.Path):
    doc = json.loads(src.read_text())
    for key, mime in (("buffers", "application/octet-stream"), ("images", None)):
        for item in doc.get(key, []):
            uri = item.get("uri")
            if uri and not uri.startswith("data:"):
                data = (src.parent / uri).read_bytes()
                m = mime or ("image/png" if uri.endswith(".png") else "image/jpeg")
                item["uri"] = f"data:{m};base64," + base64.b64encode(data).decode()
    dst.write_text(json.dumps(doc, separators=(",", ":")))

# Real files: a GLB, glTFs with materials, textures, samplers, cameras.
shutil.copy(root / "assets/gltf/Box/glTF-Binary/Box.glb", gltf_out / "box.glb")
shutil.copy(root / "assets/gltf/KenneyCityBuilder/pavement.glb", gltf_out / "pavement.glb")
inline(root / "assets/gltf/Box/glTF/Box.gltf", gltf_out / "box.gltf")
inline(root / "assets/gltf/BoxTextured/glTF/BoxTextured.gltf", gltf_out / "box_textured.gltf")

# Synthetic: one triangle using the features the real files lack (sparse
# accessors, interleaved strides, u8 indices, TEXCOORD_1, GPU instancing,
# texture transform, a node hierarchy with TRS and a matrix).
pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
uv = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
idx = struct.pack("<4B", 0, 1, 2, 0)
sparse_idx = struct.pack("<I", 1)
sparse_val = struct.pack("<3f", 2, 0, 0)
inst = struct.pack("<6f", 0, 0, 0, 3, 0, 0)
bin_ = pos + uv + idx + sparse_idx + sparse_val + inst
views = [(0, 36, 12), (36, 24, 8), (60, 4, None), (64, 4, None), (68, 12, None), (80, 24, None)]
doc = {
    "asset": {"version": "2.0"},
    "extensionsUsed": ["EXT_mesh_gpu_instancing", "KHR_texture_transform", "KHR_materials_emissive_strength"],
    "buffers": [{"byteLength": len(bin_), "uri": "data:application/octet-stream;base64," + base64.b64encode(bin_).decode()}],
    "bufferViews": [dict({"buffer": 0, "byteOffset": o, "byteLength": n}, **({"byteStride": s} if s else {})) for o, n, s in views],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0],
         "sparse": {"count": 1, "indices": {"bufferView": 3, "componentType": 5125}, "values": {"bufferView": 4}}},
        {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
        {"bufferView": 2, "componentType": 5121, "count": 3, "type": "SCALAR"},
        {"bufferView": 5, "componentType": 5126, "count": 2, "type": "VEC3"},
    ],
    "materials": [{"name": "m", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.2, 1], "metallicFactor": 0},
                   "emissiveFactor": [1, 1, 1], "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True,
                   "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2}}}],
    "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "TEXCOORD_1": 1},
                                                "indices": 2, "material": 0, "mode": 4}]}],
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100, "aspectRatio": 1.5}}],
    "nodes": [{"children": [1, 2], "translation": [1, 2, 3], "rotation": [0, 0.7071, 0, 0.7071], "scale": [1, 2, 1]},
              {"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1]},
              {"mesh": 0, "camera": 0, "extensions": {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": 3}}}}],
    "scenes": [{"nodes": [0]}],
    "scene": 0,
}
(gltf_out / "features.gltf").write_text(json.dumps(doc, separators=(",", ":")))

# Scene files: the example (with only the small Box model, so each run is
# fast) and a minimal one.
example = json.loads((root / "assets/scenes/example.json").read_text())
box = "../gltf/Box/glTF-Binary/Box.glb"
example["models"] = {"truck": box, "road": box, "house": box}
(scene_out / "example.json").write_text(json.dumps(example, indent=1))
minimal = {"skyglass_scene": 1, "models": {"box": box}, "instances": [{"model": "box"}],
           "views": [{"name": "v", "position": [0, 0, 5], "look_at": [0, 0, 0]}],
           "sun": {"direction": [0, 1, 0]}, "exposure": 12}
(scene_out / "minimal.json").write_text(json.dumps(minimal))
