#pragma once
// The picture of an inundation run a user looks at first: the maximum-depth
// map as a PNG over the land the water reached, in blues that darken with
// depth; the sea (wet from the start) in one flat grey-blue, ground that
// stayed dry in sand, buildings in grey outlined in black, and a colour bar
// with the depth scale of the inundated land.
// Each rank samples its own rows onto the picture's grid (at most 1200
// cells on the long side: larger maps are sampled, cell centre by cell
// centre), and rank 0 draws and writes it; nothing larger than the picture
// is gathered.
#include <string>
#include <vector>

#include <mpi.h>

#include "io/MapRasterWriter.hpp"

namespace nami {

/// Collective. `maxDepth`, `initialDepth` and `building` (1 where a building
/// stands) hold this rank's rows of `grid`; cells at or below `wetDepth` are
/// dry, cells wet at the start are sea.
void writeDepthPicture(const std::string& path, const MapRaster& grid, const std::vector<double>& maxDepth,
                       const std::vector<double>& initialDepth, const std::vector<char>& building, double wetDepth,
                       MPI_Comm comm);

}  // namespace nami
