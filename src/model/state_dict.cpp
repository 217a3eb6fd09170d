// PyTorch zip checkpoint reader (see state_dict.h).
//
// [SECTION] zip access (libzip, from memory)
// [SECTION] pickle values
// [SECTION] the pickle machine (protocol 2-5 opcodes that torch.save and pickle_save emit)
// [SECTION] tensors from storages
#include "model/state_dict.h"

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <optional>

#include <zip.h>

#include "base/file_io.h"

namespace mocast::model {

std::int64_t TensorData::numel() const {
  std::int64_t n = 1;
  for (auto s : shape) n *= s;
  return n;
}

const TensorData* StateDict::find(std::string_view name) const {
  for (const TensorData& t : tensors)
    if (t.name == name) return &t;
  return nullptr;
}

CheckpointFileKind sniffCheckpointFile(std::string_view bytes) {
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), "PK\x03\x04", 4) == 0)
    return CheckpointFileKind::Zip;
  // Legacy torch.save: a pickle (0x80 PROTO) whose first object is the magic number
  // 0x1950a86a20f9469cfc6c, written as LONG1 (0x8a) of 10 bytes.
  if (bytes.size() >= 4 && uint8_t(bytes[0]) == 0x80 && uint8_t(bytes[2]) == 0x8a)
    return CheckpointFileKind::LegacyPickle;
  return CheckpointFileKind::Unknown;
}

namespace {

// [SECTION] zip access ---------------------------------------------------------------------------

class ZipArchive {
 public:
  ~ZipArchive() {
    if (zip_) zip_discard(zip_);
  }
  Status open(std::string_view bytes, const std::string& path) {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* src = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
    if (!src) return fail(path, "cannot read the zip archive");
    zip_ = zip_open_from_source(src, ZIP_RDONLY, &error);
    if (!zip_) {
      zip_source_free(src);
      std::string why = zip_error_strerror(&error);
      zip_error_fini(&error);
      return fail(path, "not a readable zip archive (" + why + ")");
    }
    zip_error_fini(&error);
    archiveBytes_ = bytes.size();
    return okStatus();
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    zip_int64_t n = zip_get_num_entries(zip_, 0);
    for (zip_int64_t i = 0; i < n; ++i)
      if (const char* name = zip_get_name(zip_, zip_uint64_t(i), 0)) out.push_back(name);
    return out;
  }
  Result<std::string> read(const std::string& name, const std::string& path, size_t limit) const {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat(zip_, name.c_str(), 0, &st) != 0)
      return fail(path, "the archive has no record '" + name + "'");
    if (!(st.valid & ZIP_STAT_SIZE) || st.size > limit)
      return fail(path, "record '" + name + "' is too large");
    // A record cannot hold more than its compressed bytes can expand to (stored: 1:1; deflate at
    // most about 1032:1), and those lie inside the archive: a forged size is refused before
    // anything is allocated for it.
    if (!(st.valid & ZIP_STAT_COMP_SIZE) || !(st.valid & ZIP_STAT_COMP_METHOD))
      return fail(path, "record '" + name + "' has no sizes");
    const double expansion = st.comp_method == ZIP_CM_STORE ? 1.0 : 1032.0;
    if (st.comp_size > archiveBytes_ || double(st.size) > double(st.comp_size) * expansion + 64.0)
      return fail(path, "record '" + name + "' claims " + std::to_string(st.size) +
                            " bytes but stores only " + std::to_string(st.comp_size));
    zip_file_t* f = zip_fopen(zip_, name.c_str(), 0);
    if (!f) return fail(path, "cannot open record '" + name + "'");
    std::string data(size_t(st.size), '\0');
    zip_int64_t got = data.empty() ? 0 : zip_fread(f, data.data(), data.size());
    zip_fclose(f);
    if (got != zip_int64_t(data.size())) return fail(path, "record '" + name + "' is truncated");
    return data;
  }
  static Error fail(const std::string& path, std::string what) {
    return makeError(
        path, 0, 0, std::move(what),
        "expected a PyTorch checkpoint written by torch.save (PyTorch >= 1.6) or mocast");
  }

 private:
  zip_t* zip_ = nullptr;
  size_t archiveBytes_ = 0;
};

// [SECTION] pickle values ------------------------------------------------------------------------

struct PyObj;
using PyRef = std::shared_ptr<PyObj>;

struct PyObj {
  enum class Kind {
    None,
    Bool,
    Int,
    Float,
    Str,
    Bytes,
    Tuple,
    List,
    Dict,
    Global,
    Storage,
    Tensor,
    Opaque
  };
  Kind kind = Kind::None;
  std::int64_t i = 0;
  double f = 0;
  std::string s;                                 // Str, Bytes, Global ("module.name"), Storage key
  std::vector<PyRef> items;                      // Tuple, List
  std::vector<std::pair<PyRef, PyRef>> entries;  // Dict
  bool ordered = false;                          // Dict from collections.OrderedDict
  // Storage
  DType dtype = DType::Float32;
  std::int64_t numel = 0;
  // Tensor
  PyRef storage;
  std::int64_t offset = 0;
  std::vector<std::int64_t> shape, stride;
};

bool storageDType(const std::string& global, DType& out) {
  static const std::map<std::string, DType> kTypes = {
      {"torch.FloatStorage", DType::Float32},  {"torch.HalfStorage", DType::Float16},
      {"torch.DoubleStorage", DType::Float64}, {"torch.BFloat16Storage", DType::BFloat16},
      {"torch.LongStorage", DType::Int64},     {"torch.IntStorage", DType::Int32},
      {"torch.ShortStorage", DType::Int16},    {"torch.CharStorage", DType::Int8},
      {"torch.ByteStorage", DType::UInt8},     {"torch.BoolStorage", DType::Bool}};
  auto it = kTypes.find(global);
  if (it == kTypes.end()) return false;
  out = it->second;
  return true;
}

size_t dtypeSize(DType d) {
  switch (d) {
    case DType::Float64:
    case DType::Int64:
      return 8;
    case DType::Float32:
    case DType::Int32:
      return 4;
    case DType::Float16:
    case DType::BFloat16:
    case DType::Int16:
      return 2;
    default:
      return 1;
  }
}

// [SECTION] the pickle machine -------------------------------------------------------------------

class Unpickler {
 public:
  Unpickler(std::string_view data, std::string path) : d_(data), path_(std::move(path)) {}
  // A pickle can build cycles (a list that holds itself), which shared_ptr alone would leak: the
  // references of every object it made are cleared when the Unpickler goes, so keep it alive for
  // as long as its result is used.
  ~Unpickler() {
    for (const std::weak_ptr<PyObj>& w : made_)
      if (PyRef p = w.lock()) p->items.clear(), p->entries.clear(), p->storage.reset();
  }
  Unpickler(const Unpickler&) = delete;
  Unpickler& operator=(const Unpickler&) = delete;

  Result<PyRef> run() {
    for (;;) {
      if (p_ >= d_.size()) return fail("pickle ends without STOP");
      std::uint8_t op = std::uint8_t(d_[p_++]);
      Status s = step(op);
      if (!s.ok()) return s.error();
      if (done_) {
        if (stack_.empty()) return fail("pickle STOP with an empty stack");
        return stack_.back();
      }
    }
  }

 private:
  PyRef make(PyObj::Kind k) {
    auto p = std::make_shared<PyObj>();
    p->kind = k;
    made_.push_back(p);
    return p;
  }
  Error fail(const std::string& what) const {
    return makeError(
        path_, 0, 0,
        "malformed checkpoint pickle: " + what + " (at byte " + std::to_string(p_) + ")",
        "the file is damaged or is not a PyTorch state dict; re-save it with torch.save");
  }
  bool need(size_t n) const { return d_.size() - p_ >= n; }
  std::uint64_t readLE(size_t n) {
    std::uint64_t v = 0;
    for (size_t k = 0; k < n; ++k) v |= std::uint64_t(std::uint8_t(d_[p_ + k])) << (8 * k);
    p_ += n;
    return v;
  }
  Result<PyRef> pop() {
    if (stack_.empty() || (!marks_.empty() && stack_.size() <= marks_.back()))
      return fail("stack underflow");
    PyRef v = stack_.back();
    stack_.pop_back();
    return v;
  }
  Result<std::vector<PyRef>> popToMark() {
    if (marks_.empty()) return fail("no MARK");
    size_t m = marks_.back();
    marks_.pop_back();
    if (m > stack_.size()) return fail("bad MARK");
    std::vector<PyRef> items(stack_.begin() + long(m), stack_.end());
    stack_.resize(m);
    return items;
  }
  Status push(PyRef v) {
    if (stack_.size() > 10'000'000) return fail("stack too deep");
    stack_.push_back(std::move(v));
    return okStatus();
  }
  Status string(size_t lenBytes, PyObj::Kind kind) {
    if (!need(lenBytes)) return fail("truncated length");
    std::uint64_t n = readLE(lenBytes);
    if (!need(n)) return fail("truncated string");
    PyRef v = make(kind);
    v->s.assign(d_.data() + p_, size_t(n));
    p_ += size_t(n);
    return push(v);
  }
  Status memoPut(std::uint64_t key) {
    if (stack_.empty()) return fail("memo put with an empty stack");
    if (key > 10'000'000) return fail("memo key too large");
    memo_[key] = stack_.back();
    return okStatus();
  }
  Status memoGet(std::uint64_t key) {
    auto it = memo_.find(key);
    if (it == memo_.end()) return fail("memo key " + std::to_string(key) + " unknown");
    return push(it->second);
  }
  Result<std::string> line() {
    size_t e = d_.find('\n', p_);
    if (e == std::string_view::npos) return fail("unterminated line");
    std::string s(d_.substr(p_, e - p_));
    p_ = e + 1;
    return s;
  }
  static std::vector<std::int64_t> ints(const PyRef& t, bool& ok) {
    std::vector<std::int64_t> out;
    ok = t && t->kind == PyObj::Kind::Tuple;
    if (!ok) return out;
    for (const PyRef& x : t->items) {
      if (!x || x->kind != PyObj::Kind::Int) return ok = false, out;
      out.push_back(x->i);
    }
    return out;
  }

  Status reduce(const PyRef& callable, const PyRef& args) {
    std::string name = callable && callable->kind == PyObj::Kind::Global ? callable->s : "";
    const std::vector<PyRef>* a = args && args->kind == PyObj::Kind::Tuple ? &args->items : nullptr;
    if (name == "collections.OrderedDict") {
      PyRef d = make(PyObj::Kind::Dict);
      d->ordered = true;
      return push(d);
    }
    if ((name == "torch._utils._rebuild_tensor_v2" || name == "torch._utils._rebuild_tensor") &&
        a && a->size() >= 4) {
      const PyRef& storage = (*a)[0];
      if (!storage || storage->kind != PyObj::Kind::Storage || !(*a)[1] ||
          (*a)[1]->kind != PyObj::Kind::Int)
        return fail("tensor without a storage");
      bool ok1, ok2;
      PyRef t = make(PyObj::Kind::Tensor);
      t->storage = storage;
      t->offset = (*a)[1]->i;
      t->shape = ints((*a)[2], ok1);
      t->stride = ints((*a)[3], ok2);
      if (!ok1 || !ok2 || t->shape.size() != t->stride.size())
        return fail("tensor with a bad shape");
      return push(t);
    }
    // Wrappers whose first argument is the value itself: parameters, and LibTorch's typed
    // containers (torch::pickle_save writes a Dict[str, Tensor] as restore_type_tag(dict, type)).
    if ((name == "torch._utils._rebuild_parameter" ||
         name == "torch._utils._rebuild_parameter_with_state" ||
         name == "torch.jit._pickle.restore_type_tag") &&
        a && !a->empty())
      return push((*a)[0]);
    PyRef o = make(PyObj::Kind::Opaque);  // numpy scalars, argparse namespaces, ...
    o->s = name;
    return push(o);
  }

  // Each group handles its opcodes (pickletools' names) and returns nothing for the others.
  // PROTO, FRAME and STOP.
  std::optional<Status> framingOp(std::uint8_t op) {
    switch (op) {
      case 0x80:
        if (!need(1)) return fail("truncated PROTO");
        ++p_;
        return okStatus();
      case 0x95:
        if (!need(8)) return fail("truncated FRAME");
        p_ += 8;
        return okStatus();
      case '.':
        done_ = true;
        return okStatus();
      default:
        return std::nullopt;
    }
  }

  // The memo: BINPUT, LONG_BINPUT, MEMOIZE, BINGET and LONG_BINGET.
  std::optional<Status> memoOp(std::uint8_t op) {
    switch (op) {
      case 'q':
        if (!need(1)) return fail("truncated BINPUT");
        return memoPut(readLE(1));
      case 'r':
        if (!need(4)) return fail("truncated LONG_BINPUT");
        return memoPut(readLE(4));
      case 0x94:
        return memoPut(memo_.size());
      case 'h':
        if (!need(1)) return fail("truncated BINGET");
        return memoGet(readLE(1));
      case 'j':
        if (!need(4)) return fail("truncated LONG_BINGET");
        return memoGet(readLE(4));
      default:
        return std::nullopt;
    }
  }

  // Dicts, lists and tuples: the empty ones, MARK and those built from the stack, APPEND(S)
  // and SETITEM(S).
  std::optional<Status> containerOp(std::uint8_t op) {
    using K = PyObj::Kind;
    switch (op) {
      case '}':
        return push(make(K::Dict));
      case ']':
        return push(make(K::List));
      case ')':
        return push(make(K::Tuple));
      case '(':
        marks_.push_back(stack_.size());
        return okStatus();
      case 't':
      case 'l': {
        MOCAST_ASSIGN_OR_RETURN(auto items, popToMark());
        PyRef v = make(op == 't' ? K::Tuple : K::List);
        v->items = std::move(items);
        return push(v);
      }
      case 'd': {
        MOCAST_ASSIGN_OR_RETURN(auto items, popToMark());
        if (items.size() % 2) return fail("odd DICT");
        PyRef v = make(K::Dict);
        for (size_t k = 0; k < items.size(); k += 2) v->entries.push_back({items[k], items[k + 1]});
        return push(v);
      }
      case 0x85:
      case 0x86:
      case 0x87: {
        size_t n = size_t(op - 0x84);
        PyRef v = make(K::Tuple);
        v->items.resize(n);
        for (size_t k = n; k-- > 0;) {
          MOCAST_ASSIGN_OR_RETURN(auto x, pop());
          v->items[k] = x;
        }
        return push(v);
      }
      case 'a': {
        MOCAST_ASSIGN_OR_RETURN(auto x, pop());
        if (stack_.empty() || stack_.back()->kind != K::List) return fail("APPEND to a non-list");
        stack_.back()->items.push_back(x);
        return okStatus();
      }
      case 'e': {
        MOCAST_ASSIGN_OR_RETURN(auto items, popToMark());
        if (stack_.empty() || stack_.back()->kind != K::List) return fail("APPENDS to a non-list");
        for (auto& x : items) stack_.back()->items.push_back(x);
        return okStatus();
      }
      case 's': {
        MOCAST_ASSIGN_OR_RETURN(auto value, pop());
        MOCAST_ASSIGN_OR_RETURN(auto key, pop());
        if (stack_.empty() || stack_.back()->kind != K::Dict) return fail("SETITEM on a non-dict");
        stack_.back()->entries.push_back({key, value});
        return okStatus();
      }
      case 'u': {
        MOCAST_ASSIGN_OR_RETURN(auto items, popToMark());
        if (items.size() % 2) return fail("odd SETITEMS");
        if (stack_.empty()) return fail("SETITEMS on an empty stack");
        PyRef target = stack_.back();
        if (target->kind != K::Dict) return okStatus();  // e.g. an opaque object's state
        for (size_t k = 0; k < items.size(); k += 2)
          target->entries.push_back({items[k], items[k + 1]});
        return okStatus();
      }
      default:
        return std::nullopt;
    }
  }

  // Strings, bytes, ints, floats, bools and None.
  std::optional<Status> scalarOp(std::uint8_t op) {
    using K = PyObj::Kind;
    switch (op) {
      case 'X':
        return string(4, K::Str);
      case 0x8c:
        return string(1, K::Str);
      case 0x8d:
        return string(8, K::Str);
      case 'U':
        return string(1, K::Bytes);
      case 'T':
        return string(4, K::Bytes);
      case 'C':
        return string(1, K::Bytes);
      case 'B':
        return string(4, K::Bytes);
      case 0x8e:
        return string(8, K::Bytes);
      case 'K': {
        if (!need(1)) return fail("truncated BININT1");
        PyRef v = make(K::Int);
        v->i = std::int64_t(readLE(1));
        return push(v);
      }
      case 'M': {
        if (!need(2)) return fail("truncated BININT2");
        PyRef v = make(K::Int);
        v->i = std::int64_t(readLE(2));
        return push(v);
      }
      case 'J': {
        if (!need(4)) return fail("truncated BININT");
        PyRef v = make(K::Int);
        v->i = std::int32_t(std::uint32_t(readLE(4)));
        return push(v);
      }
      case 0x8a: {
        if (!need(1)) return fail("truncated LONG1");
        size_t n = size_t(readLE(1));
        if (!need(n)) return fail("truncated LONG1");
        PyRef v = make(K::Int);
        if (n > 8) {
          p_ += n;
          v->kind = K::Opaque;
          return push(v);
        }  // too big for int64: unused
        std::uint64_t u = n ? readLE(n) : 0;
        if (n > 0 && n < 8 && (u >> (8 * n - 1)) & 1) u |= ~std::uint64_t(0) << (8 * n);
        v->i = std::int64_t(u);
        return push(v);
      }
      case 'I': {
        MOCAST_ASSIGN_OR_RETURN(auto s, line());
        PyRef v = make(K::Int);
        if (s == "01")
          v->kind = K::Bool, v->i = 1;
        else if (s == "00")
          v->kind = K::Bool, v->i = 0;
        else
          v->i = std::strtoll(s.c_str(), nullptr, 10);
        return push(v);
      }
      case 'G': {
        if (!need(8)) return fail("truncated BINFLOAT");
        std::uint64_t bits = 0;
        for (int k = 0; k < 8; ++k) bits = (bits << 8) | std::uint8_t(d_[p_ + k]);
        p_ += 8;
        PyRef v = make(K::Float);
        std::memcpy(&v->f, &bits, 8);
        return push(v);
      }
      case 0x88: {
        PyRef v = make(K::Bool);
        v->i = 1;
        return push(v);
      }
      case 0x89: {
        PyRef v = make(K::Bool);
        v->i = 0;
        return push(v);
      }
      case 'N':
        return push(make(K::None));
      default:
        return std::nullopt;
    }
  }

  // GLOBAL, STACK_GLOBAL, BINPERSID (a tensor storage), REDUCE, NEWOBJ and BUILD.
  std::optional<Status> objectOp(std::uint8_t op) {
    using K = PyObj::Kind;
    switch (op) {
      case 'c': {
        MOCAST_ASSIGN_OR_RETURN(auto module, line());
        MOCAST_ASSIGN_OR_RETURN(auto name, line());
        PyRef g = make(K::Global);
        g->s = module + "." + name;
        return push(g);
      }
      case 0x93: {
        MOCAST_ASSIGN_OR_RETURN(auto name, pop());
        MOCAST_ASSIGN_OR_RETURN(auto module, pop());
        PyRef g = make(K::Global);
        g->s = module->s + "." + name->s;
        return push(g);
      }
      case 'Q': {
        MOCAST_ASSIGN_OR_RETURN(auto pid, pop());
        const PyRef& t = pid;
        if (!t || t->kind != K::Tuple || t->items.size() < 5 || !t->items[1] ||
            t->items[1]->kind != K::Global || !t->items[2] || t->items[2]->kind != K::Str ||
            !t->items[4] || t->items[4]->kind != K::Int)
          return fail("unsupported persistent id");
        PyRef s = make(K::Storage);
        if (!storageDType(t->items[1]->s, s->dtype))
          return fail("unsupported storage type " + t->items[1]->s);
        s->s = t->items[2]->s;
        s->numel = t->items[4]->i;
        if (s->numel < 0) return fail("negative storage size");
        return push(s);
      }
      case 'R': {
        MOCAST_ASSIGN_OR_RETURN(auto args, pop());
        MOCAST_ASSIGN_OR_RETURN(auto callable, pop());
        return reduce(callable, args);
      }
      case 0x81: {  // NEWOBJ
        MOCAST_ASSIGN_OR_RETURN(auto args, pop());
        MOCAST_ASSIGN_OR_RETURN(auto cls, pop());
        PyRef o = make(K::Opaque);
        o->s = cls->s;
        return push(o);
      }
      case 'b': {  // BUILD: object state (OrderedDict._metadata, numpy dtype, ...) is not needed
        MOCAST_ASSIGN_OR_RETURN(auto state, pop());
        if (stack_.empty()) return fail("BUILD on an empty stack");
        return okStatus();
      }
      default:
        return std::nullopt;
    }
  }

  // POP, POP_MARK and DUP.
  std::optional<Status> stackOp(std::uint8_t op) {
    switch (op) {
      case '0': {
        MOCAST_ASSIGN_OR_RETURN(auto x, pop());
        return okStatus();
      }
      case '1': {
        MOCAST_ASSIGN_OR_RETURN(auto x, popToMark());
        return okStatus();
      }
      case '2':
        if (stack_.empty()) return fail("DUP on an empty stack");
        return push(stack_.back());
      default:
        return std::nullopt;
    }
  }

  // One opcode.
  Status step(std::uint8_t op) {
    for (auto group : {&Unpickler::framingOp, &Unpickler::memoOp, &Unpickler::containerOp,
                       &Unpickler::scalarOp, &Unpickler::objectOp, &Unpickler::stackOp})
      if (std::optional<Status> s = (this->*group)(op)) return *s;
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02x", op);
    return fail(std::string("unsupported opcode ") + buf);
  }

  std::string_view d_;
  std::string path_;
  std::vector<std::weak_ptr<PyObj>> made_;  // everything make() returned (see ~Unpickler)
  size_t p_ = 0;
  bool done_ = false;
  std::vector<PyRef> stack_;
  std::vector<size_t> marks_;
  std::map<std::uint64_t, PyRef> memo_;
};

// [SECTION] tensors from storages ----------------------------------------------------------------

float halfToFloat(std::uint16_t h) {
  std::uint32_t sign = std::uint32_t(h >> 15) << 31, exp = (h >> 10) & 0x1f, man = h & 0x3ff;
  std::uint32_t bits;
  if (exp == 0) {
    if (man == 0)
      bits = sign;
    else {  // subnormal
      float v = std::ldexp(float(man), -24);
      return sign ? -v : v;
    }
  } else if (exp == 31) {
    bits = sign | 0x7f800000u | (man << 13);
  } else {
    bits = sign | ((exp + 112) << 23) | (man << 13);
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

double readElement(const char* p, DType d) {
  switch (d) {
    case DType::Float32: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case DType::Float64: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
    case DType::Float16: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return halfToFloat(v);
    }
    case DType::BFloat16: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      std::uint32_t b = std::uint32_t(v) << 16;
      float f;
      std::memcpy(&f, &b, 4);
      return f;
    }
    case DType::Int64: {
      std::int64_t v;
      std::memcpy(&v, p, 8);
      return double(v);
    }
    case DType::Int32: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case DType::Int16: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case DType::Int8:
      return double(std::int8_t(*p));
    case DType::UInt8:
    case DType::Bool:
      return double(std::uint8_t(*p));
  }
  return 0;
}

Status refuseOtherFormats(std::string_view bytes, const std::string& path) {
  switch (sniffCheckpointFile(bytes)) {
    case CheckpointFileKind::Zip:
      return okStatus();
    case CheckpointFileKind::LegacyPickle:
      return makeError(path, 0, 0, "legacy (pre-1.6) PyTorch checkpoint format",
                       "convert it first: /usr/bin/python3 tools/convert_legacy_checkpoint.py " +
                           path + " converted.pt");
    case CheckpointFileKind::Unknown:
      break;
  }
  return makeError(path, 0, 0,
                   bytes.empty() ? "checkpoint file is empty" : "not a PyTorch checkpoint",
                   "expected a zip file written by torch.save (PyTorch >= 1.6) or by mocast");
}

// The folder inside the archive that holds data.pkl ("archive/" for torch.save).
Result<std::string> archivePrefix(const ZipArchive& zip, const std::string& path) {
  std::string prefix;
  for (const std::string& n : zip.names()) {
    size_t slash = n.find('/');
    if (slash != std::string::npos && n.substr(slash + 1) == "data.pkl")
      prefix = n.substr(0, slash + 1);
  }
  if (prefix.empty()) return ZipArchive::fail(path, "the archive has no data.pkl");
  return prefix;
}

// The tensors' dict: the pickle's root, or its "state_dict" or "model" entry (a training
// checkpoint). `layout` says which.
Result<PyRef> tensorDict(const PyRef& root, const std::string& path, std::string& layout) {
  PyRef dict = root;
  if (!dict || dict->kind != PyObj::Kind::Dict)
    return makeError(path, 0, 0, "the checkpoint holds no dict of tensors",
                     "save a state dict: torch.save(model.state_dict(), FILE)");
  layout = dict->ordered ? "OrderedDict" : "dict";
  for (auto& [k, v] : dict->entries)
    if (k && k->kind == PyObj::Kind::Str && (k->s == "state_dict" || k->s == "model") && v &&
        v->kind == PyObj::Kind::Dict) {
      layout = "checkpoint[" + k->s + "]";
      return v;
    }
  return dict;
}

// Refuses a tensor whose shape is too large or whose strides reach past its storage; gives the
// element count.
Result<std::int64_t> checkedElementCount(const PyObj& t, const std::string& name,
                                         const std::string& path) {
  std::int64_t numel = 1;
  for (auto s : t.shape) {
    if (s < 0 || s > (std::int64_t(1) << 31))
      return ZipArchive::fail(path, "tensor " + name + " has a bad shape");
    numel *= s;
    if (numel > (std::int64_t(1) << 31))
      return ZipArchive::fail(path, "tensor " + name + " is too large");
  }
  // Largest element index reached through the strides must stay inside the storage.
  std::int64_t maxIndex = t.offset;
  for (size_t d = 0; d < t.shape.size(); ++d) {
    if (t.stride[d] < 0) return ZipArchive::fail(path, "tensor " + name + " has a negative stride");
    if (t.shape[d] > 0) maxIndex += (t.shape[d] - 1) * t.stride[d];
  }
  if (t.offset < 0 || (numel > 0 && maxIndex >= t.storage->numel))
    return ZipArchive::fail(path, "tensor " + name + " reaches past its storage");
  return numel;
}

// The tensor's elements in row-major order, read through its offset and strides.
std::vector<double> gatherElements(const PyObj& t, const std::string& raw, std::int64_t numel) {
  const size_t esize = dtypeSize(t.storage->dtype);
  std::vector<double> values(static_cast<size_t>(numel));
  std::vector<std::int64_t> index(t.shape.size(), 0);
  for (std::int64_t e = 0; e < numel; ++e) {
    std::int64_t at = t.offset;
    for (size_t d = 0; d < index.size(); ++d) at += index[d] * t.stride[d];
    values[size_t(e)] = readElement(raw.data() + size_t(at) * esize, t.storage->dtype);
    for (size_t d = index.size(); d-- > 0;) {
      if (++index[d] < t.shape[d]) break;
      index[d] = 0;
    }
  }
  return values;
}

}  // namespace

Result<StateDict> readStateDictBytes(std::string_view bytes, const std::string& path) {
  MOCAST_TRY(refuseOtherFormats(bytes, path));
  ZipArchive zip;
  MOCAST_TRY(zip.open(bytes, path));
  MOCAST_ASSIGN_OR_RETURN(std::string prefix, archivePrefix(zip, path));
  MOCAST_ASSIGN_OR_RETURN(auto pkl, zip.read(prefix + "data.pkl", path, size_t(256) << 20));
  Unpickler unpickler(pkl, path);  // outlives everything read from `root` below
  MOCAST_ASSIGN_OR_RETURN(auto root, unpickler.run());
  StateDict out;
  MOCAST_ASSIGN_OR_RETURN(PyRef dict, tensorDict(root, path, out.layout));

  std::map<std::string, std::string> storageCache;
  for (auto& [k, v] : dict->entries) {
    if (!k || k->kind != PyObj::Kind::Str || !v || v->kind != PyObj::Kind::Tensor) continue;
    const PyObj& t = *v;
    TensorData td;
    td.name = k->s;
    td.storedAs = t.storage->dtype;
    td.shape = t.shape;
    MOCAST_ASSIGN_OR_RETURN(std::int64_t numel, checkedElementCount(t, td.name, path));
    auto& raw = storageCache[t.storage->s];
    if (raw.empty()) {
      MOCAST_ASSIGN_OR_RETURN(auto rec,
                              zip.read(prefix + "data/" + t.storage->s, path, size_t(4) << 30));
      raw = std::move(rec);
    }
    if (raw.size() < size_t(t.storage->numel) * dtypeSize(t.storage->dtype))
      return ZipArchive::fail(path, "storage of tensor " + td.name + " is truncated");
    td.values = gatherElements(t, raw, numel);
    out.tensors.push_back(std::move(td));
  }
  if (out.tensors.empty())
    return makeError(path, 0, 0, "the checkpoint holds no tensors",
                     "save a state dict: torch.save(model.state_dict(), FILE)");
  // nn.DataParallel prefixes every key with "module."; strip it when all keys have it.
  bool allModule = true;
  for (const auto& t : out.tensors) allModule = allModule && t.name.rfind("module.", 0) == 0;
  if (allModule)
    for (auto& t : out.tensors) t.name = t.name.substr(7);
  return out;
}

Result<StateDict> readStateDict(const std::string& path) {
  MOCAST_ASSIGN_OR_RETURN(auto bytes, readWholeFile(path, size_t(2) << 30));
  return readStateDictBytes(bytes, path);
}

}  // namespace mocast::model
