# fluid/: the pore-space meshing sub-library (fluid/mesh) and the P2-P1 Navier-Stokes solver.
add_subdirectory(mesh)
