# common/: what dem, fluid and coupler share. Each sub-library is one responsibility.
add_subdirectory(geometry)   # cosim::geometry — convex polygons on Eigen (value types, pure functions)
add_subdirectory(scenario)   # cosim::scenario — YAML scenario files into validated typed structs
add_subdirectory(output)     # cosim::output   — HDF5 run files, XDMF sidecars, logging and progress
add_subdirectory(wire)       # cosim::wire     — cosim.proto and the ZeroMQ transport
