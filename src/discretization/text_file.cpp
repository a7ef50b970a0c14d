// `Text File` discretization: one point per line, `x y z block volume` (Peridigm's format);
// blank lines and lines starting with '#' are skipped. Block b is named "block_b".
#include "core/errors.hpp"
#include "discretization/discretization.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace kerf {

namespace {

class TextFile : public Discretization {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("Text File", "points read from a text file with columns x y z block volume");
    add_common_discretization_params(s).required_string("Input Mesh File", "the text file (relative to the deck)");
    return s;
  }
  TextFile(const Teuchos::ParameterList& params, const std::string& path)
      : file_(get_string(params, "Input Mesh File", path)), path_(join_path(path, "Input Mesh File")) {}

  PointCloud load(const Deck& deck) const override {
    const std::string file = deck.resolve(file_);
    std::ifstream in(file);
    if (!in) throw DeckError(path_, "cannot open text mesh '" + file + "'");
    PointCloud c;
    std::map<int, int> block_of_id;  // deck block number -> block index
    std::string line;
    long long line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      size_t first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      for (char& ch : line)
        if (ch == ',') ch = ' ';  // accept comma-separated files too
      std::istringstream ls(line);
      double x, y, z, v, block_number;
      std::string rest;
      if (!(ls >> x >> y >> z >> block_number >> v) || (ls >> rest) || block_number != std::floor(block_number))
        throw DeckError(path_, file + ":" + std::to_string(line_no) +
                                   ": expected 'x y z block volume' (block an integer), got '" + line + "'");
      const int b = static_cast<int>(block_number);
      if (!(v > 0)) throw DeckError(path_, file + ":" + std::to_string(line_no) + ": volume must be > 0");
      auto it = block_of_id.find(b);
      if (it == block_of_id.end()) it = block_of_id.emplace(b, -1).first;
      c.x.insert(c.x.end(), {x, y, z});
      c.volume.push_back(v);
      c.block.push_back(b);
      c.id.push_back(static_cast<long long>(c.volume.size()));
    }
    if (c.size() == 0) throw DeckError(path_, "text mesh '" + file + "' has no points");
    // Blocks in increasing number order.
    int index = 0;
    for (auto& kv : block_of_id) {
      kv.second = index++;
      c.block_names.push_back("block_" + std::to_string(kv.first));
    }
    for (int& b : c.block) b = block_of_id[b];
    return c;
  }

 private:
  std::string file_, path_;
};

}  // namespace

KERF_REGISTER(Discretization, "Text File", TextFile)

}  // namespace kerf
