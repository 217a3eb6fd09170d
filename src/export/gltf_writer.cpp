// glTF writing (see gltf_writer.h). The bind pose is the first exported frame with every joint
// rotation the identity, so inverse bind matrices are plain translations and the stick mesh is
// built where the joints stand in that frame.
#include "export/gltf_writer.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "base/file_io.h"

namespace mocast::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedByte = 5121;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// Binary chunk and the bufferViews/accessors that point into it, one view per accessor.
struct BinaryBuilder {
  std::string bytes;
  json views = json::array(), accessors = json::array();

  int add(const void* data, size_t size, int componentType, int count, const char* type, int target,
          const json& min = nullptr, const json& max = nullptr) {
    while (bytes.size() % 4) bytes.push_back('\0');
    json view{{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", size}};
    if (target) view["target"] = target;
    bytes.append(static_cast<const char*>(data), size);
    views.push_back(view);
    json a{{"bufferView", int(views.size()) - 1},
           {"componentType", componentType},
           {"count", count},
           {"type", type}};
    if (!min.is_null()) a["min"] = min, a["max"] = max;
    accessors.push_back(a);
    return int(accessors.size()) - 1;
  }
  int addFloats(const std::vector<float>& v, int components, const char* type, int target = 0,
                bool bounds = false) {
    json mn = nullptr, mx = nullptr;
    if (bounds) {
      mn = json::array(), mx = json::array();
      for (int c = 0; c < components; ++c) {
        float lo = INFINITY, hi = -INFINITY;
        for (size_t i = size_t(c); i < v.size(); i += size_t(components))
          lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
        mn.push_back(lo), mx.push_back(hi);
      }
    }
    return add(v.data(), v.size() * sizeof(float), kFloat, int(v.size()) / components, type, target,
               mn, mx);
  }
};

glm::vec3 at(const motion::Positions& p, int f, int j) {
  const float* q = p.at(f, j);
  return glm::vec3(q[0], q[1], q[2]) * 0.001f;  // mm → m
}

// The rotation taking direction a to direction b (the shortest arc).
glm::quat arc(glm::vec3 a, glm::vec3 b) {
  a = glm::normalize(a), b = glm::normalize(b);
  float d = glm::dot(a, b);
  if (d < -0.999999f) {  // opposite: any perpendicular axis
    glm::vec3 axis = glm::cross(glm::vec3(1, 0, 0), a);
    if (glm::length(axis) < 1e-6f) axis = glm::cross(glm::vec3(0, 1, 0), a);
    return glm::angleAxis(float(M_PI), glm::normalize(axis));
  }
  glm::vec3 c = glm::cross(a, b);
  return glm::normalize(glm::quat(1.0f + d, c.x, c.y, c.z));
}

std::string hexColor(const glm::vec4& c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(std::lround(c.r * 255)),
                int(std::lround(c.g * 255)), int(std::lround(c.b * 255)));
  return buf;
}

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

json number(float v) {
  return std::isnan(v) ? json(nullptr) : json(std::round(double(v) * 1e3) / 1e3);
}

// A stick (4-sided prism) from a to b and a small octahedron at b, for one joint.
void addStick(std::vector<float>& pos, std::vector<std::uint16_t>& idx, glm::vec3 a, glm::vec3 b,
              float radius, bool bone) {
  auto base = std::uint16_t(pos.size() / 3);
  auto push = [&](glm::vec3 v) { pos.insert(pos.end(), {v.x, v.y, v.z}); };
  auto tri = [&](int i, int j, int k) {
    idx.insert(idx.end(),
               {std::uint16_t(base + i), std::uint16_t(base + j), std::uint16_t(base + k)});
  };
  // Octahedron at the joint.
  float r = radius * 1.6f;
  for (glm::vec3 d : {glm::vec3(r, 0, 0), glm::vec3(-r, 0, 0), glm::vec3(0, r, 0),
                      glm::vec3(0, -r, 0), glm::vec3(0, 0, r), glm::vec3(0, 0, -r)})
    push(b + d);
  const int oct[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                         {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (auto& t : oct) tri(t[0], t[1], t[2]);
  if (!bone) return;
  glm::vec3 axis = glm::normalize(b - a);
  glm::vec3 u = glm::normalize(
      glm::cross(axis, std::fabs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
  glm::vec3 v = glm::cross(axis, u);
  for (glm::vec3 end : {a, b})
    for (int k = 0; k < 4; ++k) {
      float t = float(k) * float(M_PI) / 2.0f;
      push(end + radius * (std::cos(t) * u + std::sin(t) * v));
    }
  for (int k = 0; k < 4; ++k) {
    int a0 = 6 + k, a1 = 6 + (k + 1) % 4, b0 = 10 + k, b1 = 10 + (k + 1) % 4;
    tri(a0, a1, b1), tri(a0, b1, b0);
  }
}

}  // namespace

std::string asciiNodeName(const std::string& raw) {
  std::string out;
  for (unsigned char c : raw) out += std::isalnum(c) || c == '_' || c == '-' ? char(c) : '_';
  return out.empty() ? "joint" : out;
}

namespace {

// The glTF document of an export, built one sequence (figure) at a time: per figure its joints'
// nodes with their animation channels, a skin, a stick-figure mesh and a material.
class GltfDocument {
 public:
  GltfDocument(const ExportFrames& frames, const std::vector<std::string>& jointNames,
               const std::vector<int>& parents);
  void addSequence(size_t s);
  json document(const GltfMetadata& meta, const std::string& binUri);
  BinaryBuilder bin;

 private:
  struct JointKeys {
    std::vector<float> translations, rotations;  // per frame: XYZ, and a quaternion in XYZW
  };
  std::vector<JointKeys> jointKeys(const motion::Positions& p) const;
  void addJointNodes(const ExportSequence& seq, const std::string& key,
                     const std::vector<JointKeys>& keys, int first);
  void addSkin(const motion::Positions& p, const std::string& key, int first);
  void addFigure(const ExportSequence& seq, size_t s, const std::string& key);
  std::string unique(const std::string& raw);

  const ExportFrames& frames_;
  const std::vector<std::string>& jointNames_;
  const std::vector<int>& parents_;
  const int n_, joints_;
  std::vector<std::vector<int>> children_;
  int timeAccessor_ = 0;
  json nodes_ = json::array(), skins_ = json::array(), meshes_ = json::array(),
       materials_ = json::array(), channels_ = json::array(), samplers_ = json::array(),
       sceneNodes_ = json::array(), sequencesMeta_ = json::array();
  json figureNodes_ = json::array();  // the current figure's skeleton roots
  std::set<std::string> used_;
};

GltfDocument::GltfDocument(const ExportFrames& frames, const std::vector<std::string>& jointNames,
                           const std::vector<int>& parents)
    : frames_(frames),
      jointNames_(jointNames),
      parents_(parents),
      n_(int(frames.frames.size())),
      joints_(int(parents.size())),
      children_(static_cast<size_t>(joints_)) {
  std::vector<float> times(static_cast<size_t>(n_));
  for (int k = 0; k < n_; ++k) times[size_t(k)] = float(k / frames.fps);
  timeAccessor_ = bin.addFloats(times, 1, "SCALAR", 0, true);
  for (int j = 0; j < joints_; ++j)
    if (parents[size_t(j)] >= 0) children_[size_t(parents[size_t(j)])].push_back(j);
}

std::string GltfDocument::unique(const std::string& raw) {
  std::string base = asciiNodeName(raw), name = base;
  for (int k = 2; used_.count(name); ++k) name = base + "_" + std::to_string(k);
  used_.insert(name);
  return name;
}

// World rotations and local TRS per frame and joint.
std::vector<GltfDocument::JointKeys> GltfDocument::jointKeys(const motion::Positions& p) const {
  std::vector<glm::quat> world(static_cast<size_t>(joints_));
  std::vector<JointKeys> keys(static_cast<size_t>(joints_));
  for (int f = 0; f < n_; ++f)
    for (int j = 0; j < joints_; ++j) {
      int pj = parents_[size_t(j)];
      glm::vec3 pos = at(p, f, j);
      glm::quat parentWorld = pj >= 0 ? world[size_t(pj)] : glm::quat(1, 0, 0, 0);
      glm::quat w = parentWorld;
      if (pj >= 0) {
        glm::vec3 d0 = at(p, 0, j) - at(p, 0, pj), d = pos - at(p, f, pj);
        // Zero-length bones (the datasets' duplicated joints) carry their parent's rotation.
        if (glm::length(d0) > 1e-6f && glm::length(d) > 1e-6f) w = arc(d0, d);
      }
      world[size_t(j)] = w;
      glm::vec3 t = pj >= 0 ? glm::inverse(parentWorld) * (pos - at(p, f, pj)) : pos;
      glm::quat local = glm::normalize(glm::inverse(parentWorld) * w);
      auto& r = keys[size_t(j)].rotations;
      if (f > 0) {  // keep neighbouring keys in one hemisphere so slerp takes the short way
        glm::quat prev(r[r.size() - 1], r[r.size() - 4], r[r.size() - 3], r[r.size() - 2]);
        if (glm::dot(prev, local) < 0) local = -local;
      }
      keys[size_t(j)].translations.insert(keys[size_t(j)].translations.end(), {t.x, t.y, t.z});
      r.insert(r.end(), {local.x, local.y, local.z, local.w});  // glTF order: XYZW
    }
  return keys;
}

// Joint nodes, in file order, with the first frame as their rest TRS, and their channels.
void GltfDocument::addJointNodes(const ExportSequence& seq, const std::string& key,
                                 const std::vector<JointKeys>& keys, int first) {
  const motion::Positions& p = seq.positions;
  for (int j = 0; j < joints_; ++j) {
    int pj = parents_[size_t(j)];
    glm::vec3 t = pj >= 0 ? at(p, 0, j) - at(p, 0, pj) : at(p, 0, j);
    json node{
        {"name", unique(key + "_" + jointNames_[size_t(j)])},
        {"translation", {t.x, t.y, t.z}},
        {"extras", {{"bvhName", jointNames_[size_t(j)]}, {"joint", j}, {"sequence", seq.name}}}};
    if (!children_[size_t(j)].empty()) {
      json c = json::array();
      for (int k : children_[size_t(j)]) c.push_back(first + k);
      node["children"] = c;
    }
    nodes_.push_back(node);
    int transAcc = bin.addFloats(keys[size_t(j)].translations, 3, "VEC3");
    int rotAcc = bin.addFloats(keys[size_t(j)].rotations, 4, "VEC4");
    for (auto [acc, pathName] :
         {std::pair<int, const char*>{transAcc, "translation"}, {rotAcc, "rotation"}}) {
      samplers_.push_back({{"input", timeAccessor_}, {"output", acc}, {"interpolation", "LINEAR"}});
      channels_.push_back({{"sampler", int(samplers_.size()) - 1},
                           {"target", {{"node", first + j}, {"path", pathName}}}});
    }
  }
}

// Inverse bind matrices are translations by minus the first frame's joint positions.
void GltfDocument::addSkin(const motion::Positions& p, const std::string& key, int first) {
  std::vector<float> ibm;
  json skinJoints = json::array();
  for (int j = 0; j < joints_; ++j) {
    glm::vec3 q = at(p, 0, j);
    ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -q.x, -q.y, -q.z, 1});
    skinJoints.push_back(first + j);
  }
  int ibmAcc = bin.addFloats(ibm, 16, "MAT4");
  std::vector<int> roots;
  for (int j = 0; j < joints_; ++j)
    if (parents_[size_t(j)] < 0) roots.push_back(first + j);
  json skin{{"name", key + "_skin"}, {"joints", skinJoints}, {"inverseBindMatrices", ibmAcc}};
  if (roots.size() == 1) skin["skeleton"] = roots[0];
  skins_.push_back(skin);
  for (int r : roots) figureNodes_.push_back(r);
}

// The stick figure: every vertex weighted 1.0 to the joint at the bone's end; its material in
// the legend colour.
void GltfDocument::addFigure(const ExportSequence& seq, size_t s, const std::string& key) {
  const motion::Positions& p = seq.positions;
  std::vector<float> pos, weights;
  std::vector<std::uint8_t> jointIdx;
  std::vector<std::uint16_t> idx;
  const float radius = s == 0 ? 0.012f : 0.015f;
  for (int j = 0; j < joints_; ++j) {
    int pj = parents_[size_t(j)];
    glm::vec3 b = at(p, 0, j), a = pj >= 0 ? at(p, 0, pj) : b;
    size_t before = pos.size() / 3;
    addStick(pos, idx, a, b, radius, pj >= 0 && glm::length(b - a) > 1e-4f);
    for (size_t v = before; v < pos.size() / 3; ++v) {
      jointIdx.insert(jointIdx.end(), {std::uint8_t(j), 0, 0, 0});
      weights.insert(weights.end(), {1, 0, 0, 0});
    }
  }
  int posAcc = bin.addFloats(pos, 3, "VEC3", kArrayBuffer, true);
  int jointAcc = bin.add(jointIdx.data(), jointIdx.size(), kUnsignedByte, int(jointIdx.size() / 4),
                         "VEC4", kArrayBuffer);
  int weightAcc = bin.addFloats(weights, 4, "VEC4", kArrayBuffer);
  int idxAcc = bin.add(idx.data(), idx.size() * 2, kUnsignedShort, int(idx.size()), "SCALAR",
                       kElementArrayBuffer);
  glm::vec4 c = seq.color;
  materials_.push_back(
      {{"name", key},
       {"pbrMetallicRoughness",
        {{"baseColorFactor", {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), 1.0}},
         {"metallicFactor", 0.0},
         {"roughnessFactor", 0.8}}},
       {"extras", {{"legendColor", hexColor(c)}, {"sequence", seq.name}}}});
  meshes_.push_back(
      {{"name", key + "_figure"},
       {"primitives",
        {{{"attributes", {{"POSITION", posAcc}, {"JOINTS_0", jointAcc}, {"WEIGHTS_0", weightAcc}}},
          {"indices", idxAcc},
          {"material", int(materials_.size()) - 1}}}}});
  nodes_.push_back({{"name", unique(key + "_figure")},
                    {"mesh", int(meshes_.size()) - 1},
                    {"skin", int(skins_.size()) - 1}});
  sceneNodes_.push_back(int(nodes_.size()) - 1);  // a skinned mesh's node stays a root (glTF 2.0)
}

void GltfDocument::addSequence(size_t s) {
  const ExportSequence& seq = frames_.sequences[s];
  const std::string key = asciiNodeName(seq.name);
  const int first = int(nodes_.size());
  figureNodes_ = json::array();
  addJointNodes(seq, key, jointKeys(seq.positions), first);
  addSkin(seq.positions, key, first);
  addFigure(seq, s, key);
  // The figure's skeleton under a node of its own: Blender makes an armature of the parent of a
  // skin's joints, so each figure gets its own armature and action instead of one armature with
  // every figure's bones (docs/viewer.md §4.2).
  nodes_.push_back({{"name", unique(key + "_armature")},
                    {"children", figureNodes_},
                    {"extras", {{"sequence", seq.name}, {"legendColor", hexColor(seq.color)}}}});
  sceneNodes_.push_back(int(nodes_.size()) - 1);
  json perFrame = json::array();
  for (float e : seq.mpjpe) perFrame.push_back(number(e));
  sequencesMeta_.push_back(
      {{"name", seq.name},
       {"nodePrefix", key},
       {"source", seq.source},
       {"legendColor", hexColor(seq.color)},
       {"mpjpeMm", {{"mean", number(seq.meanMpjpe())}, {"perFrame", perFrame}}}});
}

// The whole document; `binUri` names the .bin beside a .gltf ("" inside a GLB).
json GltfDocument::document(const GltfMetadata& meta, const std::string& binUri) {
  json frameIndex = json::array();
  for (const ExportFrame& f : frames_.frames) frameIndex.push_back(f.frame);
  json extras{{"generator", "mocast export"},
              {"source", meta.source},
              {"sourceFps", meta.sourceFps},
              {"fps", frames_.fps},
              {"range", kExportRangeNames[frames_.range]},
              {"windowStart", meta.windowStart},
              {"predictionStart", meta.predictionStart},
              {"inputN", meta.inputN},
              {"outputN", meta.outputN},
              {"frames", frameIndex},
              {"units", "m"},
              {"sequences", sequencesMeta_}};
  while (bin.bytes.size() % 4) bin.bytes.push_back('\0');
  json buffer{{"byteLength", bin.bytes.size()}};
  if (!binUri.empty()) buffer["uri"] = binUri;
  return {{"asset", {{"version", "2.0"}, {"generator", "mocast export"}}},
          {"scene", 0},
          {"scenes", {{{"name", meta.animationName}, {"nodes", sceneNodes_}, {"extras", extras}}}},
          {"nodes", nodes_},
          {"skins", skins_},
          {"meshes", meshes_},
          {"materials", materials_},
          {"animations",
           {{{"name", meta.animationName}, {"channels", channels_}, {"samplers", samplers_}}}},
          {"buffers", {buffer}},
          {"bufferViews", bin.views},
          {"accessors", bin.accessors}};
}

// .gltf + .bin; a failure leaves neither.
Status writeGltfPair(const std::string& path, const std::string& binName, const std::string& text,
                     const std::string& bytes) {
  const std::string binPath = (fs::path(path).parent_path() / binName).string();
  MOCAST_TRY(writeFileAtomic(binPath, bytes));
  Status s = writeFileAtomic(path, text);
  if (!s.ok()) {
    std::error_code ec;
    fs::remove(binPath, ec);
  }
  return s;
}

// GLB: 12-byte header, a JSON chunk padded with spaces, a BIN chunk padded with zeros.
Status writeGlb(const std::string& path, std::string text, const std::string& bytes) {
  while (text.size() % 4) text.push_back(' ');
  auto u32 = [](std::string& out, std::uint32_t v) {
    out.append(reinterpret_cast<const char*>(&v), 4);
  };
  std::string glb;
  u32(glb, 0x46546C67);  // "glTF"
  u32(glb, 2);
  u32(glb, std::uint32_t(12 + 8 + text.size() + 8 + bytes.size()));
  u32(glb, std::uint32_t(text.size()));
  u32(glb, 0x4E4F534A);  // "JSON"
  glb += text;
  u32(glb, std::uint32_t(bytes.size()));
  u32(glb, 0x004E4942);  // "BIN\0"
  glb += bytes;
  return writeFileAtomic(path, glb);
}

}  // namespace

Status writeGltf(const ExportFrames& frames, const std::vector<std::string>& jointNames,
                 const std::vector<int>& parents, const GltfMetadata& meta, const std::string& path,
                 bool binary) {
  if (frames.frames.empty() || frames.sequences.empty())
    return makeError(path, 0, 0, "nothing to export", "export a non-empty range");
  GltfDocument doc(frames, jointNames, parents);
  for (size_t s = 0; s < frames.sequences.size(); ++s) doc.addSequence(s);
  const std::string binName = fs::path(path).stem().string() + ".bin";
  std::string text = doc.document(meta, binary ? "" : binName).dump();
  if (binary) return writeGlb(path, std::move(text), doc.bin.bytes);
  return writeGltfPair(path, binName, text, doc.bin.bytes);
}

}  // namespace mocast::app
