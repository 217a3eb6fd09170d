// BVH writer (see bvh_writer.h).
#include "motion/bvh_writer.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>

#include "base/file_io.h"
#include "motion/fk.h"

namespace mocast::motion {

namespace {

void appendNumber(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// Below float's normal range the reader reads 0 (docs/viewer.md §2.9), so write 0 there too.
float flushTiny(float v) {
  return std::fabs(v) < FLT_MIN ? 0.0f : v;
}

void appendFloat(std::string& out, float v) {
  v = flushTiny(v);
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::vector<std::vector<int>> childrenOf(const Skeleton& s) {
  std::vector<std::vector<int>> children(s.joints.size());
  for (int i = 0; i < s.jointCount(); ++i)
    if (s.joints[i].parent >= 0) children[s.joints[i].parent].push_back(i);
  return children;
}

// The rotation nearest to `m` (Newton's iteration for the polar factor). LTD's Rodrigues with
// eps 1e-7 is orthogonal only to about 1e-7, and near gimbal lock Euler angles read from such a
// matrix would be off by far more than that.
glm::dmat3 nearestRotation(glm::dmat3 m) {
  for (int i = 0; i < 3; ++i) m = 0.5 * (m + glm::transpose(glm::inverse(m)));
  return m;
}

}  // namespace

// Euler angles (degrees) for M = Rz(a) Rx(b) Ry(c), intrinsic ZXY.
glm::dvec3 eulerZXY(const glm::dmat3& rotation) {
  const glm::dmat3 m = nearestRotation(rotation);
  // M(row,col) = m[col][row]. For ZXY: M(2,1) = sin(b), (M(0,1), M(1,1)) = cos(b)(−sin a, cos a)
  // and (M(2,0), M(2,2)) = cos(b)(−sin c, cos c). Taking b from atan2(sin b, cos b) rather than
  // asin keeps it accurate near ±90°, where asin loses half its digits.
  double cb = std::hypot(m[1][0], m[1][1]);
  double b = std::atan2(m[1][2], cb);
  double a, c;
  if (cb > 1e-12) {
    a = std::atan2(-m[1][0], m[1][1]);
    c = std::atan2(-m[0][2], m[2][2]);
  } else {                             // gimbal lock: only a ± c is defined; put it all in Z
    a = std::atan2(m[0][1], m[0][0]);  // M(1,0), M(0,0)
    c = 0.0;
  }
  return glm::degrees(glm::dvec3(a, b, c));
}

namespace {

// One joint's opening lines: its name and brace (or End Site), OFFSET and CHANNELS.
void appendJointHeader(std::string& out, const Joint& j, const std::string& indent) {
  if (j.endSite) {
    out += indent + "End Site\n" + indent + "{\n";
  } else if (!j.name.empty() && j.name.back() == '{') {
    // The reader takes a '{' that ends the line as the block's brace: give it one to take.
    out += indent + (j.parent < 0 ? "ROOT " : "JOINT ") + j.name + " {\n";
  } else {
    out += indent + (j.parent < 0 ? "ROOT " : "JOINT ") + j.name + "\n" + indent + "{\n";
  }
  out += indent + "  OFFSET ";
  appendNumber(out, j.offset.x);
  out += ' ';
  appendNumber(out, j.offset.y);
  out += ' ';
  appendNumber(out, j.offset.z);
  out += '\n';
  if (j.endSite) return;
  out += indent + "  CHANNELS " + std::to_string(j.channels.size());
  for (Channel c : j.channels) out += ' ', out += channelName(c);
  out += '\n';
}

// The HIERARCHY block, depth first; gives the joints with channels in the order their CHANNELS
// lines were written, which is the order of each frame's values.
std::vector<int> appendHierarchy(std::string& out, const Skeleton& s) {
  auto children = childrenOf(s);
  out += "HIERARCHY\n";
  std::vector<int> order;
  struct Item {
    int joint;
    int depth;
    bool close;
  };
  std::vector<Item> stack;
  auto roots = s.roots();
  for (int r = int(roots.size()) - 1; r >= 0; --r) stack.push_back({roots[r], 0, false});
  while (!stack.empty()) {
    Item item = stack.back();
    stack.pop_back();
    std::string indent(size_t(item.depth) * 2, ' ');
    if (item.close) {
      out += indent + "}\n";
      continue;
    }
    const Joint& j = s.joints[item.joint];
    appendJointHeader(out, j, indent);
    if (!j.endSite) order.push_back(item.joint);
    stack.push_back({item.joint, item.depth, true});
    const auto& kids = children[item.joint];
    for (int k = int(kids.size()) - 1; k >= 0; --k)
      stack.push_back({kids[k], item.depth + 1, false});
  }
  return order;
}

void appendMotion(std::string& out, const Clip& clip, const std::vector<int>& order) {
  out += "MOTION\nFrames: " + std::to_string(clip.frameCount) + "\nFrame Time: ";
  char dt[32];
  std::snprintf(dt, sizeof dt, "%.9g", clip.frameTime > 0 ? clip.frameTime : 1.0 / clip.fps);
  out += dt;
  out += '\n';
  for (int f = 0; f < clip.frameCount; ++f) {
    const float* row = clip.row(f);
    bool first = true;
    for (int ji : order) {
      const Joint& j = clip.skeleton.joints[ji];
      for (size_t k = 0; k < j.channels.size(); ++k) {
        if (!first) out += ' ';
        first = false;
        appendFloat(out, row[j.firstChannel + int(k)]);
      }
    }
    out += '\n';
  }
}

}  // namespace

Result<std::string> formatBvh(const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  for (const Joint& j : s.joints)
    for (Channel c : j.channels)
      if (isExpmap(c))
        return makeError(clip.path, 0, 0, "exp-map channels cannot be written to BVH directly",
                         "convert the clip with toEulerClip first");
  std::string out;
  out.reserve(size_t(clip.frameCount) * s.channelCount * 10 + 4096);
  std::vector<int> order = appendHierarchy(out, s);
  appendMotion(out, clip, order);
  return out;
}

Status saveBvh(const Clip& clip, const std::string& path) {
  MOCAST_ASSIGN_OR_RETURN(auto text, formatBvh(clip));
  return writeFileAtomic(path, text);
}

Clip toEulerClip(const Clip& clip) {
  Clip out = clip;
  Skeleton& s = out.skeleton;
  int column = 0;
  for (Joint& j : s.joints) {
    std::vector<Channel> channels;
    for (Channel c : j.channels)
      if (isPosition(c)) channels.push_back(c);
    bool rotates = false;
    for (Channel c : j.channels) rotates = rotates || !isPosition(c);
    if (rotates)
      channels.insert(channels.end(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
    j.channels = std::move(channels);
    j.firstChannel = column;
    column += int(j.channels.size());
  }
  s.channelCount = column;
  s.rootTranslationScale = 1.0;  // applied to the values below: BVH has no such scale
  out.values.assign(size_t(clip.frameCount) * column, 0.0f);
  for (int f = 0; f < clip.frameCount; ++f) {
    const float* in = clip.row(f);
    float* o = out.row(f);
    for (int ji = 0; ji < s.jointCount(); ++ji) {
      const Joint& src = clip.skeleton.joints[ji];
      const Joint& dst = s.joints[ji];
      size_t k = 0;
      for (size_t c = 0; c < src.channels.size(); ++c)
        if (isPosition(src.channels[c])) {
          float scale = src.parent < 0 ? float(clip.skeleton.rootTranslationScale) : 1.0f;
          o[dst.firstChannel + int(k++)] = in[src.firstChannel + int(c)] * scale;
        }
      if (k < dst.channels.size()) {
        glm::dvec3 e = eulerZXY(localRotation(src, in));
        o[dst.firstChannel + int(k)] = flushTiny(float(e.x));
        o[dst.firstChannel + int(k) + 1] = flushTiny(float(e.y));
        o[dst.firstChannel + int(k) + 2] = flushTiny(float(e.z));
      }
    }
  }
  out.format = Format::Bvh;
  return out;
}

}  // namespace mocast::motion
