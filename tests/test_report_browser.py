"""The report of the tiny run, opened in headless Chromium with the network off: every figure decodes,
no script or resource error, the tables are there; a screenshot is kept in test-artifacts/."""

import json
import re
import shutil
import subprocess

import pytest

from paths import ROOT

# Recorded in the page itself: console.error calls and error events (a failed resource load included),
# then, on load, each image's decoded size and the number of tables.
_PROBE = """<script>
window.__errors = [];
window.addEventListener("error",
  e => __errors.push(e.message || ("failed to load " + (e.target.tagName || "?"))), true);
const __consoleError = console.error;
console.error = (...a) => { __errors.push(a.join(" ")); __consoleError(...a); };
window.addEventListener("load", () => {
  const out = document.createElement("pre");
  out.id = "probe";
  out.textContent = JSON.stringify({
    images: [...document.images].map(i => [i.alt, i.naturalWidth, i.naturalHeight]),
    tables: document.querySelectorAll("table").length,
    headings: [...document.querySelectorAll("h2")].map(h => h.textContent),
    errors: __errors});
  document.body.appendChild(out);
});
</script>"""
_OFFLINE = ["--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=http://127.0.0.1:9", "--no-proxy-server=false"]


def _chromium(*args):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    assert exe, "chromium is not installed: bash .ci/install"
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr", *_OFFLINE, *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


@pytest.mark.browser
@pytest.mark.liggghts
def test_report_renders_in_chromium(tiny_report, tmp_path):
    page = tmp_path / "probe.html"
    page.write_text(tiny_report.read_text().replace("<head>", "<head>" + _PROBE, 1))
    proc = _chromium("--virtual-time-budget=10000", "--dump-dom", page.as_uri())
    found = re.search(r'<pre id="probe">(.*?)</pre>', proc.stdout, re.S)
    assert found, proc.stderr[-2000:]
    probe = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert probe["errors"] == []
    assert "Uncaught" not in proc.stderr
    assert len(probe["images"]) >= 3 and all(w > 0 and h > 0 for _, w, h in probe["images"]), probe["images"]
    assert probe["tables"] >= 8
    assert {"Why theory and simulation differ", "Verdict", "Contact model: binary collisions"} <= set(probe["headings"])
    artifacts = ROOT / "test-artifacts"
    artifacts.mkdir(exist_ok=True)
    shot = artifacts / "report.png"
    shot.unlink(missing_ok=True)
    _chromium("--window-size=1280,6000", f"--screenshot={shot}", tiny_report.as_uri())
    assert shot.exists() and shot.stat().st_size > 10_000
