"""Scene / instruction / job schemas: what is accepted, and that every rejection
names the field and says why."""
from __future__ import annotations

import base64
import copy
import json

import pytest

from services import schemas as S
from services.config import reset_settings
from services.errors import InputError


def job(**over):
    body = {
        "scene": {
            "version": 1,
            "objects": [
                {"id": "chair1", "kind": "chair", "pose": {"position": [2.0, 0.0, 0.0], "yaw_deg": 180}},
                {"id": "sofa", "kind": "sofa", "pose": {"position": [0.0, 3.0, 0.0], "yaw_deg": -90},
                 "dims": {"seat_width": 2.0, "arm_height": 0}},
                {"id": "crate", "kind": "box", "size": [0.5, 0.5, 0.8], "pose": {"position": [-2, -2, 0]}},
                {"id": "mesh-1", "kind": "mesh", "mesh": {"data": base64.b64encode(b"v 0 0 0\n").decode(),
                                                          "format": "obj"},
                 "scale": 0.01, "seat": {"position": [0, 0, 0.45], "facing_yaw_deg": 90},
                 "pose": {"position": [4, 4, 0]}},
            ],
            "character": {"position": [0.0, 0.0], "yaw_deg": 0},
            "bounds": {"min": [-5, -5], "max": [6, 6]},
        },
        "instruction": {"actions": [
            {"do": "walk_to", "position": [1.0, 0.0]},
            {"do": "sit", "object": "chair1"},
            {"do": "get_up"},
            {"do": "follow", "path": [[1, 1], [2, 2], [3, 1]]},
            {"do": "walk_to", "object": "sofa"},
            {"do": "idle", "seconds": 1.5},
        ]},
    }
    body.update(over)
    return body


def errors_of(data) -> list[dict]:
    with pytest.raises(S.SceneValidationError) as ei:
        S.parse_job_request(data)
    return ei.value.as_list()


def locs(errs) -> list[list]:
    return [e["loc"] for e in errs]


def test_valid_job_parses_with_defaults():
    req = S.parse_job_request(job())
    assert req.options.seed == 0 and req.options.formats == ["npz", "json"] and req.options.max_seconds is None
    mesh = req.scene.objects[3]
    assert isinstance(mesh, S.MeshObject) and mesh.scale == (0.01, 0.01, 0.01)
    assert mesh.mesh.decoded() == b"v 0 0 0\n"
    assert isinstance(req.scene.objects[0], S.Furniture) and req.scene.objects[0].dims is None
    assert req.scene.objects[1].dims.arm_height == 0
    assert [type(a).__name__ for a in req.instruction.actions] == ["WalkTo", "Sit", "GetUp", "Follow", "WalkTo", "Idle"]
    # ints are fine where floats are expected; scene version defaults to 1
    d = job()
    del d["scene"]["version"]
    assert S.parse_job_request(d).scene.version == 1


def test_round_trip_through_json():
    req = S.parse_job_request(job(options={"seed": 7, "max_seconds": 12.5, "formats": ["json"]},
                                  metadata={"user": "x", "tags": [1, 2]}))
    again = S.JobRequest.model_validate_json(req.model_dump_json())
    assert again == req and again.metadata == {"user": "x", "tags": [1, 2]}


@pytest.mark.parametrize("path,value,loc,needle", [
    (("scene", "objects", 0, "pose", "position", 2), float("nan"), ["scene", "objects", 0, "pose", "position", 2], "finite"),
    (("scene", "character", "yaw_deg"), float("inf"), ["scene", "character", "yaw_deg"], "finite"),
    (("instruction", "actions", 3, "path", 1, 0), float("-inf"), ["instruction", "actions", 3, "path", 1, 0], "finite"),
    (("scene", "objects", 2, "size", 1), -1, ["scene", "objects", 2, "size", 1], "greater than 0"),
    (("scene", "objects", 2, "size", 1), 50, ["scene", "objects", 2, "size", 1], "less than or equal"),
    (("scene", "objects", 0, "id"), "bad id!", ["scene", "objects", 0, "id"], "pattern"),
    (("scene", "objects", 0, "id"), "", ["scene", "objects", 0, "id"], "at least 1"),
    (("scene", "objects", 0, "kind"), "table", ["scene", "objects", 0], "chair"),
    (("scene", "objects", 1, "dims", "seat_height"), 0, ["scene", "objects", 1, "dims", "seat_height"], "greater than 0"),
    (("scene", "objects", 1, "dims", "seat_height"), "0.4", ["scene", "objects", 1, "dims", "seat_height"], "number"),
    (("scene", "objects", 3, "mesh", "format"), "fbx", ["scene", "objects", 3, "mesh", "format"], "obj"),
    (("scene", "objects", 3, "mesh", "data"), "not base64!!", ["scene", "objects", 3, "mesh", "data"], "base64"),
    (("scene", "objects", 3, "scale"), 0, ["scene", "objects", 3, "scale", 0], "greater than 0"),
    (("scene", "version"), 2, ["scene", "version"], "1"),
    (("instruction", "actions", 5, "seconds"), 0, ["instruction", "actions", 5, "seconds"], "greater than 0"),
    (("instruction", "actions", 5, "seconds"), 61, ["instruction", "actions", 5, "seconds"], "60"),
    (("instruction", "actions", 0, "do"), "dance", ["instruction", "actions", 0], "sit"),
])
def test_field_errors_name_the_field(path, value, loc, needle):
    d = job()
    target = d
    for p in path[:-1]:
        target = target[p]
    target[path[-1]] = value
    errs = errors_of(d)
    assert loc in locs(errs), errs
    msg = next(e["msg"] for e in errs if e["loc"] == loc)
    assert needle.lower() in msg.lower(), msg


def test_nan_from_json_text_is_rejected():
    text = json.dumps(job()).replace('"yaw_deg": 180', '"yaw_deg": NaN')
    errs = errors_of(json.loads(text))
    assert errs[0]["loc"] == ["scene", "objects", 0, "pose", "yaw_deg"] and "finite" in errs[0]["msg"]


def test_extra_and_missing_fields():
    d = job()
    d["scene"]["character"]["height"] = 1.8
    d["instruction"]["actions"][2]["object"] = "chair1"  # get_up takes no object
    del d["scene"]["objects"][0]["pose"]
    errs = errors_of(d)
    assert ["scene", "character", "height"] in locs(errs)
    assert ["instruction", "actions", 2, "object"] in locs(errs)
    assert ["scene", "objects", 0, "pose"] in locs(errs)
    assert all(e["msg"] for e in errs)
    assert errors_of({**job(), "extra": 1})[0]["loc"] == ["extra"]


def test_walk_to_needs_exactly_one_target():
    for act in ({"do": "walk_to"}, {"do": "walk_to", "object": "chair1", "position": [1, 1]}):
        errs = errors_of(job(instruction={"actions": [act]}))
        assert errs[0]["loc"] == ["instruction", "actions", 0] and "exactly one" in errs[0]["msg"]


def test_follow_needs_two_points_and_mesh_needs_a_source():
    errs = errors_of(job(instruction={"actions": [{"do": "follow", "path": [[0, 0]]}]}))
    assert errs[0]["loc"] == ["instruction", "actions", 0, "path"]
    d = job()
    d["scene"]["objects"][3]["mesh"] = {"url": "http://x"}
    errs = errors_of(d)
    assert errs[0]["loc"] == ["scene", "objects", 3, "mesh"] and "path" in errs[0]["msg"]


@pytest.mark.parametrize("bad", ["/etc/passwd", "../secret.obj", "a/../../b.obj", "C:\\x.obj"])
def test_mesh_path_must_stay_relative(bad):
    d = job()
    d["scene"]["objects"][3]["mesh"] = {"path": bad}
    errs = errors_of(d)
    assert errs[0]["loc"] == ["scene", "objects", 3, "mesh", "path"]


def test_empty_instruction_and_duplicate_ids():
    assert errors_of(job(instruction={"actions": []}))[0]["loc"] == ["instruction", "actions"]
    d = job()
    d["scene"]["objects"][1]["id"] = "chair1"
    errs = errors_of(d)
    assert errs[0]["loc"] == ["scene", "objects"] and "duplicate object id 'chair1'" in errs[0]["msg"]


def test_limits_come_from_config(monkeypatch):
    monkeypatch.setenv("INTERSCENE_MAX_OBJECTS", "2")
    monkeypatch.setenv("INTERSCENE_MAX_ACTIONS", "3")
    monkeypatch.setenv("INTERSCENE_MAX_MESH_B64_BYTES", "8")
    monkeypatch.setenv("INTERSCENE_MAX_SIM_SECONDS", "10")
    reset_settings()
    try:
        errs = errors_of(job(options={"max_seconds": 11}))
        by = {tuple(e["loc"]): e["msg"] for e in errs}
        assert "limit is 2" in by[("scene", "objects")]
        assert "limit is 3" in by[("instruction", "actions")]
        assert "at most 10" in by[("options", "max_seconds")]
        d = job()
        d["scene"]["objects"] = d["scene"]["objects"][3:]
        d["instruction"] = {"actions": [{"do": "idle", "seconds": 1}]}
        errs = errors_of(d)
        assert errs[0]["loc"] == ["scene", "objects", 0, "mesh", "data"] and "limit is 8" in errs[0]["msg"]
    finally:
        reset_settings()


def test_options_and_metadata():
    errs = errors_of(job(options={"seed": -1, "formats": ["npz", "npz"], "speed": 2}))
    assert {tuple(e["loc"]) for e in errs} == {("options", "seed"), ("options", "formats"), ("options", "speed")}
    assert errors_of(job(options={"formats": []}))[0]["loc"] == ["options", "formats"]
    assert errors_of(job(metadata={"x": float("nan")}))[0]["loc"] == ["metadata"]


# --- cross-field checks ------------------------------------------------------------------


def test_unknown_object_and_unseatable_object():
    d = job()
    d["instruction"]["actions"][1]["object"] = "chair9"
    d["instruction"]["actions"][4]["object"] = "crate"  # walking to a box is fine
    d["instruction"]["actions"].append({"do": "sit", "object": "crate"})
    errs = errors_of(d)
    assert locs(errs) == [["instruction", "actions", 1, "object"], ["instruction", "actions", 6, "object"]]
    assert "unknown object id 'chair9'" in errs[0]["msg"] and "chair1" in errs[0]["msg"]
    assert "box" in errs[1]["msg"]


def test_targets_outside_bounds():
    d = job()
    d["instruction"]["actions"][0]["position"] = [7.0, 0.0]
    d["instruction"]["actions"][3]["path"][2] = [3, -9]
    errs = errors_of(d)
    assert locs(errs) == [["instruction", "actions", 0, "position"], ["instruction", "actions", 3, "path", 2]]
    assert all("outside the scene bounds" in e["msg"] for e in errs)
    d = job()
    d["scene"]["character"]["position"] = [-5.5, 0]
    assert ["scene", "character", "position"] in locs(errors_of(d))
    d = job()
    d["scene"]["bounds"] = {"min": [1, 1], "max": [0, 2]}
    assert errors_of(d)[0]["loc"] == ["scene", "bounds"]
    d = job()
    del d["scene"]["bounds"]  # no bounds: anything goes
    d["instruction"]["actions"][0]["position"] = [70.0, 0.0]
    S.parse_job_request(d)


@pytest.mark.parametrize("start,inside", [
    ([2.0, 0.0], True),    # chair centre
    ([2.15, 0.15], True),  # within the default 0.44 x 0.46 seat
    ([2.4, 0.0], False),
    ([-2.2, -2.2], True),  # inside the box
    ([-2.3, -2.3], False),
    ([4.1, 4.1], True),    # within 0.3 m of the mesh
    ([4.3, 4.3], False),
])
def test_character_start_inside_an_object(start, inside):
    d = job()
    d["scene"]["character"]["position"] = start
    if inside:
        errs = errors_of(d)
        assert errs[0]["loc"] == ["scene", "character", "position"] and "inside object" in errs[0]["msg"]
    else:
        S.parse_job_request(d)


def test_footprint_respects_yaw_and_dims():
    box = S.Box.model_validate({"id": "b", "kind": "box", "size": [2.0, 0.4, 1], "pose": {"position": [0, 0, 0], "yaw_deg": 90}})
    fp = S.object_footprint(box)
    assert fp.contains([0.0, 0.9]) and not fp.contains([0.9, 0.0])
    sofa = S.Furniture.model_validate({"id": "s", "kind": "sofa", "dims": {"seat_width": 3.0, "seat_depth": 1.0},
                                       "pose": {"position": [0, 0, 0]}})
    fp = S.object_footprint(sofa)
    assert fp.contains([0.0, 1.4]) and not fp.contains([0.6, 0.0])


def test_validate_job_returns_a_list_and_parse_scene():
    req = S.parse_job_request(job())
    assert S.validate_job(req.scene, req.instruction) == []
    with pytest.raises(S.SceneValidationError) as ei:
        S.parse_scene(job()["scene"], {"actions": [{"do": "sit", "object": "nope"}]})
    assert ei.value.as_list()[0]["loc"] == ["instruction", "actions", 0, "object"]
    scene, instr = S.parse_scene(job()["scene"])
    assert instr is None and len(scene.objects) == 4


def test_input_error_shape():
    e = InputError(["scene", "objects", 3, "mesh"], "no seat found")
    assert e.as_dict()["loc"] == ["scene", "objects", 3, "mesh"] and e.msg == "no seat found"
    assert str(e) == "scene.objects.3.mesh: no seat found"
    import pickle
    e2 = pickle.loads(pickle.dumps(e))
    assert e2.loc == e.loc and e2.msg == e.msg
    assert S.field_error_from_input_error(e).loc == e.loc


def test_json_schemas_are_served():
    for fn in (S.scene_json_schema, S.instruction_json_schema, S.job_request_json_schema):
        schema = fn()
        json.dumps(schema)
        assert schema["type"] == "object"
    assert "objects" in S.scene_json_schema()["properties"]


def test_job_record_and_result():
    rec = S.JobRecord(id="x", status="running", created_at=1.7e9, progress=0.5)
    assert rec.status is S.JobStatus.running and not rec.status.finished
    assert S.JobStatus.canceled.finished
    r = S.JobResult(files={"npz": b"1"}, metrics={"a": 1})
    assert r.error is None


def test_deep_metadata_is_a_field_error_not_a_crash():
    deep: list = []
    for _ in range(990):
        deep = [deep]
    errs = errors_of(job(metadata={"a": deep}))
    assert errs[0]["loc"] == ["metadata"] and "nested" in errs[0]["msg"]
    S.parse_job_request(job(metadata={"a": json.loads("[" * 20 + "]" * 20)}))
