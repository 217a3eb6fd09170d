// Mapped clips in the model convention and back (see mapped_motion.h).
#include "motion/mapped_motion.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace mocast::motion {

namespace {

// Places of the dataset joints on a posed source skeleton: a joint, a point along a bone, a point
// fixed in a joint's frame (`rotation`: each source joint's, in the frame of `source`; none at
// rest; `scale`: from file units to those of `source`), or, for an unmapped zero-length joint,
// its parent's place.
void placeTargets(const MapBinding& b, const std::vector<glm::dvec3>& source,
                  std::vector<glm::dvec3>& target, const glm::dquat* rotation = nullptr,
                  double scale = 1.0) {
  const Skeleton& ds = datasetSkeleton(b.set);
  target.assign(size_t(b.set.skeletonJoints), glm::dvec3(0.0));
  for (int j = 0; j < b.set.skeletonJoints; ++j) {
    const MapBinding::Place& p = b.place[size_t(j)];
    int parent = ds.joints[size_t(j)].parent;
    if (p.joint >= 0)
      target[size_t(j)] = source[size_t(p.joint)];
    else if (p.from >= 0 && p.to >= 0)
      target[size_t(j)] = glm::mix(source[size_t(p.from)], source[size_t(p.to)], p.t);
    else if (p.frame >= 0)
      target[size_t(j)] =
          source[size_t(p.frame)] +
          (rotation ? rotation[size_t(p.frame)] * (p.offset * scale) : p.offset * scale);
    else if (parent >= 0)
      target[size_t(j)] = target[size_t(parent)];
  }
}

// The right-handed axes (left, up, facing) a skeleton's hips and head give, as matrix columns.
glm::dmat3 bodyAxes(glm::dvec3 leftHip, glm::dvec3 rightHip, glm::dvec3 pelvis, glm::dvec3 head) {
  glm::dvec3 x = glm::normalize(leftHip - rightHip);
  glm::dvec3 up = head - pelvis;
  glm::dvec3 y = glm::normalize(up - glm::dot(up, x) * x);
  return glm::dmat3(x, y, glm::cross(x, y));
}

glm::dvec3 unit(glm::dvec3 v, glm::dvec3 fallback) {
  double n = glm::length(v);
  return n > 1e-9 ? v / n : fallback;
}

}  // namespace

Result<MappedMotion> MappedMotion::make(const Clip& clip, MapBinding binding,
                                        const MappingOptions& options) {
  if (!binding.complete())
    return makeError(clip.path, 0, 0,
                     "the joint map " + binding.map.name + " misses joints the model needs",
                     "see mocast info FILE --map");
  if (clip.frameCount == 0 || !(clip.fps > 0))
    return makeError(clip.path, 0, 0, "the clip has no frames to feed a model",
                     "open a clip with motion");
  MappedMotion m;
  m.skeleton_ = clip.skeleton;
  m.binding_ = std::move(binding);
  m.poses_ = localPoses(clip, options.nonRootPositions);
  m.mmPerUnit_ = clip.units.mmPerUnit();
  m.zUp_ = clip.up == UpAxis::Z;
  m.modelFps_ = options.modelFps > 0 ? options.modelFps : trainingFramesHz(m.binding_.set);
  m.scaleBones_ = options.scaleBones;
  const JointSet& set = m.binding_.set;
  m.pelvis_ = m.binding_.place[0].joint;
  if (m.pelvis_ < 0)
    return makeError(m.binding_.map.path, 0, 0,
                     "the map places the root (" + datasetJointName(set, 0) +
                         ") along a bone; it must name one source joint",
                     "map the root to the source's pelvis joint");

  // The dataset skeleton at rest, as LTD's FK gives it with every rotation zero.
  const Skeleton& ds = datasetSkeleton(set);
  m.datasetRest_.resize(size_t(ds.jointCount()));
  m.datasetLength_.resize(size_t(ds.jointCount()));
  for (int j = 0; j < ds.jointCount(); ++j) {
    int parent = ds.joints[size_t(j)].parent;
    m.datasetLength_[size_t(j)] = glm::length(ds.joints[size_t(j)].offset);
    m.datasetRest_[size_t(j)] =
        parent < 0 ? glm::dvec3(0.0) : m.datasetRest_[size_t(parent)] + ds.joints[size_t(j)].offset;
  }

  // The dataset's axes from the hips and head; a collection's own set keeps the pelvis's axes (the
  // identity align_), as the models trained on it saw them.
  if (!set.own) MOCAST_TRY(m.alignToDataset(clip.path));
  for (int k = 0; k < m.skeleton_.jointCount(); ++k)
    if (int d = m.binding_.datasetOf[size_t(k)]; d >= 0 && set.isUsed(d)) m.scored_.push_back(k);
  return m;
}

Status MappedMotion::alignToDataset(const std::string& clipPath) {
  const JointSet& set = binding_.set;
  // The source at rest: every rotation zero, position channels as in the first frame. Its hips and
  // head give the pelvis-local axes that correspond to the dataset's.
  std::vector<glm::dquat> identity(size_t(poses_.joints), glm::dquat(1, 0, 0, 0));
  std::vector<glm::dvec3> rest(size_t(poses_.joints)), restTargets;
  poseWorld(skeleton_, identity.data(), poses_.offset.data(), rest.data());
  placeTargets(binding_, rest, restTargets);
  int l = findDatasetJoint(set, "LeftUpLeg"), r = findDatasetJoint(set, "RightUpLeg"),
      h = findDatasetJoint(set, "Head");
  glm::dmat3 src = bodyAxes(restTargets[size_t(l)], restTargets[size_t(r)], restTargets[0],
                            restTargets[size_t(h)]);
  glm::dmat3 dst = bodyAxes(datasetRest_[size_t(l)], datasetRest_[size_t(r)], datasetRest_[0],
                            datasetRest_[size_t(h)]);
  if (!std::isfinite(src[0][0] + src[1][1] + src[2][2]))
    return makeError(clipPath, 0, 0,
                     "the mapped hips or head coincide at rest; the body's axes are undefined",
                     "check the map's LeftUpLeg, RightUpLeg and Head targets");
  align_ = glm::normalize(glm::quat_cast(dst * glm::transpose(src)));
  return okStatus();
}

MappedSample MappedMotion::sample(double seconds) const {
  const int n = poses_.joints;
  const size_t count = size_t(n);
  std::vector<glm::dquat> rot(count), global(count);
  std::vector<glm::dvec3> off(count), world(count);
  samplePose(poses_, seconds, rot.data(), off.data());
  poseWorld(skeleton_, rot.data(), off.data(), world.data(), global.data());
  MappedSample s;
  s.pelvis = world[size_t(pelvis_)] * mmPerUnit_;
  // model frame → world: undo the alignment, then the pelvis's rotation.
  s.toWorld = global[size_t(pelvis_)] * glm::conjugate(align_);
  glm::dquat toModel = glm::conjugate(s.toWorld);
  s.source.resize(size_t(n));
  std::vector<glm::dquat> modelRotation(count);
  for (int k = 0; k < n; ++k) {
    s.source[size_t(k)] = toModel * (world[size_t(k)] * mmPerUnit_ - s.pelvis);
    modelRotation[size_t(k)] = toModel * global[size_t(k)];
  }
  placeTargets(binding_, s.source, s.target, modelRotation.data(), mmPerUnit_);

  const JointSet& set = binding_.set;
  const Skeleton& ds = datasetSkeleton(set);
  s.dataset.assign(s.target.size(), glm::dvec3(0.0));
  for (int j = 0; j < set.skeletonJoints; ++j) {
    int parent = ds.joints[size_t(j)].parent;
    if (!scaleBones_)
      s.dataset[size_t(j)] = s.target[size_t(j)];
    else if (parent < 0 || set.isConstant(j))
      s.dataset[size_t(j)] = datasetRest_[size_t(j)];
    else if (zeroLengthJoint(set, j))
      s.dataset[size_t(j)] = s.dataset[size_t(parent)];
    else {
      // The source's bone direction at the dataset's bone length.
      glm::dvec3 rest = glm::normalize(ds.joints[size_t(j)].offset);
      glm::dvec3 d = unit(s.target[size_t(j)] - s.target[size_t(parent)], rest);
      s.dataset[size_t(j)] = s.dataset[size_t(parent)] + datasetLength_[size_t(j)] * d;
    }
  }
  return s;
}

void MappedMotion::toSource(const float* predicted, const MappedSample& observed,
                            const MappedSample& at, float* out) const {
  const JointSet& set = binding_.set;
  const Skeleton& ds = datasetSkeleton(set);
  std::vector<glm::dvec3> p(size_t(set.skeletonJoints)), q(size_t(set.skeletonJoints));
  for (int j = 0; j < set.skeletonJoints; ++j)
    p[size_t(j)] = glm::dvec3(predicted[3 * j], predicted[3 * j + 1], predicted[3 * j + 2]);
  for (int j = 0; j < set.skeletonJoints; ++j) {
    int parent = ds.joints[size_t(j)].parent;
    if (!scaleBones_)
      q[size_t(j)] = p[size_t(j)];
    else if (parent < 0 || set.isConstant(j))
      q[size_t(j)] = observed.target[size_t(j)];
    else if (zeroLengthJoint(set, j))
      // The dataset puts it on its parent; the source may not (a neck above the chest): keep the
      // source's own offset, so that the bones below it get back their source lengths.
      q[size_t(j)] =
          q[size_t(parent)] + observed.target[size_t(j)] - observed.target[size_t(parent)];
    else {
      // The predicted bone direction at the source's own bone length.
      glm::dvec3 bone = observed.target[size_t(j)] - observed.target[size_t(parent)];
      glm::dvec3 d = unit(p[size_t(j)] - p[size_t(parent)], unit(bone, glm::dvec3(0, 1, 0)));
      q[size_t(j)] = q[size_t(parent)] + glm::length(bone) * d;
    }
  }
  const int n = skeleton_.jointCount();
  std::vector<glm::dvec3> local(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    int d = binding_.datasetOf[size_t(k)];
    if (d >= 0) {
      local[size_t(k)] = q[size_t(d)];
      continue;
    }
    // A joint the map leaves out moves with its nearest mapped ancestor.
    int a = skeleton_.joints[size_t(k)].parent;
    while (a >= 0 && binding_.datasetOf[size_t(a)] < 0) a = skeleton_.joints[size_t(a)].parent;
    if (a >= 0)
      local[size_t(k)] = observed.source[size_t(k)] + local[size_t(a)] - observed.source[size_t(a)];
    else
      // Above the body (a floor root such as joint_Root, which walks under the hips in some
      // Bandai-Namco clips): not the model's to predict, so it takes its true place at `at`, as
      // the true root carries the pelvis (docs/data.md §6.3).
      local[size_t(k)] = at.source[size_t(k)];
  }
  for (int k = 0; k < n; ++k) {
    glm::dvec3 w = at.pelvis + at.toWorld * local[size_t(k)];
    if (zUp_) w = glm::dvec3(w.x, w.z, -w.y);  // as forwardKinematics' yUp
    out[3 * k] = float(w.x), out[3 * k + 1] = float(w.y), out[3 * k + 2] = float(w.z);
  }
}

double MappedMotion::meanUprightDegrees() const {
  glm::dvec3 up = zUp_ ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  double sum = 0.0;
  for (int f = 0; f < poses_.frames; ++f) {
    MappedSample s = sample(f / poses_.fps);
    double c = glm::dot(s.toWorld * glm::dvec3(0, 1, 0), up);
    sum += glm::degrees(std::acos(std::clamp(c, -1.0, 1.0)));
  }
  return poses_.frames ? sum / poses_.frames : 0.0;
}

}  // namespace mocast::motion
