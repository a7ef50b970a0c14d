#include "contact/rigid_bodies.hpp"

#include "core/errors.hpp"
#include "solvers/scene.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace kerf {

namespace {

constexpr double kDegree = M_PI / 180.0;

std::vector<std::string> words(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> w;
  std::string x;
  while (is >> x) w.push_back(x);
  return w;
}

}  // namespace

ComponentSpec RigidBodies::tool_spec() {
  return ComponentSpec("Rigid Body", "a rigid tool of analytic shape moving on a prescribed path (Kerf)")
      .required_string("Shape", "the tool's shape", {"Disc Cutter", "Cylinder", "Sphere", "Half Space", "Wedge"})
      .optional_string("Blocks", "", "space-separated mesh blocks the tool touches (default: all)")
      .optional_string("Position X", "0", "x of the reference point: an expression of t (m)")
      .optional_string("Position Y", "0", "y of the reference point: an expression of t (m)")
      .optional_string("Position Z", "0", "z of the reference point: an expression of t (m)")
      .optional_double("Axis X", 0.0, "", "axis of a disc, cylinder or wedge (normalized)")
      .optional_double("Axis Y", 0.0, "", "")
      .optional_double("Axis Z", 1.0, "", "")
      .optional_double("Diameter", 0.0, "m", "disc, cylinder, sphere diameter", 0.0)
      .optional_double("Length", 0.0, "m", "cylinder length; wedge length behind the tip", 0.0)
      .optional_double("Tip Width", 0.0, "m", "disc: width of the rim (0 with Profile V)", 0.0)
      .optional_string("Profile", "Constant Cross Section", "disc rim profile", {"Constant Cross Section", "V"})
      .optional_double("Edge Angle", 20.0, "degree", "disc: included angle of the flanks", 0.0, true)
      .optional_double("Flank Depth", 0.0, "m", "disc: radial depth of the flanks (default: a tenth of the radius)", 0.0)
      .optional_double("Tip Radius", 0.0, "m", "disc: rounding of the rim's corners", 0.0)
      .optional_double("Normal X", 0.0, "", "half space: outward normal (normalized)")
      .optional_double("Normal Y", 0.0, "", "")
      .optional_double("Normal Z", 1.0, "", "")
      .optional_double("Rake Angle", 0.0, "degree", "wedge: rake angle")
      .optional_double("Clearance Angle", 7.0, "degree", "wedge: clearance angle", 0.0)
      .optional_double("Height", 0.0, "m", "wedge: height above the tip", 0.0)
      .optional_double("Edge Radius", 0.0, "m", "wedge: cutting-edge radius", 0.0)
      .optional_double("Cutting Direction X", -1.0, "", "wedge: direction the tool cuts in (normalized)")
      .optional_double("Cutting Direction Y", 0.0, "", "")
      .optional_double("Cutting Direction Z", 0.0, "", "")
      .optional_string("Angular Velocity", "", "spin about the axis: an expression of t (rad/s); discs, cylinders, spheres")
      .optional_bool("Rolling", false, "spin so that the rim rolls without slip on a surface of normal Rolling Normal")
      .optional_bool("Free Spin", false,
                     "turn freely about the axis under the contact's moment (a disc on its bearing), starting at the "
                     "Rolling or Angular Velocity rate of the first step (0 without either); needs Moment of Inertia")
      .optional_double("Moment of Inertia", 0.0, "kg m^2", "about the axis, for Free Spin", 0.0)
      .optional_double("Rolling Normal X", 0.0, "", "outward normal of the surface rolled on (normalized)")
      .optional_double("Rolling Normal Y", 0.0, "", "")
      .optional_double("Rolling Normal Z", 1.0, "", "")
      .required_double("Penalty Stiffness", "N/m^4",
                       "force per unit volume per metre of penetration (about 10 K / dx^2 is a fair start)", 0.0, true)
      .optional_double("Friction Coefficient", 0.0, "", "Coulomb friction coefficient", 0.0)
      .optional_string("Friction Model", "Velocity",
                       "Velocity: mu N against the sliding velocity, capped at the force that stops it within a step "
                       "(a viscosity below a few m/s: rate-dependent); Stick Slip: a penalty on the tangential slip "
                       "bounded by mu N (rate-independent)",
                       {"Velocity", "Stick Slip"})
      .optional_double("Elastic Slip", 0.0, "m",
                       "Stick Slip: the tangential slip at which a stuck point's friction reaches mu N (the tangential "
                       "stiffness is mu N over it, at most the Penalty Stiffness; 0: the Penalty Stiffness, an elastic "
                       "slip of mu times the penetration)",
                       0.0)
      .optional_int("Output Frequency", 0,
                    "write a row of the tool's CSV every this many steps (0: with every Exodus record)", 0);
}

RigidBodies::RigidBodies(Teuchos::ParameterList& list, const std::string& path, const PointCloud& cloud,
                         const std::string& output_stem) {
  const ComponentSpec spec = tool_spec();
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string name = list.name(it), p = join_path(path, name);
    if (!list.isSublist(name)) throw DeckError(p, "expected a parameter list describing one rigid body");
    Teuchos::ParameterList& l = list.sublist(name);
    spec.check(l, p);
    Tool t;
    t.name = name;
    t.path = p;
    auto unit = [&](const char* x, const char* y, const char* z) {
      tool::Vec3 v{get_double(l, x, p), get_double(l, y, p), get_double(l, z, p)};
      const double n = tool::norm(v);
      if (!(n > 0)) throw DeckError(join_path(p, x), "the direction (" + std::string(x) + ", ...) must not be zero");
      return tool::scale(v, 1.0 / n);
    };
    auto positive = [&](const char* what) {
      const double v = get_double(l, what, p);
      if (!(v > 0)) throw DeckError(join_path(p, what), "this shape needs a positive " + std::string(what));
      return v;
    };
    t.axis = unit("Axis X", "Axis Y", "Axis Z");
    const std::string shape = get_string(l, "Shape", p);
    if (shape == "Disc Cutter") {
      t.shape = Shape::Disc;
      t.radius = 0.5 * positive("Diameter");
      const bool v_profile = get_string(l, "Profile", p) == "V";
      const double width = v_profile ? 0.0 : positive("Tip Width");
      if (v_profile && get_double(l, "Tip Width", p) != 0)
        throw DeckError(join_path(p, "Tip Width"), "a V profile has no tip width");
      double depth = get_double(l, "Flank Depth", p);
      if (depth == 0) depth = 0.1 * t.radius;
      t.profile = tool::disc_profile(t.radius, width, get_double(l, "Edge Angle", p) * kDegree, depth,
                                     get_double(l, "Tip Radius", p));
      t.bound = std::hypot(t.radius, 0.5 * width + depth) + 1e-12;
    } else if (shape == "Cylinder") {
      t.shape = Shape::Cylinder;
      t.radius = 0.5 * positive("Diameter");
      const double length = positive("Length");
      t.profile = tool::cylinder_profile(t.radius, length);
      t.bound = std::hypot(t.radius, 0.5 * length) + 1e-12;
    } else if (shape == "Sphere") {
      t.shape = Shape::Sphere;
      t.radius = 0.5 * positive("Diameter");
      t.bound = t.radius;
    } else if (shape == "Half Space") {
      t.shape = Shape::HalfSpace;
      t.normal = unit("Normal X", "Normal Y", "Normal Z");
    } else {
      t.shape = Shape::Wedge;
      // (u, v) frame: u against the cutting direction (behind the tip), v up the rake face.
      const tool::Vec3 cut = unit("Cutting Direction X", "Cutting Direction Y", "Cutting Direction Z");
      if (std::fabs(tool::dot(cut, t.axis)) > 1e-9)
        throw DeckError(join_path(p, "Cutting Direction X"), "the cutting direction must be perpendicular to the axis");
      t.e1 = tool::scale(cut, -1.0);
      t.e2 = tool::cross(t.axis, t.e1);
      const double height = positive("Height"), length = positive("Length");
      t.profile = tool::wedge_profile(get_double(l, "Rake Angle", p) * kDegree, get_double(l, "Clearance Angle", p) * kDegree,
                                      height, length, get_double(l, "Edge Radius", p));
      t.bound = std::hypot(height, length) * 1.5;
    }
    for (const char* c : {"Position X", "Position Y", "Position Z"})
      t.position.emplace_back(get_string(l, c, p), std::vector<std::string>{"t"}, join_path(p, c));
    const std::string spin = get_string(l, "Angular Velocity", p);
    t.rolling = get_bool(l, "Rolling", p);
    const bool round = t.shape == Shape::Disc || t.shape == Shape::Cylinder || t.shape == Shape::Sphere;
    if ((!spin.empty() || t.rolling) && !round)
      throw NotSupported(join_path(p, spin.empty() ? "Rolling" : "Angular Velocity"), spin.empty() ? "true" : spin,
                         "only discs, cylinders and spheres spin");
    if (!spin.empty() && t.rolling)
      throw DeckError(join_path(p, "Rolling"), "give Angular Velocity or Rolling, not both");
    if (!spin.empty())
      t.spin = std::make_unique<Expression>(spin, std::vector<std::string>{"t"}, join_path(p, "Angular Velocity"));
    if (t.rolling) t.rolling_normal = unit("Rolling Normal X", "Rolling Normal Y", "Rolling Normal Z");
    t.free_spin = get_bool(l, "Free Spin", p);
    t.inertia = get_double(l, "Moment of Inertia", p);
    if (t.free_spin && !round) throw NotSupported(join_path(p, "Free Spin"), "true", "only discs, cylinders and spheres spin");
    if (t.free_spin && !(t.inertia > 0))
      throw DeckError(join_path(p, "Moment of Inertia"), "value " + format_number(t.inertia) +
                                                             ": Free Spin needs the tool's moment of inertia about its axis (> 0, kg m^2)");
    t.stiffness = get_double(l, "Penalty Stiffness", p);
    t.friction = get_double(l, "Friction Coefficient", p);
    const bool stick_slip = get_string(l, "Friction Model", p) == "Stick Slip";
    t.elastic_slip = get_double(l, "Elastic Slip", p);
    if (t.elastic_slip != 0 && !stick_slip)
      throw DeckError(join_path(p, "Elastic Slip"), "value " + format_number(t.elastic_slip) +
                                                        ": an elastic slip belongs to Friction Model \"Stick Slip\"");
    if (t.friction > 0 && stick_slip) {
      t.slip_field = t.name + "_Tangential_Slip";
      for (char& ch : t.slip_field)
        if (ch == ' ') ch = '_';
    }
    t.touches.assign(cloud.block_names.size(), 0);
    const std::string blocks = get_string(l, "Blocks", p);
    if (blocks.empty()) std::fill(t.touches.begin(), t.touches.end(), 1);
    for (const auto& b : words(blocks)) {
      const int k = cloud.block_index(b);
      if (k < 0) throw DeckError(join_path(p, "Blocks"), "the mesh has no block '" + b + "'" + did_you_mean_hint(b, cloud.block_names));
      t.touches[k] = 1;
    }
    t.csv_frequency = get_int(l, "Output Frequency", p);
    t.csv_file = output_stem + "_" + name + ".csv";
    for (char& c : t.csv_file)
      if (c == ' ') c = '_';
    tools_.push_back(std::move(t));
  }
}

RigidBodies::~RigidBodies() {
  for (auto& t : tools_)
    if (t.csv) std::fclose(t.csv);
}

// The named components 6..8 of a tool's reaction: a wedge's are those of cutting.
const std::array<const char*, 3>& RigidBodies::component_names(const Tool& t) {
  static const std::array<const char*, 3> rolling{"Normal", "Rolling", "Side"}, cutting{"Thrust", "Cutting", "Side"};
  return t.shape == Shape::Wedge ? cutting : rolling;
}

std::vector<std::string> RigidBodies::reaction_names(size_t k) const {
  std::string base = tools_[k].name;
  for (char& c : base)
    if (c == ' ') c = '_';
  std::vector<std::string> n;
  for (const char* s : {"_Force_X", "_Force_Y", "_Force_Z", "_Moment_X", "_Moment_Y", "_Moment_Z"}) n.push_back(base + s);
  for (const char* c : component_names(tools_[k])) n.push_back(base + "_" + c + "_Force");
  return n;
}

tool::Vec3 RigidBodies::centre(const Tool& t, double time) const {
  return {t.position[0](time), t.position[1](time), t.position[2](time)};
}

double RigidBodies::distance(const Tool& t, const tool::Vec3& p, tool::Vec3& n) const {
  switch (t.shape) {
    case Shape::Disc:
    case Shape::Cylinder: return tool::revolved(t.profile, t.axis, p, n);
    case Shape::Sphere: return tool::sphere(t.radius, p, n);
    case Shape::HalfSpace: return tool::half_space(t.normal, p, n);
    case Shape::Wedge: return tool::extruded(t.profile, t.e1, t.e2, p, n);
  }
  return INFINITY;
}

void RigidBodies::resume_at(double time) {
  for (const auto& t : tools_)
    if (t.free_spin)
      throw NotSupported(join_path(t.path, "Free Spin"), "true",
                         "restarting from a checkpoint: the tool's angular velocity is not in checkpoints yet");
  resume_time_ = time;
}

void RigidBodies::declare_fields(FieldStore& fields) const {
  for (const auto& t : tools_)
    if (!t.slip_field.empty()) {
      FieldSpec spec{t.slip_field, 3};
      spec.history = true;  // carried from step to step; a checkpoint keeps it
      fields.declare(spec);
    }
}

void RigidBodies::add_force(Scene& s, double time, double dt, double* f) {
  const double* y = s.fields.get(field::current_position);
  const double* v = s.fields.get(field::velocity);
  const double* vol = s.fields.get(field::volume);
  const double* rho = s.fields.get(field::density);
  const double h = dt > 0 ? 0.5 * dt : 1e-9;
  // A point stands for its cell: the tool touches a ball of half the cell's width around it, so
  // the body's surface (not the outermost points) meets the tool.
  if (ball_.size() != static_cast<size_t>(s.dec.num_owned)) {
    ball_.resize(s.dec.num_owned);
    for (int i = 0; i < s.dec.num_owned; ++i) ball_[i] = 0.5 * std::cbrt(vol[i]);
  }
  for (auto& t : tools_) {
    const tool::Vec3 c = centre(t, time);
    const tool::Vec3 cp = centre(t, time + h), cm = centre(t, time - h);
    const tool::Vec3 cdot = tool::scale(tool::sub(cp, cm), 0.5 / h);
    double omega = t.spin ? (*t.spin)(time) : 0.0;
    // Rolling without slip: the rim point nearest the surface, c - R n_s, is at rest:
    // cdot + omega a x (-R n_s) = 0 along the motion, so omega = (n_s x cdot) . a / R.
    if (t.rolling) omega = tool::dot(tool::cross(t.rolling_normal, cdot), t.axis) / t.radius;
    // A free spin starts at that rate and then follows the contact's moment (below).
    if (t.free_spin) {
      if (!t.spin_started) t.free_omega = omega, t.spin_started = true;
      omega = t.free_omega;
    }
    const tool::Vec3 w_axis = tool::scale(t.axis, omega);
    std::fill(t.reaction, t.reaction + 9, 0.0);
    double* slip = !t.slip_field.empty() && dt > 0 ? s.fields.get(t.slip_field) : nullptr;
    for (const auto& b : s.blocks) {
      if (!t.touches[&b - s.blocks.data()]) continue;
      for (int i = b.begin; i < b.end; ++i) {
        const tool::Vec3 p{y[3 * i] - c[0], y[3 * i + 1] - c[1], y[3 * i + 2] - c[2]};
        const double ball = ball_[i];
        tool::Vec3 n;
        const double phi = tool::dot(p, p) > (t.bound + ball) * (t.bound + ball) ? INFINITY : distance(t, p, n) - ball;
        if (!(phi < 0)) {
          if (slip) slip[3 * i] = slip[3 * i + 1] = slip[3 * i + 2] = 0.0;  // out of contact: no slip kept
          continue;
        }
        const double fn = t.stiffness * -phi;
        tool::Vec3 fi = tool::scale(n, fn);
        if (t.friction > 0) {
          const tool::Vec3 vt = {cdot[0], cdot[1], cdot[2]};
          const tool::Vec3 spin = tool::cross(w_axis, p);
          tool::Vec3 rel{v[3 * i] - vt[0] - spin[0], v[3 * i + 1] - vt[1] - spin[1], v[3 * i + 2] - vt[2] - spin[2]};
          rel = tool::sub(rel, tool::scale(n, tool::dot(rel, n)));
          const double bound = t.friction * fn;
          if (slip) {  // stick-slip on the elastic tangential slip (header)
            double* gi = slip + 3 * i;
            tool::Vec3 g{gi[0], gi[1], gi[2]};
            g = tool::add(tool::sub(g, tool::scale(n, tool::dot(g, n))), tool::scale(rel, dt));
            // Tangential stiffness: mu N over the Elastic Slip, never above the normal penalty's
            // (which keeps the penalty time step valid).
            const double kt = t.elastic_slip > 0 ? std::min(t.stiffness, bound / t.elastic_slip) : t.stiffness;
            const double trial = kt * tool::norm(g);
            if (trial > bound) g = tool::scale(g, bound / trial);
            fi = tool::sub(fi, tool::scale(g, kt));
            gi[0] = g[0], gi[1] = g[1], gi[2] = g[2];
          } else {  // Velocity: Coulomb against w, capped at the force that stops w within one step
            const double w = tool::norm(rel);
            if (w > 0) fi = tool::sub(fi, tool::scale(rel, std::min(bound, rho[i] * w / (dt > 0 ? dt : INFINITY)) / w));
          }
        }
        for (int d = 0; d < 3; ++d) f[3 * i + d] += fi[d];
        const tool::Vec3 F = tool::scale(fi, -vol[i]);  // on the tool
        const tool::Vec3 M = tool::cross(p, F);
        for (int d = 0; d < 3; ++d) t.reaction[d] += F[d], t.reaction[3 + d] += M[d];
      }
    }
    if (t.free_spin && dt > 0) {
      // I d(omega)/dt = M . a, the moment about the axis summed over ranks (explicit, once a step).
      double axial = tool::dot({t.reaction[3], t.reaction[4], t.reaction[5]}, t.axis);
      if (s.num_ranks > 1) MPI_Allreduce(MPI_IN_PLACE, &axial, 1, MPI_DOUBLE, MPI_SUM, s.comm);
      t.free_omega += dt * axial / t.inertia;
    }
    // Named components: normal = the push of the material on the tool, positive in compression
    // (along the rolling normal for a rolling tool, against a half space's outward normal, up
    // the rake face for a wedge (its thrust force, away from the machined surface), else along
    // +z: a tool pressed down into a workpiece); rolling = against the motion (a wedge's cutting
    // force); side = along the axis.
    const double speed = tool::norm(cdot);
    const tool::Vec3 up = t.rolling                      ? t.rolling_normal
                          : t.shape == Shape::HalfSpace ? tool::scale(t.normal, -1.0)
                          : t.shape == Shape::Wedge     ? t.e2
                                                        : tool::Vec3{0, 0, 1};
    const tool::Vec3 F{t.reaction[0], t.reaction[1], t.reaction[2]};
    t.reaction[6] = tool::dot(F, up);
    t.reaction[7] = speed > 0 ? -tool::dot(F, tool::scale(cdot, 1.0 / speed)) : 0.0;
    t.reaction[8] = tool::dot(F, t.axis);
  }
}

double RigidBodies::penalty_time_step(const Scene& s) const {
  const double* rho = s.fields.get(field::density);
  double dt = INFINITY;
  for (const auto& t : tools_)
    for (const auto& b : s.blocks) {
      if (!t.touches[&b - s.blocks.data()]) continue;
      for (int i = b.begin; i < b.end; ++i) dt = std::min(dt, 2.0 * std::sqrt(rho[i] / t.stiffness));
    }
  double global = dt;
  MPI_Allreduce(&dt, &global, 1, MPI_DOUBLE, MPI_MIN, s.comm);
  return global;
}

std::vector<double> RigidBodies::reactions(MPI_Comm comm) const {
  std::vector<double> mine, all(9 * tools_.size());
  for (const auto& t : tools_) mine.insert(mine.end(), t.reaction, t.reaction + 9);
  MPI_Allreduce(mine.data(), all.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM, comm);
  return all;
}

bool RigidBodies::Tool::row_due(int step, bool record, bool force) const {
  if (step == last_row_step) return false;
  return force || (csv_frequency > 0 ? step % csv_frequency == 0 : record);
}

bool RigidBodies::csv_due(int step, bool record, bool force) const {
  for (const auto& t : tools_)
    if (t.row_due(step, record, force)) return true;
  return false;
}

void RigidBodies::write_csv(int step, double time, const std::vector<double>& r, int rank, bool record, bool force) {
  for (size_t k = 0; k < tools_.size(); ++k) {
    Tool& t = tools_[k];
    if (!t.row_due(step, record, force)) continue;
    t.last_row_step = step;
    if (rank != 0) continue;
    if (!t.csv) {
      std::vector<std::string> kept;  // a resumed run keeps the rows up to its restart
      if (resume_time_ > -INFINITY)
        if (std::FILE* old = std::fopen(t.csv_file.c_str(), "r")) {
          char line[1024];
          if (std::fgets(line, sizeof line, old))
            while (std::fgets(line, sizeof line, old))
              if (std::atof(line) <= resume_time_) kept.push_back(line);
          std::fclose(old);
        }
      t.csv = std::fopen(t.csv_file.c_str(), "w");
      if (!t.csv) throw RunError("cannot write '" + t.csv_file + "'");
      std::string header = "time,Fx,Fy,Fz,Mx,My,Mz";
      for (const char* c : component_names(t)) {
        header += ',';
        for (const char* q = c; *q; ++q) header += static_cast<char>(std::tolower(static_cast<unsigned char>(*q)));
      }
      std::fprintf(t.csv, "%s\n", header.c_str());
      for (const auto& l : kept) std::fputs(l.c_str(), t.csv);
    }
    std::fprintf(t.csv, "%.10g", time);
    for (int c = 0; c < 9; ++c) std::fprintf(t.csv, ",%.10g", r[9 * k + c]);
    std::fprintf(t.csv, "\n");
    std::fflush(t.csv);
  }
}

}  // namespace kerf
