// WebSocket client of /api/v1/stream: subscribes, pairs frame headers with their JPEG,
// dispatches messages by type and reconnects with backoff whenever the socket closes. Fires
// 'state' (connecting / connected / disconnected) and 'refused' (closed before the hello).
import { token } from './api.js';

const kWanted = ['tracks', 'identities', 'attention', 'control', 'devices', 'events', 'frames', 'persons'];

export class Stream extends EventTarget {
  constructor({ fps = 10 } = {}) {
    super();
    this.fps = fps;
    this.state = 'connecting';
    this.backoff_ms = 250;
    this.pending_header = null;
    this.messages = 0;
    this.dropped = 0;
    this.connect();
  }

  connect() {
    clearTimeout(this.retry_timer);
    const scheme = location.protocol === 'https:' ? 'wss' : 'ws';
    const t = token();
    const url = `${scheme}://${location.host}/api/v1/stream${t ? `?access_token=${encodeURIComponent(t)}` : ''}`;
    this.set_state('connecting');
    const ws = new WebSocket(url);
    this.greeted = false;
    ws.binaryType = 'blob';
    this.ws = ws;
    ws.onmessage = (event) => this.on_message(event);
    ws.onclose = () => {
      if (this.ws !== ws) return;
      // Closed before the hello: the server is down or refused the upgrade (a token?).
      if (!this.greeted) this.dispatchEvent(new Event('refused'));
      this.set_state('disconnected');
      this.retry_timer = setTimeout(() => this.connect(), this.backoff_ms);
      this.backoff_ms = Math.min(this.backoff_ms * 2, 3000);
    };
    ws.onerror = () => ws.close();
  }

  /** Drops the current socket and connects again now (after a token change). */
  reconnect() {
    const old = this.ws;
    this.ws = null;
    old?.close();
    this.backoff_ms = 250;
    this.connect();
  }

  set_state(state) {
    if (this.state === state) return;
    this.state = state;
    this.dispatchEvent(new CustomEvent('state', { detail: state }));
  }

  on_message(event) {
    this.messages += 1;
    if (typeof event.data !== 'string') {
      const header = this.pending_header;
      this.pending_header = null;
      if (header) this.emit('frame', { header, jpeg: event.data });
      return;
    }
    let msg;
    try { msg = JSON.parse(event.data); } catch { return; }
    switch (msg.type) {
      case 'hello': {
        this.greeted = true;
        const available = new Set(msg.topics ?? kWanted);
        this.ws.send(JSON.stringify({ subscribe: kWanted.filter((t) => available.has(t)), fps: this.fps }));
        this.hello = msg;
        break;
      }
      case 'subscribed':
        this.backoff_ms = 250;
        this.set_state('connected');
        break;
      case 'frame':
        this.pending_header = msg;
        return;
      case 'dropped':
        this.dropped = msg.dropped;
        break;
      default:
        break;
    }
    this.emit(msg.type, msg);
  }

  emit(type, detail) { this.dispatchEvent(new CustomEvent(type, { detail })); }
  on(type, fn) { this.addEventListener(type, (e) => fn(e.detail)); }
}
