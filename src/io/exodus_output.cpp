#include "io/exodus_output.hpp"

#include "core/errors.hpp"

#include <exodusII.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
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

void ExodusOutput::prepare(const PointCloud& cloud, MPI_Comm comm) {
  comm_ = comm;
  cloud_ = &cloud;
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
  num_points_ = cloud.size();
  num_nodal_ = num_element_ = num_global_ = 0;
  for (const auto* v : vars_) {
    if (v->kind == OutputVariable::Kind::Nodal) num_nodal_ += v->components;
    else if (v->kind == OutputVariable::Kind::Element) num_element_ += v->components;
    else num_global_ += v->components;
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
  block_ids_.clear();
  for (size_t b = 0; b < nb; ++b) block_ids_.push_back(block_number(cloud.block_names[b], static_cast<int>(b) + 1));
  for (int b : cloud.block) block_counts_[b]++;
  position_of_id_.clear();
  for (size_t k = 0; k < order.size(); ++k) position_of_id_[cloud.id[order[k]]] = static_cast<int>(k);
}

std::vector<std::string> ExodusOutput::names_of(int kind) const {
  std::vector<std::string> names;
  for (const auto* v : vars_) {
    if (static_cast<int>(v->kind) != kind) continue;
    if (v->components == 3)
      for (const char* s : {"X", "Y", "Z"}) names.push_back(v->name + s);
    else if (v->components == 9)  // a full tensor, row-major
      for (const char* s : {"XX", "XY", "XZ", "YX", "YY", "YZ", "ZX", "ZY", "ZZ"}) names.push_back(v->name + s);
    else names.push_back(v->name);
  }
  return names;
}

int ExodusOutput::create(const std::string& path) {
  const PointCloud& cloud = *cloud_;
  std::vector<double> xs(cloud.size()), ys(cloud.size()), zs(cloud.size());
  std::vector<int> ids(cloud.size());
  for (size_t p = 0; p < cloud.size(); ++p) {
    const int k = position_of_id_.at(cloud.id[p]);
    xs[k] = cloud.x[3 * p];
    ys[k] = cloud.x[3 * p + 1];
    zs[k] = cloud.x[3 * p + 2];
    ids[k] = static_cast<int>(cloud.id[p]);
  }
  int cpu_ws = 8, io_ws = 8;
  const int exo = ex_create(path.c_str(), EX_CLOBBER, &cpu_ws, &io_ws);
  if (exo < 0) throw RunError("cannot create output file '" + path + "'");
  const int n = static_cast<int>(cloud.size());
  int used_blocks = 0;
  for (int c : block_counts_) used_blocks += c > 0;
  check(ex_put_init(exo, "Kerf", 3, n, n, used_blocks, 0, 0), "writing the header of", path);
  check(ex_put_coord(exo, xs.data(), ys.data(), zs.data()), "writing coordinates to", path);
  const char* coord_names[3] = {"x", "y", "z"};
  check(ex_put_coord_names(exo, const_cast<char**>(coord_names)), "writing coordinate names to", path);
  int first = 0;
  for (size_t b = 0; b < block_counts_.size(); ++b) {
    if (block_counts_[b] == 0) continue;
    check(ex_put_block(exo, EX_ELEM_BLOCK, block_ids_[b], "SPHERE", block_counts_[b], 1, 0, 0, 0),
          "writing a block to", path);
    std::vector<int> conn(block_counts_[b]);
    std::iota(conn.begin(), conn.end(), first + 1);
    check(ex_put_conn(exo, EX_ELEM_BLOCK, block_ids_[b], conn.data(), nullptr, nullptr), "writing connectivity to",
          path);
    first += block_counts_[b];
  }
  check(ex_put_id_map(exo, EX_NODE_MAP, ids.data()), "writing the node map to", path);
  check(ex_put_id_map(exo, EX_ELEM_MAP, ids.data()), "writing the element map to", path);

  auto put_names = [&](ex_entity_type type, OutputVariable::Kind kind, int count) {
    if (count == 0) return;
    check(ex_put_variable_param(exo, type, count), "writing variable counts to", path);
    std::vector<std::string> names = names_of(static_cast<int>(kind));
    std::vector<char*> ptrs;
    for (auto& s : names) ptrs.push_back(&s[0]);
    check(ex_put_variable_names(exo, type, count, ptrs.data()), "writing variable names to", path);
  };
  put_names(EX_NODAL, OutputVariable::Kind::Nodal, num_nodal_);
  put_names(EX_ELEM_BLOCK, OutputVariable::Kind::Element, num_element_);
  put_names(EX_GLOBAL, OutputVariable::Kind::Global, num_global_);
  ex_update(exo);
  return exo;
}

void ExodusOutput::open(const PointCloud& cloud, MPI_Comm comm) {
  prepare(cloud, comm);
  if (rank_ == 0) exo_ = create(file_);
}

std::string ExodusOutput::continue_problem(int exo, int records) {
  if (ex_inquire_int(exo, EX_INQ_NODES) != static_cast<int64_t>(num_points_)) return "it has another mesh";
  const int64_t have = ex_inquire_int(exo, EX_INQ_TIME);
  if (have < records)
    return "it holds " + std::to_string(have) + " records and the checkpoint expects " + std::to_string(records);
  const std::pair<ex_entity_type, OutputVariable::Kind> kinds[] = {{EX_NODAL, OutputVariable::Kind::Nodal},
                                                                   {EX_ELEM_BLOCK, OutputVariable::Kind::Element},
                                                                   {EX_GLOBAL, OutputVariable::Kind::Global}};
  for (const auto& k : kinds) {
    const std::vector<std::string> want = names_of(static_cast<int>(k.second));
    int count = 0;
    ex_get_variable_param(exo, k.first, &count);
    if (count != static_cast<int>(want.size())) return "its output variables differ from this deck's";
    if (count == 0) continue;
    std::vector<std::vector<char>> buffers(count, std::vector<char>(257, '\0'));
    std::vector<char*> ptrs;
    for (auto& b : buffers) ptrs.push_back(b.data());
    if (ex_get_variable_names(exo, k.first, count, ptrs.data()) < 0) return "its variable names cannot be read";
    for (int v = 0; v < count; ++v)
      if (want[v] != ptrs[v]) return "its output variables differ from this deck's";
  }
  return "";
}

void ExodusOutput::copy_records(int from, int to, int records) {
  std::vector<double> values(num_points_);
  for (int r = 1; r <= records; ++r) {
    double t = 0;
    check(ex_get_time(from, r, &t), "reading a time from", file_);
    check(ex_put_time(to, r, &t), "writing a time to", file_);
    for (int v = 1; v <= num_nodal_; ++v) {
      check(ex_get_var(from, r, EX_NODAL, v, 1, static_cast<int64_t>(num_points_), values.data()), "reading", file_);
      check(ex_put_var(to, r, EX_NODAL, v, 1, static_cast<int64_t>(num_points_), values.data()), "writing", file_);
    }
    for (int v = 1; v <= num_element_; ++v)
      for (size_t b = 0; b < block_ids_.size(); ++b) {
        if (block_counts_[b] == 0) continue;
        check(ex_get_var(from, r, EX_ELEM_BLOCK, v, block_ids_[b], block_counts_[b], values.data()), "reading", file_);
        check(ex_put_var(to, r, EX_ELEM_BLOCK, v, block_ids_[b], block_counts_[b], values.data()), "writing", file_);
      }
    if (num_global_ > 0) {
      std::vector<double> g(num_global_);
      check(ex_get_var(from, r, EX_GLOBAL, 1, 0, num_global_, g.data()), "reading", file_);
      check(ex_put_var(to, r, EX_GLOBAL, 1, 0, num_global_, g.data()), "writing", file_);
    }
  }
}

bool ExodusOutput::open_continuing(const PointCloud& cloud, MPI_Comm comm, int records, int last_step) {
  prepare(cloud, comm);
  int continued = 0;
  if (rank_ == 0) {
    int cpu_ws = 8, io_ws = 8;
    float version = 0;
    std::string problem = "it does not exist";
    const int old = std::ifstream(file_).good() ? ex_open(file_.c_str(), EX_READ, &cpu_ws, &io_ws, &version) : -1;
    if (old >= 0) {
      problem = continue_problem(old, records);
      if (problem.empty() && ex_inquire_int(old, EX_INQ_TIME) > records) {
        // Records written after the checkpoint: keep the first `records` in a new file that
        // replaces the old one only once complete.
        const std::string tmp = file_ + ".tmp";
        const int fresh = create(tmp);
        copy_records(old, fresh, records);
        ex_close(fresh);
        ex_close(old);
        if (std::rename(tmp.c_str(), file_.c_str()) != 0) throw RunError("cannot replace '" + file_ + "'");
      } else {
        ex_close(old);
      }
    }
    if (problem.empty()) {
      exo_ = ex_open(file_.c_str(), EX_WRITE, &cpu_ws, &io_ws, &version);
      if (exo_ < 0) throw RunError("cannot reopen output file '" + file_ + "'");
      continued = 1;
    } else {
      if (old >= 0) {
        const std::string aside = file_.substr(0, file_.size() - 2) + ".before_restart.e";
        std::rename(file_.c_str(), aside.c_str());
        std::fprintf(stderr, "kerf: %s cannot be continued (%s): renamed to %s; a new file starts at the restart\n",
                     file_.c_str(), problem.c_str(), aside.c_str());
      }
      exo_ = create(file_);
    }
  }
  MPI_Bcast(&continued, 1, MPI_INT, 0, comm_);
  if (continued) {
    records_ = records;
    last_step_ = last_step;
  }
  return continued != 0;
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
      std::vector<double> mine(v->components, 0.0), all(v->components, 0.0);
      v->compute(ctx, mine.data());
      const MPI_Op op = v->reduce == OutputVariable::Reduce::Min   ? MPI_MIN
                        : v->reduce == OutputVariable::Reduce::Max ? MPI_MAX
                                                                   : MPI_SUM;
      MPI_Reduce(mine.data(), all.data(), v->components, MPI_DOUBLE, op, 0, comm_);
      globals.insert(globals.end(), all.begin(), all.end());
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
