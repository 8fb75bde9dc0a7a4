// The instruction as an editable list of actions. Each row edits one action;
// "pick" buttons hand over to the 3D view (objects, floor points).

let nextUid = 1;

const SEATABLE = new Set(['chair', 'stool', 'sofa', 'mesh']);
const NUM = (v) => Math.round(v * 1000) / 1000;

export function newAction(kind, objects = []) {
  const uid = nextUid++;
  const seat = objects.find((o) => o.seatable);
  switch (kind) {
    case 'sit': return { uid, do: 'sit', object: seat ? seat.id : '' };
    case 'get_up': return { uid, do: 'get_up' };
    case 'walk_to': return { uid, do: 'walk_to', target: 'position', object: '', position: null };
    case 'follow': return { uid, do: 'follow', path: [] };
    case 'idle': return { uid, do: 'idle', seconds: 1 };
    default: throw new Error(`unknown action ${kind}`);
  }
}

/** Server actions -> editable actions. Unknown kinds are kept as raw JSON. */
export function fromInstruction(instruction) {
  return ((instruction && instruction.actions) || []).map((a) => {
    const uid = nextUid++;
    if (a.do === 'walk_to') {
      return a.object != null
        ? { uid, do: 'walk_to', target: 'object', object: a.object, position: null }
        : { uid, do: 'walk_to', target: 'position', object: '', position: a.position ? [...a.position] : null };
    }
    if (a.do === 'follow') return { uid, do: 'follow', path: (a.path || []).map((p) => [...p]) };
    return { uid, ...a };
  });
}

/** Editable actions -> the instruction the API takes. */
export function toInstruction(actions) {
  return {
    actions: actions.map((a) => {
      switch (a.do) {
        case 'sit': return a.seat == null ? { do: 'sit', object: a.object } : { do: 'sit', object: a.object, seat: a.seat };
        case 'get_up': return { do: 'get_up' };
        case 'walk_to': return a.target === 'object' ? { do: 'walk_to', object: a.object }
          : { do: 'walk_to', position: a.position };
        case 'follow': return { do: 'follow', path: a.path };
        case 'idle': return { do: 'idle', seconds: a.seconds };
        default: {
          const { uid, ...rest } = a;
          return rest;
        }
      }
    }),
  };
}

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (v === true) e.setAttribute(k, '');
    else if (v !== false && v != null) e.setAttribute(k, v);
  }
  for (const c of children) if (c != null) e.append(c);
  return e;
}

function parsePath(text) {
  const pts = [];
  for (const chunk of text.split(/[;\n]/)) {
    const nums = chunk.split(/[ ,]+/).filter(Boolean).map(Number);
    if (nums.length === 0) continue;
    if (nums.length !== 2 || nums.some((n) => !Number.isFinite(n))) return null;
    pts.push(nums);
  }
  return pts;
}

const fmtPath = (path) => path.map((p) => `${NUM(p[0])}, ${NUM(p[1])}`).join('; ');

export class Composer {
  /**
   * onChange(actions): after any edit. onPick(action, mode): the row asks the
   * view for a pick ('object' | 'walk' | 'path').
   */
  constructor(listEl, emptyEl, { onChange, onPick }) {
    this.listEl = listEl;
    this.emptyEl = emptyEl;
    this.onChange = onChange;
    this.onPick = onPick;
    this.actions = [];
    this.objects = [];
    this.errors = new Map(); // action index -> [messages]
    this.picking = null; // uid of the row being picked for
  }

  setObjects(objects) {
    this.objects = objects || [];
    this.render();
  }

  setActions(actions) {
    this.actions = actions;
    this.errors.clear();
    this.render();
    this.changed();
  }

  add(kind) {
    const a = newAction(kind, this.objects);
    this.actions.push(a);
    this.render();
    this.changed();
    return a;
  }

  changed() {
    this.onChange(this.actions);
  }

  setErrors(errors) {
    this.errors = errors;
    this.render();
  }

  setPicking(uid) {
    this.picking = uid;
    for (const li of this.listEl.children) li.classList.toggle('picking', Number(li.dataset.uid) === uid);
  }

  /** A pick from the 3D view for row uid. Returns true when the row is done. */
  applyPick(uid, hit) {
    const a = this.actions.find((x) => x.uid === uid);
    if (!a || !hit) return true;
    if (a.do === 'sit') {
      if (hit.type !== 'object' || !SEATABLE.has(hit.doc.kind) || hit.doc.seatable === false) return false;
      a.object = hit.id;
    } else if (a.do === 'walk_to') {
      if (hit.type === 'object') {
        a.target = 'object';
        a.object = hit.id;
      } else {
        a.target = 'position';
        a.position = [NUM(hit.point[0]), NUM(hit.point[1])];
      }
    } else if (a.do === 'follow') {
      if (hit.type !== 'floor') return false;
      a.path.push([NUM(hit.point[0]), NUM(hit.point[1])]);
      this.render();
      this.changed();
      return false; // a path takes several clicks; the hint's Done ends it
    }
    this.render();
    this.changed();
    return true;
  }

  _move(i, d) {
    const j = i + d;
    if (j < 0 || j >= this.actions.length) return;
    [this.actions[i], this.actions[j]] = [this.actions[j], this.actions[i]];
    this.errors.clear();
    this.render();
    this.changed();
  }

  _remove(i) {
    this.actions.splice(i, 1);
    this.errors.clear();
    this.render();
    this.changed();
  }

  _objectSelect(a, filter, label) {
    const sel = el('select', { 'aria-label': label, onchange: (e) => { a.object = e.target.value; this.changed(); } },
      el('option', { value: '' }, '— choose —'));
    const ids = new Set();
    for (const o of this.objects.filter(filter)) {
      ids.add(o.id);
      sel.append(el('option', { value: o.id }, `${o.id} (${o.kind})`));
    }
    if (a.object && !ids.has(a.object)) sel.append(el('option', { value: a.object }, `${a.object} (not in scene)`));
    sel.value = a.object || '';
    return sel;
  }

  _fields(a) {
    const pick = (mode, text) => el('button', { type: 'button', class: 'pick', title: 'pick in the 3D view',
      onclick: () => this.onPick(a, mode) }, text);
    switch (a.do) {
      case 'sit': {
        // a sofa's seats, from 0 at the sitter's left; empty: its middle
        const seat = el('input', { type: 'number', min: '0', step: '1', class: 'coord', 'aria-label': 'seat',
          title: "which seat of a sofa, from 0 at the sitter's left (empty: the middle)", placeholder: 'seat',
          value: a.seat == null ? '' : String(a.seat),
          onchange: (e) => {
            a.seat = e.target.value === '' ? null : Math.max(0, Math.round(Number(e.target.value)));
            this.changed();
          } });
        return [this._objectSelect(a, (o) => o.seatable, 'object to sit on'), seat, pick('object', 'pick')];
      }
      case 'get_up':
        return [el('span', { class: 'muted' }, 'stand up from the current seat')];
      case 'walk_to': {
        const mode = el('select', { 'aria-label': 'walk target', class: 'mode', onchange: (e) => {
          a.target = e.target.value;
          this.render();
          this.changed();
        } }, el('option', { value: 'position' }, 'position'), el('option', { value: 'object' }, 'object'));
        mode.value = a.target;
        if (a.target === 'object') return [mode, this._objectSelect(a, () => true, 'object to walk to'), pick('walk', 'pick')];
        const coord = (k) => el('input', { type: 'number', step: '0.1', class: 'coord', 'aria-label': k ? 'y' : 'x',
          value: a.position ? String(a.position[k]) : '', placeholder: k ? 'y' : 'x',
          onchange: (e) => {
            const v = e.target.value === '' ? null : Number(e.target.value);
            const p = a.position ? [...a.position] : [0, 0];
            p[k] = v;
            a.position = p.every((x) => x === null) ? null : p;
            this.changed();
          } });
        return [mode, coord(0), coord(1), pick('walk', 'pick')];
      }
      case 'follow': {
        const input = el('input', { type: 'text', class: 'path', 'aria-label': 'path points',
          placeholder: 'x, y; x, y; …', value: fmtPath(a.path),
          onchange: (e) => {
            const p = parsePath(e.target.value);
            e.target.classList.toggle('invalid', p === null);
            if (p) {
              a.path = p;
              this.changed();
            }
          } });
        return [input, pick('path', 'draw'),
          el('button', { type: 'button', class: 'pick', onclick: () => { a.path = []; this.render(); this.changed(); } }, 'clear')];
      }
      case 'idle':
        return [el('input', { type: 'number', min: '0', step: '0.5', class: 'seconds', 'aria-label': 'seconds',
          value: String(a.seconds ?? ''), onchange: (e) => {
            a.seconds = e.target.value === '' ? null : Number(e.target.value);
            this.changed();
          } }), el('span', { class: 'muted' }, 's')];
      default:
        return [el('code', {}, JSON.stringify(a))];
    }
  }

  render() {
    this.listEl.replaceChildren();
    this.emptyEl.hidden = this.actions.length > 0;
    this.actions.forEach((a, i) => {
      const errs = this.errors.get(i) || [];
      const li = el('li', { class: `action ${errs.length ? 'has-error' : ''} ${this.picking === a.uid ? 'picking' : ''}`,
        'data-uid': String(a.uid), 'data-do': a.do },
      el('div', { class: 'action-head' },
        el('span', { class: 'num' }, String(i + 1)),
        el('span', { class: `tag ${a.do}` }, a.do),
        el('span', { class: 'fields' }, ...this._fields(a)),
        el('span', { class: 'tools' },
          el('button', { type: 'button', title: 'move up', 'aria-label': 'move up', onclick: () => this._move(i, -1), disabled: i === 0 }, '↑'),
          el('button', { type: 'button', title: 'move down', 'aria-label': 'move down', onclick: () => this._move(i, 1),
            disabled: i === this.actions.length - 1 }, '↓'),
          el('button', { type: 'button', title: 'remove', 'aria-label': 'remove', class: 'remove', onclick: () => this._remove(i) }, '✕'))),
      errs.length ? el('ul', { class: 'row-errors' }, ...errs.map((m) => el('li', {}, m))) : null);
      this.listEl.append(li);
    });
  }
}
