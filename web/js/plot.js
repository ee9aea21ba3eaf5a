// Small live line plot on a canvas: a fixed-length history per series, autoscaled.

export class Sparkline {
  constructor(canvas, { series, length = 120, min_max = 1 }) {
    this.canvas = canvas;
    this.series = series;          // [{key, color, label}]
    this.length = length;
    this.min_max = min_max;
    this.data = Object.fromEntries(series.map((s) => [s.key, []]));
  }

  push(values) {
    for (const s of this.series) {
      const arr = this.data[s.key];
      arr.push(typeof values[s.key] === 'number' ? values[s.key] : null);
      if (arr.length > this.length) arr.shift();
    }
    this.draw();
  }

  draw() {
    const { canvas } = this;
    const ratio = window.devicePixelRatio || 1;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (!w || !h) return;
    if (canvas.width !== Math.round(w * ratio)) { canvas.width = Math.round(w * ratio); canvas.height = Math.round(h * ratio); }
    const ctx = canvas.getContext('2d');
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.clearRect(0, 0, w, h);
    let max = this.min_max;
    for (const s of this.series) for (const v of this.data[s.key]) if (v !== null && v > max) max = v;
    ctx.strokeStyle = 'rgba(255,255,255,0.07)';
    ctx.lineWidth = 1;
    for (const f of [0, 0.5]) { const y = 14 + (h - 16) * f; ctx.beginPath(); ctx.moveTo(0, y); ctx.lineTo(w, y); ctx.stroke(); }
    for (const s of this.series) {
      const arr = this.data[s.key];
      ctx.strokeStyle = s.color;
      ctx.lineWidth = 1.8;
      ctx.beginPath();
      let started = false;
      // Until the history is full the plot spans what there is (at least 30 samples wide).
      const span = Math.max(30, arr.length) - 1;
      arr.forEach((v, i) => {
        if (v === null) { started = false; return; }
        // The top 14 px hold the scale label, clear of the lines.
        const x = (i / span) * w, y = h - (v / max) * (h - 16) - 2;
        if (started) ctx.lineTo(x, y); else { ctx.moveTo(x, y); started = true; }
      });
      ctx.stroke();
    }
    ctx.fillStyle = 'rgba(200,210,225,0.55)';
    ctx.font = '10px system-ui, sans-serif';
    ctx.fillText(max.toFixed(max < 10 ? 1 : 0), 3, 11);
  }
}
