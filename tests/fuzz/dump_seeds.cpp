// Writes the in-code fixtures (tests/motion/bvh_fixtures.h) as seed files for the fuzz corpora:
//   fuzz_dump_seeds DIR  →  DIR/bvh/*.bvh and DIR/expmap/*.txt
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bvh_fixtures.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_dump_seeds DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path dir = argv[1];
  fs::create_directories(dir / "bvh");
  fs::create_directories(dir / "expmap");
  auto write = [](const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  };
  using namespace mocast::testing;
  write(dir / "bvh" / "base.bvh", baseBvh());
  for (auto& [name, text] : policyFixtures()) write(dir / "bvh" / (name + ".bvh"), text);
  for (const MalformedCase& c : malformedCases()) {
    if (c.text.size() > 64 * 1024) continue;  // the 100,000-joint case: too big for a seed
    write(dir / (c.ext == "bvh" ? "bvh" : "expmap") / (c.name + "." + c.ext), c.text);
  }
  write(dir / "expmap" / "h36m_2rows.txt", expmapRow(99) + expmapRow(99));
  write(dir / "expmap" / "cmu_2rows.txt", expmapRow(117) + expmapRow(117));
  return 0;
}
