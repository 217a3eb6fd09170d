# Imports a glTF/GLB with Debian's Blender 3.4 in background mode and prints, as one JSON line,
# what an animator would find: each armature, its bone count, its action and the meshes under it.
#   blender -b --python tests/blender/import_gltf.py -- FILE.glb
# Blender 3.4's add-ons predate numpy 1.24 and Python 3.11: `numpy.bool` is restored and the
# file mode 'rU' read as 'r' before the importer runs.
import builtins
import json
import sys

import numpy

numpy.bool = bool
_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    if isinstance(mode, str):
        mode = mode.replace("rU", "r")
    return _open(file, mode, *args, **kwargs)


builtins.open = _open_without_u

import bpy  # noqa: E402

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
armatures = []
for obj in bpy.data.objects:
    if obj.type != "ARMATURE":
        continue
    action = obj.animation_data.action if obj.animation_data else None
    meshes = [c for c in obj.children if c.type == "MESH"]
    colors = [list(m.active_material.diffuse_color)[:3] for m in meshes if m.active_material]
    armatures.append({"name": obj.name, "bones": len(obj.data.bones),
                      "action": action.name if action else None,
                      "fcurves": len(action.fcurves) if action else 0,
                      "meshes": [m.name for m in meshes], "colors": colors})
print("BLENDER-REPORT " + json.dumps({"armatures": armatures}), flush=True)
