// Finding a humanoid from structure (see humanoid.h). The feet are the two lowest leaves on
// different branches, the pelvis where those branches meet, the head the highest leaf above it;
// the arms are the two longest branches off the spine between them. Along a limb, the two
// consecutive bones of greatest total length are the thigh and shin (upper arm and forearm).
#include "motion/humanoid.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <glm/glm.hpp>

#include "motion/local_poses.h"

namespace mocast::motion {

namespace {

// Fractions of the figure's height that tell the parts apart.
constexpr double kPelvisAboveFeet = 0.3;  // the legs' branch point is this far above the feet
constexpr double kLegRise = 0.05;         // no joint of a leg rises above its hip by more
constexpr double kArmReach = 0.2;         // an arm reaches at least this far from the spine

class Tree {
 public:
  Tree(const Skeleton& s, const std::vector<glm::dvec3>& pose, glm::dvec3 up)
      : s_(s), up_(up), rest_(pose) {
    children_.resize(s.joints.size());
    for (int j = 0; j < s.jointCount(); ++j)
      if (int p = s.joints[size_t(j)].parent; p >= 0) children_[size_t(p)].push_back(j);
  }
  const std::vector<glm::dvec3>& rest() const { return rest_; }
  const std::vector<int>& children(int j) const { return children_[size_t(j)]; }
  double height(int j) const { return glm::dot(rest_[size_t(j)], up_); }
  double bone(int j) const {
    int p = s_.joints[size_t(j)].parent;
    return p < 0 ? 0.0 : glm::length(rest_[size_t(j)] - rest_[size_t(p)]);
  }
  bool isLeaf(int j) const { return children_[size_t(j)].empty(); }
  bool descends(int j, int ancestor) const {  // ancestor-or-self
    for (; j >= 0; j = s_.joints[size_t(j)].parent)
      if (j == ancestor) return true;
    return false;
  }
  int commonAncestor(int a, int b) const {
    for (; a >= 0; a = s_.joints[size_t(a)].parent)
      if (descends(b, a)) return a;
    return -1;
  }
  // The joints below `top` down to `bottom` (included), top first.
  std::vector<int> chain(int top, int bottom) const {
    std::vector<int> out;
    for (int j = bottom; j >= 0 && j != top; j = s_.joints[size_t(j)].parent) out.push_back(j);
    std::reverse(out.begin(), out.end());
    return out;
  }
  double reach(int top, int bottom) const {
    double sum = 0.0;
    for (int j : chain(top, bottom)) sum += bone(j);
    return sum;
  }
  const std::string& name(int j) const { return s_.joints[size_t(j)].name; }
  int count() const { return s_.jointCount(); }

 private:
  const Skeleton& s_;
  glm::dvec3 up_;
  std::vector<glm::dvec3> rest_;
  std::vector<std::vector<int>> children_;
};

// +1 left, -1 right, 0 unknown: "LeftUpLeg", "lhip", "UpperLeg_L", "thigh.l", "L_Knee".
int sideFromName(const std::string& raw) {
  std::string n;
  for (char c : raw) n += char(std::tolower(static_cast<unsigned char>(c)));
  if (n.find("left") != std::string::npos) return 1;
  if (n.find("right") != std::string::npos) return -1;
  auto marked = [&](char side) {
    const size_t last = n.size() - 1;
    if (n.size() >= 2 && n[last] == side && !std::isalnum(static_cast<unsigned char>(n[last - 1])))
      return true;
    if (n.size() >= 2 && n[0] == side && !std::isalnum(static_cast<unsigned char>(n[1])))
      return true;
    // "LHipJoint", "lShldr", "lhip": a lone side letter before a body word.
    return n.size() >= 4 && n[0] == side && std::isupper(static_cast<unsigned char>(raw[1]));
  };
  if (marked('l')) return 1;
  if (marked('r')) return -1;
  static const char* kLimbs[] = {"hip",   "knee",   "foot",     "ankle",    "toe",     "thigh",
                                 "shin",  "collar", "clavicle", "shoulder", "shldr",   "arm",
                                 "elbow", "hand",   "wrist",    "leg",      "forearm", "upleg"};
  for (const char* limb : kLimbs) {
    if (n.rfind(std::string("l") + limb, 0) == 0) return 1;
    if (n.rfind(std::string("r") + limb, 0) == 0) return -1;
  }
  return 0;
}

// The two consecutive bones of greatest length along `chain` (below `top`): returns the index of
// the first bone's end joint (the knee or elbow), or -1 when the chain is too short.
int limbMiddle(const Tree& t, const std::vector<int>& chain) {
  int best = -1;
  double most = 0.0;
  for (size_t k = 0; k + 1 < chain.size(); ++k) {
    double sum = t.bone(chain[k]) + t.bone(chain[k + 1]);
    if (sum > most) most = sum, best = int(k);
  }
  return best;
}

// The next joint along `chain` after index `from` that lies away from chain[from].
int nextApart(const Tree& t, const std::vector<int>& chain, size_t from) {
  for (size_t k = from + 1; k < chain.size(); ++k)
    if (glm::length(t.rest()[size_t(chain[k])] - t.rest()[size_t(chain[from])]) > 1e-6)
      return int(k);
  return -1;
}

HumanoidLeg legFromChain(const Tree& t, const std::vector<int>& chain) {
  HumanoidLeg leg;
  int k = limbMiddle(t, chain);  // chain[k] ends the thigh: the knee
  if (k < 0) return leg;
  leg.hip = k > 0 ? chain[size_t(k) - 1] : -1;
  leg.knee = chain[size_t(k)];
  leg.ankle = chain[size_t(k) + 1];
  int toe = nextApart(t, chain, size_t(k) + 1);
  if (toe >= 0) {
    leg.toe = chain[size_t(toe)];
    int end = nextApart(t, chain, size_t(toe));
    if (end >= 0) leg.toeEnd = chain.back();
  }
  return leg;
}

// The joint before chain[from] that lies away from it, or -1.
int previousApart(const Tree& t, const std::vector<int>& chain, int from) {
  for (int k = from - 1; k >= 0; --k)
    if (glm::length(t.rest()[size_t(chain[size_t(k)])] - t.rest()[size_t(chain[size_t(from)])]) >
        1e-6)
      return k;
  return -1;
}

// The wrist is where the hand branches into fingers, when it does (a clavicle can be as long as a
// forearm, so bone lengths alone may take the clavicle for the upper arm); else the two longest
// consecutive bones are the upper arm and forearm.
HumanoidArm armFromChain(const Tree& t, const std::vector<int>& chain) {
  HumanoidArm arm;
  int wrist = -1, elbow = -1, shoulder = -1;
  for (size_t k = 2; k + 1 < chain.size() && wrist < 0; ++k)
    if (t.children(chain[k]).size() >= 2) wrist = int(k);
  if (wrist >= 0) elbow = previousApart(t, chain, wrist);
  if (elbow >= 0) {
    shoulder = previousApart(t, chain, elbow);
  } else {
    int k = limbMiddle(t, chain);
    if (k < 0) return arm;
    shoulder = k - 1, elbow = k, wrist = k + 1;
  }
  arm.shoulder = shoulder >= 0 ? chain[size_t(shoulder)] : -1;
  if (shoulder > 0) arm.clavicle = chain[0];
  arm.elbow = chain[size_t(elbow)];
  arm.wrist = chain[size_t(wrist)];
  int hand = nextApart(t, chain, size_t(wrist));
  if (hand >= 0) {
    arm.hand = chain[size_t(hand)];
    if (nextApart(t, chain, size_t(hand)) >= 0) arm.handEnd = chain.back();
  }
  return arm;
}

// The steps of findHumanoid, in order; each fills part of `h` or says what is missing.
class HumanoidFinder {
 public:
  HumanoidFinder(const Skeleton& s, const SkeletonPose& pose, UpAxis up, const std::string& path,
                 const std::vector<SkeletonPose>& sidePoses)
      : s_(s),
        path_(path),
        up_(up == UpAxis::Z ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0)),
        tree_(s, pose.position, up_) {
    votes_.push_back(&pose.position);
    for (const SkeletonPose& p : sidePoses) votes_.push_back(&p.position);
  }
  Result<Humanoid> find();

 private:
  Error notHumanoid(const std::string& what) const {
    return makeError(path_, 0, 0, "not a humanoid skeleton: " + what,
                     "a clip needs two legs and two arms below and beside a head; for another "
                     "figure, train a model on its own joints (\"joint_set\": \"collection\")");
  }
  Status findFeet();
  bool onLeg(int j) const;
  Status findTopCandidates();
  void takeTop(int top);
  Status findArms();
  void findNeckAndHead();
  Status findSides();

  const Skeleton& s_;
  const std::string& path_;
  glm::dvec3 up_;
  Tree tree_;
  Humanoid h_;
  int feet_[2] = {-1, -1}, top_ = -1;
  std::vector<int> tops_;                              // candidates for top_, highest first
  std::vector<const std::vector<glm::dvec3>*> votes_;  // the poses that tell left from right
  std::vector<int> topPath_;                           // pelvis → top leaf
  std::vector<int> armLeaves_;
};

Status HumanoidFinder::findFeet() {
  std::vector<int> leaves;
  for (int j = 0; j < tree_.count(); ++j)
    if (tree_.isLeaf(j)) leaves.push_back(j);
  if (leaves.size() < 5)
    return notHumanoid("it has " + std::to_string(leaves.size()) +
                       " end joints; two feet, two hands and a head make five");
  std::stable_sort(leaves.begin(), leaves.end(),
                   [&](int a, int b) { return tree_.height(a) < tree_.height(b); });
  const double low = tree_.height(leaves.front());
  h_.height = tree_.height(leaves.back()) - low;
  feet_[0] = leaves.front();
  // A leg hangs from where it branches: nothing along it rises above that joint (a hand low
  // beside the hips hangs from the shoulder, above the pelvis). So the second foot may be lifted,
  // in a stride or a hop, as long as it stays below the branch.
  auto hangsFrom = [&](int top, int leaf) {
    for (int j : tree_.chain(top, leaf))
      if (tree_.height(j) > tree_.height(top) + kLegRise * h_.height) return false;
    return true;
  };
  for (size_t i = 1; i < leaves.size() && feet_[1] < 0; ++i) {
    int c = tree_.commonAncestor(feet_[0], leaves[i]);
    if (c >= 0 && tree_.height(c) - low > kPelvisAboveFeet * h_.height && hangsFrom(c, leaves[i]) &&
        hangsFrom(c, feet_[0]))
      feet_[1] = leaves[i];
  }
  if (feet_[1] < 0)
    return notHumanoid("no second leg: nothing else reaches the floor beside " +
                       tree_.name(feet_[0]) + " from a branch above it");
  h_.pelvis = tree_.commonAncestor(feet_[0], feet_[1]);
  return okStatus();
}

bool HumanoidFinder::onLeg(int j) const {
  for (int foot : feet_)
    if (tree_.commonAncestor(j, foot) != h_.pelvis) return true;
  return false;
}

// The end joints above the pelvis and off both legs, highest first: the first is the top of the
// head unless a hand is raised above it. Where the legs meet below the spine's branch (a
// "pelvis" joint under the hips), the pelvis is the joint the spine and the legs hang from.
Status HumanoidFinder::findTopCandidates() {
  for (;;) {
    for (int j = 0; j < tree_.count(); ++j)
      if (tree_.isLeaf(j) && tree_.descends(j, h_.pelvis) && !onLeg(j) &&
          tree_.height(j) > tree_.height(h_.pelvis))
        tops_.push_back(j);
    int parent = s_.joints[size_t(h_.pelvis)].parent;
    if (!tops_.empty() || parent < 0) break;
    h_.pelvis = parent;
  }
  if (tops_.empty())
    return notHumanoid("nothing rises above the legs' branch " + tree_.name(h_.pelvis) +
                       ": no spine or head");
  std::stable_sort(tops_.begin(), tops_.end(),
                   [&](int a, int b) { return tree_.height(a) > tree_.height(b); });
  return okStatus();
}

// The spine's path to `top`, and the other end joints off the legs: the arms' candidates.
void HumanoidFinder::takeTop(int top) {
  top_ = top;
  topPath_ = tree_.chain(h_.pelvis, top_);
  topPath_.insert(topPath_.begin(), h_.pelvis);
  armLeaves_.clear();
  for (int j = 0; j < tree_.count(); ++j)
    if (tree_.isLeaf(j) && j != top_ && tree_.descends(j, h_.pelvis) && !onLeg(j))
      armLeaves_.push_back(j);
}

// The two branches off the spine that reach farthest; the thorax is where they leave it.
Status HumanoidFinder::findArms() {
  struct Branch {
    int base = -1, first = -1, leaf = -1;  // spine joint, first joint off it, farthest leaf
    double reach = 0.0;
  };
  std::vector<Branch> branches;
  for (int leaf : armLeaves_) {
    int base = -1;
    for (int j : topPath_)
      if (tree_.descends(leaf, j)) base = j;
    if (base == h_.pelvis || base == top_) continue;
    std::vector<int> c = tree_.chain(base, leaf);
    double reach = tree_.reach(base, leaf);
    auto same = std::find_if(branches.begin(), branches.end(),
                             [&](const Branch& b) { return b.first == c.front(); });
    if (same == branches.end())
      branches.push_back({base, c.front(), leaf, reach});
    else if (reach > same->reach)
      same->leaf = leaf, same->reach = reach;
  }
  std::stable_sort(branches.begin(), branches.end(),
                   [](const Branch& a, const Branch& b) { return a.reach > b.reach; });
  while (!branches.empty() && branches.back().reach < kArmReach * h_.height) branches.pop_back();
  if (branches.size() < 2)
    return notHumanoid(
        "found " + std::to_string(branches.size()) +
        " arm(s) off the spine; a humanoid has two that reach a fifth of its height");
  auto along = [&](int j) {
    return int(std::find(topPath_.begin(), topPath_.end(), j) - topPath_.begin());
  };
  h_.thorax =
      along(branches[0].base) > along(branches[1].base) ? branches[0].base : branches[1].base;
  for (int a = 0; a < 2; ++a)
    h_.arms[a] =
        armFromChain(tree_, tree_.chain(branches[size_t(a)].base, branches[size_t(a)].leaf));
  if (h_.arms[0].wrist < 0 || h_.arms[1].wrist < 0)
    return notHumanoid("an arm has fewer than two bones below the shoulder");
  return okStatus();
}

// Above the thorax: the head is the first joint that branches (a face, a jaw) or else the top
// joint's parent; the joints between are the neck.
void HumanoidFinder::findNeckAndHead() {
  size_t t = size_t(std::find(topPath_.begin(), topPath_.end(), h_.thorax) - topPath_.begin());
  h_.spine.assign(topPath_.begin(), topPath_.begin() + long(t) + 1);
  size_t head = topPath_.size() - 1;
  if (topPath_.size() - t > 2) head = topPath_.size() - 2;
  for (size_t k = t + 1; k + 1 < topPath_.size(); ++k)
    if (tree_.children(topPath_[k]).size() >= 2) {
      head = k;
      break;
    }
  h_.head = topPath_[head];
  // An end joint on the head itself (some exporters' zero-length Head_End) is no head top.
  const double rise = glm::length(tree_.rest()[size_t(top_)] - tree_.rest()[size_t(h_.head)]);
  h_.headTop = head + 1 < topPath_.size() && rise > 1e-3 * h_.height ? top_ : -1;
  h_.neck.assign(topPath_.begin() + long(t) + 1, topPath_.begin() + long(head));
}

// Left is up × forward, forward the way the toes point; names decide only where that cannot.
// Where the figure faces in `pose`: the toes ahead of the ankles and the knees ahead of the
// hip-ankle lines, flattened onto the floor (zero when the pose shows neither).
glm::dvec3 facing(const Humanoid& h, const std::vector<glm::dvec3>& p, glm::dvec3 up) {
  glm::dvec3 forward(0.0);
  for (const HumanoidLeg& leg : h.legs) {
    if (leg.toe >= 0) forward += p[size_t(leg.toe)] - p[size_t(leg.ankle)];
    if (leg.hip >= 0)
      forward += p[size_t(leg.knee)] - 0.5 * (p[size_t(leg.hip)] + p[size_t(leg.ankle)]);
  }
  return forward - glm::dot(forward, up) * up;
}

// Left is up × forward. Each pose votes for the side of the first leg's hip and the first arm's
// shoulder, weighted by how clearly it shows it; names decide only where no pose does.
Status HumanoidFinder::findSides() {
  for (int l = 0; l < 2; ++l) h_.legs[l] = legFromChain(tree_, tree_.chain(h_.pelvis, feet_[l]));
  if (h_.legs[0].ankle < 0 || h_.legs[1].ankle < 0)
    return notHumanoid("a leg has fewer than two bones below the hip");
  const int hips[2] = {h_.legs[0].hip >= 0 ? h_.legs[0].hip : h_.legs[0].knee,
                       h_.legs[1].hip >= 0 ? h_.legs[1].hip : h_.legs[1].knee};
  const int shoulders[2] = {h_.arms[0].shoulder >= 0 ? h_.arms[0].shoulder : h_.arms[0].elbow,
                            h_.arms[1].shoulder >= 0 ? h_.arms[1].shoulder : h_.arms[1].elbow};
  double legVote = 0.0, armVote = 0.0;
  for (const std::vector<glm::dvec3>* p : votes_) {
    glm::dvec3 left = glm::cross(up_, facing(h_, *p, up_));
    legVote += glm::dot((*p)[size_t(hips[0])] - (*p)[size_t(hips[1])], left);
    armVote += glm::dot((*p)[size_t(shoulders[0])] - (*p)[size_t(shoulders[1])], left);
  }
  auto decide = [&](double vote, const int joints[2]) {
    if (std::fabs(vote) > 1e-4 * h_.height * h_.height) return vote > 0 ? 1 : -1;
    return sideFromName(tree_.name(joints[0])) - sideFromName(tree_.name(joints[1]));
  };
  int legSide = decide(legVote, hips), armSide = decide(armVote, shoulders);
  if (legSide == 0 || armSide == 0)
    return notHumanoid(
        "cannot tell its left from its right: no frame shows toes or knees ahead, and the joint "
        "names say no side");
  if (legSide < 0) std::swap(h_.legs[0], h_.legs[1]);
  if (armSide < 0) std::swap(h_.arms[0], h_.arms[1]);
  // The axes of the pose the parts were found in, from the sides now known.
  glm::dvec3 lateral =
      tree_.rest()[size_t(h_.legs[0].knee)] - tree_.rest()[size_t(h_.legs[1].knee)] +
      tree_.rest()[size_t(h_.arms[0].elbow)] - tree_.rest()[size_t(h_.arms[1].elbow)];
  lateral -= glm::dot(lateral, up_) * up_;
  if (glm::length(lateral) > 1e-9) h_.left = glm::normalize(lateral);
  h_.forward = glm::cross(h_.left, up_);
  return okStatus();
}

Result<Humanoid> HumanoidFinder::find() {
  h_.up = up_;
  h_.rest = tree_.rest();
  MOCAST_TRY(findFeet());
  MOCAST_TRY(findTopCandidates());
  // A hand raised above the head takes the head's place as the highest end joint; the arms
  // then come out one short, and the next candidate is tried.
  Status arms = okStatus();
  for (size_t k = 0; k < tops_.size() && k < 4; ++k) {
    takeTop(tops_[k]);
    arms = findArms();
    if (arms.ok()) break;
  }
  MOCAST_TRY(arms);
  findNeckAndHead();
  MOCAST_TRY(findSides());
  return h_;
}

}  // namespace

std::vector<glm::dvec3> restPositions(const Skeleton& skeleton) {
  std::vector<glm::dvec3> rest(skeleton.joints.size(), glm::dvec3(0.0));
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const Joint& joint = skeleton.joints[size_t(j)];
    rest[size_t(j)] =
        (joint.parent >= 0 ? rest[size_t(joint.parent)] : glm::dvec3(0.0)) + joint.offset;
  }
  return rest;
}

SkeletonPose restPose(const Skeleton& skeleton) {
  return {restPositions(skeleton),
          std::vector<glm::dquat>(skeleton.joints.size(), glm::dquat(1, 0, 0, 0))};
}

SkeletonPose framePose(const Clip& clip, int frame) {
  if (clip.frameCount == 0) return restPose(clip.skeleton);
  Clip one = clip;  // only that frame's row
  frame = std::clamp(frame, 0, clip.frameCount - 1);
  const size_t row = size_t(clip.skeleton.channelCount);
  one.values.assign(clip.values.begin() + long(size_t(frame) * row),
                    clip.values.begin() + long(size_t(frame + 1) * row));
  one.frameCount = 1;
  LocalPoses poses = localPoses(one, NonRootPositions::Replace);
  SkeletonPose p;
  p.position.resize(size_t(poses.joints));
  p.rotation.resize(size_t(poses.joints));
  poseWorld(clip.skeleton, poses.rotation.data(), poses.offset.data(), p.position.data(),
            p.rotation.data());
  return p;
}

Result<Humanoid> findHumanoid(const Skeleton& skeleton, const SkeletonPose& pose, UpAxis up,
                              const std::string& path, const std::vector<SkeletonPose>& sidePoses) {
  return HumanoidFinder(skeleton, pose, up, path, sidePoses).find();
}

}  // namespace mocast::motion
