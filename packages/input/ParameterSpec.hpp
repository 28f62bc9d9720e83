#pragma once
// Helpers with which a component declares the parameters it accepts in a
// "valid" Teuchos::ParameterList. Each parameter gets a doc string, a default
// and a validator, so that validateInput (InputValidation.hpp) can check a
// whole run's input against it and writeDocumentedDefaults (DefaultsWriter.hpp)
// can document it. A default that its own validator rejects is a programming
// error and throws std::invalid_argument at declaration.
#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>
#include <string>
#include <vector>

namespace nami {

/// A string restricted to `accepted`, e.g. a kernel name.
void addEnum(Teuchos::ParameterList& list, const std::string& name, const std::string& defaultValue,
             const std::vector<std::string>& accepted, const std::string& doc);

/// A double in [min, max]; an open end is -/+infinity (or the lowest/largest double).
void addNumber(Teuchos::ParameterList& list, const std::string& name, double defaultValue, double min, double max,
               const std::string& doc);

/// An int in [min, max]; an open end is std::numeric_limits<int>::min()/max().
void addInteger(Teuchos::ParameterList& list, const std::string& name, int defaultValue, int min, int max,
                const std::string& doc);

void addBool(Teuchos::ParameterList& list, const std::string& name, bool defaultValue, const std::string& doc);

void addString(Teuchos::ParameterList& list, const std::string& name, const std::string& defaultValue,
               const std::string& doc);

/// An Array(double) of exactly `size` finite entries, e.g. a corner of the domain.
void addPoint(Teuchos::ParameterList& list, const std::string& name, const Teuchos::Array<double>& defaultValue,
              int size, const std::string& doc);

/// An Array(double) of any number of points of `size` finite entries each,
/// flattened: {x1,y1,x2,y2} for two points in 2D; empty is accepted.
void addPointList(Teuchos::ParameterList& list, const std::string& name, const Teuchos::Array<double>& defaultValue,
                  int size, const std::string& doc);

/// A sublist whose parameters are declared in the returned list.
Teuchos::ParameterList& addSublist(Teuchos::ParameterList& list, const std::string& name, const std::string& doc);

/// Lets `sublist` take any content, passed on unvalidated to a component that
/// checks it itself (e.g. a "Linear Solver" sublist handed to Belos). Its
/// entries, if any, are the defaults used when the input omits the sublist.
void markFreeForm(Teuchos::ParameterList& sublist);

/// Whether `validSublist` was marked with markFreeForm (or Teuchos'
/// disableRecursiveValidation, which markFreeForm calls).
bool isFreeForm(const Teuchos::ParameterList& validSublist);

}  // namespace nami
