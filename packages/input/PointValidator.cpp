#include "input/PointValidator.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterEntry.hpp>
#include <Teuchos_ParameterListExceptions.hpp>
#include <Teuchos_StrUtils.hpp>
#include <ostream>
#include <stdexcept>

namespace nami {

PointValidator::PointValidator(int size, bool list) : size_(size), list_(list)
{
  if (size < 1) throw std::invalid_argument("PointValidator: size must be positive, got " + std::to_string(size));
}

bool PointValidator::acceptsLength(std::size_t length) const
{
  const auto size = static_cast<std::size_t>(size_);
  return list_ ? length % size == 0 : length == size;
}

std::string PointValidator::lengthText() const
{
  if (!list_) return "exactly " + std::to_string(size_) + " numbers, written {x,y,...}";
  return "a multiple of " + std::to_string(size_) + " numbers (" + std::to_string(size_) +
         " per point), written {x1,y1,x2,y2,...}";
}

const std::string PointValidator::getXMLTypeName() const
{
  return "PointValidator";
}

void PointValidator::printDoc(const std::string& docString, std::ostream& out) const
{
  Teuchos::StrUtils::printLines(out, "# ", docString);
  out << "#   " << lengthText() << "\n";
}

Teuchos::ParameterEntryValidator::ValidStringsList PointValidator::validStringValues() const
{
  return Teuchos::null;
}

void PointValidator::validate(const Teuchos::ParameterEntry& entry, const std::string& paramName,
                              const std::string& sublistName) const
{
  const Teuchos::any& value = entry.getAny(false);
  if (value.type() != typeid(Teuchos::Array<double>))
    throw Teuchos::Exceptions::InvalidParameterType("parameter '" + paramName + "' in sublist '" + sublistName +
                                                    "' must be Array(double), not " + value.typeName());
  const auto length = Teuchos::any_cast<Teuchos::Array<double>>(value).size();
  if (!acceptsLength(length))
    throw Teuchos::Exceptions::InvalidParameterValue("parameter '" + paramName + "' in sublist '" + sublistName +
                                                     "' must have " + lengthText() + ", not " + std::to_string(length));
}

}  // namespace nami
