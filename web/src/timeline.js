// Playback of a clip: play/pause, a frame scrubber, the user's actions and the
// expanded steps as labelled segments, a failure marker at the end of a partial
// clip. Calls onFrame(frame, alpha, time) whenever the shown time changes.

const PALETTE = ['#60a5fa', '#34d399', '#fbbf24', '#f472b6', '#a78bfa', '#2dd4bf', '#fb923c', '#93c5fd'];

function runs(indices) {
  const out = [];
  let start = 0;
  for (let f = 1; f <= indices.length; f++) {
    if (f === indices.length || indices[f] !== indices[start]) {
      out.push({ index: indices[start], from: start, to: f - 1 });
      start = f;
    }
  }
  return out;
}

export class Timeline {
  constructor(el, onFrame) {
    this.el = el;
    this.onFrame = onFrame;
    this.play = el.querySelector('#play');
    this.scrub = el.querySelector('#scrub');
    this.segments = el.querySelector('#segments');
    this.stepSegments = el.querySelector('#step-segments');
    this.timeEl = el.querySelector('#time');
    this.frameEl = el.querySelector('#frame');
    this.speedEl = el.querySelector('#speed');
    this.clip = null;
    this.t = 0;
    this.playing = false;
    this._raf = 0;
    this.play.addEventListener('click', () => this.toggle());
    this.scrub.addEventListener('input', () => {
      this.pause();
      this.seekFrame(Number(this.scrub.value));
    });
    document.addEventListener('keydown', (e) => {
      if (!this.clip || e.target.closest('input, textarea, select, button')) return;
      if (e.key === ' ') {
        e.preventDefault();
        this.toggle();
      } else if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
        this.pause();
        this.seekFrame(this.frame + (e.key === 'ArrowRight' ? 1 : -1));
      }
    });
  }

  get fps() {
    return this.clip ? this.clip.fps : 30;
  }

  get frames() {
    return this.clip ? this.clip.frames.time.length : 0;
  }

  get duration() {
    if (!this.clip) return 0;
    const t = this.clip.frames.time;
    return t.length ? t[t.length - 1] - t[0] : 0;
  }

  get frame() {
    return Math.min(this.frames - 1, Math.max(0, Math.floor(this.t * this.fps + 1e-6)));
  }

  /** clip: the JSON clip; failure: a reason string when the job failed. */
  setClip(clip, failure = null) {
    this.pause();
    this.clip = clip;
    this.failure = failure;
    const n = this.frames;
    this.scrub.max = String(Math.max(0, n - 1));
    this.scrub.disabled = n < 2;
    this.play.disabled = n < 2;
    this.el.classList.toggle('disabled', n < 1);
    this._segments(clip, failure);
    this.seekFrame(0);
  }

  clear() {
    this.pause();
    this.clip = null;
    this.segments.replaceChildren();
    this.stepSegments.replaceChildren();
    this.scrub.max = '0';
    this.scrub.value = '0';
    this.scrub.disabled = true;
    this.play.disabled = true;
    this.el.classList.add('disabled');
    this.timeEl.textContent = '0.00 / 0.00 s';
    this.frameEl.textContent = 'frame 0 / 0';
  }

  _segments(clip, failure) {
    this.segments.replaceChildren();
    this.stepSegments.replaceChildren();
    const n = this.frames;
    if (!n) return;
    // frame f covers [f, f + 1) of n frames
    const pct = (f) => `${(100 * f) / n}%`;
    const width = (a, b) => `${(100 * (b - a)) / n}%`;
    const metrics = (clip.metrics && clip.metrics.actions) || [];
    for (const r of runs(clip.frames.action_index)) {
      if (r.index < 0) continue;
      const a = clip.actions[r.index] || { label: `action ${r.index}` };
      const m = metrics[r.index] || {};
      const seg = document.createElement('button');
      seg.type = 'button';
      seg.className = `segment ${m.success ? 'ok' : m.status && m.status !== 'pending' ? 'bad' : ''}`;
      seg.style.left = pct(r.from);
      seg.style.width = width(r.from, r.to + 1);
      seg.style.setProperty('--c', PALETTE[r.index % PALETTE.length]);
      seg.textContent = `${r.index + 1}. ${a.label}`;
      seg.title = `${r.index + 1}. ${a.label}${m.status ? ` — ${m.status}` : ''}`;
      seg.dataset.action = String(r.index);
      seg.addEventListener('click', () => {
        this.pause();
        this.seekFrame(r.from);
      });
      this.segments.appendChild(seg);
    }
    for (const r of runs(clip.frames.step_index)) {
      if (r.index < 0) continue;
      const s = (clip.steps || [])[r.index] || { label: `step ${r.index}` };
      const seg = document.createElement('div');
      seg.className = 'segment step';
      seg.style.left = pct(r.from);
      seg.style.width = width(r.from, r.to + 1);
      seg.textContent = s.label;
      seg.title = `step ${r.index}: ${s.label}${s.inserted ? ' (inserted)' : ''}`;
      this.stepSegments.appendChild(seg);
    }
    if (failure) {
      const mark = document.createElement('div');
      mark.className = 'fail-mark';
      mark.style.left = pct(n);
      mark.textContent = '✕';
      mark.title = failure;
      this.segments.appendChild(mark);
    }
  }

  seekFrame(f) {
    const n = this.frames;
    if (!n) return;
    f = Math.max(0, Math.min(n - 1, Math.round(f)));
    this.t = f / this.fps;
    this._show();
  }

  seekTime(t) {
    this.t = Math.max(0, Math.min(this.duration, t));
    this._show();
  }

  _show() {
    const n = this.frames;
    if (!n) return;
    const exact = this.t * this.fps;
    const f = Math.min(n - 1, Math.floor(exact + 1e-6));
    const a = f < n - 1 ? Math.max(0, Math.min(1, exact - f)) : 0;
    this.scrub.value = String(f);
    this.timeEl.textContent = `${this.t.toFixed(2)} / ${this.duration.toFixed(2)} s`;
    this.frameEl.textContent = `frame ${f + 1} / ${n}`;
    const ai = this.clip.frames.action_index[f];
    for (const s of this.segments.querySelectorAll('.segment')) {
      s.classList.toggle('current', Number(s.dataset.action) === ai);
    }
    this.onFrame(f, a, this.t);
  }

  toggle() {
    if (this.playing) this.pause();
    else this.start();
  }

  start() {
    if (!this.clip || this.frames < 2) return;
    if (this.t >= this.duration - 1e-6) this.t = 0;
    this.playing = true;
    this.play.textContent = '❚❚';
    this.play.setAttribute('aria-label', 'pause');
    let last = null; // the first frame's own timestamp: rAF times can lag performance.now()
    const tick = (now) => {
      if (!this.playing) return;
      const speed = Number(this.speedEl.value) || 1;
      const dt = last === null ? 0 : Math.min(0.25, Math.max(0, (now - last) / 1000)); // no jumps after a stall
      last = now;
      this.t += dt * speed;
      if (this.t >= this.duration) {
        this.t = this.duration;
        this._show();
        this.pause();
        return;
      }
      this._show();
      this._raf = requestAnimationFrame(tick);
    };
    this._raf = requestAnimationFrame(tick);
  }

  pause() {
    this.playing = false;
    cancelAnimationFrame(this._raf);
    this.play.textContent = '▶';
    this.play.setAttribute('aria-label', 'play');
  }
}
