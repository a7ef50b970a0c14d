#include "io/exodus_output.hpp"

#include "core/errors.hpp"

#include <exodusII.h>

#include <algorithm>
#include <numeric>

namespace kerf {

namespace {

int block_number(const std::string& name, int fallback) {
  if (name.rfind("block_", 0) == 0) {
    try {
      return std::stoi(name.substr(6));
    } catch (...) {
    }
  }
  return fallback;
}

void check(int status, const std::string& what, const std::string& file) {
  if (status < 0) throw RunError("Exodus error " + std::to_string(status) + " while " + what + " '" + file + "'");
}

}  // namespace

ExodusOutput::ExodusOutput(std::string file, int frequency, std::vector<const OutputVariable*> variables,
                           int first_record, int last_record)
    : file_(std::move(file)), frequency_(frequency), first_record_(first_record), last_record_(last_record),
      vars_(std::move(variables)) {}

ExodusOutput::~ExodusOutput() { close(); }

void ExodusOutput::open(const PointCloud& cloud, MPI_Comm comm) {
  comm_ = comm;
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
  num_points_ = cloud.size();
  for (const auto* v : vars_) {
    if (v->kind == OutputVariable::Kind::Nodal) num_nodal_ += v->components;
    else if (v->kind == OutputVariable::Kind::Element) num_element_ += v->components;
    else ++num_global_;
  }
  if (rank_ != 0) return;

  // File order: by block, then by id (element blocks are contiguous in Exodus).
  std::vector<size_t> order(cloud.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return cloud.block[a] != cloud.block[b] ? cloud.block[a] < cloud.block[b] : cloud.id[a] < cloud.id[b];
  });
  const size_t nb = cloud.block_names.size();
  block_counts_.assign(nb, 0);
  for (size_t b = 0; b < nb; ++b) block_ids_.push_back(block_number(cloud.block_names[b], static_cast<int>(b) + 1));
  for (int b : cloud.block) block_counts_[b]++;
  std::vector<double> xs(cloud.size()), ys(cloud.size()), zs(cloud.size());
  std::vector<int> ids(cloud.size());
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t p = order[k];
    xs[k] = cloud.x[3 * p];
    ys[k] = cloud.x[3 * p + 1];
    zs[k] = cloud.x[3 * p + 2];
    ids[k] = static_cast<int>(cloud.id[p]);
    position_of_id_[cloud.id[p]] = static_cast<int>(k);
  }

  int cpu_ws = 8, io_ws = 8;
  exo_ = ex_create(file_.c_str(), EX_CLOBBER, &cpu_ws, &io_ws);
  if (exo_ < 0) throw RunError("cannot create output file '" + file_ + "'");
  const int n = static_cast<int>(cloud.size());
  int used_blocks = 0;
  for (int c : block_counts_) used_blocks += c > 0;
  check(ex_put_init(exo_, "Kerf", 3, n, n, used_blocks, 0, 0), "writing the header of", file_);
  check(ex_put_coord(exo_, xs.data(), ys.data(), zs.data()), "writing coordinates to", file_);
  const char* coord_names[3] = {"x", "y", "z"};
  check(ex_put_coord_names(exo_, const_cast<char**>(coord_names)), "writing coordinate names to", file_);
  int first = 0;
  for (size_t b = 0; b < nb; ++b) {
    if (block_counts_[b] == 0) continue;
    check(ex_put_block(exo_, EX_ELEM_BLOCK, block_ids_[b], "SPHERE", block_counts_[b], 1, 0, 0, 0),
          "writing a block to", file_);
    std::vector<int> conn(block_counts_[b]);
    std::iota(conn.begin(), conn.end(), first + 1);
    check(ex_put_conn(exo_, EX_ELEM_BLOCK, block_ids_[b], conn.data(), nullptr, nullptr), "writing connectivity to",
          file_);
    first += block_counts_[b];
  }
  check(ex_put_id_map(exo_, EX_NODE_MAP, ids.data()), "writing the node map to", file_);
  check(ex_put_id_map(exo_, EX_ELEM_MAP, ids.data()), "writing the element map to", file_);

  auto put_names = [&](ex_entity_type type, OutputVariable::Kind kind, int count) {
    if (count == 0) return;
    check(ex_put_variable_param(exo_, type, count), "writing variable counts to", file_);
    std::vector<std::string> names;
    for (const auto* v : vars_) {
      if (v->kind != kind) continue;
      if (v->components == 3)
        for (const char* s : {"X", "Y", "Z"}) names.push_back(v->name + s);
      else names.push_back(v->name);
    }
    std::vector<char*> ptrs;
    for (auto& s : names) ptrs.push_back(&s[0]);
    check(ex_put_variable_names(exo_, type, count, ptrs.data()), "writing variable names to", file_);
  };
  put_names(EX_NODAL, OutputVariable::Kind::Nodal, num_nodal_);
  put_names(EX_ELEM_BLOCK, OutputVariable::Kind::Element, num_element_);
  put_names(EX_GLOBAL, OutputVariable::Kind::Global, num_global_);
  ex_update(exo_);
}

void ExodusOutput::write(int step, double time, const OutputContext& ctx, bool force) {
  if (step == last_step_) return;
  if (!force && !due(step)) return;
  last_step_ = step;
  const int owned = ctx.dec->num_owned;

  // Gather the ids once per record (cheap next to the values).
  std::vector<int> counts(size_), displs(size_);
  MPI_Gather(&owned, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
  std::vector<long long> ids(owned), all_ids;
  std::copy(ctx.ids, ctx.ids + owned, ids.begin());
  if (rank_ == 0) {
    std::partial_sum(counts.begin(), counts.end() - 1, displs.begin() + 1);
    all_ids.resize(num_points_);
  }
  MPI_Gatherv(ids.data(), owned, MPI_LONG_LONG, all_ids.data(), counts.data(), displs.data(), MPI_LONG_LONG, 0, comm_);

  // Where each gathered value goes in the file: the same for every record while the partition
  // stays, so the id lookups are done once.
  if (rank_ == 0 && gathered_ids_ != all_ids) {
    gathered_ids_ = all_ids;
    gathered_position_.resize(num_points_);
    for (size_t k = 0; k < num_points_; ++k) gathered_position_[k] = position_of_id_.at(all_ids[k]);
  }
  const std::vector<int>& file_position = gathered_position_;
  if (rank_ == 0) {
    ++records_;
    check(ex_put_time(exo_, records_, &time), "writing a time to", file_);
  }
  std::vector<double> local, gathered(rank_ == 0 ? num_points_ : 0), in_file(rank_ == 0 ? num_points_ : 0);
  std::vector<double> globals;
  int nodal_index = 0, element_index = 0;
  for (const auto* v : vars_) {
    if (v->kind == OutputVariable::Kind::Global) {
      double mine = 0, sum = 0;
      v->compute(ctx, &mine);
      MPI_Reduce(&mine, &sum, 1, MPI_DOUBLE, MPI_SUM, 0, comm_);
      globals.push_back(sum);
      continue;
    }
    local.assign(static_cast<size_t>(owned) * v->components, 0.0);
    v->compute(ctx, local.data());
    std::vector<double> component(owned);
    for (int c = 0; c < v->components; ++c) {
      for (int i = 0; i < owned; ++i) component[i] = local[static_cast<size_t>(i) * v->components + c];
      MPI_Gatherv(component.data(), owned, MPI_DOUBLE, gathered.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
                  comm_);
      if (rank_ != 0) continue;
      for (size_t k = 0; k < num_points_; ++k) in_file[file_position[k]] = gathered[k];
      if (v->kind == OutputVariable::Kind::Nodal) {
        check(ex_put_var(exo_, records_, EX_NODAL, ++nodal_index, 1, static_cast<int64_t>(num_points_), in_file.data()),
              "writing " + v->name + " to", file_);
      } else {
        ++element_index;
        size_t first = 0;
        for (size_t b = 0; b < block_ids_.size(); ++b) {
          if (block_counts_[b] == 0) continue;
          check(ex_put_var(exo_, records_, EX_ELEM_BLOCK, element_index, block_ids_[b], block_counts_[b],
                           in_file.data() + first),
                "writing " + v->name + " to", file_);
          first += block_counts_[b];
        }
      }
    }
  }
  if (rank_ == 0) {
    if (!globals.empty())
      check(ex_put_var(exo_, records_, EX_GLOBAL, 1, 0, static_cast<int64_t>(globals.size()), globals.data()),
            "writing global variables to", file_);
    ex_update(exo_);  // flush: the record is on disk before the run goes on
  }
}

void ExodusOutput::close() {
  if (exo_ >= 0) {
    ex_close(exo_);
    exo_ = -1;
  }
}

}  // namespace kerf
