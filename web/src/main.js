// InterScene preview: scene -> instruction -> job (live over SSE) -> clip playback.
import './style.css';
import { ApiError, formatLoc, getJSON, getKey, postJSON, request, setKey, syncKeyCookie } from './api.js';
import { Composer, fromInstruction, toInstruction } from './composer.js';
import { Timeline } from './timeline.js';
import { Viewer } from './viewer.js';

const $ = (sel) => document.querySelector(sel);
const FORMATS = ['npz', 'json', 'bvh', 'glb', 'mp4'];
const TERMINAL = new Set(['succeeded', 'failed', 'canceled']);

const state = {
  examples: [],
  scene: null, // the scene JSON being edited
  sceneName: '',
  geometry: null,
  character: null,
  job: null, // {id, record}
  clip: null,
  clipPartial: false,
  es: null,
  poll: 0,
  sseEvents: 0, // status/end events received over SSE (the tests read this)
  progressSource: '',
  pick: null, // {uid, mode} | {mode: 'start'}
};

const viewer = new Viewer($('#canvas'), $('#labels'));
const timeline = new Timeline($('#timeline'), onFrame);
const composer = new Composer($('#action-list'), $('#actions-empty'), {
  onChange: (actions) => {
    viewer.setMarkers(actions);
    updateSubmit();
  },
  onPick: (action, mode) => startPick({ uid: action.uid, mode }),
});

// -- small helpers -------------------------------------------------------------
function setErrors(container, items) {
  container.replaceChildren();
  for (const it of items) {
    const li = document.createElement('div');
    li.className = 'error';
    if (it.loc && it.loc.length) {
      const code = document.createElement('code');
      code.textContent = formatLoc(it.loc);
      li.append(code, ' ', it.msg);
    } else li.textContent = it.msg;
    container.append(li);
  }
}

function clearAllErrors() {
  for (const id of ['#scene-errors', '#instruction-errors', '#options-errors', '#submit-errors']) setErrors($(id), []);
  composer.setErrors(new Map());
}

/** 422 field errors next to the fields they name. */
function showFieldErrors(errors) {
  const scene = [];
  const instr = [];
  const opts = [];
  const other = [];
  const rows = new Map();
  for (const e of errors) {
    const loc = e.loc || [];
    if (loc[0] === 'instruction' && loc[1] === 'actions' && typeof loc[2] === 'number' && loc[2] < composer.actions.length) {
      const rest = loc.slice(3);
      const msg = rest.length ? `${formatLoc(rest)}: ${e.msg}` : e.msg;
      rows.set(loc[2], [...(rows.get(loc[2]) || []), msg]);
      instr.push(e);
    } else if (loc[0] === 'instruction') instr.push(e);
    else if (loc[0] === 'scene') scene.push(e);
    else if (loc[0] === 'options') opts.push(e);
    else other.push(e);
  }
  composer.setErrors(rows);
  setErrors($('#scene-errors'), scene);
  setErrors($('#instruction-errors'), instr);
  setErrors($('#options-errors'), opts);
  setErrors($('#submit-errors'), [{ msg: `The server rejected the request: ${errors.length} problem${errors.length === 1 ? '' : 's'} (marked above).` }, ...other]);
}

function showBanner(kind, html) {
  const b = $('#banner');
  if (!kind) {
    b.hidden = true;
    return;
  }
  b.hidden = false;
  b.className = kind;
  b.replaceChildren(...html);
}

function needsKey(err) {
  if (err instanceof ApiError && err.status === 401) {
    $('#key-section').classList.add('attention');
    $('#key-status').textContent = getKey() ? 'The server refused this API key.' : 'This server needs an API key.';
    $('#api-key').focus();
    return true;
  }
  return false;
}

// -- API key -------------------------------------------------------------------
function initKey() {
  $('#api-key').value = getKey();
  $('#key-status').textContent = getKey() ? 'Key saved in this browser.' : 'No key set.';
  syncKeyCookie();
  const save = () => {
    setKey($('#api-key').value.trim());
    $('#key-section').classList.remove('attention');
    $('#key-status').textContent = getKey() ? 'Key saved in this browser.' : 'No key set.';
    loadBasics();
  };
  $('#key-form').addEventListener('submit', (e) => {
    e.preventDefault();
    save();
  });
}

// -- scene -------------------------------------------------------------------------
async function loadBasics() {
  try {
    if (!state.character) {
      state.character = await getJSON('/v1/character');
      viewer.setCharacter(state.character);
      showStart();
    }
    const { examples } = await getJSON('/v1/examples');
    state.examples = examples;
    const sel = $('#example-select');
    const current = sel.value;
    sel.replaceChildren(new Option('Load an example…', ''));
    for (const ex of examples) sel.append(new Option(`${ex.title} — ${ex.summary}`, ex.name));
    sel.value = current;
    document.body.dataset.ready = '1';
  } catch (err) {
    if (!needsKey(err)) setErrors($('#scene-errors'), [{ msg: `Could not reach the server: ${err.message}` }]);
  }
}

async function useScene(scene, instruction, name) {
  clearAllErrors();
  $('#scene-info').textContent = 'Loading geometry…';
  let geometry;
  try {
    geometry = await postJSON('/v1/scenes/geometry', { scene });
  } catch (err) {
    if (needsKey(err)) return;
    $('#scene-info').textContent = `${name}: not loaded.`;
    if (err.status === 422) setErrors($('#scene-errors'), err.fieldErrors);
    else setErrors($('#scene-errors'), [{ msg: err.message }]);
    return;
  }
  state.scene = scene;
  state.sceneName = name;
  state.geometry = geometry;
  viewer.setScene(geometry);
  composer.setObjects(geometry.objects);
  if (instruction) composer.setActions(fromInstruction(instruction));
  renderObjectList();
  clearResult();
  showStart();
  $('#scene-info').textContent = `${name}: ${geometry.objects.length} objects${geometry.bounds ? ', bounded' : ''}.`;
  $('#move-start').disabled = false;
  updateSubmit();
}

function renderObjectList() {
  const ul = $('#object-list');
  ul.replaceChildren();
  for (const o of state.geometry.objects) {
    const li = document.createElement('li');
    li.textContent = o.id;
    const kind = document.createElement('span');
    kind.className = 'kind';
    kind.textContent = o.kind + (o.seat_error ? ' (no seat)' : '');
    li.append(kind);
    li.title = o.seat_error || `${o.kind} at (${o.position[0]}, ${o.position[1]})`;
    li.addEventListener('mouseenter', () => viewer.highlight(o.id, true));
    li.addEventListener('mouseleave', () => viewer.highlight(o.id, false));
    ul.append(li);
  }
}

function showStart() {
  if (!state.character) return;
  const c = state.scene ? state.scene.character : { position: [0, 0], yaw_deg: 0 };
  if (!state.clip) viewer.restPose(c.position[0], c.position[1], c.yaw_deg || 0);
  $('#start-info').textContent = state.scene
    ? `start (${c.position[0].toFixed(2)}, ${c.position[1].toFixed(2)}), facing ${(c.yaw_deg || 0).toFixed(0)}°` : '';
}

function initScene() {
  $('#example-select').addEventListener('change', (e) => {
    const ex = state.examples.find((x) => x.name === e.target.value);
    if (ex) useScene(structuredClone(ex.scene), ex.instruction, ex.title);
  });
  $('#scene-file').addEventListener('change', async (e) => {
    const file = e.target.files && e.target.files[0];
    e.target.value = '';
    if (!file) return;
    let data;
    try {
      data = JSON.parse(await file.text());
    } catch (err) {
      setErrors($('#scene-errors'), [{ loc: ['file'], msg: `${file.name} is not valid JSON: ${err.message}` }]);
      return;
    }
    $('#example-select').value = '';
    if (data && typeof data === 'object' && data.scene) useScene(data.scene, data.instruction || null, file.name);
    else useScene(data, null, file.name);
  });
  $('#move-start').addEventListener('click', () => startPick({ mode: 'start' }));
}

// -- picking ------------------------------------------------------------------------
const PICK_HINTS = {
  object: 'Click a chair, stool, sofa or mesh to sit on.',
  walk: 'Click the floor where to walk to, or an object to walk to.',
  path: 'Click floor points for the path, in order. Done when finished.',
  start: 'Click the floor where the character starts.',
};

function startPick(pick) {
  if (!state.geometry) return;
  state.pick = pick;
  viewer.pickMode = pick.mode === 'object' ? 'object' : pick.mode === 'walk' ? 'any' : 'floor';
  viewer.pickFilter = pick.mode === 'object' ? (doc) => doc.seatable : null;
  composer.setPicking(pick.uid ?? null);
  $('#hint-text').textContent = `${pick.uid ? `Action ${composer.actions.findIndex((a) => a.uid === pick.uid) + 1}: ` : ''}${PICK_HINTS[pick.mode]} (Esc cancels)`;
  $('#hint').hidden = false;
  $('#hint-done').hidden = pick.mode !== 'path';
}

function endPick() {
  state.pick = null;
  viewer.pickMode = null;
  viewer.pickFilter = null;
  if (viewer.hovered) viewer.highlight(viewer.hovered, false);
  composer.setPicking(null);
  $('#hint').hidden = true;
}

viewer.onPick = (hit) => {
  const pick = state.pick;
  if (!pick) return;
  if (pick.mode === 'start') {
    if (hit.type !== 'floor') return;
    state.scene.character.position = [Math.round(hit.point[0] * 100) / 100, Math.round(hit.point[1] * 100) / 100];
    clearResult();
    showStart();
    endPick();
    return;
  }
  if (composer.applyPick(pick.uid, hit)) endPick();
};

viewer.onHover = (hit) => {
  $('#hud-coords').textContent = hit
    ? `${hit.type === 'object' ? `${hit.id} · ` : ''}x ${hit.point[0].toFixed(2)}  y ${hit.point[1].toFixed(2)}` : '';
};

$('#hint-done').addEventListener('click', endPick);
document.addEventListener('keydown', (e) => {
  if (e.key === 'Escape' && state.pick) endPick();
});

// -- submit & watch -------------------------------------------------------------------
function options() {
  const o = { formats: ['npz', 'json'] };
  const seed = $('#opt-seed').value;
  if (seed !== '') o.seed = Number(seed);
  const ms = $('#opt-max-seconds').value;
  if (ms !== '') o.max_seconds = Number(ms);
  // the seed draws the character (speed, paths, pauses); speed and style narrow it
  const speed = $('#opt-speed').value;
  if (speed !== '') o.speed = Number(speed);
  const style = $('#opt-style').value;
  if (style !== 'default') o.style = style;
  return o;
}

function updateSubmit() {
  const busy = state.job && state.job.record && !TERMINAL.has(state.job.record.status);
  $('#submit').disabled = !state.scene || composer.actions.length === 0 || !!busy;
}

async function submit() {
  clearAllErrors();
  endPick();
  const body = { scene: state.scene, instruction: toInstruction(composer.actions), options: options(),
    metadata: { source: 'preview', scene: state.sceneName } };
  $('#submit').disabled = true;
  let job;
  try {
    job = await postJSON('/v1/jobs', body);
  } catch (err) {
    updateSubmit();
    if (needsKey(err)) return;
    if (err.status === 422 && err.fieldErrors.length) showFieldErrors(err.fieldErrors);
    else setErrors($('#submit-errors'), [{ msg: `Submit failed (${err.status || 'network'}): ${err.message}` }]);
    return;
  }
  watchJob(job.id, { id: job.id, status: job.status, progress: 0 });
}

function clearResult() {
  stopWatching();
  state.clip = null;
  $('#result-section').hidden = true;
  showBanner(null);
  timeline.clear();
  viewer.setPaths([]);
  viewer.setTrail(null);
  $('#hud-action').textContent = '';
  $('#hud-contacts').textContent = '';
  showStart();
}

function stopWatching() {
  if (state.es) state.es.close();
  state.es = null;
  clearInterval(state.poll);
  state.poll = 0;
}

function watchJob(id, initial) {
  clearResult();
  state.job = { id, record: initial };
  $('#job').hidden = false;
  $('#job-id').textContent = id;
  $('#open-job-id').value = '';
  showRecord(initial);
  if (TERMINAL.has(initial.status)) return;
  syncKeyCookie();
  const es = new EventSource(`/v1/jobs/${encodeURIComponent(id)}/events`);
  state.es = es;
  let failures = 0;
  const onRec = (ev) => {
    failures = 0;
    state.sseEvents += 1;
    state.progressSource = 'sse';
    showRecord(JSON.parse(ev.data));
  };
  es.addEventListener('status', onRec);
  es.addEventListener('end', (ev) => {
    es.close();
    onRec(ev);
  });
  es.addEventListener('problem', (ev) => {
    const d = JSON.parse(ev.data);
    if (!d.retry) {
      es.close();
      $('#job-message').textContent = d.detail;
    }
  });
  es.onerror = () => {
    failures += 1;
    if (state.es !== es) return;
    if (es.readyState === EventSource.CLOSED || failures > 3) {
      es.close(); // e.g. a proxy that buffers event streams: poll instead
      if (!state.poll && !(state.job.record && TERMINAL.has(state.job.record.status))) pollJob(id);
    }
  };
}

function pollJob(id) {
  state.progressSource = 'poll';
  state.poll = setInterval(async () => {
    try {
      showRecord(await getJSON(`/v1/jobs/${encodeURIComponent(id)}`));
    } catch (err) {
      if (err.status === 404 || err.status === 401) {
        clearInterval(state.poll);
        state.poll = 0;
        $('#job-message').textContent = err.message;
      }
    }
  }, 1000);
}

function showRecord(rec) {
  if (!state.job || rec.id !== state.job.id) return;
  state.job.record = rec;
  const badge = $('#job-status');
  badge.textContent = rec.status;
  badge.className = `badge ${rec.status}`;
  const p = Math.round(100 * (rec.progress || 0));
  $('#job-progress-bar').style.width = `${rec.status === 'succeeded' ? 100 : p}%`;
  $('#job-progress-bar').className = rec.status;
  const msg = {
    queued: 'Waiting for a worker…',
    running: `Simulating… ${p}%`,
    succeeded: 'Done.',
    failed: rec.error ? `Failed: ${rec.error}` : 'Failed.',
    canceled: 'Canceled.',
  }[rec.status] || rec.status;
  $('#job-message').textContent = msg;
  $('#cancel').hidden = TERMINAL.has(rec.status);
  updateSubmit();
  if (TERMINAL.has(rec.status)) {
    stopWatching();
    finished(rec);
  }
}

async function finished(rec) {
  if (state.job.loaded === rec.id) return;
  state.job.loaded = rec.id;
  if (rec.status === 'canceled') {
    showBanner('warn', [strong('Job canceled'), ' — no clip.']);
    return;
  }
  if (!(rec.formats || []).includes('json')) {
    showBanner('bad', [strong('Job failed'), ` — no clip was kept. ${rec.error || ''}`]);
    showResult(rec, null);
    return;
  }
  let res;
  try {
    res = await request(`/v1/jobs/${encodeURIComponent(rec.id)}/clip?format=json`);
  } catch (err) {
    showBanner('bad', [strong('Could not load the clip'), ` — ${err.message}`]);
    showResult(rec, null);
    return;
  }
  const clip = await res.json();
  state.clip = clip;
  state.clipPartial = res.headers.get('X-Clip-Partial') === 'true' || rec.status === 'failed';
  const failure = rec.status === 'failed' ? (rec.error || clip.metrics.failure || 'failed') : null;
  viewer.setPaths(clip.paths || []);
  viewer.setTrail(clip.frames.root_pos);
  timeline.setClip(clip, failure);
  showResult(rec, clip);
  if (failure) {
    const dur = timeline.duration.toFixed(2);
    showBanner('bad', [strong('Job failed'), ` — playing the partial clip (${dur} s, ${timeline.frames} frames). `,
      span('reason', failure)]);
  } else showBanner(null);
  document.body.dataset.clip = rec.status;
}

function strong(t) {
  const s = document.createElement('strong');
  s.textContent = t;
  return s;
}

function span(cls, t) {
  const s = document.createElement('span');
  s.className = cls;
  s.textContent = t;
  return s;
}

// -- results --------------------------------------------------------------------------
function showResult(rec, clip) {
  $('#result-section').hidden = false;
  const m = (clip && clip.metrics) || rec.metrics || {};
  const parts = [`${rec.status}`];
  if (m.duration_s != null) parts.push(`${m.duration_s.toFixed(2)} s simulated`);
  if (m.frames != null) parts.push(`${m.frames} frames`);
  // a wall-clock figure: the job's metrics carry it (a clip keeps only what its seed decides)
  const rtf = (rec.metrics || {}).realtime_factor ?? m.realtime_factor;
  if (rtf != null) parts.push(`${rtf}× real time`);
  if (m.replans) parts.push(`${m.replans} replans`);
  if (m.max_penetration_m) parts.push(`max penetration ${(100 * m.max_penetration_m).toFixed(1)} cm (${m.max_penetration_object})`);
  const sum = $('#result-summary');
  sum.replaceChildren(span(`badge ${rec.status}`, rec.status), ' ', parts.slice(1).join(' · '));
  if (state.clipPartial && clip) sum.append(' ', span('badge partial', 'partial clip'));
  const tbody = $('#metrics-table tbody');
  tbody.replaceChildren();
  for (const a of m.actions || []) {
    const tr = document.createElement('tr');
    tr.dataset.action = String(a.index);
    tr.className = a.success ? 'ok' : a.status === 'pending' ? 'pending' : 'bad';
    const cells = [a.index + 1, a.label, a.status, a.duration_s != null ? `${a.duration_s.toFixed(2)} s` : '',
      a.final_root_target_distance_m != null ? `${a.final_root_target_distance_m.toFixed(2)} m` : '—', a.replans ?? 0];
    for (const c of cells) {
      const td = document.createElement('td');
      td.textContent = String(c);
      tr.append(td);
    }
    tr.title = a.note || (a.fell ? 'the character fell' : '');
    tr.addEventListener('click', () => {
      const f = clip ? clip.frames.action_index.indexOf(a.index) : -1;
      if (f >= 0) {
        timeline.pause();
        timeline.seekFrame(f);
      }
    });
    tbody.append(tr);
  }
  const dl = $('#downloads');
  dl.replaceChildren();
  setErrors($('#download-errors'), []);
  for (const fmt of FORMATS) {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = fmt;
    b.dataset.format = fmt;
    b.addEventListener('click', () => download(rec.id, fmt, b));
    dl.append(b);
  }
}

async function download(id, fmt, button) {
  button.disabled = true;
  button.classList.add('busy');
  const errs = $('#download-errors');
  try {
    const res = await request(`/v1/jobs/${encodeURIComponent(id)}/clip?format=${fmt}`);
    const blob = await res.blob();
    const cd = res.headers.get('Content-Disposition') || '';
    const m = /filename\*?=(?:UTF-8'')?"?([^";]+)"?/i.exec(cd);
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = m ? decodeURIComponent(m[1]) : `${id}.${fmt}`;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 30000);
    setErrors(errs, [...errs.querySelectorAll('.error')].filter((e) => !e.dataset.format || e.dataset.format !== fmt)
      .map((e) => ({ msg: e.textContent })));
  } catch (err) {
    if (!needsKey(err)) {
      const div = document.createElement('div');
      div.className = 'error';
      div.dataset.format = fmt;
      div.textContent = `${fmt}: ${err.status ? `HTTP ${err.status} — ` : ''}${err.message}`;
      for (const old of errs.querySelectorAll(`[data-format="${fmt}"]`)) old.remove();
      errs.append(div);
    }
  } finally {
    button.disabled = false;
    button.classList.remove('busy');
  }
}

// -- playback ---------------------------------------------------------------------------
function onFrame(f, a) {
  const clip = state.clip;
  if (!clip) return;
  viewer.poseFrame(clip.frames, f, a);
  viewer.setTrailFrame(f);
  const ai = clip.frames.action_index[f];
  const si = clip.frames.step_index[f];
  const act = clip.actions[ai];
  const step = (clip.steps || [])[si];
  $('#hud-action').textContent = act ? `${ai + 1}. ${act.label}${step && step.label !== act.label ? ` · ${step.label}` : ''}` : '';
  const names = clip.body_names || [];
  const cs = (clip.frames.contacts[f] || []).filter((c) => c[1] !== 'self');
  const uniq = [...new Set(cs.map((c) => `${names[c[0]] || c[0]}–${c[1]}`))];
  $('#hud-contacts').textContent = uniq.length ? `contacts: ${uniq.slice(0, 6).join(', ')}${uniq.length > 6 ? '…' : ''}` : '';
  for (const tr of document.querySelectorAll('#metrics-table tbody tr')) tr.classList.toggle('current', Number(tr.dataset.action) === ai);
}

// -- wiring ---------------------------------------------------------------------------
function initControls() {
  for (const b of document.querySelectorAll('[data-add]')) {
    b.addEventListener('click', () => {
      const a = composer.add(b.dataset.add);
      if (!state.geometry) return;
      if (a.do === 'sit') startPick({ uid: a.uid, mode: 'object' });
      else if (a.do === 'walk_to') startPick({ uid: a.uid, mode: 'walk' });
      else if (a.do === 'follow') startPick({ uid: a.uid, mode: 'path' });
    });
  }
  $('#submit').addEventListener('click', submit);
  $('#cancel').addEventListener('click', async () => {
    if (!state.job) return;
    try {
      await request(`/v1/jobs/${encodeURIComponent(state.job.id)}`, { method: 'DELETE' });
    } catch (err) {
      $('#job-message').textContent = `Cancel: ${err.message}`;
    }
  });
  const open = async () => {
    const id = $('#open-job-id').value.trim();
    if (!id) return;
    try {
      watchJob(id, await getJSON(`/v1/jobs/${encodeURIComponent(id)}`));
    } catch (err) {
      if (!needsKey(err)) setErrors($('#submit-errors'), [{ msg: `Job ${id}: ${err.message}` }]);
    }
  };
  $('#open-job').addEventListener('click', open);
  $('#open-job-id').addEventListener('keydown', (e) => {
    if (e.key === 'Enter') open();
  });
  const layer = (id, fn) => $(id).addEventListener('change', (e) => fn(e.target.checked));
  layer('#layer-character', (on) => viewer.setLayerVisible('character', on));
  layer('#layer-paths', (on) => {
    viewer.setLayerVisible('paths', on);
    viewer.setLayerVisible('markers', on);
  });
  layer('#layer-trail', (on) => viewer.setLayerVisible('trail', on));
  layer('#layer-labels', (on) => viewer.setLabelsVisible(on));
}

initKey();
initScene();
initControls();
loadBasics();

// For scripts and tests: read-only access to the page's state and a projection
// from simulation coordinates to page pixels.
window.interscenePreview = {
  state,
  timeline,
  project: (p) => viewer.project(p),
  renders: () => viewer.renderCount,
};
