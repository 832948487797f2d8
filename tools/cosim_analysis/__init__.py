"""Analysis of cosim-granular run files (HDF5, layout in docs/output.md): the measurements of the paper's
Sections 6-7 (centre of mass, shock front, lowest-layer acceleration, final potential energy) and plots.

Run through tools/analyze with Debian's /usr/bin/python3 (python3-h5py, python3-matplotlib)."""
