// Tables for the H3.6M and CMU exp-map skeletons. Offsets and parents are LearnTrajDep's
// (`_some_variables` and `_some_variables_cmu`); H3.6M names are the dataset's own, CMU names
// follow the cgspeed BVH conversion where a joint has a counterpart there.
#include "motion/dataset_skeletons.h"

#include <array>

namespace mocast::motion {

namespace {

struct JointRow {
  const char* name;
  int parent;
  double x, y, z;
};

Skeleton build(const JointRow* rows, int count, double scale) {
  Skeleton s;
  for (int i = 0; i < count; ++i) {
    std::vector<Channel> channels;
    if (i == 0) channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    channels.insert(channels.end(), {Channel::ExpmapX, Channel::ExpmapY, Channel::ExpmapZ});
    s.addJoint(rows[i].name, rows[i].parent, glm::dvec3(rows[i].x, rows[i].y, rows[i].z) * scale,
               std::move(channels));
  }
  return s;
}

constexpr JointRow kH36m[32] = {
    {"Hips", -1, 0, 0, 0},
    {"RightUpLeg", 0, -132.948591, 0, 0},
    {"RightLeg", 1, 0, -442.894612, 0},
    {"RightFoot", 2, 0, -454.206447, 0},
    {"RightToeBase", 3, 0, 0, 162.767078},
    {"Site", 4, 0, 0, 74.999437},
    {"LeftUpLeg", 0, 132.948826, 0, 0},
    {"LeftLeg", 6, 0, -442.894413, 0},
    {"LeftFoot", 7, 0, -454.206590, 0},
    {"LeftToeBase", 8, 0, 0, 162.767426},
    {"Site", 9, 0, 0, 74.999948},
    {"Spine", 0, 0, 0.100000, 0},
    {"Spine1", 11, 0, 233.383263, 0},
    {"Neck", 12, 0, 257.077681, 0},
    {"Head", 13, 0, 121.134938, 0},
    {"Site", 14, 0, 115.002227, 0},
    {"LeftShoulder", 12, 0, 257.077681, 0},
    {"LeftArm", 16, 0, 151.034226, 0},
    {"LeftForeArm", 17, 0, 278.882773, 0},
    {"LeftHand", 18, 0, 251.733451, 0},
    {"LeftHandThumb", 19, 0, 0, 0},
    {"Site", 20, 0, 0, 99.999627},
    {"L_Wrist_End", 19, 0, 100.000188, 0},
    {"Site", 22, 0, 0, 0},
    {"RightShoulder", 12, 0, 257.077681, 0},
    {"RightArm", 24, 0, 151.031437, 0},
    {"RightForeArm", 25, 0, 278.892924, 0},
    {"RightHand", 26, 0, 251.728680, 0},
    {"RightHandThumb", 27, 0, 0, 0},
    {"Site", 28, 0, 0, 99.999888},
    {"R_Wrist_End", 27, 0, 137.499922, 0},
    {"Site", 30, 0, 0, 0},
};

constexpr JointRow kCmu[38] = {
    {"Hips", -1, 0, 0, 0},
    {"LHipJoint", 0, 0, 0, 0},
    {"LeftUpLeg", 1, 1.65674, -1.80282, 0.62477},
    {"LeftLeg", 2, 2.59720, -7.13576, 0},
    {"LeftFoot", 3, 2.49236, -6.84770, 0},
    {"LeftToeBase", 4, 0.19704, -0.54136, 2.14581},
    {"LeftToe_End", 5, 0, 0, 1.11249},
    {"RHipJoint", 0, 0, 0, 0},
    {"RightUpLeg", 7, -1.61070, -1.80282, 0.62476},
    {"RightLeg", 8, -2.59502, -7.12977, 0},
    {"RightFoot", 9, -2.46780, -6.78024, 0},
    {"RightToeBase", 10, -0.23024, -0.63258, 2.13368},
    {"RightToe_End", 11, 0, 0, 1.11569},
    {"LowerBack", 0, 0, 0, 0},
    {"Spine", 13, 0.01961, 2.05450, -0.14112},
    {"Spine1", 14, 0.01021, 2.06436, -0.05921},
    {"Neck", 15, 0, 0, 0},
    {"Neck1", 16, 0.00713, 1.56711, 0.14968},
    {"Head", 17, 0.03429, 1.56041, -0.10006},
    {"Head_End", 18, 0.01305, 1.62560, -0.05265},
    {"LeftShoulder", 15, 0, 0, 0},
    {"LeftArm", 20, 3.54205, 0.90436, -0.17364},
    {"LeftForeArm", 21, 4.86513, 0, 0},
    {"LeftHand", 22, 3.35554, 0, 0},
    {"LeftFingerBase", 23, 0, 0, 0},
    {"LeftHandIndex1", 24, 0.66117, 0, 0},
    {"LeftHandIndex1_End", 25, 0.53306, 0, 0},
    {"LThumb", 23, 0, 0, 0},
    {"LThumb_End", 27, 0.54120, 0, 0.54120},
    {"RightShoulder", 15, 0, 0, 0},
    {"RightArm", 29, -3.49802, 0.75994, -0.32616},
    {"RightForeArm", 30, -5.02649, 0, 0},
    {"RightHand", 31, -3.36431, 0, 0},
    {"RightFingerBase", 32, 0, 0, 0},
    {"RightHandIndex1", 33, -0.73041, 0, 0},
    {"RightHandIndex1_End", 34, -0.58887, 0, 0},
    {"RThumb", 32, 0, 0, 0},
    {"RThumb_End", 36, -0.59786, 0, 0.59786},
};

}  // namespace

Skeleton h36mSkeleton() {
  return build(kH36m, 32, 1.0);
}
Skeleton cmuSkeleton() {
  Skeleton s = build(kCmu, 38, 70.0);
  s.rootTranslationScale = 70.0;
  return s;
}

}  // namespace mocast::motion
