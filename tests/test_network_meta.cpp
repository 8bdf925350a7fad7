// Random network metas through parse_network in the GCC builds (the release and the sanitizer
// one): a meta whose architecture does not chain aborted GCC builds with a double free that the
// fuzzers' clang build never showed (issue 32). Each must load or be refused with its file named.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "fuzz/network_meta_file.hpp"
#include "io/network_file.hpp"
#include "support/rng.hpp"

using namespace ta;

namespace {

nlohmann::json random_layer(Rng& rng, int index) {
  const char* types[] = {"conv2d", "linear", "relu", "flatten"};
  const std::string type = types[rng.below(4)];
  nlohmann::json l{{"type", type}};
  if (type == "conv2d" || type == "linear") {
    l["name"] = (type == "conv2d" ? "conv" : "linear") + std::to_string(index);
    l["in"] = 1 + rng.below(40);
    l["out"] = 1 + rng.below(12);
  }
  if (type == "conv2d") {
    l["kernel"] = 1 + rng.below(12);
    l["stride"] = 1 + rng.below(5);
    l["padding"] = rng.below(3);
  }
  return l;
}

}  // namespace

TEST_CASE("random architectures in a network's meta load or are refused, never abort") {
  REQUIRE_NOTHROW(io::parse_network(fuzz::network_file_with_meta(fuzz::kTinyNetworkMeta), "tiny.npz"));
  Rng rng(250);
  int loaded = 0, refused = 0;
  for (int i = 0; i < 300; ++i) {
    nlohmann::json meta = nlohmann::json::parse(fuzz::kTinyNetworkMeta);
    meta["input"]["height"] = meta["input"]["width"] = 10 * (1 + rng.below(4));
    meta["architecture"] = nlohmann::json::array();
    const int layers = static_cast<int>(rng.below(7));
    for (int k = 0; k < layers; ++k) meta["architecture"].push_back(random_layer(rng, k + 1));
    if (rng.below(3) == 0) meta["architecture"] = nlohmann::json::parse(fuzz::kTinyNetworkMeta)["architecture"];  // the tensors' own
    try {
      (void)io::parse_network(fuzz::network_file_with_meta(meta.dump()), "random.npz");
      ++loaded;
    } catch (const io::NetworkFileError& e) {
      CHECK(std::string(e.what()).starts_with("random.npz: "));
      ++refused;
    }
  }
  CHECK(loaded + refused == 300);
  CHECK(loaded > 10);  // the tiny architecture itself on its 10 x 10 input
  CHECK(refused > 100);
}
