#include "annotate.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

namespace lightlab {
namespace {

// An ImGui context with its default font built, as the editor has when it takes a screenshot.
struct ImGuiFrame {
  ImGuiFrame() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(400.0f, 300.0f);
    io.DeltaTime = 1.0f / 60.0f;
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    ImGui::NewFrame();
  }
  ~ImGuiFrame() {
    ImGui::EndFrame();
    ImGui::DestroyContext();
  }
};

struct Picture {
  int w = 240, h = 120;
  std::vector<std::uint8_t> rgba = std::vector<std::uint8_t>(std::size_t(240 * 120 * 4), 0);
  const std::uint8_t* at(int x, int y) const {
    return &rgba[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
  }
  int changedIn(int x0, int y0, int x1, int y1) const {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += at(x, y)[0] || at(x, y)[1] || at(x, y)[2];
    return n;
  }
};

TEST(AnnotatedShot, DrawsEachMarkWhereItsPinProjectsAndTheLegend) {
  ImGuiFrame frame;
  Picture p;
  PinMark m;
  m.number = 3;
  m.pixel = {160.0f, 80.0f};
  m.label = "3  cos 0.500";
  annotateImage(p.rgba, p.w, p.h, {m}, {"Pinned probes", "3  cos = 0.500"}, 1);
  // The ring: green at its radius (9 px) on every side of the pin, the number inside it.
  for (const auto& d : {std::pair{8, 0}, std::pair{-8, 0}, std::pair{0, 8}, std::pair{0, -8}}) {
    const std::uint8_t* px = p.at(160 + d.first, 80 + d.second);
    EXPECT_GT(px[1], 150) << d.first << "," << d.second;
    EXPECT_GT(px[1], px[0]);
  }
  EXPECT_GT(p.changedIn(156, 75, 164, 85), 3);  // the digit's white pixels
  // The cosine right of the ring; the legend's box at the top left; elsewhere untouched.
  EXPECT_GT(p.changedIn(171, 72, 235, 88), 20);
  EXPECT_GT(p.changedIn(6, 6, 100, 40), 100);
  EXPECT_EQ(p.changedIn(0, 100, 140, 120), 0);
  EXPECT_EQ(p.at(2, 118)[3], 0);
}

TEST(AnnotatedShot, NothingPinnedLeavesThePictureAsItWas) {
  ImGuiFrame frame;
  Picture p;
  annotateImage(p.rgba, p.w, p.h, {}, {}, 1);
  EXPECT_EQ(p.changedIn(0, 0, p.w, p.h), 0);
  // A mark off the picture draws nothing and does not write out of bounds.
  PinMark far;
  far.number = 1;
  far.pixel = {-500.0f, 9000.0f};
  far.label = "1  cos 1.000";
  annotateImage(p.rgba, p.w, p.h, {far}, {}, 2);
  EXPECT_EQ(p.changedIn(0, 0, p.w, p.h), 0);
}

TEST(AnnotatedShot, TheLegendListsEveryPin) {
  ProbePins pins;
  SurfaceHit hit;
  hit.hit = true;
  ProbeSample s;
  s.valid = true;
  s.cosTheta = 0.25f;
  s.signedCos = 0.25f;
  s.angleDeg = 75.5f;
  pins.add(hit, s);
  pins.add(hit, s);
  const std::vector<std::string> lines = pinLegendLines(pins);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2], "2  cos = 0.250  (75.5 deg)");
}

}  // namespace
}  // namespace lightlab
