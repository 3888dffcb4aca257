fclass_add_module(io
  SOURCES
    scan_reader.cpp
    scan_stride.cpp
    manifest_reader.cpp
    pcd_reader.cpp
    ply_reader.cpp
    xyz_reader.cpp
    pcd_writer.cpp
    lzf.cpp
  PUBLIC_DEPS fclass::core Eigen3::Eigen)
# No PCL here: linking libpcl_io loads VTK and its kin, about 40 ms of start-up for every
# fclass command. The PCD format (header, binary layouts, LZF) is small enough to own.
