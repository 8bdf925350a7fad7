// The saved window layout is filtered before Dear ImGui reads it (issue 32, point 3).
#include "app_harness.hpp"
#include "layout_file.hpp"

using namespace ta::app;
using namespace ta::app::test;

TEST_CASE("the layout filter keeps what the app writes, unchanged") {
  App app(AppOptions{}, platform().font());
  run(app, 3);
  std::size_t size = 0;
  const std::string saved = ImGui::SaveIniSettingsToMemory(&size);
  REQUIRE(saved.find("[Window][Compose]") != std::string::npos);
  const LayoutText kept = filter_layout(saved);
  CHECK(kept.dropped == 0);
  CHECK(kept.text == saved);
}

TEST_CASE("the layout filter drops sections ImGui would crash on, keys out of range and junk") {
  const std::string bad =
      "[Window][Kept window]\nPos=10,20\nSize=300,200\nCollapsed=0\n\n"
      "[Table][0x00000001,-100]\nColumn 0  Width=10\n\n"          // a negative column count: a crash in ImGui 1.86
      "[Table][0x00000002,100000000]\nColumn 0  Width=10\n\n"     // a huge one: gigabytes
      "[Table][0x00000003,3]\nRefScale=13\nColumn 0  UserID=0xA1 Width=100 Visible=1 Order=2 Sort=0v\nColumn 5  Width=1\nColumn 1  Order=-4\n\n"
      "[Window][Sized]\nPos=1,1\nSize=-5,10\nSize=1,1000000000\nViewportPos=5\n\n"
      "[Docking][Data]\nDockSpace ID=0x1\n"
      "\x01\x02 binary junk\n[Window]\n[Window][]\n";
  const LayoutText t = filter_layout(bad);
  CHECK(t.text.find("[Window][Kept window]\nPos=10,20\nSize=300,200\nCollapsed=0\n") != std::string::npos);
  CHECK(t.text.find("-100") == std::string::npos);
  CHECK(t.text.find("100000000") == std::string::npos);
  CHECK(t.text.find("Column 0  UserID=0x000000A1 Width=100 Visible=1 Order=2 Sort=0v") != std::string::npos);
  CHECK(t.text.find("Column 5") == std::string::npos);   // beyond the table's 3 columns
  CHECK(t.text.find("Order=-4") == std::string::npos);
  CHECK(t.text.find("Size=-5") == std::string::npos);
  CHECK(t.text.find("Docking") == std::string::npos);
  CHECK(t.text.find('\x01') == std::string::npos);
  // 2 tables, Column 5, Column 1, 2 sizes, ViewportPos, [Docking], [Window], [Window][]
  CHECK(t.dropped == 10);
  // filtering twice changes nothing, and ImGui reads the result
  CHECK(filter_layout(t.text).text == t.text);
  ImGui::LoadIniSettingsFromMemory(t.text.c_str(), t.text.size());
  App app(AppOptions{}, platform().font());
  ImVec2 pos, size;
  platform().frame([&] {
    app.frame();
    ImGui::Begin("Kept window");
    pos = ImGui::GetWindowPos();
    size = ImGui::GetWindowSize();
    ImGui::End();
  });
  CHECK(pos.x == 10);
  CHECK(size.y == 200);
}

TEST_CASE("a layout file is read only up to its size bound, and at most 256 sections of it pass") {
  std::string many;
  for (int i = 0; i < 1000; ++i) many += "[Window][w" + std::to_string(i) + "]\nPos=1,1\n";
  const LayoutText t = filter_layout(many);
  CHECK(t.dropped == 1000 - kMaxLayoutSections);
  const auto dir = std::filesystem::temp_directory_path() / "taskalgebra-layout-test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "imgui.ini").string();
  std::ofstream(path) << std::string(kMaxLayoutBytes + 1, '[');
  std::string notice;
  CHECK(read_layout_file(path, notice).text.empty());
  CHECK(notice.find("default layout") != std::string::npos);
  std::ofstream(path) << "[Window][View]\nPos=0,0\n";
  notice.clear();
  CHECK(read_layout_file(path, notice).text == "[Window][View]\nPos=0,0\n\n");
  CHECK(notice.empty());
  notice.clear();
  CHECK(read_layout_file((dir / "absent.ini").string(), notice).text.empty());
  CHECK(notice.empty());
  std::filesystem::remove_all(dir);
}
