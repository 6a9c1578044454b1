"""The load budget: small files that declare gigabytes of texture, vertices or triangles are refused from
the declared sizes before anything is allocated (exit 1 naming the file, what is over and the limit); huge
textures are decoded reduced; the budget can be raised by option and by setting."""
import json
import struct

import gltf_fixtures as g
from case import Case

IMPLICIT = (1 << 26) // 12  # VEC3 FLOAT elements of a 64 MiB accessor without a bufferView


def implicit_zero_model(primitives, shared=True):
    """`primitives` primitives whose POSITION is an accessor without a bufferView (implicitly zeros)."""
    model = g.triangle_model()
    count = 1 if shared else primitives
    model["accessors"] = [{"componentType": 5126, "count": IMPLICIT, "type": "VEC3", "min": [0, 0, 0],
                           "max": [0, 0, 0]} for _ in range(count)]
    model["meshes"] = [{"primitives": [{"attributes": {"POSITION": 0 if shared else p}}
                                       for p in range(primitives)]}]
    model.pop("bufferViews")
    model.pop("buffers")
    return model


def instanced_model(instances, triangles, flat=False, side=50.0, spread=False):
    """`instances` nodes of one mesh of `triangles` triangles (indexed, 3 vertices), by default so large
    that each fills the screen; `spread` puts the instances on a grid, each a few pixels wide."""
    data = g.floats([-side, -side, 0.0, side, -side, 0.0, 0.0, side, 0.0])
    data += struct.pack("<%dH" % (3 * triangles), *([0, 1, 2] * triangles))
    model = g.triangle_model()
    model["accessors"].append({"bufferView": 1, "componentType": 5123, "count": 3 * triangles, "type": "SCALAR"})
    model["bufferViews"].append({"buffer": 0, "byteOffset": 36, "byteLength": 6 * triangles})
    model["buffers"] = [{"byteLength": len(data), "uri": g.data_uri(data)}]
    model["meshes"][0]["primitives"][0]["indices"] = 1
    meshes = [{"mesh": 0, "translation": [float(i % 100), float(i // 100), 0.0]} if spread else {"mesh": 0}
              for i in range(instances)]
    if flat:
        model["nodes"] = meshes
        model["scenes"] = [{"nodes": list(range(instances))}]
    else:  # under a group node, as a scene graph would have them
        model["nodes"] = [{"children": list(range(1, instances + 1))}] + meshes
    return model


def shared_index_model(primitives, indices):
    """`primitives` primitives sharing one index accessor of `indices` UNSIGNED_BYTE indices."""
    data = g.floats(g.TRIANGLE_POS) + bytes([0, 1, 2]) * (indices // 3)
    model = g.triangle_model()
    model["accessors"].append({"bufferView": 1, "componentType": 5121, "count": indices // 3 * 3,
                               "type": "SCALAR"})
    model["bufferViews"].append({"buffer": 0, "byteOffset": 36, "byteLength": len(data) - 36})
    model["buffers"] = [{"byteLength": len(data), "uri": "indices.bin"}]
    model["meshes"] = [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1} for _ in range(primitives)]}]
    return model, data


def morph_model(nodes, vertices):
    """`nodes` nodes showing one morphed mesh of `vertices` vertices, each at weights of its own."""
    model = implicit_zero_model(1)
    model["accessors"][0]["count"] = vertices
    model["accessors"].append({"componentType": 5126, "count": vertices, "type": "VEC3"})
    model["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 1}]
    model["meshes"][0]["weights"] = [0.0]
    model["nodes"] = [{"mesh": 0, "weights": [0.001 * (i + 1)]} for i in range(nodes)]
    model["scenes"] = [{"nodes": list(range(nodes))}]
    return model


def textures_model(count, uri):
    model = g.triangle_model(textured=True)
    model["images"] = [{"uri": uri} for _ in range(count)]
    model["textures"] = [{"source": i} for i in range(count)]
    return model


def cases(work):
    out = str(work / "out.png")
    o = ["-o", out, "--size", "160x120"]
    result = []

    def add(name, model, expect, reason=None, extra=(), editor=False, max_seconds=60, max_mb=2048, warnings=()):
        path = g.write_gltf(work / (name + ".gltf"), model)
        result.append(Case(name, [path] + o + list(extra), expect, names=name + ".gltf", reason=reason,
                           output=out, editor_args=[path] + list(extra) if editor else None,
                           max_seconds=max_seconds, max_mb=max_mb, warnings=warnings))

    # Implicitly zero accessors shared by primitives: 64 MiB of vertices each.
    for n in (2, 3, 40, 1000):
        add("implicit_shared_%d" % n, implicit_zero_model(n), 1, reason="vertex count", editor=n == 40)
    add("implicit_separate_40", implicit_zero_model(40, shared=False), 1, reason="vertex count")
    add("implicit_one", implicit_zero_model(1), 0, max_seconds=60)
    add("implicit_two_under_raised_budget_refused_by_lower", implicit_zero_model(1), 1, reason="--max-vertices",
        extra=["--max-vertices", "1000000"])
    # Instancing: 20,000 instances of 5,000 full-screen triangles, and other shapes of the same.
    add("instances_20000_of_5000", instanced_model(20000, 5000), 1, reason="drawn a frame", editor=True)
    add("instances_20000_of_5000_flat", instanced_model(20000, 5000, flat=True), 1, reason="drawn a frame")
    add("instances_7000_of_5000", instanced_model(7000, 5000), 1, reason="drawn a frame")
    add("instances_200_of_5000_limit_lowered", instanced_model(200, 5000), 1, reason="--max-drawn-triangles",
        extra=["--max-drawn-triangles", "500000"])
    add("instances_20_of_5000", instanced_model(20, 5000), 0)
    # Triangles: one index list shared by many primitives.
    for n in (9, 100):
        model, data = shared_index_model(n, 3000000)
        (work / "indices.bin").write_bytes(data)
        add("shared_indices_%d_primitives" % n, model, 1, reason="triangle count", editor=n == 100)
    # Morphing: every node at weights of its own makes a copy of the mesh.
    add("morph_copies_3000_of_5000", morph_model(3000, 5000), 1, reason="vertex count", editor=True)
    # (100 vertices of TRIANGLES: the last one is dropped, with a warning.)
    add("morph_copies_4_of_100", morph_model(4, 100), 0, warnings=("is not a multiple of 3; the rest is dropped",))
    # Textures: six 16384x16384 PNGs of 1 MB each decode at 1/4 (64 MB each), within the budget and quickly;
    # nine go over it, and a lowered budget refuses one.
    (work / "huge.png").write_bytes(g.png_bytes(16384, 16384))
    (work / "huge.jpg").write_bytes(g.jpeg_bytes(16384, 16384))
    # (Not in the editor: it loads on its main thread, still busy when the runner ends a case that loads.)
    add("six_16384_pngs", textures_model(6, "huge.png"), 0, max_mb=1536, warnings=("decoded at 1/4 size",))
    add("nine_16384_pngs", textures_model(9, "huge.png"), 1, reason="texture budget", max_seconds=60)
    add("nine_16384_jpegs", textures_model(9, "huge.jpg"), 1, reason="texture budget", editor=True)
    add("one_png_lowered_budget", textures_model(1, "huge.png"), 1, reason="--max-texture-mb",
        extra=["--max-texture-mb", "16"])
    # The budget as a setting, from a settings file, lowered and raised.
    low = work / "low_budget.json"
    low.write_text(json.dumps({"load": {"vertices": 2}}))
    # (Not in the editor: it opens its first model before it reads --settings.)
    add("settings_lower_vertices", g.triangle_model(), 1, reason="load.vertices", extra=["--settings", str(low)])
    high = work / "high_budget.json"
    high.write_text(json.dumps({"load": {"drawnTriangles": 40000000}}))
    add("settings_raise_drawn", instanced_model(7000, 5000, side=0.001, spread=True), 0,
        extra=["--settings", str(high)], max_seconds=60)
    bad = work / "bad_budget.json"
    bad.write_text(json.dumps({"load": {"textureMB": 0}}))
    result.append(Case("settings_budget_zero", ["builtin:cube", "--settings", str(bad)] + o, 1,
                       names="bad_budget.json", reason="load.textureMB", output=out))
    result.append(Case("option_budget_negative", ["builtin:cube", "--max-vertices", "-5"] + o, 2, output=out))
    return result
