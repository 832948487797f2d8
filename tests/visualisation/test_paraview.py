"""ParaView opens the XDMF sidecar of every kind of run file (`dem run`, `coupler run` with pore fields, `fluid run`)
in each of its XDMF readers (the legacy XDMFReader and Xdmf3ReaderS/T) without a message, and shows the run file's
values.

Known in advance: the sidecar and its views file hold no data of their own, so at frame k every array ParaView shows
is, bit for bit, the run file's array at frame k as h5py reads it (docs/output.md "ParaView"): the particle outlines
/frames/world_vertices[k] (z = 0) with one polygon per particle as /particles/xdmf_topology lists it, and the cell
arrays velocity, angle, angular_velocity of frame k; the fluid's P1 vertices, its triangles' three corners, and the
velocity and pressure at those vertices, in the rows of frame k (/fluid/*_offsets, /fluid/frame_mesh). The frame
times are the stored ones exactly (the sidecar prints them with 17 significant digits)."""
import os
import shutil
import subprocess
from pathlib import Path

import h5py
import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
DUMP = Path(__file__).resolve().parent / "paraview_dump.py"
PVPYTHON = os.environ.get("COSIM_PVPYTHON") or shutil.which("pvpython")
READERS = ["XDMFReader", "Xdmf3ReaderS", "Xdmf3ReaderT"]
SCALE = float(os.environ.get("COSIM_TIMEOUT_SCALE", "1"))
SHORT = ["--set", "output.window=[1, 2]", "--log-level", "warn"]
FLUID = ("fluid={density: 1000, viscosity: 1.0, core_ratio: 0.72, mesh: uniform, mesh_size: 4.0e-3, top: open, "
         "scheme: semi-implicit}")
RUNS = {  # program, scenario and overrides: each run stores at least three frames
    "dem": ["dem", "run", REPO / "scenarios" / "default.yaml", "--set", "time.end=0.02", "--set",
            "output.interval=0.005", *SHORT],
    "coupler": ["coupler", "run", REPO / "scenarios" / "default.yaml", "--set", "time.end=0.004", "--set",
                "output.interval=0.002", "--set", FLUID, "--set", "coupling={every: 10, forces: hold, timeout: 600}",
                *SHORT],
    "fluid": ["fluid", "run", REPO / "tests" / "fluid_mesh" / "data" / "hydrostatic_holes.yaml", "--set",
              "output.xdmf=true", "--log-level", "warn"],
}

pytestmark = pytest.mark.skipif(PVPYTHON is None, reason="no pvpython (Debian's paraview, python3-paraview)")


@pytest.fixture(scope="module", params=sorted(RUNS))
def run_file(request, tmp_path_factory):
    bin_dir = Path(os.environ.get("COSIM_BIN", REPO / "build" / "bin"))
    program, *args = RUNS[request.param]
    folder = tmp_path_factory.mktemp(request.param)
    done = subprocess.run([str(bin_dir / program), *map(str, args), "--out", "run.h5"], cwd=folder,
                          capture_output=True, text=True, timeout=600 * SCALE)
    assert done.returncode == 0, done.stderr
    return folder / "run.h5"


def paraview_arrays(reader, xmf, time, folder):
    """What `reader` shows of the sidecar at `time`: the messages it printed, and its blocks' arrays by name."""
    out = folder / f"{reader}.npz"
    done = subprocess.run([PVPYTHON, str(DUMP), reader, str(xmf.resolve()), repr(time), str(out)], cwd=folder,
                          capture_output=True, text=True, timeout=300 * SCALE)
    assert done.returncode == 0, f"{reader}: exit {done.returncode}\n{done.stdout}\n{done.stderr}"
    messages = [line for line in (done.stdout + done.stderr).splitlines() if not line.startswith("blocks:")]
    with np.load(out) as arrays:
        return messages, {name: arrays[name] for name in arrays.files}


def block_with(arrays, array):
    """The block name of the one block holding `array` (e.g. "cell/angle": the particles)."""
    names = {name.split("/")[0] for name in arrays if name.endswith("/" + array)}
    assert len(names) == 1, f"{array}: in blocks {sorted(names)}"
    return names.pop()


def assert_xy(shown, stored):
    """ParaView's 3-component copy of an (n, 2) array: the stored values exactly, and z = 0."""
    assert shown.shape[0] == stored.shape[0]
    np.testing.assert_array_equal(shown[:, :2], stored)
    assert not np.any(shown[:, 2:])


def assert_cells(arrays, block, cells):
    """The block's cells are exactly the given vertex lists."""
    np.testing.assert_array_equal(arrays[f"{block}/connectivity"], np.concatenate(cells))
    np.testing.assert_array_equal(arrays[f"{block}/offsets"], np.cumsum([0] + [len(c) for c in cells]))


def assert_particles(arrays, f, k):
    block = block_with(arrays, "cell/angle")
    assert_xy(arrays[f"{block}/points"], f["/frames/world_vertices"][k])
    topology, cells, at = f["/particles/xdmf_topology"][()], [], 0
    while at < len(topology):
        assert topology[at] == 3  # XDMF Polygon
        cells.append(topology[at + 2:at + 2 + topology[at + 1]])
        at += 2 + topology[at + 1]
    assert_cells(arrays, block, cells)
    assert_xy(arrays[f"{block}/cell/velocity"], f["/frames/velocity"][k])
    for name in ("angle", "angular_velocity"):
        np.testing.assert_array_equal(arrays[f"{block}/cell/{name}"], f["/frames/" + name][k])


def assert_fluid(arrays, f, k):
    block = block_with(arrays, "point/pressure")
    version = f["/fluid/frame_mesh"][k]
    vertices = f["/fluid/mesh/vertex_count"][version]
    node, pressure = f["/fluid/nodes_offsets"][k], f["/fluid/pressure_offsets"][k]
    first, end = f["/fluid/mesh/triangles_offsets"][version:version + 2]
    assert_xy(arrays[f"{block}/points"], f["/fluid/nodes"][node:node + vertices])
    assert_cells(arrays, block, list(f["/fluid/mesh/triangles"][first:end, :3]))
    assert_xy(arrays[f"{block}/point/velocity"], f["/fluid/velocity"][node:node + vertices])
    np.testing.assert_array_equal(arrays[f"{block}/point/pressure"], f["/fluid/pressure"][pressure:pressure + vertices])


@pytest.mark.parametrize("reader", READERS)
def test_reader_opens_the_sidecar_without_a_message_and_shows_the_stored_values(run_file, reader, tmp_path):
    with h5py.File(run_file, "r") as f:
        frames = int(f["/frames"].attrs["count"])
        assert frames >= 3
        k = frames - 2  # neither the first nor the last frame: the views must pick the right rows
        times = f["/frames/time"][:frames]
        messages, arrays = paraview_arrays(reader, run_file.with_suffix(".xmf"), times[k], tmp_path)
        assert messages == [], f"{reader} printed:\n" + "\n".join(messages)
        np.testing.assert_array_equal(arrays["times"], times)
        assert_particles(arrays, f, k)
        if "/fluid" in f:
            assert_fluid(arrays, f, k)


def test_a_readers_message_is_caught(run_file, tmp_path):
    """The check above can fail: a HyperSlab DataItem in Geometry (the sidecar's former design) makes the legacy
    reader print "Cannot find DataItem element in geometry xml"."""
    with h5py.File(run_file, "r") as f:
        n, m = len(f["/particles/offsets"]) - 1, len(f["/particles/vertices"])
        frames, topology = f["/frames/world_vertices"].shape[0], len(f["/particles/xdmf_topology"])
    xmf = tmp_path / "hyperslab.xmf"
    xmf.write_text(f"""<?xml version="1.0" ?>
<Xdmf Version="2.0"><Domain><Grid Name="particles" GridType="Uniform">
  <Topology TopologyType="Mixed" NumberOfElements="{n}">
    <DataItem Dimensions="{topology}" NumberType="Int" Precision="8" Format="HDF">{run_file}:/particles/xdmf_topology</DataItem>
  </Topology>
  <Geometry GeometryType="XY">
    <DataItem ItemType="HyperSlab" Dimensions="{m} 2" Type="HyperSlab">
      <DataItem Dimensions="3 3" Format="XML">0 0 0  1 1 1  1 {m} 2</DataItem>
      <DataItem Dimensions="{frames} {m} 2" NumberType="Float" Precision="8" Format="HDF">{run_file}:/frames/world_vertices</DataItem>
    </DataItem>
  </Geometry>
</Grid></Domain></Xdmf>
""")
    messages, _ = paraview_arrays("XDMFReader", xmf, 0.0, tmp_path)
    assert any("Cannot find DataItem element in geometry xml" in line for line in messages), messages
