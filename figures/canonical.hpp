#pragma once
// The canonical figures: each thesis figure the project reproduces, by name and caption, built
// on demand from core's scenarios and experiments by render/'s builders. `figures`, the bench
// and the app's tour list them; only the figures asked for are solved or learned.
#include <functional>
#include <string>
#include <vector>

#include "figure.hpp"

namespace ta::figures {

struct CanonicalFigure {
  std::string name;
  std::string caption;  // what it shows and the thesis figure it reproduces
  std::function<render::Figure()> make;
  render::Figure build() const;  // make(), named and captioned
};

const std::vector<CanonicalFigure>& canonical_figures();
// The figure of that name, or nullptr.
const CanonicalFigure* find_canonical(const std::string& name);

}  // namespace ta::figures
