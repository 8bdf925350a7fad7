// The documents the command line opens: the map, and the game over it when asked.
#include "app.hpp"
#include "game_document.hpp"
#include "map_document.hpp"

namespace ta::app {

std::vector<std::unique_ptr<Document>> open_documents(const AppOptions& opt, std::string& notice) {
  std::vector<std::unique_ptr<Document>> docs;
  docs.push_back(std::make_unique<MapDocument>(notice, opt));
  if (opt.game.empty()) return docs;
  const auto s = game::parse_setting(opt.game);
  if (!s) {
    notice = "error: unknown game setting '" + opt.game + "' (dsp, discounted, relaxed)";
    return docs;
  }
  auto g = open_game_document(notice, *s);
  if (!g) return docs;
  for (const std::string& f : opt.networks) g->load_network(f);
  if (!opt.expr.empty()) g->apply(cmd::Compose{opt.expr});
  if (const auto v = parse_game_view(opt.view)) g->apply(cmd::SelectGameView{*v});
  else if (opt.view != "evf") notice = "the object game's views: " + game_view_names();
  docs.push_back(std::move(g));
  return docs;
}

}  // namespace ta::app
