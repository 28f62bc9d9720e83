#include "neighbors/DomainParameters.hpp"

#include "input/ParameterSpec.hpp"

namespace nami {

void declareDomainParameters(Teuchos::ParameterList& valid, int dim)
{
  auto& domain = addSublist(valid, "Domain", "The box that holds every particle; one that leaves it is removed "
                                             "and counted in the run log");
  addPoint(domain, "Lower Corner", Teuchos::Array<double>(dim, -0.1), dim, "Lower corner of the box (m)");
  addPoint(domain, "Upper Corner", Teuchos::Array<double>(dim, 1.1), dim, "Upper corner of the box (m)");
  auto& neighbors = addSublist(valid, "Neighbors", "Neighbour search");
  addNumber(neighbors, "Skin", 0.1, 0.0, 2.0,
            "Extra search distance, as a fraction of the kernel support: lists are rebuilt only when a particle "
            "moved more than half of it (0 rebuilds every step)");
}

template <int Dim>
DomainSettings<Dim> domainSettingsFromParameters(const Teuchos::ParameterList& root, double support)
{
  const auto& domain = root.sublist("Domain");
  const auto lower = domain.get<Teuchos::Array<double>>("Lower Corner");
  const auto upper = domain.get<Teuchos::Array<double>>("Upper Corner");
  DomainSettings<Dim> s;
  for (int a = 0; a < Dim; ++a) {
    s.lower[a] = lower[a];
    s.upper[a] = upper[a];
  }
  s.support = support;
  s.skin = root.sublist("Neighbors").get<double>("Skin") * support;
  s.method = partitionMethodFromName(root.sublist("Partition").get<std::string>("Method"));
  s.imbalanceThreshold = root.sublist("Partition").get<double>("Imbalance Threshold");
  return s;
}

template DomainSettings<2> domainSettingsFromParameters<2>(const Teuchos::ParameterList&, double);
template DomainSettings<3> domainSettingsFromParameters<3>(const Teuchos::ParameterList&, double);

}  // namespace nami
