# SPDX-License-Identifier: MIT
# The lucent Python module against the lucent program: the same scene, options and seed give the
# same bits as its PFM and the same ray tree as `lucent explain --json`.
import json
import signal
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

import lucent
from conftest import ROOT, run_lucent, read_pfm

WHITTED = str(ROOT / "scenes" / "whitted.yaml")
CORNELL = str(ROOT / "scenes" / "cornell" / "cornell-path.yaml")


def small_scene():
    """A sphere 5 units in front of an eye at the origin, one point light: depths known by hand."""
    return {
        "camera": {"from": [0, 0, 0], "at": [0, 0, 1], "up": [0, 1, 0], "fov": 30,
                   "resolution": [33, 33]},
        "background": [0.1, 0.2, 0.3],
        "materials": [{"name": "red", "color": [0.8, 0.2, 0.2], "diffuse": 0.9}],
        "lights": [{"type": "point", "position": [-2, 3, 0], "color": [1, 1, 1]}],
        "shapes": [{"type": "sphere", "center": [0, 0, 5], "radius": 1, "material": "red"}],
    }


SMALL_YAML = """\
camera:
  from: [0, 0, 0]
  at: [0, 0, 1]
  up: [0, 1, 0]
  fov: 30
  resolution: [33, 33]
background: [0.1, 0.2, 0.3]
materials:
  - {name: red, color: [0.8, 0.2, 0.2], diffuse: 0.9}
lights:
  - {type: point, position: [-2, 3, 0], color: [1, 1, 1]}
shapes:
  - {type: sphere, center: [0, 0, 5], radius: 1, material: red}
"""


def same_bits(a, b):
    return a.shape == b.shape and np.array_equal(a.view(np.uint32), b.view(np.uint32))


@pytest.mark.parametrize("scene,options", [
    (WHITTED, dict(width=64, spp=4, seed=3)),
    (CORNELL, dict(width=48, spp=8, seed=1, integrator="path")),
    (CORNELL, dict(width=32, spp=3, seed=2, integrator="sppm")),  # photons, an iteration a pass
])
def test_render_is_the_command_lines_pfm(tmp_path, scene, options):
    pfm = tmp_path / "cli.pfm"
    flags = [f"--{k}={v}" for k, v in options.items()]
    run_lucent("render", scene, "-o", pfm, "-q", "--threads", 2, *flags)
    image = lucent.render(lucent.load(scene), threads=1, **options)
    assert image.dtype == np.float32 and image.shape[2] == 3
    assert same_bits(image, read_pfm(pfm))


def test_dict_renders_as_the_same_yaml_file(tmp_path):
    path = tmp_path / "small.yaml"
    path.write_text(SMALL_YAML)
    from_file = lucent.render(lucent.load(str(path)), spp=2)
    from_dict = lucent.render(lucent.Scene(small_scene()), spp=2)
    assert same_bits(from_dict, from_file)
    # NumPy values are taken as lists and numbers.
    d = small_scene()
    d["shapes"][0]["center"] = np.array([0.0, 0.0, 5.0])
    d["shapes"][0]["radius"] = np.float64(1)
    assert same_bits(lucent.render(lucent.Scene(d), spp=2), from_file)


def test_dict_error_names_its_line():
    # Read as the files are: a bad value when the dict is read, a missing material when built.
    d = small_scene()
    d["shapes"][0]["radius"] = "one"
    with pytest.raises(lucent.Error) as info:
        lucent.Scene(d)
    e = info.value
    assert e.file == "<dict>" and '"radius": "one"' in lucent_line(d, e.line)
    assert str(e).startswith(f"<dict>:{e.line}: error:") and '"radius": "one"' in str(e)
    d = small_scene()
    d["shapes"][0]["material"] = "blue"
    scene = lucent.Scene(d)
    with pytest.raises(lucent.Error) as info:
        lucent.render(scene)
    # The line is where the shape's map opens, a few lines above its material.
    lines = json.dumps(d, indent=2).splitlines()[info.value.line - 1:info.value.line + 8]
    assert lines[0].strip() == "{" and '"material": "blue"' in "\n".join(lines)
    assert "unknown material 'blue'" in str(info.value)


def lucent_line(d, line):
    return json.dumps(d, indent=2).splitlines()[line - 1]


def test_file_error_names_file_and_line(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(SMALL_YAML.replace("radius: 1,", "radius: one,"))
    with pytest.raises(lucent.Error) as info:
        lucent.render(lucent.load(str(path)))
    # The sphere is on line 13 of SMALL_YAML.
    assert info.value.file == str(path) and info.value.line == 13
    assert str(info.value).startswith(f"{path}:13: error:")
    with pytest.raises(lucent.Error) as missing:
        lucent.load(str(tmp_path / "none.yaml"))
    assert "no such file" in str(missing.value)


def test_bad_options_raise():
    scene = lucent.Scene(small_scene())
    with pytest.raises(ValueError):
        lucent.render(scene, integrator="nope")
    with pytest.raises(ValueError):
        lucent.explain(scene, 40, 0)
    with pytest.raises(ValueError):
        lucent.aov(scene, "nope")


@pytest.mark.parametrize("pixel,options", [
    ((32, 20), dict(width=64, spp=4)),
    ((30, 30), dict(width=64, spp=2, integrator="path", seed=5)),
])
def test_explain_is_the_command_lines(pixel, options):
    flags = [f"--{k}={v}" for k, v in options.items()]
    cli = json.loads(run_lucent("explain", WHITTED, "--pixel", *pixel, "--json", *flags).stdout)
    tree = lucent.explain(lucent.load(WHITTED), *pixel, **options)
    assert tree == cli
    assert tree["tree"]["kind"] == "camera" and tree["pixel"] == list(pixel)


def test_depth_aov_by_hand():
    # Pixel (16, 16) looks straight down +z at the sphere's near pole, 5 - 1 = 4 away; the corner
    # pixel misses (depth 0). Normals there point back at the eye.
    scene = lucent.Scene(small_scene())
    depth = lucent.aov(scene, "depth")
    assert depth.shape == (33, 33, 3)
    assert depth[16, 16, 0] == pytest.approx(4.0, abs=1e-5)
    assert depth[0, 0, 0] == 0
    normal = lucent.aov(scene, "normal")
    assert normal[16, 16] == pytest.approx([0, 0, -1], abs=1e-5)


def test_write_and_read_back(tmp_path):
    image = np.random.default_rng(1).random((5, 7, 3), dtype=np.float32)
    lucent.write(str(tmp_path / "a.pfm"), image)
    assert same_bits(read_pfm(tmp_path / "a.pfm"), image)
    lucent.write(str(tmp_path / "b.exr"), image, exposure=1)
    assert np.array_equal(lucent.read(str(tmp_path / "b.exr")), image * 2)
    lucent.write(str(tmp_path / "c.png"), image)
    png = lucent.read(str(tmp_path / "c.png"))
    assert np.abs(png - image).max() < 0.01  # 8-bit sRGB steps
    with pytest.raises(lucent.Error):
        lucent.write(str(tmp_path / "d.tiff"), image)
    assert not (tmp_path / "d.tiff").exists()
    with pytest.raises(ValueError):
        lucent.write(str(tmp_path / "e.pfm"), np.zeros((4, 4)))


def test_progress_counts_passes_and_can_stop():
    scene = lucent.Scene(small_scene())
    calls = []
    full = lucent.render(scene, spp=32, progress=lambda done, total: calls.append((done, total)))
    total = calls[0][1]
    assert calls == [(i, total) for i in range(total + 1)]
    stopped = lucent.render(scene, spp=32, progress=lambda done, total: done < 2)
    assert not np.array_equal(stopped, full)  # two of the passes: a noisier image
    with pytest.raises(ZeroDivisionError):
        lucent.render(scene, spp=32, progress=lambda done, total: 1 / 0)


def test_gil_is_released_while_rendering():
    # While a render runs on another thread, this one keeps running Python.
    scene = lucent.load(WHITTED)
    counts = []
    ticks = [0]
    done = threading.Event()

    def work():
        lucent.render(scene, width=160, spp=16, threads=1,
                      progress=lambda d, t: counts.append(ticks[0]))
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        ticks[0] += 1
    t.join()
    assert counts[-1] - counts[1] > 1000


def test_ctrl_c_stops_the_render(tmp_path):
    script = textwrap.dedent(f"""
        import lucent, sys
        scene = lucent.load({WHITTED!r})
        def progress(done, total):
            print(done, total, flush=True)
        try:
            lucent.render(scene, width=160, spp=256, threads=1, progress=progress)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(3)
        print("finished", flush=True)
    """)
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    first = p.stdout.readline().split()
    assert first[0] == "0"
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    lines = out.split()
    assert p.returncode == 3 and lines[-1] == "interrupted"
    # It stopped at the next pass or so, far from the last.
    assert len(out.splitlines()) < int(first[1])
