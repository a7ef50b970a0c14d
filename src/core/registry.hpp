#pragma once
// The plugin registry: a model registers its deck name, its parameter spec and its factory with one
// line in its own .cpp file (KERF_REGISTER), so the core never names a model.
//
// The registry is a function-local static (built on first use, so registration order between
// translation units does not matter). Plugins are compiled into an OBJECT library, so their
// registration objects are always linked (a static archive could drop them).
#include "core/param_spec.hpp"

#include <Teuchos_ParameterList.hpp>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kerf {

// Entries by name, sorted; the one lookup shared by the plugin registries and the output catalogue.
template <class Entry>
class NameTable {
 public:
  bool add(const std::string& name, Entry e) {
    entries_[name] = std::move(e);
    return true;
  }
  const Entry* find(const std::string& name) const {
    auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& kv : entries_) n.push_back(kv.first);
    return n;
  }

 private:
  std::map<std::string, Entry> entries_;
};

template <class Base>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>(const Teuchos::ParameterList& params, const std::string& path)>;
  struct Entry {
    std::function<ComponentSpec()> spec;
    Factory make;
  };

  static Registry& instance() {
    static Registry r;
    return r;
  }
  bool add(const std::string& deck_name, Entry e) { return table_.add(deck_name, std::move(e)); }
  const Entry* find(const std::string& deck_name) const { return table_.find(deck_name); }
  std::vector<std::string> names() const { return table_.names(); }

 private:
  NameTable<Entry> table_;
};

}  // namespace kerf

#define KERF_REGISTRY_CAT2(a, b) a##b
#define KERF_REGISTRY_CAT(a, b) KERF_REGISTRY_CAT2(a, b)
// KERF_REGISTER(Base, "Deck Name", Class): Class must have `static ComponentSpec spec()` and a
// constructor `Class(const Teuchos::ParameterList& checked_params, const std::string& deck_path)`.
#define KERF_REGISTER(Base, deck_name, Class)                                                        \
  namespace {                                                                                        \
  const bool KERF_REGISTRY_CAT(kerf_registered_, __LINE__) = ::kerf::Registry<Base>::instance().add( \
      deck_name, {&Class::spec, [](const Teuchos::ParameterList& p, const std::string& path) {       \
                    return std::unique_ptr<Base>(new Class(p, path));                                \
                  }});                                                                               \
  }
