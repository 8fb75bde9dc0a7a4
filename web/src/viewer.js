// The 3D view: furniture from /v1/scenes/geometry, the character from
// /v1/character posed per clip frame, paths, instruction markers, picking.
//
// Everything is built in the simulation's coordinates (metres, z up) inside one
// group turned -90 degrees about x, which maps MuJoCo's z-up onto three.js's y-up:
// (x, y, z) -> (x, z, -y). Quaternions arrive as (w, x, y, z).

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

export const CHARACTER_COLOR = 0xff7a1a;
const PLANNED_COLOR = 0x38bdf8;
const REPLANNED_COLOR = 0xe879f9;
const MARKER_COLOR = 0xfacc15;
const TRAIL_COLOR = 0xf8fafc;
const TALL = 1.6; // objects taller than this (walls) are drawn see-through

function quatWXYZ(q) {
  return new THREE.Quaternion(q[1], q[2], q[3], q[0]);
}

function disposeTree(obj) {
  obj.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    if (o.material) {
      for (const m of Array.isArray(o.material) ? o.material : [o.material]) m.dispose();
    }
  });
}

function clearGroup(g) {
  for (const c of [...g.children]) {
    g.remove(c);
    disposeTree(c);
  }
}

/** A flat strip along a polyline on the floor (WebGL lines are 1 px wide). */
function ribbonGeometry(points, width, z, dash = 0) {
  const pos = [];
  const half = width / 2;
  const pushQuad = (a, b) => {
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len = Math.hypot(dx, dy);
    if (len < 1e-6) return;
    const nx = (-dy / len) * half;
    const ny = (dx / len) * half;
    const p1 = [a[0] + nx, a[1] + ny, z];
    const p2 = [a[0] - nx, a[1] - ny, z];
    const p3 = [b[0] + nx, b[1] + ny, z];
    const p4 = [b[0] - nx, b[1] - ny, z];
    pos.push(...p1, ...p2, ...p3, ...p3, ...p2, ...p4);
  };
  if (!dash) {
    for (let i = 0; i + 1 < points.length; i++) pushQuad(points[i], points[i + 1]);
  } else {
    // dashes of length `dash` with equal gaps, continuing across vertices
    let on = true;
    let left = dash;
    for (let i = 0; i + 1 < points.length; i++) {
      let a = points[i];
      const b = points[i + 1];
      let seg = Math.hypot(b[0] - a[0], b[1] - a[1]);
      while (seg > 1e-9) {
        const step = Math.min(seg, left);
        const t = step / seg;
        const m = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
        if (on) pushQuad(a, m);
        a = m;
        seg -= step;
        left -= step;
        if (left <= 1e-9) {
          on = !on;
          left = dash;
        }
      }
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  return g;
}

function flatMaterial(color, opacity = 1) {
  return new THREE.MeshBasicMaterial({
    color, transparent: opacity < 1, opacity, side: THREE.DoubleSide, depthWrite: opacity >= 1,
    polygonOffset: true, polygonOffsetFactor: -2, polygonOffsetUnits: -2,
  });
}

export class Viewer {
  constructor(canvas, labelsEl) {
    this.canvas = canvas;
    this.labelsEl = labelsEl;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x1e2530);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 400);
    this.camera.position.set(4, 4, 6);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.controls.addEventListener('change', () => this.requestRender());

    this.world = new THREE.Group(); // simulation coordinates, z up
    this.world.rotation.x = -Math.PI / 2;
    this.scene.add(this.world);
    this.floor = new THREE.Group();
    this.furniture = new THREE.Group();
    this.markers = new THREE.Group();
    this.paths = new THREE.Group();
    this.trail = new THREE.Group();
    this.character = new THREE.Group();
    this.world.add(this.floor, this.furniture, this.markers, this.paths, this.trail, this.character);

    this.scene.add(new THREE.HemisphereLight(0xe4ecf7, 0x4a4236, 1.25));
    this.sun = new THREE.DirectionalLight(0xffffff, 1.9);
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(2048, 2048);
    this.sun.shadow.bias = -0.0008;
    this.scene.add(this.sun, this.sun.target);

    this.objectMeshes = []; // pickable meshes (userData.objectId)
    this.objectGroups = new Map();
    this.labels = []; // {el, pos: Vector3 in world (sim) coords, layer}
    this.bodies = []; // THREE.Group per character body
    this.characterDoc = null;
    this.pickMode = null; // null | 'object' | 'floor' | 'any'
    this.pickFilter = null; // (objectDoc) => bool
    this.onPick = null;
    this.onHover = null;
    this.hovered = null;
    this.showLabels = true;
    this.raycaster = new THREE.Raycaster();
    this._pending = false;
    this.renderCount = 0;

    this._buildFloor({ min: [-5, -5, 0], max: [5, 5, 2] }, null);
    this._bindPointer();
    const ro = new ResizeObserver(() => this.resize());
    ro.observe(canvas.parentElement);
    this.resize();
  }

  // -- rendering ------------------------------------------------------------
  resize() {
    const el = this.canvas.parentElement;
    const w = Math.max(1, el.clientWidth);
    const h = Math.max(1, el.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this._pending) return;
    this._pending = true;
    requestAnimationFrame(() => {
      this._pending = false;
      this.render();
    });
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this._updateLabels();
    this.renderCount += 1;
  }

  /** A point in simulation coordinates -> CSS pixels relative to the page. */
  project(p) {
    const v = this.world.localToWorld(new THREE.Vector3(p[0], p[1], p[2] || 0));
    v.project(this.camera);
    const r = this.canvas.getBoundingClientRect();
    return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height, visible: v.z < 1 };
  }

  // -- floor ------------------------------------------------------------------
  _buildFloor(extent, bounds) {
    clearGroup(this.floor);
    const cx = (extent.min[0] + extent.max[0]) / 2;
    const cy = (extent.min[1] + extent.max[1]) / 2;
    const size = Math.max(10, Math.ceil(Math.max(extent.max[0] - extent.min[0], extent.max[1] - extent.min[1]) + 6));
    const ox = Math.round(cx);
    const oy = Math.round(cy);
    const plane = new THREE.Mesh(
      new THREE.PlaneGeometry(size, size),
      new THREE.MeshStandardMaterial({ color: 0xaab0b8, roughness: 0.95, metalness: 0 }),
    );
    plane.position.set(ox, oy, 0);
    plane.receiveShadow = true;
    plane.userData.floor = true;
    this.floorPlane = plane;
    this.floor.add(plane);
    const grid = new THREE.GridHelper(size, size, 0x6b7380, 0x8d949e);
    grid.rotation.x = Math.PI / 2; // GridHelper lies in its xz plane; ours is xy
    grid.position.set(ox, oy, 0.002);
    grid.material.transparent = true;
    grid.material.opacity = 0.7;
    this.floor.add(grid);
    const axes = new THREE.AxesHelper(0.6);
    axes.position.z = 0.004;
    this.floor.add(axes);
    if (bounds) {
      const [x0, y0] = bounds.min;
      const [x1, y1] = bounds.max;
      const pts = [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]];
      const m = new THREE.Mesh(ribbonGeometry(pts, 0.03, 0.006), flatMaterial(0xf5c542, 0.9));
      this.floor.add(m);
    }
  }

  // -- scene ------------------------------------------------------------------
  setScene(geom) {
    clearGroup(this.furniture);
    this.objectMeshes = [];
    this.objectGroups.clear();
    this._clearLabels('object');
    for (const obj of geom.objects) {
      const g = new THREE.Group();
      g.userData = { objectId: obj.id, doc: obj };
      const height = obj.aabb.max[2] - obj.aabb.min[2];
      const tall = obj.kind === 'box' && height > TALL;
      const mat = new THREE.MeshStandardMaterial({
        color: obj.color, roughness: 0.8, metalness: 0,
        transparent: tall, opacity: tall ? 0.42 : 1, depthWrite: !tall,
      });
      for (const part of obj.parts) {
        const mesh = this._partMesh(part, mat);
        mesh.castShadow = !tall;
        mesh.receiveShadow = true;
        mesh.userData.objectId = obj.id;
        g.add(mesh);
        this.objectMeshes.push(mesh);
      }
      this.furniture.add(g);
      this.objectGroups.set(obj.id, g);
      if (!tall) {
        const top = new THREE.Vector3((obj.aabb.min[0] + obj.aabb.max[0]) / 2,
          (obj.aabb.min[1] + obj.aabb.max[1]) / 2, obj.aabb.max[2] + 0.15);
        this._addLabel(obj.id, top, 'object', obj.seatable ? 'seat' : '');
      }
    }
    this._buildFloor(geom.extent, geom.bounds);
    this._fitShadow(geom.extent);
    this.frame(geom.extent);
    this.requestRender();
  }

  _partMesh(part, mat) {
    let geo;
    if (part.shape === 'box') {
      const [hx, hy, hz] = part.half_extents;
      geo = new THREE.BoxGeometry(2 * hx, 2 * hy, 2 * hz);
    } else if (part.shape === 'cylinder') {
      geo = new THREE.CylinderGeometry(part.radius, part.radius, 2 * part.half_height, 32);
      geo.rotateX(Math.PI / 2); // three's cylinders stand along y; ours along z
    } else {
      geo = new THREE.BufferGeometry();
      geo.setAttribute('position', new THREE.Float32BufferAttribute(part.vertices, 3));
      geo.setIndex(part.faces);
      geo = geo.toNonIndexed(); // flat shading: one normal per face
      geo.computeVertexNormals();
      return new THREE.Mesh(geo, mat); // vertices are already in world coordinates
    }
    const mesh = new THREE.Mesh(geo, mat);
    mesh.position.set(...part.center);
    mesh.rotation.z = THREE.MathUtils.degToRad(part.yaw_deg || 0);
    return mesh;
  }

  _fitShadow(extent) {
    const cx = (extent.min[0] + extent.max[0]) / 2;
    const cy = (extent.min[1] + extent.max[1]) / 2;
    const r = Math.max(3, 0.6 * Math.hypot(extent.max[0] - extent.min[0], extent.max[1] - extent.min[1]) + 1.5);
    const target = this.world.localToWorld(new THREE.Vector3(cx, cy, 0));
    this.sun.target.position.copy(target);
    this.sun.position.copy(this.world.localToWorld(new THREE.Vector3(cx - 0.45 * r, cy - 0.8 * r, 1.6 * r)));
    const cam = this.sun.shadow.camera;
    cam.left = -r; cam.right = r; cam.top = r; cam.bottom = -r;
    cam.near = 0.1; cam.far = 5 * r;
    cam.updateProjectionMatrix();
  }

  /** Point the camera at an extent ({min, max} in simulation coordinates). */
  frame(extent) {
    const c = [(extent.min[0] + extent.max[0]) / 2, (extent.min[1] + extent.max[1]) / 2, 0.4];
    const span = Math.max(2.5, Math.hypot(extent.max[0] - extent.min[0], extent.max[1] - extent.min[1]));
    const d = span * 0.95 + 1.5;
    const target = this.world.localToWorld(new THREE.Vector3(...c));
    const eye = this.world.localToWorld(new THREE.Vector3(c[0] - 0.35 * d, c[1] - 0.85 * d, c[2] + 0.75 * d));
    this.camera.position.copy(eye);
    this.controls.target.copy(target);
    this.controls.update();
    this.requestRender();
  }

  highlight(objectId, on) {
    const g = this.objectGroups.get(objectId);
    if (!g) return;
    g.traverse((o) => {
      if (o.material && o.material.emissive) o.material.emissive.setHex(on ? 0x3a5f8a : 0x000000);
    });
    this.requestRender();
  }

  // -- labels -----------------------------------------------------------------
  _addLabel(text, pos, layer, cls = '') {
    const el = document.createElement('div');
    el.className = `label ${layer} ${cls}`.trim();
    el.textContent = text;
    this.labelsEl.appendChild(el);
    this.labels.push({ el, pos, layer });
  }

  _clearLabels(layer) {
    this.labels = this.labels.filter((l) => {
      if (l.layer !== layer) return true;
      l.el.remove();
      return false;
    });
  }

  setLabelsVisible(on) {
    this.showLabels = on;
    this.labelsEl.hidden = !on;
    this.requestRender();
  }

  _updateLabels() {
    if (!this.showLabels) return;
    const r = this.canvas.getBoundingClientRect();
    const v = new THREE.Vector3();
    for (const l of this.labels) {
      v.copy(l.pos);
      this.world.localToWorld(v);
      v.project(this.camera);
      const hidden = v.z > 1 || Math.abs(v.x) > 1.05 || Math.abs(v.y) > 1.05;
      l.el.style.display = hidden ? 'none' : '';
      if (!hidden) {
        l.el.style.transform = `translate(${((v.x + 1) / 2) * r.width}px, ${((1 - v.y) / 2) * r.height}px) translate(-50%, -100%)`;
      }
    }
  }

  // -- character --------------------------------------------------------------
  setCharacter(doc) {
    this.characterDoc = doc;
    clearGroup(this.character);
    this.bodies = [];
    const skin = new THREE.MeshStandardMaterial({ color: CHARACTER_COLOR, roughness: 0.55, metalness: 0.05 });
    for (const b of doc.bodies) {
      const g = new THREE.Group();
      g.name = b.name;
      for (const gd of b.geoms) {
        let geo;
        if (gd.type === 'sphere') geo = new THREE.SphereGeometry(gd.size[0], 20, 14);
        else if (gd.type === 'capsule') {
          geo = new THREE.CapsuleGeometry(gd.size[0], 2 * gd.size[1], 6, 16);
          geo.rotateX(Math.PI / 2); // MuJoCo capsules run along their local z
        } else geo = new THREE.BoxGeometry(2 * gd.size[0], 2 * gd.size[1], 2 * gd.size[2]);
        const m = new THREE.Mesh(geo, skin);
        m.position.set(...gd.pos);
        m.quaternion.copy(quatWXYZ(gd.quat));
        m.castShadow = true;
        g.add(m);
      }
      this.character.add(g);
      this.bodies.push(g);
    }
    this.requestRender();
  }

  /** The rest pose standing at (x, y) facing yawDeg (before any clip). */
  restPose(x, y, yawDeg) {
    const doc = this.characterDoc;
    if (!doc) return;
    const pos = [];
    const quat = [];
    const yaw = THREE.MathUtils.degToRad(yawDeg || 0);
    const q0 = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), yaw);
    doc.bodies.forEach((b, i) => {
      if (b.parent < 0) {
        pos[i] = new THREE.Vector3(x, y, doc.standing_root_height);
        quat[i] = q0.clone();
      } else {
        pos[i] = new THREE.Vector3(...b.pos).applyQuaternion(quat[b.parent]).add(pos[b.parent]);
        quat[i] = quat[b.parent].clone();
      }
    });
    this.bodies.forEach((g, i) => {
      g.position.copy(pos[i]);
      g.quaternion.copy(quat[i]);
    });
    this.requestRender();
  }

  /** Pose from a clip: interpolates frames f and f+1 by a in [0, 1]. */
  poseFrame(frames, f, a = 0) {
    const n = frames.body_pos.length;
    const f1 = Math.min(f + 1, n - 1);
    const P0 = frames.body_pos[f];
    const P1 = frames.body_pos[f1];
    const Q0 = frames.body_quat[f];
    const Q1 = frames.body_quat[f1];
    const qa = new THREE.Quaternion();
    const qb = new THREE.Quaternion();
    this.bodies.forEach((g, i) => {
      const p0 = P0[i];
      const p1 = P1[i];
      if (!p0 || p0.some((v) => v === null)) return; // a diverged frame
      g.position.set(p0[0] + (p1[0] - p0[0]) * a, p0[1] + (p1[1] - p0[1]) * a, p0[2] + (p1[2] - p0[2]) * a);
      qa.copy(quatWXYZ(Q0[i]));
      qb.copy(quatWXYZ(Q1[i]));
      g.quaternion.copy(qa.slerp(qb, a));
    });
    this.requestRender();
  }

  setLayerVisible(name, on) {
    this[name].visible = on;
    this.requestRender();
  }

  // -- paths, trail, markers ----------------------------------------------------
  setPaths(paths) {
    clearGroup(this.paths);
    paths.forEach((p, i) => {
      const replanned = p.kind !== 'planned';
      const pts = p.trajectory && p.trajectory.length > 1 ? p.trajectory : p.points;
      if (!pts || pts.length < 2) return;
      const z = 0.012 + 0.001 * (i % 5);
      const color = replanned ? REPLANNED_COLOR : PLANNED_COLOR;
      const ribbon = new THREE.Mesh(ribbonGeometry(pts, replanned ? 0.03 : 0.04, z, replanned ? 0.12 : 0),
        flatMaterial(color, 0.95));
      ribbon.userData.path = p;
      this.paths.add(ribbon);
      for (const w of p.points || []) {
        const dot = new THREE.Mesh(new THREE.CircleGeometry(0.05, 20), flatMaterial(color, 0.95));
        dot.position.set(w[0], w[1], z + 0.001);
        this.paths.add(dot);
      }
    });
    this.requestRender();
  }

  setTrail(rootPos) {
    clearGroup(this.trail);
    if (!rootPos || rootPos.length < 2) {
      this.trailLine = null;
      return;
    }
    const arr = new Float32Array(rootPos.length * 3);
    rootPos.forEach((p, i) => {
      arr[3 * i] = p[0] ?? 0;
      arr[3 * i + 1] = p[1] ?? 0;
      arr[3 * i + 2] = 0.02;
    });
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(arr, 3));
    this.trailLine = new THREE.Line(g, new THREE.LineBasicMaterial({ color: TRAIL_COLOR, transparent: true, opacity: 0.85 }));
    this.trail.add(this.trailLine);
    this.requestRender();
  }

  setTrailFrame(f) {
    if (this.trailLine) this.trailLine.geometry.setDrawRange(0, f + 1);
  }

  /** Markers of the composed instruction: walk targets, follow paths, numbered. */
  setMarkers(actions) {
    clearGroup(this.markers);
    this._clearLabels('marker');
    actions.forEach((a, i) => {
      const n = String(i + 1);
      if (a.do === 'walk_to' && a.target === 'position' && a.position) {
        const ring = new THREE.Mesh(new THREE.RingGeometry(0.1, 0.16, 28), flatMaterial(MARKER_COLOR, 0.95));
        ring.position.set(a.position[0], a.position[1], 0.01);
        this.markers.add(ring);
        this._addLabel(n, new THREE.Vector3(a.position[0], a.position[1], 0.25), 'marker');
      } else if (a.do === 'follow' && a.path && a.path.length) {
        if (a.path.length > 1) {
          this.markers.add(new THREE.Mesh(ribbonGeometry(a.path, 0.03, 0.009, 0.08), flatMaterial(MARKER_COLOR, 0.9)));
        }
        a.path.forEach((p) => {
          const dot = new THREE.Mesh(new THREE.CircleGeometry(0.06, 20), flatMaterial(MARKER_COLOR, 0.95));
          dot.position.set(p[0], p[1], 0.01);
          this.markers.add(dot);
        });
        const last = a.path[a.path.length - 1];
        this._addLabel(n, new THREE.Vector3(last[0], last[1], 0.25), 'marker');
      }
    });
    this.requestRender();
  }

  // -- picking ----------------------------------------------------------------
  _bindPointer() {
    let down = null;
    this.canvas.addEventListener('pointerdown', (e) => {
      down = { x: e.clientX, y: e.clientY };
    });
    this.canvas.addEventListener('pointerup', (e) => {
      if (!down) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      down = null;
      if (moved > 5 || e.button !== 0) return;
      const hit = this._hit(e);
      if (hit && this.onPick) this.onPick(hit);
    });
    this.canvas.addEventListener('pointermove', (e) => {
      if (e.buttons) return;
      const hit = this._hit(e);
      const id = hit && hit.type === 'object' && this._pickable(hit.doc) ? hit.id : null;
      if (id !== this.hovered) {
        if (this.hovered) this.highlight(this.hovered, false);
        this.hovered = id;
        if (id && this.pickMode && this.pickMode !== 'floor') this.highlight(id, true);
      }
      this.canvas.style.cursor = this.pickMode ? (id || (hit && hit.type === 'floor' && this.pickMode !== 'object')
        ? 'crosshair' : 'not-allowed') : (id ? 'pointer' : '');
      if (this.onHover) this.onHover(hit);
    });
    this.canvas.addEventListener('pointerleave', () => {
      if (this.hovered) this.highlight(this.hovered, false);
      this.hovered = null;
      if (this.onHover) this.onHover(null);
    });
  }

  _pickable(doc) {
    return !this.pickFilter || this.pickFilter(doc);
  }

  _hit(e) {
    const r = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    const hits = this.raycaster.intersectObjects([...this.objectMeshes, this.floorPlane], false);
    for (const h of hits) {
      const local = this.world.worldToLocal(h.point.clone());
      const point = [local.x, local.y, local.z];
      if (h.object.userData.floor) return { type: 'floor', point };
      const id = h.object.userData.objectId;
      const group = this.objectGroups.get(id);
      const doc = group && group.userData.doc;
      // see-through walls do not catch clicks meant for what is behind them
      if (doc && doc.kind === 'box' && doc.aabb.max[2] - doc.aabb.min[2] > TALL) continue;
      return { type: 'object', id, doc, point };
    }
    return null;
  }
}
