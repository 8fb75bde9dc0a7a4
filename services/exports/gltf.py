"""glTF 2.0 binary (GLB) export: the character's 15 bodies as a node hierarchy with
their collision shapes as meshes, the scene's objects as static meshes, a floor,
and the motion as one animation.

Convention (the same as the BVH export): glTF's own axes, +Y up, metres, right
handed. A point (x, y, z) of our z-up world is (x, z, -y) in the file, so the
character faces +X and its left is -Z; Blender's glTF importer (which turns +Y up
back into +Z up) shows the scene at our own world coordinates.

Nodes: `pelvis` at the top of the character, each body a child of its parent body
(names from simulation.humanoid), its static translation the body offset; each body
node carries its mesh (spheres, capsules, boxes as triangle meshes in the body
frame). One node per scene object, named by the object id, placed by a translation
and a yaw rotation about +Y; a `floor` quad at y = 0.

Animation "motion": per body node a rotation channel (the body's rotation in its
parent's frame, unit quaternions x, y, z, w, consecutive keys in one hemisphere),
plus the pelvis translation channel; LINEAR interpolation, one key per clip frame at
the clip's times (from 0, strictly increasing). Plays with three.js GLTFLoader +
AnimationMixer and imports in Blender.
"""
from __future__ import annotations

import json
import math
import struct
from typing import Any

import numpy as np

from simulation import humanoid as H
from services.exports.common import (ExportError, check_clip, continuous_quats, frame_times, load_scene,
                                     local_rotations, quat_to_y_up, to_y_up)

FLOAT, UINT16, UINT32 = 5126, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
CHARACTER_RGBA = (0.72, 0.62, 0.52, 1.0)
FLOOR_RGBA = (0.80, 0.80, 0.78, 1.0)
OBJECT_RGBA = {
    "chair": (0.58, 0.40, 0.24, 1.0),
    "stool": (0.50, 0.36, 0.26, 1.0),
    "sofa": (0.36, 0.44, 0.56, 1.0),
    "box": (0.62, 0.58, 0.46, 1.0),
    "mesh": (0.60, 0.56, 0.52, 1.0),
}


# ---------------------------------------------------------------------------
# Geometry
# ---------------------------------------------------------------------------


def geom_mesh(g: H.Geom):
    """A humanoid geom as a trimesh in its body's frame (z up)."""
    import trimesh

    from simulation.observations import quat_to_mat

    if g.kind == "sphere":
        m = trimesh.creation.icosphere(subdivisions=2, radius=g.size[0])
    elif g.kind == "capsule":
        m = trimesh.creation.capsule(height=2.0 * g.size[1], radius=g.size[0], count=[16, 16])
    elif g.kind == "box":
        m = trimesh.creation.box(extents=[2.0 * s for s in g.size])
    else:
        raise ExportError(f"geom {g.name}: unknown kind {g.kind!r}")
    tf = np.eye(4)
    tf[:3, :3] = quat_to_mat(np.asarray(g.quat, dtype=float))
    tf[:3, 3] = g.pos
    m.apply_transform(tf)
    return m


def body_mesh(bi: int):
    import trimesh

    return trimesh.util.concatenate([geom_mesh(g) for g in H.BODIES[bi].geoms])


def object_meshes(scene) -> list[tuple[Any, Any]]:
    """(scene object, trimesh in the object's frame, z up) for every object."""
    import trimesh

    from simulation import furniture as F

    out = []
    for i, obj in enumerate(scene.objects):
        if obj.kind in F.KINDS:
            dims = F.dims_from_spec(obj.kind, obj.dims, loc=["scene", "objects", i, "dims"])
            mesh = F.build_furniture(obj.kind, dims).visual
        elif obj.kind == "box":
            sx, sy, sz = (float(v) for v in obj.size)
            mesh = trimesh.creation.box(extents=[sx, sy, sz])
            mesh.apply_translation([0.0, 0.0, sz / 2])
        elif obj.kind == "mesh":
            from simulation.meshes import load_mesh_object

            mesh = load_mesh_object(obj, ["scene", "objects", i]).mesh
        else:
            raise ExportError(f"scene.objects.{i}: unknown kind {obj.kind!r}")
        out.append((obj, mesh))
    return out


def _flat(mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vertices, normals, faces with every face its own three vertices (crisp edges)."""
    v = np.asarray(mesh.vertices, float)[np.asarray(mesh.faces).ravel()]
    n = np.repeat(np.asarray(mesh.face_normals, float), 3, axis=0)
    f = np.arange(len(v)).reshape(-1, 3)
    return v, n, f


def _smooth(mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return (np.asarray(mesh.vertices, float), np.asarray(mesh.vertex_normals, float),
            np.asarray(mesh.faces, np.int64))


# ---------------------------------------------------------------------------
# The GLB builder
# ---------------------------------------------------------------------------


class _Builder:
    def __init__(self) -> None:
        self.bin = bytearray()
        self.doc: dict[str, Any] = {
            "asset": {"version": "2.0", "generator": "InterScene services.exports"},
            "scene": 0, "scenes": [{"name": "interscene", "nodes": []}], "nodes": [], "meshes": [],
            "materials": [], "accessors": [], "bufferViews": [], "buffers": [],
        }

    def view(self, data: bytes, target: int | None = None) -> int:
        while len(self.bin) % 4:
            self.bin.append(0)
        bv = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target is not None:
            bv["target"] = target
        self.bin += data
        self.doc["bufferViews"].append(bv)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, a: np.ndarray, kind: str, target: int | None = None, bounds: bool = False) -> int:
        if a.dtype.kind == "f":
            a = np.ascontiguousarray(a, dtype=np.float32)
            ctype = FLOAT
        elif a.max(initial=0) < 65536:
            a = np.ascontiguousarray(a, dtype=np.uint16)
            ctype = UINT16
        else:
            a = np.ascontiguousarray(a, dtype=np.uint32)
            ctype = UINT32
        width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[kind]
        count = a.size // width
        acc = {"bufferView": self.view(a.tobytes(), target), "componentType": ctype, "count": count, "type": kind}
        if bounds:
            flat = a.reshape(count, width)
            acc["min"] = [float(x) if ctype == FLOAT else int(x) for x in flat.min(axis=0)]
            acc["max"] = [float(x) if ctype == FLOAT else int(x) for x in flat.max(axis=0)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def material(self, name: str, rgba, roughness: float = 0.8) -> int:
        self.doc["materials"].append({"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": [float(c) for c in rgba], "metallicFactor": 0.0, "roughnessFactor": roughness}})
        return len(self.doc["materials"]) - 1

    def mesh(self, name: str, verts_zup: np.ndarray, normals_zup: np.ndarray, faces: np.ndarray,
             material: int) -> int:
        """A mesh from z-up vertices/normals (converted to y up here)."""
        v = to_y_up(verts_zup)
        n = to_y_up(normals_zup)
        nl = np.linalg.norm(n, axis=1, keepdims=True)
        n = np.where(nl > 1e-12, n / np.maximum(nl, 1e-12), np.array([0.0, 1.0, 0.0]))
        prim = {"attributes": {"POSITION": self.accessor(v, "VEC3", ARRAY_BUFFER, bounds=True),
                               "NORMAL": self.accessor(n, "VEC3", ARRAY_BUFFER)},
                "indices": self.accessor(np.asarray(faces).ravel(), "SCALAR", ELEMENT_ARRAY_BUFFER),
                "material": material, "mode": 4}
        self.doc["meshes"].append({"name": name, "primitives": [prim]})
        return len(self.doc["meshes"]) - 1

    def node(self, **fields: Any) -> int:
        self.doc["nodes"].append({k: v for k, v in fields.items() if v is not None})
        return len(self.doc["nodes"]) - 1

    def glb(self) -> bytes:
        while len(self.bin) % 4:
            self.bin.append(0)
        self.doc["buffers"] = [{"byteLength": len(self.bin)}]
        js = json.dumps(self.doc, separators=(",", ":"), allow_nan=False).encode()
        js += b" " * (-len(js) % 4)
        total = 12 + 8 + len(js) + 8 + len(self.bin)
        return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(js), b"JSON") + js
                + struct.pack("<I4s", len(self.bin), b"BIN\x00") + bytes(self.bin))


def _yaw_quat_y_up(yaw_rad: float) -> list[float]:
    return [0.0, math.sin(yaw_rad / 2), 0.0, math.cos(yaw_rad / 2)]


def clip_to_glb(clip, scene: Any = None, floor: bool = True) -> bytes:
    """The clip (and the scene's objects, when given) as GLB bytes; see the module
    docstring for the layout and the convention."""
    from simulation.observations import mat_to_quat

    clip = check_clip(clip)
    scene = load_scene(scene)
    b = _Builder()
    top = b.doc["scenes"][0]["nodes"]
    skin = b.material("character", CHARACTER_RGBA, 0.6)

    # Character: one node per body in the body hierarchy.
    body_node = {}
    for bi, body in enumerate(H.BODIES):
        mesh = b.mesh(body.name, *_smooth(body_mesh(bi)), material=skin)
        t = None if bi == 0 else [float(x) for x in to_y_up(H.BODY_OFFSETS[bi])]
        body_node[bi] = b.node(name=body.name, mesh=mesh, translation=t)
    for bi, body in enumerate(H.BODIES):
        kids = [body_node[ci] for ci, c in enumerate(H.BODIES) if c.parent == bi]
        if kids:
            b.doc["nodes"][body_node[bi]]["children"] = kids
    top.append(body_node[0])

    # Static objects.
    extent_lo = np.nanmin(clip.root_pos[:, :2], axis=0)
    extent_hi = np.nanmax(clip.root_pos[:, :2], axis=0)
    if scene is not None:
        mats: dict[str, int] = {}
        for obj, mesh in object_meshes(scene):
            if obj.kind not in mats:
                mats[obj.kind] = b.material(obj.kind, OBJECT_RGBA.get(obj.kind, OBJECT_RGBA["mesh"]))
            geo = _flat(mesh) if len(mesh.faces) <= 20000 else _smooth(mesh)
            mi = b.mesh(obj.id, *geo, material=mats[obj.kind])
            pos = np.asarray(obj.pose.position, dtype=float)
            yaw = math.radians(float(obj.pose.yaw_deg))
            top.append(b.node(name=obj.id, mesh=mi, translation=[float(x) for x in to_y_up(pos)],
                              rotation=_yaw_quat_y_up(yaw), extras={"kind": obj.kind}))
            c, s = math.cos(yaw), math.sin(yaw)
            xy = np.asarray(mesh.vertices, float)[:, :2] @ np.array([[c, s], [-s, c]]) + pos[:2]
            extent_lo = np.minimum(extent_lo, xy.min(axis=0))
            extent_hi = np.maximum(extent_hi, xy.max(axis=0))
        if scene.bounds is not None:
            extent_lo = np.minimum(extent_lo, np.asarray(scene.bounds.min, float))
            extent_hi = np.maximum(extent_hi, np.asarray(scene.bounds.max, float))
    if floor:
        lo, hi = extent_lo - 1.0, extent_hi + 1.0
        quad = np.array([[lo[0], lo[1], 0.0], [hi[0], lo[1], 0.0], [hi[0], hi[1], 0.0], [lo[0], hi[1], 0.0]])
        normals = np.tile([0.0, 0.0, 1.0], (4, 1))
        mi = b.mesh("floor", quad, normals, np.array([[0, 1, 2], [0, 2, 3]]), b.material("floor", FLOOR_RGBA, 0.9))
        top.append(b.node(name="floor", mesh=mi))

    # Animation.
    times = frame_times(clip)
    rest = local_rotations(clip)
    quats = quat_to_y_up(mat_to_quat(rest))  # (F, 15, 4) x, y, z, w
    quats = continuous_quats(quats, axis=0)
    root = to_y_up(clip.root_pos)
    t_acc = b.accessor(times.astype(np.float32), "SCALAR", bounds=True)
    samplers, channels = [], []
    samplers.append({"input": t_acc, "output": b.accessor(root.astype(np.float32), "VEC3"),
                     "interpolation": "LINEAR"})
    channels.append({"sampler": 0, "target": {"node": body_node[0], "path": "translation"}})
    for bi in range(H.NUM_BODIES):
        samplers.append({"input": t_acc, "output": b.accessor(quats[:, bi].astype(np.float32), "VEC4"),
                         "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": body_node[bi], "path": "rotation"}})
    b.doc["animations"] = [{"name": "motion", "samplers": samplers, "channels": channels}]
    # The first frame as each node's static pose (what a viewer shows before playing).
    b.doc["nodes"][body_node[0]]["translation"] = [float(x) for x in root[0]]
    for bi in range(H.NUM_BODIES):
        b.doc["nodes"][body_node[bi]]["rotation"] = [float(x) for x in quats[0, bi]]
    b.doc["asset"]["extras"] = {
        "fps": float(clip.fps), "frames": int(clip.num_frames), "units": "metres",
        "axes": "y up; our z-up world (x, y, z) is (x, z, -y) here; the character faces +x",
        "bodies": list(H.BODY_NAMES),
    }
    return b.glb()


def read_glb(data: bytes) -> tuple[dict, bytes]:
    """(JSON document, BIN chunk) of a GLB file."""
    magic, version, total = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF" or version != 2 or total != len(data):
        raise ValueError("not a glTF 2.0 binary")
    off = 12
    doc, binary = None, b""
    while off < total:
        length, kind = struct.unpack_from("<I4s", data, off)
        chunk = data[off + 8:off + 8 + length]
        if kind == b"JSON":
            doc = json.loads(chunk)
        elif kind == b"BIN\x00":
            binary = chunk
        off += 8 + length
    if doc is None:
        raise ValueError("GLB without a JSON chunk")
    return doc, binary


__all__ = ["clip_to_glb", "read_glb", "body_mesh", "geom_mesh", "object_meshes"]
