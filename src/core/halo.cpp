#include "core/halo.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <map>

namespace kerf {

using Map = Tpetra::Map<int, long long>;
using MV = Tpetra::MultiVector<double, int, long long>;
using Importer = Tpetra::Import<int, long long>;

struct Halo::Impl {
  Teuchos::RCP<const Map> owned, overlap;
  Teuchos::RCP<const Importer> importer;
  int num_owned = 0, num_local = 0;
  // Staging vectors by component count, made once and reused every step.
  std::map<int, std::pair<Teuchos::RCP<MV>, Teuchos::RCP<MV>>> staging;

  std::pair<Teuchos::RCP<MV>, Teuchos::RCP<MV>>& vectors(int components) {
    auto it = staging.find(components);
    if (it == staging.end())
      it = staging.emplace(components, std::make_pair(Teuchos::rcp(new MV(owned, components)),
                                                      Teuchos::rcp(new MV(overlap, components))))
               .first;
    return it->second;
  }
};

Halo::Halo(MPI_Comm comm, const std::vector<long long>& local_gids, int num_owned) : impl_(new Impl) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  active_ = size > 1;
  if (!active_) return;
  auto tcomm = Teuchos::rcp(new Teuchos::MpiComm<int>(comm));
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  impl_->num_owned = num_owned;
  impl_->num_local = static_cast<int>(local_gids.size());
  impl_->owned = Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const long long>(local_gids.data(), num_owned), 0, tcomm));
  impl_->overlap = Teuchos::rcp(
      new Map(invalid, Teuchos::ArrayView<const long long>(local_gids.data(), local_gids.size()), 0, tcomm));
  impl_->importer = Teuchos::rcp(new Importer(impl_->owned, impl_->overlap));
}

Halo::~Halo() = default;

void Halo::import(double* data, int components) {
  if (!active_) return;
  auto& v = impl_->vectors(components);
  {
    auto own = v.first->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (int i = 0; i < impl_->num_owned; ++i)
      for (int c = 0; c < components; ++c) own(i, c) = data[components * i + c];
  }
  v.second->doImport(*v.first, *impl_->importer, Tpetra::INSERT);
  auto all = v.second->getLocalViewHost(Tpetra::Access::ReadOnly);
  for (int i = impl_->num_owned; i < impl_->num_local; ++i)
    for (int c = 0; c < components; ++c) data[components * i + c] = all(i, c);
}

void Halo::sum_into_owners(double* data, int components) {
  if (!active_) return;
  auto& v = impl_->vectors(components);
  {
    auto all = v.second->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (int i = 0; i < impl_->num_owned; ++i)
      for (int c = 0; c < components; ++c) all(i, c) = 0.0;
    for (int i = impl_->num_owned; i < impl_->num_local; ++i)
      for (int c = 0; c < components; ++c) all(i, c) = data[components * i + c];
  }
  v.first->putScalar(0.0);
  v.first->doExport(*v.second, *impl_->importer, Tpetra::ADD);
  auto own = v.first->getLocalViewHost(Tpetra::Access::ReadOnly);
  for (int i = 0; i < impl_->num_owned; ++i)
    for (int c = 0; c < components; ++c) data[components * i + c] += own(i, c);
  for (int i = impl_->num_owned; i < impl_->num_local; ++i)
    for (int c = 0; c < components; ++c) data[components * i + c] = 0.0;
}

}  // namespace kerf
