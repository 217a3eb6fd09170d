// BVH writer (see bvh_writer.h).
#include "motion/bvh_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>

#include "motion/file_io.h"
#include "motion/fk.h"

namespace mocast::motion {

namespace {

void appendNumber(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void appendFloat(std::string& out, float v) {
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

// Euler angles (degrees) for M = Rz(a) Rx(b) Ry(c), intrinsic ZXY.
glm::dvec3 eulerZXY(const glm::dmat3& m) {
  // M(row,col) = m[col][row]. For ZXY: M(2,1) = sin(b).
  double sb = std::clamp(m[1][2], -1.0, 1.0);
  double b = std::asin(sb);
  double a, c;
  if (std::fabs(sb) < 0.9999999) {
    a = std::atan2(-m[1][0], m[1][1]);  // -M(0,1), M(1,1)
    c = std::atan2(-m[0][2], m[2][2]);  // -M(2,0), M(2,2)
  } else {  // gimbal lock: put everything in Z
    a = std::atan2(m[0][1], m[0][0]);
    c = 0.0;
  }
  return glm::degrees(glm::dvec3(a, b, c));
}

}  // namespace

Result<std::string> formatBvh(const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  for (const Joint& j : s.joints)
    for (Channel c : j.channels)
      if (isExpmap(c))
        return makeError(clip.path, 0, 0, "exp-map channels cannot be written to BVH directly",
                         "convert the clip with toEulerClip first");
  auto children = childrenOf(s);
  std::string out;
  out.reserve(size_t(clip.frameCount) * s.channelCount * 10 + 4096);
  out += "HIERARCHY\n";
  std::vector<int> order;  // joints with channels, in the order their CHANNELS lines are written

  struct Item { int joint; int depth; bool close; };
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
    if (j.endSite) out += indent + "End Site\n";
    else out += indent + (j.parent < 0 ? "ROOT " : "JOINT ") + j.name + "\n";
    out += indent + "{\n";
    out += indent + "  OFFSET ";
    appendNumber(out, j.offset.x);
    out += ' ';
    appendNumber(out, j.offset.y);
    out += ' ';
    appendNumber(out, j.offset.z);
    out += '\n';
    if (!j.endSite) {
      out += indent + "  CHANNELS " + std::to_string(j.channels.size());
      for (Channel c : j.channels) out += ' ', out += channelName(c);
      out += '\n';
      order.push_back(item.joint);
    }
    stack.push_back({item.joint, item.depth, true});
    const auto& kids = children[item.joint];
    for (int k = int(kids.size()) - 1; k >= 0; --k) stack.push_back({kids[k], item.depth + 1, false});
  }
  out += "MOTION\nFrames: " + std::to_string(clip.frameCount) + "\nFrame Time: ";
  char dt[32];
  std::snprintf(dt, sizeof dt, "%.9g", clip.frameTime > 0 ? clip.frameTime : 1.0 / clip.fps);
  out += dt;
  out += '\n';
  for (int f = 0; f < clip.frameCount; ++f) {
    const float* row = clip.row(f);
    bool first = true;
    for (int ji : order) {
      const Joint& j = s.joints[ji];
      for (size_t k = 0; k < j.channels.size(); ++k) {
        if (!first) out += ' ';
        first = false;
        appendFloat(out, row[j.firstChannel + int(k)]);
      }
    }
    out += '\n';
  }
  return out;
}

Status saveBvh(const Clip& clip, const std::string& path) {
  auto text = formatBvh(clip);
  if (!text) return text.error();
  return writeFileAtomic(path, *text);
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
    if (rotates) channels.insert(channels.end(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
    j.channels = std::move(channels);
    j.firstChannel = column;
    column += int(j.channels.size());
  }
  s.channelCount = column;
  out.values.assign(size_t(clip.frameCount) * column, 0.0f);
  for (int f = 0; f < clip.frameCount; ++f) {
    const float* in = clip.row(f);
    float* o = out.row(f);
    for (int ji = 0; ji < s.jointCount(); ++ji) {
      const Joint& src = clip.skeleton.joints[ji];
      const Joint& dst = s.joints[ji];
      size_t k = 0;
      for (size_t c = 0; c < src.channels.size(); ++c)
        if (isPosition(src.channels[c])) o[dst.firstChannel + int(k++)] = in[src.firstChannel + int(c)];
      if (k < dst.channels.size()) {
        glm::dvec3 e = eulerZXY(localRotation(src, in));
        o[dst.firstChannel + int(k)] = float(e.x);
        o[dst.firstChannel + int(k) + 1] = float(e.y);
        o[dst.firstChannel + int(k) + 2] = float(e.z);
      }
    }
  }
  out.format = Format::Bvh;
  return out;
}

}  // namespace mocast::motion
