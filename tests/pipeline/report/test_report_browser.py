"""The tiny run's report as a reader sees it, in headless Chromium with the network off, at 1280 and 800 px:
the answer (summary table and figure) in the first viewport, nothing cut off or wider than the page but
the tables' own scrolling boxes, the table of contents' links resolving, every image decoded, no
script or resource error.  Screenshots are kept in test-artifacts/."""

import json
import re
import shutil
import subprocess

import pytest

from paths import ROOT

# Recorded in the page itself on load: errors, images, what overflows its box, the answer's position,
# the table of contents' targets.
_PROBE = """<script>
window.__errors = [];
window.addEventListener("error",
  e => __errors.push(e.message || ("failed to load " + (e.target.tagName || "?"))), true);
const __consoleError = console.error;
console.error = (...a) => { __errors.push(a.join(" ")); __consoleError(...a); };
window.addEventListener("load", () => {
  const scrolls = e => e.closest(".wide, pre");
  const overflowing = [...document.body.querySelectorAll("*")]
    .filter(e => !scrolls(e) && e.scrollWidth > e.clientWidth + 1 && getComputedStyle(e).display !== "inline")
    .map(e => e.tagName + (e.id ? "#" + e.id : "") + ":" + e.scrollWidth + ">" + e.clientWidth);
  const box = sel => { const e = document.querySelector(sel); return e ? e.getBoundingClientRect().bottom : null; };
  const out = document.createElement("pre");
  out.id = "probe";
  out.textContent = JSON.stringify({
    images: [...document.images].map(i => [i.alt, i.naturalWidth, i.naturalHeight]),
    overflowing: overflowing,
    page_width: document.documentElement.scrollWidth, window_width: window.innerWidth,
    answer_table_bottom: box("#answer table"), answer_figure_bottom: box("#answer img"),
    window_height: window.innerHeight,
    toc: [...document.querySelectorAll("nav#toc a")].map(a => [a.getAttribute("href"),
          !!document.getElementById(a.getAttribute("href").slice(1))]),
    headings: [...document.querySelectorAll("h2")].map(h => h.textContent),
    errors: __errors});
  document.body.appendChild(out);
});
</script>"""
_OFFLINE = ["--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=http://127.0.0.1:9", "--no-proxy-server=false"]
_QUIET = ["--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run"]


def _chromium(tmp_path, *args):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    assert exe, "chromium is not installed: bash .ci/install"
    profile = ["--user-data-dir=" + str(tmp_path / "chromium-profile")]
    cmd = [
        exe,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--enable-logging=stderr",
        *_OFFLINE,
        *_QUIET,
        *profile,
        *args,
    ]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def _probe(report_html, tmp_path, width, height=900):
    page = tmp_path / f"probe{width}.html"
    page.write_text(report_html.replace("<head>", "<head>" + _PROBE, 1))
    proc = _chromium(
        tmp_path, f"--window-size={width},{height}", "--virtual-time-budget=10000", "--dump-dom", page.as_uri()
    )
    found = re.search(r'<pre id="probe">(.*?)</pre>', proc.stdout, re.S)
    assert found, proc.stderr[-2000:]
    return json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&").replace("&gt;", ">")), proc


@pytest.mark.browser
@pytest.mark.liggghts
@pytest.mark.parametrize("width", [1280, 800])
def test_the_report_as_a_reader_sees_it(tiny_report, tmp_path, width):
    probe, proc = _probe(tiny_report.read_text(), tmp_path, width)
    assert probe["errors"] == [] and "Uncaught" not in proc.stderr
    assert len(probe["images"]) >= 4 and all(w > 0 and h > 0 for _, w, h in probe["images"]), probe["images"]
    assert probe["overflowing"] == [], probe["overflowing"]
    assert probe["page_width"] <= probe["window_width"], "the page scrolls sideways"
    assert probe["toc"] and all(found for _, found in probe["toc"]), probe["toc"]
    assert {"Why theory and simulation differ", "Beyond Boltzmann, collision by collision", "Details"} <= set(
        probe["headings"]
    )
    if width == 1280:  # the answer on the first screen of a 1280 x 900 window
        assert probe["answer_table_bottom"] <= probe["window_height"]
        assert probe["answer_figure_bottom"] <= probe["window_height"]
    artifacts = ROOT / "test-artifacts"
    artifacts.mkdir(exist_ok=True)
    shot = artifacts / f"report-{width}.png"
    shot.unlink(missing_ok=True)
    _chromium(tmp_path, f"--window-size={width},900", f"--screenshot={shot}", tiny_report.as_uri())
    assert shot.exists() and shot.stat().st_size > 10_000


@pytest.mark.browser
@pytest.mark.liggghts
def test_the_overflow_check_catches_a_table_without_its_scrolling_box(tiny_report, tmp_path):
    """The check above can fail: with the one style rule that makes wide tables scroll inside their box
    removed, a table wider than an 800 px window is reported."""
    html = tiny_report.read_text()
    rule = ".wide{overflow-x:auto;max-width:100%}"
    assert rule in html
    probe, _ = _probe(html.replace(rule, "", 1).replace('class="wide"', 'class="plain"'), tmp_path, 800)
    assert probe["overflowing"] or probe["page_width"] > probe["window_width"]
