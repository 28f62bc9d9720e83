#include "boundaries/InflowSeries.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "boundaries/TableFile.hpp"

namespace nami {

namespace {
std::vector<double> longWaveVelocity(const std::vector<double>& eta, double depth, double gravity)
{
  std::vector<double> u(eta.size());
  for (std::size_t i = 0; i < eta.size(); ++i) {
    const double h = depth + eta[i];
    if (!(h > 0.0))
      throw std::invalid_argument("sample " + std::to_string(i + 1) + ": the depth d + eta = " + std::to_string(h) +
                                  " m is not positive");
    u[i] = eta[i] * std::sqrt(gravity / h);
  }
  return u;
}
}  // namespace

InflowSeries::InflowSeries(const std::vector<double>& times, const std::vector<double>& elevations,
                           const std::vector<double>& velocities, double depth, double gravity)
    : eta_(times, elevations),
      u_(times, velocities.empty() ? longWaveVelocity(elevations, depth, gravity) : velocities),
      velocityGiven_(!velocities.empty())
{
  if (!velocities.empty())
    for (std::size_t i = 0; i < elevations.size(); ++i)
      if (!(depth + elevations[i] > 0.0))
        throw std::invalid_argument("sample " + std::to_string(i + 1) + ": the depth d + eta is not positive");
}

InflowSeries InflowSeries::fromFile(const std::string& path, double depth, double gravity)
{
  auto columns = readTableColumns(path, 2, 3, "t eta, or t eta u");
  try {
    return InflowSeries(columns[0], columns[1], columns.size() == 3 ? columns[2] : std::vector<double>{}, depth,
                        gravity);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("'" + path + "': " + e.what());
  }
}

std::pair<double, double> InflowSeries::elevationRange() const
{
  const auto& v = eta_.values();
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return {*lo, *hi};
}

}  // namespace nami
