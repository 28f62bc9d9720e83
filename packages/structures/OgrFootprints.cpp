// Footprints through GDAL's vector API (OGR): every layer of the dataset,
// features in layer order, numbered across layers as they come.
#include <memory>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include "structures/detail/FootprintAssembly.hpp"

namespace nami::detail {

namespace {
struct Closer {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
struct FeatureDeleter {
  void operator()(OGRFeature* f) const { OGRFeature::DestroyFeature(f); }
};

std::vector<PlanePoint> ringOf(const OGRLinearRing* ring)
{
  std::vector<PlanePoint> points;
  if (!ring) return points;
  points.reserve(static_cast<std::size_t>(ring->getNumPoints()));
  for (int k = 0; k < ring->getNumPoints(); ++k) points.push_back({ring->getX(k), ring->getY(k)});
  return points;
}

void appendPolygon(const OGRPolygon* polygon, std::vector<std::vector<PlanePoint>>& rings)
{
  rings.push_back(ringOf(polygon->getExteriorRing()));
  for (int k = 0; k < polygon->getNumInteriorRings(); ++k) rings.push_back(ringOf(polygon->getInteriorRing(k)));
}

PropertyValue propertyOf(OGRFeature& feature, const std::string& name)
{
  PropertyValue v;
  if (name.empty()) return v;
  const int field = feature.GetFieldIndex(name.c_str());
  if (field < 0 || !feature.IsFieldSetAndNotNull(field)) return v;
  v.present = true;
  const OGRFieldType type = feature.GetFieldDefnRef(field)->GetType();
  if (type == OFTReal || type == OFTInteger || type == OFTInteger64) {
    v.numeric = true;
    v.number = feature.GetFieldAsDouble(field);
  } else {
    v.text = feature.GetFieldAsString(field);
  }
  return v;
}
}  // namespace

FootprintFile readOgrFootprints(const std::string& path, const FootprintOptions& options,
                                const std::function<bool(const Footprint&)>& keep)
{
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  std::unique_ptr<GDALDataset, Closer> dataset(
      GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  CPLPopErrorHandler();
  if (!dataset)
    throw FootprintError("GDAL cannot open '" + path + "' as vector data (" + CPLGetLastErrorMsg() +
                         "); accepted: GeoJSON, or a vector format OGR reads (Shapefile, GeoPackage, ...)");
  FootprintFile file;
  for (OGRLayer* layer : dataset->GetLayers()) {
    layer->ResetReading();
    while (std::unique_ptr<OGRFeature, FeatureDeleter> feature{layer->GetNextFeature()}) {
      const std::size_t index = file.features++;
      const std::string id = std::to_string(feature->GetFID());
      const std::string where = "'" + path + "': feature " + std::to_string(index) + " (FID " + id + ")";
      const OGRGeometry* g = feature->GetGeometryRef();
      std::vector<std::vector<PlanePoint>> rings;
      const OGRwkbGeometryType type = g ? wkbFlatten(g->getGeometryType()) : wkbNone;
      if (type == wkbPolygon) {
        appendPolygon(g->toPolygon(), rings);
      } else if (type == wkbMultiPolygon) {
        for (const OGRPolygon* part : *g->toMultiPolygon()) appendPolygon(part, rings);
      } else {
        throw FootprintError(where + ": geometry '" + (g ? g->getGeometryName() : "none") +
                             "'; accepted: Polygon or MultiPolygon");
      }
      Footprint f = assembleFootprint(index, id, std::move(rings), propertyOf(*feature, options.heightProperty),
                                      propertyOf(*feature, options.roofProperty), options, where);
      if (!keep || keep(f)) file.kept.push_back(std::move(f));
    }
  }
  return file;
}

}  // namespace nami::detail
