#!/usr/bin/python3
"""Checks an XDMF sidecar against its HDF5 file: the XML is well formed, every HDF DataItem names a dataset that
exists with exactly the declared dimensions and holds no fill value, every view (a virtual dataset of the views
file) maps a block inside a dataset of the run file, every HyperSlab stays inside its dataset and yields the declared
size, topologies index existing points, attributes have one value per cell or node, and each Temporal collection
has the expected number of time steps with increasing times.

usage: check_xdmf.py RUN.xmf FRAMES        (exit status 0 when all holds; otherwise the first problem on stderr)
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def dims(text):
    return [int(x) for x in text.split()]


class Checker:
    def __init__(self, xmf):
        self.folder = os.path.dirname(os.path.abspath(xmf))
        self.files = {}

    def h5(self, name):
        if name not in self.files:
            self.files[name] = h5py.File(os.path.join(self.folder, name), "r")
        return self.files[name]

    def values(self, item):
        """The array a DataItem stands for (reading it from the HDF5 file), checking declared shapes."""
        if item.get("ItemType") == "HyperSlab":
            selection, source = list(item)
            sel = np.array(dims(selection.text)).reshape(dims(selection.get("Dimensions")))
            data = self.values(source)
            start, stride, count = sel
            assert len(start) == data.ndim, f"hyperslab rank {len(start)} != {data.ndim}"
            for s, st, c, n in zip(start, stride, count, data.shape):
                assert s >= 0 and st >= 1 and c >= 1 and s + (c - 1) * st < n, f"hyperslab {sel.tolist()} outside {data.shape}"
            index = tuple(slice(s, s + (c - 1) * st + 1, st) for s, st, c in zip(start, stride, count))
            out = data[index]
            declared = dims(item.get("Dimensions"))
            assert math.prod(declared) == out.size, f"hyperslab yields {out.shape}, declared {declared}"
            return out.reshape(declared)
        assert item.get("Format") == "HDF", f"unexpected DataItem format {item.get('Format')}"
        file_name, path = item.text.strip().split(":", 1)
        f = self.h5(file_name)
        assert path in f, f"{file_name}: no dataset {path}"
        if f[path].is_virtual:
            self.check_view(file_name, f[path])
        data = f[path][()]
        assert np.isfinite(data).all() if data.dtype.kind == "f" else (data >= 0).all(), f"{path}: fill values"
        declared = dims(item.get("Dimensions"))
        assert list(data.shape) == declared, f"{path}: shape {data.shape}, declared {declared}"
        kind = item.get("NumberType", "Float")
        assert (kind == "Int") == np.issubdtype(data.dtype, np.integer), f"{path}: NumberType {kind} vs {data.dtype}"
        return data

    def check_view(self, file_name, view):
        """A views-file dataset maps one block of a dataset of the run file next to it, inside that dataset."""
        (mapping,) = view.virtual_sources()
        assert mapping.file_name != file_name and "/" not in mapping.file_name, f"{view.name}: source {mapping.file_name}"
        source = self.h5(mapping.file_name)
        assert mapping.dset_name in source, f"{view.name}: {mapping.file_name} has no dataset {mapping.dset_name}"
        first, last = mapping.src_space.get_select_bounds()
        shape = source[mapping.dset_name].shape
        assert len(first) == len(shape) and all(0 <= a <= b < n for a, b, n in zip(first, last, shape)), \
            f"{view.name}: block {first}..{last} outside {mapping.dset_name} {shape}"

    def grid(self, grid):
        topology, geometry = grid.find("Topology"), grid.find("Geometry")
        assert geometry.get("GeometryType") == "XY"
        points = self.values(geometry.find("DataItem")).reshape(-1, 2)
        assert np.isfinite(points).all(), "non-finite coordinates"
        cells = int(topology.get("NumberOfElements"))
        connectivity = self.values(topology.find("DataItem")).reshape(-1)
        kind = topology.get("TopologyType")
        if kind == "Mixed":
            i, found = 0, 0
            while i < len(connectivity):
                assert connectivity[i] == 3, f"cell {found}: type {connectivity[i]}, expected 3 (Polygon)"
                n = connectivity[i + 1]
                assert n >= 3, f"polygon {found} with {n} vertices"
                indices = connectivity[i + 2 : i + 2 + n]
                assert len(indices) == n and (indices >= 0).all() and (indices < len(points)).all(), f"polygon {found}"
                i, found = i + 2 + n, found + 1
            assert found == cells, f"{found} polygons, NumberOfElements {cells}"
        elif kind in ("Triangle", "Triangle_6"):
            per = 3 if kind == "Triangle" else 6
            assert len(connectivity) == per * cells, f"{len(connectivity)} indices for {cells} {kind}"
            assert (connectivity >= 0).all() and (connectivity < len(points)).all(), "triangle index out of range"
        else:
            raise AssertionError(f"unexpected topology {kind}")
        for attribute in grid.findall("Attribute"):
            data = self.values(attribute.find("DataItem"))
            expected = cells if attribute.get("Center") == "Cell" else len(points)
            assert data.shape[0] == expected, f"attribute {attribute.get('Name')}: {data.shape[0]} values, {expected} expected"
            if attribute.get("AttributeType") == "Vector":
                assert data.ndim == 2 and data.shape[1] == 2


def main():
    xmf, frames = sys.argv[1], int(sys.argv[2])
    root = ET.parse(xmf).getroot()  # raises on XML that is not well formed
    assert root.tag == "Xdmf" and root.get("Version") == "2.0"
    checker = Checker(xmf)
    collections = root.find("Domain").findall("Grid")
    assert collections, "no grids"
    for collection in collections:
        assert collection.get("GridType") == "Collection" and collection.get("CollectionType") == "Temporal"
        steps = collection.findall("Grid")
        assert len(steps) == frames, f"{collection.get('Name')}: {len(steps)} time steps, {frames} expected"
        times = [float(step.find("Time").get("Value")) for step in steps]
        assert all(a < b for a, b in zip(times, times[1:])), f"times not increasing: {times}"
        for step in steps:
            checker.grid(step)
    print(f"{xmf}: well formed; {len(collections)} temporal collection(s) of {frames} frames; all references valid")


if __name__ == "__main__":
    try:
        main()
    except (AssertionError, ET.ParseError, KeyError, OSError) as error:
        print(f"{sys.argv[1]}: {type(error).__name__}: {error}", file=sys.stderr)
        sys.exit(1)
