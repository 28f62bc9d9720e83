#pragma once
// The schemes a run can name in Scheme/Name, each registered with its
// factory, its parameters and what the stability guard and the memory
// estimate need to know of it. EISPH and ISPH register themselves as any
// other package does, from a static SchemeRegistration in their library;
// a library outside the tree does the same and is loaded by naming it in
// Run/Scheme Libraries (loadSchemeLibrary). Neither the driver nor
// Simulation knows a scheme by name.
//
//   static const SchemeRegistration mine(SchemeEntry{"MyScheme", "...", declare, make2, make3, traits});
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "schemes/Scheme.hpp"

namespace nami {

/// What the stability guard and the memory estimate know of a scheme.
struct SchemeTraits {
  /// The largest advective CFL number its stability map found stable; the
  /// guard warns above it (verification case stability_cfl).
  double stableCflNumber = 0.2;
  /// The largest stable density relaxation alpha for a smoothing length and
  /// fluid depth, which the guard enforces (Stability/Guard = Limit); empty: none.
  std::function<double(double smoothingLength, double depth)> densityRelaxationLimit;
  /// An alpha above which its map found instability; the guard warns. Infinity: none.
  double stableDensityRelaxation = std::numeric_limits<double>::infinity();
  /// For the memory estimate: bytes per particle the scheme holds beyond the
  /// fields and the neighbour list, from its Scheme sublist and the number of
  /// lattice neighbours within the support. Empty: a few vectors' worth.
  std::function<double(const Teuchos::ParameterList& schemeList, double latticeNeighbours)> bytesPerParticle;
  /// It steps with ProjectionStep, which holds the pair geometry when
  /// Neighbors/Pair Geometry stores it: the memory estimate counts that too.
  bool storesPairGeometry = false;
};

template <int Dim>
using SchemeFactory = std::function<std::unique_ptr<Scheme<Dim>>(const SchemeSetup<Dim>&)>;

struct SchemeEntry {
  std::string name;         ///< the value of Scheme/Name
  std::string description;  ///< one sentence for Scheme/Name's documentation
  /// Declares the scheme's parameters in the Scheme sublist (ParameterSpec.hpp);
  /// a parameter another scheme declared already is left as it is.
  std::function<void(Teuchos::ParameterList& schemeList)> declareParameters;
  SchemeFactory<2> make2;
  SchemeFactory<3> make3;
  SchemeTraits traits;
  std::string origin;  ///< "built in" or the library that registered it (set on registration)
};

class SchemeRegistry {
 public:
  /// Throws std::invalid_argument for a name already registered (naming
  /// both origins), an empty name, "None", or a missing factory.
  void add(SchemeEntry entry);
  bool contains(const std::string& name) const { return entries_.count(name) > 0; }
  /// Throws InputError naming 'Nami/Scheme/Name' and the registered names.
  const SchemeEntry& find(const std::string& name) const;
  /// Registered names, sorted.
  std::vector<std::string> names() const;

  template <int Dim>
  std::unique_ptr<Scheme<Dim>> make(const std::string& name, const SchemeSetup<Dim>& setup) const
  {
    const SchemeEntry& entry = find(name);
    if constexpr (Dim == 2)
      return entry.make2(setup);
    else
      return entry.make3(setup);
  }

 private:
  std::map<std::string, SchemeEntry> entries_;
};

/// The process's registry: the built-in schemes and those of loaded libraries.
SchemeRegistry& schemeRegistry();

/// Adds a scheme to schemeRegistry() during static initialisation. Nothing
/// can be thrown there, so an error (a duplicate name) is kept and thrown by
/// checkSchemeRegistrations().
class SchemeRegistration {
 public:
  explicit SchemeRegistration(SchemeEntry entry);
};

/// Throws InputError listing the registrations that failed so far.
void checkSchemeRegistrations();

/// Loads a shared library whose static SchemeRegistrations add schemes
/// (once; loading it again is a no-op). Throws InputError naming `parameter`
/// and the library when it cannot be loaded or a registration fails.
void loadSchemeLibrary(const std::string& path, const std::string& parameter);

}  // namespace nami
