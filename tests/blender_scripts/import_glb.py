"""Run inside Blender: import a GLB with the importer's defaults and report what it made.

blender -b --factory-startup --python import_glb.py -- CLIP.glb OUT.json FPS TIME [TIME ...]

The scene's frame rate is set to FPS first so that keys land on whole frames.
Writes {"objects": {name: type}, "parents": {...}, "actions": {name: [a, b]},
"frame_range": [a, b], "positions": {time: {object: [x, y, z]}}} (Blender world space).
"""
import json
import sys

import bpy
import numpy as np

# Blender 3.4's glTF importer still uses numpy aliases that numpy 1.24 removed
# (np.bool in gltf2_blender_mesh.py); Debian's Blender runs on numpy 1.24.
for _alias, _type in (("bool", bool), ("int", int), ("float", float), ("object", object), ("str", str)):
    if _alias not in np.__dict__:
        setattr(np, _alias, _type)

argv = sys.argv[sys.argv.index("--") + 1:]
path, out, fps = argv[0], argv[1], float(argv[2])
times = [float(t) for t in argv[3:]]

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = int(round(fps))
scene.render.fps_base = 1.0
res = bpy.ops.import_scene.gltf(filepath=path)
assert res == {"FINISHED"}, res
objs = list(scene.objects)
actions = {a.name: list(a.frame_range) for a in bpy.data.actions}
lo = min(r[0] for r in actions.values())
hi = max(r[1] for r in actions.values())
positions = {}
for t in times:
    frame = lo + t * fps
    whole = int(frame)
    scene.frame_set(whole, subframe=frame - whole)
    positions[t] = {o.name: list(o.matrix_world.translation) for o in objs}
report = {
    "objects": {o.name: o.type for o in objs},
    "parents": {o.name: (o.parent.name if o.parent else None) for o in objs},
    "animated": sorted(o.name for o in objs if o.animation_data and o.animation_data.action),
    "actions": actions,
    "frame_range": [lo, hi],
    "positions": positions,
}
with open(out, "w") as fh:
    json.dump(report, fh)
