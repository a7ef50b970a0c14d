#include "core/deck.hpp"

#include "core/errors.hpp"

#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Teuchos_YamlParameterListHelpers.hpp>

#include <fstream>
#include <sstream>

namespace kerf {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string Deck::resolve(const std::string& path) const {
  if (path.empty() || path[0] == '/' || folder.empty()) return path;
  return folder + "/" + path;
}

Deck read_deck(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw DeckError("", "cannot open deck file '" + file + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  bool yaml = ends_with(file, ".yaml") || ends_with(file, ".yml");
  if (!yaml && !ends_with(file, ".xml")) {
    size_t first = text.find_first_not_of(" \t\r\n");
    yaml = first != std::string::npos && text[first] != '<';
  }

  Deck deck;
  deck.file = file;
  size_t slash = file.find_last_of('/');
  deck.folder = slash == std::string::npos ? "." : file.substr(0, slash);
  try {
    if (yaml) deck.params = Teuchos::getParametersFromYamlString(text);
    else deck.params = Teuchos::getParametersFromXmlString(text);
  } catch (const std::exception& e) {
    throw DeckError("", "cannot parse deck '" + file + "' as " + (yaml ? "YAML" : "XML") + ": " + e.what());
  }
  // YAML decks wrap everything in a top-level "Peridigm:" map.
  for (const char* wrapper : {"Peridigm", "Kerf"}) {
    if (deck.params->numParams() == 1 && deck.params->isSublist(wrapper)) {
      deck.params = Teuchos::rcp(new Teuchos::ParameterList(deck.params->sublist(wrapper)));
      break;
    }
  }
  return deck;
}

}  // namespace kerf
