// Performance: polls GET /api/v1/status once a second; plots processing fps, frame-to-message
// latency and drops, and lists the per-stage times.
import { get } from '../api.js';
import { el, fmt } from '../dom.js';
import { Panel } from '../panel.js';
import { Sparkline } from '../plot.js';

export function performance_panel(host, { on_status }) {
  const panel = new Panel(host, { id: 'perf', title: 'Performance' });
  const make = (title, series, min_max) => {
    const canvas = el('canvas.spark');
    const value = el('span.plot-value');
    const legend = el('span.plot-legend', {}, series.map((s) => el('i', { style: `--c:${s.color}` }, s.label)));
    return { node: el('div.plot', {}, el('div.plot-head', {}, el('b', {}, title), value), canvas, legend),
             spark: new Sparkline(canvas, { series, min_max }), value };
  };
  const fps = make('fps', [{ key: 'processed', color: '#3ecf8e', label: 'processed' },
                           { key: 'captured', color: '#4da3ff', label: 'captured' }], 5);
  const latency = make('latency ms', [{ key: 'p50', color: '#f5b83d', label: 'p50' },
                                      { key: 'p99', color: '#ff5d5d', label: 'p99' }], 5);
  const drops = make('drops /s', [{ key: 'frames', color: '#ff8f5d', label: 'frames' },
                                  { key: 'stream', color: '#b78cff', label: 'stream' }], 1);
  const stages = el('div.stages');
  const source = el('div.source');
  panel.show(el('div.plots', {}, fps.node, latency.node, drops.node), source, stages);

  let previous = null;
  async function poll() {
    try {
      const s = await get('/status');
      panel.available();
      const f = s.frames ?? {};
      fps.spark.push({ processed: f.processed_fps, captured: f.captured_fps });
      fps.value.textContent = fmt(f.processed_fps);
      latency.spark.push(s.latency_ms ?? {});
      const ms = (v) => fmt(v, v >= 100 ? 0 : 1);
      latency.value.textContent = `${ms(s.latency_ms?.p50)} / ${ms(s.latency_ms?.p99)}`;
      const rate = (now, before) => (before === undefined ? 0 : Math.max(0, now - before));
      const d = { frames: rate(f.dropped ?? 0, previous?.frames?.dropped), stream: rate(s.stream?.dropped ?? 0, previous?.stream?.dropped) };
      drops.spark.push(d);
      drops.value.textContent = `total ${f.dropped ?? 0} / ${s.stream?.dropped ?? 0}`;
      source.replaceChildren(el('span', {}, s.source?.description ?? s.source?.spec ?? '?'),
        el(`span.pill.${s.source?.state === 'running' ? 'ok' : 'warn'}`, {}, s.source?.state ?? '?'),
        el('span.muted', {}, `${s.stream?.clients ?? 0} stream clients · up ${fmt(s.uptime_s, 0)} s`));
      const entries = Object.entries(s.stages_ms ?? {});
      stages.replaceChildren(...(entries.length
        ? entries.map(([k, v]) => el('span.stage', {}, el('b', {}, k), ` ${fmt(v, 2)} ms`))
        : [el('span.muted', {}, 'no perception stages configured')]));
      panel.set_badge(`${fmt(f.processed_fps)} fps`, 'ok');
      previous = s;
      panel.root.dataset.polls = String(Number(panel.root.dataset.polls ?? 0) + 1);
      on_status?.(s);
    } catch (error) {
      panel.set_badge('no status', 'warn');
      previous = null;
    }
  }
  poll();
  setInterval(poll, 1000);
  return panel;
}
