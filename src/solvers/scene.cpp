#include "solvers/scene.hpp"

#include <algorithm>

namespace kerf {

BlockContext Scene::context(const SceneBlock& b, double dt) {
  BlockContext c;
  c.begin = b.begin;
  c.end = b.end;
  c.offsets = dec.bonds.offsets.data();
  c.neighbors = dec.bonds.neighbors.data();
  c.num_owned = dec.num_owned;
  c.num_local = dec.num_local;
  c.fields = &fields;
  c.omega = &omega;
  c.dt = dt;
  c.load_step = rate_dt > 0.0;
  c.inverted_points = &inverted_points;
  return c;
}

BCState Scene::bc_state() {
  BCState s;
  s.x = fields.get(field::coordinates);
  s.u = fields.get(field::displacement);
  s.v = fields.get(field::velocity);
  s.a = fields.get(field::acceleration);
  s.body_force = has_body_force ? fields.get(field::body_force) : nullptr;
  return s;
}

void Scene::initialize_models() {
  for (auto& b : blocks) b.material->initialize(context(b));
}

void Scene::set_current_position() {
  const double* x = fields.get(field::coordinates);
  const double* u = fields.get(field::displacement);
  double* y = fields.get(field::current_position);
  const int n = 3 * dec.num_owned;
  for (int k = 0; k < n; ++k) y[k] = x[k] + u[k];
}

void Scene::evaluate_internal_force(double dt, bool update_damage) {
  inverted_points = 0;
  if (rate_dt > 0) {
    const double* x = fields.get(field::coordinates);
    const double* u = rate_origin ? rate_origin : fields.get(field::displacement);
    const double* y = fields.get(field::current_position);
    double* v = fields.get(field::velocity);
    for (int k = 0; k < 3 * dec.num_owned; ++k) v[k] = (y[k] - x[k] - u[k]) / rate_dt;
    dt = rate_dt;
  }
  if (halo)
    for (const auto& name : halo_fields) halo->import(fields.get(name), fields.spec(name).components);
  long long broken = 0;
  // A stretch criterion is applied inside the material's bond loop when the material can
  // (core/stretch_breaking.hpp: the same bonds break, without a second pass over them).
  breaking.assign(blocks.size(), StretchBreaking{});
  if (has_damage && update_damage)
    for (size_t k = 0; k < blocks.size(); ++k) {
      auto& b = blocks[k];
      if (!b.damage) continue;
      const StretchLimits* limits = b.damage->stretch_limits();
      if (limits && b.material->breaks_bonds_by_stretch())
        breaking[k] = StretchBreaking{*limits, fields.bond(field::bond_damage)};
      else
        broken += b.damage->update_bond_damage(context(b, dt));
    }
  for (const auto& name : summed_fields) {
    double* a = fields.get(name);
    std::fill(a, a + fields.spec(name).components * static_cast<size_t>(dec.num_local), 0.0);
  }
  for (size_t k = 0; k < blocks.size(); ++k) {
    BlockContext c = context(blocks[k], dt);
    if (breaking[k].bond_damage) c.breaking = &breaking[k];
    blocks[k].material->compute_force(c);
    broken += breaking[k].broken;
  }
  if (halo)
    for (const auto& name : summed_fields) halo->sum_into_owners(fields.get(name), fields.spec(name).components);
  if (contact || tools) {
    double* fc = fields.get("Contact_Force_Density");
    if (contact) contact->compute(*this, broken > 0, dt);  // sets Contact_Force_Density
    else std::fill(fc, fc + 3 * static_cast<size_t>(dec.num_owned), 0.0);
    if (tools) tools->add_force(*this, time, dt, fc);
  }
}

void Scene::compute_body_force(double t) {
  if (!has_body_force) return;
  BCState s = bc_state();
  std::fill(s.body_force, s.body_force + 3 * static_cast<size_t>(dec.num_owned), 0.0);
  for (auto& c : conditions) c->apply_body_force(s, t);
}

void Scene::compute_acceleration(double t) {
  const double* f = fields.get(field::force_density);
  const double* rho = fields.get(field::density);
  double* a = fields.get(field::acceleration);
  BCState s = bc_state();
  compute_body_force(t);
  const double* fc = contact || tools ? fields.get("Contact_Force_Density") : nullptr;
  for (int i = 0; i < dec.num_owned; ++i)
    for (int d = 0; d < 3; ++d)
      a[3 * i + d] = (f[3 * i + d] + (fc ? fc[3 * i + d] : 0.0) + (has_body_force ? s.body_force[3 * i + d] : 0.0)) / rho[i];
}

}  // namespace kerf
