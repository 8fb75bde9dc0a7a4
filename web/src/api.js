// The REST API as the page uses it: Bearer key from localStorage, JSON in and
// out, errors as ApiError (status + the server's `detail`).

const KEY_STORE = 'interscene.apiKey';
const COOKIE = 'interscene_key';

export class ApiError extends Error {
  constructor(status, detail) {
    const text = Array.isArray(detail)
      ? detail.map((d) => `${formatLoc(d.loc)}: ${d.msg}`).join('; ')
      : String(detail ?? 'request failed');
    super(text);
    this.status = status;
    this.detail = detail;
  }

  /** [{loc, msg}] for a 422 with field errors, else []. */
  get fieldErrors() {
    return Array.isArray(this.detail) ? this.detail : [];
  }
}

export function formatLoc(loc) {
  return (loc || []).map((p) => (typeof p === 'number' ? `[${p}]` : p)).join('.').replace(/\.\[/g, '[');
}

export function getKey() {
  try {
    return localStorage.getItem(KEY_STORE) || '';
  } catch {
    return '';
  }
}

/** EventSource cannot send headers: the key goes to /v1/jobs/* as a cookie. */
export function syncKeyCookie() {
  const key = getKey();
  const secure = location.protocol === 'https:' ? '; Secure' : '';
  document.cookie = key
    ? `${COOKIE}=${encodeURIComponent(key)}; Path=/v1/jobs; SameSite=Strict${secure}`
    : `${COOKIE}=; Path=/v1/jobs; Max-Age=0; SameSite=Strict${secure}`;
}

export function setKey(key) {
  try {
    if (key) localStorage.setItem(KEY_STORE, key);
    else localStorage.removeItem(KEY_STORE);
  } catch {
    /* private mode: the key lives for this page only */
  }
  syncKeyCookie();
}

function headers(extra = {}) {
  const h = { ...extra };
  const key = getKey();
  if (key) h.Authorization = `Bearer ${key}`;
  return h;
}

async function errorOf(res) {
  let detail = res.statusText || `HTTP ${res.status}`;
  try {
    const body = await res.json();
    if (body && body.detail !== undefined) detail = body.detail;
  } catch {
    /* not JSON */
  }
  return new ApiError(res.status, detail);
}

/** fetch + auth; returns the Response (ok) or throws ApiError. */
export async function request(path, { method = 'GET', body, signal } = {}) {
  const init = { method, headers: headers(), signal };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = typeof body === 'string' ? body : JSON.stringify(body);
  }
  let res;
  try {
    res = await fetch(path, init);
  } catch (e) {
    throw new ApiError(0, `network error: ${e.message || e}`);
  }
  if (!res.ok) throw await errorOf(res);
  return res;
}

export async function getJSON(path, opts) {
  return (await request(path, opts)).json();
}

export async function postJSON(path, body, opts = {}) {
  return (await request(path, { ...opts, method: 'POST', body })).json();
}
