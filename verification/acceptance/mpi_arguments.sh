# Sourced by the acceptance scripts whose arguments end in
#   MPIEXEC [MPI FLAGS...] [-- NAMI OPTIONS...]
# split_mpi_arguments ARGS...: the MPI flags (up to --) into mpi_flags, the
# nami options (after it) into options.
split_mpi_arguments() {
  mpi_flags=() options=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do mpi_flags+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  options=("$@")
}
