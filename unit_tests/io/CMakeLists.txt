nami_add_unit_test(io_snapshot SOURCES SnapshotWriterTest.cpp DEPENDS Nami::io RANKS 1 2 3)
nami_add_unit_test(io_checkpoint SOURCES CheckpointTest.cpp DEPENDS Nami::io RANKS 1 2 3)
# The index's file logic, on one process (SnapshotWriter's tests run it at 1-3 ranks).
nami_add_unit_test(io_xdmf_index SOURCES XdmfIndexTest.cpp DEPENDS Nami::io RANKS 1)

# ParaView opens the series that io_snapshot_np1 wrote: a check by the reader
# that matters, run only where ParaView's Python (pvpython, or pvbatch as
# Debian ships it) is installed.
find_program(NAMI_PVPYTHON NAMES pvpython pvbatch DOC "ParaView's Python interpreter, for the XDMF check")
if(NAMI_PVPYTHON)
  add_test(NAME io_paraview_opens_xdmf
    COMMAND ${NAMI_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview_opens_xdmf.py
            ${CMAKE_CURRENT_BINARY_DIR}/np1/snapshots2d/out/snap.xmf 100 2
            ${CMAKE_CURRENT_BINARY_DIR}/np1/snapshots3d/out/snap.xmf 125 2)
  set_tests_properties(io_snapshot_np1 PROPERTIES FIXTURES_SETUP io_xdmf_series)
  set_tests_properties(io_paraview_opens_xdmf PROPERTIES
    FIXTURES_REQUIRED io_xdmf_series LABELS paraview TIMEOUT 300)
endif()
