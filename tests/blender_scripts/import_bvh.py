"""Run inside Blender: import a BVH with the importer's defaults and report what it made.

blender -b --factory-startup --python import_bvh.py -- CLIP.bvh OUT.json FRAME [FRAME ...]

Writes {"bones": [...], "parents": {...}, "frame_range": [a, b], "fps": n,
"heads": {frame: {bone: [x, y, z]}}} with bone heads in Blender world space.
"""
import builtins
import json
import sys

import bpy

# Blender 3.4's BVH importer opens files with mode "rU", which Python 3.11 rejects.
_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    if isinstance(mode, str) and "U" in mode:
        mode = mode.replace("U", "") or "r"
    return _open(file, mode, *args, **kwargs)


builtins.open = _open_without_u

argv = sys.argv[sys.argv.index("--") + 1:]
path, out = argv[0], argv[1]
frames = [int(f) for f in argv[2:]]

bpy.ops.wm.read_factory_settings(use_empty=True)
res = bpy.ops.import_anim.bvh(filepath=path, frame_start=1, use_fps_scale=False, update_scene_fps=True,
                              update_scene_duration=True)
assert res == {"FINISHED"}, res
arm = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"][0]
action = arm.animation_data.action
scene = bpy.context.scene
heads = {}
for f in frames:
    scene.frame_set(f)
    heads[f] = {pb.name: list(arm.matrix_world @ pb.head) for pb in arm.pose.bones}
report = {
    "bones": [b.name for b in arm.data.bones],
    "parents": {b.name: (b.parent.name if b.parent else None) for b in arm.data.bones},
    "frame_range": list(action.frame_range),
    "fps": scene.render.fps / scene.render.fps_base,
    "scene_frames": [scene.frame_start, scene.frame_end],
    "heads": heads,
}
with _open(out, "w") as fh:
    json.dump(report, fh)
