"""The method's character as MJCF, written from `shared/character.md`.

15 rigid bodies, 28 actuated hinge DoF grouped into 12 movable joints (3-DoF joints
are three hinges x, y, z in that order, so a body's rotation is Rx(a) Ry(b) Rz(c)).
PD control: position actuators with the character's stiffness/damping as kp/kv and
its motor gears as torque limits; the policy runs at 30 Hz over 120 Hz physics.

Everything else in the project (observations, scene models, exports) reads the
tables here rather than repeating them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

PHYSICS_DT = 1.0 / 120.0
CONTROL_DT = 1.0 / 30.0
SUBSTEPS = int(round(CONTROL_DT / PHYSICS_DT))


@dataclass(frozen=True)
class Geom:
    name: str
    kind: str  # sphere | capsule | box
    size: tuple[float, ...]  # sphere (r,), capsule (r, half_len), box half-extents
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Joint:
    name: str
    axis: int  # 0 = x, 1 = y, 2 = z in the body frame
    range_deg: tuple[float, float]
    kp: float
    kd: float
    armature: float
    gear: float  # torque limit of its motor, N m


@dataclass(frozen=True)
class Body:
    name: str
    parent: int  # index into BODIES, -1 for the world
    pos: tuple[float, float, float]
    mass: float
    geoms: tuple[Geom, ...]
    joints: tuple[Joint, ...]


def _hinges(prefix: str, ranges, kp, kd, arm, gears) -> tuple[Joint, ...]:
    return tuple(
        Joint(f"{prefix}_{'xyz'[i]}", i, ranges[i], kp, kd, arm, gears[i]) for i in range(3)
    )


BODIES: tuple[Body, ...] = (
    Body("pelvis", -1, (0.0, 0.0, 1.0), 9.996,
         (Geom("pelvis", "sphere", (0.09,), (0, 0, 0.07)),
          Geom("upper_waist", "sphere", (0.07,), (0, 0, 0.205))), ()),
    Body("torso", 0, (0.0, 0.0, 0.23615), 12.011,
         (Geom("torso", "sphere", (0.11,), (0, 0, 0.12)),
          Geom("right_clavicle", "capsule", (0.045, 0.04179), (-0.01142, -0.08698, 0.23321),
               (0.6687, -0.7372, 0.0968, 0.0)),
          Geom("left_clavicle", "capsule", (0.045, 0.04179), (-0.01142, 0.08698, 0.23321),
               (0.6687, 0.7372, 0.0968, -0.0))),
         _hinges("abdomen", ((-60, 60), (-60, 90), (-50, 50)), 1000, 100, 0.02, (200, 200, 200))),
    Body("head", 1, (0.0, 0.0, 0.22389), 3.882,
         (Geom("head", "sphere", (0.095,), (0, 0, 0.175)),),
         _hinges("neck", ((-50, 50), (-40, 60), (-45, 45)), 100, 10, 0.01, (50, 50, 50))),
    Body("right_upper_arm", 1, (-0.02405, -0.18311, 0.2435), 1.499,
         (Geom("right_upper_arm", "capsule", (0.045, 0.09), (0, 0, -0.14)),),
         _hinges("right_shoulder", ((-180, 45), (-180, 60), (-90, 90)), 400, 40, 0.02, (100, 100, 100))),
    Body("right_lower_arm", 3, (0.0, 0.0, -0.27479), 1.0,
         (Geom("right_lower_arm", "capsule", (0.04, 0.0675), (0, 0, -0.12)),),
         (Joint("right_elbow", 1, (-160, 0), 300, 30, 0.01, 70),)),
    Body("right_hand", 4, (0.0, 0.0, -0.25895), 0.5,
         (Geom("right_hand", "sphere", (0.04,), (0, 0, 0)),), ()),
    Body("left_upper_arm", 1, (-0.02405, 0.18311, 0.2435), 1.499,
         (Geom("left_upper_arm", "capsule", (0.045, 0.09), (0, 0, -0.14)),),
         _hinges("left_shoulder", ((-45, 180), (-180, 60), (-90, 90)), 400, 40, 0.02, (100, 100, 100))),
    Body("left_lower_arm", 6, (0.0, 0.0, -0.27479), 1.0,
         (Geom("left_lower_arm", "capsule", (0.04, 0.0675), (0, 0, -0.12)),),
         (Joint("left_elbow", 1, (-160, 0), 300, 30, 0.01, 70),)),
    Body("left_hand", 7, (0.0, 0.0, -0.25895), 0.5,
         (Geom("left_hand", "sphere", (0.04,), (0, 0, 0)),), ()),
    Body("right_thigh", 0, (0.0, -0.08489, 0.0), 4.502,
         (Geom("right_thigh", "capsule", (0.055, 0.15), (0, 0, -0.21)),),
         _hinges("right_hip", ((-60, 15), (-140, 60), (-60, 35)), 500, 50, 0.02, (200, 200, 200))),
    Body("right_shin", 9, (0.0, 0.0, -0.42155), 3.0,
         (Geom("right_shin", "capsule", (0.05, 0.155), (0, 0, -0.2)),),
         (Joint("right_knee", 1, (0, 160), 500, 50, 0.02, 150),)),
    Body("right_foot", 10, (0.0, 0.0, -0.40987), 1.0,
         (Geom("right_foot", "box", (0.0885, 0.045, 0.0275), (0.045, 0, -0.0225)),),
         _hinges("right_ankle", ((-30, 30), (-55, 55), (-40, 40)), 400, 40, 0.01, (90, 90, 90))),
    Body("left_thigh", 0, (0.0, 0.08489, 0.0), 4.502,
         (Geom("left_thigh", "capsule", (0.055, 0.15), (0, 0, -0.21)),),
         _hinges("left_hip", ((-15, 60), (-140, 60), (-35, 60)), 500, 50, 0.02, (200, 200, 200))),
    Body("left_shin", 12, (0.0, 0.0, -0.42155), 3.0,
         (Geom("left_shin", "capsule", (0.05, 0.155), (0, 0, -0.2)),),
         (Joint("left_knee", 1, (0, 160), 500, 50, 0.02, 150),)),
    Body("left_foot", 13, (0.0, 0.0, -0.40987), 1.0,
         (Geom("left_foot", "box", (0.0885, 0.045, 0.0275), (0.045, 0, -0.0225)),),
         _hinges("left_ankle", ((-30, 30), (-55, 55), (-40, 40)), 400, 40, 0.01, (90, 90, 90))),
)

BODY_NAMES: tuple[str, ...] = tuple(b.name for b in BODIES)
NUM_BODIES = len(BODIES)
BODY_PARENTS = np.array([b.parent for b in BODIES], dtype=np.int64)
BODY_OFFSETS = np.array([b.pos for b in BODIES], dtype=np.float64)

JOINTS: tuple[Joint, ...] = tuple(j for b in BODIES for j in b.joints)
JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in JOINTS)
NUM_DOF = len(JOINTS)
# Which body each hinge belongs to, and where each body's hinges start in qpos[7:].
JOINT_BODY = np.array([bi for bi, b in enumerate(BODIES) for _ in b.joints], dtype=np.int64)
JOINT_AXIS = np.array([j.axis for j in JOINTS], dtype=np.int64)
JOINT_LOWER = np.radians([j.range_deg[0] for j in JOINTS])
JOINT_UPPER = np.radians([j.range_deg[1] for j in JOINTS])
JOINT_KP = np.array([j.kp for j in JOINTS])
JOINT_KD = np.array([j.kd for j in JOINTS])
JOINT_GEAR = np.array([j.gear for j in JOINTS])

KEY_BODIES = ("right_hand", "left_hand", "right_foot", "left_foot")
KEY_BODY_IDS = np.array([BODY_NAMES.index(n) for n in KEY_BODIES], dtype=np.int64)
FOOT_BODY_IDS = np.array([BODY_NAMES.index("right_foot"), BODY_NAMES.index("left_foot")])
# Bodies whose contact with the floor means a fall (everything above the shins
# except the hands, which may brace).
FALL_CONTACT_BODIES = ("pelvis", "torso", "head")

QPOS_SIZE = 7 + NUM_DOF
QVEL_SIZE = 6 + NUM_DOF
STAND_ROOT_HEIGHT = 0.89  # pelvis height with straight legs: shin + foot chain + sole


# Rest angles of the 1-DoF joints: action 0 is a relaxed standing pose, so a fresh
# policy stands instead of folding at mid-range knees (80 degrees).
REST_ANGLE = {"right_knee": 0.1, "left_knee": 0.1, "right_elbow": -0.3, "left_elbow": -0.3}
HINGE_ACTION_SCALE = 2.5  # rad per action unit: knees reach 150 deg, elbows -160 deg


def _action_offset_scale() -> tuple[np.ndarray, np.ndarray]:
    """Map a policy action in [-1, 1] onto a PD target a little beyond each range.

    3-DoF joints get one symmetric range about zero, widened by 20 % (capped at pi);
    1-DoF joints (knees, elbows) are centred on their rest angle. Either way action 0
    is the rest pose.
    """
    offset = np.zeros(NUM_DOF)
    scale = np.zeros(NUM_DOF)
    start = 0
    for b in BODIES:
        n = len(b.joints)
        if n == 0:
            continue
        lo, hi = JOINT_LOWER[start:start + n], JOINT_UPPER[start:start + n]
        if n == 3:
            half = min(1.2 * max(np.abs(lo).max(), np.abs(hi).max()), math.pi)
            offset[start:start + n] = 0.0
            scale[start:start + n] = half
        else:
            offset[start] = REST_ANGLE[b.joints[0].name]
            scale[start] = HINGE_ACTION_SCALE
        start += n
    return offset, scale


ACTION_OFFSET, ACTION_SCALE = _action_offset_scale()


def action_to_target(action: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """PD joint targets (radians) from policy actions in [-1, 1]; with `out` (an
    array of the targets' shape, e.g. a live view of MjData.ctrl) written in place
    with no allocation, to the same bits."""
    if out is None:
        return ACTION_OFFSET + ACTION_SCALE * np.clip(action, -1.0, 1.0)
    # np.clip's bits through the bare ufuncs (np.clip's Python wrapper costs more than the arithmetic)
    np.maximum(action, -1.0, out=out)
    np.minimum(out, 1.0, out=out)
    np.multiply(out, ACTION_SCALE, out=out)
    np.add(out, ACTION_OFFSET, out=out)
    return out


def target_to_action(target: np.ndarray) -> np.ndarray:
    return (target - ACTION_OFFSET) / ACTION_SCALE


def _volume(g: Geom) -> float:
    if g.kind == "sphere":
        return 4.0 / 3.0 * math.pi * g.size[0] ** 3
    if g.kind == "capsule":
        r, h = g.size
        return math.pi * r * r * 2.0 * h + 4.0 / 3.0 * math.pi * r ** 3
    sx, sy, sz = g.size
    return 8.0 * sx * sy * sz


def _fmt(v) -> str:
    return " ".join(f"{x:.6g}" for x in v)


def joint_armature(j: Joint) -> float:
    """The hinge's armature in the model: the character's own plus PHYSICS_DT * kd.

    The PD damping kd is stiff for these light segments (PHYSICS_DT * kd is 17-33x
    the character's armature), so it has to be integrated implicitly. MuJoCo's
    implicit integrators do that after the constraint solve, with friction forces
    sized for the undamped inertia: a loaded foot then slid at a median 0.14 m/s
    where the solver's own velocities had it at 0.02. Folding the implicit term into
    the inertia (this armature) and stepping with Euler gives the same damped update
    in free motion, and the contact solver sees the inertia the drive presents."""
    return j.armature + PHYSICS_DT * j.kd


def _body_xml(index: int, depth: int) -> str:
    b = BODIES[index]
    pad = "  " * depth
    density = b.mass / sum(_volume(g) for g in b.geoms)
    lines = [f'{pad}<body name="{b.name}" pos="{_fmt(b.pos)}">']
    if b.parent < 0:
        lines.append(f'{pad}  <freejoint name="root"/>')
    for j in b.joints:
        axis = [0, 0, 0]
        axis[j.axis] = 1
        lines.append(
            f'{pad}  <joint name="{j.name}" type="hinge" axis="{_fmt(axis)}" '
            f'range="{j.range_deg[0]:g} {j.range_deg[1]:g}" armature="{joint_armature(j):.6g}"/>'
        )
    for g in b.geoms:
        size = g.size
        lines.append(
            f'{pad}  <geom name="{g.name}" type="{g.kind}" size="{_fmt(size)}" '
            f'pos="{_fmt(g.pos)}" quat="{_fmt(g.quat)}" density="{density:.6g}" '
            f'class="humanoid"/>'
        )
    for ci, c in enumerate(BODIES):
        if c.parent == index:
            lines.append(_body_xml(ci, depth + 1))
    lines.append(f"{pad}</body>")
    return "\n".join(lines)


def humanoid_mjcf(worldbody_extra: str = "", asset_extra: str = "", floor: bool = True,
                  model_name: str = "interscene_humanoid", sensor_extra: str = "") -> str:
    """The MJCF text of the character on a floor, with optional extra world geometry
    (and sensors: they read the simulation, they do not change it)."""
    actuators = "\n".join(
        f'    <position name="{j.name}" joint="{j.name}" kp="{j.kp:g}" kv="{j.kd:g}" '
        f'forcelimited="true" forcerange="{-j.gear:g} {j.gear:g}" ctrllimited="false"/>'
        for j in JOINTS
    )
    floor_xml = ('    <geom name="floor" type="plane" size="0 0 0.05" material="grid" '
                 'condim="3" friction="1 0.005 0.0001"/>') if floor else ""
    return f"""<mujoco model="{model_name}">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="{PHYSICS_DT:.8f}" integrator="Euler" iterations="20" ls_iterations="10">
    <flag warmstart="enable"/>
  </option>
  <size memory="16M"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>
  <default>
    <default class="humanoid">
      <geom condim="3" friction="1 0.005 0.0001" rgba="0.72 0.62 0.52 1" solref="0.01 1"/>
    </default>
  </default>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.82 0.80" rgb2="0.70 0.70 0.68"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
{asset_extra}
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 6" dir="0 0.3 -1" directional="true" diffuse="0.8 0.8 0.8"/>
{floor_xml}
{_body_xml(0, 2)}
{worldbody_extra}
  </worldbody>
  <actuator>
{actuators}
  </actuator>
  <sensor>
{sensor_extra}
  </sensor>
</mujoco>
"""


def build_model(worldbody_extra: str = "", asset_extra: str = ""):
    import mujoco

    return mujoco.MjModel.from_xml_string(humanoid_mjcf(worldbody_extra, asset_extra))


def standing_qpos(x: float = 0.0, y: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """A rest pose standing on the floor at (x, y) facing yaw (radians)."""
    q = np.zeros(QPOS_SIZE)
    q[0:3] = (x, y, STAND_ROOT_HEIGHT)
    q[3:7] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
    return q


HEAD_BODY = BODY_NAMES.index("head")


def fallen_standing(bs, head_min: float = 0.9, pelvis_min: float = 0.5) -> np.ndarray:
    """(N,) True where a standing or walking character has fallen: its head below
    `head_min` or its pelvis below `pelvis_min` (metres). Training ends episodes and
    the scheduler fails walks by this one rule."""
    return fallen_standing_heights(bs.pos[:, HEAD_BODY, 2], bs.pos[:, 0, 2], head_min, pelvis_min)


def fallen_standing_heights(head_z, pelvis_z, head_min: float = 0.9, pelvis_min: float = 0.5):
    """fallen_standing's rule on the head and pelvis heights: arrays (training's
    batches) or plain floats (the scheduler's one character, per control step)."""
    return (head_z < head_min) | (pelvis_z < pelvis_min)
