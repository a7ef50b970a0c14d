#pragma once
// The contact-model interface: the force between pairs of points that are not held together by an
// intact bond and come closer than the model's contact radius. The contact manager
// (contact/contact.hpp) finds the pairs; a model only adds forces for the pairs it is given.
// Register with KERF_REGISTER(ContactModel, "Deck Name", Class).
#include "core/registry.hpp"

namespace kerf {

// The points a contact evaluation sees: this rank's owned points first, then copies of other
// ranks' points near them. Per point: current position y and velocity v (3 each), volume, horizon,
// density.
struct ContactPoints {
  int num_owned = 0;
  const double* y = nullptr;
  const double* v = nullptr;
  const double* volume = nullptr;
  const double* horizon = nullptr;
  const double* density = nullptr;
};

class ContactModel {
 public:
  virtual ~ContactModel() = default;
  // Pairs farther apart than this never interact (the manager's search uses it).
  virtual double contact_radius() const = 0;
  // Doubles of history the model keeps per listed pair from one step to the next (0: none). The
  // manager keeps them beside the pair list, carries them over when it rebuilds the list (a pair
  // is matched by its two points) and starts a newly listed pair at 0.
  virtual int pair_state_size() const { return 0; }
  // For each owned point i, adds to f[3i..3i+2] the force density its partners
  // partners[offsets[i] .. offsets[i+1]) exert on it (only i's side: every pair appears in the
  // lists of both its points, each rank computes the force on its own points). reach[k] caps the
  // contact radius of pair k: the reference distance of two points whose bond broke (they touch
  // again only once pressed closer than they started), +infinity for others. dt is the explicit
  // step the evaluation advances (0 for a static evaluation, which must leave pair_state as it
  // is); pair_state holds pair_state_size() doubles per pair k, from k * pair_state_size().
  virtual void add_force(const ContactPoints& points, const int* offsets, const int* partners, const double* reach,
                         double dt, double* pair_state, double* f) const = 0;
};

}  // namespace kerf
