// Live video on a canvas: decodes the binary JPEG frames and draws the overlays client-side
// from the latest tracks, identities, attention and control messages. Clicking a face emits
// 'select' with its track.
import { kRoleColors, label_of, role_of } from './colors.js';

export class VideoView extends EventTarget {
  constructor(canvas, stream) {
    super();
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.bitmap = null;
    this.tracks = null;
    this.attention = new Map();   // track_id -> latest attention message
    this.follow_target = null;
    this.objects = [];
    this.frames = 0;
    this.selected = null;
    this.decoding = false;

    stream.on('frame', ({ header, jpeg }) => this.on_frame(header, jpeg));
    stream.on('tracks', (msg) => { this.tracks = msg; this.draw(); });
    stream.on('attention', (msg) => this.attention.set(msg.track_id, msg));
    stream.on('control', (msg) => { this.follow_target = msg.target_track ?? null; });
    canvas.addEventListener('click', (e) => this.on_click(e));
    this.draw();
  }

  async on_frame(header, jpeg) {
    if (this.decoding) return;  // latest frame wins: skip while the previous one decodes
    this.decoding = true;
    try {
      const bitmap = await createImageBitmap(jpeg);
      this.bitmap?.close();
      this.bitmap = bitmap;
      this.frame_header = header;
      this.frames += 1;
      this.canvas.dataset.frames = String(this.frames);
      this.canvas.dataset.seq = String(header.seq);
      if (this.canvas.width !== header.width || this.canvas.height !== header.height) {
        this.canvas.width = header.width;
        this.canvas.height = header.height;
      }
      this.draw();
    } catch {
      // A truncated JPEG (socket closed mid-frame) is simply not shown.
    } finally {
      this.decoding = false;
    }
  }

  /** Scale from the processed frame's pixels to the canvas. */
  scale() {
    const w = this.tracks?.width || this.frame_header?.frame_width || this.canvas.width;
    return this.canvas.width / w;
  }

  draw() {
    const { ctx, canvas } = this;
    if (this.bitmap) ctx.drawImage(this.bitmap, 0, 0, canvas.width, canvas.height);
    else {
      ctx.fillStyle = '#0b0f14';
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      ctx.fillStyle = '#5b6b80';
      ctx.font = '20px system-ui, sans-serif';
      ctx.textAlign = 'center';
      ctx.fillText('waiting for video…', canvas.width / 2, canvas.height / 2);
      ctx.textAlign = 'left';
    }
    const s = this.scale();
    for (const o of this.objects) if (Array.isArray(o.box)) this.draw_object(o, s);
    for (const d of this.tracks?.detections ?? []) {
      const [x, y, w, h] = d.box.map((v) => v * s);
      ctx.setLineDash([4, 4]);
      ctx.strokeStyle = 'rgba(255,255,255,0.45)';
      ctx.lineWidth = 1;
      ctx.strokeRect(x, y, w, h);
      ctx.setLineDash([]);
    }
    for (const t of this.tracks?.tracks ?? []) this.draw_track(t, s);
  }

  draw_object(o, s) {
    const { ctx } = this;
    const [x, y, w, h] = o.box.map((v) => v * s);
    ctx.strokeStyle = '#b78cff';
    ctx.lineWidth = 2;
    ctx.strokeRect(x, y, w, h);
    this.tag(o.name ?? `object ${o.id}`, x, y - 2, '#b78cff');
  }

  draw_track(t, s) {
    const { ctx } = this;
    const role = role_of(t.identity);
    const color = kRoleColors[role];
    const lost = t.state === 'occluded' || t.state === 'lost' || t.state === 'tentative';
    const followed = this.follow_target !== null && this.follow_target === t.id;
    const e = t.ellipse;
    ctx.save();
    ctx.lineWidth = followed ? 5 : 3;
    ctx.strokeStyle = color;
    if (lost) ctx.setLineDash([6, 5]);
    if (e && e.axes[0] > 0 && e.axes[1] > 0) {
      ctx.beginPath();
      ctx.ellipse(e.center[0] * s, e.center[1] * s, (e.axes[0] / 2) * s, (e.axes[1] / 2) * s,
                  (e.angle_deg * Math.PI) / 180, 0, 2 * Math.PI);
      ctx.stroke();
    } else {
      const [x, y, w, h] = t.box.map((v) => v * s);
      ctx.strokeRect(x, y, w, h);
    }
    if (followed) {
      const [x, y, w, h] = t.box.map((v) => v * s);
      ctx.setLineDash([]);
      ctx.strokeStyle = '#ffffff';
      ctx.lineWidth = 2;
      const c = 12;
      for (const [px, py, dx, dy] of [[x, y, 1, 1], [x + w, y, -1, 1], [x, y + h, 1, -1], [x + w, y + h, -1, -1]]) {
        ctx.beginPath();
        ctx.moveTo(px + dx * c, py);
        ctx.lineTo(px, py);
        ctx.lineTo(px, py + dy * c);
        ctx.stroke();
      }
    }
    ctx.restore();
    const [bx, by] = t.box.map((v) => v * s);
    this.tag(label_of(t) + (followed ? ' ⟶ following' : ''), bx, by - 4, color);
    const att = this.attention.get(t.id);
    if (att && typeof att.yaw === 'number') this.draw_ray(t, att, s, color);
    if (this.selected === t.id) {
      const [x, y, w, h] = t.box.map((v) => v * s);
      ctx.strokeStyle = '#4da3ff';
      ctx.lineWidth = 2;
      ctx.strokeRect(x - 4, y - 4, w + 8, h + 8);
    }
  }

  /** Attention ray: from the face centre along the head's yaw/pitch, labelled with its target. */
  draw_ray(t, att, s, color) {
    const { ctx } = this;
    const [x, y, w, h] = t.box.map((v) => v * s);
    const cx = x + w / 2, cy = y + h / 2;
    const len = Math.max(w, h) * 1.6;
    const yaw = (att.yaw * Math.PI) / 180, pitch = (att.pitch * Math.PI) / 180;
    const ex = cx - Math.sin(yaw) * len, ey = cy + Math.sin(pitch) * len;
    ctx.save();
    ctx.strokeStyle = att.target ? '#b78cff' : color;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(cx, cy);
    ctx.lineTo(ex, ey);
    ctx.stroke();
    ctx.restore();
    if (att.target) this.tag(`→ ${att.target.name ?? att.target.object_id}`, ex, ey, '#b78cff');
  }

  tag(text, x, y, color) {
    const { ctx } = this;
    ctx.font = '600 15px system-ui, sans-serif';
    const w = ctx.measureText(text).width + 10;
    const top = Math.max(0, y - 20);
    x = Math.max(0, Math.min(x, this.canvas.width - w));
    ctx.fillStyle = 'rgba(8,12,18,0.78)';
    ctx.fillRect(x, top, w, 20);
    ctx.fillStyle = color;
    ctx.fillRect(x, top, 3, 20);
    ctx.fillStyle = '#f3f6fa';
    ctx.fillText(text, x + 6, top + 15);
  }

  on_click(e) {
    const rect = this.canvas.getBoundingClientRect();
    const px = ((e.clientX - rect.left) / rect.width) * this.canvas.width;
    const py = ((e.clientY - rect.top) / rect.height) * this.canvas.height;
    const s = this.scale();
    const hit = (this.tracks?.tracks ?? []).find((t) => {
      const [x, y, w, h] = t.box.map((v) => v * s);
      return px >= x && px <= x + w && py >= y && py <= y + h;
    });
    this.selected = hit ? hit.id : null;
    this.draw();
    if (hit) this.dispatchEvent(new CustomEvent('select', { detail: hit }));
  }
}
