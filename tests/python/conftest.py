# SPDX-License-Identifier: MIT
# Shared by the Python tests: the lucent program beside the module, the repository, a PFM reader
# of our own (so that the module's arrays are checked against the file, not against itself).
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BINARY = str(pathlib.Path(os.environ.get("LUCENT_BINARY", ROOT / "build" / "lucent")).resolve())


def run_lucent(*args, check=True, cwd=None):
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, check=check,
                          cwd=cwd)


def read_pfm(path):
    """A PFM: 'PF', width height, scale (negative: little-endian), rows bottom to top."""
    data = pathlib.Path(path).read_bytes()
    header, rest = data.split(b"\n", 3)[:3], data.split(b"\n", 3)[3]
    assert header[0] == b"PF"
    width, height = map(int, header[1].split())
    assert float(header[2]) < 0
    image = np.frombuffer(rest, dtype="<f4").reshape(height, width, 3)
    return image[::-1]


@pytest.fixture
def root():
    return ROOT
