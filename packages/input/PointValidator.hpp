#pragma once
// Validator of an Array(double) parameter of fixed length: a point or a
// vector of the domain, written {x,y,z} in the input. Teuchos has no validator
// for an array's length, and a wrong length must be caught before the value
// is copied into a fixed-size vector.
#include <Teuchos_ParameterEntryValidator.hpp>

namespace nami {

class PointValidator : public Teuchos::ParameterEntryValidator {
 public:
  explicit PointValidator(int size);

  /// Number of entries the array must have.
  int size() const { return size_; }

  const std::string getXMLTypeName() const override;
  void printDoc(const std::string& docString, std::ostream& out) const override;
  ValidStringsList validStringValues() const override;
  void validate(const Teuchos::ParameterEntry& entry, const std::string& paramName,
                const std::string& sublistName) const override;

 private:
  int size_;
};

}  // namespace nami
