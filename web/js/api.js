// REST client for /api/v1: bearer token from the session, JSON errors as ApiError.

const kTokenKey = 'minder.token';

export class ApiError extends Error {
  constructor(status, body, { method = 'GET', path = '', bearer = '' } = {}) {
    const e = body?.error ?? {};
    super(e.message ?? `HTTP ${status}`);
    this.status = status;
    this.method = method;
    this.path = path;
    this.code = e.code ?? 'http_error';
    this.field = e.field ?? null;
    this.bearer = bearer;  // the token the request went with ('' = none)
  }
  /**
   * The route is not there (yet): panels that depend on it hide themselves. A 404 about a
   * resource (no such person, no live track) is an ordinary error.
   */
  get missing() { return this.status === 404 && (this.code === 'http_error' || this.message.startsWith('no such resource')); }
}

export function token() { return sessionStorage.getItem(kTokenKey) ?? ''; }
export function set_token(value) {
  if (value) sessionStorage.setItem(kTokenKey, value);
  else sessionStorage.removeItem(kTokenKey);
}

/** Listeners told about 401/403 so the header can ask for a token. */
const auth_listeners = new Set();
export function on_auth_required(fn) { auth_listeners.add(fn); }

export async function request(method, path, body, { raw = false, content_type } = {}) {
  const headers = {};
  const t = token();
  if (t) headers.Authorization = `Bearer ${t}`;
  let payload;
  if (body instanceof Blob || body instanceof ArrayBuffer) {
    payload = body;
    headers['Content-Type'] = content_type ?? (body.type || 'application/octet-stream');
  } else if (body !== undefined) {
    payload = JSON.stringify(body);
    headers['Content-Type'] = content_type ?? 'application/json';
  }
  const response = await fetch(`/api/v1${path}`, { method, headers, body: payload, cache: 'no-store' });
  if (!response.ok) {
    let parsed = null;
    try { parsed = await response.json(); } catch { /* not JSON: keep the status */ }
    const error = new ApiError(response.status, parsed, { method, path, bearer: t });
    if (response.status === 401 || response.status === 403) auth_listeners.forEach((fn) => fn(error));
    throw error;
  }
  if (raw) return response;
  if (response.status === 204) return null;
  const text = await response.text();
  return text ? JSON.parse(text) : null;
}

export const get = (path) => request('GET', path);
export const post = (path, body) => request('POST', path, body ?? {});
/** RFC 7386 merge patch (the config); other resources take PATCH as plain JSON (patch_json). */
export const patch = (path, body) => request('PATCH', path, body, { content_type: 'application/merge-patch+json' });
export const patch_json = (path, body) => request('PATCH', path, body);
export const put = (path, body) => request('PUT', path, body);
export const del = (path) => request('DELETE', path);

/** URL of an authenticated image (samples): fetched as a blob so the token travels in the header. */
export async function image_url(path) {
  const response = await request('GET', path, undefined, { raw: true });
  return URL.createObjectURL(await response.blob());
}
