"""`dem sidecar` / `tools/analyze sidecar` and `tools/analyze movie` on a short dry run of the default scenario.

Known in advance: the sidecar is a pure function of the committed run file, so the one regenerated from the run file
is byte for byte the one the run wrote; a movie has one frame per stored frame (or per `every`-th); and the coloured
pixels of a frame are the particles' area, so their share of the box is the packing's solid fraction at that frame
(polygon areas by the shoelace formula over the box area) to the rasterisation of the edges: at most half a pixel
diagonal times the total perimeter."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
ANALYZE = REPO / "tools" / "analyze"
OUTPUT_PROBLEM, BAD_INPUT = 3, 2


def analyze(bin_dir, *args, cwd=None):
    return subprocess.run([sys.executable, str(ANALYZE), *map(str, args)], capture_output=True, text=True, timeout=600,
                          cwd=cwd, env={"COSIM_BIN": str(bin_dir), "PATH": "/usr/bin:/bin"})


@pytest.fixture(scope="module")
def dry_run(tmp_path_factory):
    import os
    bin_dir = Path(os.environ.get("COSIM_BIN", REPO / "build" / "bin"))
    folder = tmp_path_factory.mktemp("dry")
    done = subprocess.run([str(bin_dir / "dem"), "run", str(REPO / "scenarios" / "default.yaml"), "--out", "run.h5",
                           "--set", "time.end=0.05", "--set", "output.interval=0.005", "--set", "output.window=[1, 2]",
                           "--log-level", "warn"],
                          cwd=folder, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return folder / "run.h5"


def test_regenerated_sidecar_is_the_one_the_run_wrote(bin_dir, dry_run, tmp_path):
    written = dry_run.with_suffix(".xmf").read_bytes()
    copy = tmp_path / "copy.h5"
    copy.write_bytes(dry_run.read_bytes())
    done = analyze(bin_dir, "sidecar", copy)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == str(copy.with_suffix(".xmf"))
    assert copy.with_suffix(".xmf").read_bytes() == written.replace(b"run.h5", b"copy.h5").replace(b"run.xmf.h5",
                                                                                                  b"copy.xmf.h5")
    assert copy.with_suffix(".xmf.h5").exists()


def test_an_existing_sidecar_is_replaced_only_with_force_and_only_an_xdmf_file(bin_dir, dry_run, tmp_path):
    run = tmp_path / "r.h5"
    run.write_bytes(dry_run.read_bytes())
    sidecar = run.with_suffix(".xmf")
    sidecar.write_text("<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\"></Xdmf>\n")
    refused = subprocess.run([str(bin_dir / "dem"), "sidecar", str(run)], capture_output=True, text=True)
    assert refused.returncode == OUTPUT_PROBLEM and "use --force" in refused.stderr, refused.stderr
    assert sidecar.read_text().endswith("</Xdmf>\n")
    replaced = subprocess.run([str(bin_dir / "dem"), "sidecar", str(run), "--force"], capture_output=True, text=True)
    assert replaced.returncode == 0, replaced.stderr
    assert "<Grid" in sidecar.read_text()
    sidecar.write_text("my notes")
    kept = subprocess.run([str(bin_dir / "dem"), "sidecar", str(run), "--force"], capture_output=True, text=True)
    assert kept.returncode == OUTPUT_PROBLEM and "not an XDMF file" in kept.stderr, kept.stderr
    assert sidecar.read_text() == "my notes"


@pytest.mark.parametrize("content", [None, b"not a run file"])
def test_a_missing_or_foreign_run_file_is_bad_input_and_writes_nothing(bin_dir, tmp_path, content):
    run = tmp_path / "x.h5"
    if content is not None:
        run.write_bytes(content)
    done = subprocess.run([str(bin_dir / "dem"), "sidecar", str(run)], capture_output=True, text=True)
    assert done.returncode == BAD_INPUT and str(run) in done.stderr, done.stderr
    assert not run.with_suffix(".xmf").exists()


def test_movie_has_one_frame_per_stored_frame_and_every_kth(bin_dir, dry_run, tmp_path):
    from PIL import Image
    import cosim
    frames = len(cosim.open_run(dry_run).frame_time)
    assert frames == 11  # t = 0, 0.005, ..., 0.05
    for every, expected in [(1, frames), (3, 4)]:
        out = tmp_path / f"m{every}.gif"
        done = analyze(bin_dir, "movie", dry_run, "--out", out, "--every", every)
        assert done.returncode == 0, done.stderr
        with Image.open(out) as gif:
            assert gif.n_frames == expected
    again = analyze(bin_dir, "movie", dry_run, "--out", tmp_path / "m1.gif")
    assert again.returncode == 1 and "exists" in again.stderr
    unknown = analyze(bin_dir, "movie", dry_run, "--out", tmp_path / "m.avi")
    assert unknown.returncode == 1 and "unknown movie format" in unknown.stderr
    assert not (tmp_path / "m.avi").exists()


def shoelace_area(p: np.ndarray) -> float:
    x, y = p[:, 0], p[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def test_the_coloured_pixels_of_a_frame_are_the_particles_area(dry_run):
    import cosim
    from cosim.movie import box_of, frame_image
    run = cosim.open_run(dry_run)
    width, height = box_of(run)
    columns = 600
    rows = int(round(columns * height / width))
    polygons = [run.world_polygon(0, i) for i in range(run.particle_count)]
    solid_fraction = sum(shoelace_area(p) for p in polygons) / (width * height)
    perimeter = sum(float(np.linalg.norm(p - np.roll(p, -1, axis=0), axis=1).sum()) for p in polygons)
    pixel = width / columns
    bound = 0.5 * np.hypot(pixel, height / rows) * perimeter / (width * height)
    image = frame_image(run, 0, (columns, rows))
    assert image.shape == (rows, columns, 3)
    coloured = np.any(image < 250, axis=2).mean()
    assert abs(coloured - solid_fraction) <= bound, (coloured, solid_fraction, bound)
    assert bound < 0.1 * solid_fraction  # the check is sharp: the edges are a small part of the area
