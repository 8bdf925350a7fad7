#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/evf_file.hpp"
#include "evf/exact_solver.hpp"
#include "fixtures.hpp"
#include "learn/learning.hpp"
#include "io/npz.hpp"

using namespace ta;
using namespace ta::test;

namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("taskalgebra-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

io::EvfModel sample_model(const Scenario& sc) {
  io::EvfModel m;
  m.map_text = write_map(sc.domain.map());
  m.task_name = "T";
  m.task = "T";
  m.spec = sc.family.spec();
  m.learner = "exact";
  m.seed = 4;
  m.samples = 123;
  GoalSet top(4);
  top.insert(0);
  top.insert(1);
  m.q = solve_evf(sc.family, boolean_task(top, m.spec));
  m.sup = solve_evf(sc.family, task_sup(4, m.spec));
  m.inf = inf_from_sup(sc.family, *m.sup);
  return m;
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

}  // namespace

TEST_CASE("Q̄_INF from Q̄_SUP equals the solved lower bound, both classes") {
  for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted}) {
    Scenario sc("four-rooms", c);
    const Evf sup = solve_evf(sc.family, task_sup(4, sc.family.spec()));
    CHECK(max_abs_difference(inf_from_sup(sc.family, sup).q, solve_evf(sc.family, task_inf(4, sc.family.spec())).q) < 1e-12);
  }
}

TEST_CASE("a saved model loads back exactly") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  const io::EvfModel m = sample_model(sc);
  const std::string path = temp_path("round.npz");
  io::save_evf_model(path, m);
  const io::EvfModel back = io::load_evf_model(path);
  CHECK(back.q.q == m.q.q);
  CHECK(back.sup->q == m.sup->q);
  CHECK(back.inf->q == m.inf->q);
  CHECK(back.map_text == m.map_text);
  CHECK(back.task_name == "T");
  CHECK(back.samples == 123);
  CHECK(back.seed == 4);
  CHECK(back.spec.rbar_min == m.spec.rbar_min);
  CHECK(back.spec.task_class == TaskClass::Dsp);
  // identical bytes on every save (fixed ZIP dates, no randomness)
  const auto first = io::read_file(path);
  io::save_evf_model(path, m);
  CHECK(io::read_file(path) == first);
}

TEST_CASE("broken, truncated or mismatched files are refused with a message") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  const io::EvfModel m = sample_model(sc);
  const std::string good = temp_path("good.npz");
  io::save_evf_model(good, m);
  const auto bytes = io::read_file(good);
  const std::string bad = temp_path("bad.npz");
  auto refused = [&](const std::vector<std::uint8_t>& b, const std::string& words) {
    write_bytes(bad, b);
    CAPTURE(words);
    CHECK_THROWS_WITH_AS(io::load_evf_model(bad), doctest::Contains(words.c_str()), io::ModelFileError);
  };
  refused({}, "not an .npz file");
  refused(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2)), "not an .npz file");
  auto flipped = bytes;
  flipped[bytes.size() / 3] ^= 0x55;  // inside an entry's data
  refused(flipped, "CRC");
  {
    io::NpzArchive a = io::decode_npz(bytes);
    a.erase("Q");
    refused(io::encode_npz(a), "missing entry 'Q'");
  }
  {
    io::NpzArchive a = io::decode_npz(bytes);
    a["Q"] = io::NpyArray::f8({3, 4, 5}, std::vector<double>(60, 0.0));
    refused(io::encode_npz(a), "wrong shape");
  }
  {
    io::NpzArchive a = io::decode_npz(bytes);
    auto q = a["Q"].as_f8();
    q[7] = std::nan("");
    a["Q"] = io::NpyArray::f8({104, 4, 5}, q);
    refused(io::encode_npz(a), "NaN");
  }
  {
    io::NpzArchive a = io::decode_npz(bytes);
    a["meta"] = io::NpyArray::unicode("{\"format_version\": 9}");
    refused(io::encode_npz(a), "format version 9");
  }
  {
    io::NpzArchive a = io::decode_npz(bytes);
    a["meta"] = io::NpyArray::unicode("not json");
    refused(io::encode_npz(a), "bad meta entry");
  }
  CHECK_THROWS_WITH_AS(io::load_evf_model(temp_path("absent.npz")), doctest::Contains("cannot open"), io::ModelFileError);
}

TEST_CASE("saving never clobbers: a failed save leaves the old file whole") {
  Scenario sc("four-rooms", TaskClass::Dsp);
  io::EvfModel m = sample_model(sc);
  const std::string path = temp_path("keep.npz");
  io::save_evf_model(path, m);
  const auto before = io::read_file(path);
  m.q = Evf(3, 4);  // does not fit the map: refused before anything is written
  CHECK_THROWS(io::save_evf_model(path, m));
  CHECK(io::read_file(path) == before);
  CHECK_THROWS(io::save_evf_model(temp_path("no/such/dir/x.npz"), sample_model(sc)));
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
}

TEST_CASE(".npz members are bounded, skipped when unused, and never repeated") {
  io::NpzArchive a;
  a["small"] = io::NpyArray::f8({2}, {1.0, 2.0});
  a["big"] = io::NpyArray::f8({1000}, std::vector<double>(1000, 0.5));
  a["empty"] = io::NpyArray::unicode("");  // once a memcpy from a null pointer
  const auto bytes = io::encode_npz(a);
  CHECK(io::decode_npz(bytes).at("empty").as_unicode().empty());
  // only the members asked for are decoded, each within its limit
  const io::NpzArchive some = io::decode_npz(bytes, {{"small", io::npy_bytes(2, 8)}});
  CHECK(some.size() == 1);
  CHECK(some.at("small").as_f8() == std::vector<double>{1.0, 2.0});
  CHECK_THROWS_WITH_AS(io::decode_npz(bytes, {{"big", 100}}), doctest::Contains("entry 'big' declares"), io::NpzError);
  CHECK(io::npz_members(bytes) == std::vector<std::string>{"big", "empty", "small"});
  // from a file, only its directory is read: the same names, for small files and ones past 64 KiB
  const std::string path = (std::filesystem::temp_directory_path() / "taskalgebra-test-members.npz").string();
  std::vector<double> varied(20000);
  for (std::size_t i = 0; i < varied.size(); ++i) varied[i] = std::sin(static_cast<double>(i));
  a["large"] = io::NpyArray::f8({varied.size()}, varied);
  io::write_file_atomically(path, io::encode_npz(a));
  REQUIRE(std::filesystem::file_size(path) > 100000);
  CHECK(io::npz_file_members(path) == std::vector<std::string>{"big", "empty", "large", "small"});
  io::write_file_atomically(path, bytes);
  CHECK(io::npz_file_members(path) == io::npz_members(bytes));
  io::write_file_atomically(path, std::vector<std::uint8_t>(100000, 0));
  CHECK_THROWS_WITH_AS(io::npz_file_members(path), doctest::Contains("no ZIP directory"), io::NpzError);
  CHECK_THROWS_WITH_AS(io::read_file(path), doctest::Contains("not an .npz file"), FileError);
  std::filesystem::remove(path);
  // the same member twice: refused, not "the last one wins"
  auto twice = io::encode_npz({{"Q", io::NpyArray::f8({1}, {1.0})}});
  const auto second = io::encode_npz({{"Q", io::NpyArray::f8({1}, {2.0})}});
  std::vector<std::uint8_t> joined;  // two local entries, then a directory listing both
  const std::size_t entry_bytes = 30 + 5 + io::encode_npy(io::NpyArray::f8({1}, {1.0})).size(), dir_bytes = 46 + 5;
  joined.insert(joined.end(), twice.begin(), twice.begin() + static_cast<std::ptrdiff_t>(entry_bytes));
  joined.insert(joined.end(), second.begin(), second.begin() + static_cast<std::ptrdiff_t>(entry_bytes));
  std::vector<std::uint8_t> dir(twice.begin() + static_cast<std::ptrdiff_t>(entry_bytes), twice.begin() + static_cast<std::ptrdiff_t>(entry_bytes + dir_bytes));
  joined.insert(joined.end(), dir.begin(), dir.end());
  auto put32 = [](std::vector<std::uint8_t>& b, std::size_t at, std::size_t v) {
    for (int k = 0; k < 4; ++k) b[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(v >> (8 * k));
  };
  put32(dir, 42, entry_bytes);  // the second directory entry points at the second local entry
  joined.insert(joined.end(), dir.begin(), dir.end());
  std::vector<std::uint8_t> end{0x50, 0x4b, 0x05, 0x06, 0, 0, 0, 0, 2, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  put32(end, 12, 2 * dir_bytes);
  put32(end, 16, 2 * entry_bytes);
  joined.insert(joined.end(), end.begin(), end.end());
  CHECK_THROWS_WITH_AS(io::decode_npz(joined), doctest::Contains("entry 'Q' appears twice"), io::NpzError);
}
