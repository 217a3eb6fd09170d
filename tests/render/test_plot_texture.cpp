// The rolling-error plot drawn from its cached texture (PlotTexture) must look like the plot drawn
// straight into the frame, and must follow its data: a changed series paints the texture again,
// an unchanged one does not. The series is zero-velocity's rolling error over a real CMU clip.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "render/gl.h"

#include <imgui.h>

#include "render/gl_check.h"
#include "render/image.h"
#include "render/offscreen_context.h"
#include "render/overlay.h"
#include "render/renderer.h"
#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"
#include "viewer/flat_fills.h"
#include "viewer/plot_texture.h"
#include "viewer/plot_widgets.h"

namespace mocast::app {
namespace {

constexpr int kWidth = 420, kHeight = 160;

std::vector<float> rollingErrorOfARealClip() {
  Session session;
  EXPECT_TRUE(session.openClip(testing::sharedData() + "/cmu/test/walking/walking_1.txt").ok());
  auto predictor = openPredictor(kZeroVelocity, model::Dataset::Cmu);
  EXPECT_TRUE(predictor.ok());
  EXPECT_TRUE(session.addTrack(std::move(*predictor), kZeroVelocity).ok());
  session.computeAll();
  return session.rollingError(0);
}

class PlotTextureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto context = render::OffscreenContext::create(kWidth, kHeight);
    ASSERT_TRUE(context.ok());
    context_ = std::move(*context);
    imgui_ = std::make_unique<render::OffscreenImGui>();
    ASSERT_TRUE(imgui_->ok());
  }
  void TearDown() override {
    cache_.release();
    imgui_.reset();
  }

  // One frame holding only the plot, drawn from `cache` or straight.
  render::Image draw(const std::vector<PlotSeries>& series, PlotTexture* cache) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, kWidth, kHeight);
    glClearColor(30 / 255.0f, 32 / 255.0f, 36 / 255.0f, 1.0f);  // the plot's own background
    glClear(GL_COLOR_BUFFER_BIT);
    imgui_->begin(kWidth, kHeight);
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(kWidth, kHeight));
    ImGui::Begin("plot", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground);
    LinePlotSpec spec;
    spec.id = "rolling";
    spec.height = kHeight - 20;
    spec.cursor = 40;
    spec.cache = cache;
    linePlot(spec, series);
    ImGui::End();
    takeFlatFills();  // the background is cleared above
    imgui_->end();
    return render::Renderer().readPixels(0, kWidth, kHeight);
  }

  std::unique_ptr<render::OffscreenContext> context_;
  std::unique_ptr<render::OffscreenImGui> imgui_;
  PlotTexture cache_;
};

TEST_F(PlotTextureTest, CachedPlotLooksLikeTheDirectOneAndFollowsItsData) {
  std::vector<float> rolling = rollingErrorOfARealClip();
  ASSERT_GT(rolling.size(), 100u);
  const glm::vec4 pink(0.8f, 0.47f, 0.65f, 1.0f);
  // Both drawing paths of a series: every value (lines) and every 4th (an envelope per column,
  // as for a long clip).
  for (bool envelope : {false, true}) {
    std::vector<float> values = rolling;
    if (envelope)
      while (values.size() < 4 * kWidth)
        values.insert(values.end(), rolling.begin(), rolling.end());
    std::vector<PlotSeries> series{{"zero-velocity", pink, values}};
    render::Image direct = draw(series, nullptr);
    render::Image cached = draw(series, &cache_);
    EXPECT_LT(render::differingPixelShare(direct, cached, 8), 0.005) << "envelope " << envelope;
    // The plot is not empty: its series differs from an empty plot.
    render::Image empty = draw({{"zero-velocity", pink, {}}}, nullptr);
    EXPECT_GT(render::differingPixelShare(direct, empty, 8), 0.01) << "envelope " << envelope;

    // Change a stretch of the series: the cached plot must show the new data, not the old.
    for (size_t i = values.size() / 3; i < values.size() / 2; ++i) values[i] *= 0.3f;
    series[0].values = values;
    render::Image changedDirect = draw(series, nullptr);
    render::Image changedCached = draw(series, &cache_);
    EXPECT_GT(render::differingPixelShare(changedCached, cached, 8), 0.005);
    EXPECT_LT(render::differingPixelShare(changedDirect, changedCached, 8), 0.005);
  }
  EXPECT_EQ(render::glErrorCount(), 0);
}

TEST_F(PlotTextureTest, PaintsAgainOnlyWhenTheKeyOrTheSizeChanges) {
  int paints = 0;
  auto frame = [&](uint64_t key, float width) {
    imgui_->begin(kWidth, kHeight);
    cache_.draw(*ImGui::GetForegroundDrawList(), ImVec2(10, 10), ImVec2(10 + width, 90), key,
                IM_COL32(30, 32, 36, 255), [&](ImDrawList& list) {
                  ++paints;
                  list.AddLine(ImVec2(10, 10), ImVec2(10 + width, 90), IM_COL32_WHITE, 2.0f);
                });
    imgui_->end();
  };
  frame(1, 200);
  frame(1, 200);
  EXPECT_EQ(paints, 1);
  frame(2, 200);
  EXPECT_EQ(paints, 2);
  frame(2, 150);
  EXPECT_EQ(paints, 3);
  frame(2, 150);
  EXPECT_EQ(paints, 3);
  EXPECT_EQ(render::glErrorCount(), 0);
}

}  // namespace
}  // namespace mocast::app
