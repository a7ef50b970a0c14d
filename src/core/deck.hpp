#pragma once
// Reading a deck file (Peridigm's XML or YAML grammar) into a Teuchos::ParameterList.
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

#include <string>

namespace kerf {

struct Deck {
  Teuchos::RCP<Teuchos::ParameterList> params;
  std::string file;    // the deck file as given
  std::string folder;  // its folder: relative paths in the deck resolve against it

  // A path from the deck, made relative to the deck's folder unless absolute.
  std::string resolve(const std::string& path) const;
};

// Reads .xml or .yaml/.yml (by extension; else by first non-blank character). A YAML deck's
// top-level "Peridigm:" map is unwrapped. Throws DeckError on unreadable input.
Deck read_deck(const std::string& file);

}  // namespace kerf
