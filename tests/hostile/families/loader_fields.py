"""Fields tinygltf skips or misreads when they are wrongly typed or out of range: each is an error naming
the field (exit 1); colours outside 0..1 are clamped with a warning and the model still drawn lit."""
import copy
import json

import gltf_fixtures as g
from case import Case

# Drawn on a background of a colour no model here has, so a black speckle on the model shows.
BACKGROUND, BACKGROUND_RGB = "0.2,0.4,0.6", (51, 102, 153)
LIT = (BACKGROUND_RGB, 0.05, 20)


def sparse_model():
    model = g.triangle_model()
    data = g.floats(g.TRIANGLE_POS) + bytes([1, 0, 0, 0]) + g.floats([0.5, 0.5, 0.0])
    model["buffers"] = [{"byteLength": len(data), "uri": g.data_uri(data)}]
    model["bufferViews"] += [{"buffer": 0, "byteOffset": 36, "byteLength": 4},
                             {"buffer": 0, "byteOffset": 40, "byteLength": 12}]
    model["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": 1, "componentType": 5121},
                                       "values": {"bufferView": 2}}
    return model


def coloured_model(colours):
    model = g.triangle_model()
    data = g.floats(g.TRIANGLE_POS) + g.floats(colours)
    model["buffers"] = [{"byteLength": len(data), "uri": g.data_uri(data)}]
    model["bufferViews"].append({"buffer": 0, "byteOffset": 36, "byteLength": 48})
    model["accessors"].append({"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC4"})
    model["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 1
    return model


def set_path(model, path, value):
    node = model
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


def cases(work):
    out = str(work / "out.png")
    o = ["-o", out, "--size", "160x120"]
    base = g.triangle_model()
    bad = [  # (name, the model to change, path, value, text the error must hold)
        ("accessor_byteOffset_negative", base, ("accessors", 0, "byteOffset"), -4, "accessors[0].byteOffset"),
        ("accessor_byteOffset_float", base, ("accessors", 0, "byteOffset"), 4.5, "accessors[0].byteOffset"),
        ("accessor_byteOffset_string", base, ("accessors", 0, "byteOffset"), "0", "accessors[0].byteOffset"),
        ("accessor_byteOffset_2_40", base, ("accessors", 0, "byteOffset"), 2 ** 40, "accessors[0].byteOffset"),
        ("accessor_count_negative", base, ("accessors", 0, "count"), -3, "accessors[0].count"),
        ("accessor_count_string", base, ("accessors", 0, "count"), "3", "accessors[0].count"),
        ("accessor_bufferView_negative", base, ("accessors", 0, "bufferView"), -1, "accessors[0].bufferView"),
        ("accessor_min_string", base, ("accessors", 0, "min"), "0,0,0", "accessors[0].min"),
        ("accessor_max_with_string", base, ("accessors", 0, "max"), [1, "1", 0], "accessors[0].max"),
        ("bufferView_byteStride_negative", base, ("bufferViews", 0, "byteStride"), -12, "bufferViews[0].byteStride"),
        ("bufferView_byteStride_2_40", base, ("bufferViews", 0, "byteStride"), 2 ** 40, "bufferViews[0].byteStride"),
        ("bufferView_byteOffset_negative", base, ("bufferViews", 0, "byteOffset"), -1, "bufferViews[0].byteOffset"),
        ("bufferView_byteLength_string", base, ("bufferViews", 0, "byteLength"), "36", "bufferViews[0].byteLength"),
        ("bufferView_byteLength_2_40", base, ("bufferViews", 0, "byteLength"), 2 ** 40, "bufferViews[0].byteLength"),
        ("bufferView_buffer_negative", base, ("bufferViews", 0, "buffer"), -1, "bufferViews[0].buffer"),
        ("buffer_byteLength_2_40", base, ("buffers", 0, "byteLength"), 2 ** 40, "buffers[0].byteLength"),
        ("buffer_byteLength_2_64", base, ("buffers", 0, "byteLength"), 2 ** 64 - 1, "buffers[0].byteLength"),
        ("buffer_byteLength_negative", base, ("buffers", 0, "byteLength"), -36, "buffers[0].byteLength"),
        ("node_matrix_string", base, ("nodes", 0, "matrix"), "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1", "nodes[0].matrix"),
        ("node_matrix_object", base, ("nodes", 0, "matrix"), {"a": 1}, "nodes[0].matrix"),
        ("node_matrix_with_null", base, ("nodes", 0, "matrix"), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, None],
         "nodes[0].matrix"),
        ("node_translation_string", base, ("nodes", 0, "translation"), "1,2,3", "nodes[0].translation"),
        ("node_rotation_bool", base, ("nodes", 0, "rotation"), True, "nodes[0].rotation"),
        ("node_scale_strings", base, ("nodes", 0, "scale"), ["1", "1", "1"], "nodes[0].scale"),
        ("node_weights_string", base, ("nodes", 0, "weights"), "0.5", "nodes[0].weights"),
        ("node_mesh_string", base, ("nodes", 0, "mesh"), "0", "nodes[0].mesh"),
        ("node_mesh_negative", base, ("nodes", 0, "mesh"), -1, "nodes[0].mesh"),
        ("primitive_indices_string", base, ("meshes", 0, "primitives", 0, "indices"), "0",
         "meshes[0].primitives[0].indices"),
        ("primitive_mode_float", base, ("meshes", 0, "primitives", 0, "mode"), 4.0001, "meshes[0].primitives[0].mode"),
        ("attribute_string", base, ("meshes", 0, "primitives", 0, "attributes", "POSITION"), "0",
         "meshes[0].primitives[0].attributes.POSITION"),
        ("mesh_weights_string", base, ("meshes", 0, "weights"), "1", "meshes[0].weights"),
        ("sparse_values_byteOffset_2_40", sparse_model(), ("accessors", 0, "sparse", "values", "byteOffset"), 2 ** 40,
         "sparse.values.byteOffset"),
        ("sparse_indices_byteOffset_negative", sparse_model(), ("accessors", 0, "sparse", "indices", "byteOffset"), -4,
         "sparse.indices.byteOffset"),
        ("sparse_count_string", sparse_model(), ("accessors", 0, "sparse", "count"), "1", "sparse.count"),
        ("base_color_factor_string", g.triangle_model(textured=True),
         ("materials", 0, "pbrMetallicRoughness", "baseColorFactor"), "red", "baseColorFactor"),
        ("texture_index_negative", g.triangle_model(textured=True),
         ("materials", 0, "pbrMetallicRoughness", "baseColorTexture", "index"), -1, "baseColorTexture.index"),
    ]
    result = []
    for i, (name, model, path, value, field) in enumerate(bad):
        m = copy.deepcopy(model)
        if m.get("images") == []:
            m["images"] = [{"uri": g.data_uri(g.png_bytes(4, 4), "image/png")}]
        set_path(m, path, value)
        file = g.write_gltf(work / (name + ".gltf"), m)
        result.append(Case(name, [file] + o, 1, names=name + ".gltf", reason=field, output=out,
                           editor_args=[file] if i % 6 == 0 else None))
    # The same checks read a GLB's JSON chunk.
    for name, path, value, field in (("glb_accessor_byteOffset_negative", ("accessors", 0, "byteOffset"), -4,
                                      "accessors[0].byteOffset"),
                                     ("glb_node_matrix_string", ("nodes", 0, "matrix"), "identity", "nodes[0].matrix")):
        m = copy.deepcopy(base)
        set_path(m, path, value)
        file = work / (name + ".glb")
        file.write_bytes(g.glb_bytes(json.dumps(m)))
        result.append(Case(name, [str(file)] + o, 1, names=file.name, reason=field, output=out))
    # Colours outside 0..1: clamped, with a warning, and still drawn (not pure black where any part is left).
    colour_cases = {
        "base_color_factor_negative": ("factor", [-1.0, 0.8, 0.6, 1.0]),
        "base_color_factor_above_one": ("factor", [4.0, 2.0, 1.5, 1.0]),
        "base_color_factor_huge_negative": ("factor", [-1e30, 1.0, -1e30, 1.0]),
        "color_0_negative": ("colour", [-1.0, 0.5, 0.5, 1.0] * 3),
        "color_0_mixed": ("colour", [-5.0, -5.0, 0.9, 1.0, 2.0, 0.5, 0.5, 1.0, 0.3, -0.1, 0.6, 1.0]),
        "color_0_above_one": ("colour", [3.0, 3.0, 3.0, 1.0] * 3),
    }
    for i, (name, (kind, values)) in enumerate(colour_cases.items()):
        if kind == "factor":
            m = g.triangle_model()
            m["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": values}}]
            m["meshes"][0]["primitives"][0]["material"] = 0
        else:
            m = coloured_model(values)
        file = g.write_gltf(work / (name + ".gltf"), m)
        result.append(Case(name, [file] + o + ["--light-dir", "0,0,-1", "--background", BACKGROUND], 0, output=out,
                           lit=(BACKGROUND_RGB, 0.05, 10), warnings=("clamped",),
                           editor_args=[file] if i == 0 else None))
    # A sparse accessor at an in-range offset still loads: the checks refuse only what is wrong.
    file = g.write_gltf(work / "sparse_ok.gltf", sparse_model())
    result.append(Case("sparse_ok", [file] + o + ["--background", BACKGROUND], 0, output=out, lit=LIT))
    return result
