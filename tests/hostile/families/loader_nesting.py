"""Deeply nested JSON: bounded before tinygltf (which converts values recursively) sees it, in every
place a value may nest, in .gltf and in a GLB's JSON chunk; brackets inside strings do not count."""
import json

import gltf_fixtures as g
from case import Case

LIMIT = 512  # the loader's kMaxJsonDepth
# Drawn on a background of a colour the model has not, so a black speckle on it shows.
BACKGROUND, LIT = ["--background", "0.2,0.4,0.6"], ((51, 102, 153), 0.05, 20)


def nested(depth, opener="[", closer="]", leaf="0"):
    if opener == "{":
        return '{"a":' * depth + leaf + "}" * depth
    return opener * depth + leaf + closer * depth


def with_value(where, value_text):
    """The triangle model's JSON text with `value_text` placed at `where`."""
    model = g.triangle_model()
    marker = "__NESTED__"
    if where == "extras":
        model["extras"] = marker
    elif where == "asset_extras":
        model["asset"]["extras"] = marker
    elif where == "extensions":
        model["extensions"] = {"EXT_deep": marker}
    elif where == "node_extras":
        model["nodes"][0]["extras"] = marker
    elif where == "accessor_extras":
        model["accessors"][0]["extras"] = marker
    elif where == "material_extensions":
        model["materials"] = [{"extensions": {"EXT_deep": marker}}]
        model["meshes"][0]["primitives"][0]["material"] = 0
    elif where == "unknown_key":
        model["somethingElse"] = marker
    return json.dumps(model).replace('"%s"' % marker, value_text)


def cases(work):
    result = []
    places = ["extras", "asset_extras", "extensions", "node_extras", "accessor_extras", "material_extensions",
              "unknown_key"]
    for place in places:
        for kind, (o, c) in (("arrays", ("[", "]")), ("objects", ("{", "}"))):
            for depth in (600, 15000):
                name = "%s_%s_%d" % (place, kind, depth)
                path = work / (name + ".gltf")
                path.write_text(with_value(place, nested(depth, o, c)))
                result.append(Case(name, [str(path), "-o", str(work / "out.png")], 1, names=path.name,
                                   reason="deeper than %d" % LIMIT, output=str(work / "out.png"),
                                   editor_args=[str(path)] if depth == 15000 and kind == "arrays" else None))
    # Mixed arrays and objects, 100000 deep, and an unterminated one (the scan stops at the bound).
    mixed = '[{"a":' * 50000 + "0" + "}]" * 50000
    (work / "mixed_100000.gltf").write_text(with_value("extras", mixed))
    (work / "unterminated.gltf").write_text(with_value("extras", "[" * 20000))
    for name in ("mixed_100000", "unterminated"):
        result.append(Case(name, [str(work / (name + ".gltf")), "-o", str(work / "out.png")], 1,
                           names=name + ".gltf", reason="deeper than", output=str(work / "out.png")))
    # The same in a GLB's JSON chunk.
    for depth in (600, 15000):
        name = "glb_extras_%d" % depth
        path = work / (name + ".glb")
        path.write_bytes(g.glb_bytes(with_value("extras", nested(depth))))
        result.append(Case(name, [str(path), "-o", str(work / "out.png")], 1, names=path.name,
                           reason="deeper than %d" % LIMIT, output=str(work / "out.png"),
                           editor_args=[str(path)] if depth == 15000 else None))
    # Within the bound, and brackets inside strings (with escaped quotes) that a naive count would see.
    ok = [("depth_400", nested(400)),
          ("brackets_in_string", json.dumps("[" * 20000 + "{" * 20000)),
          ("escaped_quotes_in_string", json.dumps('\\"[' * 5000 + '"{' * 5000)),
          ("many_shallow", "[" + ",".join(["[[[0]]]"] * 20000) + "]")]
    for name, value in ok:
        path = work / (name + ".gltf")
        path.write_text(with_value("extras", value))
        result.append(Case(name, [str(path), "-o", str(work / "ok.png"), "--size", "160x120"] + BACKGROUND, 0,
                           output=str(work / "ok.png"), lit=LIT,
                           editor_args=[str(path)] if name == "brackets_in_string" else None))
    glb = work / "glb_depth_400.glb"
    glb.write_bytes(g.glb_bytes(with_value("extras", nested(400))))
    result.append(Case("glb_depth_400", [str(glb), "-o", str(work / "ok.png"), "--size", "160x120"] + BACKGROUND,
                       0, output=str(work / "ok.png"), lit=LIT))
    return result
