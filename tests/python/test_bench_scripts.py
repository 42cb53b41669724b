# SPDX-License-Identifier: MIT
# The scene writers behind bench/scenes.sh's renders at SPD's default sizes: SPD's tetra and
# mount (bench/spd_tetra.py, bench/spd_mount.py) and the POV-Ray twin of an NFF
# (bench/nff_to_pov.py), checked against the files that SPD itself wrote and that ship in
# scenes/spd/; and the JSON of bench/pathtracer.sh's report (bench/pathtracer_img.py).
import itertools
import math
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPD = ROOT / "scenes" / "spd"


def run(script, *args):
    return subprocess.run([sys.executable, str(ROOT / "bench" / script), *map(str, args)],
                          check=True, capture_output=True, text=True).stdout


def triangles(nff):
    lines = nff.splitlines()
    out = []
    for i, line in enumerate(lines):
        if line == "p 3":
            out.append([tuple(map(float, lines[i + k].split())) for k in (1, 2, 3)])
    return out


def test_tetra_at_size_2_is_spds_own_file():
    assert run("spd_tetra.py", 2) == (SPD / "tetra-s2.nff").read_text()


def test_tetra_at_the_default_size_is_sierpinskis_tetrahedron():
    tris = triangles(run("spd_tetra.py", 6))
    assert len(tris) == 4 ** 6
    # Every face is equilateral, with the edge of the unit tetrahedron's (2 sqrt 2) over 2^5.
    edge = 2 * math.sqrt(2) / 2 ** 5
    for tri in tris:
        for a, b in itertools.combinations(tri, 2):
            assert math.dist(a, b) == pytest.approx(edge, rel=1e-5)
    # The small tetrahedra touch only at corners: no face is written twice.
    assert len({tuple(sorted(t)) for t in tris}) == len(tris)
    # And all lie in the big one: -V.p <= 1 for each of its corners V (its faces' half-spaces).
    for tri in tris:
        for p in tri:
            for v in ((1, 1, 1), (-1, -1, 1), (-1, 1, -1), (1, -1, -1)):
                assert -sum(a * b for a, b in zip(v, p)) <= 1 + 1e-9


def test_mount_at_size_2_is_spds_own_file():
    assert run("spd_mount.py", 2) == (SPD / "mount-s2.nff").read_text()


def test_mount_at_the_default_size_is_a_closed_height_field():
    tris = triangles(run("spd_mount.py", 6))
    assert len(tris) == 2 * 4 ** 6
    # Every corner lies on the 65 x 65 grid over [-1, 1]^2, with one height wherever it is met,
    # so that neighbouring squares share their edges (no cracks).
    heights = {}
    for tri in tris:
        for x, y, z in tri:
            i, j = (x + 1) * 32, (y + 1) * 32
            assert i == pytest.approx(round(i), abs=1e-4) and j == pytest.approx(round(j), abs=1e-4)
            assert heights.setdefault((round(i), round(j)), z) == z
    assert len(heights) == 65 * 65
    # The border stays at the height of SPD's corners, 0, only at the four corners; the rest
    # of the mountain rises and falls.
    assert all(heights[c] == 0 for c in ((0, 0), (64, 0), (64, 64), (0, 64)))
    assert len({z for z in heights.values()}) > 4000


def test_mount_refuses_a_size_spd_does_not_define():
    result = subprocess.run([sys.executable, str(ROOT / "bench" / "spd_mount.py"), "8"],
                            capture_output=True, text=True)
    assert result.returncode != 0 and "1 to 7" in result.stderr and result.stdout == ""


@pytest.mark.parametrize("scene", ["tetra-s2", "mount-s2"])
def test_pov_twin_of_a_shipped_scene_is_the_file_spd_wrote(tmp_path, scene):
    pov = run("nff_to_pov.py", SPD / f"{scene}.nff", SPD / "pov" / f"{scene}.pov")
    assert pov == (SPD / "pov" / f"{scene}.pov").read_text()


def test_pov_twin_of_a_larger_size_has_its_geometry(tmp_path):
    nff = tmp_path / "tetra-s4.nff"
    nff.write_text(run("spd_tetra.py", 4))
    pov = run("nff_to_pov.py", nff, SPD / "pov" / "tetra-s2.pov")
    assert pov.count("triangle {") == 4 ** 4
    assert pov.startswith((SPD / "pov" / "tetra-s2.pov").read_text().split("object {")[0])


def test_pov_twin_refuses_a_template_of_another_view(tmp_path):
    result = subprocess.run([sys.executable, str(ROOT / "bench" / "nff_to_pov.py"),
                             str(SPD / "tetra-s2.nff"), str(SPD / "pov" / "mount-s2.pov")],
                            capture_output=True, text=True)
    assert result.returncode != 0
    assert "camera" in result.stderr


def test_path_tracer_report_writes_its_settings_as_json(tmp_path):
    # The report of bench/pathtracer.sh: settings from NAME=VALUE words (numbers as numbers,
    # empty as null, text as text) beside the engines' rows, as JSON.
    import json
    tsv = tmp_path / "results.tsv"
    tsv.write_text("engine\tspp\tmedian_render_s\tsamples_per_s\tmrays_per_s\tequal_time_spp\t"
                   "rmse\trmse_excl_light\tmean_ratio\n"
                   "Lucent\t64\t8.5\t1.95e6\t10.7\t96\t0.0069\t0.0063\t1.0006\n")
    out = tmp_path / "pathtracer.json"
    run("pathtracer_img.py", "report", tsv, out, "size=512", "equal_time_budget_s=",
        "budget=12.5", 'reference=a "quoted" path.pfm')
    doc = json.loads(out.read_text())
    assert doc["settings"]["size"] == 512
    assert doc["settings"]["equal_time_budget_s"] is None
    assert doc["settings"]["budget"] == 12.5
    assert doc["settings"]["reference"] == 'a "quoted" path.pfm'
    assert doc["engines"][0]["equal_time_spp"] == 96
    assert not (tmp_path / "pathtracer.json.tmp").exists()
