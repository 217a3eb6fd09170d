// SHA-256 against FIPS 180-4's examples (Appendix B: "abc" and the 448-bit message) and the
// lengths around a block's padding boundary against sha256sum.
#include <gtest/gtest.h>

#include "base/sha256.h"
#include "model_test_util.h"

namespace mocast {
namespace {

TEST(Sha256, FipsExamples) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, PaddingBoundariesMatchSha256sum) {
  const std::string dir = testing::scratchDir("sha256");
  for (size_t n : {size_t(55), size_t(56), size_t(63), size_t(64), size_t(65), size_t(1000)}) {
    SCOPED_TRACE(n);
    std::string bytes;
    for (size_t i = 0; i < n; ++i) bytes += char((i * 37 + 11) & 0xff);
    const std::string path = dir + "/" + std::to_string(n);
    testing::writeText(path, bytes);
    auto r = testing::runProcess("sha256sum " + testing::shellQuote(path));
    ASSERT_EQ(r.status, 0);
    EXPECT_EQ(sha256Hex(bytes), r.out.substr(0, 64));
  }
}

}  // namespace
}  // namespace mocast
