#pragma once
// The catalogue of output variables a deck's "Output Variables" list may request, under
// Peridigm's names. Each says which fields it needs (declared when requested, so nothing is
// computed or stored for a variable nobody asked for) and how to fill its values on owned points.
// A new output variable is one registration in a file of its own (KERF_REGISTER_OUTPUT).
#include "core/field_store.hpp"
#include "core/registry.hpp"
#include "discretization/decomposition.hpp"

#include <mpi.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace kerf {

struct OutputContext {
  const FieldStore* fields = nullptr;
  const Decomposition* dec = nullptr;
  const long long* ids = nullptr;  // 1-based global ids of local points
  int rank = 0;
  long long nonlinear_solver_iterations = 0;  // Newton iterations so far (implicit solvers)
  long long linear_solver_iterations = 0;     // linear (Krylov) iterations so far (implicit solvers)
  double residual_norm = 0;       // the last converged step's residual measure (implicit solvers)
  double residual_tolerance = 0;  // and the tolerance it met
};

struct OutputVariable {
  enum class Kind { Nodal, Element, Global };
  std::string name;
  Kind kind = Kind::Element;
  int components = 1;                 // 3: written NameX, NameY, NameZ; 9: NameXX ... NameZZ
  std::vector<FieldSpec> declares;    // fields to declare when requested (produced by a model)
  std::vector<std::string> requires_fields;  // fields that must exist (produced elsewhere)
  std::string doc;
  // Nodal/Element: fill components * num_owned values. Global: fill `components` values, this
  // rank's part, combined over ranks by `reduce` (3 components: written NameX, NameY, NameZ).
  std::function<void(const OutputContext&, double* out)> compute;
  enum class Reduce { Sum, Min, Max };
  Reduce reduce = Reduce::Sum;
};

// A variable that is a stored field copied out: `components` values per owned point. The field
// must exist (made by some model) unless `declared_by_output`, in which case asking for the
// variable declares it (the models that offer it compute it only then).
OutputVariable field_output(const std::string& name, OutputVariable::Kind kind, int components, const std::string& doc,
                            bool declared_by_output = false);

class OutputCatalogue {
 public:
  static OutputCatalogue& instance() {
    static OutputCatalogue c;
    return c;
  }
  bool add(OutputVariable v) {
    const std::string name = v.name;
    return table_.add(name, std::move(v));
  }
  const OutputVariable* find(const std::string& name) const { return table_.find(name); }
  std::vector<std::string> names() const { return table_.names(); }

 private:
  NameTable<OutputVariable> table_;
};

}  // namespace kerf

#define KERF_OUTPUT_CAT2(a, b) a##b
#define KERF_OUTPUT_CAT(a, b) KERF_OUTPUT_CAT2(a, b)
#define KERF_REGISTER_OUTPUT(...)                                                                   \
  namespace {                                                                                       \
  const bool KERF_OUTPUT_CAT(kerf_output_, __LINE__) = ::kerf::OutputCatalogue::instance().add(__VA_ARGS__); \
  }
