#pragma once
// Parallel HDF5 files given up mid-write. When a snapshot or checkpoint
// write fails (a full disk), HDF5 1.10 can close the file neither then nor
// later: closing it fails, and its own clean-up, which MPI_Finalize runs,
// then crashes on the half-closed file (with Open MPI's ompio and romio
// alike). The writer leaves such a file open and counts it here; a process
// that has one must end with MPI_Abort instead of MPI_Finalize.

namespace nami {

int abandonedHdf5Files();

}  // namespace nami
