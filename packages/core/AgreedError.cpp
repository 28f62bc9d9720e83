#include "core/AgreedError.hpp"

#include <vector>

#include <Teuchos_CommHelpers.hpp>

namespace nami {

std::string agreedError(const Teuchos::Comm<int>& comm, const std::string& localError)
{
  const int size = comm.getSize();
  const int mine = localError.empty() ? size : comm.getRank();
  int first = size;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, mine, Teuchos::outArg(first));
  if (first == size) return "";
  int length = static_cast<int>(localError.size());
  Teuchos::broadcast(comm, first, Teuchos::outArg(length));
  std::vector<char> text(localError.begin(), localError.end());
  text.resize(length);
  if (length > 0) Teuchos::broadcast(comm, first, length, text.data());
  return std::string(text.begin(), text.end());
}

}  // namespace nami
