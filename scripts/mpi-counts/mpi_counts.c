/* Counts a process's MPI calls and the bytes it sends, through the MPI
 * profiling interface, for the per-step communication figures of
 * doc/performance.md (the cost model). Preloaded, it prints one line per
 * rank at MPI_Finalize:
 *
 *   mpicc -shared -fPIC -O2 -o /tmp/libmpicounts.so scripts/mpi-counts/mpi_counts.c
 *   mpirun -np 2 -x LD_PRELOAD=/tmp/libmpicounts.so build/drivers/nami DECK ...
 *
 * Run a deck for S1 and S2 steps; the difference divided by S2 - S1 is the
 * cost of a step without the set-up's. Point-to-point counts are messages
 * posted (Send, Isend) and bytes in them; collectives count calls and the
 * bytes this rank contributes. */
#include <mpi.h>
#include <stdio.h>

enum { ALLREDUCE, REDUCE, BCAST, BARRIER, ALLTOALL, ALLTOALLV, ALLGATHER, ALLGATHERV, GATHER, GATHERV, SEND, ISEND,
       NUM };
static const char* names[NUM] = {"allreduce", "reduce",    "bcast",   "barrier", "alltoall", "alltoallv",
                                 "allgather", "allgatherv", "gather", "gatherv", "send",     "isend"};
static long long calls[NUM];
static long long bytes[NUM];

static long long size_of(MPI_Datatype type, long long count)
{
  int size = 0;
  PMPI_Type_size(type, &size);
  return count * size;
}

static long long sum_counts(const int* counts, MPI_Comm comm)
{
  int n = 0;
  PMPI_Comm_size(comm, &n);
  long long total = 0;
  for (int r = 0; r < n; ++r) total += counts[r];
  return total;
}

#define COUNT(kind, b) (++calls[kind], bytes[kind] += (b))

int MPI_Allreduce(const void* s, void* r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
{
  COUNT(ALLREDUCE, size_of(t, n));
  return PMPI_Allreduce(s, r, n, t, op, c);
}
int MPI_Reduce(const void* s, void* r, int n, MPI_Datatype t, MPI_Op op, int root, MPI_Comm c)
{
  COUNT(REDUCE, size_of(t, n));
  return PMPI_Reduce(s, r, n, t, op, root, c);
}
int MPI_Bcast(void* b, int n, MPI_Datatype t, int root, MPI_Comm c)
{
  COUNT(BCAST, size_of(t, n));
  return PMPI_Bcast(b, n, t, root, c);
}
int MPI_Barrier(MPI_Comm c)
{
  COUNT(BARRIER, 0);
  return PMPI_Barrier(c);
}
int MPI_Alltoall(const void* s, int n, MPI_Datatype st, void* r, int rn, MPI_Datatype rt, MPI_Comm c)
{
  int size = 0;
  PMPI_Comm_size(c, &size);
  COUNT(ALLTOALL, size_of(st, (long long)n * size));
  return PMPI_Alltoall(s, n, st, r, rn, rt, c);
}
int MPI_Alltoallv(const void* s, const int* sc, const int* sd, MPI_Datatype st, void* r, const int* rc, const int* rd,
                  MPI_Datatype rt, MPI_Comm c)
{
  COUNT(ALLTOALLV, size_of(st, sum_counts(sc, c)));
  return PMPI_Alltoallv(s, sc, sd, st, r, rc, rd, rt, c);
}
int MPI_Allgather(const void* s, int n, MPI_Datatype st, void* r, int rn, MPI_Datatype rt, MPI_Comm c)
{
  COUNT(ALLGATHER, size_of(st, n));
  return PMPI_Allgather(s, n, st, r, rn, rt, c);
}
int MPI_Allgatherv(const void* s, int n, MPI_Datatype st, void* r, const int* rc, const int* rd, MPI_Datatype rt,
                   MPI_Comm c)
{
  COUNT(ALLGATHERV, size_of(st, n));
  return PMPI_Allgatherv(s, n, st, r, rc, rd, rt, c);
}
int MPI_Gather(const void* s, int n, MPI_Datatype st, void* r, int rn, MPI_Datatype rt, int root, MPI_Comm c)
{
  COUNT(GATHER, size_of(st, n));
  return PMPI_Gather(s, n, st, r, rn, rt, root, c);
}
int MPI_Gatherv(const void* s, int n, MPI_Datatype st, void* r, const int* rc, const int* rd, MPI_Datatype rt,
                int root, MPI_Comm c)
{
  COUNT(GATHERV, size_of(st, n));
  return PMPI_Gatherv(s, n, st, r, rc, rd, rt, root, c);
}
int MPI_Send(const void* b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c)
{
  COUNT(SEND, size_of(t, n));
  return PMPI_Send(b, n, t, dest, tag, c);
}
int MPI_Isend(const void* b, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c, MPI_Request* req)
{
  COUNT(ISEND, size_of(t, n));
  return PMPI_Isend(b, n, t, dest, tag, c, req);
}

int MPI_Finalize(void)
{
  int rank = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  char line[2048];
  int at = snprintf(line, sizeof line, "mpi-counts rank %d:", rank);
  for (int k = 0; k < NUM; ++k)
    if (calls[k] > 0 && at < (int)sizeof line)
      at += snprintf(line + at, sizeof line - at, " %s %lld calls %lld bytes;", names[k], calls[k], bytes[k]);
  fprintf(stderr, "%s\n", line);
  return PMPI_Finalize();
}
