// The tensor block cache (see tensor_cache.h). Blocks are keyed by their size rounded up to 4 KB,
// carry that size in a 64-byte header just before the data, and are kept up to kMaxCachedBytes
// in all.
#include "model/tensor_cache.h"

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <unordered_map>
#include <vector>

#include <c10/core/CPUAllocator.h>

namespace mocast::model {

namespace {

constexpr std::size_t kAlignment = 64;  // c10's own CPU alignment (AVX-512 loads)
constexpr std::size_t kHeader = kAlignment;
constexpr std::size_t kGranule = 4096;
// What one forward pass at the viewer's batch keeps alive at once (Dense-GCN CMU at batch 32 in
// float32, the largest), with room for the next batch's sizes.
constexpr std::size_t kMaxCachedBytes = std::size_t(40) << 20;

class TensorCache final : public c10::Allocator {
 public:
  c10::DataPtr allocate(std::size_t bytes) const override {
    const std::size_t rounded = (bytes + kGranule - 1) / kGranule * kGranule;
    void* base = takeCached(rounded);
    if (!base && posix_memalign(&base, kAlignment, kHeader + rounded) != 0) base = nullptr;
    if (!base) throw std::bad_alloc();
    *static_cast<std::size_t*>(base) = rounded;
    void* data = static_cast<char*>(base) + kHeader;
    // The context is the data pointer itself, which LibTorch's raw_allocate requires.
    return {data, data, &TensorCache::giveBack, c10::Device(c10::DeviceType::CPU)};
  }

  c10::DeleterFnPtr raw_deleter() const override { return &TensorCache::giveBack; }

  std::size_t release() {
    std::unordered_map<std::size_t, SizeClass> classes;
    std::size_t freed = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      classes.swap(classes_);
      freed = cached_;
      cached_ = 0;
    }
    for (auto& [size, c] : classes)
      for (void* b : c.blocks) std::free(b);
    return freed;
  }

  std::size_t cachedBytes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return cached_;
  }

  static TensorCache& instance() {
    // Never destroyed: tensors freed during static destruction still call giveBack.
    static TensorCache* cache = new TensorCache;
    return *cache;
  }

 private:
  struct SizeClass {
    std::vector<void*> blocks;
    std::uint64_t lastUse = 0;
  };

  void* takeCached(std::size_t rounded) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = classes_.find(rounded);
    if (it == classes_.end()) return nullptr;
    it->second.lastUse = ++tick_;
    if (it->second.blocks.empty()) return nullptr;
    void* base = it->second.blocks.back();
    it->second.blocks.pop_back();
    cached_ -= rounded;
    return base;
  }

  // Frees the blocks of the sizes used longest ago (not `keep`) until `needed` more bytes fit.
  // Called with the lock held: sizes from another model or a shorter last batch go first.
  void evictFor(std::size_t needed, std::size_t keep, std::vector<void*>& toFree) {
    while (cached_ + needed > kMaxCachedBytes) {
      auto oldest = classes_.end();
      for (auto it = classes_.begin(); it != classes_.end(); ++it)
        if (it->first != keep && !it->second.blocks.empty() &&
            (oldest == classes_.end() || it->second.lastUse < oldest->second.lastUse))
          oldest = it;
      if (oldest == classes_.end()) return;
      for (void* b : oldest->second.blocks) toFree.push_back(b);
      cached_ -= oldest->first * oldest->second.blocks.size();
      oldest->second.blocks.clear();
    }
  }

  static void giveBack(void* data) {
    TensorCache& c = instance();
    void* base = static_cast<char*>(data) - kHeader;
    const std::size_t rounded = *static_cast<std::size_t*>(base);
    std::vector<void*> toFree;
    {
      std::lock_guard<std::mutex> lock(c.mutex_);
      c.evictFor(rounded, rounded, toFree);
      if (c.cached_ + rounded <= kMaxCachedBytes) {
        SizeClass& k = c.classes_[rounded];
        k.blocks.push_back(base);
        k.lastUse = ++c.tick_;
        c.cached_ += rounded;
        base = nullptr;
      }
    }
    for (void* b : toFree) std::free(b);
    if (base) std::free(base);
  }

  mutable std::mutex mutex_;
  mutable std::unordered_map<std::size_t, SizeClass> classes_;
  mutable std::size_t cached_ = 0;
  mutable std::uint64_t tick_ = 0;
};

}  // namespace

void installTensorCache() {
  static std::once_flag once;
  // Priority 1 is above c10's default CPU allocator (0).
  std::call_once(once, [] { c10::SetCPUAllocator(&TensorCache::instance(), 1); });
}

std::size_t releaseTensorCache() {
  return TensorCache::instance().release();
}

std::size_t tensorCacheBytes() {
  return TensorCache::instance().cachedBytes();
}

}  // namespace mocast::model
