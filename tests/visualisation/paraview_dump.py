"""Run with ParaView's pvpython: opens an XDMF sidecar with one of ParaView's XDMF readers at one time and saves
every block it yields (points, cell connectivity, point and cell arrays) to an .npz file, for
test_paraview.py to compare with the run file read by h5py.

usage: pvpython paraview_dump.py READER RUN.xmf TIME OUT.npz     (READER: XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT)

The names in OUT.npz are "<block>/points", "<block>/connectivity", "<block>/offsets", "<block>/point/<array>",
"<block>/cell/<array>"; <block> is the grid's name (particles, fluid) or, where the reader names none, block<index>. The reader's own messages go to the
terminal: test_paraview.py asserts there are none."""
import sys

import numpy as np
from paraview import servermanager, simple
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet

reader_name, xmf, time, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
reader_class = getattr(simple, reader_name)
reader = reader_class(FileNames=[xmf]) if reader_name == "XDMFReader" else reader_class(FileName=[xmf])
reader.UpdatePipelineInformation()
reader.UpdatePipeline(time)
data = servermanager.Fetch(reader)

blocks = []
if data.IsA("vtkCompositeDataSet"):
    iterator = data.NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        blocks.append((iterator.GetCurrentMetaData().Get(vtkCompositeDataSet.NAME()), iterator.GetCurrentDataObject()))
        iterator.GoToNextItem()
else:
    blocks.append((None, data))

arrays = {"times": np.array(reader.TimestepValues, dtype=float)}
for index, (name, block) in enumerate(blocks):
    grid = dsa.WrapDataObject(block)
    name = name or f"block{index}"  # the Xdmf3 readers name no block
    arrays[f"{name}/points"] = np.array(grid.Points)
    cells = block.GetCells()
    arrays[f"{name}/connectivity"] = dsa.vtkDataArrayToVTKArray(cells.GetConnectivityArray()).astype(np.int64)
    arrays[f"{name}/offsets"] = dsa.vtkDataArrayToVTKArray(cells.GetOffsetsArray()).astype(np.int64)
    for kind, fields in (("point", grid.PointData), ("cell", grid.CellData)):
        for key in fields.keys():
            arrays[f"{name}/{kind}/{key}"] = np.array(fields[key])
np.savez(out, **arrays)
print("blocks:", [name for name, _ in blocks])
