#include "solvers/checkpoint.hpp"

#include "core/errors.hpp"

#include <netcdf.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <sstream>
#include <tuple>

namespace kerf {

std::uint64_t fnv1a(const void* data, size_t bytes, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t k = 0; k < bytes; ++k) {
    h ^= p[k];
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

namespace {

std::uint64_t parse_hex(const std::string& s) { return std::stoull(s, nullptr, 16); }

void fingerprint_into(const Teuchos::ParameterList& list, const std::vector<std::string>& skip, std::ostream& os) {
  std::vector<std::string> names;
  for (auto it = list.begin(); it != list.end(); ++it)
    if (std::find(skip.begin(), skip.end(), list.name(it)) == skip.end()) names.push_back(list.name(it));
  std::sort(names.begin(), names.end());
  for (const auto& n : names) {
    if (list.isSublist(n)) {
      os << n << "{";
      fingerprint_into(list.sublist(n), {}, os);
      os << "}";
    } else {
      os << n << "=" << list.getEntry(n).getAny(false) << ";";
    }
  }
}

// netCDF calls: any failure while writing is a run error naming the file.
void nc_write(int status, const std::string& what, const std::string& file) {
  if (status != NC_NOERR)
    throw RunError("netCDF error while " + what + " checkpoint '" + file + "': " + nc_strerror(status));
}
// Any failure while reading means the file is not a usable checkpoint.
void nc_read(int status, const std::string& what, const std::string& file) {
  if (status != NC_NOERR) throw CorruptCheckpoint(file + ": cannot read " + what + " (" + nc_strerror(status) + ")");
}

void put_text(int nc, const char* name, const std::string& v, const std::string& file) {
  nc_write(nc_put_att_text(nc, NC_GLOBAL, name, v.size(), v.c_str()), "writing", file);
}
std::string get_text(int nc, int var, const char* name, const std::string& file) {
  size_t len = 0;
  nc_read(nc_inq_attlen(nc, var, name, &len), std::string("attribute ") + name, file);
  std::string v(len, '\0');
  if (len) nc_read(nc_get_att_text(nc, var, name, &v[0]), std::string("attribute ") + name, file);
  return v;
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  std::string l;
  while (std::getline(is, l))
    if (!l.empty()) out.push_back(l);
  return out;
}

// Closes a netCDF id on every path out of a scope.
struct NcFile {
  int id = -1;
  ~NcFile() {
    if (id >= 0) nc_close(id);
  }
};

// Gathers `per_point` values of each owned point into cloud order on rank 0.
template <class T>
void gather_points(const Scene& s, const std::vector<long long>& all_index, const std::vector<int>& counts,
                   const std::vector<T>& mine, int per_point, MPI_Datatype type, std::vector<T>& out) {
  std::vector<int> c(counts.size()), d(counts.size(), 0);
  for (size_t r = 0; r < counts.size(); ++r) c[r] = counts[r] * per_point;
  std::partial_sum(c.begin(), c.end() - 1, d.begin() + 1);
  std::vector<T> gathered(s.rank == 0 ? all_index.size() * per_point : 0);
  MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), type, gathered.data(), c.data(), d.data(), type, 0, s.comm);
  if (s.rank != 0) return;
  out.assign(s.cloud.size() * per_point, T());
  for (size_t k = 0; k < all_index.size(); ++k)
    std::copy(gathered.begin() + k * per_point, gathered.begin() + (k + 1) * per_point,
              out.begin() + all_index[k] * per_point);
}

void fsync_path(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

constexpr const char* kChecksum = "fnv1a64";

}  // namespace

std::uint64_t fingerprint(const Teuchos::ParameterList& list, const std::vector<std::string>& skip) {
  std::ostringstream os;
  os.precision(17);
  fingerprint_into(list, skip, os);
  const std::string s = os.str();
  return fnv1a(s.data(), s.size());
}

std::uint64_t mesh_fingerprint(const PointCloud& cloud) {
  std::uint64_t h = fnv1a(cloud.id.data(), cloud.id.size() * sizeof(long long));
  h = fnv1a(cloud.x.data(), cloud.x.size() * sizeof(double), h);
  h = fnv1a(cloud.volume.data(), cloud.volume.size() * sizeof(double), h);
  return fnv1a(cloud.block.data(), cloud.block.size() * sizeof(int), h);
}

void write_checkpoint(const std::string& file, const Scene& s, const RunPosition& pos, const RunIdentity& identity,
                      const std::vector<OutputMark>& outputs) {
  const FieldStore& f = s.fields;
  const int owned = s.dec.num_owned;
  const long long npoints = static_cast<long long>(s.cloud.size());
  if (npoints > 2147483647LL) throw RunError("checkpoints hold at most 2^31 points");

  // Who owns what, in cloud order.
  std::vector<int> counts(s.num_ranks), displs(s.num_ranks, 0);
  MPI_Gather(&owned, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, s.comm);
  std::partial_sum(counts.begin(), counts.end() - 1, displs.begin() + 1);
  std::vector<long long> mine_index(s.dec.cloud_index.begin(), s.dec.cloud_index.begin() + owned), all_index;
  if (s.rank == 0) all_index.resize(npoints);
  MPI_Gatherv(mine_index.data(), owned, MPI_LONG_LONG, all_index.data(), counts.data(), displs.data(), MPI_LONG_LONG, 0,
              s.comm);

  // Bonds: per point its count, then each bond's neighbor as a cloud index.
  std::vector<int> my_count(owned), my_neighbor(s.dec.bonds.num_bonds());
  for (int i = 0; i < owned; ++i) {
    my_count[i] = s.dec.bonds.offsets[i + 1] - s.dec.bonds.offsets[i];
    for (int b = s.dec.bonds.offsets[i]; b < s.dec.bonds.offsets[i + 1]; ++b)
      my_neighbor[b] = static_cast<int>(s.dec.cloud_index[s.dec.bonds.neighbors[b]]);
  }
  std::vector<int> bond_count;
  gather_points(s, all_index, counts, my_count, 1, MPI_INT, bond_count);
  // Bond arrays travel per rank in the rank's own order; rank 0 reorders them by cloud index.
  const int my_bonds = static_cast<int>(s.dec.bonds.num_bonds());
  std::vector<int> bonds_of_rank(s.num_ranks), bond_displs(s.num_ranks, 0);
  MPI_Gather(&my_bonds, 1, MPI_INT, bonds_of_rank.data(), 1, MPI_INT, 0, s.comm);
  std::partial_sum(bonds_of_rank.begin(), bonds_of_rank.end() - 1, bond_displs.begin() + 1);
  std::vector<long long> file_offset;  // rank 0: cloud index -> first bond in the file
  std::vector<long long> bond_target;  // rank 0: gathered bond -> position in the file
  long long total_bonds = 0;
  if (s.rank == 0) {
    file_offset.assign(npoints + 1, 0);
    for (long long c = 0; c < npoints; ++c) file_offset[c + 1] = file_offset[c] + bond_count[c];
    total_bonds = file_offset[npoints];
    bond_target.resize(total_bonds);
    long long k = 0;
    for (long long p = 0; p < npoints; ++p) {  // gathered points in rank order
      const long long c = all_index[p];
      for (int b = 0; b < bond_count[c]; ++b) bond_target[k++] = file_offset[c] + b;
    }
  }
  auto gather_bonds = [&](const auto* mine, MPI_Datatype type, auto& out) {
    using T = typename std::decay_t<decltype(out)>::value_type;
    std::vector<T> gathered(s.rank == 0 ? total_bonds : 0);
    MPI_Gatherv(mine, my_bonds, type, gathered.data(), bonds_of_rank.data(), bond_displs.data(), type, 0, s.comm);
    if (s.rank != 0) return;
    out.assign(total_bonds, T());
    for (long long k = 0; k < total_bonds; ++k) out[bond_target[k]] = gathered[k];
  };

  // Contact pairs' histories (contact/contact.hpp): every rank's records, on rank 0 in (model,
  // point, partner) order, so the file does not depend on the rank count.
  const int pair_width = s.contact ? s.contact->pair_state_width() : 0;
  std::vector<int> pair_model, pair_points;  // rank 0: per record; its point and partner (2 each)
  std::vector<double> pair_state;            // rank 0: pair_width per record
  long long total_pairs = 0;
  if (pair_width > 0) {
    std::vector<int> model;
    std::vector<long long> points;
    std::vector<double> state;
    s.contact->pair_states(model, points, state);
    const int n = static_cast<int>(model.size());
    std::vector<int> n_of_rank(s.num_ranks);
    MPI_Gather(&n, 1, MPI_INT, n_of_rank.data(), 1, MPI_INT, 0, s.comm);
    auto gather_records = [&](const auto& mine, int per, MPI_Datatype type) {
      std::vector<std::decay_t<decltype(mine[0])>> all;
      std::vector<int> c(s.num_ranks), d(s.num_ranks, 0);
      for (int r = 0; r < s.num_ranks; ++r) c[r] = n_of_rank[r] * per;
      std::partial_sum(c.begin(), c.end() - 1, d.begin() + 1);
      if (s.rank == 0) all.resize(static_cast<size_t>(d.back() + c.back()));
      MPI_Gatherv(mine.data(), n * per, type, all.data(), c.data(), d.data(), type, 0, s.comm);
      return all;
    };
    const std::vector<int> all_model = gather_records(model, 1, MPI_INT);
    const std::vector<long long> all_points = gather_records(points, 2, MPI_LONG_LONG);
    const std::vector<double> all_state = gather_records(state, pair_width, MPI_DOUBLE);
    if (s.rank == 0) {
      std::vector<size_t> order(all_model.size());
      std::iota(order.begin(), order.end(), size_t{0});
      std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return std::make_tuple(all_model[a], all_points[2 * a], all_points[2 * a + 1]) <
               std::make_tuple(all_model[b], all_points[2 * b], all_points[2 * b + 1]);
      });
      for (const size_t r : order) {
        pair_model.push_back(all_model[r]);
        pair_points.push_back(static_cast<int>(all_points[2 * r]));
        pair_points.push_back(static_cast<int>(all_points[2 * r + 1]));
        pair_state.insert(pair_state.end(), all_state.begin() + pair_width * r, all_state.begin() + pair_width * (r + 1));
      }
      total_pairs = static_cast<long long>(order.size());
    }
  }

  const std::vector<std::string> names = f.names();
  const std::vector<std::string> bond_names = f.bond_field_names();
  const std::string tmp = file + ".tmp";
  NcFile nc;
  int dim_points = -1, dim_bonds = -1;
  std::map<int, int> dim_components;
  struct PointVar {
    std::string field;
    bool old;
    int var;
  };
  std::vector<PointVar> point_vars;
  std::vector<int> bond_vars;
  int var_count = -1, var_neighbor = -1, var_pair_model = -1, var_pair_points = -1, var_pair_state = -1;
  // Each variable's checksum is known only once its data is gathered: a placeholder of the same
  // length is defined up front and overwritten, so the header never grows and no data moves.
  auto reserve_checksum = [&](int var) {
    const std::string zero(16, '0');
    nc_write(nc_put_att_text(nc.id, var, kChecksum, zero.size(), zero.c_str()), "defining", tmp);
  };
  if (s.rank == 0) {
    nc_write(nc_create(tmp.c_str(), NC_CLOBBER | NC_64BIT_DATA, &nc.id), "creating", tmp);
    nc_write(nc_def_dim(nc.id, "points", static_cast<size_t>(npoints), &dim_points), "defining", tmp);
    if (total_bonds > 0) nc_write(nc_def_dim(nc.id, "bonds", static_cast<size_t>(total_bonds), &dim_bonds), "defining", tmp);
    int v = kCheckpointFormat;
    nc_write(nc_put_att_int(nc.id, NC_GLOBAL, "kerf_checkpoint_format", NC_INT, 1, &v), "writing", tmp);
    put_text(nc.id, "kerf_version", KERF_VERSION, tmp);
    nc_write(nc_put_att_int(nc.id, NC_GLOBAL, "written_by_ranks", NC_INT, 1, &s.num_ranks), "writing", tmp);
    nc_write(nc_put_att_int(nc.id, NC_GLOBAL, "solver_index", NC_INT, 1, &pos.solver_index), "writing", tmp);
    nc_write(nc_put_att_longlong(nc.id, NC_GLOBAL, "solver_step", NC_INT64, 1, &pos.solver_step), "writing", tmp);
    nc_write(nc_put_att_int(nc.id, NC_GLOBAL, "global_step", NC_INT, 1, &pos.global_step), "writing", tmp);
    nc_write(nc_put_att_double(nc.id, NC_GLOBAL, "time", NC_DOUBLE, 1, &pos.time), "writing", tmp);
    nc_write(nc_put_att_double(nc.id, NC_GLOBAL, "dt", NC_DOUBLE, 1, &pos.dt), "writing", tmp);
    nc_write(nc_put_att_longlong(nc.id, NC_GLOBAL, "nonlinear_iterations", NC_INT64, 1, &pos.nonlinear_iterations),
             "writing", tmp);
    nc_write(nc_put_att_longlong(nc.id, NC_GLOBAL, "linear_iterations", NC_INT64, 1, &pos.linear_iterations), "writing",
             tmp);
    nc_write(nc_put_att_longlong(nc.id, NC_GLOBAL, "points", NC_INT64, 1, &identity.points), "writing", tmp);
    nc_write(nc_put_att_longlong(nc.id, NC_GLOBAL, "bonds", NC_INT64, 1, &identity.bonds), "writing", tmp);
    put_text(nc.id, "mesh_fingerprint", hex(identity.mesh), tmp);
    std::string sections, solvers, marks;
    for (const auto& kv : identity.sections) sections += kv.first + "\t" + hex(kv.second) + "\n";
    for (auto h : identity.solver_lists) solvers += hex(h) + "\n";
    for (const auto& m : outputs)
      marks += std::to_string(m.records) + "\t" + std::to_string(m.last_step) + "\t" + m.file + "\n";
    put_text(nc.id, "deck_sections", sections, tmp);
    put_text(nc.id, "solver_lists", solvers, tmp);
    put_text(nc.id, "outputs", marks, tmp);

    int k = 0;
    for (const auto& n : names) {
      const int c = f.spec(n).components;
      if (!dim_components.count(c))
        nc_write(nc_def_dim(nc.id, ("components_" + std::to_string(c)).c_str(), c, &dim_components[c]), "defining", tmp);
      for (int old = 0; old <= (f.spec(n).two_state ? 1 : 0); ++old) {
        int dims[2] = {dim_points, dim_components[c]};
        int var = -1;
        nc_write(nc_def_var(nc.id, ("point_field_" + std::to_string(k++)).c_str(), NC_DOUBLE, 2, dims, &var), "defining", tmp);
        nc_write(nc_put_att_text(nc.id, var, "field", n.size(), n.c_str()), "defining", tmp);
        const char* state = old ? "N" : "N+1";
        nc_write(nc_put_att_text(nc.id, var, "state", std::strlen(state), state), "defining", tmp);
        reserve_checksum(var);
        point_vars.push_back({n, old != 0, var});
      }
    }
    nc_write(nc_def_var(nc.id, "bond_count", NC_INT, 1, &dim_points, &var_count), "defining", tmp);
    reserve_checksum(var_count);
    if (total_bonds > 0) {
      nc_write(nc_def_var(nc.id, "bond_neighbor", NC_INT, 1, &dim_bonds, &var_neighbor), "defining", tmp);
      reserve_checksum(var_neighbor);
      int b = 0;
      for (const auto& n : bond_names) {
        int var = -1;
        nc_write(nc_def_var(nc.id, ("bond_field_" + std::to_string(b++)).c_str(), NC_FLOAT, 1, &dim_bonds, &var),
                 "defining", tmp);
        nc_write(nc_put_att_text(nc.id, var, "field", n.size(), n.c_str()), "defining", tmp);
        reserve_checksum(var);
        bond_vars.push_back(var);
      }
    }
    if (total_pairs > 0) {
      int dims[2] = {-1, -1}, width_dim = -1;
      nc_write(nc_def_dim(nc.id, "contact_pairs", static_cast<size_t>(total_pairs), &dims[0]), "defining", tmp);
      nc_write(nc_def_dim(nc.id, "contact_pair_ends", 2, &dims[1]), "defining", tmp);
      nc_write(nc_def_dim(nc.id, "contact_pair_width", static_cast<size_t>(pair_width), &width_dim), "defining", tmp);
      nc_write(nc_def_var(nc.id, "contact_pair_model", NC_INT, 1, dims, &var_pair_model), "defining", tmp);
      nc_write(nc_def_var(nc.id, "contact_pair_points", NC_INT, 2, dims, &var_pair_points), "defining", tmp);
      const int state_dims[2] = {dims[0], width_dim};
      nc_write(nc_def_var(nc.id, "contact_pair_state", NC_DOUBLE, 2, state_dims, &var_pair_state), "defining", tmp);
      for (int var : {var_pair_model, var_pair_points, var_pair_state}) reserve_checksum(var);
    }
    nc_write(nc_enddef(nc.id), "defining", tmp);
  }

  auto put = [&](int var, const void* data, size_t bytes, int status) {
    nc_write(status, "writing", tmp);
    // Same length as the placeholder: netCDF allows this in data mode.
    const std::string sum = hex(fnv1a(data, bytes));
    nc_write(nc_put_att_text(nc.id, var, kChecksum, sum.size(), sum.c_str()), "writing", tmp);
  };
  // Point fields, in the same order on every rank.
  {
    std::vector<double> out;
    for (const auto& n : names) {
      const int c = f.spec(n).components;
      for (int old = 0; old <= (f.spec(n).two_state ? 1 : 0); ++old) {
        const double* data = old ? const_cast<FieldStore&>(f).get_old(n) : f.get(n);
        std::vector<double> mine(data, data + static_cast<size_t>(owned) * c);
        gather_points(s, all_index, counts, mine, c, MPI_DOUBLE, out);
        if (s.rank != 0) continue;
        const int var = std::find_if(point_vars.begin(), point_vars.end(), [&](const PointVar& p) {
                          return p.field == n && p.old == (old != 0);
                        })->var;
        put(var, out.data(), out.size() * sizeof(double), nc_put_var_double(nc.id, var, out.data()));
      }
    }
  }
  if (s.rank == 0) put(var_count, bond_count.data(), bond_count.size() * sizeof(int), nc_put_var_int(nc.id, var_count, bond_count.data()));
  // total_bonds is known on rank 0 only: every rank learns whether bond arrays are written.
  MPI_Bcast(&total_bonds, 1, MPI_LONG_LONG, 0, s.comm);
  if (total_bonds > 0) {
    std::vector<int> neighbor;
    gather_bonds(my_neighbor.data(), MPI_INT, neighbor);
    if (s.rank == 0) put(var_neighbor, neighbor.data(), neighbor.size() * sizeof(int), nc_put_var_int(nc.id, var_neighbor, neighbor.data()));
    for (size_t b = 0; b < bond_names.size(); ++b) {
      std::vector<float> values;
      gather_bonds(f.bond(bond_names[b]), MPI_FLOAT, values);
      if (s.rank == 0)
        put(bond_vars[b], values.data(), values.size() * sizeof(float), nc_put_var_float(nc.id, bond_vars[b], values.data()));
    }
  }
  if (s.rank == 0 && total_pairs > 0) {
    put(var_pair_model, pair_model.data(), pair_model.size() * sizeof(int),
        nc_put_var_int(nc.id, var_pair_model, pair_model.data()));
    put(var_pair_points, pair_points.data(), pair_points.size() * sizeof(int),
        nc_put_var_int(nc.id, var_pair_points, pair_points.data()));
    put(var_pair_state, pair_state.data(), pair_state.size() * sizeof(double),
        nc_put_var_double(nc.id, var_pair_state, pair_state.data()));
  }
  if (s.rank == 0) {
    const int status = nc_close(nc.id);
    nc.id = -1;
    nc_write(status, "closing", tmp);
    // Durable before it is visible: data on disk, then the rename, then the folder entry.
    fsync_path(tmp);
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) throw RunError("cannot rename checkpoint '" + tmp + "' to '" + file + "': " + ec.message());
    fsync_path(std::filesystem::path(file).parent_path().empty() ? "." : std::filesystem::path(file).parent_path().string());
  }
  MPI_Barrier(s.comm);  // the file is in place before any rank goes on (and may prune or read it)
}

CheckpointHeader read_checkpoint_header(const std::string& file) {
  CheckpointHeader h;
  NcFile nc;
  nc_read(nc_open(file.c_str(), NC_NOWRITE, &nc.id), "the file", file);
  nc_read(nc_get_att_int(nc.id, NC_GLOBAL, "kerf_checkpoint_format", &h.format), "the format version", file);
  h.kerf_version = get_text(nc.id, NC_GLOBAL, "kerf_version", file);
  nc_read(nc_get_att_int(nc.id, NC_GLOBAL, "written_by_ranks", &h.ranks), "the header", file);
  nc_read(nc_get_att_int(nc.id, NC_GLOBAL, "solver_index", &h.position.solver_index), "the header", file);
  nc_read(nc_get_att_longlong(nc.id, NC_GLOBAL, "solver_step", &h.position.solver_step), "the header", file);
  nc_read(nc_get_att_int(nc.id, NC_GLOBAL, "global_step", &h.position.global_step), "the header", file);
  nc_read(nc_get_att_double(nc.id, NC_GLOBAL, "time", &h.position.time), "the header", file);
  nc_read(nc_get_att_double(nc.id, NC_GLOBAL, "dt", &h.position.dt), "the header", file);
  nc_read(nc_get_att_longlong(nc.id, NC_GLOBAL, "nonlinear_iterations", &h.position.nonlinear_iterations), "the header",
          file);
  // Checkpoints written before Linear_Solver_Iterations existed have no count: it restarts at 0.
  if (nc_get_att_longlong(nc.id, NC_GLOBAL, "linear_iterations", &h.position.linear_iterations) != NC_NOERR)
    h.position.linear_iterations = 0;
  nc_read(nc_get_att_longlong(nc.id, NC_GLOBAL, "points", &h.identity.points), "the header", file);
  nc_read(nc_get_att_longlong(nc.id, NC_GLOBAL, "bonds", &h.identity.bonds), "the header", file);
  try {
    h.identity.mesh = parse_hex(get_text(nc.id, NC_GLOBAL, "mesh_fingerprint", file));
    for (const auto& l : lines(get_text(nc.id, NC_GLOBAL, "deck_sections", file))) {
      const size_t tab = l.rfind('\t');
      h.identity.sections[l.substr(0, tab)] = parse_hex(l.substr(tab + 1));
    }
    for (const auto& l : lines(get_text(nc.id, NC_GLOBAL, "solver_lists", file)))
      h.identity.solver_lists.push_back(parse_hex(l));
    for (const auto& l : lines(get_text(nc.id, NC_GLOBAL, "outputs", file))) {
      std::istringstream is(l);
      OutputMark m;
      is >> m.records >> m.last_step;
      is.get();
      std::getline(is, m.file);
      h.outputs.push_back(m);
    }
  } catch (const std::logic_error&) {  // stoull/stoi on damaged text
    throw CorruptCheckpoint(file + ": damaged header");
  }
  return h;
}

namespace {

// Reads one variable whole and checks it against its checksum.
template <class T>
std::vector<T> read_checked(int nc, int var, size_t count, const std::string& file) {
  std::vector<T> v(count);
  int status;
  if constexpr (std::is_same_v<T, double>) status = nc_get_var_double(nc, var, v.data());
  else if constexpr (std::is_same_v<T, float>) status = nc_get_var_float(nc, var, v.data());
  else status = nc_get_var_int(nc, var, v.data());
  char name[NC_MAX_NAME + 1] = {0};
  nc_inq_varname(nc, var, name);
  nc_read(status, std::string("variable ") + name, file);
  const std::string want = get_text(nc, var, kChecksum, file);
  if (want != hex(fnv1a(v.data(), v.size() * sizeof(T))))
    throw CorruptCheckpoint(file + ": checksum mismatch in variable " + name + " (the file is damaged)");
  return v;
}

size_t var_length(int nc, int var, const std::string& file) {
  int ndims = 0, dims[NC_MAX_VAR_DIMS];
  nc_read(nc_inq_varndims(nc, var, &ndims), "a variable", file);
  nc_read(nc_inq_vardimid(nc, var, dims), "a variable", file);
  size_t n = 1;
  for (int d = 0; d < ndims; ++d) {
    size_t len = 0;
    nc_read(nc_inq_dimlen(nc, dims[d], &len), "a dimension", file);
    n *= len;
  }
  return n;
}

nc_type var_type(int nc, int var, const std::string& file) {
  nc_type t;
  nc_read(nc_inq_vartype(nc, var, &t), "a variable", file);
  return t;
}

}  // namespace

void verify_checkpoint(const std::string& file) {
  read_checkpoint_header(file);
  NcFile nc;
  nc_read(nc_open(file.c_str(), NC_NOWRITE, &nc.id), "the file", file);
  int nvars = 0;
  nc_read(nc_inq_nvars(nc.id, &nvars), "the variables", file);
  for (int v = 0; v < nvars; ++v) {
    const size_t n = var_length(nc.id, v, file);
    switch (var_type(nc.id, v, file)) {
      case NC_DOUBLE: read_checked<double>(nc.id, v, n, file); break;
      case NC_FLOAT: read_checked<float>(nc.id, v, n, file); break;
      default: read_checked<int>(nc.id, v, n, file); break;
    }
  }
}

std::string checkpoint_mismatch(const CheckpointHeader& h, const RunIdentity& id) {
  if (h.format != kCheckpointFormat)
    return "it has checkpoint format version " + std::to_string(h.format) + " (written by Kerf " + h.kerf_version +
           "); this Kerf " KERF_VERSION " reads version " + std::to_string(kCheckpointFormat);
  std::vector<std::string> differ;
  for (const auto& kv : id.sections) {
    auto it = h.identity.sections.find(kv.first);
    if (it == h.identity.sections.end() || it->second != kv.second) differ.push_back(kv.first);
  }
  for (const auto& kv : h.identity.sections)
    if (!id.sections.count(kv.first)) differ.push_back(kv.first);
  if (!differ.empty()) {
    std::string list;
    for (size_t k = 0; k < differ.size(); ++k) list += (k ? ", " : "") + differ[k];
    return "it was written by a different deck: " + list + (differ.size() > 1 ? " differ" : " differs");
  }
  if (h.identity.points != id.points || h.identity.mesh != id.mesh)
    return "it was written for a different mesh (" + std::to_string(h.identity.points) + " points; this run has " +
           std::to_string(id.points) + (h.identity.points == id.points ? ", with other coordinates or volumes)" : ")");
  if (h.identity.bonds != id.bonds)
    return "its neighbor lists differ (" + std::to_string(h.identity.bonds) + " bonds; this run has " +
           std::to_string(id.bonds) + ")";
  const int k = h.position.solver_index;
  if (k >= static_cast<int>(id.solver_lists.size()))
    return "it was written in solver list " + std::to_string(k + 1) + " and this deck has " +
           std::to_string(id.solver_lists.size());
  for (int j = 0; j <= k; ++j)
    if (h.identity.solver_lists[j] != id.solver_lists[j])
      return "solver list " + std::to_string(j + 1) +
             " differs (only its Final Time, Time Steps or Number of Load Steps may change between runs)";
  return "";
}

void restore_checkpoint(const std::string& file, Scene& s) {
  FieldStore& f = s.fields;
  const int owned = s.dec.num_owned;
  NcFile nc;
  nc_read(nc_open(file.c_str(), NC_NOWRITE, &nc.id), "the file", file);
  int nvars = 0;
  nc_read(nc_inq_nvars(nc.id, &nvars), "the variables", file);
  const size_t npoints = s.cloud.size();
  std::vector<std::string> restored;
  for (int v = 0; v < nvars; ++v) {
    char name[NC_MAX_NAME + 1] = {0};
    nc_read(nc_inq_varname(nc.id, v, name), "a variable", file);
    if (std::string(name).rfind("point_field_", 0) != 0) continue;
    const std::string field = get_text(nc.id, v, "field", file), state = get_text(nc.id, v, "state", file);
    if (!f.has(field)) continue;  // a field this run does not use (e.g. an output no longer asked for)
    const int c = f.spec(field).components;
    const bool old = state == "N";
    if (old && !f.spec(field).two_state) continue;
    const size_t n = var_length(nc.id, v, file);
    if (n != npoints * c) throw CorruptCheckpoint(file + ": field " + field + " has the wrong size");
    const std::vector<double> all = read_checked<double>(nc.id, v, n, file);
    double* data = old ? f.get_old(field) : f.get(field);
    for (int i = 0; i < owned; ++i)
      std::copy(all.begin() + s.dec.cloud_index[i] * c, all.begin() + (s.dec.cloud_index[i] + 1) * c, data + i * c);
    if (!old) restored.push_back(field);
  }
  for (const auto* required : {&field::displacement, &field::velocity, &field::acceleration, &field::force_density})
    if (std::find(restored.begin(), restored.end(), *required) == restored.end())
      throw CorruptCheckpoint(file + ": no " + *required + " field");

  // Contact pairs' histories (none in the file: every pair starts anew).
  if (s.contact && s.contact->pair_state_width() > 0) {
    const size_t width = static_cast<size_t>(s.contact->pair_state_width());
    std::vector<int> model, ends;
    std::vector<double> state;
    int var = -1;
    if (nc_inq_varid(nc.id, "contact_pair_model", &var) == NC_NOERR) {
      const size_t n = var_length(nc.id, var, file);
      model = read_checked<int>(nc.id, var, n, file);
      int vp = -1, vs = -1;
      nc_read(nc_inq_varid(nc.id, "contact_pair_points", &vp), "contact_pair_points", file);
      nc_read(nc_inq_varid(nc.id, "contact_pair_state", &vs), "contact_pair_state", file);
      if (var_length(nc.id, vp, file) != 2 * n || var_length(nc.id, vs, file) != width * n)
        throw CorruptCheckpoint(file + ": the contact pairs' histories have the wrong size");
      ends = read_checked<int>(nc.id, vp, 2 * n, file);
      state = read_checked<double>(nc.id, vs, width * n, file);
    }
    s.contact->resume_pair_states(model, std::vector<long long>(ends.begin(), ends.end()), state);
  }

  // Bonds: match each local bond to the file's by its neighbor (the lists are the same sets; the
  // order is the same unless the rank count changed).
  int var_count = -1, var_neighbor = -1;
  nc_read(nc_inq_varid(nc.id, "bond_count", &var_count), "bond_count", file);
  const std::vector<int> count = read_checked<int>(nc.id, var_count, npoints, file);
  std::vector<long long> offset(npoints + 1, 0);
  for (size_t c = 0; c < npoints; ++c) offset[c + 1] = offset[c] + count[c];
  const size_t total = static_cast<size_t>(offset[npoints]);
  if (total == 0) return;
  nc_read(nc_inq_varid(nc.id, "bond_neighbor", &var_neighbor), "bond_neighbor", file);
  const std::vector<int> neighbor = read_checked<int>(nc.id, var_neighbor, total, file);
  const Neighborhoods& nb = s.dec.bonds;
  std::vector<long long> source(nb.num_bonds());
  std::vector<std::pair<int, long long>> sorted;
  for (int i = 0; i < owned; ++i) {
    const long long c = s.dec.cloud_index[i];
    const int first = nb.offsets[i], n = nb.offsets[i + 1] - first;
    if (n != count[c])
      throw RunError("checkpoint '" + file + "': point " + std::to_string(s.local_ids[i]) + " has " + std::to_string(n) +
                     " bonds here and " + std::to_string(count[c]) + " in the checkpoint");
    bool same = true;
    for (int b = 0; b < n && same; ++b) same = neighbor[offset[c] + b] == s.dec.cloud_index[nb.neighbors[first + b]];
    if (same) {
      for (int b = 0; b < n; ++b) source[first + b] = offset[c] + b;
      continue;
    }
    sorted.clear();
    for (int b = 0; b < n; ++b) sorted.emplace_back(neighbor[offset[c] + b], offset[c] + b);
    std::sort(sorted.begin(), sorted.end());
    for (int b = 0; b < n; ++b) {
      const int want = static_cast<int>(s.dec.cloud_index[nb.neighbors[first + b]]);
      auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(want, -1LL));
      if (it == sorted.end() || it->first != want)
        throw RunError("checkpoint '" + file + "': point " + std::to_string(s.local_ids[i]) +
                       " has a bond here that the checkpoint lacks");
      source[first + b] = it->second;
    }
  }
  for (int v = 0; v < nvars; ++v) {
    char name[NC_MAX_NAME + 1] = {0};
    nc_read(nc_inq_varname(nc.id, v, name), "a variable", file);
    if (std::string(name).rfind("bond_field_", 0) != 0) continue;
    const std::string field = get_text(nc.id, v, "field", file);
    if (!f.has_bond_field(field)) continue;
    const std::vector<float> all = read_checked<float>(nc.id, v, total, file);
    float* data = f.bond(field);
    for (size_t b = 0; b < source.size(); ++b) data[b] = all[source[b]];
  }
  // Ghost copies of every halo field match their owners again.
  for (const auto& name : s.halo_fields) s.halo->import(f.get(name), f.spec(name).components);
}

}  // namespace kerf
