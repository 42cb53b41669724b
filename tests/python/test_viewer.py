# SPDX-License-Identifier: MIT
# `lucent serve` in a real browser: Debian's chromium, headless, driven over the DevTools
# protocol (python3-websocket). The page must refine the image, draw the ray tree of the pixel
# clicked as `lucent explain` prints it, show a broken scene's file:line, and the server must
# refuse paths outside its own, oversized requests, and survive clients that hang up.
import base64
import json
import os
import pathlib
import shutil
import socket
import subprocess
import time
import urllib.request

import pytest

from conftest import BINARY, ROOT, run_lucent

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
try:
    import websocket  # Debian's python3-websocket
except ImportError:
    websocket = None

WIDTH, SPP = 128, 16
OPTIONS = ["--width", str(WIDTH), "--spp", str(SPP)]


def raw_request(port, data, read=65536):
    """Sends bytes as they are (no client library tidies the path) and returns the reply."""
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(data)
        reply = b""
        while len(reply) < read:
            chunk = s.recv(65536)
            if not chunk:
                break
            reply += chunk
    return reply


def status_code(reply):
    return int(reply.split(b" ", 2)[1])


@pytest.fixture
def server(tmp_path):
    scene = tmp_path / "scene.yaml"
    shutil.copy(ROOT / "scenes" / "whitted.yaml", scene)
    # Started in the scene's folder, so that the page shows its short name.
    log = open(tmp_path / "serve.log", "w")  # a file: a pipe nobody reads could fill up
    p = subprocess.Popen([BINARY, "serve", scene.name, "--port", "0", "--threads", "2", *OPTIONS],
                         stdout=subprocess.PIPE, stderr=log, text=True, cwd=tmp_path)
    line = p.stdout.readline()
    assert "http://127.0.0.1:" in line, line + (tmp_path / "serve.log").read_text()
    port = int(line.rsplit(":", 1)[1].split("/")[0])
    yield scene, port
    p.terminate()
    assert p.wait(timeout=10) == 0
    log.close()


def test_refuses_paths_and_big_requests_and_survives_hangups(server):
    scene, port = server
    for path in [b"/../../etc/passwd", b"/%2e%2e/%2e%2e/etc/passwd", b"/..%2f..%2fetc%2fpasswd",
                 b"/%252e%252e%252fetc%252fpasswd", b"/image.png/../../../etc/passwd",
                 b"//etc/passwd", b"/etc/passwd", b"/..\\..\\etc\\passwd", b"/scene.yaml"]:
        reply = raw_request(port, b"GET " + path + b" HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
        assert 400 <= status_code(reply) < 500, path
        assert b"root:" not in reply and b"camera:" not in reply
    # A page of another site reaching 127.0.0.1 by DNS rebinding names its own host.
    reply = raw_request(port, b"GET /status HTTP/1.1\r\nHost: evil.example\r\nConnection: close\r\n\r\n")
    assert status_code(reply) == 403
    reply = raw_request(port, b"GET /status HTTP/1.1\r\nHost: localhost:1\r\nConnection: close\r\n\r\n")
    assert status_code(reply) == 200
    big = b"x" * 100000
    reply = raw_request(port, b"POST /settings HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: %d\r\n"
                        b"Connection: close\r\n\r\n" % len(big) + big)
    assert status_code(reply) == 413
    reply = raw_request(port, b"GET /status?" + b"a" * 1000 + b" HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                        b"Connection: close\r\n\r\n")
    assert status_code(reply) == 400  # queries are bounded at 512 bytes
    reply = raw_request(port, b"POST /settings?integrator=x&spp=1&exposure=0&tonemap=clamp "
                        b"HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\nConnection: close\r\n\r\n")
    assert status_code(reply) == 400 and b"integrator" in reply
    for query in [b"x=1abc&y=2", b"x=-1&y=0", b"x=100000&y=0", b"y=0"]:
        reply = raw_request(port, b"GET /explain?" + query + b" HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                            b"Connection: close\r\n\r\n")
        assert status_code(reply) in (400, 503), query
    # Clients that hang up in the middle of the event stream and of an image.
    for _ in range(5):
        s = socket.create_connection(("127.0.0.1", port), timeout=10)
        s.sendall(b"GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
        got = b""
        while b"data:" not in got:
            chunk = s.recv(4096)
            assert chunk, got
            got += chunk
        s.close()
    for _ in range(20):
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/status") as r:
            if json.load(r)["image"]:
                break
        time.sleep(0.1)
    s = socket.create_connection(("127.0.0.1", port), timeout=10)
    s.sendall(b"GET /image.png HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
    s.recv(16)
    s.close()
    with urllib.request.urlopen(f"http://127.0.0.1:{port}/status") as r:
        assert json.load(r)["width"] == WIDTH
    # A second server on the same port says so and exits 1.
    taken = run_lucent("serve", scene, "--port", port, check=False)
    assert taken.returncode == 1 and f"cannot listen on 127.0.0.1 port {port}" in taken.stderr


class Browser:
    """Headless chromium and one page, over the DevTools protocol."""

    def __init__(self, profile):
        self.process = subprocess.Popen(
            [CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
             "--no-first-run", "--remote-debugging-port=0", "--remote-allow-origins=*",
             f"--user-data-dir={profile}", "--window-size=1024,900", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = pathlib.Path(profile) / "DevToolsActivePort"
        for _ in range(200):
            if port_file.exists() and port_file.read_text().count("\n") >= 1:
                break
            time.sleep(0.05)
        port = int(port_file.read_text().split()[0])
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list") as r:
            page = next(t for t in json.load(r) if t["type"] == "page")
        self.ws = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=20)
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == self.next_id:
                assert "error" not in message, message
                return message["result"]

    def eval(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True,
                      awaitPromise=True)
        assert "exceptionDetails" not in r, r
        return r["result"].get("value")

    def wait(self, expression, timeout=15):
        end = time.time() + timeout
        while time.time() < end:
            if self.eval(expression):
                return
            time.sleep(0.05)
        raise AssertionError("timed out waiting for " + expression)

    def screenshot(self, path):
        # Half size: the docs' pictures stay small.
        shot = self.call("Page.captureScreenshot", format="png",
                         clip={"x": 0, "y": 0, "width": 1024, "height": 900, "scale": 0.5})
        pathlib.Path(path).write_bytes(base64.b64decode(shot["data"]))

    def close(self):
        self.ws.close()
        self.process.terminate()
        self.process.wait(timeout=10)


def flatten(node):
    yield node
    for child in node["children"]:
        yield from flatten(child)


@pytest.mark.skipif(CHROMIUM is None or websocket is None,
                    reason="chromium or python3-websocket is not installed "
                           "(scripts/install-deps.sh installs them)")
def test_page_refines_and_explains_the_clicked_pixel(server, tmp_path):
    scene, port = server
    shots = pathlib.Path(os.environ.get("LUCENT_SCREENSHOTS", tmp_path))
    shots.mkdir(parents=True, exist_ok=True)
    browser = Browser(tmp_path / "profile")
    try:
        browser.call("Page.navigate", url=f"http://127.0.0.1:{port}/")
        # Restart with the path tracer from the page, as a user would, and watch it refine.
        browser.wait("window.lucent && lucent.status && lucent.status.width > 0")
        # Every image the page shows, with its generation (one per restart) and pass.
        browser.eval("window.shown = []; new MutationObserver(() => shown.push([+document.body"
                     ".dataset.generation, +document.body.dataset.passes])).observe(document.body, "
                     "{attributes: true, attributeFilter: ['data-image']}); 0")
        # The last image of the current generation is on the page.
        browser.eval("window.settled = () => !lucent.status.rendering && !lucent.status.error && "
                     "+document.body.dataset.generation === lucent.status.generation && "
                     "+document.body.dataset.passes === lucent.status.total_passes; 0")
        browser.eval("""(() => { const s = document.getElementById('integrator');
            s.value = 'path'; s.dispatchEvent(new Event('change')); })()""")
        browser.wait("lucent.status.integrator === 'path' && settled()")
        generation = browser.eval("lucent.status.generation")
        shown = [passes for g, passes in browser.eval("shown") if g == generation]
        total = browser.eval("lucent.status.total_passes")
        assert len(shown) >= 2 and shown == sorted(shown) and shown[-1] == total, shown
        # Back to Whitted for the ray tree (I = local + kr I_r + kt I_t at every hit).
        browser.eval("""(() => { const s = document.getElementById('integrator');
            s.value = 'whitted'; s.dispatchEvent(new Event('change')); })()""")
        browser.wait("lucent.status.integrator === 'whitted' && settled()")
        # Click the pixel through the glass sphere, where the tree reflects and refracts.
        px, py = 64, 36
        rect = browser.eval("(() => { const r = document.getElementById('image')"
                            ".getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()")
        x = rect[0] + (px + 0.5) * rect[2] / WIDTH
        y = rect[1] + (py + 0.5) * rect[3] / browser.eval("document.getElementById('image').naturalHeight")
        for kind in ("mousePressed", "mouseReleased"):
            browser.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left",
                         clickCount=1)
        browser.wait(f"document.body.dataset.explained === '{px},{py}'")
        cli = json.loads(run_lucent("explain", scene.name, "--pixel", px, py, "--json",
                                    "--integrator", "whitted", *OPTIONS, cwd=scene.parent).stdout)
        assert browser.eval("lucent.explained") == cli
        listed = browser.eval("[...document.querySelectorAll('#tree li')]"
                              ".map(li => JSON.parse(li.dataset.node))")
        nodes = list(flatten(cli["tree"]))
        assert len(nodes) >= 3  # the eye ray, a reflected and a transmitted one at least
        assert [(n["kind"], n["depth"], n["hit"] and n["hit"]["shape"], n.get("local"),
                 n.get("kr"), n.get("kt"), n["radiance"]) for n in nodes] == \
               [(r["kind"], r["depth"], r["shape"], r["local"], r["kr"], r["kt"], r["radiance"])
                for r in listed]
        terms = browser.eval("[...document.querySelectorAll('#tree .terms')].map(e => e.textContent)")
        assert sum(t.startswith("I = local") for t in terms) == sum("local" in n for n in nodes)
        assert browser.eval("document.querySelectorAll('#side svg line').length") >= len(nodes)
        browser.screenshot(shots / "viewer.png")
        # A broken scene shows its file:line on the page; the fixed one renders again.
        good = scene.read_text()
        scene.write_text(good.replace("radius: 1.5", "radius: big"))
        browser.wait("!document.getElementById('error').hidden")
        error = browser.eval("document.getElementById('error').textContent")
        line = good.splitlines().index("    radius: 1.5") + 1
        assert error.startswith(f"{scene.name}:{line}: error:"), error
        browser.screenshot(shots / "viewer-error.png")
        scene.write_text(good)
        browser.wait("document.getElementById('error').hidden && settled()")
    finally:
        browser.close()
