#pragma once
// The picture of an inundation run a user looks at first: the maximum-depth
// map as a PNG, dry ground in sand, water in blues that darken with depth,
// buildings in grey outlined in black, a colour bar with the depth scale.
// Each rank samples its own rows onto the picture's grid (at most 1200
// cells on the long side: larger maps are sampled, cell centre by cell
// centre), and rank 0 draws and writes it; nothing larger than the picture
// is gathered.
#include <string>
#include <vector>

#include <mpi.h>

#include "io/MapRasterWriter.hpp"

namespace nami {

/// Collective. `maxDepth` and `building` (1 where a building stands) hold
/// this rank's rows of `grid`; cells at or below `wetDepth` are dry.
void writeDepthPicture(const std::string& path, const MapRaster& grid, const std::vector<double>& maxDepth,
                       const std::vector<char>& building, double wetDepth, MPI_Comm comm);

}  // namespace nami
