// Joint maps from structure (see structure_map.h). One table per joint set gives each required
// dataset joint its role in a humanoid; a role resolves to a source joint where the skeleton has
// one, else to a synthesized place.
#include "motion/structure_map.h"

#include <cmath>

#include <glm/glm.hpp>

#include "motion/humanoid.h"

namespace mocast::motion {

namespace {

enum class Part {
  Pelvis,
  Hip,
  Knee,
  Ankle,
  Toe,
  ToeEnd,
  MidSpine,  // halfway up the spine
  Thorax,    // the spine's top, where the arms branch
  NeckBase,  // the first joint above the thorax
  MidNeck,   // halfway between the thorax and the head
  Head,
  HeadTop,
  Shoulder,
  Elbow,
  Wrist,
  Hand,
  HandEnd,
  Thumb,
};

struct Role {
  const char* target;  // the dataset joint's name (datasetJointName)
  Part part;
  int side;  // +1 left, -1 right, 0 the middle
};

// clang-format off
constexpr Role kH36mRoles[] = {
    {"Hips", Part::Pelvis, 0},
    {"RightUpLeg", Part::Hip, -1}, {"RightLeg", Part::Knee, -1}, {"RightFoot", Part::Ankle, -1},
    {"RightToeBase", Part::Toe, -1}, {"RightToeBase_Site", Part::ToeEnd, -1},
    {"LeftUpLeg", Part::Hip, 1}, {"LeftLeg", Part::Knee, 1}, {"LeftFoot", Part::Ankle, 1},
    {"LeftToeBase", Part::Toe, 1}, {"LeftToeBase_Site", Part::ToeEnd, 1},
    {"Spine1", Part::MidSpine, 0}, {"Neck", Part::NeckBase, 0}, {"Head", Part::Head, 0},
    {"Head_Site", Part::HeadTop, 0},
    {"LeftShoulder", Part::NeckBase, 0}, {"LeftArm", Part::Shoulder, 1},
    {"LeftForeArm", Part::Elbow, 1}, {"LeftHand", Part::Wrist, 1},
    {"LeftHandThumb_Site", Part::Thumb, 1}, {"L_Wrist_End", Part::HandEnd, 1},
    {"RightShoulder", Part::NeckBase, 0}, {"RightArm", Part::Shoulder, -1},
    {"RightForeArm", Part::Elbow, -1}, {"RightHand", Part::Wrist, -1},
    {"RightHandThumb_Site", Part::Thumb, -1}, {"R_Wrist_End", Part::HandEnd, -1},
};
constexpr Role kCmuRoles[] = {
    {"Hips", Part::Pelvis, 0},
    {"LeftUpLeg", Part::Hip, 1}, {"LeftLeg", Part::Knee, 1}, {"LeftFoot", Part::Ankle, 1},
    {"LeftToeBase", Part::Toe, 1}, {"LeftToe_End", Part::ToeEnd, 1},
    {"RightUpLeg", Part::Hip, -1}, {"RightLeg", Part::Knee, -1}, {"RightFoot", Part::Ankle, -1},
    {"RightToeBase", Part::Toe, -1}, {"RightToe_End", Part::ToeEnd, -1},
    {"Spine", Part::MidSpine, 0}, {"Spine1", Part::Thorax, 0}, {"Neck1", Part::MidNeck, 0},
    {"Head", Part::Head, 0}, {"Head_End", Part::HeadTop, 0},
    {"LeftArm", Part::Shoulder, 1}, {"LeftForeArm", Part::Elbow, 1}, {"LeftHand", Part::Wrist, 1},
    {"LeftHandIndex1", Part::Hand, 1}, {"LeftHandIndex1_End", Part::HandEnd, 1},
    {"LThumb_End", Part::Thumb, 1},
    {"RightArm", Part::Shoulder, -1}, {"RightForeArm", Part::Elbow, -1},
    {"RightHand", Part::Wrist, -1}, {"RightHandIndex1", Part::Hand, -1},
    {"RightHandIndex1_End", Part::HandEnd, -1}, {"RThumb_End", Part::Thumb, -1},
};
// clang-format on

// Where a synthesized joint goes, in fractions of the figure's height (the H3.6M and CMU
// skeletons' proportions).
constexpr double kHipHalfWidth = 0.075, kShoulderHalfWidth = 0.1;
constexpr double kToeAhead = 0.09, kToeTipAhead = 0.135, kToeBelowAnkle = 0.03;

// Frames of a clip the humanoid is looked for in, evenly spread.
constexpr int kPosesTried = 9;

struct Resolved {
  MapBinding::Place place;
  bool synthesized = false;
};

Resolved joint(int j) {
  Resolved r;
  r.place.joint = j;
  return r;
}
Resolved along(int from, int to, double t) {
  Resolved r;
  r.place.from = from, r.place.to = to, r.place.t = t;
  r.synthesized = true;
  return r;
}
class PartResolver {
 public:
  PartResolver(const Humanoid& h, const SkeletonPose& pose) : h_(h), pose_(pose) {}
  Resolved resolve(Part part, int side) const;

 private:
  const HumanoidLeg& legOf(int side) const { return h_.legs[side > 0 ? 0 : 1]; }
  const HumanoidArm& armOf(int side) const { return h_.arms[side > 0 ? 0 : 1]; }
  // The interior joint of `chain` (from `bottom` to `top`) nearest `fraction` of its length, when
  // one lies between a fifth and four fifths of the way; else -1.
  int nearAlong(const std::vector<int>& chain, int bottom, int top, double fraction) const;
  Resolved leg(Part part, int side) const;
  Resolved arm(Part part, int side) const;
  Resolved trunk(Part part) const;
  int neckBase() const { return h_.neck.empty() ? h_.thorax : h_.neck.front(); }
  // A point at `world` from joint `frame` in the pose, fixed in that joint's frame.
  Resolved offset(int frame, glm::dvec3 world) const {
    Resolved r;
    r.place.frame = frame;
    r.place.offset = glm::inverse(pose_.rotation[size_t(frame)]) * world;
    r.synthesized = true;
    return r;
  }

  const Humanoid& h_;
  const SkeletonPose& pose_;
};

int PartResolver::nearAlong(const std::vector<int>& chain, int bottom, int top,
                            double fraction) const {
  const glm::dvec3 a = h_.rest[size_t(bottom)], b = h_.rest[size_t(top)];
  const double length = glm::length(b - a);
  if (length <= 0) return -1;
  int best = -1;
  double nearest = 0.3;
  for (int j : chain) {
    if (j == bottom || j == top) continue;
    double f = glm::dot(h_.rest[size_t(j)] - a, b - a) / (length * length);
    if (f > 0.2 && f < 0.8 && std::fabs(f - fraction) < nearest)
      nearest = std::fabs(f - fraction), best = j;
  }
  return best;
}

Resolved PartResolver::leg(Part part, int side) const {
  const HumanoidLeg& l = legOf(side);
  const double H = h_.height;
  switch (part) {
    case Part::Hip:
      return l.hip >= 0 ? joint(l.hip)
                        : offset(h_.pelvis, double(side) * kHipHalfWidth * H * h_.left);
    case Part::Knee:
      return joint(l.knee);
    case Part::Ankle:
      return joint(l.ankle);
    case Part::Toe:
      return l.toe >= 0 ? joint(l.toe)
                        : offset(l.ankle, H * (kToeAhead * h_.forward - kToeBelowAnkle * h_.up));
    default:  // the toe's tip
      if (l.toeEnd >= 0) return joint(l.toeEnd);
      if (l.toe >= 0) return along(l.ankle, l.toe, 1.45);
      return offset(l.ankle, H * (kToeTipAhead * h_.forward - kToeBelowAnkle * h_.up));
  }
}

Resolved PartResolver::arm(Part part, int side) const {
  const HumanoidArm& a = armOf(side);
  switch (part) {
    case Part::Shoulder:
      return a.shoulder >= 0
                 ? joint(a.shoulder)
                 : offset(h_.thorax, double(side) * kShoulderHalfWidth * h_.height * h_.left);
    case Part::Elbow:
      return joint(a.elbow);
    case Part::Wrist:
      return joint(a.wrist);
    case Part::Hand:
      return a.hand >= 0 ? joint(a.hand) : along(a.elbow, a.wrist, 1.25);
    case Part::HandEnd:
      return a.handEnd >= 0 ? joint(a.handEnd) : along(a.elbow, a.wrist, 1.4);
    default:  // the thumb's tip: no skeleton here says which finger is the thumb
      return along(a.elbow, a.wrist, 1.3);
  }
}

Resolved PartResolver::trunk(Part part) const {
  switch (part) {
    case Part::Pelvis:
      return joint(h_.pelvis);
    case Part::MidSpine: {
      int j = nearAlong(h_.spine, h_.pelvis, h_.thorax, 0.5);
      return j >= 0 ? joint(j) : along(h_.pelvis, h_.thorax, 0.5);
    }
    case Part::Thorax:
      return joint(h_.thorax);
    case Part::NeckBase:
      return h_.neck.empty() ? along(h_.thorax, h_.head, 0.25) : joint(h_.neck.front());
    case Part::MidNeck: {
      int j = nearAlong(h_.neck, h_.thorax, h_.head, 0.5);
      return j >= 0 ? joint(j) : along(h_.thorax, h_.head, 0.5);
    }
    case Part::Head:
      return joint(h_.head);
    default:  // the head's top
      return h_.headTop >= 0 ? joint(h_.headTop) : along(neckBase(), h_.head, 2.0);
  }
}

Resolved PartResolver::resolve(Part part, int side) const {
  switch (part) {
    case Part::Hip:
    case Part::Knee:
    case Part::Ankle:
    case Part::Toe:
    case Part::ToeEnd:
      return leg(part, side);
    case Part::Shoulder:
    case Part::Elbow:
    case Part::Wrist:
    case Part::Hand:
    case Part::HandEnd:
    case Part::Thumb:
      return arm(part, side);
    default:
      return trunk(part);
  }
}

template <size_t N>
const Role* findRole(const Role (&roles)[N], const std::string& name) {
  for (const Role& r : roles)
    if (name == r.target) return &r;
  return nullptr;
}

const Role* roleOf(const JointSet& set, const std::string& name) {
  if (set.name == "h36m-22") return findRole(kH36mRoles, name);
  if (set.name == "cmu-25") return findRole(kCmuRoles, name);
  return nullptr;
}

}  // namespace

Result<MapBinding> bindByStructure(const Skeleton& source, const SkeletonPose& pose, UpAxis up,
                                   const JointSet& set, const std::string& clipPath,
                                   const std::vector<SkeletonPose>& sidePoses) {
  if (set.own)
    return makeError(clipPath, 0, 0, "a collection's own joints are matched by name",
                     "structure binding is for the shipped joint sets h36m-22 and cmu-25");
  MOCAST_ASSIGN_OR_RETURN(Humanoid h, findHumanoid(source, pose, up, clipPath, sidePoses));
  MapBinding b;
  b.map.name = std::string(kStructureMapName) + "-" + set.name;
  b.map.jointSet = set.name;
  b.map.skeleton = "found from the hierarchy and the first frame's pose";
  b.set = set;
  b.place.assign(size_t(set.skeletonJoints), {});
  b.synthesized.assign(size_t(set.skeletonJoints), false);
  b.datasetOf.assign(size_t(source.jointCount()), -1);
  PartResolver resolver(h, pose);
  std::vector<int> required = requiredTargets(set);
  b.required = int(required.size());
  for (int d : required) {
    const Role* role = roleOf(set, datasetJointName(set, d));
    if (!role) {
      b.missing.push_back(datasetJointName(set, d));
      continue;
    }
    Resolved r = resolver.resolve(role->part, role->side);
    b.place[size_t(d)] = r.place;
    b.synthesized[size_t(d)] = r.synthesized;
    ++b.covered;
    // A source joint that stands for several targets stands for a used one (as bindJointMap).
    if (int j = r.place.joint; j >= 0) {
      int& of = b.datasetOf[size_t(j)];
      if (of < 0 || (!set.isUsed(of) && set.isUsed(d))) of = d;
    }
  }
  for (int i = 0; i < source.jointCount(); ++i)
    if (b.datasetOf[size_t(i)] < 0 && !source.joints[size_t(i)].endSite)
      b.unmapped.push_back(source.joints[size_t(i)].name);
  return b;
}

Result<MapBinding> bindClipSkeleton(const std::vector<JointMap>& maps, const Clip& clip,
                                    const JointSet& set, std::string_view forced) {
  if (forced != kStructureMapName) {
    auto shipped = chooseJointMap(maps, clip.skeleton, set, forced, clip.path);
    if (shipped.ok() || !forced.empty() || set.own) return shipped;
  }
  // The parts are looked for in the first frame, which usually shows the figure standing, else
  // in later ones (a stride with one foot high, a crouch), else in the rest pose; every frame
  // tried helps tell left from right.
  std::vector<SkeletonPose> poses;
  for (int k = 0; k < kPosesTried; ++k)
    poses.push_back(framePose(clip, k * std::max(0, clip.frameCount - 1) / (kPosesTried - 1)));
  poses.push_back(restPose(clip.skeleton));
  Result<MapBinding> first =
      bindByStructure(clip.skeleton, poses[0], clip.up, set, clip.path, poses);
  if (first.ok()) return first;
  for (size_t k = 1; k < poses.size(); ++k)
    if (auto later = bindByStructure(clip.skeleton, poses[k], clip.up, set, clip.path, poses))
      return later;
  return first;
}

std::string synthesizedNames(const MapBinding& b) {
  std::string out;
  for (size_t d = 0; d < b.synthesized.size(); ++d)
    if (b.synthesized[d]) out += (out.empty() ? "" : ", ") + datasetJointName(b.set, int(d));
  return out;
}

}  // namespace mocast::motion
