#pragma once
// Contact: the deck's `Contact` list (Peridigm's grammar) and the search that feeds the contact
// models their pairs.
//
// Which pairs: two points that no bond joins (`Broken Bonds: Shield`, Peridigm's rule: a broken
// bond still keeps its points apart) or no intact bond joins (`Broken Bonds: Touch`: the pair
// touches again once pressed closer than its reference distance, so crack faces and fragments of
// one block do not pass through each other), whose blocks interact. `Interactions`:
// `General Contact` between different blocks, `Self Contact` within a block, named `First
// Block`/`Second Block` pairs; each uses its own `Contact Model` (Peridigm uses the first model
// for every pair). Like Peridigm, every other block pair touches too, with the first model,
// unless `Only Listed Interactions` is true.
//
// The search: a Verlet list. Every pair closer than `Search Radius` is listed, from a cell list
// of the current positions; the list is rebuilt only when some point has moved more than half of
// the skin (Search Radius minus the largest Contact Radius) since the last build, or bonds broke.
// Until then every pair that can reach its contact radius is in the list, so the forces do not
// depend on when the list was built. Each point's partners are kept in cloud order, so the
// forces are also the same on any rank count and after a restart. A model's pair history
// (ContactModel::pair_state_size) lives beside the list and moves with its pair when the list is
// rebuilt, so it does not depend on when the list was built either; checkpoints hold it by pair
// (pair_states, resume_pair_states), so a resumed run goes on with it.
#include "contact/contact_model.hpp"
#include "discretization/point_cloud.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>
#include <vector>

namespace kerf {

class Scene;
class Halo;

class Contact {
 public:
  static ComponentSpec spec();
  // Checks the list (models, interactions against the mesh's blocks) and makes the models.
  Contact(Teuchos::ParameterList& list, const std::string& path, const PointCloud& cloud);
  ~Contact();

  // Once the scene is built: the field store has Contact_Force_Density.
  void bind(Scene& scene);
  // Collective. Contact_Force_Density of the owned points at the scene's current y and v.
  // `bonds_broke`: some bond broke since the last call (with Broken Bonds: Touch, the list is
  // rebuilt if one of them was within the search radius at the last build). dt: the explicit
  // step this evaluation advances the models' pair histories by (0: a static evaluation).
  void compute(Scene& scene, bool bonds_broke, double dt);
  // Checkpoints. The most doubles of history any model keeps per pair (0: none keeps any).
  int pair_state_width() const;
  // This rank's listed pairs whose history is not all zero (a new pair's): per record its model,
  // its point and partner as cloud indices (2 per record) and pair_state_width() doubles.
  void pair_states(std::vector<int>& model, std::vector<long long>& points, std::vector<double>& state) const;
  // Before the first list build of a resumed run: records as pair_states gives them, of every
  // rank, in (model, point, partner) order; this rank keeps its own points' and the build hands
  // them to the pairs it lists.
  void resume_pair_states(const std::vector<int>& model, const std::vector<long long>& points,
                          const std::vector<double>& state);

  double search_radius() const { return search_radius_; }
  // Figures for the run summary.
  long long rebuilds() const { return rebuilds_; }
  long long rebuilds_for_bonds() const { return rebuilds_for_bonds_; }
  double seconds() const { return seconds_; }
  double search_seconds() const { return search_seconds_; }
  long long pairs() const { return static_cast<long long>(partners_all_); }

 private:
  struct Model {
    std::string name;
    std::unique_ptr<ContactModel> model;
  };
  void rebuild(Scene& scene);
  // A contact point's cloud index (owned points, then the ghosts of the current list).
  long long cloud_of_local(int local) const;

  std::vector<Model> models_;
  std::vector<int> interaction_;  // [block a * blocks + block b]: model index, -1 none
  int num_blocks_ = 0;
  double search_radius_ = 0, skin_ = 0;
  bool broken_bonds_touch_ = false;
  int search_frequency_ = 0;
  std::vector<char> participates_;  // per block

  // The contact points: owned points, then ghosts (cloud indices in ghost_cloud_).
  int num_owned_ = 0;
  std::vector<long long> ghost_cloud_;
  std::vector<double> y_, v_, volume_, horizon_, density_;
  std::unique_ptr<Halo> halo_;
  // Pair lists, one CSR over owned points per model.
  std::vector<std::vector<int>> offsets_, partners_;
  std::vector<std::vector<double>> reach_;  // per pair: |xi| of a broken bond, else +infinity
  std::vector<std::vector<double>> pair_state_;  // per model, pair_state_size() doubles a pair
  // A model's pair histories keyed by the pairs' points: offsets over owned points, each point's
  // partners as cloud indices in ascending order, pair_state_size() doubles each.
  struct PairHistory {
    std::vector<int> offsets;
    std::vector<long long> partners;
    std::vector<double> state;
  };
  std::vector<PairHistory> resumed_;  // per model, from a checkpoint, until the first build
  std::vector<long long> owned_cloud_;  // the owned points' cloud indices
  std::vector<double> force_;        // contact force density of the contact points (3 each)
  std::vector<double> y_at_build_;   // owned positions when the list was built
  // Touch: the owned points' intact bonds shorter than the search radius at the build (their
  // pairs are not listed; a break makes them candidates).
  std::vector<int> close_bonds_;
  int evaluations_since_build_ = 0;
  bool built_ = false;
  long long rebuilds_ = 0, rebuilds_for_bonds_ = 0;
  size_t partners_all_ = 0;
  double seconds_ = 0, search_seconds_ = 0;
};

}  // namespace kerf
