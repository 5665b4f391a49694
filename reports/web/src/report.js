// quadcert report: draws the figures described by the embedded JSON (#qc-data) with uPlot and
// typesets every .tex element with KaTeX. No number is computed here beyond laying out what the
// C++ side wrote: verdicts, metrics and claims come from summary.json.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('qc-data').textContent);
  const datasets = data.datasets || {};

  function typeset() {
    for (const el of document.querySelectorAll('.tex')) {
      const tex = el.getAttribute('data-tex');
      if (!tex) continue;
      try {
        katex.render(tex, el, { throwOnError: false, strict: 'ignore', displayMode: el.classList.contains('display') });
        el.classList.add('typeset');
      } catch (e) {
        el.textContent = tex;  // leave the source visible; KaTeX with throwOnError=false rarely gets here
      }
    }
  }

  function fmt(v) {
    if (v == null) return '';  // not hovering
    if (!isFinite(v)) return '—';
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(3);
    const t = v.toPrecision(4);
    return t.includes('.') ? t.replace(/\.?0+$/, '') : t;  // 1000 stays 1000
  }

  // Columns of one panel, aligned on the union of their time grids (uPlot.join).
  function panelData(panel) {
    const tables = [];
    const order = [];  // for each series: [table index, column index]
    const byDs = new Map();
    for (const s of panel.series) {
      const ds = datasets[s.ds];
      if (!ds) throw new Error(`panel ${panel.id}: dataset ${s.ds} missing`);
      const col = ds.columns[s.col];
      if (!col) throw new Error(`panel ${panel.id}: column ${s.col} missing in ${s.ds}`);
      if (!byDs.has(s.ds)) {
        byDs.set(s.ds, tables.length);
        tables.push([ds.t]);
      }
      const ti = byDs.get(s.ds);
      tables[ti].push(col);
      order.push([ti, tables[ti].length - 1]);
    }
    let joined;
    if (tables.length === 1) {
      joined = tables[0];
    } else {
      joined = uPlot.join(tables);
    }
    // uPlot.join lays columns out table by table; map each series to its joined column.
    const offsets = [];
    let off = 1;
    for (const t of tables) { offsets.push(off); off += t.length - 1; }
    const cols = [joined[0]];
    for (const [ti, ci] of order) cols.push(joined[offsets[ti] + ci - 1]);
    for (const h of panel.hlines || []) cols.push(cols[0].map(() => h.y));
    return cols;
  }

  const charts = [];
  function drawPanel(el, panel, syncKey) {
    const cols = panelData(panel);
    const series = [{ label: panel.xlabel || 't (s)', value: (u, v) => (v == null ? '' : panel.xlabel ? fmt(v) : v.toFixed(3)) }];
    for (const s of panel.series) {
      // points: markers only (a scan's evaluations), no line between them
      series.push({
        label: s.label, stroke: s.color, width: s.points ? 1 : s.width || 1.5, dash: s.dash || undefined,
        value: (u, v) => fmt(v), spanGaps: !s.points,
        paths: s.points ? () => null : s.stepped ? uPlot.paths.stepped({ align: 1 }) : undefined,
        points: s.points ? { show: true, size: 7, fill: s.color, stroke: s.color } : undefined,
      });
    }
    for (const h of panel.hlines || []) {
      series.push({ label: h.label, stroke: h.color || '#888', width: 1, dash: [6, 4], value: (u, v) => fmt(v), points: { show: false } });
    }
    const width = Math.max(320, el.clientWidth || 600);
    const opts = {
      title: panel.title, width, height: panel.height || 230,
      cursor: { sync: { key: syncKey }, drag: { x: true, y: true, uni: 30 } },
      // A constant signal (e.g. λ ≡ 0 when nothing saturates) gets a ±1 range around its value,
      // not uPlot's default 0..100.
      // xlog / ylog: logarithmic axes (a margin's scan spans decades of v and of the metric).
      scales: {
        x: panel.xlog ? { time: false, distr: 3 } : { time: false },
        y: panel.ylog
          ? { distr: 3, range: (u, min, max) => uPlot.rangeLog(min, min === max ? max * 10 : max, 10, true) }
          : { range: (u, min, max) => (min === max ? [min - 1, max + 1] : uPlot.rangeNum(min, max, 0.1, true)) },
      },
      // vlines: vertical markers (a margin's edge), drawn over the plot.
      hooks: panel.vlines ? { draw: [(u) => {
        const ctx = u.ctx;
        ctx.save();
        for (const v of panel.vlines) {
          const x = u.valToPos(v.x, 'x', true);
          ctx.strokeStyle = v.color || '#7b3fb5';
          ctx.lineWidth = 2 * (window.devicePixelRatio || 1);
          ctx.setLineDash([]);
          ctx.beginPath();
          ctx.moveTo(x, u.bbox.top);
          ctx.lineTo(x, u.bbox.top + u.bbox.height);
          ctx.stroke();
          ctx.fillStyle = v.color || '#7b3fb5';
          ctx.font = `${12 * (window.devicePixelRatio || 1)}px sans-serif`;
          ctx.fillText(v.label || '', x + 4, u.bbox.top + 14 * (window.devicePixelRatio || 1));
        }
        ctx.restore();
      }] } : {},
      axes: [
        { label: panel.xlabel || 't (s)', size: 40, values: panel.xlog ? (u, vals) => vals.map(fmt) : undefined },
        { label: panel.ylabel || '', size: 70, values: (u, vals) => vals.map(fmt) },
      ],
      legend: { live: true },
      series,
    };
    const chart = new uPlot(opts, cols, el);
    el.dataset.drawn = String(cols[0].length);
    charts.push([chart, el]);
  }

  function drawFigures() {
    for (const fig of data.figures || []) {
      const host = document.getElementById(`fig-${fig.id}`);
      if (!host) continue;
      for (const panel of fig.panels) {
        const el = host.querySelector(`[data-panel="${panel.id}"]`);
        if (!el) continue;
        try {
          drawPanel(el, panel, fig.id);
        } catch (e) {
          el.textContent = `cannot draw ${panel.id}: ${e.message}`;
          el.classList.add('error');
          throw e;
        }
      }
    }
  }

  function resize() {
    for (const [chart, el] of charts) {
      const w = Math.max(320, el.clientWidth);
      if (Math.abs(w - chart.width) > 4) chart.setSize({ width: w, height: chart.height });
    }
  }

  typeset();
  drawFigures();
  let timer = null;
  window.addEventListener('resize', () => { clearTimeout(timer); timer = setTimeout(resize, 150); });
  document.body.classList.add('ready');
})();
