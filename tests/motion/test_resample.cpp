// Resampling through local poses: a 120 Hz clip taken to 25 Hz and back matches the original FK
// at the shared frame times; 25 Hz samples between original frames match the FK positions
// interpolated in time; and slerp takes the short way round where Euler angles wrap at ±180°.
#include <glm/glm.hpp>

#include "motion/bvh_reader.h"
#include "motion/local_poses.h"
#include "motion_test_util.h"

namespace mocast::testing {
namespace {

// FK of every frame of `poses`, in mm (the clip's units).
std::vector<glm::dvec3> poseFk(const motion::Clip& clip, const motion::LocalPoses& poses,
                               int frame) {
  std::vector<glm::dvec3> p(size_t(poses.joints));
  size_t at = size_t(frame) * poses.joints;
  motion::poseWorld(clip.skeleton, &poses.rotation[at], &poses.offset[at], p.data());
  for (auto& q : p) q *= clip.units.mmPerUnit();
  return p;
}

glm::dvec3 fkAt(const motion::Positions& p, int f, int j) {
  return glm::dvec3(p.at(f, j)[0], p.at(f, j)[1], p.at(f, j)[2]);
}

TEST(Resample, From120To25AndBackMatchesAtSharedFrames) {
  auto clip = motion::loadClip(sharedData() + "/bvh/cmu_01_01_playground_forward_jumps.bvh");
  ASSERT_TRUE(clip.ok());
  ASSERT_DOUBLE_EQ(clip->fps, 120.0);
  motion::FkOptions fk;
  motion::Positions truth = motion::forwardKinematics(*clip, fk);
  motion::LocalPoses poses = motion::localPoses(*clip, motion::NonRootPositions::Replace);
  motion::LocalPoses at25 = motion::resamplePoses(poses, 25.0);
  motion::LocalPoses back = motion::resamplePoses(at25, 120.0);
  EXPECT_EQ(at25.frames, int(std::floor((clip->frameCount - 1) / 120.0 * 25.0)) + 1);
  // 120 and 25 Hz share a frame every 0.2 s: 24 frames at 120 Hz, 5 at 25 Hz.
  double worst = 0.0;
  int shared = 0;
  for (int f = 0; f < back.frames && f < truth.frames; f += 24, ++shared) {
    std::vector<glm::dvec3> p = poseFk(*clip, back, f);
    for (int j = 0; j < truth.joints; ++j)
      worst = std::max(worst, glm::length(p[size_t(j)] - fkAt(truth, f, j)));
  }
  EXPECT_GT(shared, 100);
  EXPECT_LT(worst, 1.0);
}

TEST(Resample, SamplesBetweenFramesFollowTheMotion) {
  auto clip = motion::loadClip(sharedData() + "/bvh/cmu_131_01_mj_style_start_walk_stop.bvh");
  ASSERT_TRUE(clip.ok());
  motion::Positions truth = motion::forwardKinematics(*clip, {});
  motion::LocalPoses at25 =
      motion::resamplePoses(motion::localPoses(*clip, motion::NonRootPositions::Replace), 25.0);
  // A 25 Hz frame k lies at 120 Hz frame 4.8 k: compare with the original positions interpolated
  // linearly in time. Over 1/120 s the two can only differ by the curvature of the motion.
  std::vector<double> errors;
  for (int k = 0; k < at25.frames; ++k) {
    double x = k * 120.0 / 25.0;
    int a = int(x), b = std::min(a + 1, truth.frames - 1);
    double w = x - a;
    std::vector<glm::dvec3> p = poseFk(*clip, at25, k);
    for (int j = 0; j < truth.joints; ++j) {
      errors.push_back(
          glm::length(p[size_t(j)] - glm::mix(fkAt(truth, a, j), fkAt(truth, b, j), w)));
    }
  }
  // A few capture glitches (a joint flipping between two frames) stand out; the bulk must not.
  std::sort(errors.begin(), errors.end());
  double mean = 0.0;
  for (double e : errors) mean += e / errors.size();
  EXPECT_LT(mean, 1.0);
  EXPECT_LT(errors[errors.size() * 99 / 100], 5.0);
}

// One bone turning about Y from 170° to −170° (Euler values wrap): halfway, slerp puts it at
// 180°, where a lerp of the angles would swing it back through 0°.
TEST(Resample, SlerpTakesTheShortWayRound) {
  const std::string text =
      "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation "
      "Yrotation Xrotation\nJOINT Arm\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
      "End Site\n{\nOFFSET 100 0 0\n}\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.5\n"
      "0 0 0 0 0 0 0 170 0\n0 0 0 0 0 0 0 -170 0\n";
  auto clip = motion::parseBvh("wrap.bvh", text);
  ASSERT_TRUE(clip.ok()) << clip.error().format();
  motion::LocalPoses poses = motion::localPoses(*clip, motion::NonRootPositions::Replace);
  std::vector<glm::dquat> rot(3);
  std::vector<glm::dvec3> off(3), world(3);
  motion::samplePose(poses, 0.25, rot.data(), off.data());
  motion::poseWorld(clip->skeleton, rot.data(), off.data(), world.data());
  // The tip of a 100-unit bone along +X turned 180° about Y is at (−100, 0, 0).
  EXPECT_NEAR(world[2].x, -100.0, 1e-6);
  EXPECT_NEAR(world[2].z, 0.0, 1e-6);
  // And at the frames themselves, the sampled pose is the clip's own FK.
  motion::Positions truth = motion::forwardKinematics(*clip, {});
  motion::samplePose(poses, 0.5, rot.data(), off.data());
  motion::poseWorld(clip->skeleton, rot.data(), off.data(), world.data());
  EXPECT_NEAR(world[2].x * clip->units.mmPerUnit(), truth.at(1, 2)[0], 1e-3);
  EXPECT_NEAR(world[2].z * clip->units.mmPerUnit(), truth.at(1, 2)[2], 1e-3);
}

}  // namespace
}  // namespace mocast::testing
