// The editor's Accuracy window and `lightlab-render --accuracy` measure the same thing: the editor's
// request (its document's settings, the orbit's camera, the viewport's size) against the CLI's (those
// settings saved as JSON and read back, the size and MSAA given as --size and --msaa), on the torus and
// the sphere at two sizes, MSAA off and 4x. The renders are deterministic on one context, so every
// error figure must agree exactly; the costs are timings and are not compared.
#include <gtest/gtest.h>

#include <string>

#include "accuracy.hpp"
#include "accuracy_request.hpp"
#include "document.hpp"
#include "gl_test_util.hpp"
#include "scene_source.hpp"

namespace lightlab {
namespace {

// One timed round: the figures compared here are errors, which do not depend on the rounds.
AccuracyOptions fewRounds() {
  AccuracyOptions o;
  o.frames = 1;
  o.runs = 1;
  o.budgetMs = 1.0;
  return o;
}

// What lightlab-render makes of `--settings SAVED --size WxH --msaa M`: the file read over the
// defaults, then the flags.
Settings cliSettings(const Settings& saved, glm::ivec2 size, int msaa) {
  Settings s = settingsFromJson(settingsToJson(saved), "saved.json");
  s.output.width = size.x;
  s.output.height = size.y;
  s.output.msaa = msaa;
  return s;
}

void expectSameStat(const ErrorStat& a, const ErrorStat& b, const std::string& what) {
  EXPECT_EQ(a.measured, b.measured) << what;
  EXPECT_EQ(a.samples, b.samples) << what;
  EXPECT_DOUBLE_EQ(a.mean, b.mean) << what;
  EXPECT_DOUBLE_EQ(a.p99, b.p99) << what;
  EXPECT_DOUBLE_EQ(a.max, b.max) << what;
}

void expectSameFigures(const AccuracyReport& editor, const AccuracyReport& cli, const std::string& what) {
  EXPECT_EQ(editor.width, cli.width) << what;
  EXPECT_EQ(editor.height, cli.height) << what;
  ASSERT_EQ(editor.options.size(), cli.options.size()) << what;
  for (std::size_t o = 0; o < editor.options.size(); ++o) {
    const AccuracyOptionReport &e = editor.options[o], &c = cli.options[o];
    const std::string option = what + " " + toString(e.option);
    ASSERT_EQ(e.option, c.option) << option;
    EXPECT_EQ(e.inUse, c.inUse) << option;
    EXPECT_EQ(e.reference, c.reference) << option;
    ASSERT_EQ(e.choices.size(), c.choices.size()) << option;
    for (std::size_t k = 0; k < e.choices.size(); ++k) {
      const std::string choice = option + " " + e.choices[k].name;
      EXPECT_EQ(e.choices[k].name, c.choices[k].name) << choice;
      EXPECT_EQ(e.choices[k].current, c.choices[k].current) << choice;
      expectSameStat(e.choices[k].error, c.choices[k].error, choice + " error");
      expectSameStat(e.choices[k].pixelError, c.choices[k].pixelError, choice + " pixel error");
    }
  }
}

const AccuracyChoice* msaaRow(const AccuracyReport& r, const std::string& name) {
  const AccuracyOptionReport* o = r.find(AccuracyOption::Msaa);
  if (!o) return nullptr;
  for (const AccuracyChoice& c : o->choices)
    if (c.name == name) return &c;
  return nullptr;
}

struct Case {
  const char* model;
  glm::ivec2 viewport;
  int msaa;
};

class AccuracyPaths : public ::testing::TestWithParam<Case> {};

TEST_P(AccuracyPaths, TheEditorsRequestAndTheClisGiveTheSameFigures) {
  test::ensureContext();
  const Case k = GetParam();
  const std::string what = std::string(k.model) + " " + std::to_string(k.viewport.x) + "x" +
                           std::to_string(k.viewport.y) + " msaa " + std::to_string(k.msaa);
  Document doc(DocumentHost{}, "");
  doc.setAspect(float(k.viewport.x) / float(k.viewport.y));
  ASSERT_TRUE(doc.openNow(k.model));
  doc.settings().output.msaa = k.msaa;
  // The editor leaves its output size (the export's) alone: the viewport's is the measurement's.
  doc.settings().output.width = 1920;
  doc.settings().output.height = 1080;

  const AccuracyReport editor = measureAccuracyFor(*doc.scene(), accuracySettings(doc, k.viewport), fewRounds());
  const Scene scene = loadScene(k.model);
  const AccuracyReport cli = measureAccuracyFor(scene, cliSettings(doc.current(), k.viewport, k.msaa), fewRounds());

  // Both at the viewport's size (within the renders' limit), which the report states.
  EXPECT_EQ(glm::ivec2(editor.width, editor.height), accuracyRenderSize(k.viewport.x, k.viewport.y)) << what;
  expectSameFigures(editor, cli, what);

  // And the figures say what MSAA does: against 16 samples a pixel, over the silhouette, 4 samples
  // leave well under half of the error of one (a coverage step of 1/4 against one of 1).
  const AccuracyChoice *off = msaaRow(editor, "0"), *four = msaaRow(editor, "4");
  ASSERT_TRUE(off && four) << what;
  ASSERT_TRUE(off->error.measured && four->error.measured) << what;
  EXPECT_LT(four->error.mean, 0.5 * off->error.mean) << what;
  EXPECT_EQ(off->current, k.msaa == 0) << what;
  EXPECT_EQ(four->current, k.msaa == 4) << what;
  std::printf("%s: MSAA off %.2f, 4x %.2f /255 (exact surface %.2f, %.2f)\n", what.c_str(), off->error.mean,
              four->error.mean, off->pixelError.mean, four->pixelError.mean);
}

INSTANTIATE_TEST_SUITE_P(TorusAndSphere, AccuracyPaths,
                         ::testing::Values(Case{"builtin:torus", {480, 360}, 0}, Case{"builtin:torus", {480, 360}, 4},
                                           Case{"builtin:torus", {300, 420}, 0}, Case{"builtin:torus", {300, 420}, 4},
                                           Case{"builtin:sphere", {480, 360}, 0}, Case{"builtin:sphere", {480, 360}, 4},
                                           Case{"builtin:sphere", {300, 420}, 0},
                                           Case{"builtin:sphere", {300, 420}, 4}));

}  // namespace
}  // namespace lightlab
