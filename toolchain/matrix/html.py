"""index.html: a static report that opens from file:// — no server, no external resources.

The grid (rows: shader × program × frame; columns: target/renderer) shows each cell's thumbnail and
status; clicking a cell opens its detail: reference (golden, else the cross-renderer consensus
image) vs result vs heatmap, every metric, times and diagnostics. "Failures only" hides the rows
where everything passes. All images are files under the report's images/ (relative links); the
cells' data is embedded in the page as JSON."""
from __future__ import annotations

import html
import json
from pathlib import Path

from .model import MatrixCell
from .summary import MARK, columns

CSS = """
body{font:14px/1.4 system-ui,sans-serif;margin:1em;color:#222;background:#fafafa}
h1{font-size:1.3em;margin:.2em 0}
.totals span{margin-right:1em}
table.grid{border-collapse:collapse;margin-top:.6em}
.grid th,.grid td{border:1px solid #ccc;padding:3px;text-align:center;vertical-align:top}
.grid th{background:#eee;font-weight:600;position:sticky;top:0}
.grid th.row{text-align:left;white-space:nowrap}
.grid td.cell{cursor:pointer;min-width:76px}
.grid td.cell:hover{outline:2px solid #36c}
.grid td.selected{outline:3px solid #36c}
.thumb{width:64px;height:64px;image-rendering:pixelated;display:block;margin:0 auto;background:#ddd}
.st{font-size:12px;font-weight:600}
.pass{background:#e6f4e6}.fail,.crash,.timeout{background:#fbdede}.expected-fail{background:#fff2cc}
.unsupported{background:#eee;color:#777}.unexpected{box-shadow:inset 0 0 0 3px #d00}
#detail{margin-top:1em;padding:.8em;border:1px solid #aaa;background:#fff}
#detail[hidden]{display:none}
#detail .imgs{display:flex;gap:12px;flex-wrap:wrap}
#detail figure{margin:0}#detail figure img{width:256px;image-rendering:pixelated;border:1px solid #ccc}
#detail figcaption{font-size:12px;color:#555}
#detail pre{white-space:pre-wrap;background:#f4f4f4;padding:.5em}
table.metrics{border-collapse:collapse;font-size:12px}
table.metrics td,table.metrics th{border:1px solid #ddd;padding:2px 6px;text-align:right}
"""

JS = r"""
(function () {
  var data = JSON.parse(document.getElementById('cells-data').textContent);
  var byKey = {};
  data.forEach(function (c) { byKey[c.key] = c; });
  var detail = document.getElementById('detail');
  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function figure(src, caption, cls) {
    var f = el('figure', {'class': cls});
    if (src) { f.appendChild(el('img', {src: src, alt: caption})); }
    else { f.appendChild(el('div', {'class': 'none'}, '(none)')); }
    f.appendChild(el('figcaption', {}, caption));
    return f;
  }
  function fmt(v) { return (typeof v === 'number') ? (Number.isInteger(v) ? String(v) : v.toPrecision(4)) : String(v); }
  function show(key) {
    var c = byKey[key];
    if (!c) return;
    document.querySelectorAll('td.selected').forEach(function (td) { td.classList.remove('selected'); });
    var td = document.querySelector('td.cell[data-key="' + CSS.escape(key) + '"]');
    if (td) td.classList.add('selected');
    detail.innerHTML = '';
    detail.appendChild(el('h2', {}, c.key));
    var st = c.status + (c.unexpected ? ' (unexpected ' + c.unexpected + ')' : '');
    detail.appendChild(el('p', {'class': 'st ' + c.status, id: 'detail-status'}, st));
    if (c.expectation) detail.appendChild(el('p', {}, 'expectation: ' + c.expectation));
    var imgs = el('div', {'class': 'imgs'});
    var ref = c.golden, refCap = 'golden';
    if (!ref && c.cross_reference && byKey[c.cross_reference]) {
      ref = byKey[c.cross_reference].image; refCap = 'reference: ' + c.cross_reference;
    }
    imgs.appendChild(figure(ref, refCap, 'reference'));
    imgs.appendChild(figure(c.image, 'result', 'result'));
    imgs.appendChild(figure(c.heatmap, 'heatmap', 'heatmap'));
    detail.appendChild(imgs);
    if (c.diagnostics.length) detail.appendChild(el('pre', {'class': 'diagnostics'}, c.diagnostics.join('\n')));
    var t = el('table', {'class': 'metrics'});
    var head = el('tr'); ['metric', 'vs golden', 'vs reference'].forEach(function (h) { head.appendChild(el('th', {}, h)); });
    t.appendChild(head);
    var names = Object.keys(c.golden_metrics || c.cross_metrics || {});
    names.forEach(function (n) {
      var tr = el('tr'); tr.appendChild(el('th', {}, n));
      tr.appendChild(el('td', {}, c.golden_metrics ? fmt(c.golden_metrics[n]) : '–'));
      tr.appendChild(el('td', {}, c.cross_metrics ? fmt(c.cross_metrics[n]) : '–'));
      t.appendChild(tr);
    });
    [['compile ms', c.compile_ms], ['init ms', c.init_ms], ['pipeline ms', c.pipeline_ms], ['frame ms', c.frame_ms]]
      .forEach(function (p) { var tr = el('tr'); tr.appendChild(el('th', {}, p[0])); tr.appendChild(el('td', {colspan: 2}, fmt(p[1]))); t.appendChild(tr); });
    detail.appendChild(t);
    if (c.device) detail.appendChild(el('p', {}, 'device: ' + c.device + ' — ' + c.driver));
    detail.hidden = false;
  }
  document.querySelectorAll('td.cell').forEach(function (td) {
    td.addEventListener('click', function () { show(td.getAttribute('data-key')); });
  });
  var box = document.getElementById('failures-only');
  box.addEventListener('change', function () {
    document.querySelectorAll('tr.row').forEach(function (tr) {
      tr.hidden = box.checked && tr.getAttribute('data-failing') !== '1';
    });
  });
})();
"""


def _cell_td(c: MatrixCell | None) -> str:
    if c is None:
        return "<td></td>"
    cls = f"cell {c.status}" + (" unexpected" if c.unexpected else "")
    label = MARK.get(c.status, "?") + " " + c.status + (" (unexpected)" if c.unexpected else "")
    flip = c.worst_flip()
    img = f'<img class="thumb" src="{html.escape(c.image)}" alt="{html.escape(c.key)}" loading="eager">' \
        if c.image else ""
    tip = html.escape("\n".join([c.key, *c.diagnostics[:4]]))
    extra = f"<div>{flip:.3f}</div>" if flip is not None else ""
    if c.status == "unsupported" and c.compile_ms:
        extra += f"<div><small>compiled {c.compile_ms:.0f} ms</small></div>"
    return (f'<td class="{cls}" data-key="{html.escape(c.key)}" title="{tip}">{img}'
            f'<div class="st">{html.escape(label)}</div>{extra}</td>')


def render(report: dict) -> str:
    cells: list[MatrixCell] = report["cells"]
    cols = columns(cells)
    rows: dict[tuple, dict[str, MatrixCell]] = {}
    for c in cells:
        rows.setdefault((c.shader, c.program, c.frame), {})[c.column] = c
    t = report["totals"]
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           '<meta name="viewport" content="width=device-width">', '<link rel="icon" href="data:,">',
           "<title>Prism compatibility matrix</title>", f"<style>{CSS}</style></head><body>",
           "<h1>Prism compatibility matrix</h1>",
           '<p class="totals">' + "".join(f"<span>{html.escape(k)}: <b>{v}</b></span>" for k, v in t.items()) + "</p>",
           f"<p>generated {html.escape(report.get('generated', ''))}"
           + (f" · shards {html.escape(', '.join(report['shards']))}" if report.get("shards") else "")
           + " · " + html.escape(", ".join(f"{k} {v}" for k, v in (report.get("tool_versions") or {}).items()))
           + "</p>",
           (f'<p>precision probes: {html.escape(", ".join(f"{k} {v}" for k, v in sorted(report["precision"]["summary"].get("by_status", {}).items())))}'
            f' · <a href="{html.escape(report["precision"]["path"])}">precision.md</a>'
            f' · <a href="{html.escape(report["precision"]["plot"])}">speed vs error</a></p>'
            if report.get("precision") else ""),
           '<label><input type="checkbox" id="failures-only"> failures only</label>',
           '<table class="grid"><thead><tr><th class="row">shader / program / frame</th>'
           + "".join(f"<th>{html.escape(col)}</th>" for col in cols) + "</tr></thead><tbody>"]
    for (shader, program, frame), by_col in sorted(rows.items()):
        failing = any(c.status != "pass" and c.status != "unsupported" or c.unexpected for c in by_col.values())
        out.append(f'<tr class="row" data-failing="{1 if failing else 0}"><th class="row">{html.escape(shader)}'
                   f"<br><small>{html.escape(program)} · f{frame}</small></th>"
                   + "".join(_cell_td(by_col.get(col)) for col in cols) + "</tr>")
    out.append("</tbody></table>")
    out.append('<section id="detail" hidden></section>')
    data = json.dumps([{k: v for k, v in c.to_dict().items() if k != "reasons"} for c in cells])
    data = data.replace("</", "<\\/")
    out.append(f'<script type="application/json" id="cells-data">{data}</script>')
    out.append(f"<script>{JS}</script></body></html>")
    return "\n".join(out) + "\n"


def write(report: dict, out_dir: Path) -> Path:
    p = Path(out_dir) / "index.html"
    p.write_text(render(report), encoding="utf-8")
    return p
