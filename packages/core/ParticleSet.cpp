#include "core/ParticleSet.hpp"
#include "core/TpetraCompat.hpp"

#include <stdexcept>

#include <Teuchos_Comm.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "core/FreedMemory.hpp"

namespace nami {

template <int Dim>
struct ParticleSet<Dim>::Field {
  Teuchos::RCP<MultiVector> local;  // on the overlap map: owned rows, then ghosts
  Teuchos::RCP<MultiVector> owned;  // view of the owned rows of `local`
  int components = 0;
};

namespace {
template <class Map, class Comm>
Teuchos::RCP<const Map> mapOf(const std::vector<GlobalId>& ids, const Teuchos::RCP<const Comm>& comm)
{
  const auto unknownSize = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  return Teuchos::rcp(new Map(unknownSize, Teuchos::ArrayView<const GlobalId>(ids.data(), ids.size()), 0, comm));
}
}  // namespace

template <int Dim>
ParticleSet<Dim>::ParticleSet(Teuchos::RCP<const Comm> comm, const std::vector<GlobalId>& ownedIds)
    : comm_(std::move(comm))
{
  ownedMap_ = mapOf<Map>(ownedIds, comm_);
  overlapMap_ = ownedMap_;
  adoptIds();
  addField(fields::position, Dim);
  addField(fields::kind, 1);
}

template <int Dim>
ParticleSet<Dim>::~ParticleSet() = default;

template <int Dim>
GlobalId ParticleSet<Dim>::numGlobal() const
{
  return static_cast<GlobalId>(ownedMap_->getGlobalNumElements());
}

template <int Dim>
void ParticleSet<Dim>::adoptIds()
{
  ids_ = tpetra::localElementList(*overlapMap_).getRawPtr();
  numOwned_ = static_cast<int>(tpetra::localNumElements(*ownedMap_));
  numLocal_ = static_cast<int>(tpetra::localNumElements(*overlapMap_));
}

template <int Dim>
void ParticleSet<Dim>::addField(const std::string& name, int components)
{
  if (components < 1) throw std::invalid_argument("field \"" + name + "\": needs at least one component");
  auto it = fields_.find(name);
  if (it != fields_.end()) {
    if (it->second->components != components)
      throw std::logic_error("field \"" + name + "\" exists with " + std::to_string(it->second->components) +
                             " components, asked for " + std::to_string(components));
    return;
  }
  auto f = std::make_unique<Field>();
  f->components = components;
  f->local = Teuchos::rcp(new MultiVector(overlapMap_, components, true));
  f->owned = f->local->offsetViewNonConst(ownedMap_, 0);
  fields_.emplace(name, std::move(f));
}

template <int Dim>
bool ParticleSet<Dim>::hasField(const std::string& name) const
{
  return fields_.count(name) > 0;
}

template <int Dim>
std::vector<std::string> ParticleSet<Dim>::fieldNames() const
{
  std::vector<std::string> names;
  for (const auto& [name, f] : fields_) names.push_back(name);
  return names;
}

template <int Dim>
std::size_t ParticleSet<Dim>::bytes() const
{
  std::size_t total = (numOwned_ + numLocal_) * sizeof(GlobalId);
  for (const auto& [name, f] : fields_) total += f->local->getStride() * f->components * sizeof(double);
  return total;
}

template <int Dim>
typename ParticleSet<Dim>::Field& ParticleSet<Dim>::find(const std::string& name) const
{
  auto it = fields_.find(name);
  if (it == fields_.end()) throw std::logic_error("particle field \"" + name + "\" was never added");
  return *it->second;
}

template <int Dim>
FieldView ParticleSet<Dim>::field(const std::string& name)
{
  Field& f = find(name);
  auto view = f.local->getLocalViewHost(Tpetra::Access::ReadWrite);
  return FieldView{view.data(), f.local->getStride(), f.components};
}

template <int Dim>
ConstFieldView ParticleSet<Dim>::field(const std::string& name) const
{
  Field& f = find(name);
  auto view = f.local->getLocalViewHost(Tpetra::Access::ReadOnly);
  return ConstFieldView{view.data(), f.local->getStride(), f.components};
}

template <int Dim>
typename ParticleSet<Dim>::MultiVector& ParticleSet<Dim>::owned(const std::string& name)
{
  return *find(name).owned;
}

template <int Dim>
void ParticleSet<Dim>::updateGhosts(const std::vector<std::string>& names)
{
  if (halo_.is_null()) return;
  for (const auto& name : names) {
    Field& f = find(name);
    f.local->doImport(*f.owned, *halo_, Tpetra::INSERT);
  }
}

template <int Dim>
void ParticleSet<Dim>::redistribute(const Redistribution& plan)
{
  const int me = comm_->getRank();
  halo_ = Teuchos::null;  // the old ghosts' plan, not needed for the move
  auto newOwned = mapOf<Map>(plan.owned, comm_);
  auto newOverlap = [&] {
    std::vector<GlobalId> overlapIds;
    overlapIds.reserve(plan.owned.size() + plan.ghosts.size());
    overlapIds.insert(overlapIds.end(), plan.owned.begin(), plan.owned.end());
    overlapIds.insert(overlapIds.end(), plan.ghosts.begin(), plan.ghosts.end());
    return mapOf<Map>(overlapIds, comm_);
  }();

  // Entries this rank does not own now arrive from their current owner, in
  // target order: exactly the "remote" IDs of Tpetra's Import, so no
  // directory look-up is needed.
  Teuchos::Array<int> sources;
  for (std::size_t i = 0; i < plan.owned.size(); ++i)
    if (plan.ownedSource[i] != me) sources.push_back(plan.ownedSource[i]);
  for (std::size_t i = 0; i < plan.ghosts.size(); ++i)
    if (plan.ghostSource[i] != me) sources.push_back(plan.ghostSource[i]);
  const Import migration(ownedMap_, newOverlap, sources);

  for (auto& [name, f] : fields_) {
    auto moved = Teuchos::rcp(new MultiVector(newOverlap, f->components, false));
    adviseHugePages(moved->getLocalViewHost(Tpetra::Access::ReadWrite).data(),
                    moved->getStride() * static_cast<std::size_t>(f->components) * sizeof(double));
    moved->doImport(*f->owned, migration, Tpetra::INSERT);
    f->local = moved;
    f->owned = moved->offsetViewNonConst(newOwned, 0);
  }

  Teuchos::Array<int> owners(plan.ghostOwner.begin(), plan.ghostOwner.end());
  halo_ = Teuchos::rcp(new Import(newOwned, newOverlap, owners));
  ownedMap_ = newOwned;
  overlapMap_ = newOverlap;
  adoptIds();
}

template <int Dim>
int ParticleSet<Dim>::append(const std::vector<GlobalId>& newIds)
{
  const int first = numOwned_;
  std::vector<GlobalId> ids(ids_, ids_ + numOwned_);
  ids.insert(ids.end(), newIds.begin(), newIds.end());
  auto newOwned = mapOf<Map>(ids, comm_);
  for (auto& [name, f] : fields_) {
    auto grown = Teuchos::rcp(new MultiVector(newOwned, f->components, true));
    {
      auto from = f->owned->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto to = grown->getLocalViewHost(Tpetra::Access::ReadWrite);
      for (int c = 0; c < f->components; ++c)
        for (int i = 0; i < first; ++i) to(i, c) = from(i, c);
    }
    f->local = grown;
    f->owned = grown->offsetViewNonConst(newOwned, 0);
  }
  halo_ = Teuchos::null;
  ownedMap_ = newOwned;
  overlapMap_ = newOwned;
  adoptIds();
  return first;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(ParticleSet)

}  // namespace nami
