"""The web preview: its endpoints in-process (character, scene geometry against the
MuJoCo model, examples, the page and its assets, keys), the SSE progress stream on
a real `interscene serve`, and the page end to end in headless Chromium against a
real Redis + API + worker.

The end-to-end job runs the real pipeline. While models/ has no trained follow,
sit and getup policies, the worker gets stand-in ONNX policies built here (zero
actions: PD to the rest pose, real onnxruntime): the character falls within a
second and the job fails with a partial clip, which is exactly what the page must
show clearly and still play. With trained policies in models/ those are used.

Chromium: /usr/bin/chromium (Debian `apt-get install chromium`; INTERSCENE_CHROMIUM
overrides), driven by Playwright for Python (no `playwright install`). The
end-to-end test is skipped, saying why, when either is missing.
INTERSCENE_PREVIEW_SCREENSHOT=web/screenshot.png makes it save a screenshot of the
page playing the clip.
"""
from __future__ import annotations

import hashlib
import json
import logging
import math
import os
import threading
import time
import warnings
from pathlib import Path

import httpx
import numpy as np
import pytest

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient

from api.app import create_app
from services.config import reset_settings

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "examples"
DIST = REPO / "web" / "dist"
KEY = "preview-test-key-7f3a"


def example(name: str) -> tuple[dict, dict]:
    d = EXAMPLES / name
    return json.loads((d / "scene.json").read_text()), json.loads((d / "instruction.json").read_text())


@pytest.fixture
def client(service_env):
    with TestClient(create_app(), raise_server_exceptions=False) as c:
        yield c


@pytest.fixture
def keyed_client(service_env, monkeypatch):
    monkeypatch.setenv("INTERSCENE_API_KEYS", f"other-key,{KEY}")
    reset_settings()
    with TestClient(create_app(), raise_server_exceptions=False) as c:
        yield c


# ---------------------------------------------------------------------------
# The page and its assets
# ---------------------------------------------------------------------------


def test_page_and_assets_are_served(client):
    if not (DIST / "index.html").is_file():
        pytest.fail("web/dist is not built: run `npm ci && npm run build` in web/ and commit web/dist")
    r = client.get("/preview")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert r.headers["cache-control"] == "no-cache"
    html = r.text
    assets = [a for a in html.replace('"', " ").split() if a.startswith("/preview/assets/")]
    assert {Path(a).suffix for a in assets} == {".js", ".css"}, assets
    for a in assets:
        ra = client.get(a)
        assert ra.status_code == 200, a
        assert ra.headers["content-type"].split(";")[0] == {".js": "text/javascript", ".css": "text/css"}[Path(a).suffix]
        assert "immutable" in ra.headers["cache-control"]
    assert client.get("/preview/").status_code == 200


@pytest.mark.parametrize("path", ["/preview/../api/app.py", "/preview/%2e%2e/api/app.py", "/preview/assets/../../build.mjs",
                                  "/preview/assets/nope.js", "/preview/.hidden", "/preview/src/main.js"])
def test_assets_stay_inside_dist(client, path):
    assert client.get(path).status_code == 404


def test_page_needs_no_key_but_the_data_does(keyed_client):
    c = keyed_client
    assert c.get("/preview").status_code in (200, 503)
    for method, path in (("GET", "/v1/character"), ("GET", "/v1/examples"), ("POST", "/v1/scenes/geometry")):
        assert c.request(method, path, json={}).status_code == 401, path
        assert c.request(method, path, json={}, headers={"Authorization": "Bearer wrong"}).status_code == 401
    assert c.get("/v1/character", headers={"Authorization": f"Bearer {KEY}"}).status_code == 200
    # the cookie and ?key= are for the event stream only, not for the rest of the API
    assert c.get("/v1/character", params={"key": KEY}).status_code == 401
    assert c.get("/v1/character", headers={"Cookie": f"interscene_key={KEY}"}).status_code == 401


# ---------------------------------------------------------------------------
# Character
# ---------------------------------------------------------------------------


def test_character_is_the_simulated_humanoid(client):
    from simulation import humanoid as H

    doc = client.get("/v1/character").json()
    assert doc["up"] == "z" and doc["quat_order"] == "wxyz"
    assert doc["body_names"] == list(H.BODY_NAMES) and len(doc["bodies"]) == H.NUM_BODIES == 15
    assert doc["standing_root_height"] == H.STAND_ROOT_HEIGHT
    for b, ref in zip(doc["bodies"], H.BODIES):
        assert b["name"] == ref.name and b["parent"] == ref.parent
        assert np.allclose(b["pos"], ref.pos)
        assert [g["name"] for g in b["geoms"]] == [g.name for g in ref.geoms]
        for g, rg in zip(b["geoms"], ref.geoms):
            assert g["type"] == rg.kind and np.allclose(g["size"], rg.size, atol=1e-6)
            assert np.allclose(g["pos"], rg.pos, atol=1e-6) and np.allclose(g["quat"], rg.quat, atol=1e-6)
    # every geom type the page draws
    assert {g["type"] for b in doc["bodies"] for g in b["geoms"]} == {"sphere", "capsule", "box"}


# ---------------------------------------------------------------------------
# Scene geometry
# ---------------------------------------------------------------------------


def _quat_yaw_deg(q) -> float:
    w, x, y, z = q
    assert abs(x) < 1e-6 and abs(y) < 1e-6
    return math.degrees(2 * math.atan2(z, w))


def _same_angle(a: float, b: float, period: float = 360.0) -> bool:
    d = (a - b) % period
    return min(d, period - d) < 1e-4


@pytest.mark.parametrize("name", ["two_chairs", "living_room", "corridor_walk"])
def test_geometry_is_the_simulated_scene(client, name):
    """Every box/cylinder part is one of the MuJoCo model's object geoms, in the
    same world pose and size."""
    import mujoco

    from simulation.scene_model import build_scene_model
    from services.schemas import Scene

    scene, instruction = example(name)
    r = client.post("/v1/scenes/geometry", json={"scene": scene, "instruction": instruction})
    assert r.status_code == 200, r.text
    geo = r.json()
    assert geo["up"] == "z" and [o["id"] for o in geo["objects"]] == [o["id"] for o in scene["objects"]]
    assert geo["character"]["position"] == scene["character"]["position"]
    sm = build_scene_model(Scene.model_validate(scene))
    m = sm.model
    for o in geo["objects"]:
        info = sm.objects[o["id"]]
        assert o["kind"] == info.kind and o["color"].startswith("#")
        if o["kind"] == "mesh":
            (part,) = o["parts"]
            v = np.asarray(part["vertices"]).reshape(-1, 3)
            f = np.asarray(part["faces"]).reshape(-1, 3)
            assert f.max() < len(v) and len(f) > 0
            lo, hi = info.bbox_corners.min(axis=0), info.bbox_corners.max(axis=0)
            assert np.allclose(v.min(axis=0), lo, atol=2e-3) and np.allclose(v.max(axis=0), hi, atol=2e-3)
            continue
        assert len(o["parts"]) == len(info.geom_ids)
        for part, gid in zip(o["parts"], info.geom_ids):
            gname = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, gid)
            assert gname == f"obj:{o['id']}:{part['name']}"
            assert np.allclose(part["center"], m.geom_pos[gid], atol=1e-5), gname
            assert _same_angle(part["yaw_deg"], _quat_yaw_deg(m.geom_quat[gid])), gname
            if part["shape"] == "box":
                assert m.geom_type[gid] == mujoco.mjtGeom.mjGEOM_BOX
                assert np.allclose(part["half_extents"], m.geom_size[gid], atol=1e-6), gname
            else:
                assert part["shape"] == "cylinder" and m.geom_type[gid] == mujoco.mjtGeom.mjGEOM_CYLINDER
                assert np.allclose([part["radius"], part["half_height"]], m.geom_size[gid][:2], atol=1e-6)
        if info.seat is not None:
            assert np.allclose(o["seat"]["center"], info.seat.center, atol=1e-5)
            assert np.allclose(o["seat"]["sit_target"], info.seat.sit_target, atol=1e-5)
            assert _same_angle(math.radians(o["seat"]["facing_yaw_deg"]), info.seat.facing_yaw, 2 * math.pi)
        else:
            assert o["seat"] is None
    ext = geo["extent"]
    for o in geo["objects"]:
        assert all(ext["min"][k] <= o["aabb"]["min"][k] + 1e-6 and o["aabb"]["max"][k] <= ext["max"][k] + 1e-6
                   for k in range(3))


def test_geometry_collision_hulls_of_a_mesh(client):
    scene, _ = example("living_room")
    mesh_only = {"character": scene["character"], "objects": [o for o in scene["objects"] if o["kind"] == "mesh"]}
    r = client.post("/v1/scenes/geometry?mesh=collision", json=mesh_only)
    assert r.status_code == 200, r.text
    (obj,) = r.json()["objects"]
    assert len(obj["parts"]) >= 1 and all(p["shape"] == "mesh" and p["name"].startswith("hull") for p in obj["parts"])
    assert obj["seat"] is not None and obj["seatable"]
    assert client.post("/v1/scenes/geometry?mesh=wireframe", json=mesh_only).status_code == 422


@pytest.mark.parametrize("body,loc", [
    ({"scene": {"objects": [{"id": "c", "kind": "chair", "pose": {"position": [1, 0, 0]}, "dims": {"seat_height": 2}}],
                "character": {"position": [0, 0]}}}, ["scene", "objects", 0, "dims", "seat_height"]),
    ({"objects": [], "character": {"position": [0, 0]}, "colour": 1}, ["scene", "colour"]),
    ({"objects": [{"id": "m", "kind": "mesh", "pose": {"position": [1, 0, 0]}, "mesh": {"path": "missing/nothing.obj"}}],
      "character": {"position": [0, 0]}}, ["scene", "objects", 0, "mesh", "path"]),
    ({"scene": {"objects": [], "character": {"position": [0, 0]}}, "extra": 1}, ["extra"]),
])
def test_geometry_errors_name_the_field(client, body, loc):
    r = client.post("/v1/scenes/geometry", json=body)
    assert r.status_code == 422, r.text
    assert loc in [d["loc"] for d in r.json()["detail"]], r.json()


def test_geometry_of_garbage_is_422(client):
    r = client.post("/v1/scenes/geometry", content=b"{nope", headers={"content-type": "application/json"})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["body"]


def test_examples_are_listed_and_valid(client):
    r = client.get("/v1/examples")
    assert r.status_code == 200
    exs = r.json()["examples"]
    names = sorted(p.name for p in EXAMPLES.iterdir() if (p / "scene.json").is_file())
    assert [e["name"] for e in exs] == names and names
    for e in exs:
        scene, instruction = example(e["name"])
        assert e["scene"] == scene and e["instruction"] == instruction
        v = client.post("/v1/scenes/validate", json={"scene": e["scene"], "instruction": e["instruction"]})
        assert v.status_code == 200, (e["name"], v.text)


def test_access_log_masks_keys():
    from api.preview import RedactKeyFilter

    assert any(isinstance(f, RedactKeyFilter) for f in logging.getLogger("uvicorn.access").filters)
    rec = logging.LogRecord("uvicorn.access", logging.INFO, __file__, 1, '%s - "%s %s HTTP/%s" %d',
                            ("127.0.0.1:5", "GET", f"/v1/jobs/abc/events?x=1&key={KEY}&y=2", "1.1", 200), None)
    RedactKeyFilter().filter(rec)
    line = rec.getMessage()
    assert KEY not in line and "key=***" in line and "x=1" in line and "y=2" in line


# ---------------------------------------------------------------------------
# Job events (SSE) on a real server
# ---------------------------------------------------------------------------


def _read_events(resp) -> list[tuple[str, object]]:
    """(kind, data) per SSE event: ('status'|'end'|..., dict) or ('comment', text)."""
    out = []
    event, data = None, []
    for line in resp.iter_lines():
        if line.startswith(":"):
            out.append(("comment", line[1:].strip()))
        elif line.startswith("event:"):
            event = line[6:].strip()
        elif line.startswith("data:"):
            data.append(line[5:].strip())
        elif line == "":
            if event is not None:
                out.append((event, json.loads("\n".join(data)) if data else None))
            event, data = None, []
    return out


def test_events_follow_a_job_to_its_end(procs, queue):
    base = procs.serve(extra_env={"INTERSCENE_API_KEYS": KEY, "INTERSCENE_SSE_POLL_S": "0.05",
                                  "INTERSCENE_SSE_HEARTBEAT_S": "0.2"})
    scene, _ = example("two_chairs")
    auth = {"Authorization": f"Bearer {KEY}"}
    with httpx.Client(base_url=base, timeout=10) as h:
        job = h.post("/v1/jobs", json={"scene": scene, "instruction": {"actions": [{"do": "idle", "seconds": 1}]}},
                     headers=auth).json()["id"]
        url = f"/v1/jobs/{job}/events"
        assert h.get(url).status_code == 401
        assert h.get(url, params={"key": "wrong"}).status_code == 401
        assert h.get(url, headers={"Cookie": "interscene_key=wrong"}).status_code == 401
        assert h.get("/v1/jobs/000000000000000000000000/events", headers=auth).status_code == 404
        assert h.get("/v1/jobs/not-an-id/events", headers=auth).status_code == 404

        def drive():
            d = queue.fetch("sse-test", 2000)
            assert d is not None and d.job_id == job
            time.sleep(0.3)
            assert queue.start(d, "sse-test")[0] == "run"
            for p in (0.25, 0.5, 0.75):
                time.sleep(0.3)
                queue.tick(d, "sse-test", p)
            time.sleep(0.5)  # a heartbeat's worth of silence
            queue.finish(d, "failed", error="the character fell", metrics={"fell": True}, formats=["json"],
                         result_prefix="1-abc")

        t = threading.Thread(target=drive, daemon=True)
        # the key as the page sends it: a percent-encoded cookie
        with h.stream("GET", url, headers={"Cookie": "interscene_key=" + KEY.replace("-", "%2D")}) as resp:
            assert resp.status_code == 200 and resp.headers["content-type"].startswith("text/event-stream")
            assert resp.headers["cache-control"].startswith("no-cache")
            t.start()
            t0 = time.monotonic()
            events = _read_events(resp)  # returns when the server ends the stream
        t.join(5)
        assert time.monotonic() - t0 < 8
        kinds = [k for k, _ in events]
        assert kinds[-1] == "end" and kinds.count("end") == 1
        statuses = [d["status"] for k, d in events if k == "status"]
        assert statuses[0] == "queued" and "running" in statuses and statuses[-1] == "failed"
        progress = [d["progress"] for k, d in events if k == "status" and d["status"] == "running"]
        assert progress == sorted(progress) and 0.75 in progress and len(set(progress)) >= 3
        end = events[-1][1]
        assert end["id"] == job and end["error"] == "the character fell" and end["formats"] == ["json"]
        assert "comment" in kinds  # heartbeats
        # the same stream by ?key= and by header; a finished job ends at once
        for kw in ({"params": {"key": KEY}}, {"headers": auth}):
            with h.stream("GET", url, **kw) as resp:
                assert resp.status_code == 200
                ev = _read_events(resp)
            assert [k for k, _ in ev if k != "comment"] == ["status", "end"] and ev[-1][1]["status"] == "failed"
    logs = procs.logs()
    assert KEY not in logs, "an API key reached the server log"
    assert "key=***" in logs  # the access log line of the ?key= request, masked


# ---------------------------------------------------------------------------
# The page in headless Chromium
# ---------------------------------------------------------------------------

CHROMIUM = os.environ.get("INTERSCENE_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 # WebGL without a GPU: ANGLE on SwiftShader (software Vulkan)
                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]

# Pixels of the character's colour (#ff7a1a, lit and shaded): strongly red over
# green over blue. Furniture browns, greys, path colours and the floor do not pass.
COUNT_CHARACTER_PIXELS = """() => {
  const src = document.querySelector('#canvas');
  const c = document.createElement('canvas');
  c.width = src.width; c.height = src.height;
  const g = c.getContext('2d', {willReadFrequently: true});
  g.drawImage(src, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  let n = 0, other = 0;
  for (let i = 0; i < d.length; i += 4) {
    const r = d[i], gg = d[i + 1], b = d[i + 2];
    if (r > 60 && r > 1.7 * gg && gg > 1.8 * b) n++;
    else if (Math.abs(r - 30) + Math.abs(gg - 37) + Math.abs(b - 48) > 30) other++;
  }
  return {character: n, nonBackground: other, total: d.length / 4};
}"""

POLICY_TASKS = ("follow", "sit", "getup")


def stand_in_models(d: Path) -> Path:
    """ONNX policies for every task the pipeline needs, exported the way the worker
    checks them (manifest with layout, action mapping, timing, sha256), that output
    zero actions (PD to the rest pose). Built with the onnx package only."""
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    from simulation import humanoid as H
    from simulation import observations as O
    from worker.policy import TASK_GOALS

    d.mkdir(parents=True, exist_ok=True)
    policies = {}
    for task, (goal, gdim) in TASK_GOALS.items():
        dim = O.CHARACTER_STATE_DIM + gdim
        w = numpy_helper.from_array(np.zeros((dim, H.NUM_DOF), np.float32), "W")
        b = numpy_helper.from_array(np.zeros(H.NUM_DOF, np.float32), "b")
        graph = helper.make_graph(
            [helper.make_node("MatMul", ["obs", "W"], ["h"]), helper.make_node("Add", ["h", "b"], ["z"]),
             helper.make_node("Tanh", ["z"], ["action"])], f"stand_in_{task}",
            [helper.make_tensor_value_info("obs", TensorProto.FLOAT, ["batch", dim])],
            [helper.make_tensor_value_info("action", TensorProto.FLOAT, ["batch", H.NUM_DOF])], [w, b])
        model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
        model.ir_version = 8
        onnx.checker.check_model(model)
        path = d / f"{task}.onnx"
        path.write_bytes(model.SerializeToString())
        policies[task] = {
            "file": path.name, "sha256": hashlib.sha256(path.read_bytes()).hexdigest(), "obs_dim": dim,
            "observation_layout": [{"name": "character_state", "dim": O.CHARACTER_STATE_DIM},
                                   {"name": goal, "dim": gdim}],
            "action_dim": H.NUM_DOF, "action_offset": [round(float(v), 6) for v in H.ACTION_OFFSET],
            "action_scale": [round(float(v), 6) for v in H.ACTION_SCALE], "joint_names": list(H.JOINT_NAMES),
            "control_dt": H.CONTROL_DT, "physics_dt": H.PHYSICS_DT, "iteration": 0,
            "note": "zero-action stand-in for the preview test",
        }
    (d / "manifest.json").write_text(json.dumps({"version": 1, "policies": policies}, indent=2))
    return d


def models_for_test(tmp_path: Path) -> Path:
    manifest = REPO / "models" / "manifest.json"
    try:
        have = set(json.loads(manifest.read_text()).get("policies", {}))
    except (OSError, ValueError):
        have = set()
    if have >= set(POLICY_TASKS):
        return REPO / "models"
    return stand_in_models(tmp_path / "models")


@pytest.fixture
def browser_page(tmp_path):
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (pip install -e '.[dev]')")
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"Chromium is not installed at {CHROMIUM} (Debian: apt-get install -y chromium)")
    if not (DIST / "index.html").is_file():
        pytest.fail("web/dist is not built: run `npm ci && npm run build` in web/")
    with sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            str(tmp_path / "chromium-profile"), executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
            viewport={"width": 1400, "height": 860}, accept_downloads=True)
        try:
            page = ctx.pages[0] if ctx.pages else ctx.new_page()
            page.set_default_timeout(30_000)
            errors: list[str] = []
            page.on("pageerror", lambda e: errors.append(f"pageerror: {e}"))
            page.on("console", lambda m: errors.append(f"console.error: {m.text}") if m.type == "error"
                    and "401" not in m.text and "Failed to load resource" not in m.text else None)
            yield page, errors
        finally:
            ctx.close()


def _click_sim_point(page, p):
    xy = page.evaluate("(p) => window.interscenePreview.project(p)", list(p))
    assert xy["visible"], p
    page.mouse.move(xy["x"], xy["y"])
    page.mouse.click(xy["x"], xy["y"])


def test_page_end_to_end(procs, browser_page, tmp_path):
    page, errors = browser_page
    models = models_for_test(tmp_path)
    base = procs.serve(extra_env={"INTERSCENE_API_KEYS": KEY, "INTERSCENE_SSE_POLL_S": "0.1"})
    procs.worker("preview-e2e", extra_env={"INTERSCENE_MODELS_DIR": str(models)})

    page.goto(f"{base}/preview")
    # the server needs a key: the page says so, takes it and keeps it
    page.wait_for_selector("#key-section.attention")
    page.fill("#api-key", KEY)
    page.click("#key-save")
    page.wait_for_selector("body[data-ready='1']")
    # an uploaded scene the server rejects: its errors, with field paths, next to the form
    bad = tmp_path / "bad_scene.json"
    bad.write_text(json.dumps({"objects": [{"id": "c", "kind": "chair", "pose": {"position": [1, 0, 0]},
                                            "dims": {"seat_height": 2}}], "character": {"position": [0, 0]}}))
    page.set_input_files("#scene-file", str(bad))
    page.wait_for_selector("#scene-errors .error")
    assert "scene.objects[0].dims.seat_height" in page.inner_text("#scene-errors")
    page.select_option("#example-select", "two_chairs")
    page.wait_for_function("document.querySelector('#scene-info').textContent.includes('2 objects')")
    assert page.locator("#action-list > li").count() == 2
    assert page.locator("#scene-errors .error").count() == 0
    page.wait_for_function("window.interscenePreview.renders() > 0")
    rest = page.evaluate(COUNT_CHARACTER_PIXELS)
    assert rest["character"] > 150, rest  # the character standing at its start

    # compose: walk to a floor point and sit on a chair picked in the 3D view
    page.click("button[data-add='walk_to']")
    page.wait_for_selector("#hint:not([hidden])")
    _click_sim_point(page, (0.6, -0.6, 0.0))
    page.wait_for_selector("#hint", state="hidden")
    row = page.locator("#action-list > li").nth(2)
    x, y = (float(row.locator("input.coord").nth(k).input_value()) for k in (0, 1))
    assert abs(x - 0.6) < 0.05 and abs(y + 0.6) < 0.05, (x, y)
    page.click("button[data-add='sit']")
    page.locator("#action-list > li").nth(3).locator("select").select_option("")
    _click_sim_point(page, (-1.0, 1.2, 0.46))  # the stool's seat
    assert page.locator("#action-list > li").nth(3).locator("select").input_value() == "stool_1"
    # a bad value: the server's 422 shows next to the row it names
    page.click("button[data-add='idle']")
    idle = page.locator("#action-list > li").nth(4)
    idle.locator("input.seconds").fill("0")
    idle.locator("input.seconds").dispatch_event("change")
    page.fill("#opt-max-seconds", "3")
    page.click("#submit")
    page.wait_for_selector("#action-list > li.has-error")
    assert "greater than 0" in idle.locator(".row-errors").inner_text()
    assert "rejected" in page.inner_text("#submit-errors")
    idle.locator("input.seconds").fill("0.5")
    idle.locator("input.seconds").dispatch_event("change")

    # a short job: at most 3 simulated seconds
    page.click("#submit")
    page.wait_for_function("['succeeded', 'failed'].includes(document.querySelector('#job-status').textContent)",
                           timeout=120_000)
    status = page.inner_text("#job-status")
    st = page.evaluate("({n: window.interscenePreview.state.sseEvents, src: window.interscenePreview.state.progressSource})")
    assert st["n"] >= 2 and st["src"] == "sse", st  # live over the event stream, not polling
    page.wait_for_selector("body[data-clip]")
    n = int(page.inner_text("#frame").split("/")[1])
    assert n >= 2
    assert page.locator("#segments .segment").count() >= 1
    assert page.locator("#metrics-table tbody tr").count() == 5
    if status == "failed":  # shown clearly, and the partial clip still plays
        banner = page.inner_text("#banner")
        assert "Job failed" in banner and "partial clip" in banner
        assert page.locator("#segments .fail-mark").count() == 1
        assert page.locator("#result-summary .badge.partial").count() == 1

    # scrub: first and last frame, the character drawn and moving
    page.focus("#scrub")
    page.keyboard.press("Home")
    assert page.inner_text("#frame") == f"frame 1 / {n}"
    page.wait_for_timeout(150)
    first = page.evaluate("document.querySelector('#canvas').toDataURL()")
    page.keyboard.press("End")
    assert page.inner_text("#frame") == f"frame {n} / {n}"
    for _ in range(min(3, n - 1)):
        page.keyboard.press("ArrowLeft")
    assert page.inner_text("#frame") == f"frame {n - min(3, n - 1)} / {n}"
    page.wait_for_timeout(150)
    assert page.evaluate("document.querySelector('#canvas').toDataURL()") != first
    shown = page.evaluate(COUNT_CHARACTER_PIXELS)
    assert shown["character"] > 150 and shown["nonBackground"] > 0.3 * shown["total"], shown
    page.uncheck("#layer-character")
    page.wait_for_timeout(150)
    hidden = page.evaluate(COUNT_CHARACTER_PIXELS)
    assert hidden["character"] < 0.05 * shown["character"], (shown, hidden)
    page.check("#layer-character")

    # play: from the first frame to the end, where it stops by itself; pause
    page.focus("#scrub")
    page.keyboard.press("Home")
    tl = "window.interscenePreview.timeline"
    assert page.evaluate(f"{tl}.t") == 0
    page.select_option("#speed", "0.25")
    page.click("#play")
    page.wait_for_function(f"{tl}.t > 0.05", timeout=20_000)
    page.wait_for_function(f"!{tl}.playing", timeout=30_000)
    assert page.evaluate(f"{tl}.t === {tl}.duration") and page.inner_text("#play") == "▶"
    assert page.inner_text("#frame") == f"frame {n} / {n}"
    page.click("#play")  # from the start again
    page.click("#play")  # pause
    assert not page.evaluate(f"{tl}.playing")
    t_paused = page.evaluate(f"{tl}.t")
    page.wait_for_timeout(200)
    assert page.evaluate(f"{tl}.t") == t_paused
    page.select_option("#speed", "1")

    # downloads: json is the clip; the other formats answer whatever the server says
    with page.expect_download() as dl:
        page.click("#downloads button[data-format='json']")
    clip = json.loads(Path(dl.value.path()).read_text())
    assert len(clip["frames"]["time"]) == n
    for fmt in ("npz", "bvh"):
        got: list = []
        page.once("download", lambda d: got.append(d))
        page.click(f"#downloads button[data-format='{fmt}']")
        page.wait_for_function(f"""() => document.querySelector('#download-errors [data-format="{fmt}"]')
                                   || !document.querySelector('#downloads button[data-format="{fmt}"]').disabled""")
        page.wait_for_timeout(300)
        err = page.locator(f"#download-errors [data-format='{fmt}']")
        assert got or err.count() == 1, fmt
        if fmt == "npz":
            assert got and err.count() == 0

    shot = os.environ.get("INTERSCENE_PREVIEW_SCREENSHOT")
    if shot:
        page.set_viewport_size({"width": 1440, "height": 960})
        page.locator("#instruction-section").evaluate("e => e.scrollIntoView()")
        page.focus("#scrub")
        page.keyboard.press("Home")
        for _ in range(int(0.6 * (n - 1))):
            page.keyboard.press("ArrowRight")
        page.mouse.move(5, 5)
        page.wait_for_timeout(300)
        page.screenshot(path=str(REPO / shot))
    assert not errors, errors
