#!/usr/bin/env python3
"""Browser test of the report and the plots (issue #15, item 5).

Loads, in headless Chromium, every image of a report's index.html and every
SVG under the folders given, and fails when

* an image of the report does not load;
* a text element's box (as the browser sets it, in its font) leaves its
  SVG's view box, i.e. a title or label would be clipped;
* a legend's box overlaps a plotted data mark (a dot, or a line segment,
  with its stroke width): the SVGs mark legends with class "legend" (the
  box "legend-box") and data with class "data" (crates/wheelrail/src/plot).

Two planted SVGs, one with a legend over a line and one with a clipped
title, are checked with the others; unless exactly their defects are found
the test fails, so that checks that have stopped working cannot pass.

Usage: browser_test.py FOLDER...   (each holding SVGs, a report's
index.html, or both; searched recursively)

No third-party Python package: the page is built here, run by
`chromium --headless --dump-dom` (with a virtual-time budget, so that the
images load and the checks finish before the DOM is printed), and the
result read back from the DOM. Where no Chromium is found (CHROMIUM, or
chromium / chromium-browser / google-chrome on PATH) the test is skipped
with a message and exit status 0.
"""

import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

CHECK_JS = r"""
function segHitsRect(p, q, r) {
  // Liang-Barsky: does segment p-q meet rectangle r = {x, y, w, h}?
  let t0 = 0, t1 = 1;
  const dx = q[0] - p[0], dy = q[1] - p[1];
  const tests = [[-dx, p[0] - r.x], [dx, r.x + r.w - p[0]], [-dy, p[1] - r.y], [dy, r.y + r.h - p[1]]];
  for (const [pi, qi] of tests) {
    if (pi === 0) { if (qi < 0) return false; }
    else {
      const t = qi / pi;
      if (pi < 0) t0 = Math.max(t0, t); else t1 = Math.min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}
function inflate(r, d) { return {x: r.x - d, y: r.y - d, w: r.w + 2 * d, h: r.h + 2 * d}; }
function boxOf(el, svgRect) {
  const b = el.getBoundingClientRect();
  return {x: b.left - svgRect.left, y: b.top - svgRect.top, w: b.width, h: b.height};
}
function checkSvg(holder) {
  const name = holder.dataset.name;
  const svg = holder.querySelector("svg");
  const problems = [];
  if (!svg) { return [name + ": no <svg> element"]; }
  const vb = svg.viewBox.baseVal;
  const W = vb && vb.width ? vb.width : svg.width.baseVal.value;
  const H = vb && vb.height ? vb.height : svg.height.baseVal.value;
  const sr = svg.getBoundingClientRect();
  const scale = sr.width / W;
  const tol = 1.0;
  for (const t of svg.querySelectorAll("text")) {
    const b = boxOf(t, sr);
    const x0 = b.x / scale, y0 = b.y / scale, x1 = (b.x + b.w) / scale, y1 = (b.y + b.h) / scale;
    if (b.w > 0 && (x0 < -tol || y0 < -tol || x1 > W + tol || y1 > H + tol)) {
      problems.push(name + ": text leaves the view box (" + x0.toFixed(1) + ", " + y0.toFixed(1) + ") - (" +
        x1.toFixed(1) + ", " + y1.toFixed(1) + ") of " + W + " x " + H + ": \"" + t.textContent.slice(0, 60) + "\"");
    }
  }
  // the data marks, in the SVG's user units
  const dots = [], segs = [];
  for (const c of svg.querySelectorAll("circle.data")) {
    const sw = parseFloat(c.getAttribute("stroke-width") || "0");
    dots.push([c.cx.baseVal.value, c.cy.baseVal.value, c.r.baseVal.value + sw / 2]);
  }
  for (const p of svg.querySelectorAll("polyline.data")) {
    const hw = parseFloat(p.getAttribute("stroke-width") || "1") / 2;
    const pts = p.points;
    for (let i = 1; i < pts.numberOfItems; i++) {
      const a = pts.getItem(i - 1), b = pts.getItem(i);
      segs.push([[a.x, a.y], [b.x, b.y], hw]);
    }
  }
  const legends = svg.querySelectorAll("g.legend");
  for (const g of legends) {
    const boxEl = g.querySelector(".legend-box") || g;
    const b = boxOf(boxEl, sr);
    const r = {x: b.x / scale, y: b.y / scale, w: b.w / scale, h: b.h / scale};
    let hits = 0, first = "";
    for (const [cx, cy, rad] of dots) {
      const dx = Math.max(r.x - cx, 0, cx - r.x - r.w), dy = Math.max(r.y - cy, 0, cy - r.y - r.h);
      if (dx * dx + dy * dy < rad * rad) { hits++; if (!first) first = "dot at (" + cx.toFixed(1) + ", " + cy.toFixed(1) + ")"; }
    }
    for (const [p, q, hw] of segs) {
      if (segHitsRect(p, q, inflate(r, hw))) { hits++; if (!first) first = "line through (" + p[0].toFixed(1) + ", " + p[1].toFixed(1) + ")"; }
    }
    if (hits > 0) {
      problems.push(name + ": the legend box (" + r.x.toFixed(1) + ", " + r.y.toFixed(1) + ", " + r.w.toFixed(1) + " x " +
        r.h.toFixed(1) + ") covers " + hits + " data marks, the first a " + first);
    }
  }
  return {problems, legends: legends.length, dots: dots.length, segments: segs.length};
}
function run() {
  const out = {problems: [], svgs: 0, legends: 0, images: 0, texts: 0};
  for (const h of document.querySelectorAll("div.svg")) {
    const r = checkSvg(h);
    if (Array.isArray(r)) { out.problems.push(...r); continue; }
    out.problems.push(...r.problems);
    out.svgs++;
    out.legends += r.legends;
    out.texts += h.querySelectorAll("text").length;
  }
  const imgs = Array.from(document.querySelectorAll("img.report"));
  let pending = imgs.length;
  const finish = () => {
    for (const img of imgs) {
      if (!(img.complete && img.naturalWidth > 0)) out.problems.push("report: image " + img.dataset.src + " does not load");
    }
    out.images = imgs.length;
    document.getElementById("result").textContent = JSON.stringify(out);
  };
  if (pending === 0) { finish(); return; }
  for (const img of imgs) {
    const done = () => { if (--pending === 0) finish(); };
    if (img.complete) done(); else { img.addEventListener("load", done); img.addEventListener("error", done); }
  }
}
window.addEventListener("load", run);
"""


def find_chromium():
    for c in [os.environ.get("CHROMIUM"), "chromium", "chromium-browser", "google-chrome"]:
        if c and shutil.which(c):
            return shutil.which(c)
    return None


def unique_ids(svg, prefix):
    """Makes the ids of an inlined SVG unique in the page (clip paths, gradients)."""
    ids = set(re.findall(r'id="([^"]+)"', svg))
    for i in sorted(ids, key=len, reverse=True):
        svg = svg.replace(f'id="{i}"', f'id="{prefix}{i}"').replace(f"url(#{i})", f"url(#{prefix}{i})")
    return svg


# Two SVGs with a defect each, checked with the others: the test fails
# unless the checks find exactly these defects in them (a check that has
# stopped working cannot pass).
PLANTED = {
    "planted/legend-over-data.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100" viewBox="0 0 200 100">'
    '<polyline class="data" points="0,50 200,50" stroke="#000" stroke-width="2" fill="none"/>'
    '<g class="legend"><rect class="legend-box" x="10" y="40" width="50" height="20" fill="#fff"/></g></svg>',
    "planted/clipped-title.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100" viewBox="0 0 200 100">'
    '<text x="100" y="20" font-size="14" text-anchor="middle">a title far too long for its two hundred pixels</text></svg>',
}


def page(svgs, reports, base):
    parts = ["<!DOCTYPE html><html><head><meta charset=\"utf-8\"><style>body{margin:0}div.svg{display:inline-block;margin:4px}</style></head><body>"]
    for name, text in PLANTED.items():
        parts.append(f'<div class="svg" data-name="{name}">{text}</div>')
    for k, path in enumerate(svgs):
        text = path.read_text(encoding="utf-8")
        text = re.sub(r"^<\?xml[^>]*>", "", text)
        parts.append(f'<div class="svg" data-name="{html.escape(str(path.relative_to(base)))}">{unique_ids(text, f"f{k}-")}</div>')
    for report in reports:
        srcs = re.findall(r'<img src="([^"]+)"', report.read_text(encoding="utf-8"))
        for s in srcs:
            src = (report.parent / html.unescape(s)).resolve().as_uri()
            parts.append(f'<img class="report" style="display:none" data-src="{html.escape(s)}" src="{src}">')
        if not srcs:
            parts.append('<p id="noimg"></p>')
    parts.append('<pre id="result"></pre><script>' + CHECK_JS + "</script></body></html>")
    return "\n".join(parts)


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    chromium = find_chromium()
    if chromium is None:
        print("browser test SKIPPED: no Chromium found (set CHROMIUM or install Debian's chromium); the report and the plots were not checked in a browser")
        return 0
    folders = [Path(a).resolve() for a in argv[1:]]
    svgs, reports = [], []
    for f in folders:
        svgs += sorted(f.rglob("*.svg"))
        reports += sorted(f.rglob("index.html"))
    if not svgs and not reports:
        print(f"browser test: nothing to check under {' '.join(argv[1:])}")
        return 1
    base = Path(os.path.commonpath([str(f) for f in folders]))
    with tempfile.TemporaryDirectory(prefix="wheelrail-browser-") as tmp:
        harness = Path(tmp) / "check.html"
        harness.write_text(page(svgs, reports, base), encoding="utf-8")
        cmd = [
            chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            f"--user-data-dir={tmp}/profile", "--allow-file-access-from-files",
            "--virtual-time-budget=60000", "--window-size=1200,900", "--dump-dom", harness.as_uri(),
        ]
        try:
            dom = subprocess.run(cmd, capture_output=True, text=True, timeout=110).stdout
        except subprocess.TimeoutExpired:
            print("browser test FAILED: Chromium did not finish within 110 s")
            return 1
    m = re.search(r'<pre id="result">(.*?)</pre>', dom, re.S)
    if not m or not m.group(1).strip():
        print("browser test FAILED: the checks did not run (no result in the page)")
        return 1
    result = json.loads(html.unescape(m.group(1)))
    planted = [p for p in result["problems"] if p.startswith("planted/")]
    found = {p.split(":")[0] for p in planted}
    if found != set(PLANTED) or len(planted) != len(PLANTED):
        print("browser test FAILED: the checks do not find the planted defects exactly: " + "; ".join(planted or ["none found"]))
        return 1
    result["problems"] = [p for p in result["problems"] if not p.startswith("planted/")]
    for p in result["problems"]:
        print("  " + p)
    summary = (f"{result['svgs'] - len(PLANTED)} SVGs ({result['texts']} text elements, {result['legends'] - 1} legends), "
               f"{result['images']} report images; the planted defects were found")
    if result["problems"]:
        print(f"browser test FAILED: {len(result['problems'])} problems in {summary}")
        return 1
    print(f"browser test OK: {summary}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
