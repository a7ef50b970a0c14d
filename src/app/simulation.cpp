#include "app/simulation.hpp"

#include "core/errors.hpp"
#include "core/expression.hpp"
#include "discretization/bond_filters.hpp"
#include "io/block_data.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

namespace kerf {

namespace {

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

// Peridigm compares node set names tidied: upper case, spaces as underscores.
std::string tidy(std::string s) {
  for (char& c : s) c = c == ' ' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
bool is_node_set_definition(const std::string& name) { return tidy(name).find("NODE_SET") != std::string::npos; }

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}

// Picks a plugin by deck name, with a did-you-mean naming what exists.
template <class Base>
const typename Registry<Base>::Entry& lookup(const std::string& kind, const std::string& name, const std::string& path) {
  const auto* e = Registry<Base>::instance().find(name);
  if (e) return *e;
  auto names = Registry<Base>::instance().names();
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "'" : ", '") + n + "'";
  throw DeckError(path, "unknown " + kind + " '" + name + "'" + did_you_mean_hint(name, names) + "; Kerf has " + all);
}

template <class Base>
std::unique_ptr<Base> make_plugin(const std::string& kind, const std::string& name, Teuchos::ParameterList& params,
                                  const std::string& path, const std::string& type_path) {
  const auto& entry = lookup<Base>(kind, name, type_path);
  entry.spec().check(params, path);
  return entry.make(params, path);
}

// A deck list of named models ("Materials", "Damage Models"): each sublist names its model type
// under `type_key`; the models are made in deck order and recorded by their deck names.
template <class Base>
void make_named_models(Teuchos::ParameterList& list, const std::string& list_path, const std::string& kind,
                       const std::string& type_key, std::vector<std::unique_ptr<Base>>& made,
                       std::map<std::string, Base*>& by_name) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string name = list.name(it);
    const std::string path = join_path(list_path, name);
    if (!list.isSublist(name)) throw DeckError(path, "expected a parameter list describing one " + kind);
    Teuchos::ParameterList& params = list.sublist(name);
    const std::string model = get_string(params, type_key, path);
    std::string lookup_kind = type_key;  // "material model", "damage model" in messages
    std::transform(lookup_kind.begin(), lookup_kind.end(), lookup_kind.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    made.push_back(make_plugin<Base>(lookup_kind, model, params, path, join_path(path, type_key)));
    by_name[name] = made.back().get();
  }
}

ComponentSpec top_level_spec() {
  return ComponentSpec("deck", "the top level of a Kerf/Peridigm input deck")
      .optional_bool("Verbose", false, "accepted for Peridigm decks")
      .sublist("Discretization", "the points: Exodus mesh, text file or generated grid", true)
      .sublist("Materials", "material models by name", true)
      .sublist("Damage Models", "damage models by name")
      .sublist("Blocks", "which material, damage model and horizon each block uses", true)
      .sublist("Boundary Conditions", "initial and boundary conditions, node set definitions")
      .sublist("Contact", "contact between points no intact bond joins: search radius, models, interactions")
      .sublist("Compute Class Parameters", "deck-defined global output variables (Block_Data)")
      .sublist("Rigid Bodies", "rigid tools of analytic shape on prescribed paths (Kerf)")
      .allow_pattern([](const std::string& n) { return starts_with(n, "Solver"); }, "Solver...: solver lists, run in order")
      .allow_pattern([](const std::string& n) { return starts_with(n, "Output"); }, "Output...: output lists")
      .allow_pattern([](const std::string& n) { return n == "Restart"; },
                     "Restart: true (Peridigm's switch) or a Restart list: checkpoints and resuming");
}

const std::vector<std::string>& unsupported_top_level() {
  static const std::vector<std::string> names = {"Data Loader",
                                                 "Compute", "Compute Class"};
  return names;
}

ComponentSpec solver_list_spec() {
  ComponentSpec s("Solver", "a solver list: times and one integrator sublist");
  s.optional_bool("Verbose", false, "accepted for Peridigm decks")
      .required_double("Initial Time", "s", "time at the start of this solver list")
      .required_double("Final Time", "s", "time at the end of this solver list")
      .optional_bool("Initialize Predictor From Previous Solver", false,
                     "quasi-static lists: the first load step's predictor is the rate the previous list ended with "
                     "(explicit lists need no predictor)")
      .optional_string("Peridigm Preconditioner", "Full Tangent",
                       "accepted for NOXQuasiStatic decks (Kerf preconditions with its own block Jacobi)",
                       {"Full Tangent", "Block 3x3", "None"});
  for (const auto& n : Registry<Solver>::instance().names()) s.sublist(n, "the " + n + " integrator");
  for (const char* n : {"QuasiStatic", "NOXQuasiStatic", "Implicit", "ImplicitDiagonal"})
    if (!Registry<Solver>::instance().find(n)) s.sublist(n, std::string(n) + " (not supported yet)");
  return s;
}

ComponentSpec output_list_spec() {
  return ComponentSpec("Output", "an output file")
      .optional_string("Output File Type", "ExodusII", "file type", {"ExodusII"})
      .optional_string("Output Format", "BINARY", "accepted for Peridigm decks", {"BINARY", "ASCII"})
      .required_string("Output Filename", "file name without the .e extension")
      .optional_int("Output Frequency", 1, "write every this many steps", 1)
      .optional_bool("Parallel Write", true, "accepted for Peridigm decks: Kerf always writes one merged file")
      .optional_int("Initial Output Step", 1, "first record written, counting the initial state as 1", 1)
      .optional_int("Final Output Step", std::numeric_limits<int>::max(), "last record written (same count)", 1)
      .sublist("Output Variables", "variables to write (name: true)", true);
}

ComponentSpec block_spec() {
  return ComponentSpec("Block", "which points use which material")
      .required_string("Block Names", "space-separated mesh block names (block_1 block_2 ...)")
      .required_string("Material", "a material name from Materials")
      .optional_string("Damage Model", "", "a damage model name from Damage Models")
      .required_expression("Horizon", "m", "horizon: a number or an expression of x, y, z");
}

}  // namespace

Simulation::Simulation(const Deck& deck, const RunOptions& options, MPI_Comm comm)
    : deck_(deck), options_(options), comm_(comm), scene_(new Scene) {
  MPI_Comm_rank(comm, &rank_);
}

Simulation::~Simulation() = default;

void Simulation::check_top_level() {
  Teuchos::ParameterList& p = *deck_.params;
  for (const auto& n : unsupported_top_level())
    if (p.isParameter(n)) throw NotSupported(n, p.isSublist(n) ? "(list)" : "(value)", "not supported yet");
  top_level_spec().check(p, "");
}

void Simulation::build_models() {
  Teuchos::ParameterList& p = *deck_.params;
  // Discretization.
  Teuchos::ParameterList& disc = p.sublist("Discretization");
  const std::string type = get_string(disc, "Type", "Discretization");
  discretization_ = make_plugin<Discretization>("discretization type", type, disc, "Discretization", "Discretization/Type");
  scene_->omega = InfluenceFunction(get_string(disc, "Influence Function", "Discretization"),
                                    "Discretization/Influence Function");

  make_named_models<Material>(p.sublist("Materials"), "Materials", "material", "Material Model", scene_->materials,
                              material_by_name_);
  if (material_by_name_.empty()) throw DeckError("Materials", "no material defined");
  if (p.isSublist("Damage Models"))
    make_named_models<DamageModel>(p.sublist("Damage Models"), "Damage Models", "damage model", "Damage Model",
                                   scene_->damage_models, damage_by_name_);

  // Blocks: names are checked against the materials now, against the mesh in build_scene.
  Teuchos::ParameterList& blocks = p.sublist("Blocks");
  std::vector<std::string> material_names, damage_names;
  for (const auto& kv : material_by_name_) material_names.push_back(kv.first);
  for (const auto& kv : damage_by_name_) damage_names.push_back(kv.first);
  for (auto it = blocks.begin(); it != blocks.end(); ++it) {
    const std::string name = blocks.name(it);
    const std::string path = join_path("Blocks", name);
    if (!blocks.isSublist(name)) throw DeckError(path, "expected a parameter list describing a group of blocks");
    Teuchos::ParameterList& b = blocks.sublist(name);
    block_spec().check(b, path);
    const std::string mat = get_string(b, "Material", path);
    if (!material_by_name_.count(mat))
      throw DeckError(join_path(path, "Material"), "no material named '" + mat + "' in Materials" +
                                                       did_you_mean_hint(mat, material_names));
    const std::string dm = get_string(b, "Damage Model", path);
    if (!dm.empty() && !damage_by_name_.count(dm))
      throw DeckError(join_path(path, "Damage Model"), "no damage model named '" + dm + "' in Damage Models" +
                                                           did_you_mean_hint(dm, damage_names));
    Expression(get_string(b, "Horizon", path), {"x", "y", "z"}, join_path(path, "Horizon"));
  }

  // Boundary conditions: "... Node Set" entries define node sets; sublists are conditions.
  if (p.isSublist("Boundary Conditions")) {
    Teuchos::ParameterList& bcs = p.sublist("Boundary Conditions");
    for (auto it = bcs.begin(); it != bcs.end(); ++it) {
      const std::string name = bcs.name(it);
      const std::string path = join_path("Boundary Conditions", name);
      if (!bcs.isSublist(name)) {
        if (is_node_set_definition(name)) continue;
        if (name == "Verbose") continue;
        throw DeckError(path, "unknown entry: expected a condition list or a '... Node Set' definition");
      }
      Teuchos::ParameterList& c = bcs.sublist(name);
      const std::string type = get_string(c, "Type", path);
      scene_->conditions.push_back(
          make_plugin<BoundaryCondition>("boundary condition type", type, c, path, join_path(path, "Type")));
      const std::string ns = get_string(c, "Node Set", path), blk = get_string(c, "Block", path);
      if (ns.empty() == blk.empty())
        throw DeckError(path, "give exactly one of 'Node Set' and 'Block'");
    }
  }
}

void Simulation::build_solvers_and_outputs() {
  Teuchos::ParameterList& p = *deck_.params;
  double previous_final = -INFINITY;
  for (auto it = p.begin(); it != p.end(); ++it) {
    const std::string name = p.name(it);
    if (!starts_with(name, "Solver")) continue;
    if (!p.isSublist(name)) throw DeckError(name, "expected a solver parameter list");
    Teuchos::ParameterList& s = p.sublist(name);
    solver_list_spec().check(s, name);
    SolverList sl;
    sl.path = name;
    sl.initial_time = get_double(s, "Initial Time", name);
    sl.final_time = get_double(s, "Final Time", name);
    sl.initialize_predictor = get_bool(s, "Initialize Predictor From Previous Solver", name);
    if (!(sl.final_time > sl.initial_time))
      throw DeckError(join_path(name, "Final Time"), "value " + format_number(sl.final_time) +
                                                         " must be greater than Initial Time " +
                                                         format_number(sl.initial_time));
    if (sl.initial_time < previous_final)
      throw DeckError(join_path(name, "Initial Time"), "solver lists must follow each other in time");
    previous_final = sl.final_time;
    std::string integrator;
    for (auto jt = s.begin(); jt != s.end(); ++jt)
      if (s.isSublist(s.name(jt))) {
        if (!integrator.empty()) throw DeckError(name, "one integrator per solver list (found '" + integrator +
                                                           "' and '" + s.name(jt) + "')");
        integrator = s.name(jt);
      }
    if (integrator.empty()) throw DeckError(name, "no integrator sublist (e.g. 'Verlet')");
    const std::string ipath = join_path(name, integrator);
    if (!Registry<Solver>::instance().find(integrator)) throw NotSupported(ipath, "(list)", "not supported yet");
    sl.solver = make_plugin<Solver>("solver", integrator, s.sublist(integrator), ipath, ipath);
    solvers_.push_back(std::move(sl));
  }
  if (solvers_.empty()) throw DeckError("Solver", "missing required Solver list");

  if (p.isSublist("Compute Class Parameters"))
    deck_variables_ = read_compute_classes(p.sublist("Compute Class Parameters"), "Compute Class Parameters");
  std::set<std::string> files;
  for (auto it = p.begin(); it != p.end(); ++it) {
    const std::string name = p.name(it);
    if (!starts_with(name, "Output")) continue;
    if (!p.isSublist(name)) throw DeckError(name, "expected an output parameter list");
    Teuchos::ParameterList& o = p.sublist(name);
    output_list_spec().check(o, name);
    OutputList ol;
    ol.file = get_string(o, "Output Filename", name) + ".e";
    if (!options_.output_dir.empty() && ol.file[0] != '/') ol.file = options_.output_dir + "/" + ol.file;
    if (!files.insert(ol.file).second) {
      // Peridigm lets the first list have the file (a later one's records are lost); Kerf keeps
      // both: a later list writes NAME-2.e, NAME-3.e, ... and says so.
      const std::string taken = ol.file, stem = ol.file.substr(0, ol.file.size() - 2);
      for (int k = 2; !files.insert(ol.file = stem + "-" + std::to_string(k) + ".e").second; ++k) {
      }
      if (rank_ == 0)
        std::fprintf(stderr, "kerf: %s: '%s' is written by an earlier output list; this list writes '%s'\n",
                     join_path(name, "Output Filename").c_str(), taken.c_str(), ol.file.c_str());
    }
    ol.frequency = get_int(o, "Output Frequency", name);
    ol.first_record = get_int(o, "Initial Output Step", name);
    ol.last_record = get_int(o, "Final Output Step", name);
    Teuchos::ParameterList& vars = o.sublist("Output Variables");
    auto names = OutputCatalogue::instance().names();
    for (const auto& d : deck_variables_) names.push_back(d.variable.name);
    for (auto jt = vars.begin(); jt != vars.end(); ++jt) {
      const std::string v = vars.name(jt);
      const std::string vpath = join_path(join_path(name, "Output Variables"), v);
      const OutputVariable* ov = OutputCatalogue::instance().find(v);
      for (const auto& d : deck_variables_)
        if (d.variable.name == v) ov = &d.variable;
      if (!ov) throw DeckError(vpath, "unknown output variable" + did_you_mean_hint(v, names));
      if (get_bool(vars, v, join_path(name, "Output Variables"))) ol.variables.push_back(ov);
    }
    output_lists_.push_back(std::move(ol));
  }

  // Checkpoints go beside the outputs, in a folder named after the deck.
  std::string folder = std::filesystem::path(deck_.file).stem().string() + ".restart";
  if (!options_.output_dir.empty()) folder = options_.output_dir + "/" + folder;
  checkpoint_settings_ = read_restart_settings(p, folder, options_.output_dir);
  if (options_.restart) checkpoint_settings_.enabled = true;
}

RunIdentity Simulation::identity() const {
  RunIdentity id;
  const Teuchos::ParameterList& p = *deck_.params;
  for (auto it = p.begin(); it != p.end(); ++it) {
    const std::string name = p.name(it);
    if (starts_with(name, "Solver") || starts_with(name, "Output") || name == "Restart" || name == "Verbose") continue;
    id.sections[name] = p.isSublist(name) ? fingerprint(p.sublist(name))
                                          : fnv1a(name.data(), name.size(), fingerprint(Teuchos::ParameterList()));
  }
  // A solver list may grow between runs: its end (Final Time, and a quasi-static list's Time
  // Steps or Number of Load Steps) is left out of its fingerprint.
  for (const auto& sl : solvers_) {
    Teuchos::ParameterList list = p.sublist(sl.path);
    for (auto it = list.begin(); it != list.end(); ++it)
      if (list.isSublist(list.name(it)))
        for (const char* end : {"Time Steps", "Number of Load Steps"}) list.sublist(list.name(it)).remove(end, false);
    id.solver_lists.push_back(fingerprint(list, {"Final Time", "Verbose"}));
  }
  id.mesh = mesh_fingerprint(scene_->cloud);
  id.points = static_cast<long long>(scene_->cloud.size());
  id.bonds = scene_->global_bonds;
  return id;
}

void Simulation::open_outputs() {
  for (const auto& ol : output_lists_) {
    outputs_.push_back(std::make_unique<ExodusOutput>(ol.file, ol.frequency, ol.variables, ol.first_record, ol.last_record));
    const OutputMark* mark = nullptr;
    if (resume_)
      for (const auto& m : resume_->header.outputs)
        if (m.file == ol.file) mark = &m;
    if (mark) outputs_.back()->open_continuing(scene_->cloud, comm_, mark->records, mark->last_step);
    else outputs_.back()->open(scene_->cloud, comm_);
  }
}

void Simulation::build_scene() {
  Scene& s = *scene_;
  s.comm = comm_;
  MPI_Comm_rank(comm_, &s.rank);
  MPI_Comm_size(comm_, &s.num_ranks);
  Teuchos::ParameterList& p = *deck_.params;
  Teuchos::ParameterList& disc = p.sublist("Discretization");
  s.cloud = discretization_->load(deck_);
  PointCloud& cloud = s.cloud;

  // Blocks of the deck against the mesh.
  Teuchos::ParameterList& blocks = p.sublist("Blocks");
  const size_t nb = cloud.block_names.size();
  std::vector<Material*> material_of(nb, nullptr);
  std::vector<DamageModel*> damage_of(nb, nullptr);
  std::vector<const Expression*> horizon_of(nb, nullptr);
  std::vector<std::string> horizon_path_of(nb);
  std::vector<std::unique_ptr<Expression>> horizons;
  for (auto it = blocks.begin(); it != blocks.end(); ++it) {
    const std::string name = blocks.name(it);
    const std::string path = join_path("Blocks", name);
    Teuchos::ParameterList& b = blocks.sublist(name);
    horizons.push_back(std::make_unique<Expression>(get_string(b, "Horizon", path), std::vector<std::string>{"x", "y", "z"},
                                                    join_path(path, "Horizon")));
    for (const auto& bn : split_words(get_string(b, "Block Names", path))) {
      const int index = cloud.block_index(bn);
      if (index < 0)
        throw DeckError(join_path(path, "Block Names"), "the mesh has no block '" + bn + "'" +
                                                            did_you_mean_hint(bn, cloud.block_names));
      if (material_of[index]) throw DeckError(join_path(path, "Block Names"), "block '" + bn + "' is assigned twice");
      material_of[index] = material_by_name_[get_string(b, "Material", path)];
      const std::string dm = get_string(b, "Damage Model", path);
      damage_of[index] = dm.empty() ? nullptr : damage_by_name_[dm];
      horizon_of[index] = horizons.back().get();
      horizon_path_of[index] = join_path(path, "Horizon");
    }
  }
  for (size_t b = 0; b < nb; ++b)
    if (!material_of[b])
      throw DeckError("Blocks", "mesh block '" + cloud.block_names[b] + "' has no entry in Blocks (every point needs a material)");

  // Horizon of every point (every rank evaluates all: the neighbor search needs them).
  std::vector<double> horizon(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const double h = (*horizon_of[cloud.block[i]])(cloud.x[3 * i], cloud.x[3 * i + 1], cloud.x[3 * i + 2], 0.0);
    if (!(h > 0) || !std::isfinite(h))
      throw DeckError(horizon_path_of[cloud.block[i]],
                      "horizon " + format_number(h) + " at point " + std::to_string(cloud.id[i]) + " of block '" +
                          cloud.block_names[cloud.block[i]] + "' must be a positive number");
    horizon[i] = h;
  }

  if (p.isSublist("Contact")) s.contact = std::make_unique<Contact>(p.sublist("Contact"), "Contact", cloud);
  if (p.isSublist("Rigid Bodies")) {
    // CSV files beside the first output file (or named after the deck).
    std::string stem = output_lists_.empty() ? std::filesystem::path(deck_.file).stem().string()
                                             : output_lists_.front().file.substr(0, output_lists_.front().file.size() - 2);
    if (output_lists_.empty() && !options_.output_dir.empty()) stem = options_.output_dir + "/" + stem;
    s.tools = std::make_unique<RigidBodies>(p.sublist("Rigid Bodies"), "Rigid Bodies", cloud, stem);
    // Every output file gets each tool's reaction as global variables.
    for (size_t k = 0; k < s.tools->size(); ++k) {
      const auto names = s.tools->reaction_names(k);
      for (size_t c = 0; c < names.size(); ++c) {
        auto v = std::make_unique<OutputVariable>();
        v->name = names[c];
        v->kind = OutputVariable::Kind::Global;
        v->doc = "reaction of rigid body " + s.tools->name(k);
        RigidBodies* tools = s.tools.get();
        v->compute = [tools, k, c](const OutputContext&, double* out) { *out = tools->share(k, c); };
        for (auto& ol : output_lists_) ol.variables.push_back(v.get());
        tool_variables_.push_back(std::move(v));
      }
    }
  }
  for (auto& d : deck_variables_) {
    *d.block = cloud.block_index(d.block_name);
    if (*d.block < 0)
      throw DeckError(d.block_path, "the mesh has no block '" + d.block_name + "'" + did_you_mean_hint(d.block_name, cloud.block_names));
  }

  // Node sets: mesh node sets, and "... Node Set" definitions in Boundary Conditions.
  std::map<std::string, std::vector<long long>> node_sets;  // by tidy name
  std::map<std::string, std::string> node_set_spelling;     // tidy name -> as the mesh or deck spells it
  for (const auto& kv : cloud.node_sets) {
    node_sets[tidy(kv.first)] = kv.second;
    node_set_spelling[tidy(kv.first)] = kv.first;
  }
  std::unordered_map<long long, long long> index_of_id;
  for (size_t i = 0; i < cloud.size(); ++i) index_of_id[cloud.id[i]] = static_cast<long long>(i);
  Teuchos::ParameterList* bcs = p.isSublist("Boundary Conditions") ? &p.sublist("Boundary Conditions") : nullptr;
  if (bcs) {
    for (auto it = bcs->begin(); it != bcs->end(); ++it) {
      const std::string name = bcs->name(it);
      if (bcs->isSublist(name) || name == "Verbose") continue;
      const std::string path = join_path("Boundary Conditions", name);
      std::string text = get_string(*bcs, name, "Boundary Conditions");
      // An id list, or the name of a file holding one.
      std::vector<std::string> words = split_words(text);
      bool numeric = !words.empty() && std::all_of(words.begin(), words.end(), [](const std::string& w) {
        return std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isdigit(c); });
      });
      if (!numeric) {
        std::ifstream in(deck_.resolve(text));
        if (!in) throw DeckError(path, "'" + text + "' is neither a list of point ids nor a readable file");
        // One or more ids per line; lines starting with '#', '/' or '*' are comments (Peridigm's rule).
        words.clear();
        std::string line;
        while (std::getline(in, line)) {
          size_t first = line.find_first_not_of(" \t\r");
          if (first == std::string::npos || line[first] == '#' || line[first] == '/' || line[first] == '*') continue;
          for (const auto& w : split_words(line)) words.push_back(w);
        }
      }
      std::vector<long long> set;
      for (const auto& w : words) {
        long long id = 0;
        try {
          id = std::stoll(w);
        } catch (...) {
          throw DeckError(path, "'" + w + "' is not a point id");
        }
        auto found = index_of_id.find(id);
        if (found == index_of_id.end())
          throw DeckError(path, "point id " + w + " is not in the discretization (ids are 1.." +
                                    std::to_string(cloud.size()) + ")");
        set.push_back(found->second);
      }
      node_sets[tidy(name)] = set;
      node_set_spelling[tidy(name)] = name;
    }
  }

  // Partition, neighbors, local numbering.
  auto filters_list = disc.isSublist("Bond Filters")
                          ? make_bond_filters(disc.sublist("Bond Filters"), "Discretization/Bond Filters")
                          : std::vector<std::unique_ptr<BondFilter>>{};
  const auto search_start = std::chrono::steady_clock::now();
  const std::vector<int> owner = partition_points(cloud, comm_);
  NeighborRules rules;
  rules.horizon = &horizon;
  rules.filters = &filters_list;
  rules.omit_bonds_between_blocks = get_string(disc, "Omit Bonds Between Blocks", "Discretization") == "All";
  rules.spherical_on_lattice =
      disc.isParameter("NeighborhoodType") && get_string(disc, "NeighborhoodType", "Discretization") == "Spherical";
  s.dec = decompose(cloud, owner, s.rank, rules);
  neighbor_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - search_start).count();
  s.local_ids.resize(s.dec.num_local);
  for (int i = 0; i < s.dec.num_local; ++i) s.local_ids[i] = cloud.id[s.dec.cloud_index[i]];
  {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < cloud.size(); ++i)
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], cloud.x[3 * i + d]), hi[d] = std::max(hi[d], cloud.x[3 * i + d]);
    for (int d = 0; d < 3; ++d) s.size_squared += (hi[d] - lo[d]) * (hi[d] - lo[d]);
    if (!(s.size_squared > 0)) s.size_squared = 1.0;
  }
  long long mine = static_cast<long long>(s.dec.bonds.num_bonds());
  MPI_Allreduce(&mine, &s.global_bonds, 1, MPI_LONG_LONG, MPI_SUM, comm_);

  for (size_t b = 0; b < nb; ++b) {
    SceneBlock sb;
    sb.name = cloud.block_names[b];
    sb.begin = s.dec.block_begin[b];
    sb.end = s.dec.block_begin[b + 1];
    sb.material = material_of[b];
    sb.damage = damage_of[b];
    s.has_damage = s.has_damage || sb.damage;
    s.blocks.push_back(sb);
  }

  // Fields: the core's, then each model's, then what the outputs ask for.
  FieldStore& f = s.fields;
  // Reference data (coordinates, volumes) is set for ghosts from the cloud once; y is imported
  // before every force evaluation and the force density summed back from ghosts after it.
  f.declare({field::coordinates, 3});
  f.declare({field::volume, 1});
  f.declare({field::current_position, 3, /*halo=*/true});
  f.declare({field::force_density, 3, /*halo=*/false, /*sum_ghosts=*/true});
  for (const auto* name : {&field::displacement, &field::velocity, &field::acceleration}) f.declare({*name, 3});
  f.declare({field::horizon, 1});
  f.declare({field::density, 1});
  for (const auto& b : s.blocks) {
    b.material->declare_fields(f);
    if (b.damage) b.damage->declare_fields(f);
  }
  for (auto& c : s.conditions) s.has_body_force = s.has_body_force || c->needs_body_force();
  if (s.has_body_force) f.declare({field::body_force, 3});
  if (s.contact || s.tools) f.declare({"Contact_Force_Density", 3});
  if (s.tools) s.tools->declare_fields(f);
  for (const auto& ol : output_lists_)
    for (const auto* v : ol.variables) {
      for (const auto& d : v->declares) {
        bool provided = false;
        for (const auto& b : s.blocks)
          for (const auto& o : b.material->optional_outputs()) provided = provided || o.name == d.name;
        if (!provided && !f.has(d.name))
          throw DeckError("Output Variables/" + v->name, "no material of this deck computes " + d.name);
        f.declare(d);
      }
      for (const auto& r : v->requires_fields)
        if (!f.has(r)) throw DeckError("Output Variables/" + v->name, "no model of this deck computes " + v->name);
    }
  f.allocate(s.dec.num_local);
  for (const auto& name : f.names()) {
    if (f.spec(name).halo) s.halo_fields.push_back(name);
    if (f.spec(name).sum_ghosts) s.summed_fields.push_back(name);
  }
  f.allocate_bonds(s.dec.bonds.num_bonds());

  double* x = f.get(field::coordinates);
  double* vol = f.get(field::volume);
  double* h = f.get(field::horizon);
  double* rho = f.get(field::density);
  for (int i = 0; i < s.dec.num_local; ++i) {
    const long long c = s.dec.cloud_index[i];
    for (int d = 0; d < 3; ++d) x[3 * i + d] = cloud.x[3 * c + d];
    vol[i] = cloud.volume[c];
    h[i] = horizon[c];
  }
  for (const auto& b : s.blocks)
    for (int i = b.begin; i < b.end; ++i) rho[i] = b.material->density();

  // Conditions onto owned points.
  std::vector<int> local_of_cloud(cloud.size(), -1);
  for (int i = 0; i < s.dec.num_owned; ++i) local_of_cloud[s.dec.cloud_index[i]] = i;
  if (bcs) {
    size_t k = 0;
    std::vector<std::string> set_names;
    for (const auto& kv : node_set_spelling) set_names.push_back(kv.second);
    for (auto it = bcs->begin(); it != bcs->end(); ++it) {
      const std::string name = bcs->name(it);
      if (!bcs->isSublist(name)) continue;
      const std::string path = join_path("Boundary Conditions", name);
      Teuchos::ParameterList& c = bcs->sublist(name);
      std::vector<int> points;
      const std::string ns = get_string(c, "Node Set", path), blk = get_string(c, "Block", path);
      if (!ns.empty()) {
        auto found = node_sets.find(tidy(ns));
        if (found == node_sets.end())
          throw DeckError(join_path(path, "Node Set"), "no node set named '" + ns + "' in the mesh or the deck" +
                                                           did_you_mean_hint(ns, set_names));
        for (long long ci : found->second)
          if (local_of_cloud[ci] >= 0) points.push_back(local_of_cloud[ci]);
      } else {
        const int index = cloud.block_index(blk);
        if (index < 0)
          throw DeckError(join_path(path, "Block"), "the mesh has no block '" + blk + "'" +
                                                        did_you_mean_hint(blk, cloud.block_names));
        for (int i = s.blocks[index].begin; i < s.blocks[index].end; ++i) points.push_back(i);
      }
      std::sort(points.begin(), points.end());
      s.conditions[k++]->bind(std::move(points));
    }
  }

  s.halo = std::make_unique<Halo>(comm_, [&] {
    std::vector<long long> gids(s.dec.cloud_index.begin(), s.dec.cloud_index.end());
    return gids;
  }(), s.dec.num_owned);
  s.horizon_of_cloud = std::move(horizon);
  if (s.contact) s.contact->bind(s);
  if (s.fields.has(field::essential_boundary)) {
    // The points whose displacement some condition prescribes (the marking rule of the implicit
    // solvers), for models that treat them specially (the correspondence local gradient).
    const size_t n3 = 3 * static_cast<size_t>(s.dec.num_owned);
    std::vector<double> du(n3, 0.0);
    std::vector<char> prescribed(n3, 0);
    BCState bc = s.bc_state();
    for (auto& c : s.conditions) c->set_displacement_increment(bc, 0.0, 0.0, du.data(), prescribed.data());
    double* e = s.fields.get(field::essential_boundary);
    for (int i = 0; i < s.dec.num_owned; ++i) e[i] = (prescribed[3 * i] || prescribed[3 * i + 1] || prescribed[3 * i + 2]) ? 1.0 : 0.0;
  }
  s.initialize_models();
}

void Simulation::setup() {
  const auto start = std::chrono::steady_clock::now();
  check_top_level();
  build_models();
  build_solvers_and_outputs();
  build_scene();
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options_.check_only) return;

  // Resume (Peridigm: whenever the deck has Restart and a checkpoint exists; --restart: it must).
  const RunIdentity id = identity();
  const std::string& folder = checkpoint_settings_.directory;
  if (options_.fresh) {
    if (rank_ == 0) Checkpointer(checkpoint_settings_, *scene_, outputs_, id).remove_all();
    MPI_Barrier(comm_);
  } else if (checkpoint_settings_.enabled) {
    resume_ = find_resume_point(folder, id, rank_);
    if (!resume_ && options_.restart)
      throw DeckError("--restart", "no checkpoint in '" + folder + "' to resume from");
  }
  if (resume_) {
    const RunPosition& at = resume_->header.position;
    if (at.time > solvers_[at.solver_index].final_time * (1 + 1e-14))
      throw DeckError(join_path(solvers_[at.solver_index].path, "Final Time"),
                      "the checkpoint " + resume_->file + " is at time " + format_number(at.time) +
                          ", after this Final Time " + format_number(solvers_[at.solver_index].final_time));
    restore_checkpoint(resume_->file, *scene_);
    if (rank_ == 0)  // even when quiet: a resumed run must say so
      std::fprintf(stderr, "kerf: resuming from %s (step %d, time %s, written on %d rank%s)\n", resume_->file.c_str(),
                   at.global_step, format_number(at.time).c_str(), resume_->header.ranks,
                   resume_->header.ranks > 1 ? "s" : "");
  }
  open_outputs();
  checkpointer_ = std::make_unique<Checkpointer>(checkpoint_settings_, *scene_, outputs_, id);
  if (resume_) checkpointer_->resumed_at(resume_->header.position.global_step);
}

void Simulation::run() {
  const auto start = std::chrono::steady_clock::now();
  RunControl rc;
  rc.outputs = &outputs_;
  rc.output_context.fields = &scene_->fields;
  rc.output_context.dec = &scene_->dec;
  rc.output_context.ids = scene_->local_ids.data();
  rc.output_context.rank = scene_->rank;
  rc.quiet = options_.quiet;
  rc.checkpoints = checkpointer_.get();
  rc.tools = scene_->tools.get();
  rc.comm = comm_;
  if (resume_ && scene_->tools) scene_->tools->resume_at(resume_->header.position.time);
  const int first_list = resume_ ? resume_->header.position.solver_index : 0;
  if (resume_) {
    rc.first_step = resume_->header.position.global_step - static_cast<int>(resume_->header.position.solver_step);
    rc.output_context.nonlinear_solver_iterations = resume_->header.position.nonlinear_iterations;
    rc.output_context.linear_solver_iterations = resume_->header.position.linear_iterations;
  }
  for (size_t k = first_list; k < solvers_.size(); ++k) {
    rc.initial_time = solvers_[k].initial_time;
    rc.final_time = solvers_[k].final_time;
    rc.first_solver = k == 0;
    rc.solver_index = static_cast<int>(k);
    rc.initialize_predictor = solvers_[k].initialize_predictor && k > 0;
    rc.resume = resume_ && static_cast<int>(k) == first_list ? &resume_->header.position : nullptr;
    solvers_[k].solver->run(*scene_, rc);
  }
  for (auto& o : outputs_) o->close();
  const double run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // The timing summary: figures a user (and bench/) can compare between runs.
  double force_max = 0;
  MPI_Reduce(&rc.force_seconds, &force_max, 1, MPI_DOUBLE, MPI_MAX, 0, comm_);
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  long rss_kb = usage.ru_maxrss, rss_total_kb = 0;
  MPI_Reduce(&rss_kb, &rss_total_kb, 1, MPI_LONG, MPI_SUM, 0, comm_);
  // Bond storage: neighbor ids plus every per-bond field (offsets are per point), and the arrays
  // over bonds the models keep themselves (Material::bond_bytes).
  double bond_bytes = static_cast<double>(scene_->dec.bonds.num_bonds()) *
                      (sizeof(int) + sizeof(float) * scene_->fields.num_bond_fields());
  for (const auto& m : scene_->materials) bond_bytes += m->bond_bytes();
  double bond_bytes_total = 0;
  MPI_Reduce(&bond_bytes, &bond_bytes_total, 1, MPI_DOUBLE, MPI_SUM, 0, comm_);
  if (rank_ == 0 && !options_.quiet) {
    const double updates = static_cast<double>(scene_->global_bonds) * (rc.steps_taken + 1);
    const double bonds = static_cast<double>(std::max<long long>(1, scene_->global_bonds));
    std::fprintf(stderr,
                 "kerf: %lld points, %lld bonds (%.1f per point), %lld steps on %d rank%s\n"
                 "kerf: setup %.3f s (partition + neighbor search %.3f s), time stepping %.3f s, internal force %.3f s\n"
                 "kerf: %.4g bond updates/s (%.4g per rank), %.1f bytes per bond, peak RSS %.1f MB\n",
                 static_cast<long long>(scene_->cloud.size()), scene_->global_bonds,
                 bonds / std::max<size_t>(1, scene_->cloud.size()), rc.steps_taken, scene_->num_ranks,
                 scene_->num_ranks > 1 ? "s" : "", setup_seconds_, neighbor_seconds_, run_seconds, force_max,
                 force_max > 0 ? updates / force_max : 0.0, force_max > 0 ? updates / force_max / scene_->num_ranks : 0.0,
                 bond_bytes_total / bonds, rss_total_kb / 1024.0);
    for (const auto& o : outputs_) std::fprintf(stderr, "kerf: wrote %s (%d records)\n", o->file().c_str(), o->records());
    if (scene_->contact)
      std::fprintf(stderr, "kerf: contact: %lld pairs listed on rank 0, %lld list rebuilds (%lld for broken bonds; %.3f s), "
                   "contact total %.3f s\n",
                   scene_->contact->pairs(), scene_->contact->rebuilds(), scene_->contact->rebuilds_for_bonds(),
                   scene_->contact->search_seconds(),
                   scene_->contact->seconds());
    if (checkpointer_->written() > 0)
      std::fprintf(stderr, "kerf: wrote %d checkpoint%s in %s (%.3f s)\n", checkpointer_->written(),
                   checkpointer_->written() > 1 ? "s" : "", checkpoint_settings_.directory.c_str(), checkpointer_->seconds());
  }
}

std::string component_catalogue() {
  std::ostringstream os;
  auto list = [&](const char* title, std::vector<std::string> names) {
    os << title << ":";
    for (const auto& n : names) os << " '" << n << "'";
    os << "\n";
  };
  list("Discretization types", Registry<Discretization>::instance().names());
  list("Materials", Registry<Material>::instance().names());
  list("Damage models", Registry<DamageModel>::instance().names());
  list("Boundary conditions", Registry<BoundaryCondition>::instance().names());
  list("Solvers", Registry<Solver>::instance().names());
  list("Contact models", Registry<ContactModel>::instance().names());
  list("Output variables", OutputCatalogue::instance().names());
  return os.str();
}

std::string parameter_reference_markdown() {
  std::ostringstream os;
  os << "# Parameter reference\n\n"
        "Generated from the components' own specifications by `kerf --parameters-markdown`; the test\n"
        "`docs.parameters_up_to_date` fails when this file and the code disagree.\n\n";
  auto section = [&](const char* title, const auto& registry) {
    os << "## " << title << "\n\n";
    for (const auto& n : registry.names()) os << registry.find(n)->spec().reference_markdown();
  };
  os << "## Deck structure\n\n" << top_level_spec().reference_markdown() << block_spec().reference_markdown()
     << solver_list_spec().reference_markdown() << output_list_spec().reference_markdown()
     << restart_spec().reference_markdown() << Contact::spec().reference_markdown()
     << block_data_spec().reference_markdown() << RigidBodies::tool_spec().reference_markdown();
  section("Discretizations", Registry<Discretization>::instance());
  section("Materials", Registry<Material>::instance());
  section("Damage models", Registry<DamageModel>::instance());
  section("Boundary and initial conditions", Registry<BoundaryCondition>::instance());
  section("Solvers", Registry<Solver>::instance());
  section("Contact models", Registry<ContactModel>::instance());
  os << "## Output variables\n\n| variable | kind | meaning |\n|---|---|---|\n";
  for (const auto& n : OutputCatalogue::instance().names()) {
    const OutputVariable* v = OutputCatalogue::instance().find(n);
    const char* kind = v->kind == OutputVariable::Kind::Nodal ? (v->components == 3 ? "nodal vector (X, Y, Z)" : "nodal")
                       : v->kind == OutputVariable::Kind::Element ? (v->components == 9 ? "element tensor (XX ... ZZ)" : "element")
                                                                  : "global";
    os << "| `" << n << "` | " << kind << " | " << v->doc << " |\n";
  }
  return os.str();
}

std::string component_reference(const std::string& name) {
  if (auto* e = Registry<Discretization>::instance().find(name)) return e->spec().reference();
  if (auto* e = Registry<Material>::instance().find(name)) return e->spec().reference();
  if (auto* e = Registry<DamageModel>::instance().find(name)) return e->spec().reference();
  if (auto* e = Registry<BoundaryCondition>::instance().find(name)) return e->spec().reference();
  if (auto* e = Registry<Solver>::instance().find(name)) return e->spec().reference();
  if (auto* e = Registry<ContactModel>::instance().find(name)) return e->spec().reference();
  if (name == "Blocks" || name == "Block") return block_spec().reference();
  if (name == "Solver") return solver_list_spec().reference();
  if (name == "Output") return output_list_spec().reference();
  if (name == "Restart") return restart_spec().reference();
  if (name == "Contact") return Contact::spec().reference();
  if (name == "Block_Data" || name == "Compute Class Parameters") return block_data_spec().reference();
  if (name == "Rigid Body" || name == "Rigid Bodies") return RigidBodies::tool_spec().reference();
  if (auto* v = OutputCatalogue::instance().find(name)) return v->name + "\n  " + v->doc + "\n";
  return "";
}

}  // namespace kerf
