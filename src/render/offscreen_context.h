// An OSMesa GL 3.3 core context rendering into memory: no X server, no GPU. Used by
// `mocast render`, exports and the golden-image tests.
#pragma once

#include <memory>
#include <vector>

#include "base/result.h"

namespace mocast::render {

class OffscreenContext {
 public:
  ~OffscreenContext();
  // Creates the context with a width × height RGBA buffer and makes it current.
  static Result<std::unique_ptr<OffscreenContext>> create(int width, int height);
  Status makeCurrent();
  Status resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OffscreenContext() = default;
  void* context_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> buffer_;
  int width_ = 0, height_ = 0;
};

}  // namespace mocast::render
