#include "core/deck.hpp"

#include "core/errors.hpp"

#include <Teuchos_StringInputSource.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Teuchos_XMLParameterListReader.hpp>
#include <Teuchos_YamlParameterListHelpers.hpp>

#include <fstream>
#include <sstream>

namespace kerf {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Teuchos reads type="double" value="abc" as 0 and type="int" value="4.5" as 4 without a word, so
// every typed value is checked before the XML tree becomes a ParameterList.
void check_xml_values(const Teuchos::XMLObject& node, const std::string& path) {
  for (int k = 0; k < node.numChildren(); ++k) {
    const Teuchos::XMLObject& child = node.getChild(k);
    const std::string name = child.hasAttribute("name") ? child.getAttribute("name") : "";
    const std::string here = path.empty() ? name : path + "/" + name;
    if (child.getTag() == "ParameterList") {
      check_xml_values(child, here);
      continue;
    }
    if (child.getTag() != "Parameter" || !child.hasAttribute("type") || !child.hasAttribute("value")) continue;
    const std::string type = child.getAttribute("type"), value = child.getAttribute("value");
    bool ok = true;
    try {
      size_t used = 0;
      if (type == "double" || type == "float") std::stod(value, &used);
      else if (type == "int" || type == "long long" || type == "long") std::stoll(value, &used);
      else continue;
      ok = value.find_first_not_of(" \t", used) == std::string::npos;
    } catch (...) {
      ok = false;
    }
    if (!ok) throw DeckError(here, "value '" + value + "' is not " + (type == "int" ? "an integer" : "a number"));
  }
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
    else {
      const Teuchos::XMLObject tree = Teuchos::StringInputSource(text).getObject();
      check_xml_values(tree, "");
      deck.params = Teuchos::rcp(new Teuchos::ParameterList(Teuchos::XMLParameterListReader().toParameterList(tree)));
    }
  } catch (const DeckError&) {
    throw;
  } catch (const std::exception& e) {
    // Teuchos' messages carry its own source locations and "Throw ..." lines: keep the rest,
    // which says what went wrong and where in the deck.
    std::istringstream lines(e.what());
    std::string line, why;
    while (std::getline(lines, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      if (line.find("packages/") != std::string::npos || line.rfind("Throw ", 0) == 0) continue;
      why += (why.empty() ? "" : "; ") + line;
    }
    throw DeckError("", "cannot parse deck '" + file + "' as " + (yaml ? "YAML" : "XML") + ": " + why);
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
