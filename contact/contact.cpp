#include "contact/contact.hpp"

#include "core/errors.hpp"
#include "core/halo.hpp"
#include "solvers/scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace kerf {

namespace {

const std::string kContactForce = "Contact_Force_Density";

// Points binned into cubic cells of side `cell` (the search radius) over their bounding box,
// storing only the occupied cells: fragments thrown far from the body stretch the box, and a
// dense grid over it would need either memory for every empty cell or larger cells (in the LCM
// scene fragments fly 2 m above a 6 cm block; a grid capped at 4 cells a point had cells of
// several search radii there). The points of occupied cell c are order[start[c] .. start[c+1]);
// a hash table (open addressing) finds c from the cell's key.
struct CellList {
  double lo[3] = {0, 0, 0};
  double cell = 1;
  long long n[3] = {1, 1, 1};
  std::vector<long long> key_of_cell;  // occupied cells' keys, ascending
  std::vector<int> start, order;
  std::vector<int> table;  // hash slot -> occupied cell, -1 empty
  unsigned long long mask = 0;

  long long coord(double x, int d) const { return static_cast<long long>(std::floor((x - lo[d]) / cell)); }
  long long key(long long i, long long j, long long k) const { return i + n[0] * (j + n[1] * k); }
  size_t slot(long long k) const {
    return static_cast<size_t>((static_cast<unsigned long long>(k) * 0x9E3779B97F4A7C15ULL) >> 20) & mask;
  }
  int find(long long k) const {
    for (size_t h = slot(k);; h = (h + 1) & mask) {
      const int c = table[h];
      if (c < 0 || key_of_cell[c] == k) return c < 0 ? -1 : c;
    }
  }
  void build(const std::vector<double>& pos, double cell_size) {
    const size_t np = pos.size() / 3;
    cell = cell_size;
    double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int d = 0; d < 3; ++d) lo[d] = INFINITY;
    for (size_t p = 0; p < np; ++p)
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], pos[3 * p + d]), hi[d] = std::max(hi[d], pos[3 * p + d]);
    // Keys must fit in 63 bits: only a body spread over more than 2^21 cells a side (19 km at
    // a 9 mm search radius) makes the cells larger.
    for (;;) {
      for (int d = 0; d < 3; ++d) n[d] = np ? coord(hi[d], d) + 1 : 1;
      if (n[0] <= (1LL << 21) && n[1] <= (1LL << 21) && n[2] <= (1LL << 21)) break;
      cell *= 2;
    }
    std::vector<std::pair<long long, int>> keyed(np);
    for (size_t p = 0; p < np; ++p)
      keyed[p] = {key(coord(pos[3 * p], 0), coord(pos[3 * p + 1], 1), coord(pos[3 * p + 2], 2)), static_cast<int>(p)};
    std::sort(keyed.begin(), keyed.end());
    key_of_cell.clear();
    start.clear();
    order.resize(np);
    for (size_t p = 0; p < np; ++p) {
      if (p == 0 || keyed[p].first != keyed[p - 1].first) {
        key_of_cell.push_back(keyed[p].first);
        start.push_back(static_cast<int>(p));
      }
      order[p] = keyed[p].second;
    }
    start.push_back(static_cast<int>(np));
    size_t size = 16;
    while (size < 2 * key_of_cell.size()) size *= 2;
    mask = size - 1;
    table.assign(size, -1);
    for (size_t c = 0; c < key_of_cell.size(); ++c) {
      size_t h = slot(key_of_cell[c]);
      while (table[h] >= 0) h = (h + 1) & mask;
      table[h] = static_cast<int>(c);
    }
  }
  // Calls visit(q) for every point q in the cells within `radius` of x (a superset of the ball).
  template <class F>
  void near(const double* x, double radius, F&& visit) const {
    long long a[3], b[3];
    for (int d = 0; d < 3; ++d)
      a[d] = std::max(0LL, coord(x[d] - radius, d)), b[d] = std::min(n[d] - 1, coord(x[d] + radius, d));
    for (long long k = a[2]; k <= b[2]; ++k)
      for (long long j = a[1]; j <= b[1]; ++j)
        for (long long i = a[0]; i <= b[0]; ++i) {
          const int c = find(key(i, j, k));
          if (c < 0) continue;
          for (int s = start[c]; s < start[c + 1]; ++s) visit(order[s]);
        }
  }
};

}  // namespace

ComponentSpec Contact::spec() {
  return ComponentSpec("Contact", "contact between points that no intact bond joins (Peridigm's Contact list)")
      .required_double("Search Radius", "m",
                       "pairs closer than this are listed; more than the largest Contact Radius (the difference is the "
                       "skin: the list is rebuilt once a point has moved half of it)",
                       0.0, true)
      .optional_int("Search Frequency", 0,
                    "0: rebuild the list only when needed (a point moved half the skin, or a bond that was within the "
                    "search radius broke); N > 0: also every N steps, as Peridigm does (1 gives the brute-force reference)",
                    0)
      .optional_bool("Verbose", false, "accepted for Peridigm decks")
      .optional_bool("Only Listed Interactions", false,
                     "true: only the block pairs of Interactions touch; false (Peridigm): every pair of blocks touches, "
                     "pairs without an interaction with the first model")
      .optional_string("Broken Bonds", "Shield",
                       "Shield (Peridigm): two points once bonded never touch; Touch: after their bond broke they touch "
                       "when pressed closer than their reference distance (crack faces, fragments of one block)",
                       {"Shield", "Touch"})
      .sublist("Models", "contact models by name", true)
      .sublist("Interactions", "which block pairs touch, each with its contact model", true);
}

Contact::Contact(Teuchos::ParameterList& list, const std::string& path, const PointCloud& cloud) {
  spec().check(list, path);
  search_radius_ = get_double(list, "Search Radius", path);
  search_frequency_ = get_int(list, "Search Frequency", path);
  broken_bonds_touch_ = get_string(list, "Broken Bonds", path) == "Touch";
  Teuchos::ParameterList& models = list.sublist("Models");
  const std::string models_path = join_path(path, "Models");
  std::vector<std::string> model_names;
  for (auto it = models.begin(); it != models.end(); ++it) {
    const std::string name = models.name(it), mpath = join_path(models_path, name);
    if (!models.isSublist(name)) throw DeckError(mpath, "expected a parameter list describing one contact model");
    Teuchos::ParameterList& m = models.sublist(name);
    const std::string type = get_string(m, "Contact Model", mpath);
    const auto* entry = Registry<ContactModel>::instance().find(type);
    if (!entry)
      throw DeckError(join_path(mpath, "Contact Model"), "unknown contact model '" + type + "'" +
                                                             did_you_mean_hint(type, Registry<ContactModel>::instance().names()));
    entry->spec().check(m, mpath);
    models_.push_back({name, entry->make(m, mpath)});
    model_names.push_back(name);
  }
  if (models_.empty()) throw DeckError(models_path, "no contact model defined");
  double largest = 0;
  for (const auto& m : models_) largest = std::max(largest, m.model->contact_radius());
  if (!(search_radius_ > largest))
    throw DeckError(join_path(path, "Search Radius"),
                    "value " + format_number(search_radius_) + " must be larger than the largest Contact Radius " +
                        format_number(largest) + " (the difference is the skin of the contact search)");
  skin_ = search_radius_ - largest;

  num_blocks_ = static_cast<int>(cloud.block_names.size());
  interaction_.assign(static_cast<size_t>(num_blocks_) * num_blocks_, -1);
  participates_.assign(num_blocks_, 0);
  Teuchos::ParameterList& inter = list.sublist("Interactions");
  const std::string ipath = join_path(path, "Interactions");
  auto model_of = [&](Teuchos::ParameterList& l, const std::string& p) {
    const std::string name = get_string(l, "Contact Model", p);
    for (size_t k = 0; k < models_.size(); ++k)
      if (models_[k].name == name) return static_cast<int>(k);
    throw DeckError(join_path(p, "Contact Model"), "no contact model named '" + name + "' in Models" +
                                                       did_you_mean_hint(name, model_names));
  };
  auto set = [&](int a, int b, int m) {
    interaction_[a * num_blocks_ + b] = interaction_[b * num_blocks_ + a] = m;
    participates_[a] = participates_[b] = 1;
  };
  // General and self contact first, so that a named pair overrides them.
  const ComponentSpec general = ComponentSpec("Interaction", "an interaction for all block pairs")
                                    .required_string("Contact Model", "a contact model name from Models");
  for (const char* which : {"General Contact", "Self Contact"}) {
    if (!inter.isSublist(which)) continue;
    const std::string p = join_path(ipath, which);
    general.check(inter.sublist(which), p);
    const int m = model_of(inter.sublist(which), p);
    for (int a = 0; a < num_blocks_; ++a)
      for (int b = 0; b < num_blocks_; ++b)
        if ((a != b) == (std::string(which) == "General Contact")) set(a, b, m);
  }
  const ComponentSpec pair = ComponentSpec("Interaction", "an interaction between two blocks")
                                 .required_string("First Block", "a mesh block name")
                                 .required_string("Second Block", "a mesh block name (the same for self contact)")
                                 .required_string("Contact Model", "a contact model name from Models");
  std::vector<int> named(static_cast<size_t>(num_blocks_) * num_blocks_, 0);
  for (auto it = inter.begin(); it != inter.end(); ++it) {
    const std::string name = inter.name(it), p = join_path(ipath, name);
    if (name == "General Contact" || name == "Self Contact") continue;
    if (!inter.isSublist(name)) throw DeckError(p, "expected an interaction list (First Block, Second Block, Contact Model)");
    Teuchos::ParameterList& l = inter.sublist(name);
    pair.check(l, p);
    int ab[2];
    const char* keys[2] = {"First Block", "Second Block"};
    for (int k = 0; k < 2; ++k) {
      const std::string b = get_string(l, keys[k], p);
      ab[k] = cloud.block_index(b);
      if (ab[k] < 0)
        throw DeckError(join_path(p, keys[k]), "the mesh has no block '" + b + "'" + did_you_mean_hint(b, cloud.block_names));
    }
    if (named[ab[0] * num_blocks_ + ab[1]]++)
      throw DeckError(p, "a second interaction for the blocks '" + cloud.block_names[ab[0]] + "' and '" +
                             cloud.block_names[ab[1]] + "'");
    named[ab[1] * num_blocks_ + ab[0]] = 1;
    set(ab[0], ab[1], model_of(l, p));
  }
  // Peridigm's contact acts between every pair of blocks with its first model, whatever the
  // interactions say; listed interactions keep their own models.
  if (!get_bool(list, "Only Listed Interactions", path))
    for (int a = 0; a < num_blocks_; ++a)
      for (int b = 0; b < num_blocks_; ++b)
        if (interaction_[a * num_blocks_ + b] < 0) set(a, b, 0);
}

Contact::~Contact() = default;

void Contact::bind(Scene& s) {
  num_owned_ = s.dec.num_owned;
  owned_cloud_.assign(s.dec.cloud_index.begin(), s.dec.cloud_index.begin() + num_owned_);
  y_at_build_.assign(3 * static_cast<size_t>(num_owned_), 0.0);
}

long long Contact::cloud_of_local(int local) const {
  return local < num_owned_ ? owned_cloud_[local] : ghost_cloud_[local - num_owned_];
}

int Contact::pair_state_width() const {
  int width = 0;
  for (const auto& m : models_) width = std::max(width, m.model->pair_state_size());
  return width;
}

void Contact::pair_states(std::vector<int>& model, std::vector<long long>& points, std::vector<double>& state) const {
  model.clear(), points.clear(), state.clear();
  const size_t width = static_cast<size_t>(pair_state_width());
  for (size_t m = 0; m < models_.size(); ++m) {
    const size_t size = static_cast<size_t>(models_[m].model->pair_state_size());
    if (size == 0) continue;
    // Before the first build of a resumed run the histories are still the checkpoint's.
    const bool pending = !built_;
    if (pending && resumed_.empty()) continue;
    const std::vector<int>& offsets = pending ? resumed_[m].offsets : offsets_[m];
    const std::vector<double>& states = pending ? resumed_[m].state : pair_state_[m];
    for (int i = 0; i < num_owned_; ++i)
      for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
        const double* g = states.data() + size * k;
        if (std::all_of(g, g + size, [](double x) { return x == 0.0; })) continue;
        model.push_back(static_cast<int>(m));
        points.push_back(owned_cloud_[i]);
        points.push_back(pending ? resumed_[m].partners[k] : cloud_of_local(partners_[m][k]));
        state.insert(state.end(), g, g + size);
        state.insert(state.end(), width - size, 0.0);
      }
  }
}

void Contact::resume_pair_states(const std::vector<int>& model, const std::vector<long long>& points,
                                 const std::vector<double>& state) {
  const size_t width = static_cast<size_t>(pair_state_width());
  std::unordered_map<long long, int> local;
  for (int i = 0; i < num_owned_; ++i) local[owned_cloud_[i]] = i;
  resumed_.assign(models_.size(), {});
  for (auto& h : resumed_) h.offsets.assign(num_owned_ + 1, 0);
  // This rank's records, in file order (by model, point, partner: each point's partners ascend),
  // each placed in its point's slot of the local order.
  std::vector<std::pair<size_t, int>> mine;  // (record, local point)
  for (size_t r = 0; r < model.size(); ++r) {
    const auto it = local.find(points[2 * r]);
    if (it == local.end()) continue;
    mine.emplace_back(r, it->second);
    ++resumed_[model[r]].offsets[it->second + 1];
  }
  std::vector<std::vector<int>> next(models_.size());
  for (size_t m = 0; m < models_.size(); ++m) {
    PairHistory& h = resumed_[m];
    std::partial_sum(h.offsets.begin(), h.offsets.end(), h.offsets.begin());
    h.partners.resize(h.offsets.back());
    h.state.resize(h.offsets.back() * static_cast<size_t>(models_[m].model->pair_state_size()));
    next[m].assign(h.offsets.begin(), h.offsets.end() - 1);
  }
  for (const auto& [r, i] : mine) {
    PairHistory& h = resumed_[model[r]];
    const size_t size = static_cast<size_t>(models_[model[r]].model->pair_state_size());
    const int k = next[model[r]][i]++;
    h.partners[k] = points[2 * r + 1];
    std::copy(state.begin() + width * r, state.begin() + width * r + size, h.state.begin() + size * k);
  }
}

void Contact::rebuild(Scene& s) {
  const auto start = std::chrono::steady_clock::now();
  const PointCloud& cloud = s.cloud;
  const double* y = s.fields.get(field::current_position);
  const int owned = s.dec.num_owned;
  const size_t nm = models_.size();
  // The pair histories to carry over below: the old lists' (their partners as cloud indices,
  // since the ghosts' local indices change with the build), or at a resumed run's first build
  // the checkpoint's.
  std::vector<PairHistory> carried(nm);
  if (!built_) carried.swap(resumed_);
  for (size_t m = 0; m < nm && built_; ++m)
    if (models_[m].model->pair_state_size() > 0) {
      carried[m].offsets.swap(offsets_[m]);
      carried[m].state.swap(pair_state_[m]);
      for (const int local : partners_[m]) carried[m].partners.push_back(cloud_of_local(local));
    }
  carried.resize(nm);
  // Every rank needs the current positions of the contact points near its own: gathered whole
  // (simple and exact; the cost is one allgather per rebuild).
  std::vector<long long> cloud_of;  // gathered point -> cloud index
  std::vector<double> pos;          // gathered positions
  {
    std::vector<long long> mine_c;
    std::vector<double> mine_y;
    for (int i = 0; i < owned; ++i)
      if (participates_[cloud.block[s.dec.cloud_index[i]]]) {
        mine_c.push_back(s.dec.cloud_index[i]);
        mine_y.insert(mine_y.end(), y + 3 * i, y + 3 * i + 3);
      }
    if (s.num_ranks == 1) {
      cloud_of.swap(mine_c);
      pos.swap(mine_y);
    } else {
      int n = static_cast<int>(mine_c.size());
      std::vector<int> counts(s.num_ranks), displs(s.num_ranks, 0), counts3(s.num_ranks), displs3(s.num_ranks, 0);
      MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, s.comm);
      std::partial_sum(counts.begin(), counts.end() - 1, displs.begin() + 1);
      for (int r = 0; r < s.num_ranks; ++r) counts3[r] = 3 * counts[r], displs3[r] = 3 * displs[r];
      cloud_of.resize(displs.back() + counts.back());
      pos.resize(3 * cloud_of.size());
      MPI_Allgatherv(mine_c.data(), n, MPI_LONG_LONG, cloud_of.data(), counts.data(), displs.data(), MPI_LONG_LONG, s.comm);
      MPI_Allgatherv(mine_y.data(), 3 * n, MPI_DOUBLE, pos.data(), counts3.data(), displs3.data(), MPI_DOUBLE, s.comm);
    }
  }
  CellList cells;
  cells.build(pos, search_radius_);

  // Local index of each gathered point: owned points keep theirs, others become ghosts.
  std::vector<int> local_of_cloud_owned(cloud.size(), -1);
  for (int i = 0; i < owned; ++i) local_of_cloud_owned[s.dec.cloud_index[i]] = i;
  std::vector<int> ghost_of(cloud_of.size(), -1);
  ghost_cloud_.clear();
  // A point's bonds are looked at only when it has candidates (few points do: in a lattice no
  // neighbour is closer than the spacing, more than a search radius of 0.9 dx): marked by
  // partner, an intact bond shields its pair, a broken one (Touch) gives the pair its reach.
  std::vector<int> bond_stamp(cloud.size(), -1), bond_of(cloud.size(), -1);
  const double* x = s.fields.get(field::coordinates);
  const float* damage = s.fields.has_bond_field(field::bond_damage) ? s.fields.bond(field::bond_damage) : nullptr;
  const bool track_breaks = broken_bonds_touch_ && damage;
  const auto& nb = s.dec.bonds;
  const double r2 = search_radius_ * search_radius_;
  offsets_.assign(nm, std::vector<int>(owned + 1, 0));
  partners_.assign(nm, {});
  reach_.assign(nm, {});
  std::vector<std::pair<long long, int>> found;  // (cloud index, gathered index) of one point's candidates
  partners_all_ = 0;
  close_bonds_.clear();
  for (int i = 0; i < owned; ++i) {
    const long long ci = s.dec.cloud_index[i];
    const int bi = cloud.block[ci];
    for (size_t m = 0; m < nm; ++m) offsets_[m][i + 1] = offsets_[m][i];
    if (!participates_[bi]) continue;
    found.clear();
    const double* yi = y + 3 * i;
    cells.near(yi, search_radius_, [&](int q) {
      const long long cq = cloud_of[q];
      if (cq == ci || interaction_[bi * num_blocks_ + cloud.block[cq]] < 0) return;
      const double e0 = pos[3 * q] - yi[0], e1 = pos[3 * q + 1] - yi[1], e2 = pos[3 * q + 2] - yi[2];
      if (e0 * e0 + e1 * e1 + e2 * e2 < r2) found.emplace_back(cq, q);
    });
    if (found.empty()) continue;
    for (int b = nb.offsets[i]; b < nb.offsets[i + 1]; ++b) {
      const long long cj = s.dec.cloud_index[nb.neighbors[b]];
      bond_stamp[cj] = i;
      bond_of[cj] = b;
    }
    std::sort(found.begin(), found.end());  // cloud order: sums independent of the build
    for (const auto& [cq, q] : found) {
      double reach = INFINITY;
      if (bond_stamp[cq] == i) {
        const int b = bond_of[cq];
        if (!track_breaks || damage[b] < 1.0f) {
          if (track_breaks) close_bonds_.push_back(b);  // shielded until it breaks
          continue;
        }
        const int j = nb.neighbors[b];
        const double d0 = x[3 * j] - x[3 * i], d1 = x[3 * j + 1] - x[3 * i + 1], d2 = x[3 * j + 2] - x[3 * i + 2];
        reach = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
      }
      int local = local_of_cloud_owned[cq];
      if (local < 0) {
        if (ghost_of[q] < 0) {
          ghost_of[q] = owned + static_cast<int>(ghost_cloud_.size());
          ghost_cloud_.push_back(cq);
        }
        local = ghost_of[q];
      }
      const int m = interaction_[bi * num_blocks_ + cloud.block[cq]];
      partners_[m].push_back(local);
      reach_[m].push_back(reach);
      ++offsets_[m][i + 1];
      ++partners_all_;
    }
  }

  // Pair state: a pair listed before keeps its state, a new one starts at 0. Both lists hold each
  // point's partners in cloud order, so one merge per point matches them.
  pair_state_.resize(nm);
  for (size_t m = 0; m < nm; ++m) {
    const size_t size = static_cast<size_t>(models_[m].model->pair_state_size());
    pair_state_[m].assign(size * partners_[m].size(), 0.0);
    const PairHistory& old = carried[m];
    if (size == 0 || old.offsets.empty()) continue;
    for (int i = 0; i < owned; ++i) {
      int o = old.offsets[i];
      const int o_end = old.offsets[i + 1];
      for (int k = offsets_[m][i]; k < offsets_[m][i + 1] && o < o_end; ++k) {
        const long long c = cloud_of_local(partners_[m][k]);
        while (o < o_end && old.partners[o] < c) ++o;
        if (o < o_end && old.partners[o] == c)
          std::copy(old.state.begin() + size * o, old.state.begin() + size * (o + 1), pair_state_[m].begin() + size * k);
      }
    }
  }

  const size_t nlocal = owned + ghost_cloud_.size();
  y_.assign(3 * nlocal, 0.0);
  v_.assign(3 * nlocal, 0.0);
  force_.assign(3 * static_cast<size_t>(owned), 0.0);
  volume_.resize(nlocal);
  horizon_.resize(nlocal);
  density_.resize(nlocal);
  const double* h = s.fields.get(field::horizon);
  const double* rho = s.fields.get(field::density);
  for (int i = 0; i < owned; ++i)
    volume_[i] = cloud.volume[s.dec.cloud_index[i]], horizon_[i] = h[i], density_[i] = rho[i];
  for (size_t g = 0; g < ghost_cloud_.size(); ++g) {
    volume_[owned + g] = cloud.volume[ghost_cloud_[g]];
    horizon_[owned + g] = s.horizon_of_cloud[ghost_cloud_[g]];
    density_[owned + g] = s.blocks[cloud.block[ghost_cloud_[g]]].material->density();  // the rule that fills field::density
  }
  if (s.num_ranks > 1) {
    std::vector<long long> gids(s.dec.cloud_index.begin(), s.dec.cloud_index.begin() + owned);
    gids.insert(gids.end(), ghost_cloud_.begin(), ghost_cloud_.end());
    halo_ = std::make_unique<Halo>(s.comm, gids, owned);
  }
  std::copy(y, y + 3 * owned, y_at_build_.begin());
  built_ = true;
  evaluations_since_build_ = 0;
  ++rebuilds_;
  search_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Contact::compute(Scene& s, bool bonds_broke, double dt) {
  const auto start = std::chrono::steady_clock::now();
  const double* y = s.fields.get(field::current_position);
  const double* v = s.fields.get(field::velocity);
  const int owned = s.dec.num_owned;
  // Rebuild when a pair outside the list may reach its contact radius before the next check.
  // Pairs that were farther apart than the search radius at the build cannot while each point
  // stays within half of the skin of its position then; that covers a pair whose bond breaks
  // later too, so with Broken Bonds: Touch only a break of a bond that was shorter than the
  // search radius at the build needs a new list (narrow-coarse LCM scene: one such rebuild where
  // rebuilding at every break made 12,000 more).
  // need[0]: one of close_bonds_ broke; need[1]: first build, Search Frequency or a point moved.
  int need[2] = {0, !built_};
  if (built_ && bonds_broke && broken_bonds_touch_) {
    const float* damage = s.fields.bond(field::bond_damage);
    for (const int b : close_bonds_)
      if (damage[b] >= 1.0f) {
        need[0] = 1;
        break;
      }
  }
  if (built_ && search_frequency_ > 0 && ++evaluations_since_build_ >= search_frequency_) need[1] = 1;
  if (!need[0] && !need[1]) {
    const double limit2 = 0.25 * skin_ * skin_;
    for (int i = 0; i < owned && !need[1]; ++i) {
      const double d0 = y[3 * i] - y_at_build_[3 * i], d1 = y[3 * i + 1] - y_at_build_[3 * i + 1],
                   d2 = y[3 * i + 2] - y_at_build_[3 * i + 2];
      need[1] = d0 * d0 + d1 * d1 + d2 * d2 > limit2;
    }
  }
  if (s.num_ranks > 1) MPI_Allreduce(MPI_IN_PLACE, need, 2, MPI_INT, MPI_MAX, s.comm);
  if (need[0] && !need[1]) ++rebuilds_for_bonds_;
  if (need[0] || need[1]) rebuild(s);

  std::copy(y, y + 3 * owned, y_.begin());
  std::copy(v, v + 3 * owned, v_.begin());
  if (halo_) {
    halo_->import(y_.data(), 3);
    halo_->import(v_.data(), 3);
  }
  std::fill(force_.begin(), force_.end(), 0.0);
  const ContactPoints pts{owned, y_.data(), v_.data(), volume_.data(), horizon_.data(), density_.data()};
  for (size_t m = 0; m < models_.size(); ++m)
    if (!partners_[m].empty())
      models_[m].model->add_force(pts, offsets_[m].data(), partners_[m].data(), reach_[m].data(), dt,
                                  pair_state_[m].data(), force_.data());
  double* fc = s.fields.get(kContactForce);
  std::copy(force_.begin(), force_.end(), fc);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace kerf
