// kerf-check: checks a Kerf output file against a physical expectation that does not come from
// Kerf itself (an analytic solution or a conservation law), so that a gold file is only accepted
// once it is right, and stays right.
//
//   kerf-check oscillator FILE ID1 ID2 OMEGA V0 TOL
//       two points released with velocities +V0/-V0 along x: their separation change follows
//       -(2 V0 / OMEGA) sin(OMEGA t); the worst error over all records, relative to the
//       amplitude, must be below TOL.
//   kerf-check damped-oscillator FILE ID1 ID2 OMEGA V0 ETA DT TOL RATE_TOL
//       the same pair under Verlet's Numerical Damping ETA at time step DT: the velocity loses the
//       fraction ETA per step, i.e. viscous damping x'' + c x' + OMEGA^2 x = 0 with
//       c = -ln(1 - ETA)/DT, so the separation change follows -(2 V0 / w_d) e^(-c t/2) sin(w_d t),
//       w_d = sqrt(OMEGA^2 - c^2/4): the worst error over all records, relative to the initial
//       amplitude 2 V0 / OMEGA, must be below TOL; and the decay rate measured from the envelope
//       sqrt(s^2 + ((s' + c s/2)/w_d)^2) (s' from VelocityX) between the first and the last
//       record must be within RATE_TOL (relative) of c.
//   kerf-check energy FILE TOL
//       Global_Kinetic_Energy + Global_Strain_Energy stays within TOL (relative) of its first value.
//   kerf-check field FILE VARIABLE EXPECTED TOL [ID ... | block=B]
//       the element VARIABLE at the last record, at the given ids (all when none; every element
//       of Exodus block B with block=B), is within TOL (relative) of EXPECTED.
//   kerf-check global FILE VARIABLE RECORD EXPECTED TOL
//       the global VARIABLE at RECORD (0 = first; -1 = last) is within TOL (relative) of EXPECTED.
//   kerf-check nodal-max FILE VARIABLE XMIN XMAX BOUND
//       |VARIABLE| (a nodal variable, e.g. DisplacementX) stays at or below BOUND at every record
//       for every node with XMIN <= x <= XMAX.
//   kerf-check separated FILE BLOCK_A BLOCK_B GAP
//       contact held: at every record no point of Exodus block A comes closer than GAP to a point
//       of block B (current positions x + u), and A's centroid stays on the -x side of B's.
// Exit 0 when the expectation holds, 1 when it does not, 2 on bad input.
#include "exodus_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using kerf::diff::ExodusData;
using kerf::diff::Variable;

const Variable* find(const std::vector<Variable>& vars, const std::string& name) {
  for (const auto& v : vars)
    if (v.name == name) return &v;
  return nullptr;
}

long index_of(const std::vector<int64_t>& ids, int64_t id) {
  for (size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == id) return static_cast<long>(k);
  return -1;
}

int oscillator(const ExodusData& d, int64_t id1, int64_t id2, double omega, double v0, double tol) {
  const Variable* ux = find(d.nodal, "DisplacementX");
  long a = index_of(d.node_ids, id1), b = index_of(d.node_ids, id2);
  if (!ux || a < 0 || b < 0) {
    std::fprintf(stderr, "kerf-check: need DisplacementX and nodes %lld, %lld\n", (long long)id1, (long long)id2);
    return 2;
  }
  const double amplitude = 2.0 * v0 / omega;
  double worst = 0;
  for (size_t s = 0; s < d.times.size(); ++s) {
    const double separation = ux->values[s][b] - ux->values[s][a];
    const double expected = -amplitude * std::sin(omega * d.times[s]);
    worst = std::max(worst, std::fabs(separation - expected) / amplitude);
  }
  std::printf("oscillator: worst error %.3e of the amplitude %.6e over %zu records (tolerance %.1e)\n", worst,
              amplitude, d.times.size(), tol);
  return worst <= tol ? 0 : 1;
}

int damped_oscillator(const ExodusData& d, int64_t id1, int64_t id2, double omega, double v0, double eta, double dt,
                      double tol, double rate_tol) {
  const Variable* ux = find(d.nodal, "DisplacementX");
  const Variable* vx = find(d.nodal, "VelocityX");
  long a = index_of(d.node_ids, id1), b = index_of(d.node_ids, id2);
  if (!ux || !vx || a < 0 || b < 0 || d.times.size() < 2 || !(eta > 0 && eta < 1)) {
    std::fprintf(stderr, "kerf-check: need DisplacementX, VelocityX, nodes %lld, %lld, two records, 0 < ETA < 1\n",
                 (long long)id1, (long long)id2);
    return 2;
  }
  const double c = -std::log1p(-eta) / dt;
  if (!(c < 2 * omega)) {
    std::fprintf(stderr, "kerf-check: c = %.6e 1/s is not below 2 OMEGA (not underdamped)\n", c);
    return 2;
  }
  const double wd = std::sqrt(omega * omega - 0.25 * c * c);
  const double amplitude = 2.0 * v0 / omega;
  double worst = 0;
  for (size_t s = 0; s < d.times.size(); ++s) {
    const double separation = ux->values[s][b] - ux->values[s][a];
    const double expected = -(2.0 * v0 / wd) * std::exp(-0.5 * c * d.times[s]) * std::sin(wd * d.times[s]);
    worst = std::max(worst, std::fabs(separation - expected) / amplitude);
  }
  auto envelope = [&](size_t s) {
    const double x = ux->values[s][b] - ux->values[s][a], v = vx->values[s][b] - vx->values[s][a];
    const double q = (v + 0.5 * c * x) / wd;
    return std::sqrt(x * x + q * q);
  };
  const size_t last = d.times.size() - 1;
  const double measured = -2.0 * std::log(envelope(last) / envelope(0)) / (d.times[last] - d.times[0]);
  const double rate_error = std::fabs(measured / c - 1.0);
  std::printf("damped oscillator: c = %.6e 1/s (eta %.3e per step), amplitude %.6e -> %.6e at t = %.4e s; worst error "
              "%.3e of the amplitude over %zu records (tolerance %.1e); decay rate from the envelope %.6e 1/s, "
              "relative error %.3e (tolerance %.1e)\n",
              c, eta, envelope(0), envelope(last), d.times[last], worst, d.times.size(), tol, measured, rate_error,
              rate_tol);
  return worst <= tol && rate_error <= rate_tol ? 0 : 1;
}

int energy(const ExodusData& d, double tol) {
  const Variable* ke = find(d.global, "Global_Kinetic_Energy");
  const Variable* se = find(d.global, "Global_Strain_Energy");
  if (!ke || !se || d.times.empty()) {
    std::fprintf(stderr, "kerf-check: need Global_Kinetic_Energy and Global_Strain_Energy\n");
    return 2;
  }
  const double e0 = ke->values[0][0] + se->values[0][0];
  double worst = 0;
  for (size_t s = 0; s < d.times.size(); ++s)
    worst = std::max(worst, std::fabs(ke->values[s][0] + se->values[s][0] - e0) / std::fabs(e0));
  std::printf("energy: initial %.6e J, worst relative drift %.3e over %zu records (tolerance %.1e)\n", e0, worst,
              d.times.size(), tol);
  return worst <= tol ? 0 : 1;
}

int field(const ExodusData& d, const std::string& name, double expected, double tol, std::vector<int64_t> ids) {
  const Variable* v = find(d.element, name);
  if (!v || d.times.empty()) {
    std::fprintf(stderr, "kerf-check: no element variable %s\n", name.c_str());
    return 2;
  }
  const auto& last = v->values.back();
  double worst = 0;
  size_t checked = 0;
  for (size_t k = 0; k < last.size(); ++k) {
    if (!ids.empty() && std::find(ids.begin(), ids.end(), d.element_ids[k]) == ids.end()) continue;
    worst = std::max(worst, std::fabs(last[k] - expected) / std::fabs(expected));
    ++checked;
  }
  std::printf("field %s: %zu values, worst relative difference %.3e from %.6e (tolerance %.1e)\n", name.c_str(),
              checked, worst, expected, tol);
  return checked > 0 && worst <= tol ? 0 : 1;
}

int global(const ExodusData& d, const std::string& name, long record, double expected, double tol) {
  const Variable* v = find(d.global, name);
  if (!v || d.times.empty()) {
    std::fprintf(stderr, "kerf-check: no global variable %s\n", name.c_str());
    return 2;
  }
  const size_t r = record < 0 ? d.times.size() - 1 : static_cast<size_t>(record);
  if (r >= d.times.size()) {
    std::fprintf(stderr, "kerf-check: record %ld of %zu\n", record, d.times.size());
    return 2;
  }
  const double value = v->values[r][0], diff = std::fabs(value - expected) / std::fabs(expected);
  std::printf("global %s at record %zu: %.10e, expected %.10e, relative difference %.3e (tolerance %.1e)\n",
              name.c_str(), r, value, expected, diff, tol);
  return diff <= tol ? 0 : 1;
}

int nodal_max(const ExodusData& d, const std::string& name, double xmin, double xmax, double bound) {
  const Variable* v = find(d.nodal, name);
  if (!v || d.coordinates.empty()) {
    std::fprintf(stderr, "kerf-check: no nodal variable %s\n", name.c_str());
    return 2;
  }
  double worst = 0;
  size_t nodes = 0;
  for (size_t n = 0; n < d.node_ids.size(); ++n) {
    const double x = d.coordinates[0][n];
    if (x < xmin || x > xmax) continue;
    ++nodes;
    for (const auto& step : v->values) worst = std::max(worst, std::fabs(step[n]));
  }
  std::printf("nodal-max %s over %zu nodes in %g <= x <= %g: %.3e (bound %.1e)\n", name.c_str(), nodes, xmin, xmax,
              worst, bound);
  return nodes > 0 && worst <= bound ? 0 : 1;
}

int separated(const ExodusData& d, int64_t block_a, int64_t block_b, double gap) {
  const Variable* u[3] = {find(d.nodal, "DisplacementX"), find(d.nodal, "DisplacementY"), find(d.nodal, "DisplacementZ")};
  if (!u[0] || !u[1] || !u[2]) {
    std::fprintf(stderr, "kerf-check: need Displacement\n");
    return 2;
  }
  std::vector<size_t> a, b;  // node index = element index (one SPHERE element per node)
  size_t first = 0;
  for (const auto& blk : d.blocks) {
    for (int64_t e = 0; e < blk.num_elements; ++e) {
      if (blk.id == block_a) a.push_back(first + e);
      if (blk.id == block_b) b.push_back(first + e);
    }
    first += blk.num_elements;
  }
  if (a.empty() || b.empty()) {
    std::fprintf(stderr, "kerf-check: blocks %lld and %lld need points\n", (long long)block_a, (long long)block_b);
    return 2;
  }
  double closest = INFINITY;
  bool order_kept = true;
  for (size_t s = 0; s < d.times.size(); ++s) {
    auto y = [&](size_t n, int k) { return d.coordinates[k][n] + u[k]->values[s][n]; };
    double ca = 0, cb = 0;
    for (size_t i : a) ca += y(i, 0) / a.size();
    for (size_t j : b) cb += y(j, 0) / b.size();
    order_kept = order_kept && ca < cb;
    for (size_t i : a)
      for (size_t j : b) {
        const double e0 = y(j, 0) - y(i, 0), e1 = y(j, 1) - y(i, 1), e2 = y(j, 2) - y(i, 2);
        closest = std::min(closest, std::sqrt(e0 * e0 + e1 * e1 + e2 * e2));
      }
  }
  std::printf("separated: closest approach of blocks %lld and %lld %.4e over %zu records (must stay >= %.4e); "
              "centroids %s\n",
              (long long)block_a, (long long)block_b, closest, d.times.size(), gap, order_kept ? "in order" : "passed each other");
  return closest >= gap && order_kept ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: kerf-check oscillator|damped-oscillator|energy|field|global|nodal-max|separated FILE ...\n");
    return 2;
  }
  const std::string what = argv[1];
  ExodusData d;
  try {
    d = kerf::diff::read_exodus(argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kerf-check: %s\n", e.what());
    return 2;
  }
  if (what == "oscillator" && argc == 8)
    return oscillator(d, std::atoll(argv[3]), std::atoll(argv[4]), std::atof(argv[5]), std::atof(argv[6]),
                      std::atof(argv[7]));
  if (what == "damped-oscillator" && argc == 11)
    return damped_oscillator(d, std::atoll(argv[3]), std::atoll(argv[4]), std::atof(argv[5]), std::atof(argv[6]),
                             std::atof(argv[7]), std::atof(argv[8]), std::atof(argv[9]), std::atof(argv[10]));
  if (what == "energy" && argc == 4) return energy(d, std::atof(argv[3]));
  if (what == "field" && argc >= 6) {
    std::vector<int64_t> ids;
    for (int k = 6; k < argc; ++k) {
      const std::string a = argv[k];
      if (a.rfind("block=", 0) == 0) {
        // Every element of one Exodus block, by position in the element order.
        const int64_t wanted = std::atoll(a.c_str() + 6);
        size_t first = 0;
        bool found = false;
        for (const auto& b : d.blocks) {
          if (b.id == wanted) {
            for (int64_t e = 0; e < b.num_elements; ++e) ids.push_back(d.element_ids[first + e]);
            found = true;
          }
          first += b.num_elements;
        }
        if (!found) {
          std::fprintf(stderr, "kerf-check: no element block %lld\n", (long long)wanted);
          return 2;
        }
      } else {
        ids.push_back(std::atoll(argv[k]));
      }
    }
    return field(d, argv[3], std::atof(argv[4]), std::atof(argv[5]), ids);
  }
  if (what == "global" && argc == 7)
    return global(d, argv[3], std::atol(argv[4]), std::atof(argv[5]), std::atof(argv[6]));
  if (what == "separated" && argc == 6)
    return separated(d, std::atoll(argv[3]), std::atoll(argv[4]), std::atof(argv[5]));
  if (what == "nodal-max" && argc == 7) return nodal_max(d, argv[3], std::atof(argv[4]), std::atof(argv[5]), std::atof(argv[6]));
  std::fprintf(stderr, "kerf-check: bad arguments for '%s'\n", what.c_str());
  return 2;
}
