#pragma once
// What a checkpoint depends on, so that a restart from another deck's
// checkpoint is refused instead of silently running a mixture: the
// dimension, the particle spacing, the kernel and its smoothing length, and
// a hash of the validated Scene sublist (FNV-1a of its canonical text, one
// line "Nami/Scene/<path> = <value>" per parameter in name order). The
// canonical text is stored too, to name the parameters that differ.
#include <map>
#include <string>

#include <Teuchos_ParameterList.hpp>

#include "core/Kernel.hpp"

namespace nami {

using Provenance = std::map<std::string, std::string>;

/// The provenance of a run of the validated `input` with this kernel.
template <int Dim>
Provenance restartProvenance(const Teuchos::ParameterList& input, const Kernel<Dim>& kernel);

/// The canonical text of a parameter list, each line prefixed by `path`.
std::string canonicalText(const Teuchos::ParameterList& list, const std::string& path);

/// Throws InputError, naming the checkpoint file, each entry that differs and
/// both values (for the scene: the parameters whose lines differ), when the
/// checkpoint's provenance is not the deck's.
void requireSameProvenance(const Provenance& checkpoint, const Provenance& deck, const std::string& file);

}  // namespace nami
