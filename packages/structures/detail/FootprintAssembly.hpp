#pragma once
// What the GeoJSON and OGR readers share: a footprint from its rings and the
// values of its height and roof properties, with the checks of readFootprints.
#include <optional>
#include <string>
#include <vector>

#include "structures/BuildingFootprints.hpp"

namespace nami::detail {

/// A property's value: absent, a number, or text that should hold one.
struct PropertyValue {
  bool present = false;
  bool numeric = false;
  double number = 0.0;
  std::string text;
};

/// `where` names the feature in messages ("'town.geojson': feature 3 (id 'b3')").
/// Throws FootprintError for a ring of fewer than 3 distinct points, and a
/// height or roof that is missing (without a default), not a number, or a
/// height not above zero.
Footprint assembleFootprint(std::size_t index, std::string id, std::vector<std::vector<PlanePoint>> rings,
                            const PropertyValue& height, const PropertyValue& roof, const FootprintOptions& options,
                            const std::string& where);

/// The OGR reader (OgrFootprints.cpp, with NAMI_WITH_GDAL only).
FootprintFile readOgrFootprints(const std::string& path, const FootprintOptions& options,
                                const std::function<bool(const Footprint&)>& keep);

}  // namespace nami::detail
