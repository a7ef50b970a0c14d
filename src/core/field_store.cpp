#include "core/field_store.hpp"

#include <algorithm>
#include <stdexcept>

namespace kerf {

void FieldStore::declare(const FieldSpec& s) {
  auto it = fields_.find(s.name);
  if (it == fields_.end()) {
    if (num_points_ != 0) throw std::logic_error("field '" + s.name + "' declared after allocation");
    fields_[s.name].spec = s;
    return;
  }
  FieldSpec& have = it->second.spec;
  if (have.components != s.components)
    throw std::logic_error("field '" + s.name + "' declared with " + std::to_string(s.components) +
                           " and " + std::to_string(have.components) + " components");
  have.halo = have.halo || s.halo;
  have.sum_ghosts = have.sum_ghosts || s.sum_ghosts;
  have.history = have.history || s.history;
  if (s.two_state && !have.two_state) {
    if (num_points_ != 0) throw std::logic_error("field '" + s.name + "' made two-state after allocation");
    have.two_state = true;
  }
}

std::vector<std::string> FieldStore::history_names() const {
  std::vector<std::string> n;
  for (const auto& kv : fields_)
    if (kv.second.spec.history) n.push_back(kv.first);
  return n;
}

const FieldSpec& FieldStore::spec(const std::string& name) const { return field(name).spec; }

std::vector<std::string> FieldStore::names() const {
  std::vector<std::string> n;
  for (const auto& kv : fields_) n.push_back(kv.first);
  return n;
}

void FieldStore::allocate(size_t num_points) {
  num_points_ = num_points;
  for (auto& kv : fields_) {
    Field& f = kv.second;
    f.now.assign(num_points * f.spec.components, 0.0);
    if (f.spec.two_state) f.old.assign(num_points * f.spec.components, 0.0);
  }
}

FieldStore::Field& FieldStore::field(const std::string& name) {
  auto it = fields_.find(name);
  if (it == fields_.end()) throw std::logic_error("field '" + name + "' used but never declared");
  return it->second;
}
const FieldStore::Field& FieldStore::field(const std::string& name) const {
  auto it = fields_.find(name);
  if (it == fields_.end()) throw std::logic_error("field '" + name + "' used but never declared");
  return it->second;
}

double* FieldStore::get(const std::string& name) { return field(name).now.data(); }
const double* FieldStore::get(const std::string& name) const { return field(name).now.data(); }
double* FieldStore::get_old(const std::string& name) {
  Field& f = field(name);
  if (!f.spec.two_state) throw std::logic_error("field '" + name + "' is not two-state");
  return f.old.data();
}

void FieldStore::advance_state() {
  for (auto& kv : fields_)
    if (kv.second.spec.two_state) std::copy(kv.second.now.begin(), kv.second.now.end(), kv.second.old.begin());
}

void FieldStore::revert_state() {
  for (auto& kv : fields_)
    if (kv.second.spec.two_state) std::copy(kv.second.old.begin(), kv.second.old.end(), kv.second.now.begin());
}

void FieldStore::declare_bond_field(const std::string& name) {
  if (num_bonds_ != 0 && !bond_fields_.count(name))
    throw std::logic_error("bond field '" + name + "' declared after allocation");
  bond_fields_[name];
}
std::vector<std::string> FieldStore::bond_field_names() const {
  std::vector<std::string> n;
  for (const auto& kv : bond_fields_) n.push_back(kv.first);
  return n;
}
void FieldStore::allocate_bonds(size_t num_bonds) {
  num_bonds_ = num_bonds;
  for (auto& kv : bond_fields_) kv.second.assign(num_bonds, 0.0f);
}
float* FieldStore::bond(const std::string& name) {
  auto it = bond_fields_.find(name);
  if (it == bond_fields_.end()) throw std::logic_error("bond field '" + name + "' used but never declared");
  return it->second.data();
}
const float* FieldStore::bond(const std::string& name) const {
  auto it = bond_fields_.find(name);
  if (it == bond_fields_.end()) throw std::logic_error("bond field '" + name + "' used but never declared");
  return it->second.data();
}

size_t FieldStore::bytes() const {
  size_t b = 0;
  for (const auto& kv : fields_) b += (kv.second.now.capacity() + kv.second.old.capacity()) * sizeof(double);
  for (const auto& kv : bond_fields_) b += kv.second.capacity() * sizeof(float);
  return b;
}

}  // namespace kerf
