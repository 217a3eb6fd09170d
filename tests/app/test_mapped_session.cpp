// The session on BVH clips through a joint map, with zero-velocity (no plugin needed): window
// lengths in clip frames cover the model's frames at its own rate, and the forecast brought back
// is the last observed pose carried by the clip's true pelvis, computed here independently from
// the clip's FK rotations.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "model/predictor.h"
#include "motion/fk.h"
#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

struct Pose {
  std::vector<glm::dvec3> p;
  std::vector<glm::dmat3> r;
};

Pose fkFrame(const motion::Clip& clip, int frame) {
  Pose out;
  out.p.resize(size_t(clip.skeleton.jointCount()));
  out.r.resize(out.p.size());
  motion::poseFrame(clip.skeleton, clip.row(frame), false, motion::NonRootPositions::Replace,
                    out.p.data(), out.r.data());
  for (auto& q : out.p) q *= clip.units.mmPerUnit();
  return out;
}

TEST(MappedSession, ZeroVelocityIsTheLastPoseCarriedByTheTrueRoot) {
  for (const char* name :
       {"bandai1_walk_normal_001.bvh", "cmu_131_01_mj_style_start_walk_stop.bvh"}) {
    SCOPED_TRACE(name);
    app::Session s;
    ASSERT_TRUE(s.openClip(sharedData() + "/bvh/" + name).ok());
    auto zero = app::openPredictor(app::kZeroVelocity, app::datasetHint(s.clip().format));
    ASSERT_TRUE(zero.ok());
    const int inN = (*zero)->info().spec.inputN, outN = (*zero)->info().spec.outputN;
    ASSERT_TRUE(s.addTrack(std::move(*zero), app::kZeroVelocity).ok());
    ASSERT_NE(s.mapped(), nullptr);
    ASSERT_EQ(s.clip().up, motion::UpAxis::Y);  // so that display axes are file axes
    const double fc = s.clip().fps, fm = s.mapped()->modelFps();
    // The observed clip frames span the model's observed time, and no more than one frame extra.
    EXPECT_GE((s.inputN() - 1) / fc + 1e-9, (inN - 1) / fm);
    EXPECT_LT((s.inputN() - 2) / fc, (inN - 1) / fm);
    // The shown frames lie inside the predicted time, up to its end.
    EXPECT_LE(s.outputN() / fc, outN / fm + 1e-9);
    EXPECT_GT((s.outputN() + 1) / fc, outN / fm);

    const int pelvis = s.mapped()->binding().place[0].joint;
    const int start = s.lastStart() / 2, last = start + s.inputN() - 1;
    auto f = s.forecast(0, start);
    ASSERT_TRUE(f);
    Pose seen = fkFrame(s.clip(), last);
    double worst = 0.0;
    for (int d = 0; d < f->predicted.frames; ++d) {
      int frame = f->predicted.frameIndex[size_t(d)];
      EXPECT_EQ(frame, last + 1 + d);
      Pose now = fkFrame(s.clip(), frame);
      glm::dmat3 carry = now.r[size_t(pelvis)] * glm::transpose(seen.r[size_t(pelvis)]);
      for (int k = 0; k < s.clip().skeleton.jointCount(); ++k) {
        bool body = false;
        for (int a = k; a >= 0; a = s.clip().skeleton.joints[size_t(a)].parent) body |= a == pelvis;
        glm::dvec3 want =
            body ? now.p[size_t(pelvis)] + carry * (seen.p[size_t(k)] - seen.p[size_t(pelvis)])
                 : seen.p[size_t(k)];
        const float* got = f->predicted.at(d, k);
        worst = std::max(worst, glm::length(want - glm::dvec3(got[0], got[1], got[2])));
      }
    }
    EXPECT_LT(worst, 0.05);
    // The error grows with the horizon for a moving figure (scored on the mapped joints).
    EXPECT_GT(f->mpjpe.back(), f->mpjpe.front());
  }
}

TEST(MappedSession, ModelsOfAnotherJointSetAreRefused) {
  app::Session s;
  ASSERT_TRUE(s.openClip(sharedData() + "/bvh/bandai1_run_happy_001.bvh").ok());
  ASSERT_TRUE(s.addTrack(app::openPredictor(app::kZeroVelocity, model::Dataset::Cmu).value(),
                         app::kZeroVelocity)
                  .ok());
  Status other = s.addTrack(app::openPredictor(app::kZeroVelocity, model::Dataset::H36m).value(),
                            app::kZeroVelocity);
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.error().what.find("mapped to cmu-25"), std::string::npos) << other.error().what;
  // With the models gone, the clip maps to the next model's set.
  s.removeTrack(0);
  ASSERT_TRUE(s.addTrack(app::openPredictor(app::kZeroVelocity, model::Dataset::H36m).value(),
                         app::kZeroVelocity)
                  .ok());
  EXPECT_EQ(s.mapped()->binding().map.name, "bandai-h36m-22");
}

}  // namespace
}  // namespace mocast::testing

namespace mocast::testing {
namespace {

// Bandai's joint_Root never leaves the world origin while the body dashes away: drawing it would
// draw a bone from the origin to the pelvis, and following it would leave the figure off screen.
TEST(MappedSession, AStaticRootIsHiddenAndTheCameraFollowsThePelvis) {
  app::Session bandai;
  ASSERT_TRUE(bandai.openClip(sharedData() + "/bvh/bandai1_dash_active_001.bvh").ok());
  ASSERT_EQ(bandai.jointNames()[0], "joint_Root");
  ASSERT_EQ(bandai.hiddenJoints().size(), size_t(bandai.truth().joints));
  EXPECT_TRUE(bandai.hiddenJoints()[0]);
  for (size_t j = 1; j < bandai.hiddenJoints().size(); ++j) EXPECT_FALSE(bandai.hiddenJoints()[j]);
  EXPECT_EQ(bandai.jointNames()[size_t(bandai.followJoint())], "Hips");

  // A root that carries the motion (cgspeed's Hips) is drawn and followed.
  app::Session cgspeed;
  ASSERT_TRUE(cgspeed.openClip(sharedData() + "/bvh/cmu_01_01_playground_forward_jumps.bvh").ok());
  EXPECT_TRUE(cgspeed.hiddenJoints().empty());
  EXPECT_EQ(cgspeed.followJoint(), 0);
}

}  // namespace
}  // namespace mocast::testing

namespace mocast::testing {
namespace {

// The viewer's export forecasts on a snapshot: a window the original never computed must come
// out of the snapshot through the same joint map, so equal to the original's own forecast.
TEST(MappedSession, ASnapshotForecastsThroughTheSameMap) {
  app::Session s;
  ASSERT_TRUE(s.openClip(sharedData() + "/bvh/bandai1_walk_normal_001.bvh").ok());
  ASSERT_TRUE(s.addTrack(app::openPredictor(app::kZeroVelocity, model::Dataset::H36m).value(),
                         app::kZeroVelocity)
                  .ok());
  std::unique_ptr<app::Session> copy = s.snapshot();
  ASSERT_NE(copy->mapped(), nullptr);
  const int start = s.lastStart() / 2;
  auto made = copy->forecast(0, start), own = s.forecast(0, start);
  ASSERT_TRUE(made && own);
  ASSERT_EQ(made->predicted.xyz.size(), own->predicted.xyz.size());
  for (size_t i = 0; i < own->predicted.xyz.size(); ++i)
    ASSERT_EQ(made->predicted.xyz[i], own->predicted.xyz[i]) << i;
}

// A model of every fifth CMU frame (24 Hz) sees a BVH clip resampled to 24 Hz, and its window spans
// the clip frames of 10 model frames at that rate. Beside it a model of LTD's 60 Hz frames sees
// the clip at 60 Hz: its forecasts are those it makes alone, from the same prediction start. A
// CMU dataset clip is seen at the step of its first model.
TEST(MappedSession, ModelsOfTwoFrameStepsSeeTheClipEachAtItsOwnRate) {
  auto at24 = [] { return model::makeConstantVelocity(motion::cmu25(), 10, 25, 24.0, 5); };
  auto at60 = [] { return model::makeConstantVelocity(motion::cmu25(), 10, 25, 25.0); };
  const std::string clip = sharedData() + "/bvh/cmu_131_01_mj_style_start_walk_stop.bvh";
  app::Session both, alone;
  ASSERT_TRUE(both.openClip(clip).ok() && alone.openClip(clip).ok());
  ASSERT_TRUE(both.addTrack(at24(), app::kConstantVelocity).ok());
  EXPECT_DOUBLE_EQ(both.mapped()->modelFps(), 24.0);
  EXPECT_DOUBLE_EQ(both.mapped()->clipFps(), 120.0);
  EXPECT_EQ(both.inputN(), 9 * 5 + 1);
  EXPECT_EQ(both.outputN(), 25 * 5);
  Status added = both.addTrack(at60(), app::kConstantVelocity);
  ASSERT_TRUE(added.ok()) << added.error().format();
  EXPECT_EQ(both.modelRates(), (std::vector<double>{24.0, 60.0}));
  EXPECT_EQ(both.inputN(), 9 * 5 + 1);  // the longer of 46 and 19 clip frames
  EXPECT_EQ(both.outputN(), 25 * 5);
  ASSERT_TRUE(alone.addTrack(at60(), app::kConstantVelocity).ok());
  EXPECT_EQ(alone.inputN(), 9 * 2 + 1);
  for (int predictFrom : {60, 400, both.frameCount() - both.outputN()}) {
    auto mine = both.forecast(1, predictFrom - both.inputN());
    auto theirs = alone.forecast(0, predictFrom - alone.inputN());
    ASSERT_TRUE(mine && theirs);
    ASSERT_EQ(mine->predicted.frames, 25 * 2);
    ASSERT_EQ(mine->predicted.xyz.size(), theirs->predicted.xyz.size());
    for (size_t i = 0; i < mine->predicted.xyz.size(); ++i)
      ASSERT_FLOAT_EQ(mine->predicted.xyz[i], theirs->predicted.xyz[i]) << predictFrom;
  }
  // The 24 Hz model gone, the session is what the 60 Hz one makes alone.
  both.removeTrack(0);
  EXPECT_EQ(both.modelRates(), (std::vector<double>{60.0}));
  EXPECT_EQ(both.inputN(), alone.inputN());

  // A CMU dataset clip is seen at the first model's step: every fifth of the file's 359 rows for
  // the 24 Hz one, every second for LTD's; a model of the other step beside it is refused.
  app::Session dataset, ltd;
  const std::string text = sharedData() + "/cmu/test/walking/walking_1.txt";
  ASSERT_TRUE(dataset.openClip(text).ok() && ltd.openClip(text).ok());
  ASSERT_TRUE(dataset.addTrack(at24(), app::kConstantVelocity).ok());
  ASSERT_TRUE(ltd.addTrack(at60(), app::kConstantVelocity).ok());
  EXPECT_EQ(dataset.frameCount(), (359 + 4) / 5);
  EXPECT_EQ(ltd.frameCount(), (359 + 1) / 2);
  EXPECT_NEAR(dataset.realFrameMs(), 1000.0 * 5 / 120, 1e-9);
  Status refused = dataset.addTrack(at60(), app::kConstantVelocity);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().what.find("every second frame"), std::string::npos)
      << refused.error().what;
}

}  // namespace
}  // namespace mocast::testing
