#include "solvers/implicit_system.hpp"

#include "core/errors.hpp"
#include "core/mat3.hpp"
#include "solvers/implicit_support.hpp"
#include "solvers/stratimikos_solve.hpp"

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory_Tpetra.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace kerf {

namespace {

using Map = Tpetra::Map<int, long long>;
using Graph = Tpetra::CrsGraph<int, long long>;
using Matrix = Tpetra::CrsMatrix<double, int, long long>;
using MV = Tpetra::MultiVector<double, int, long long>;
using OP = Tpetra::Operator<double, int, long long>;
using RowMatrix = Tpetra::RowMatrix<double, int, long long>;

// The assembled tangent's entries as 3 x 3 blocks of point pairs, over the local row points
// (owned, then ghosts whose rows go to their owners): the row points' sorted column points in
// compressed rows, and 9 values per pair. A state-based material adds a dense block per
// neighborhood ((neighbors + 1)^2 point pairs, O(N neighbors^2) per assembly); summing each
// directly into the Tpetra matrix cost a search per DOF entry (and a std::map insertion for a
// ghost row), which made assembly slower than the solves. Here each pair costs one binary search
// over its row's column points, and the matrix gets each row once (flush_blocks).
struct PointBlocks {
  std::vector<int> row_start;  // per local row point + 1: where its column points start
  std::vector<int> cols;       // column points (local indices), sorted within a row
  std::vector<double> values;  // 9 per (row, column) pair, row-major 3 x 3

  explicit PointBlocks(const std::vector<std::vector<int>>& rows) {
    row_start.assign(1, 0);
    for (const auto& r : rows) {
      cols.insert(cols.end(), r.begin(), r.end());
      row_start.push_back(static_cast<int>(cols.size()));
    }
    values.assign(9 * cols.size(), 0.0);
  }
  double* block(int row, int col) {
    const int* first = cols.data() + row_start[row];
    const int* last = cols.data() + row_start[row + 1];
    const int* at = std::lower_bound(first, last, col);
    // point_sparsity holds every pair a material's tangent reach gives.
    if (at == last || *at != col) throw std::logic_error("a tangent entry outside the assembled sparsity");
    return values.data() + 9 * (at - cols.data());
  }
};

// Sums V_row * (-d f/d y) into the point blocks (the materials' rows of -(d f/d y) come in
// point rows: 3 component rows of 3 * ncols values).
class BlockSink : public TangentSink {
 public:
  BlockSink(PointBlocks& blocks, const double* volume) : blocks_(blocks), volume_(volume) {}
  void add(int row, int ncols, const int* cols, const double* vals) override {
    const int width = 3 * ncols;
    const double scale = -volume_[row];
    for (int c = 0; c < ncols; ++c) {
      double* b = blocks_.block(row, cols[c]);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) b[3 * r + k] += scale * vals[r * width + 3 * c + k];
    }
  }

 private:
  PointBlocks& blocks_;
  const double* volume_;
};

// Writes the point blocks into the matrix (filled with zeros), one DOF row at a time, leaving out
// every entry whose row or column is prescribed (those rows and columns become the identity).
// Owned rows by local indices (`col_lid`: the column-map index of each local DOF); rows of ghost
// points by global ids, which Tpetra sends to their owners when the matrix is fill-completed.
void flush_blocks(const PointBlocks& blocks, Matrix& a, const long long* point_gid, const int* col_lid, int num_owned,
                  const double* prescribed) {
  std::vector<int> lids;
  std::vector<long long> gids;
  std::vector<double> vals;
  const int num_rows = static_cast<int>(blocks.row_start.size()) - 1;
  for (int row = 0; row < num_rows; ++row) {
    const bool owned = row < num_owned;
    for (int r = 0; r < 3; ++r) {
      if (prescribed[3 * row + r] != 0.0) continue;
      lids.clear();
      gids.clear();
      vals.clear();
      for (int e = blocks.row_start[row]; e < blocks.row_start[row + 1]; ++e) {
        const int c = blocks.cols[e];
        for (int k = 0; k < 3; ++k) {
          const int q = 3 * c + k;
          if (prescribed[q] != 0.0) continue;
          if (owned) lids.push_back(col_lid[q]);
          else gids.push_back(3 * point_gid[c] + k);
          vals.push_back(blocks.values[9 * e + 3 * r + k]);
        }
      }
      if (owned)
        a.sumIntoLocalValues(3 * row + r, Teuchos::ArrayView<const int>(lids), Teuchos::ArrayView<const double>(vals));
      else
        a.sumIntoGlobalValues(3 * point_gid[row] + r, Teuchos::ArrayView<const long long>(gids),
                              Teuchos::ArrayView<const double>(vals));
    }
  }
}

// Point-level sparsity over local points (owned then ghosts): the sorted column points of every
// local row point. State-based (reach 2): every pair among {i} and its neighbors, for each owned
// i; bond-based (reach 1): i with each neighbor and itself.
std::vector<std::vector<int>> point_sparsity(const Scene& s) {
  const int nl = s.dec.num_local;
  const int* off = s.dec.bonds.offsets.data();
  const int* nbr = s.dec.bonds.neighbors.data();
  std::vector<std::vector<int>> rows(nl);
  std::vector<int> mark(nl, -1);
  // Reach of the point each owned point belongs to (its block's material).
  std::vector<int> reach(s.dec.num_owned, 1);
  for (const auto& b : s.blocks)
    for (int i = b.begin; i < b.end; ++i) reach[i] = b.material->tangent_reach();
  // For each local row point a: the owned i whose neighborhood holds a (including a itself).
  std::vector<std::vector<int>> holders(nl);
  for (int i = 0; i < s.dec.num_owned; ++i) {
    holders[i].push_back(i);
    for (int b = off[i]; b < off[i + 1]; ++b) holders[nbr[b]].push_back(i);
  }
  for (int a = 0; a < nl; ++a) {
    std::vector<int>& cols = rows[a];
    auto take = [&](int c) {
      if (mark[c] != a) mark[c] = a, cols.push_back(c);
    };
    take(a);
    for (int i : holders[a]) {
      if (reach[i] == 2 || i == a) {
        take(i);
        for (int b = off[i]; b < off[i + 1]; ++b) take(nbr[b]);
      } else {
        take(i);  // bond-based: a couples with the owner i of the bond only
      }
    }
    std::sort(cols.begin(), cols.end());
  }
  return rows;
}

// Which bonds of the owned points the bond-stiffness matrix (matrix-free MueLu) keeps: those no
// longer than 0.875 (h_i + h_j), h a point's shortest bond (on a cubic lattice: the 26 nearest
// neighbors, whatever the horizon). Multigrid aggregates a point with its matrix neighbors: on
// the full horizon (about 100 neighbors at delta = 3 dx) the aggregates held 128 points, the
// coarsening was too fast to be effective, and on a 24^3 cube CG broke down (non-positive
// curvature). The short stencil is as equivalent to the tangent, with constants independent of
// the number of points (both scale with dx at a fixed delta / dx), and its V-cycle is cheaper.
std::vector<char> short_bonds(const Scene& s) {
  const int* off = s.dec.bonds.offsets.data();
  const int* nbr = s.dec.bonds.neighbors.data();
  const double* x = s.fields.get(field::coordinates);
  auto length = [&](int i, int j) { return std::hypot(x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]); };
  std::vector<double> shortest(s.dec.num_local, 0.0);
  for (int i = 0; i < s.dec.num_owned; ++i) {
    double h = std::numeric_limits<double>::infinity();
    for (int b = off[i]; b < off[i + 1]; ++b) h = std::min(h, length(i, nbr[b]));
    shortest[i] = std::isfinite(h) ? h : 0.0;
  }
  if (s.halo) s.halo->import(shortest.data(), 1);
  std::vector<char> keep(off[s.dec.num_owned], 0);
  for (int i = 0; i < s.dec.num_owned; ++i)
    for (int b = off[i]; b < off[i + 1]; ++b) keep[b] = length(i, nbr[b]) <= 0.875 * (shortest[i] + shortest[nbr[b]]);
  return keep;
}

// The sparsity of the bond-stiffness matrix: each owned point with itself and the neighbors of
// its kept bonds; ghosts' rows are empty (each rank sums the bonds of its own points).
std::vector<std::vector<int>> bond_sparsity(const Scene& s, const std::vector<char>& kept) {
  const int* off = s.dec.bonds.offsets.data();
  const int* nbr = s.dec.bonds.neighbors.data();
  std::vector<std::vector<int>> rows(s.dec.num_local);
  for (int i = 0; i < s.dec.num_owned; ++i) {
    rows[i].push_back(i);
    for (int b = off[i]; b < off[i + 1]; ++b)
      if (kept[b]) rows[i].push_back(nbr[b]);
    std::sort(rows[i].begin(), rows[i].end());
    rows[i].erase(std::unique(rows[i].begin(), rows[i].end()), rows[i].end());
  }
  return rows;
}

// The matrix MueLu preconditions the matrix-free tangent with (it needs entries; the exact
// tangent's O(neighbors^2) per point is what matrix-free avoids): every kept, unbroken bond as a
// central spring along its current direction e, K_ij = -k_ij e e^T and K_ii = sum_j k_ij e e^T,
// with k_ij = sqrt(c_i c_j) (1 - bond damage) V_i V_j / |xi|. c_i makes the trace of point i's
// diagonal block the material tangent's (`material_trace`: -V_i tr (d f/d y)_ii per owned point),
// so stiffer blocks stay stiffer. Like the tangent it scales with dx at a fixed
// delta / dx, so the two are spectrally equivalent with constants that do not depend on the
// number of points, which is what keeps multigrid's iteration count bounded; it is symmetric,
// and rigid motions are its null space. O(bonds) per assembly.
void add_bond_stiffness(Scene& s, const std::vector<char>& kept, const std::vector<double>& material_trace, PointBlocks& out) {
  const int nl = s.dec.num_local, no = s.dec.num_owned;
  const int* off = s.dec.bonds.offsets.data();
  const int* nbr = s.dec.bonds.neighbors.data();
  const double* x = s.fields.get(field::coordinates);
  const double* y = s.fields.get(field::current_position);
  const double* vol = s.fields.get(field::volume);
  const float* damage = s.fields.has_bond_field(field::bond_damage) ? s.fields.bond(field::bond_damage) : nullptr;
  auto spring = [&](int i, int b) {
    const int j = nbr[b];
    const double intact = damage ? 1.0 - static_cast<double>(damage[b]) : 1.0;
    return kept[b] ? intact * vol[i] * vol[j] / std::hypot(x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]) : 0.0;
  };
  std::vector<double> scale(nl, 0.0);
  for (int i = 0; i < no; ++i) {
    double springs = 0.0;
    for (int b = off[i]; b < off[i + 1]; ++b) springs += spring(i, b);
    scale[i] = springs > 0.0 && material_trace[i] > 0.0 ? material_trace[i] / springs : 0.0;
  }
  if (s.halo) s.halo->import(scale.data(), 1);
  std::fill(out.values.begin(), out.values.end(), 0.0);
  for (int i = 0; i < no; ++i) {
    double* diag = out.block(i, i);
    for (int b = off[i]; b < off[i + 1]; ++b) {
      const int j = nbr[b];
      const double k = std::sqrt(scale[i] * scale[j]) * spring(i, b);
      double e[3] = {y[3 * j] - y[3 * i], y[3 * j + 1] - y[3 * i + 1], y[3 * j + 2] - y[3 * i + 2]};
      const double length = std::hypot(e[0], e[1], e[2]);
      if (!(k > 0.0) || !(length > 0.0)) continue;
      for (double& c : e) c /= length;
      double* pair = out.block(i, j);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) diag[3 * r + c] += k * e[r] * e[c], pair[3 * r + c] -= k * e[r] * e[c];
    }
    // A point without a bond that carries force: a unit diagonal keeps the matrix regular.
    if (!(mat3::trace(diag) > 0.0))
      for (int r = 0; r < 3; ++r) diag[4 * r] = 1.0;
  }
}

}  // namespace

struct ImplicitSystem::Impl {
  LinearSolverOptions options;
  Scene* scene = nullptr;
  Teuchos::RCP<const Teuchos::Comm<int>> comm;
  Teuchos::RCP<const Map> map;
  Teuchos::RCP<Matrix> matrix;
  std::vector<long long> point_gid;   // per local point (owned + ghost)
  std::vector<double> prescribed;     // 3 per local point, ghosts imported
  std::vector<int> col_lid;           // 3 per local point: its DOFs' column-map indices
  int num_owned = 0;
  // Matrix-free: the state of the last assemble() and work arrays over local points.
  std::vector<char> fixed;            // 3 per owned point
  std::vector<double> mass;           // 3 per owned point (0 without a mass term)
  std::vector<double> block_inverse;  // 9 per owned point: inverses of K's 3 x 3 diagonal blocks
  std::vector<double> w, out;         // 3 per local point
  // Finite differences: the state K is taken at (owned positions and force density).
  std::vector<double> y0, f0;
  bool analytic_diagonal = true;      // every material gives its diagonal blocks (the preconditioner)
  // Assembled, with "MueLu" or "Stratimikos": the solver of that list.
  std::unique_ptr<StratimikosSolver> stratimikos;
  // `matrix` and `blocks` hold the assembled tangent, or, matrix-free with "MueLu", the
  // bond-stiffness matrix MueLu is built on (add_bond_stiffness); `multigrid` is that
  // hierarchy, updated at the first solve after each assemble().
  std::unique_ptr<PointBlocks> blocks;
  RigidBodyMultigrid multigrid;
  bool multigrid_stale = true;
  bool bond_stiffness = false;
  std::vector<char> kept_bonds;  // with bond_stiffness: short_bonds()
  std::vector<double> built_trace;     // per owned point: its diagonal block's trace at the last build
  std::vector<char> built_prescribed;  // 3 per owned point: the prescribed DOFs then
};

namespace {

// K w over the owned DOFs without a matrix: w's prescribed entries are dropped (K's identity
// columns), ghosts imported, the materials' tangents applied, ghost contributions summed back.
class TangentOperator : public OP {
 public:
  explicit TangentOperator(ImplicitSystem::Impl& m) : m_(m) {}
  Teuchos::RCP<const Map> getDomainMap() const override { return m_.map; }
  Teuchos::RCP<const Map> getRangeMap() const override { return m_.map; }
  void apply(const MV& X, MV& Y, Teuchos::ETransp mode, double alpha, double beta) const override {
    Scene& s = *m_.scene;
    const double* vol = s.fields.get(field::volume);
    const size_t n = 3 * static_cast<size_t>(m_.num_owned);
    for (size_t j = 0; j < X.getNumVectors(); ++j) {
      auto x = X.getData(j);
      auto y = Y.getDataNonConst(j);
      std::fill(m_.w.begin(), m_.w.end(), 0.0);
      std::fill(m_.out.begin(), m_.out.end(), 0.0);
      for (size_t k = 0; k < n; ++k) m_.w[k] = m_.fixed[k] ? 0.0 : x[k];
      if (m_.options.finite_difference) {
        difference_product(s);
      } else {
        if (s.halo) s.halo->import(m_.w.data(), 3);
        for (auto& b : s.blocks) b.material->apply_tangent(s.context(b), m_.w.data(), m_.out.data());
        if (s.halo) s.halo->sum_into_owners(m_.out.data(), 3);
      }
      for (size_t k = 0; k < n; ++k) {
        const double kx = m_.fixed[k] ? x[k] : -vol[k / 3] * m_.out[k] + m_.mass[k] * x[k];
        y[k] = beta == 0.0 ? alpha * kx : alpha * kx + beta * y[k];
      }
    }
  }

 private:
  // out = (f(y0 + eps w) - f(y0)) / eps on owned DOFs, damage frozen; eps = sqrt(machine eps)
  // (1 + |y0|_inf) / |w|_inf (the usual Jacobian-free Newton-Krylov step). Leaves the positions
  // at y0 and the force density of the probe: the solver's next residual evaluation sets both.
  void difference_product(Scene& s) const {
    const size_t n = 3 * static_cast<size_t>(m_.num_owned);
    double norms[2] = {0.0, 0.0}, all[2] = {0.0, 0.0};
    for (size_t k = 0; k < n; ++k) norms[0] = std::max(norms[0], std::abs(m_.w[k])), norms[1] = std::max(norms[1], std::abs(m_.y0[k]));
    MPI_Allreduce(norms, all, 2, MPI_DOUBLE, MPI_MAX, s.comm);
    if (!(all[0] > 0.0)) return;
    const double eps = 1.4901161193847656e-08 * (1.0 + all[1]) / all[0];
    double* yc = s.fields.get(field::current_position);
    for (size_t k = 0; k < n; ++k) yc[k] = m_.y0[k] + eps * m_.w[k];
    s.evaluate_internal_force(0.0, /*update_damage=*/false);
    const double* f = s.fields.get(field::force_density);
    for (size_t k = 0; k < n; ++k) m_.out[k] = (f[k] - m_.f0[k]) / eps;
    std::copy(m_.y0.begin(), m_.y0.end(), yc);
  }

  ImplicitSystem::Impl& m_;
};

// The inverses of K's 3 x 3 diagonal blocks applied point by point.
class BlockJacobi : public OP {
 public:
  explicit BlockJacobi(const ImplicitSystem::Impl& m) : m_(m) {}
  Teuchos::RCP<const Map> getDomainMap() const override { return m_.map; }
  Teuchos::RCP<const Map> getRangeMap() const override { return m_.map; }
  void apply(const MV& X, MV& Y, Teuchos::ETransp mode, double alpha, double beta) const override {
    for (size_t j = 0; j < X.getNumVectors(); ++j) {
      auto x = X.getData(j);
      auto y = Y.getDataNonConst(j);
      for (int i = 0; i < m_.num_owned; ++i) {
        const double* B = m_.block_inverse.data() + 9 * i;
        for (int r = 0; r < 3; ++r) {
          const double v = B[3 * r] * x[3 * i] + B[3 * r + 1] * x[3 * i + 1] + B[3 * r + 2] * x[3 * i + 2];
          y[3 * i + r] = beta == 0.0 ? alpha * v : alpha * v + beta * y[3 * i + r];
        }
      }
    }
  }

 private:
  const ImplicitSystem::Impl& m_;
};

}  // namespace

// The options' iteration limit, or the number of rows.
int max_iterations(const ImplicitSystem::Impl& m) {
  const long long rows = static_cast<long long>(m.map->getGlobalNumElements());
  return m.options.max_iterations > 0 ? m.options.max_iterations : static_cast<int>(std::min<long long>(rows, 1 << 30));
}

// Whether the bond-stiffness matrix (and so MueLu's hierarchy) is to be rebuilt at this
// assemble(): the first time, when the prescribed DOFs changed, or when a point's diagonal block
// (trace, mass term included) moved by more than 5 % since the last build, on any rank. A
// hierarchy a little out of date is still a good preconditioner (CG runs on the exact tangent),
// and its setup costs several CG iterations: Newton iterations of a load step, and load steps of
// an elastic run, reuse it. (MueLu 13.2's own reuse of aggregates, "reuse: type" RP or tP, fails
// on this matrix: "Trying to insert a new entry into a static graph".)
bool bond_stiffness_changed(ImplicitSystem::Impl& m, Scene& s, const std::vector<double>& material_trace,
                            const char* prescribed, const double* diagonal) {
  const int n = m.num_owned;
  std::vector<double> trace = material_trace;
  if (diagonal)
    for (int i = 0; i < n; ++i) trace[i] += diagonal[3 * i] + diagonal[3 * i + 1] + diagonal[3 * i + 2];
  int changed = m.built_trace.size() != trace.size() || !std::equal(prescribed, prescribed + 3 * n, m.built_prescribed.begin());
  for (int i = 0; i < n && !changed; ++i)
    changed = std::abs(trace[i] - m.built_trace[i]) > 0.05 * std::abs(m.built_trace[i]);
  int any = 0;
  MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, s.comm);
  if (any) {
    m.built_trace = std::move(trace);
    m.built_prescribed.assign(prescribed, prescribed + 3 * n);
  }
  return any != 0;
}

// (Re)builds the matrix-free form's MueLu hierarchy on the bond-stiffness matrix; the ranks agree
// on a failure (MueLu's setup may throw on one rank only) before the solve's collectives.
void update_multigrid(ImplicitSystem::Impl& m) {
  std::string failure;
  try {
    m.multigrid.update(m.matrix, m.scene->fields.get(field::current_position));
  } catch (const std::exception& e) {
    failure = e.what();
  }
  int mine = failure.empty() ? 0 : 1, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, m.scene->comm);
  if (any) throw std::runtime_error(failure.empty() ? "MueLu failed on another rank" : failure);
  m.multigrid_stale = false;
}

LinearSolveResult solve_with(ImplicitSystem::Impl& m, const std::string& preconditioner, double tolerance,
                             const Teuchos::RCP<MV>& b, const Teuchos::RCP<MV>& sol) {
  if (!m.options.matrix_free && (preconditioner == "MueLu" || preconditioner == "Stratimikos"))
    return m.stratimikos->solve(m.matrix, *b, *sol, tolerance, max_iterations(m));
  Teuchos::RCP<const OP> op = m.options.matrix_free ? Teuchos::RCP<const OP>(Teuchos::rcp(new TangentOperator(m)))
                                                    : Teuchos::RCP<const OP>(m.matrix);
  auto problem = Teuchos::rcp(new Belos::LinearProblem<double, MV, OP>(op, sol, b));
  Teuchos::RCP<Ifpack2::Preconditioner<double, int, long long>> prec;
  if (m.options.matrix_free && preconditioner == "MueLu") {
    if (m.multigrid_stale) update_multigrid(m);
    problem->setLeftPrec(m.multigrid.preconditioner());
  } else if (m.options.matrix_free) {
    if (preconditioner != "None") problem->setLeftPrec(Teuchos::rcp(new BlockJacobi(m)));
  } else if (preconditioner != "None") {
    Teuchos::ParameterList pp;
    std::string type = "RILUK";
    if (preconditioner == "Jacobi") {
      type = "RELAXATION";
      pp.set("relaxation: type", "Jacobi");
    }
    // A factorization can fail on one rank only (a zero pivot of its local block): the ranks
    // agree on the outcome before anyone enters the Krylov solve's collectives.
    std::string failure;
    try {
      prec = Ifpack2::Factory::create<RowMatrix>(type, m.matrix);
      prec->setParameters(pp);
      prec->initialize();
      prec->compute();
    } catch (const std::exception& e) {
      failure = e.what();
    }
    int mine = failure.empty() ? 0 : 1, any = 0;
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, m.scene->comm);
    if (any) throw std::runtime_error(failure.empty() ? preconditioner + " failed on another rank" : failure);
    problem->setLeftPrec(prec);
  }
  if (!problem->setProblem()) throw RunError("the linear system of the implicit solver could not be set up");
  auto params = Teuchos::rcp(new Teuchos::ParameterList);
  const long long rows = static_cast<long long>(m.map->getGlobalNumElements());
  params->set("Maximum Iterations", max_iterations(m));
  params->set("Convergence Tolerance", tolerance);
  if (m.options.method == "GMRES") params->set("Num Blocks", static_cast<int>(std::min<long long>(rows, 300)));
  Belos::SolverFactory<double, MV, OP> factory;
  auto solver = factory.create(m.options.method, params);
  solver->setProblem(problem);
  LinearSolveResult result;
  result.converged = solver->solve() == Belos::Converged;
  result.iterations = solver->getNumIters();
  return result;
}

ImplicitSystem::ImplicitSystem(Scene& s, const LinearSolverOptions& options) : impl_(new Impl) {
  Impl& m = *impl_;
  m.options = options;
  bool all_analytic = true;
  for (const auto& b : s.blocks) all_analytic = all_analytic && b.material->has_tangent();
  // Peridigm differentiates any material numerically; matrix-free, so does Kerf when a material
  // has no analytic tangent. An assembled tangent needs the analytic one.
  if (!all_analytic && !m.options.finite_difference) {
    if (!m.options.matrix_free)
      throw RunError("a material of this deck has no analytic tangent: use 'Kerf Tangent' = 'Matrix-Free' or 'Finite Difference'");
    m.options.finite_difference = true;
  }
  m.analytic_diagonal = all_analytic;
  m.comm = Teuchos::rcp(new Teuchos::MpiComm<int>(s.comm));
  m.num_owned = s.dec.num_owned;
  m.point_gid.assign(s.dec.cloud_index.begin(), s.dec.cloud_index.end());
  std::vector<long long> dofs(3 * static_cast<size_t>(m.num_owned));
  for (int i = 0; i < m.num_owned; ++i)
    for (int d = 0; d < 3; ++d) dofs[3 * i + d] = 3 * m.point_gid[i] + d;
  const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  m.map = Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const long long>(dofs), 0, m.comm));
  m.scene = &s;
  if (m.options.finite_difference) m.options.matrix_free = true;
  if (m.options.matrix_free) {
    if (m.options.preconditioner == "RILUK" || m.options.preconditioner == "Stratimikos")
      throw RunError("the " + m.options.preconditioner + " preconditioner needs the assembled tangent ('Kerf Tangent' = 'Assembled')");
    if (m.options.preconditioner == "MueLu" && m.options.finite_difference)
      throw RunError("the MueLu preconditioner of the matrix-free tangent needs every material's analytic tangent "
                     "(its bond stiffness is scaled by their diagonal blocks)");
    m.fixed.assign(3 * static_cast<size_t>(m.num_owned), 0);
    m.mass.assign(3 * static_cast<size_t>(m.num_owned), 0.0);
    m.block_inverse.assign(9 * static_cast<size_t>(m.num_owned), 0.0);
    m.w.assign(3 * static_cast<size_t>(s.dec.num_local), 0.0);
    m.out.assign(3 * static_cast<size_t>(s.dec.num_local), 0.0);
    m.y0.assign(3 * static_cast<size_t>(m.num_owned), 0.0);
    m.f0.assign(3 * static_cast<size_t>(m.num_owned), 0.0);
    m.bond_stiffness = m.options.preconditioner == "MueLu";
    if (!m.bond_stiffness) return;
  }

  // Rows of ghost points go to their owners: an owned row is allocated for the sum of what every
  // rank holds for it (an upper bound of their union; the unused room is freed at fillComplete).
  if (m.bond_stiffness) m.kept_bonds = short_bonds(s);
  const auto rows = m.bond_stiffness ? bond_sparsity(s, m.kept_bonds) : point_sparsity(s);
  std::vector<double> count(s.dec.num_local);
  for (int a = 0; a < s.dec.num_local; ++a) count[a] = static_cast<double>(rows[a].size());
  if (s.halo) s.halo->sum_into_owners(count.data(), 1);
  std::vector<size_t> per_row(3 * static_cast<size_t>(m.num_owned));
  for (int i = 0; i < m.num_owned; ++i)
    for (int d = 0; d < 3; ++d) per_row[3 * i + d] = 3 * static_cast<size_t>(count[i]);
  auto graph = Teuchos::rcp(new Graph(m.map, Teuchos::ArrayView<const size_t>(per_row)));
  std::vector<long long> cols;
  for (int a = 0; a < s.dec.num_local; ++a) {
    cols.clear();
    for (int c : rows[a])
      for (int k = 0; k < 3; ++k) cols.push_back(3 * m.point_gid[c] + k);
    for (int d = 0; d < 3; ++d)
      graph->insertGlobalIndices(3 * m.point_gid[a] + d, Teuchos::ArrayView<const long long>(cols));
  }
  graph->fillComplete(m.map, m.map);
  m.blocks = std::make_unique<PointBlocks>(rows);
  m.matrix = Teuchos::rcp(new Matrix(graph));
  m.matrix->fillComplete(m.map, m.map);
  m.prescribed.assign(3 * static_cast<size_t>(s.dec.num_local), 0.0);
  const auto col_map = m.matrix->getColMap();
  m.col_lid.resize(3 * static_cast<size_t>(s.dec.num_local));
  for (int a = 0; a < s.dec.num_local; ++a)
    for (int d = 0; d < 3; ++d) m.col_lid[3 * a + d] = col_map->getLocalElement(3 * m.point_gid[a] + d);
  if (m.bond_stiffness) return;
  if (m.options.preconditioner == "MueLu")
    m.stratimikos = std::make_unique<StratimikosSolver>(stratimikos_muelu_list(m.options.method, global_rows()));
  else if (m.options.preconditioner == "Stratimikos")
    m.stratimikos = std::make_unique<StratimikosSolver>(*m.options.stratimikos);
}

ImplicitSystem::~ImplicitSystem() = default;

void ImplicitSystem::assemble(Scene& s, const char* prescribed, const double* diagonal) {
  Impl& m = *impl_;
  if (m.options.matrix_free) {
    // Only the diagonal blocks are formed: K_ii = -V_i (d f/d y)_ii (+ the mass term), with the
    // prescribed components' rows and columns replaced by the identity, then inverted.
    const int n3 = 3 * m.num_owned;
    std::copy(prescribed, prescribed + n3, m.fixed.begin());
    for (int k = 0; k < n3; ++k) m.mass[k] = diagonal ? diagonal[k] : 0.0;
    if (m.options.finite_difference) {
      const double* y = s.fields.get(field::current_position);
      const double* f = s.fields.get(field::force_density);
      std::copy(y, y + n3, m.y0.begin());
      std::copy(f, f + n3, m.f0.begin());
    }
    // The diagonal blocks: the materials' own (their absence leaves only the mass term, or the
    // identity, to precondition with).
    std::vector<double> blocks(9 * static_cast<size_t>(s.dec.num_local), 0.0);
    if (!m.options.finite_difference)
      for (auto& b : s.blocks) b.material->linearize(s.context(b));
    if (m.analytic_diagonal)
      for (auto& b : s.blocks) b.material->add_tangent_diagonal(s.context(b), blocks.data());
    if (s.halo) s.halo->sum_into_owners(blocks.data(), 9);
    const double* vol = s.fields.get(field::volume);
    for (int i = 0; i < m.num_owned; ++i) {
      double B[9];
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) {
          const bool fixed = prescribed[3 * i + r] || prescribed[3 * i + k];
          B[3 * r + k] = fixed ? (r == k ? 1.0 : 0.0) : -vol[i] * blocks[9 * i + 3 * r + k] + (r == k ? m.mass[3 * i + r] : 0.0);
        }
      const double det = mat3::invert(B, m.block_inverse.data() + 9 * i);
      if (!(std::abs(det) > 0.0) || !std::isfinite(det)) {
        // A point without bonds: no stiffness to precondition with; leave it unscaled.
        std::fill(m.block_inverse.begin() + 9 * i, m.block_inverse.begin() + 9 * i + 9, 0.0);
        for (int r = 0; r < 3; ++r) m.block_inverse[9 * i + 4 * r] = 1.0;
      }
    }
    if (!m.bond_stiffness) return;
    std::vector<double> material_trace(m.num_owned);  // each point's diagonal stiffness, -V_i tr (d f/d y)_ii
    for (int i = 0; i < m.num_owned; ++i) material_trace[i] = -vol[i] * mat3::trace(blocks.data() + 9 * i);
    if (!bond_stiffness_changed(m, s, material_trace, prescribed, diagonal)) return;
    add_bond_stiffness(s, m.kept_bonds, material_trace, *m.blocks);
    m.multigrid_stale = true;
  }
  std::fill(m.prescribed.begin(), m.prescribed.end(), 0.0);
  for (int k = 0; k < 3 * m.num_owned; ++k) m.prescribed[k] = prescribed[k] ? 1.0 : 0.0;
  if (s.halo) s.halo->import(m.prescribed.data(), 3);
  if (!m.bond_stiffness) {
    // Positions of ghosts (and any halo state of the models) as the last force evaluation left them.
    std::fill(m.blocks->values.begin(), m.blocks->values.end(), 0.0);
    BlockSink sink(*m.blocks, s.fields.get(field::volume));
    for (auto& b : s.blocks) b.material->add_tangent(s.context(b), sink);
  }
  m.matrix->resumeFill();
  m.matrix->setAllToScalar(0.0);
  flush_blocks(*m.blocks, *m.matrix, m.point_gid.data(), m.col_lid.data(), m.num_owned, m.prescribed.data());
  for (int k = 0; k < 3 * m.num_owned; ++k) {
    const double value = prescribed[k] ? 1.0 : diagonal ? diagonal[k] : 0.0;
    if (value == 0.0) continue;
    const int lid = m.col_lid[k];
    m.matrix->sumIntoLocalValues(k, Teuchos::ArrayView<const int>(&lid, 1), Teuchos::ArrayView<const double>(&value, 1));
  }
  m.matrix->fillComplete(m.map, m.map);
  if (m.stratimikos) m.stratimikos->matrix_changed();
}

LinearSolveResult ImplicitSystem::solve(const double* rhs, double* x, double tolerance) {
  Impl& m = *impl_;
  if (!(tolerance > 0.0)) tolerance = m.options.tolerance;
  const size_t n = 3 * static_cast<size_t>(m.num_owned);
  auto b = Teuchos::rcp(new MV(m.map, 1));
  auto sol = Teuchos::rcp(new MV(m.map, 1));
  {
    auto bv = b->getDataNonConst(0);
    for (size_t k = 0; k < n; ++k) bv[k] = rhs[k];
  }
  sol->putScalar(0.0);
  LinearSolveResult result;
  // A breakdown (CG meeting a non-positive curvature, a bad pivot in the factorization, a
  // multigrid setup that fails) is retried with the next, more robust preconditioner (ILU(0) of
  // a peridynamic stiffness need not be positive definite; Jacobi of an SPD matrix is): RILUK,
  // MueLu or the Stratimikos list, then Jacobi, then None. If every one fails, the solve failed
  // and the nonlinear solver cuts the load step.
  std::vector<std::string> chain{m.options.preconditioner};
  for (const char* p : {"Jacobi", "None"})
    if (std::find(chain.begin(), chain.end(), p) == chain.end() && chain.back() != "None") chain.push_back(p);
  std::string notes;
  for (const auto& p : chain) {
    sol->putScalar(0.0);
    try {
      const int before = result.iterations;
      result = solve_with(m, p, tolerance, b, sol);
      result.iterations += before;
    } catch (const std::exception& e) {
      result.converged = false;
      result.message = e.what();
    }
    if (result.converged) {
      // Later solves of this run start from the one that worked; the log says why it changed.
      int rank = 0;
      MPI_Comm_rank(m.scene->comm, &rank);
      if (p != m.options.preconditioner && rank == 0)
        std::fprintf(stderr, "warning: the linear solves continue with the %s preconditioner (%s)\n", p.c_str(), notes.c_str());
      m.options.preconditioner = p;
      break;
    }
    notes += (notes.empty() ? "" : "; ") + p + ": " + (result.message.empty() ? "not converged" : gist(result.message));
  }
  if (!result.converged) result.message = notes;
  auto sv = sol->getData(0);
  for (size_t k = 0; k < n; ++k) x[k] = sv[k];
  return result;
}

bool ImplicitSystem::finite_difference() const { return impl_->options.finite_difference; }
long long ImplicitSystem::global_rows() const { return static_cast<long long>(impl_->map->getGlobalNumElements()); }
long long ImplicitSystem::global_nonzeros() const {
  return impl_->matrix.is_null() ? 0 : static_cast<long long>(impl_->matrix->getGlobalNumEntries());
}

void ImplicitSystem::apply(const double* x, double* y) const {
  const Impl& m = *impl_;
  const size_t n = 3 * static_cast<size_t>(m.num_owned);
  MV xv(m.map, 1), yv(m.map, 1);
  {
    auto d = xv.getDataNonConst(0);
    for (size_t k = 0; k < n; ++k) d[k] = x[k];
  }
  if (m.options.matrix_free) TangentOperator(const_cast<Impl&>(m)).apply(xv, yv, Teuchos::NO_TRANS, 1.0, 0.0);
  else m.matrix->apply(xv, yv);
  auto d = yv.getData(0);
  for (size_t k = 0; k < n; ++k) y[k] = d[k];
}

bool ImplicitSystem::precondition(const double* x, double* y) const {
  const Impl& m = *impl_;
  if (!m.options.matrix_free) return false;
  for (int i = 0; i < m.num_owned; ++i) mat3::apply(m.block_inverse.data() + 9 * i, x + 3 * i, y + 3 * i);
  return true;
}

}  // namespace kerf
